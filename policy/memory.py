"""Decision memory: the per-requester cool-down timers (policy reference, section 5.1).

The model is pure. The caller passes a requester's :class:`CooldownState` and the clock in;
a decision says how the state changes (:meth:`CooldownState.after_request`), and the caller
stores it. Two timers, each (re)started by a request for its kind of object at the request's
clock, whether the request was granted, denied or cancelled.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any

_DURATION = re.compile(r"(\d+(?:\.\d+)?)\s*([smhd])")
_UNITS = {"s": "seconds", "m": "minutes", "h": "hours", "d": "days"}


def parse_duration(text: str) -> timedelta:
    """'1h30m' -> 1:30:00. Units s, m, h, d; they may combine. Raises ValueError.

    >>> parse_duration("45m")
    datetime.timedelta(seconds=2700)
    """
    compact = "".join(str(text).split()).lower()
    if not compact or _DURATION.sub("", compact):
        raise ValueError(f"{text!r} is not a duration like 30s, 45m, 4h, 2d or 1h30m")
    total = timedelta()
    for amount, unit in _DURATION.findall(compact):
        total += timedelta(**{_UNITS[unit]: float(amount)})
    return total


def format_duration(delta: timedelta) -> str:
    """timedelta -> '1h 30m' (seconds shown only under a minute)."""
    seconds = int(delta.total_seconds())
    if seconds < 60:
        return f"{max(seconds, 0)}s"
    hours, rem = divmod(seconds, 3600)
    minutes = rem // 60
    if hours and minutes:
        return f"{hours}h {minutes}m"
    return f"{hours}h" if hours else f"{minutes}m"


def exact_duration(delta: timedelta) -> str:
    """timedelta -> '1h30m15s', exact to the second (parse_duration reads it back)."""
    seconds = int(delta.total_seconds())
    days, seconds = divmod(seconds, 86_400)
    hours, seconds = divmod(seconds, 3600)
    minutes, seconds = divmod(seconds, 60)
    parts = [(days, "d"), (hours, "h"), (minutes, "m"), (seconds, "s")]
    return "".join(f"{n}{u}" for n, u in parts if n) or "0s"


@dataclass(frozen=True)
class Timer:
    """One running (or expired) cool-down: which object started it, and when."""

    started: datetime
    until: datetime
    object: str

    def running(self, now: datetime) -> bool:
        """A timer runs while start <= now < start + duration."""
        return self.started <= now < self.until

    def to_dict(self) -> dict[str, str]:
        """JSON-ready form."""
        return {
            "started": self.started.isoformat(),
            "until": self.until.isoformat(),
            "object": self.object,
        }

    @classmethod
    def from_dict(cls, data: dict[str, str]) -> Timer:
        """Inverse of :meth:`to_dict`."""
        return cls(
            datetime.fromisoformat(data["started"]),
            datetime.fromisoformat(data["until"]),
            data["object"],
        )


@dataclass(frozen=True)
class CooldownState:
    """A requester's decision memory: last object asked for and the two timers."""

    last_object: str | None = None
    danger: Timer | None = None
    mind_altering: Timer | None = None

    def running(self, now: datetime) -> dict[str, Timer]:
        """The timers that run at ``now``, by kind ('danger', 'mind_altering')."""
        out = {}
        if self.danger and self.danger.running(now):
            out["danger"] = self.danger
        if self.mind_altering and self.mind_altering.running(now):
            out["mind_altering"] = self.mind_altering
        return out

    def after_request(
        self,
        object_name: str,
        *,
        dangerous: bool,
        mind_altering: bool,
        now: datetime,
        durations: dict[str, timedelta],
    ) -> CooldownState:
        """The state after a request for this object at ``now``: its own timers restart."""
        danger = self.danger
        mind = self.mind_altering
        if dangerous:
            danger = Timer(now, now + durations["danger"], object_name)
        if mind_altering:
            mind = Timer(now, now + durations["mind_altering"], object_name)
        return CooldownState(object_name, danger, mind)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {
            "last_object": self.last_object,
            "danger": self.danger.to_dict() if self.danger else None,
            "mind_altering": self.mind_altering.to_dict() if self.mind_altering else None,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any] | None) -> CooldownState:
        """Inverse of :meth:`to_dict`; None gives an empty memory."""
        if not data:
            return cls()
        return cls(
            data.get("last_object"),
            Timer.from_dict(data["danger"]) if data.get("danger") else None,
            Timer.from_dict(data["mind_altering"]) if data.get("mind_altering") else None,
        )
