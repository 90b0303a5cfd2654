"""``arbor watch``: a fleet of served robots, seen the way ROS 2 sees them.

A :class:`Watcher` opens a Zenoh client session and follows

* the liveliness tokens ``@ros2_lv/<domain>/**``: a robot is up while its ``arbor`` node's
  ``NN`` token lives (the robot is the node's namespace, ``/`` for none);
* every robot's ``/arbor/decision``, ``/arbor/alert`` and ``/arbor/reply``, read with the
  node's typestore.

It hands each event to a callback as plain data (``{"event": "robot_up", "robot": "/r1", ...}``);
``arbor watch --json`` prints them as JSON lines and the console (:mod:`assistant.watch.app`)
shows them, alerts first. A sample that cannot be read is counted in :attr:`Watcher.unreadable`
and otherwise ignored: a watch never stops for one bad message.
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Callable
from typing import Any

import zenoh

from ..record import bagtypes as bt
from ..serve import wire
from ..serve.node import NODE_NAME, zenoh_config

Event = dict[str, Any]

_WATCHED = {
    bt.TOPIC_DECISION: "decision",
    wire.TOPIC_ALERT: "alert",
    wire.TOPIC_REPLY: "reply",
}


def robot_of(topic: str, name: str) -> str | None:
    """``/r1/arbor/decision`` -> ``/r1`` (``/`` for the root namespace); None if not ``name``."""
    if not topic.endswith(name):
        return None
    return topic[: -len(name)] or "/"


class Watcher:
    """Follows a fleet over Zenoh and reports events to one callback (from Zenoh's threads,
    serialised by a lock)."""

    def __init__(self, *, domain: int = 0, connect: tuple[str, ...] = ("tcp/127.0.0.1:7447",)) -> None:
        self.domain = domain
        self.connect = connect
        self.robots: dict[str, str] = {}
        """Robot (namespace) -> the Zenoh id of the session its node runs in."""
        self.unreadable = 0
        self._session: zenoh.Session | None = None
        self._keep: list[Any] = []
        self._lock = threading.Lock()
        self._emit: Callable[[Event], None] = lambda event: None

    def start(self, emit: Callable[[Event], None]) -> None:
        """Connect and start reporting (robots already up are reported first)."""
        self._emit = emit
        self._session = session = zenoh.open(zenoh_config("client", self.connect))
        # One subscriber for the domain's data (on_sample keeps the watched topics), then the
        # tokens: a robot is reported up only once the router has this session's subscription
        # (it forwards the declaration before it answers the token query).
        self._keep.append(session.declare_subscriber(f"{self.domain}/**", self._on_sample()))
        self._keep.append(
            session.liveliness().declare_subscriber(
                f"@ros2_lv/{self.domain}/**", self._on_token, history=True
            )
        )

    def stop(self) -> None:
        """Stop reporting and close the session."""
        for item in self._keep:
            with contextlib.suppress(Exception):
                item.undeclare()
        if self._session is not None:
            self._session.close()

    def _report(self, event: Event) -> None:
        with self._lock:
            self._emit(event)

    def _on_token(self, sample: zenoh.Sample) -> None:
        token = wire.parse_token(str(sample.key_expr))
        if token is None or token.kind != "NN" or token.node != NODE_NAME:
            return
        robot = token.namespace or "/"
        if sample.kind == zenoh.SampleKind.DELETE:
            self.robots.pop(robot, None)
            self._report({"event": "robot_down", "robot": robot})
        else:
            self.robots[robot] = token.zid
            self._report({"event": "robot_up", "robot": robot, "zid": token.zid})

    def _on_sample(self) -> Callable[[zenoh.Sample], None]:
        ts = wire.typestore()
        expected = {
            name: (wire.dds_type(wire.TOPIC_TYPES[name]), wire.type_hash(wire.TOPIC_TYPES[name]))
            for name in _WATCHED
        }

        def on_sample(sample: zenoh.Sample) -> None:
            key = wire.parse_data_key(str(sample.key_expr))
            if key is None:
                return
            for name, kind in _WATCHED.items():
                robot = robot_of(key.topic, name)
                if robot is None:
                    continue
                if (key.dds_type, key.type_hash) != expected[name]:
                    self.unreadable += 1
                    return
                try:
                    msg = ts.deserialize_cdr(bytes(sample.payload.to_bytes()), wire.TOPIC_TYPES[name])
                except Exception:
                    self.unreadable += 1
                    return
                self._report({"event": kind, "robot": robot, **message_fields(msg)})
                return

        return on_sample


def message_fields(msg: Any) -> Event:
    """A message as plain JSON-able data (its stamp as ``sec.nanosec``)."""
    out: Event = {}
    for name in msg.__dataclass_fields__:
        if name == "__msgtype__":
            continue
        value = getattr(msg, name)
        if name == "stamp":
            value = value.sec + value.nanosec / 1e9
        elif isinstance(value, list | tuple):
            value = [str(v) for v in value]
        out[name] = value
    return out


__all__ = ["Event", "Watcher", "message_fields", "robot_of"]
