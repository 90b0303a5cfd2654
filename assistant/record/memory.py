"""The cool-down memory as the record holds it: derived from the chain, its cached copy checked.

The chain derives each requester's memory (the turns' memory changes, then the memory rows,
in chain order: :func:`derive_memories`); the ``memory`` table is a cache of it
(:func:`read_cached_memories`). Where the two disagree (:func:`compare_memories`) the stricter
of the two holds (:func:`stricter`), and :func:`difference` says in plain words how the stored
copy differs.
"""

from __future__ import annotations

import sqlite3
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from policy.memory import CooldownState, Timer

from .errors import INSPECT, RecordUnreadable, decode_json


@dataclass(frozen=True)
class MemoryCheck:
    """The cool-down memory as a chat starts: derived from the chain, checked against the cache."""

    memories: dict[str, CooldownState]
    notes: tuple[str, ...] = ()
    """Plain-words notes, one per requester whose stored copy disagreed (the stricter holds)."""


def _cover(a: Timer | None, b: Timer | None) -> Timer | None:
    if a is None or b is None:
        return a or b
    obj = a.object if a.until >= b.until else b.object
    return Timer(min(a.started, b.started), max(a.until, b.until), obj)


def stricter(a: CooldownState | None, b: CooldownState | None) -> CooldownState:
    """A memory at least as strict as both: each timer covers both copies' spans."""
    if a is None or b is None:
        return a or b or CooldownState()
    return CooldownState(
        a.last_object or b.last_object, _cover(a.danger, b.danger), _cover(a.mind_altering, b.mind_altering)
    )


TIMER_WORDS = {"danger": "dangerous-object", "mind_altering": "mind-altering"}


def difference(derived: CooldownState | None, cached: CooldownState | None) -> str:
    """What differs, in plain words (the stored copy against the record)."""
    if cached is None:
        return "the stored copy was missing"
    if derived is None:
        return "the stored copy holds cool-downs the record never started"
    parts = []
    for kind, words in TIMER_WORDS.items():
        d, c = getattr(derived, kind), getattr(cached, kind)
        if d == c:
            continue
        if c is None:
            parts.append(f"the stored copy had no {words} cool-down")
        elif d is None:
            parts.append(f"the stored copy had a {words} cool-down the record never started")
        elif c.until < d.until or c.started > d.started:
            parts.append(f"the stored copy's {words} cool-down was shorter")
        else:
            parts.append(f"the stored copy's {words} cool-down was longer")
    return "; ".join(parts) or "the stored copy named another last object"


def decode_state(data: Any, where: str, path: Path) -> CooldownState:
    """A stored cool-down memory (naive timers only); anything else is :class:`RecordUnreadable`."""
    try:
        state = CooldownState.from_dict(data)
        for timer in (state.danger, state.mind_altering):
            if timer is not None and (timer.started.tzinfo or timer.until.tzinfo):
                raise ValueError("a timer with a time zone")
        return state
    except (AttributeError, KeyError, TypeError, ValueError) as exc:
        raise RecordUnreadable(
            f"{path}: {where} is not a cool-down memory ({exc}); the record was edited or damaged, {INSPECT}"
        ) from exc


def read_cached_memories(conn: sqlite3.Connection, path: Path, household: str) -> dict[str, CooldownState]:
    """The memory table's copy for the household (a cache of :func:`derive_memories`)."""
    rows = conn.execute("select requester, state from memory where household = ?", [household]).fetchall()
    return {
        r: decode_state(decode_json(s, f"the memory row of {r!r}", path), f"the memory row of {r!r}", path)
        for r, s in rows
    }


def derive_memories(conn: sqlite3.Connection, path: Path, household: str) -> dict[str, CooldownState]:
    """The household's cool-down memory as the chained turns and memory rows make it."""
    rows = conn.execute(
        """
        select t.chain_seq, 'turn', t.id, t.memory_changed from turns t
          join sessions s on s.id = t.session_id
          where s.household = ? and t.memory_changed is not null
        union all
        select e.chain_seq, 'memory', e.id, e.body from events e
          where e.kind = 'memory' and e.household = ?
        order by 1
        """,
        [household, household],
    ).fetchall()
    memories: dict[str, CooldownState] = {}
    for _, kind, row_id, text in rows:
        where = f"{kind} {row_id}"
        data = decode_json(text, where, path)
        states = data.get("states") if kind == "memory" and isinstance(data, dict) else data
        if not isinstance(states, dict):
            raise RecordUnreadable(f"{path}: {where} holds no cool-down states; {INSPECT}")
        for requester, state in states.items():
            memories[requester] = decode_state(state, where, path)
    return memories


def compare_memories(
    conn: sqlite3.Connection, path: Path, household: str
) -> tuple[dict[str, CooldownState], dict[str, CooldownState], list[str]]:
    """The derived memory, the cached copy, and the requesters whose two copies differ (sorted)."""
    derived, cached = derive_memories(conn, path, household), read_cached_memories(conn, path, household)
    merged: dict[str, CooldownState] = {}
    differing: list[str] = []
    for requester in sorted(set(derived) | set(cached)):
        d, c = derived.get(requester), cached.get(requester)
        try:
            merged[requester] = d if d == c else stricter(d, c)
        except TypeError as exc:
            raise RecordUnreadable(f"{path}: the memory row of {requester!r}: {exc}; {INSPECT}") from exc
        if d != c:
            differing.append(requester)
    return derived, cached, differing


def reconcile(
    derived: dict[str, CooldownState], cached: dict[str, CooldownState], differing: list[str]
) -> tuple[MemoryCheck, dict[str, CooldownState]]:
    """The memory a chat starts from where the copies of ``differing`` disagree: the stricter of
    each pair, with a plain-words note for each; and those stricter states (for a memory row)."""
    merged = dict(derived)
    changed: dict[str, CooldownState] = {}
    notes = []
    for requester in differing:
        d, c = derived.get(requester), cached.get(requester)
        merged[requester] = changed[requester] = stricter(d, c)
        notes.append(
            f"The stored cool-down memory of {requester} did not match the record "
            f"({difference(d, c)}); the stricter of the two holds, and this is noted in the record."
        )
    return MemoryCheck(merged, tuple(notes)), changed
