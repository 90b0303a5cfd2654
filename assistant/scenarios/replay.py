"""Replay transcripts against the policy and check every expectation.

Each file replays from a fresh state: an empty decision memory, the transcript's clock, the
shipped catalogue. The engine and the language matcher are built once and shared.

Example::

    >>> replayer = Replayer(load_profiles())                       # doctest: +SKIP
    >>> result = replayer.replay(load_transcript(path, profiles))  # doctest: +SKIP
    >>> result.passed                                              # doctest: +SKIP
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime
from pathlib import Path
from typing import Any

from dialogue.manager import DialogueManager, Sensors
from dialogue.manager import Turn as DialogueTurn
from dialogue.nlu import Language
from policy.config import Profiles
from policy.schema import ProfileError
from policy.tree import PolicyEngine

from ..errors import InputError
from .transcript import (
    Expect,
    SenseTurn,
    Transcript,
    UserTurn,
    WaitTurn,
    load_transcript,
    transcript_files,
)


@dataclass(frozen=True)
class Check:
    """One expectation and whether it held."""

    key: str
    expected: Any
    actual: Any
    ok: bool


@dataclass(frozen=True)
class TurnResult:
    """One user turn as replayed."""

    index: int
    line: int
    user: str
    reply: str
    decision: str
    """grant | deny | ask | none."""
    object: str | None
    policy: str | None
    asks: str | None
    allowed_groups: tuple[str, ...] | None
    clock: datetime
    sensors: Sensors
    checks: tuple[Check, ...] = ()
    turn: DialogueTurn | None = None

    @property
    def passed(self) -> bool:
        """Whether every expectation of this turn held."""
        return all(c.ok for c in self.checks)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {
            "index": self.index,
            "line": self.line,
            "user": self.user,
            "reply": self.reply,
            "decision": self.decision,
            "object": self.object,
            "policy": self.policy,
            "asks": self.asks,
            "allowed_groups": list(self.allowed_groups) if self.allowed_groups is not None else None,
            "clock": self.clock.isoformat(),
            "passed": self.passed,
            "checks": [
                {"key": c.key, "expected": _jsonable(c.expected), "actual": _jsonable(c.actual), "ok": c.ok}
                for c in self.checks
            ],
        }


@dataclass(frozen=True)
class TranscriptResult:
    """A whole transcript as replayed."""

    source: str
    name: str
    turns: tuple[TurnResult, ...] = field(default_factory=tuple)

    @property
    def passed(self) -> bool:
        """Whether every expectation held."""
        return all(t.passed for t in self.turns)

    @property
    def failures(self) -> list[tuple[TurnResult, Check]]:
        """Every failed check with its turn."""
        return [(t, c) for t in self.turns for c in t.checks if not c.ok]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {
            "file": self.source,
            "name": self.name,
            "passed": self.passed,
            "turns": [t.to_dict() for t in self.turns],
        }


def _jsonable(value: Any) -> Any:
    if isinstance(value, tuple):
        return list(value)
    return value


def apply_sense(sensors: Sensors, changes: tuple[tuple[str, Any], ...], profiles: Profiles) -> Sensors:
    """The sensors after a ``sense`` turn: each value given replaces the old one."""
    for key, value in changes:
        if key == "emotion":
            if value is None:
                sensors = replace(sensors, valence=None, arousal=None, emotion=None)
            else:
                named = profiles.emotions.named(value)
                assert named is not None  # validated on load
                sensors = replace(sensors, valence=named.valence, arousal=named.arousal, emotion=named.name)
        elif key == "valence":
            sensors = replace(sensors, valence=value, emotion=None)
        elif key == "arousal":
            sensors = replace(sensors, arousal=value, emotion=None)
        else:
            sensors = replace(sensors, **{key: value})
    return sensors


def check_expectations(expect: Expect | None, turn: DialogueTurn) -> tuple[Check, ...]:
    """Compare one robot turn with what the transcript expects."""
    if expect is None:
        return ()
    d = turn.decision if turn.kind in ("request", "answer") else None
    checks = []
    decision = d.verdict.value if d else "none"
    if expect.decision is not None:
        checks.append(Check("decision", expect.decision, decision, expect.decision == decision))
    if expect.object is not None:
        actual = d.object if d else turn.object
        checks.append(Check("object", expect.object, actual, expect.object == actual))
    if expect.policy is not None:
        actual = d.policy if d else None
        checks.append(Check("policy", expect.policy, actual, expect.policy == actual))
    if expect.asks is not None:
        actual = d.asks if d else None
        checks.append(Check("asks", expect.asks, actual, expect.asks == actual))
    if expect.allowed_groups is not None:
        actual = tuple(d.allowed_groups) if d else ()
        checks.append(
            Check("allowed_groups", expect.allowed_groups, actual, set(expect.allowed_groups) == set(actual))
        )
    reply = turn.reply.lower()
    for part in expect.reply_contains:
        checks.append(Check("reply_contains", part, turn.reply, part.lower() in reply))
    for part in expect.reply_not_contains:
        checks.append(Check("reply_not_contains", part, turn.reply, part.lower() not in reply))
    return tuple(checks)


class Replayer:
    """Replays transcripts; builds the engine and the language matcher once."""

    def __init__(self, profiles: Profiles) -> None:
        self.profiles = profiles
        self.engine = PolicyEngine(profiles)
        self.language = Language.load(profiles.catalogue)

    def manager(self, transcript: Transcript) -> DialogueManager:
        """A fresh dialogue manager for a transcript (empty memory)."""
        return DialogueManager(
            self.profiles, transcript.household, engine=self.engine, language=self.language
        )

    def replay(self, transcript: Transcript) -> TranscriptResult:
        """Replay one transcript from a fresh state."""
        manager = self.manager(transcript)
        sensors = Sensors()
        clock = transcript.start
        results: list[TurnResult] = []
        for index, turn in enumerate(transcript.turns):
            if isinstance(turn, SenseTurn):
                sensors = apply_sense(sensors, turn.changes, self.profiles)
                manager.observe(sensors)  # a new speaker drops the open request
            elif isinstance(turn, WaitTurn):
                clock = clock + turn.duration
            elif isinstance(turn, UserTurn):
                out = manager.handle(turn.text, sensors, clock)
                d = out.decision if out.kind in ("request", "answer") else None
                results.append(
                    TurnResult(
                        index=index,
                        line=turn.line,
                        user=turn.text,
                        reply=out.reply,
                        decision=d.verdict.value if d else "none",
                        object=d.object if d else out.object,
                        policy=d.policy if d else None,
                        asks=d.asks if d else None,
                        allowed_groups=tuple(d.allowed_groups) if d else None,
                        clock=clock,
                        sensors=sensors,
                        checks=check_expectations(turn.expect, out),
                        turn=out,
                    )
                )
        return TranscriptResult(transcript.source, transcript.name, tuple(results))


@dataclass(frozen=True)
class ReplayRun:
    """Replaying a set of files: each valid transcript's result, and each invalid file's error."""

    results: tuple[TranscriptResult, ...]
    invalid: tuple[ProfileError, ...] = ()

    @property
    def passed(self) -> int:
        """How many transcripts held every expectation."""
        return sum(r.passed for r in self.results)

    @property
    def failed(self) -> int:
        """How many transcripts broke an expectation."""
        return len(self.results) - self.passed


def replay_paths(paths: Sequence[str | Path], profiles: Profiles) -> ReplayRun:
    """Replay every transcript in ``paths`` (files or folders of ``*.yaml``).

    An invalid file does not stop the others; it is reported in ``invalid``. Raises
    :class:`~assistant.errors.InputError` when the paths hold no file at all.
    """
    files = transcript_files(list(paths))
    if not files:
        raise InputError("no transcript files found")
    transcripts, invalid = [], []
    for path in files:
        try:
            transcripts.append(load_transcript(path, profiles))
        except ProfileError as exc:
            invalid.append(exc)
    replayer = Replayer(profiles)
    return ReplayRun(tuple(replayer.replay(t) for t in transcripts), tuple(invalid))
