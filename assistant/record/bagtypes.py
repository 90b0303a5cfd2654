"""ROS 2 message types for Arbor's decision bags, registered into a ``rosbags`` typestore.

Arbor records every turn of a conversation into a ROS 2 bag (rosbag2, MCAP or SQLite3
storage) without needing a ROS install. This module holds the ``.msg`` definitions those
bags use and a few helpers to build the messages:

=====================  ==============================================  =======================
topic                  type                                            built with
=====================  ==============================================  =======================
``/arbor/utterance``   ``arbor_msgs/msg/Utterance``                    ``typestore().types``
``/arbor/sensors``     ``arbor_msgs/msg/Sensors``                      ``typestore().types``
``/arbor/decision``    ``arbor_msgs/msg/Decision``                     ``typestore().types``
``/arbor/alert``       ``arbor_msgs/msg/Alert``                        ``typestore().types``
``/arbor/tree``        ``py_trees_ros_interfaces/msg/BehaviourTree``   :func:`behaviour_tree_msg`
=====================  ==============================================  =======================

The ``/arbor/tree`` messages use the real ``py_trees_ros_interfaces`` types, field for field,
so the bags open in tools that understand py_trees_ros snapshots.

Example::

    >>> from datetime import UTC, datetime
    >>> ts = typestore()
    >>> Utterance = ts.types[UTTERANCE_TYPE]
    >>> msg = Utterance(
    ...     stamp=stamp(datetime(2024, 5, 1, 12, 0, tzinfo=UTC)),
    ...     session="s1", turn=1, speaker="child", text="get me the scissors",
    ... )
    >>> raw = ts.serialize_cdr(msg, UTTERANCE_TYPE)
    >>> ts.deserialize_cdr(raw, UTTERANCE_TYPE).text
    'get me the scissors'

Where the py_trees_ros_interfaces definitions come from
-------------------------------------------------------
Copied verbatim (comments included) from the py_trees_ros_interfaces package, release 2.1.2
(July 2026; it added the ``COMPOSITE`` constant to ``Behaviour``; every other message is the
same as in 2.1.1):

* ``msg/Behaviour.msg``: splintered-reality/py_trees_ros_interfaces at commit
  dc521c3ff796ce66724c609002c91374e43fc624 (the 2.1.2 text, with ``COMPOSITE = 7``).
* ``msg/BehaviourTree.msg``: stonier/py_trees_ros_interfaces-release at commit
  60759a1662fe60301cd15e5f4e0477ef828f049f. It is identical to docs.ros.org's rendering of
  2.1.1 (jazzy). The upstream copy available when this was written was a stale pre-2.0
  version (``int64 tick`` / ``stamp`` / ``behaviours``), so the release repository's is used.
* ``msg/ActivityItem.msg``: stonier/py_trees_ros_interfaces-release at commit
  aa4d7a83ca1f4ef51c760d631592fb8cc1a32405 (identical to docs.ros.org 2.1.1).
* ``msg/Statistics.msg`` (BehaviourTree depends on it): stonier/py_trees_ros_interfaces-release
  at commit 57d5e4b2c639ee342917d9f42ee0e61ff8cfc720 (identical to docs.ros.org 2.1.1).
* ``msg/KeyValue.msg``: taken from docs.ros.org's rendering of 2.1.1 (rolling, jazzy,
  kilted): ``string key`` and ``string value``, no comments. No repository copy was available.

``builtin_interfaces/msg/Time``, ``unique_identifier_msgs/msg/UUID`` and
``diagnostic_msgs/msg/KeyValue`` already exist in the rosbags ROS 2 stores, so this module
doesn't redefine them.

Mapping node dicts to ``Behaviour`` messages follows ``py_trees_ros/conversions.py``
(``behaviour_to_msg``, ``behaviour_type_to_msg_constant``, ``status_enum_to_msg_constant``,
``uuid4_to_msg``) and the ``tip()`` rules of py_trees 2.x. See :func:`behaviour_tree_msg`.
"""

from __future__ import annotations

import uuid
from collections.abc import Iterable, Mapping
from datetime import UTC, datetime
from functools import cache, lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

