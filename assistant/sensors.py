"""Reading the robot's sensors from words: who speaks, the emotion, the room, an adult present.

One home for turning what a tester types (``arbor decide --emotion furious``, the chat's
``/feel -0.6 0.8``, a transcript's ``sense:`` turn, ``arbor listen --speaker lu``) into sensor
values. Every function raises :class:`~assistant.errors.InputError` with a message that names
the value and the choices; each caller wraps that in its own error (a usage error, a chat
command error, a transcript error that names the file and line).

    >>> parse_adult("yes"), parse_adult("unknown")
    (True, None)
    >>> parse_reading(-0.6, 0.8)
    (-0.6, 0.8)
"""

from __future__ import annotations

from datetime import datetime

from policy.catalogue import ROOMS, normalise_room
from policy.emotion import EmotionGrid, NamedEmotion
from policy.household import UNKNOWN, Household
from policy.memory import clock_problem

from .errors import InputError

NO_VALUE_WORDS = frozenset({"none", "unknown", "off", "clear", "-"})
"""Words that clear a sensor (no reading)."""

ADULT_WORDS: dict[str, bool | None] = {
    "yes": True,
    "y": True,
    "true": True,
    "present": True,
    "no": False,
    "n": False,
    "false": False,
    "absent": False,
    "unknown": None,
    "?": None,
    "1": True,
    "0": False,
}
"""What ``--adult-present``, ``/adult`` and a transcript accept, and what each means."""


def parse_speaker(household: Household, word: str) -> str:
    """A member id (by id or name, any case) or ``unknown``."""
    wanted = " ".join(word.lower().split())
    members = ", ".join(m.id for m in household.members) + ", or unknown"
    if not wanted:
        raise InputError(f"say who is speaking (members: {members})")
    if wanted == UNKNOWN:
        return UNKNOWN
    for m in household.members:
        if wanted in (m.id.lower(), m.name.lower()):
            return m.id
    raise InputError(f"no member {word.strip()!r} (members: {members})")


def parse_emotion(grid: EmotionGrid, name: str, *, or_else: str = "") -> NamedEmotion | None:
    """A named emotion of the grid; None for a word that clears the reading. ``or_else`` ends
    the message for a name nothing knows (what else the caller takes, e.g. "or give V A")."""
    if name.strip().lower() in NO_VALUE_WORDS:
        return None
    named = grid.named(name)
    if named is None:
        names = ", ".join(sorted(grid.emotions))
        raise InputError(
            f"no named emotion {name!r} (named emotions: {names}{'; ' + or_else if or_else else ''})"
        )
    return named


def parse_reading(valence: float | None, arousal: float | None) -> tuple[float, float] | None:
    """A (valence, arousal) reading, both in [-1, 1]; None when neither is given."""
    if valence is None and arousal is None:
        return None
    if valence is None or arousal is None:
        raise InputError("valence and arousal go together")
    if not (-1 <= valence <= 1 and -1 <= arousal <= 1):
        raise InputError("valence and arousal must be between -1 and 1")
    return float(valence), float(arousal)


def parse_feeling(grid: EmotionGrid, text: str) -> tuple[float | None, float | None, str | None]:
    """``NAME``, ``V A`` (or ``V,A``) or ``none``: valence, arousal and the emotion's name."""
    parts = text.replace(",", " ").split()
    if not parts:
        names = ", ".join(sorted(grid.emotions))
        raise InputError(f"give a named emotion ({names}), valence and arousal, or none")
    if len(parts) == 1 and parts[0].lower() in NO_VALUE_WORDS:
        return None, None, None
    if len(parts) == 2:
        try:
            valence, arousal = float(parts[0]), float(parts[1])
        except ValueError:
            pass
        else:
            reading = parse_reading(valence, arousal)
            assert reading is not None
            return reading[0], reading[1], None
    named = parse_emotion(grid, " ".join(parts), or_else="or give V A")
    if named is None:
        return None, None, None
    return named.valence, named.arousal, named.name


def parse_room(word: str) -> str | None:
    """A room of the house (normalised, "Living Room" -> "living room"); None clears it."""
    rooms = ", ".join(sorted(ROOMS))
    if not word.strip():
        raise InputError(f"say which room ({rooms}, or none)")
    if word.strip().lower() in NO_VALUE_WORDS:
        return None
    room = normalise_room(word)
    if room not in ROOMS:
        raise InputError(f"no room {word.strip()!r} (rooms: {rooms}, or none)")
    return room


def parse_adult(word: str) -> bool | None:
    """Whether an adult is present: yes, no or unknown (and their short forms)."""
    wanted = word.strip().lower()
    if wanted not in ADULT_WORDS:
        raise InputError("say yes, no or unknown")
    return ADULT_WORDS[wanted]


def parse_allergies(text: str) -> frozenset[str]:
    """The requester's answer about allergies: ``none``, or a list like ``peanuts,milk``."""
    words = text.strip().lower()
    if words in ("none", "no", ""):
        return frozenset()
    return frozenset(a.strip() for a in words.split(",") if a.strip())


def parse_time(text: str) -> datetime:
    """An ISO time like ``2026-03-01T18:00``, within the clocks a request may carry
    (:func:`policy.memory.clock_problem`: far from datetime's limits, so a cool-down before or
    after it is always a time)."""
    try:
        when = datetime.fromisoformat(text)
    except ValueError as exc:
        raise InputError(f"{text!r} is not a time like 2026-03-01T18:00") from exc
    problem = clock_problem(when)
    if problem:
        raise InputError(problem)
    return when


__all__ = [
    "ADULT_WORDS",
    "NO_VALUE_WORDS",
    "parse_adult",
    "parse_allergies",
    "parse_emotion",
    "parse_feeling",
    "parse_reading",
    "parse_room",
    "parse_speaker",
    "parse_time",
]
