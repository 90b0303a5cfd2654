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
_UNIT_SECONDS = {"s": 1, "m": 60, "h": 3600, "d": 86_400}

MAX_DURATION = timedelta(days=366)
"""Longest duration read from data or a tester (a cool-down, a transcript's ``wait``)."""
EARLIEST_CLOCK = datetime(1970, 1, 1)
LATEST_CLOCK = datetime(2200, 1, 1)
"""The clocks a request may carry: far from datetime's limits, so ``now + a cool-down`` and
every "later time" an explanation tries are always representable."""


def clock_problem(value: datetime) -> str | None:
    """Why ``value`` cannot be a request's clock, or None when it can."""
    naive = value.replace(tzinfo=None)
    if not EARLIEST_CLOCK <= naive < LATEST_CLOCK:
        return (
            f"{value.isoformat()} is out of range: a clock must be from {EARLIEST_CLOCK.year} "
            f"to {LATEST_CLOCK.year - 1}"
        )
    return None


def later(when: datetime, delta: timedelta) -> datetime:
    """``when + delta``, saturating at datetime's limits (a timer that cannot end runs on)."""
    try:
        return when + delta
    except OverflowError:
        return datetime.max.replace(tzinfo=when.tzinfo) if delta > timedelta() else datetime.min


def parse_duration(text: str) -> timedelta:
    """'1h30m' -> 1:30:00. Units s, m, h, d; they may combine. Raises ValueError.

    >>> parse_duration("45m")
    datetime.timedelta(seconds=2700)
    """
    compact = "".join(str(text).split()).lower()
    shown = repr(text) if len(str(text)) <= 40 else repr(str(text)[:37] + "...")
    if not compact or len(compact) > 1000 or _DURATION.sub("", compact):
        raise ValueError(f"{shown} is not a duration like 30s, 45m, 4h, 2d or 1h30m")
    seconds = sum(float(amount) * _UNIT_SECONDS[unit] for amount, unit in _DURATION.findall(compact))
    if seconds > MAX_DURATION.total_seconds():
        raise ValueError(f"{shown} is too long: a duration is at most {MAX_DURATION.days}d")
    return timedelta(seconds=seconds)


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
            danger = Timer(now, later(now, durations["danger"]), object_name)
        if mind_altering:
            mind = Timer(now, later(now, durations["mind_altering"]), object_name)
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