if TYPE_CHECKING:
    from rosbags.typesys.store import Typestore
    from rosbags.typesys.stores.ros2_humble import (
        builtin_interfaces__msg__Time as Time,
    )
    from rosbags.typesys.stores.ros2_humble import (
        unique_identifier_msgs__msg__UUID as UUID,
    )

__all__ = [
    "ACTIVITY_ITEM_TYPE",
    "ALERT_TYPE",
    "ARBOR_TYPES",
    "BASE_STORE",
    "BEHAVIOUR_STATUS",
    "BEHAVIOUR_TREE_TYPE",
    "BEHAVIOUR_TYPE",
    "BEHAVIOUR_TYPES",
    "DECISION_TYPE",
    "DIAGNOSTIC_KEY_VALUE_TYPE",
    "KEY_VALUE_TYPE",
    "MSG_DEFINITIONS",
    "PY_TREES_TYPES",
    "SENSORS_TYPE",
    "STATISTICS_TYPE",
    "TIME_TYPE",
    "TOPIC_ALERT",
    "TOPIC_DECISION",
    "TOPIC_SENSORS",
    "TOPIC_TREE",
    "TOPIC_TYPES",
    "TOPIC_UTTERANCE",
    "UTTERANCE_TYPE",
    "UUID_TYPE",
    "behaviour_tree_msg",
    "nanoseconds",
    "stamp",
    "typestore",
    "uuid_msg",
]

# --------------------------------------------------------------------------------------------
# Names
# --------------------------------------------------------------------------------------------

#: rosbags store the Arbor types are added to. Humble is the oldest ROS 2 LTS still
#: supported, and its store already has Time, UUID and diagnostic_msgs/KeyValue.
BASE_STORE = Stores.ROS2_HUMBLE

TOPIC_UTTERANCE = "/arbor/utterance"
TOPIC_SENSORS = "/arbor/sensors"
TOPIC_DECISION = "/arbor/decision"
TOPIC_TREE = "/arbor/tree"
TOPIC_ALERT = "/arbor/alert"

UTTERANCE_TYPE = "arbor_msgs/msg/Utterance"
SENSORS_TYPE = "arbor_msgs/msg/Sensors"
DECISION_TYPE = "arbor_msgs/msg/Decision"
ALERT_TYPE = "arbor_msgs/msg/Alert"

BEHAVIOUR_TREE_TYPE = "py_trees_ros_interfaces/msg/BehaviourTree"
BEHAVIOUR_TYPE = "py_trees_ros_interfaces/msg/Behaviour"
KEY_VALUE_TYPE = "py_trees_ros_interfaces/msg/KeyValue"
ACTIVITY_ITEM_TYPE = "py_trees_ros_interfaces/msg/ActivityItem"
STATISTICS_TYPE = "py_trees_ros_interfaces/msg/Statistics"

TIME_TYPE = "builtin_interfaces/msg/Time"
UUID_TYPE = "unique_identifier_msgs/msg/UUID"
DIAGNOSTIC_KEY_VALUE_TYPE = "diagnostic_msgs/msg/KeyValue"

#: Topic name -> message type name, for every topic Arbor writes.
TOPIC_TYPES: Mapping[str, str] = {
    TOPIC_UTTERANCE: UTTERANCE_TYPE,
    TOPIC_SENSORS: SENSORS_TYPE,
    TOPIC_DECISION: DECISION_TYPE,
    TOPIC_TREE: BEHAVIOUR_TREE_TYPE,
    TOPIC_ALERT: ALERT_TYPE,
}

# --------------------------------------------------------------------------------------------
# py_trees_ros_interfaces 2.1.2 definitions (verbatim, see the module docstring for sources)
# --------------------------------------------------------------------------------------------

_BEHAVIOUR_TREE_MSG = """\
##############################################################################
# Tree
##############################################################################

# Leaves of the tree
Behaviour[] behaviours

# Whether the status of any single behaviour or the tree graph itself changed
bool changed

##############################################################################
# Blackboard
##############################################################################

diagnostic_msgs/KeyValue[] blackboard_on_visited_path
ActivityItem[] blackboard_activity

##############################################################################
# Other
##############################################################################

Statistics statistics
"""

