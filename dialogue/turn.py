"""What one turn of a conversation carries in and out: the sensors' readings and what the turn did.

Plain frozen values with no matcher behind them, so the record, exports and bags can read and
write turns without loading the language (hassil, rapidfuzz): ``arbor sessions`` starts fast.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from policy.decision import Decision
from policy.household import UNKNOWN
from policy.memory import CooldownState

from .help import HelpAlert
from .understanding import Understanding


@dataclass(frozen=True)
class Sensors:
    """What the robot's sensors report at a turn (the tester plays them)."""

    speaker: str = UNKNOWN
    """Identity sensor: a member id, or ``unknown``."""
    valence: float | None = None
    arousal: float | None = None
    room: str | None = None
    adult_present: bool | None = None
    emotion: str | None = None
    """The named emotion the reading came from, if any (for transcripts and logs)."""


@dataclass(frozen=True)
class Turn:
    """What one user turn did."""

    text: str
    reply: str
    kind: str
    """request | answer | why | cancel | greet | thanks | help | unknown_object | dropped |
    not_understood | too_long | empty | crisis | help_alert | offer_declined."""
    decision: Decision | None = None
    object: str | None = None
    memory_changed: dict[str, CooldownState] = field(default_factory=dict)
    """Requester -> their memory after this turn, for each memory the turn changed (of every
    request the turn handled)."""
    alert: HelpAlert | None = None
    """A help alert this turn raised (a crisis statement, or a yes to the robot's offer)."""
    earlier: tuple[Turn, ...] = ()
    """The requests this same utterance finished before this one, in order ("water and the
    kitchen knife": the water's decision, then this turn is the knife's)."""
    understanding: Understanding | None = None
    """How the language read the utterance (intent, template, each object mention: how it
    matched, its score, the candidates set aside); None for a turn no words were read for
    (a spoken yes or no to the voice gate's "Did you say ...?")."""


__all__ = ["Sensors", "Turn", "Understanding"]
