"""Transcripts: load, validate and save (``../shared/spec/transcript.md``).

A transcript is a conversation turn by turn with the simulated sensors and clock, and
optionally what each robot turn is expected to do. Loading validates every key; an error
names the file, the line and the key (``ProfileError``; the CLI exits 2 on it).

Example::

    >>> t = load_transcript("transcripts/01_angry_adult_kitchen_knife.yaml")   # doctest: +SKIP
    >>> t.name, len(t.turns)                                                    # doctest: +SKIP
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import date, datetime, timedelta
from pathlib import Path
from typing import Any

import yaml

from policy.config import Profiles
from policy.decision import POLICIES, QUESTIONS
from policy.household import ALL_GROUPS, Household
from policy.memory import LATEST_CLOCK, clock_problem, exact_duration, parse_duration
from policy.schema import Fields, LineDict, ProfileError, file_exists, load_yaml_file, load_yaml_text

from ..errors import InputError
from ..sensors import parse_emotion, parse_room, parse_speaker

DEFAULT_START = datetime(2026, 1, 1, 12, 0, 0)
DECISIONS = ("grant", "deny", "ask", "none")
SENSE_KEYS = ("speaker", "emotion", "valence", "arousal", "room", "adult_present")


@dataclass(frozen=True)
class Expect:
    """What a robot turn is expected to do; every key given is checked."""

    decision: str | None = None
    object: str | None = None
    policy: str | None = None
    asks: str | None = None
    allowed_groups: tuple[str, ...] | None = None
    reply_contains: tuple[str, ...] = ()
    reply_not_contains: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """The keys that are set, in the spec's order."""
        out: dict[str, Any] = {}
        for key in ("decision", "object", "policy", "asks"):
            value = getattr(self, key)
            if value is not None:
                out[key] = value
        if self.allowed_groups is not None:
            out["allowed_groups"] = list(self.allowed_groups)
        if self.reply_contains:
            out["reply_contains"] = list(self.reply_contains)
        if self.reply_not_contains:
            out["reply_not_contains"] = list(self.reply_not_contains)
        return out


@dataclass(frozen=True)
class SenseTurn:
    """New sensor readings; each value stays until changed.

    ``changes`` holds the keys given, in order: speaker, room, adult_present, and the emotion
    reading as ``emotion`` (a name) or ``valence``/``arousal``: the last given wins.
    """

    changes: tuple[tuple[str, Any], ...]
    line: int = 0


@dataclass(frozen=True)
class UserTurn:
    """Something the person says, and what the robot should do."""

    text: str
    expect: Expect | None = None
    line: int = 0


@dataclass(frozen=True)
class WaitTurn:
    """The simulated clock moves on."""

    duration: timedelta
    line: int = 0


ScriptStep = SenseTurn | UserTurn | WaitTurn
"""One step of a transcript: a sensor change, a line said, or a wait (not a dialogue ``Turn``)."""


@dataclass(frozen=True)
class Transcript:
    """A validated transcript."""

    name: str
    household: Household
    household_ref: Any
    """As written: a profile name, a path, or the inline mapping."""
    start: datetime
    turns: tuple[ScriptStep, ...]
    source: str = "<inline>"
    meta: dict[str, Any] = field(default_factory=dict)


def _datetime(value: Any, fields: Fields, key: str) -> datetime:
    when = _parse_datetime(value, fields, key)
    problem = clock_problem(when)
    if problem:
        raise fields.error(key, problem)
    return when


def _parse_datetime(value: Any, fields: Fields, key: str) -> datetime:
    try:
        if isinstance(value, datetime):
            return value if value.tzinfo is None else value.astimezone().replace(tzinfo=None)
        if isinstance(value, date):
            return datetime(value.year, value.month, value.day)
        if isinstance(value, str):
            parsed = datetime.fromisoformat(value.strip())
            return parsed if parsed.tzinfo is None else parsed.astimezone().replace(tzinfo=None)
    except (ValueError, OverflowError, OSError) as exc:
        raise fields.error(key, f"{str(value)[:40]!r} is not a time like 2026-03-01T18:00:00") from exc
    raise fields.error(key, "must be a time like 2026-03-01T18:00:00")