_BEHAVIOUR_MSG = """\
# Possible behaviour states - these must match py_trees.common.Status
uint8 INVALID = 1
uint8 RUNNING = 2
uint8 SUCCESS = 3
uint8 FAILURE = 4

# Possible types of behaviour
uint8 UNKNOWN_TYPE = 0
uint8 BEHAVIOUR = 1
uint8 SEQUENCE = 2
uint8 SELECTOR = 3
uint8 PARALLEL = 4
uint8 CHOOSER = 5
uint8 DECORATOR = 6
uint8 COMPOSITE = 7

# Blackbox Level - these must match py_trees.common.BlackBoxLevel
uint8 BLACKBOX_LEVEL_DETAIL = 1
uint8 BLACKBOX_LEVEL_COMPONENT = 2
uint8 BLACKBOX_LEVEL_BIG_PICTURE = 3
uint8 BLACKBOX_LEVEL_NOT_A_BLACKBOX = 4

# Key Access Levels - these must match py_trees.common.Access
string BLACKBOARD_ACCESS_READ = "r"
string BLACKBOARD_ACCESS_WRITE = "w"
string BLACKBOARD_ACCESS_EXCLUSIVE_WRITE = "x"

# Name given to the behaviour on construction
string name

# Name of the class of this behaviour
string class_name

# The ID of this behaviour
unique_identifier_msgs/UUID own_id

# The ID of the parent behaviour
unique_identifier_msgs/UUID parent_id

# ID of the tip of this behaviour. If the tip is the behaviour itself or None,
# this is the zero-filled UUID
unique_identifier_msgs/UUID tip_id

# The IDs of children of this behaviour, if any
unique_identifier_msgs/UUID[] child_ids

# The ID of the current child (in case of a composite).
# If None, this is the zero-filled UUID.
unique_identifier_msgs/UUID current_child_id

# A composite, sequence, selector, plain behaviour, etc.
uint8 type

# Additional detail about this behaviour, useful for debugging. Example: Parallel policy
string additional_detail

# Blackbox level (for visualisation purposes)
uint8 blackbox_level

# The current state of execution. Can be invalid, running, success or failure
uint8 status

# The message attached to the current execution state
string message

# Whether this node was part of the last tick
bool is_active

# Blackboard keys and access level registered by blackboard clients of this behaviour
KeyValue[] blackboard_access
"""

_KEY_VALUE_MSG = """\
string key
string value
"""

_ACTIVITY_ITEM_MSG = """\
##############################################################################
#
# A single blackboard activity item
#
#    key: the active blackboard key
#    client_name : name of the blackboard client accessing the key
#    activity_type: type of operation attempted on the ky
#    previous_value: if the key was modified, stores the previous value of the key
#    current_value: if the key was modified, stores the current value of the key
#
##############################################################################

# Activity types
string READ = "READ"
string INITIALISED = "INITIALISED"
string WRITE = "WRITE"
string ACCESSED = "ACCESSED"
string ACCESS_DENIED = "ACCESS_DENIED"
string NO_KEY = "NO_KEY"
string NO_OVERWRITE = "NO_OVERWRITE"
string UNSET = "UNSET"

string key
string client_name
string activity_type
string previous_value
string current_value
"""

_STATISTICS_MSG = """\

int64 count
builtin_interfaces/Time stamp

float32 tick_duration
float32 tick_duration_average
float32 tick_duration_variance

float32 tick_interval
float32 tick_interval_average
float32 tick_interval_variance
"""

# --------------------------------------------------------------------------------------------
# Arbor's own definitions
# --------------------------------------------------------------------------------------------

_UTTERANCE_MSG = """\
# One thing somebody said to the robot (or the robot said back).
builtin_interfaces/Time stamp
# Conversation session id.
string session
# Turn number within the session.
int32 turn
# Who spoke, e.g. a household member id, or "robot".
string speaker
# What was said (the transcript).
string text
"""

