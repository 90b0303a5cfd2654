"""The ``py_trees_ros_interfaces`` message definitions, verbatim, so ``/arbor/tree`` snapshots are
real py_trees_ros ``BehaviourTree`` messages, field for field, and open in tools that know them.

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
"""

from __future__ import annotations

from collections.abc import Mapping

from .names import ACTIVITY_ITEM_TYPE, BEHAVIOUR_TREE_TYPE, BEHAVIOUR_TYPE, KEY_VALUE_TYPE, STATISTICS_TYPE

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

#: Type name -> ``.msg`` text of each py_trees_ros_interfaces type Arbor registers.
PY_TREES_DEFINITIONS: Mapping[str, str] = {
    BEHAVIOUR_TREE_TYPE: _BEHAVIOUR_TREE_MSG,
    BEHAVIOUR_TYPE: _BEHAVIOUR_MSG,
    KEY_VALUE_TYPE: _KEY_VALUE_MSG,
    ACTIVITY_ITEM_TYPE: _ACTIVITY_ITEM_MSG,
    STATISTICS_TYPE: _STATISTICS_MSG,
}

#: The py_trees_ros_interfaces types Arbor registers.
PY_TREES_TYPES: tuple[str, ...] = (
    BEHAVIOUR_TREE_TYPE,
    BEHAVIOUR_TYPE,
    KEY_VALUE_TYPE,
    ACTIVITY_ITEM_TYPE,
    STATISTICS_TYPE,
)