def _strings(value: Any, fields: Fields, key: str) -> tuple[str, ...]:
    if isinstance(value, str):
        return (value,)
    if isinstance(value, list) and all(isinstance(v, str) for v in value):
        return tuple(value)
    raise fields.error(key, "must be a string or a list of strings")


def _parse_expect(data: Any, where: str, source: str, profiles: Profiles) -> Expect:
    f = Fields(data, where, source=source)

    def one_of(options: tuple[str, ...]):
        return lambda v: None if v in options else f"must be one of {', '.join(options)}"

    decision = f.get("decision", str, check=one_of(DECISIONS))
    obj = f.get("object", str)
    if obj is not None and obj not in profiles.catalogue.objects:
        known = profiles.catalogue.get(obj)
        hint = f" (its canonical name is {known.name!r})" if known else ""
        raise f.error("object", f"{obj!r} is not a canonical catalogue name{hint}")
    policy = f.get("policy", str, check=one_of(POLICIES))
    asks = f.get("asks", str, check=one_of(QUESTIONS))
    allowed = None
    if f.has("allowed_groups"):
        groups = f.get("allowed_groups", list, required=True)
        allowed = tuple(str(g).upper() for g in groups)
        bad = [g for g in allowed if g not in ALL_GROUPS]
        if bad:
            raise f.error("allowed_groups", f"unknown group code {bad[0]!r}")
    contains = _strings(data["reply_contains"], f, "reply_contains") if f.has("reply_contains") else ()
    not_contains = (
        _strings(data["reply_not_contains"], f, "reply_not_contains") if f.has("reply_not_contains") else ()
    )
    f.done()
    return Expect(decision, obj, policy, asks, allowed, contains, not_contains)


def _parse_sense(data: Any, where: str, source: str, profiles: Profiles, household: Household) -> tuple:
    f = Fields(data, where, source=source)
    changes: list[tuple[str, Any]] = []
    for key in list(data):
        if key not in SENSE_KEYS:
            raise f.error(key, f"unknown sensor; sensors are {', '.join(SENSE_KEYS)}")
        f.has(key)
        value = data[key]
        try:
            if key == "speaker":
                changes.append((key, parse_speaker(household, f.get(key, str, required=True))))
            elif key == "emotion":
                named = None if value is None else parse_emotion(profiles.emotions, f.get(key, str))
                changes.append((key, named.name if named is not None else None))
            elif key in ("valence", "arousal"):
                number = f.get(
                    key,
                    float,
                    required=True,
                    check=lambda v: None if -1 <= v <= 1 else "must be between -1 and 1",
                )
                changes.append((key, float(number)))
            elif key == "room":
                changes.append((key, None if value is None else parse_room(f.get(key, str))))
            elif key == "adult_present":
                if value is None or value == "unknown":
                    changes.append((key, None))
                else:
                    changes.append((key, f.get(key, bool, required=True)))
        except InputError as exc:
            raise f.error(key, str(exc)) from exc
    f.done()
    # Each value stays until changed: valence alone keeps the arousal it had (a half reading,
    # judged by the most severe zone the known axis allows, if there was none).
    return tuple(changes)