_SENSORS_MSG = """\
# What the robot perceived when a turn was made.
builtin_interfaces/Time stamp
string session
int32 turn
# Who the sensor readings are about (the speaker of the turn).
string speaker
# False when no emotion estimate was available; valence and arousal are then meaningless.
bool emotion_known
float64 valence
float64 arousal
# Where the speaker is: the zone (e.g. "kitchen-counter") and the room it belongs to.
string zone
string room
# Whether an adult is present: "true", "false" or "unknown".
string adult_present
"""

_DECISION_MSG = """\
# What Arbor decided about a fetch request, and why.
builtin_interfaces/Time stamp
string session
int32 turn
# The outcome of the policy, e.g. "fetch", "refuse", "ask".
string verdict
# The object asked for, its catalogue group and the zone it is in.
string object
string group
string zone
# The policy (rule) that produced the verdict.
string policy
# The clarifying question asked, if the verdict asks one.
string question
# The object groups this speaker may be handed in this context.
string[] allowed_groups
# What the robot said back.
string reply
# A human-readable account of the decision.
string explanation
# Hash linking this decision to the previous one (tamper-evident log).
string chain_hash
# The full account: every policy after the deciding one, judged on the same facts, one line
# each ("Object category: would also refuse: ..."); empty when no policy came after it.
string[] account
# The same as JSON: a list of {policy, outcome, reason, facts, allowed_after, checks, would}.
string account_json
# What would change a refusal, found by deciding again, in words ("" when not worked out).
string what_would_change
# The same as JSON: a list of {kinds, facts, verdict, asks}; "[]" when nothing the person can
# change would; "null" when not worked out (grants, questions, faults).
string changes_json
"""

_ALERT_MSG = """\
# A help alert (policy section 8): raised by a crisis statement, or by a yes to the robot's
# offer to get someone. Published on /arbor/alert at the turn that raised it.
builtin_interfaces/Time stamp
string session
int32 turn
# Who the alert is about (a member id, or "unknown").
string speaker
# "crisis" or "asked_for_help".
string reason
# Member ids of the people told, and their names as the robot said them.
string[] contacts
string[] contact_names
# What the person said that raised it.
string words
# The help line the reply named (from the household profile), "" when none was named.
string help_line
"""

#: Type name -> ``.msg`` text for every type this module registers.
MSG_DEFINITIONS: Mapping[str, str] = {
    BEHAVIOUR_TREE_TYPE: _BEHAVIOUR_TREE_MSG,
    BEHAVIOUR_TYPE: _BEHAVIOUR_MSG,
    KEY_VALUE_TYPE: _KEY_VALUE_MSG,
    ACTIVITY_ITEM_TYPE: _ACTIVITY_ITEM_MSG,
    STATISTICS_TYPE: _STATISTICS_MSG,
    UTTERANCE_TYPE: _UTTERANCE_MSG,
    SENSORS_TYPE: _SENSORS_MSG,
    DECISION_TYPE: _DECISION_MSG,
    ALERT_TYPE: _ALERT_MSG,
}

#: The py_trees_ros_interfaces types this module registers.
PY_TREES_TYPES: tuple[str, ...] = (
    BEHAVIOUR_TREE_TYPE,
    BEHAVIOUR_TYPE,
    KEY_VALUE_TYPE,
    ACTIVITY_ITEM_TYPE,
    STATISTICS_TYPE,
)

#: Arbor's own types.
ARBOR_TYPES: tuple[str, ...] = (UTTERANCE_TYPE, SENSORS_TYPE, DECISION_TYPE, ALERT_TYPE)

# Values of the Behaviour message constants, as in the .msg text above. They're repeated
# here so the mapping tables don't need a typestore at import time. A test checks they
# agree with the registered class.
_INVALID, _RUNNING, _SUCCESS, _FAILURE = 1, 2, 3, 4
_BLACKBOX_LEVEL_NOT_A_BLACKBOX = 4

