"""A decision's tree as a ``py_trees_ros_interfaces/msg/BehaviourTree`` snapshot
(:func:`behaviour_tree_msg`), its nodes checked to make one tree.

Mapping node dicts to ``Behaviour`` messages follows ``py_trees_ros/conversions.py``
(``behaviour_to_msg``, ``behaviour_type_to_msg_constant``, ``status_enum_to_msg_constant``,
``uuid4_to_msg``) and the ``tip()`` rules of py_trees 2.x. See :func:`behaviour_tree_msg`.
"""

from __future__ import annotations

import uuid
from collections.abc import Iterable, Mapping
from datetime import datetime
from typing import TYPE_CHECKING, Any

from .fields import as_uuid, ros_time, uuid_msg
from .names import BEHAVIOUR_TREE_TYPE, BEHAVIOUR_TYPE, DIAGNOSTIC_KEY_VALUE_TYPE, STATISTICS_TYPE
from .registry import typestore

if TYPE_CHECKING:
    from rosbags.typesys.stores.ros2_humble import (
        builtin_interfaces__msg__Time as Time,
    )

# Values of the Behaviour message constants, as in the .msg text (:mod:`.py_trees_msgs`). They're repeated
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
        node_id = as_uuid(node["id"])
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

    time_msg = ros_time(stamp) if isinstance(stamp, datetime) else stamp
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
    ref_id = as_uuid(ref)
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
