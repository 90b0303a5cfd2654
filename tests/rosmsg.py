"""Shared by the bag tests: ROS messages as plain data, whichever library decoded them."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np


def plain(value: Any) -> Any:
    """Turn a message from rosbags or mcap_ros2 into plain dicts, lists, bytes and scalars."""
    if isinstance(value, np.ndarray):
        return bytes(value) if value.dtype == np.uint8 else value.tolist()
    if isinstance(value, bytes | bytearray):
        return bytes(value)
    if isinstance(value, list | tuple):
        return [plain(item) for item in value]
    if dataclasses.is_dataclass(value):
        # rosbags' generated dataclasses also list ``__msgtype__`` and the message constants
        # as fields. ROS 2 field names are lower case, constants upper case.
        names = [f.name for f in dataclasses.fields(value)]
        return {n: plain(getattr(value, n)) for n in names if n.islower() and n[0] != "_"}
    if hasattr(value, "__slots__"):
        return {name: plain(getattr(value, name)) for name in value.__slots__}
    return value