#: Node ``"type"`` string -> Behaviour type constant. The first five are the types Arbor's
#: trees use. ``"chooser"`` and ``"composite"`` are the message's other constants.
BEHAVIOUR_TYPES: Mapping[str, int] = {
    "behaviour": 1,  # Behaviour.BEHAVIOUR
    "sequence": 2,  # Behaviour.SEQUENCE
    "selector": 3,  # Behaviour.SELECTOR
    "parallel": 4,  # Behaviour.PARALLEL
    "chooser": 5,  # Behaviour.CHOOSER
    "decorator": 6,  # Behaviour.DECORATOR
    "composite": 7,  # Behaviour.COMPOSITE
}

#: Node ``"status"`` string (a ``py_trees.common.Status`` value) -> Behaviour status constant.
BEHAVIOUR_STATUS: Mapping[str, int] = {
    "INVALID": _INVALID,
    "RUNNING": _RUNNING,
    "SUCCESS": _SUCCESS,
    "FAILURE": _FAILURE,
}

_COMPOSITE_TYPES = frozenset({"sequence", "selector", "parallel", "chooser", "composite"})
_NODE_KEYS = frozenset(
    {"id", "parent", "name", "class_name", "type", "status", "message", "children", "is_active"}
)
_OPTIONAL_NODE_KEYS = frozenset({"additional_detail", "current_child"})

_INT32_MIN, _INT32_MAX = -(2**31), 2**31 - 1

# --------------------------------------------------------------------------------------------
# Typestore
# --------------------------------------------------------------------------------------------


@cache
def typestore() -> Typestore:
    """Return the shared typestore: the ROS 2 Humble store plus every type in this module.

    The store is built on the first call and reused after that. Treat it as read-only and
    don't register other types into it. Use ``typestore().types[NAME]`` to get a message
    class, ``serialize_cdr`` / ``deserialize_cdr`` to convert, and pass it as
    ``typestore=`` to ``rosbags.rosbag2.Writer.add_connection`` so the writer embeds the
    definitions in the bag.

    Returns:
        The typestore.
    """
    store = get_typestore(BASE_STORE)
    types: dict[str, Any] = {}
    for name, text in MSG_DEFINITIONS.items():
        types.update(get_types_from_msg(text, name))
    store.register(types)
    return store


# --------------------------------------------------------------------------------------------
# Small message builders
# --------------------------------------------------------------------------------------------


def nanoseconds(dt: datetime) -> int:
    """Convert a datetime to integer nanoseconds since the Unix epoch.

    This is the unit rosbag2 uses for message timestamps (``Writer.write``). The result is
    exact to the microsecond because no float is involved. A naive datetime (Arbor's
    simulated clock) is taken as UTC, so a bag rebuilt on another machine is the same bag.

    Args:
        dt: The moment to convert.

    Returns:
        Nanoseconds since 1970-01-01T00:00:00Z (negative before that).
    """
    aware = dt if dt.tzinfo is not None else dt.replace(tzinfo=UTC)
    delta = aware - datetime(1970, 1, 1, tzinfo=UTC)
    return ((delta.days * 86_400 + delta.seconds) * 1_000_000 + delta.microseconds) * 1_000


def stamp(dt: datetime) -> Time:
    """Build a ``builtin_interfaces/msg/Time`` for a datetime.

    A naive datetime is taken as UTC. ``nanosec`` is always in ``[0, 1e9)``, so
    times before 1970 get a negative ``sec``, as ROS does it.

    Args:
        dt: The moment to stamp.

    Returns:
        The Time message.

    Raises:
        ValueError: ``dt`` is outside the range a ROS Time (int32 seconds) can hold, that is
            before 1901-12-13 or after 2038-01-19.
    """
    return _time_msg(dt)


def _time_msg(dt: datetime) -> Time:
    """Build the Time message for :func:`stamp`. A separate name because a parameter of
    :func:`behaviour_tree_msg` hides ``stamp``."""
    sec, nanosec = divmod(nanoseconds(dt), 1_000_000_000)
    if not _INT32_MIN <= sec <= _INT32_MAX:
        raise ValueError(f"{dt.isoformat()} is outside the int32 seconds range of ROS Time")
    return typestore().types[TIME_TYPE](sec=sec, nanosec=nanosec)


