"""Small message fields: a bag timestamp in nanoseconds, a ROS ``Time`` stamp and a 16-byte
``UUID``, built as ROS and py_trees_ros build them."""

from __future__ import annotations

import uuid
from datetime import UTC, datetime
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from .names import TIME_TYPE, UUID_TYPE
from .registry import typestore

if TYPE_CHECKING:
    from rosbags.typesys.stores.ros2_humble import (
        builtin_interfaces__msg__Time as Time,
    )
    from rosbags.typesys.stores.ros2_humble import (
        unique_identifier_msgs__msg__UUID as UUID,
    )

_INT32_MIN, _INT32_MAX = -(2**31), 2**31 - 1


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
    return ros_time(dt)


def ros_time(dt: datetime) -> Time:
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
    raw = bytes(16) if value is None else as_uuid(value).bytes
    return _uuid_msg_of(raw)


@lru_cache(maxsize=8192)
def _uuid_msg_of(raw: bytes) -> UUID:
    """One message per id (a tree names each id three or four times, in every snapshot); its
    array is read-only, so a message shared between snapshots cannot be changed by one."""
    return typestore().types[UUID_TYPE](uuid=np.frombuffer(raw, dtype=np.uint8))


def as_uuid(value: str | uuid.UUID) -> uuid.UUID:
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