def parse_transcript(data: Any, source: str, profiles: Profiles) -> Transcript:
    """Validate transcript data; errors name the file, the line and the key."""
    if data is None:
        raise ProfileError(source, None, "", "the file is empty")
    f = Fields(data, "", source=source)
    name = f.get(
        "name", str, required=True, check=lambda n: "must be one line" if "\n" in n.strip() else None
    )
    household_ref = f.get("household", (str, dict), required=True)
    try:
        if isinstance(household_ref, dict):
            household = profiles.household_from_mapping(household_ref, source)
        else:
            ref = Path(household_ref)
            beside = Path(source).parent / ref
            if ref.suffix in (".yaml", ".yml") and file_exists(beside):
                household = profiles.household(beside)
            else:
                household = profiles.household(household_ref)
    except ProfileError as exc:
        if exc.source == str(household_ref):
            raise f.error("household", exc.problem) from exc
        raise
    start = (
        _datetime(data["start"], f, "start")
        if f.has("start") and data["start"] is not None
        else DEFAULT_START
    )
    turns: list[ScriptStep] = []
    clock = start
    for _i, item, where in f.items("turns", required=True):
        if not isinstance(item, dict):
            raise ProfileError(source, getattr(data["turns"], "line", None), where, "must be a mapping")
        kinds = [k for k in ("sense", "user", "wait") if k in item]
        line = item.line if isinstance(item, LineDict) else 0
        if len(kinds) != 1:
            raise ProfileError(source, line, where, "must have exactly one of sense, user or wait")
        tf = Fields(item, where, source=source)
        kind = kinds[0]
        if kind == "sense":
            tf.get("sense", dict, required=True)
            turns.append(
                SenseTurn(_parse_sense(item["sense"], f"{where}.sense", source, profiles, household), line)
            )
        elif kind == "user":
            text = tf.get("user", str, required=True)
            expect = None
            if tf.has("expect") and item["expect"] is not None:
                expect = _parse_expect(item["expect"], f"{where}.expect", source, profiles)
            turns.append(UserTurn(text, expect, line))
        else:
            value = tf.get("wait", (str, int), required=True)
            try:
                duration = parse_duration(f"{value}s" if isinstance(value, int) else value)
            except ValueError as exc:
                raise tf.error("wait", str(exc)) from exc
            clock += duration
            if clock >= LATEST_CLOCK:
                raise tf.error("wait", f"the clock would pass {LATEST_CLOCK.date()}, the latest it may show")
            turns.append(WaitTurn(duration, line))
        tf.done()
    meta = f.get("meta", dict, default={})
    f.done()
    return Transcript(name.strip(), household, household_ref, start, tuple(turns), source, dict(meta))


def load_transcript(path: str | Path, profiles: Profiles) -> Transcript:
    """Load and validate one transcript file."""
    path = Path(path)
    return parse_transcript(load_yaml_file(path), str(path), profiles)


def transcript_files(paths: list[str | Path]) -> list[Path]:
    """Files named, and the ``*.yaml`` / ``*.yml`` files in folders named, sorted per folder."""
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            out.extend(sorted(x for x in p.rglob("*") if x.suffix in (".yaml", ".yml") and x.is_file()))
        else:
            out.append(p)
    return out


# --- saving ------------------------------------------------------------------------------


def transcript_to_dict(t: Transcript) -> dict[str, Any]:
    """The transcript as plain data in the spec's key order."""
    turns: list[dict[str, Any]] = []
    for turn in t.turns:
        if isinstance(turn, SenseTurn):
            turns.append({"sense": dict(turn.changes)})
        elif isinstance(turn, WaitTurn):
            turns.append({"wait": exact_duration(turn.duration)})
        else:
            item: dict[str, Any] = {"user": turn.text}
            if turn.expect is not None and turn.expect.to_dict():
                item["expect"] = turn.expect.to_dict()
            turns.append(item)
    out: dict[str, Any] = {"name": t.name, "household": _plain(t.household_ref), "start": t.start.isoformat()}
    out["turns"] = turns
    if t.meta:
        out["meta"] = _plain(t.meta)
    return out


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


def dump_transcript(t: Transcript) -> str:
    """YAML text of a transcript (re-loads to the same transcript)."""
    text = yaml.safe_dump(transcript_to_dict(t), sort_keys=False, allow_unicode=True, width=100)
    return text


def reload(text: str, source: str, profiles: Profiles) -> Transcript:
    """Parse YAML text as a transcript (used to check a saved file round-trips)."""
    return parse_transcript(load_yaml_text(text, source), source, profiles)