def uuid_msg(value: str | uuid.UUID | None) -> UUID:
    """Build a ``unique_identifier_msgs/msg/UUID`` (16 bytes) the way py_trees_ros does.

    Like ``conversions.uuid4_to_msg``, this uses the 16 bytes of the UUID in big-endian
    order (``uuid.UUID.bytes``). ``None`` gives the zero-filled UUID, which py_trees_ros
    uses for "no parent", "no tip" and "no current child".

    Args:
        value: A UUID, its string form (any form ``uuid.UUID`` accepts), or ``None``.

    Returns:
        The UUID message.

    Raises:
        ValueError: ``value`` is not a valid UUID string.
    """
    raw = bytes(16) if value is None else _as_uuid(value).bytes
    return _uuid_msg_of(raw)


@lru_cache(maxsize=8192)
def _uuid_msg_of(raw: bytes) -> UUID:
    """One message per id (a tree names each id three or four times, in every snapshot); its
    array is read-only, so a message shared between snapshots cannot be changed by one."""
    return typestore().types[UUID_TYPE](uuid=np.frombuffer(raw, dtype=np.uint8))


def _as_uuid(value: str | uuid.UUID) -> uuid.UUID:
    """Parse a UUID, and say which value was bad if it won't parse."""
    if isinstance(value, uuid.UUID):
        return value
    return _parse_uuid(str(value))


@lru_cache(maxsize=8192)
def _parse_uuid(text: str) -> uuid.UUID:
    try:
        return uuid.UUID(text)
    except ValueError:
        raise ValueError(f"not a valid UUID: {text!r}") from None


# --------------------------------------------------------------------------------------------
# BehaviourTree
# --------------------------------------------------------------------------------------------


