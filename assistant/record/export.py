"""A stored session as a transcript that ``arbor replay`` passes on.

Sensor changes become ``sense`` turns, clock gaps ``wait`` turns, and every user turn carries
the expectations of what actually happened. Replay starts from an empty memory, so a session
that began with cool-downs still running (from an earlier session) gets a short prelude that
re-creates them: the same requester asks for the same object at the clock the timer started,
then says "never mind" (a timer starts whether the request is granted, denied or cancelled).
"""

from __future__ import annotations

from datetime import datetime
from typing import Any

from dialogue.turn import Sensors
from policy.config import Profiles
from policy.household import Household

from ..scenarios.transcript import Expect, ScriptStep, SenseTurn, Transcript, UserTurn, WaitTurn
from .sessions import SessionRecord


def session_household(record: SessionRecord, profiles: Profiles) -> Household:
    """The session's household as recorded: the profile it named, or the household written
    into it (raises ProfileError or OSError when that cannot be read any more)."""
    ref = record.household_ref
    if isinstance(ref, dict):
        return profiles.household_from_mapping(ref, f"session {record.id}")
    return profiles.household(ref)


def _sense_changes(before: Sensors | None, now: Sensors) -> tuple[tuple[str, Any], ...]:
    changes: list[tuple[str, Any]] = []
    if before is None or before.speaker != now.speaker:
        changes.append(("speaker", now.speaker))
    emotion_changed = before is None or (before.valence, before.arousal, before.emotion) != (
        now.valence,
        now.arousal,
        now.emotion,
    )
    if emotion_changed:
        if now.emotion:
            changes.append(("emotion", now.emotion))
        elif now.valence is None or now.arousal is None:
            if before is not None:
                changes.append(("emotion", None))
        else:
            changes.append(("valence", now.valence))
            changes.append(("arousal", now.arousal))
    if before is None or before.room != now.room:
        if before is not None or now.room is not None:
            changes.append(("room", now.room))
    if before is None or before.adult_present != now.adult_present:
        if before is not None or now.adult_present is not None:
            changes.append(("adult_present", now.adult_present))
    return tuple(changes)


def _prelude(record: SessionRecord, household: Household) -> tuple[list[ScriptStep], datetime]:
    """Turns that re-create the timers still running when the session started."""
    events = []
    for requester, state in record.memory_at_start.items():
        for timer in (state.danger, state.mind_altering):
            if timer is not None and timer.running(record.clock_start):
                speaker = requester if household.member(requester) is not None else "unknown"
                events.append((timer.started, speaker, timer.object))
    events.sort()
    turns: list[ScriptStep] = []
    if not events:
        return turns, record.clock_start
    start = events[0][0]
    clock = start
    for when, speaker, obj in events:
        if when > clock:
            turns.append(WaitTurn(when - clock))
            clock = when
        turns.append(SenseTurn((("speaker", speaker),)))
        turns.append(UserTurn(obj))
        turns.append(UserTurn("never mind"))
    if record.clock_start > clock:
        turns.append(WaitTurn(record.clock_start - clock))
    return turns, start


def session_transcript(record: SessionRecord, profiles: Profiles, name: str | None = None) -> Transcript:
    """The session as a transcript, with expectations taken from what happened."""
    household = session_household(record, profiles)
    turns, start = _prelude(record, household)
    sensors: Sensors | None = None
    clock = record.clock_start
    for t in record.turns:
        if t.clock > clock:
            turns.append(WaitTurn(t.clock - clock))
            clock = t.clock
        changes = _sense_changes(sensors, t.sensors)
        if changes:
            turns.append(SenseTurn(changes))
        sensors = t.sensors
        d = t.decision
        if d is not None:
            expect = Expect(
                decision=d.verdict.value,
                object=d.object,
                policy=d.policy,
                asks=d.asks,
                allowed_groups=tuple(d.allowed_groups),
            )
        else:
            expect = Expect(decision="none")
        turns.append(UserTurn(t.text, expect))
    title = name or f"Session {record.id} in {record.household}"
    return Transcript(
        name=title,
        household=household,
        household_ref=record.household_ref,
        start=start,
        turns=tuple(turns),
        source=f"session {record.id}",
        meta={
            "session": record.id,
            "exported_from": "arbor session record",
            "started_at": record.started_at,
            **({"record_head": record.record_head} if record.record_head else {}),
        },
    )
