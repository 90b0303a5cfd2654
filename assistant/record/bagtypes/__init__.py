"""ROS 2 message types for Arbor's decision bags, registered into a ``rosbags`` typestore.

Arbor records every turn of a conversation into a ROS 2 bag (rosbag2, MCAP or SQLite3
storage) without needing a ROS install. This package holds the ``.msg`` definitions those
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
    ...     intent="fetch", template="", sentence="", mentions=[], understanding_json="",
    ... )
    >>> raw = ts.serialize_cdr(msg, UTTERANCE_TYPE)
    >>> ts.deserialize_cdr(raw, UTTERANCE_TYPE).text
    'get me the scissors'


One job a module:

- :mod:`.names`: the topics and the message type names (no rosbags needed);
- :mod:`.py_trees_msgs`: the ``py_trees_ros_interfaces`` definitions, verbatim, with where they
  come from;
- :mod:`.arbor_msgs`: Arbor's own definitions (``arbor_msgs``);
- :mod:`.registry`: the typestore that registers them all (:func:`typestore`);
- :mod:`.fields`: bag timestamps, ``Time`` stamps and ``UUID`` messages;
- :mod:`.tree`: a decision's tree as a ``BehaviourTree`` snapshot (:func:`behaviour_tree_msg`).
"""

from __future__ import annotations

from .arbor_msgs import ARBOR_TYPES
from .fields import nanoseconds, stamp, uuid_msg
from .names import (
    ACTIVITY_ITEM_TYPE,
    ALERT_TYPE,
    BEHAVIOUR_TREE_TYPE,
    BEHAVIOUR_TYPE,
    DECISION_TYPE,
    DIAGNOSTIC_KEY_VALUE_TYPE,
    KEY_VALUE_TYPE,
    SENSORS_TYPE,
    STATISTICS_TYPE,
    TIME_TYPE,
    TOPIC_ALERT,
    TOPIC_DECISION,
    TOPIC_SENSORS,
    TOPIC_TREE,
    TOPIC_TYPES,
    TOPIC_UTTERANCE,
    UTTERANCE_TYPE,
    UUID_TYPE,
)
from .py_trees_msgs import PY_TREES_TYPES
from .registry import BASE_STORE, MSG_DEFINITIONS, typestore
from .tree import BEHAVIOUR_STATUS, BEHAVIOUR_TYPES, behaviour_tree_msg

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