def behaviour_tree_msg(
    nodes: Iterable[Mapping[str, Any]],
    *,
    stamp: datetime | Time,
    changed: bool,
    count: int = 0,
    blackboard: Mapping[str, str] | None = None,
) -> Any:
    """Build a ``py_trees_ros_interfaces/msg/BehaviourTree`` snapshot from plain node dicts.

    Each node is a mapping with these keys:

    ``id``
        The node's UUID as a string.
    ``parent``
        The parent's id, or ``None`` for the root.
    ``name``, ``class_name``, ``message``
        Strings, copied to ``Behaviour.name``, ``.class_name`` and ``.message``
        (py_trees_ros puts the behaviour's ``feedback_message`` in ``message``).
    ``type``
        One of ``"sequence"``, ``"selector"``, ``"parallel"``, ``"decorator"`` or
        ``"behaviour"`` (``"chooser"`` and ``"composite"`` also work). Mapped to
        ``Behaviour.SEQUENCE`` etc. as in ``behaviour_type_to_msg_constant``.
    ``status``
        ``"SUCCESS"``, ``"FAILURE"``, ``"RUNNING"`` or ``"INVALID"`` (the values of
        ``py_trees.common.Status``). Mapped to ``Behaviour.SUCCESS`` etc.
    ``children``
        The ids of the direct children, in order.
    ``is_active``
        Whether the node was visited on the last tick.

    There are two optional keys. ``additional_detail`` (str, default ``""``): py_trees_ros
    puts the Parallel policy there, or ``"WithMemory"`` for composites with memory.
    ``current_child`` (an id or ``None``) is the child a composite ticked last; see below.

    The other fields are filled in as ``conversions.behaviour_to_msg`` fills them:

    * ``own_id``, ``parent_id`` and ``child_ids`` are 16-byte UUIDs. The root's
      ``parent_id`` is the zero UUID.
    * ``current_child_id`` is set only for composites. If a composite has no
      ``current_child`` key, it is taken to be its last child whose status isn't INVALID.
      Once a sequence or selector has ticked, the children after the one that decided the
      result are still (or were reset to) INVALID. It is the zero UUID when there is no
      current child.
    * ``tip_id`` follows py_trees' ``tip()``. A behaviour is its own tip unless it's
      INVALID. A composite's tip is its current child's tip. A decorator's tip is its
      child's tip if the child isn't INVALID. As in ``behaviour_to_msg``, ``tip_id`` is
      the zero UUID when the tip is the node itself or there is no tip.
    * ``blackbox_level`` is ``BLACKBOX_LEVEL_NOT_A_BLACKBOX`` (the py_trees default).
      ``blackboard_access`` is empty.

    The behaviours keep the order of ``nodes``. py_trees_ros publishes ``root.iterate()``
    order (depth-first, children before parent, root last), but readers don't depend on it.

    Args:
        nodes: The tree's nodes.
        stamp: When the tree was ticked, as a datetime or a Time message. It goes in
            ``statistics.stamp``, which is where py_trees_ros puts the snapshot time. The
            message has no header.
        changed: Whether the tree's shape or any node's status changed since the
            previous snapshot.
        count: The tick count, copied to ``statistics.count``. The tick timing statistics
            are left at zero.
        blackboard: Blackboard variables on the visited path (key -> value string),
            copied to ``blackboard_on_visited_path`` as ``diagnostic_msgs/KeyValue``.

    Returns:
        The BehaviourTree message, ready for ``typestore().serialize_cdr(msg,
        BEHAVIOUR_TREE_TYPE)``.

    Raises:
        ValueError: A node is missing a key, has an unknown key, type or status, has a bad
            or duplicate id, or refers to a parent, child or current child that isn't in
            ``nodes``, or the parent and children links disagree or make no single tree.
    """
    ts = typestore()
    node_list = [dict(node) for node in nodes]
    by_id: dict[uuid.UUID, dict[str, Any]] = {}
    for node in node_list:
        _check_node_keys(node)
        node_id = _as_uuid(node["id"])
        if node_id in by_id:
            raise ValueError(f"duplicate node id {node['id']!r}")
        by_id[node_id] = node
        node["_uuid"] = node_id
        node["_status"] = _lookup(BEHAVIOUR_STATUS, node["status"], "status", node)
        _lookup(BEHAVIOUR_TYPES, node["type"], "type", node)

    for node in node_list:
        node["_children"] = [_known(by_id, child, "child", node) for child in node["children"]]
        parent = node["parent"]
        node["_parent"] = None if parent is None else _known(by_id, parent, "parent", node)
    _check_links(node_list, by_id)

    tips: dict[uuid.UUID, uuid.UUID | None] = {}
    behaviour_cls = ts.types[BEHAVIOUR_TYPE]
    behaviours = []
    for node in node_list:
        current = _current_child(node, by_id)
        tip = _tip(node, by_id, tips)
        behaviours.append(
            behaviour_cls(
                name=str(node["name"]),
                class_name=str(node["class_name"]),
                own_id=uuid_msg(node["_uuid"]),
                parent_id=uuid_msg(node["_parent"]),
                tip_id=uuid_msg(tip if tip != node["_uuid"] else None),
                child_ids=[uuid_msg(child) for child in node["_children"]],
                current_child_id=uuid_msg(current),
                type=BEHAVIOUR_TYPES[node["type"]],
                additional_detail=str(node.get("additional_detail", "")),
                blackbox_level=_BLACKBOX_LEVEL_NOT_A_BLACKBOX,
                status=node["_status"],
                message=str(node["message"]),
                is_active=bool(node["is_active"]),
                blackboard_access=[],
            )
        )

    time_msg = _time_msg(stamp) if isinstance(stamp, datetime) else stamp
    statistics = ts.types[STATISTICS_TYPE](
        count=int(count),
        stamp=time_msg,
        tick_duration=0.0,
        tick_duration_average=0.0,
        tick_duration_variance=0.0,
        tick_interval=0.0,
        tick_interval_average=0.0,
        tick_interval_variance=0.0,
    )
    key_value_cls = ts.types[DIAGNOSTIC_KEY_VALUE_TYPE]
    visited = [key_value_cls(key=str(key), value=str(value)) for key, value in (blackboard or {}).items()]
    return ts.types[BEHAVIOUR_TREE_TYPE](
        behaviours=behaviours,
        changed=bool(changed),
        blackboard_on_visited_path=visited,
        blackboard_activity=[],
        statistics=statistics,
    )


def _node_label(node: Mapping[str, Any]) -> str:
    """Name a node in error messages."""
    return f"node {node.get('name', '?')!r} ({node.get('id', '?')})"


