"""The rosbags typestore that knows every type of Arbor's bags: the ROS 2 Humble store plus the
py_trees_ros_interfaces and Arbor definitions."""

from __future__ import annotations

from collections.abc import Mapping
from functools import cache
from typing import TYPE_CHECKING, Any

from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from .arbor_msgs import ARBOR_DEFINITIONS
from .py_trees_msgs import PY_TREES_DEFINITIONS

if TYPE_CHECKING:
    from rosbags.typesys.store import Typestore

#: rosbags store the Arbor types are added to. Humble is the oldest ROS 2 LTS still
#: supported, and its store already has Time, UUID and diagnostic_msgs/KeyValue.
BASE_STORE = Stores.ROS2_HUMBLE

#: Type name -> ``.msg`` text for every type this package registers.
MSG_DEFINITIONS: Mapping[str, str] = {**PY_TREES_DEFINITIONS, **ARBOR_DEFINITIONS}


@cache
def typestore() -> Typestore:
    """Return the shared typestore: the ROS 2 Humble store plus every type of Arbor's bags.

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
