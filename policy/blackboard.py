"""What a decision reads (policy reference, section 1): the caller's :class:`Situation`, and the
blackboard entries the engine writes from it for the tree's behaviours to read.

Keys live under :data:`NAMESPACE`; each behaviour registers the keys it reads and writes on its
own client (:mod:`policy.behaviours`), so the data flow is declared and visible.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime

import py_trees

from .catalogue import normalise_room
from .decision import Verdict
from .household import Household
from .memory import CooldownState
from .rules import StatedUse

NAMESPACE = "/arbor"
STORAGE = py_trees.blackboard.Blackboard.storage
"""The blackboard's storage. Keys are registered on each behaviour's client (so the data
flow is declared and visible), but the hot path reads them straight from the storage: the
client's access checks cost more than the policy logic itself."""


INPUT_KEYS = ("request", "requester", "household", "emotion", "context", "answers", "memory", "clock")
"""The blackboard keys a decision reads (section 1); the engine writes them, gathering reads."""


def _key(name: str) -> str:
    return f"{NAMESPACE}/{name}"


K_REQUEST, K_REQUESTER, K_HOUSEHOLD, K_EMOTION = (
    _key(k) for k in ("request", "requester", "household", "emotion")
)
K_CONTEXT, K_ANSWERS, K_MEMORY, K_CLOCK = (_key(k) for k in ("context", "answers", "memory", "clock"))
K_JUDGEMENT, K_OUTCOME = _key("judgement"), _key("outcome")


@dataclass(frozen=True)
class Situation:
    """Everything the caller knows when it asks for a decision (section 1's blackboard)."""

    household: Household
    requester: str
    """Member id from the identity sensor, or ``unknown``."""
    now: datetime
    """The clock of this tick."""
    object: str | None = None
    """Canonical catalogue name, or None when the words fit no or several objects."""
    candidates: tuple[str, ...] = ()
    """Objects the words could mean, when ambiguous."""
    valence: float | None = None
    arousal: float | None = None
    room: str | None = None
    adult_present: bool | None = None
    intended_use: StatedUse | None = None
    allergies: frozenset[str] | None = None
    """The requester's verbal answer: allergens they have (empty: none)."""
    memory: CooldownState = field(default_factory=CooldownState)
    """The requester's memory as it stood before this request."""
    request_at: datetime | None = None
    """The clock of the request's turn (timers start here); defaults to ``now``."""


@dataclass(frozen=True)
class Request:
    """Blackboard ``request``: what was asked for."""

    object: str | None
    candidates: tuple[str, ...]
    at: datetime


@dataclass(frozen=True)
class Requester:
    """Blackboard ``requester``: who asked (age and relation from the profile)."""

    id: str
    age: int | None
    relation: str | None


@dataclass(frozen=True)
class Emotion:
    """Blackboard ``emotion``: the emotion sensor's reading (None: absent)."""

    valence: float | None
    arousal: float | None


@dataclass(frozen=True)
class Context:
    """Blackboard ``context``: room and adult presence sensors (None: absent)."""

    room: str | None
    adult_present: bool | None


@dataclass(frozen=True)
class KnownAnswers:
    """Blackboard ``answers``: what the requester said in reply to questions (the dialogue's
    :class:`dialogue.nlu.Answers` reads them out of words; this is what the tree is given)."""

    intended_use: StatedUse | None
    allergies: frozenset[str] | None


@dataclass
class Outcome_:
    """Blackboard ``outcome``: what the leaves decided this tick."""

    verdict: Verdict | None = None
    policy: str | None = None
    asks: str | None = None
    ask_about: tuple[str, ...] = ()
    error: str | None = None


def entries(s: Situation) -> dict[str, object]:
    """The blackboard a situation gives, key by key: :data:`INPUT_KEYS` in order, then this
    tick's ``judgement`` (none yet) and ``outcome`` (empty). Allergens are compared in lower
    case, with single spaces."""
    member = s.household.member(s.requester)
    out: dict[str, object] = {
        "request": Request(s.object, tuple(s.candidates), s.request_at or s.now),
        "requester": Requester(
            s.requester, member.age if member else None, member.relation if member else None
        ),
        "household": s.household,
        "emotion": Emotion(s.valence, s.arousal),
        "context": Context(normalise_room(s.room), s.adult_present),
    }
    allergies = s.allergies
    if isinstance(allergies, frozenset | set | list | tuple):
        allergies = frozenset(" ".join(str(a).lower().split()) for a in allergies)
    out["answers"] = KnownAnswers(s.intended_use, allergies)
    out["memory"] = s.memory
    out["clock"] = s.now
    out["judgement"] = None
    out["outcome"] = Outcome_()
    return out