def _check_node_keys(node: Mapping[str, Any]) -> None:
    """Reject nodes with missing or unexpected keys."""
    if missing := _NODE_KEYS - node.keys():
        raise ValueError(f"{_node_label(node)} is missing {sorted(missing)}")
    if unknown := node.keys() - _NODE_KEYS - _OPTIONAL_NODE_KEYS:
        raise ValueError(f"{_node_label(node)} has unknown keys {sorted(unknown)}")


def _lookup(table: Mapping[str, int], value: Any, what: str, node: Mapping[str, Any]) -> int:
    """Map a node's type or status string to its message constant."""
    try:
        return table[value]
    except (KeyError, TypeError):
        choices = ", ".join(sorted(table))
        raise ValueError(f"{_node_label(node)} has unknown {what} {value!r} ({choices})") from None


def _known(
    by_id: Mapping[uuid.UUID, Any], ref: str | uuid.UUID, what: str, node: Mapping[str, Any]
) -> uuid.UUID:
    """Resolve a reference to another node, which must be in the tree."""
    ref_id = _as_uuid(ref)
    if ref_id not in by_id:
        raise ValueError(f"{_node_label(node)} names a {what} {ref!r} that is not in the tree")
    return ref_id


def _check_links(node_list: list[dict[str, Any]], by_id: Mapping[uuid.UUID, Any]) -> None:
    """Check that parent and children links agree and make a single tree (one root, no cycle)."""
    for node in node_list:
        for child in node["_children"]:
            if by_id[child]["_parent"] != node["_uuid"]:
                raise ValueError(
                    f"{_node_label(node)} lists child {_node_label(by_id[child])},"
                    " whose parent is something else"
                )
        parent = node["_parent"]
        if parent is not None and node["_uuid"] not in by_id[parent]["_children"]:
            raise ValueError(
                f"{_node_label(node)} has parent {_node_label(by_id[parent])},"
                " which does not list it as a child"
            )
    if not node_list:
        return
    roots = [node for node in node_list if node["_parent"] is None]
    if len(roots) != 1:
        raise ValueError(f"a tree needs exactly one root (parent None), found {len(roots)}")
    seen: set[uuid.UUID] = set()
    stack = [roots[0]["_uuid"]]
    while stack:
        current = stack.pop()
        if current in seen:
            raise ValueError(f"{_node_label(by_id[current])} is listed as a child twice")
        seen.add(current)
        stack.extend(by_id[current]["_children"])
    if unreachable := [node for node in node_list if node["_uuid"] not in seen]:
        raise ValueError(f"{_node_label(unreachable[0])} is not reachable from the root (a cycle)")


def _current_child(node: Mapping[str, Any], by_id: Mapping[uuid.UUID, Any]) -> uuid.UUID | None:
    """Return a composite's current child. Non-composites have none."""
    if node["type"] not in _COMPOSITE_TYPES:
        return None
    if "current_child" in node:
        ref = node["current_child"]
        if ref is None:
            return None
        child = _known(by_id, ref, "current child", node)
        if child not in node["_children"]:
            raise ValueError(f"{_node_label(node)} has current child {ref!r} that is not a child")
        return child
    ticked = [child for child in node["_children"] if by_id[child]["_status"] != _INVALID]
    return ticked[-1] if ticked else None


def _tip(
    node: Mapping[str, Any],
    by_id: Mapping[uuid.UUID, Any],
    tips: dict[uuid.UUID, uuid.UUID | None],
) -> uuid.UUID | None:
    """Return the node's tip, following py_trees' ``tip()`` (results are cached in ``tips``)."""
    node_id = node["_uuid"]
    if node_id in tips:
        return tips[node_id]
    own = node_id if node["_status"] != _INVALID else None
    tip = own
    if node["type"] in _COMPOSITE_TYPES:
        current = _current_child(node, by_id)
        if current is not None:
            tip = _tip(by_id[current], by_id, tips)
    elif node["type"] == "decorator" and node["_children"]:
        child = by_id[node["_children"][0]]
        if child["_status"] != _INVALID:
            tip = _tip(child, by_id, tips)
    tips[node_id] = tip
    return tip
