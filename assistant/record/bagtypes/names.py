"""The names of Arbor's bag topics and of the message types on them (no rosbags needed)."""

from __future__ import annotations

from collections.abc import Mapping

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
