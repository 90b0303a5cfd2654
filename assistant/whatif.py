"""What would the robot do if ...? One decision from plain facts, without a dialogue.

``arbor decide`` is a thin layer over :func:`what_if`; Python callers (tests, notebooks, the
benchmarks) ask the same question directly:

    >>> from policy.config import load_profiles
    >>> d = what_if(load_profiles(), "kitchen knife", speaker="alex", emotion="furious")
    >>> d.verdict.value, d.policy
    ('deny', 'emotional')
"""

from __future__ import annotations

from datetime import datetime, timedelta

from rapidfuzz import fuzz, process

from dialogue.answers import Answers
from dialogue.nlu import Language
from dialogue.understanding import ObjectMention, Understanding
from policy.config import Profiles
from policy.decision import Decision
from policy.memory import CooldownState, Timer, clock_problem
from policy.rules import StatedUse
from policy.tree import PolicyEngine, Situation

from .errors import InputError
from .sensors import parse_emotion, parse_reading, parse_room, parse_speaker


def closest(word: str, choices: list[str], limit: int = 3) -> list[str]:
    """The choices nearest to a mistyped word, best first (for "did you mean ...?")."""
    return [c for c, _, _ in process.extract(word, choices, scorer=fuzz.WRatio, limit=limit)]


def what_if(
    profiles: Profiles,
    object: str,
    *,
    household: str = "demo",
    speaker: str = "unknown",
    emotion: str | None = None,
    valence: float | None = None,
    arousal: float | None = None,
    room: str | None = None,
    adult_present: bool | None = None,
    use: str | None = None,
    allergies: frozenset[str] | None = None,
    since_dangerous: timedelta | None = None,
    since_mind_altering: timedelta | None = None,
    at: datetime | None = None,
) -> Decision:
    """Decide one request from the facts given; what is not given is not known.

    ``object`` is a catalogue name or alias; ``household`` a profile name or a file;
    ``emotion`` a named emotion, or ``valence`` and ``arousal`` in [-1, 1] (not both);
    ``use`` the words the requester gave for what it is for; ``allergies`` their answer
    (empty: none); ``since_*`` how long ago a dangerous or mind-altering object was granted;
    ``at`` the clock (default: now, to the minute). Raises :class:`InputError` for a value
    nothing knows (naming the closest ones) and ``ProfileError`` for an invalid household file.
    """
    home = profiles.household(household)
    obj = profiles.catalogue.get(object)
    if obj is None:
        near = ", ".join(closest(object, list(profiles.catalogue.objects)))
        raise InputError(f"'{object}' is in no catalogue. Closest catalogue names: {near}")
    requester = parse_speaker(home, speaker)
    reading = parse_reading(valence, arousal)
    if emotion is not None:
        if reading is not None:
            raise InputError("give an emotion or a valence and arousal, not both")
        named = parse_emotion(profiles.emotions, emotion)
        reading = (named.valence, named.arousal) if named is not None else None
    now = at if at is not None else datetime.now().replace(second=0, microsecond=0)
    if problem := clock_problem(now):  # so a cool-down counted back from it is a time
        raise InputError(problem)
    durations = profiles.tables.durations
    timers: dict[str, Timer] = {}
    for ago, kind, what in (
        (since_dangerous, "danger", "a dangerous object"),
        (since_mind_altering, "mind_altering", "a mind-altering object"),
    ):
        if ago is not None:
            started = now - ago
            timers[kind] = Timer(started, started + durations[kind], what)
    stated = None
    if use:
        language = Language.load(profiles.catalogue)
        stated = StatedUse(use, Answers(language).intended_use(language.normalise(use), obj))
    situation = Situation(
        household=home,
        requester=requester,
        now=now,
        object=obj.name,
        valence=reading[0] if reading else None,
        arousal=reading[1] if reading else None,
        room=parse_room(room) if room is not None else None,
        adult_present=adult_present,
        intended_use=stated,
        allergies=allergies,
        memory=CooldownState(None, timers.get("danger"), timers.get("mind_altering")),
    )
    return PolicyEngine(profiles).decide(situation)


def object_reading(profiles: Profiles, object: str) -> Understanding:
    """How :func:`what_if` reads its ``object`` words: the catalogue's name for the object or
    one of its aliases, exactly (no sentence, so no template; no typo is read). Raises
    :class:`InputError` for words the catalogue does not name, as :func:`what_if` does."""
    obj = profiles.catalogue.get(object)
    if obj is None:
        near = ", ".join(closest(object, list(profiles.catalogue.objects)))
        raise InputError(f"'{object}' is in no catalogue. Closest catalogue names: {near}")
    words = " ".join(object.lower().split())
    how = "exact" if words == obj.name.lower() else "alias"
    aliases = (a for a in obj.aliases if " ".join(a.lower().split()) == words)
    matched = obj.name if how == "exact" else next(aliases, words)
    mention = ObjectMention(words, obj.name, how=how, score=1.0, matched=matched, said=words)
    return Understanding(words, "fetch", mention=mention)


__all__ = ["closest", "object_reading", "what_if"]
