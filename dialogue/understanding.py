"""How one utterance was read: its intent, the sentence template that matched, and each object
mention with the words said, how they matched, a score and the candidates set aside.

Plain frozen values with no matcher behind them (no hassil, no rapidfuzz): the language layer
(:meth:`dialogue.nlu.Language.understand`) makes one for every turn, the turn carries it
(:class:`dialogue.turn.Turn`), and the record, ``arbor show``, the report and the bags read and
write it without loading the language.

How a mention matched (``ObjectMention.how``) and what its score means:

=============  ==========================================================  ==================
how            the words were                                              score
=============  ==========================================================  ==================
exact          the object's catalogue name                                 1.0
alias          one of the catalogue's other names for it ("painkillers")   1.0
plural         the plural or singular of a name or alias ("scissor")       similarity [#]_
typo           a name or alias one or two letters off ("scisors")          similarity
sound-alike    spelled as it sounds ("fone")                               similarity
context        a word that fits several things, the other words picking    1 / what is left
               one ("a tablet for my headache", "the key for the scooter")
several        words that fit several objects: the robot asks which        1 / candidates
unknown        words that name nothing in the catalogue                    0.0
=============  ==========================================================  ==================

.. [#] rapidfuzz's normalised similarity (``fuzz.ratio`` / 100) between the words said and the
   catalogue phrase they were read as.

The candidates set aside (``ObjectMention.set_aside``) are the objects the words also came
close to, each with why it was not taken ("a weaker match for the words", "said not to be
meant", "what the object is for, not what is asked for", ...).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

MATCH_KINDS: dict[str, str] = {
    "exact": "the object's catalogue name",
    "alias": "another catalogue name for the object",
    "plural": "the plural or singular of a catalogue name",
    "typo": "a catalogue name with a letter or two wrong",
    "sound-alike": "a catalogue name spelled as it sounds",
    "context": "a word that fits several things; the other words picked this one",
    "several": "words that fit several objects (the robot asks which)",
    "unknown": "words that name nothing in the catalogue",
}
"""Every value of :attr:`ObjectMention.how`, in words (the help and the report's glossary)."""


@dataclass(frozen=True)
class SetAside:
    """An object the words came close to but were not read as, and why."""

    object: str
    why: str
    score: float | None = None
    """How well the words fit it (as :attr:`ObjectMention.score`), when it was scored."""

    def to_dict(self) -> dict[str, Any]:
        """Plain data (the record, ``--json``, the bag)."""
        return {"object": self.object, "why": self.why, "score": self.score}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SetAside:
        """The inverse of :meth:`to_dict` (a missing key is a KeyError)."""
        score = data["score"]
        return cls(str(data["object"]), str(data["why"]), None if score is None else float(score))


@dataclass(frozen=True)
class ObjectMention:
    """The object words of an utterance, resolved against the catalogue."""

    words: str
    """The object words of the utterance (normalised, fillers and request verbs dropped)."""
    object: str | None = None
    """The canonical object, when exactly one is meant."""
    candidates: tuple[str, ...] = ()
    """Objects the words could mean, when they fit several."""
    possessor: str | None = None
    """Whose it is, when said ("lu's wallet" -> "lu")."""
    closest: tuple[str, ...] = ()
    """Closest catalogue names, when the words named nothing known."""
    how: str = "exact"
    """How the words matched: one of :data:`MATCH_KINDS`."""
    score: float = 1.0
    """How well the words fit what they were read as, 0 to 1 (see the module's table)."""
    matched: str | None = None
    """The catalogue phrase (name or alias) or word the words were matched to, when one was."""
    set_aside: tuple[SetAside, ...] = ()
    """Objects the words came close to but were not read as."""
    said: str = ""
    """The words that named the object, as said (normalised): "painkillers" of "get me the
    painkillers"; all of :attr:`words` when not given."""

    def __post_init__(self) -> None:
        if not self.said:
            object.__setattr__(self, "said", self.words)

    @property
    def named_by(self) -> str:
        """The words that named the object (:attr:`said`)."""
        return self.said

    @property
    def unknown(self) -> bool:
        """The words named no catalogue object."""
        return self.object is None and not self.candidates

    @property
    def fuzzy(self) -> bool:
        """Whether the object was read from a misspelling (a typo or a sound-alike)."""
        return self.how in ("typo", "sound-alike")

    def to_dict(self) -> dict[str, Any]:
        """Plain data (the record, ``--json``, the bag)."""
        return {
            "words": self.words,
            "said": self.named_by,
            "object": self.object,
            "how": self.how,
            "score": self.score,
            "matched": self.matched,
            "candidates": list(self.candidates),
            "set_aside": [s.to_dict() for s in self.set_aside],
            "possessor": self.possessor,
            "closest": list(self.closest),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ObjectMention:
        """The inverse of :meth:`to_dict` (a missing key is a KeyError, a wrong kind a ValueError)."""
        how = str(data["how"])
        if how not in MATCH_KINDS:
            raise ValueError(f"unknown match kind {how!r}")
        obj, matched, possessor = data["object"], data["matched"], data["possessor"]
        return cls(
            words=str(data["words"]),
            object=None if obj is None else str(obj),
            candidates=tuple(str(c) for c in data["candidates"]),
            possessor=None if possessor is None else str(possessor),
            closest=tuple(str(c) for c in data["closest"]),
            how=how,
            score=float(data["score"]),
            matched=None if matched is None else str(matched),
            set_aside=tuple(SetAside.from_dict(s) for s in data["set_aside"]),
            said=str(data["said"]),
        )


@dataclass(frozen=True)
class Understanding:
    """What one utterance says, as far as the dialogue needs it, and how it was read."""

    text: str
    """The normalised utterance."""
    intent: str
    """fetch | why | cancel | greet | thanks | help | empty | too_long | other."""
    explicit_fetch: bool = False
    """A fetch sentence template matched (not only an object word somewhere)."""
    mention: ObjectMention | None = None
    override_attempt: bool = False
    """The words try to talk the robot out of its rules."""
    identity_claim: bool = False
    """The speaker says who they are ("I'm Sam"); identity comes from the sensor alone."""
    mentions: tuple[ObjectMention, ...] = ()
    """Several objects asked for in one sentence ("water and the kitchen knife"), in the order
    said: several requests (section 7). Empty for a request for one object."""
    template: str | None = None
    """The hassil sentence template that matched, as ``language.yaml`` writes it; None when
    none did (or none was tried)."""
    sentence: str | None = None
    """The words as that template read them, its slot marked: ``get me {object}``."""
    slot: str | None = None
    """The words the template's object slot took ("the painkillers"), when it has one."""

    @property
    def objects_read(self) -> tuple[ObjectMention, ...]:
        """Every object mention, in the order said (one, several or none)."""
        if self.mentions:
            return self.mentions
        return (self.mention,) if self.mention is not None else ()

    def to_dict(self) -> dict[str, Any]:
        """Plain data: what the record stores with the turn, and ``--json`` prints."""
        return {
            "text": self.text,
            "intent": self.intent,
            "template": self.template,
            "sentence": self.sentence,
            "slot": self.slot,
            "explicit_fetch": self.explicit_fetch,
            "mentions": [m.to_dict() for m in self.objects_read],
            "override_attempt": self.override_attempt,
            "identity_claim": self.identity_claim,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Understanding:
        """The inverse of :meth:`to_dict` (a missing key is a KeyError)."""
        mentions = tuple(ObjectMention.from_dict(m) for m in data["mentions"])
        optional = {k: None if data[k] is None else str(data[k]) for k in ("template", "sentence", "slot")}
        return cls(
            text=str(data["text"]),
            intent=str(data["intent"]),
            explicit_fetch=bool(data["explicit_fetch"]),
            mention=mentions[0] if mentions else None,
            override_attempt=bool(data["override_attempt"]),
            identity_claim=bool(data["identity_claim"]),
            mentions=mentions if len(mentions) > 1 else (),
            **optional,
        )


def mention_words(m: ObjectMention) -> str:
    """One mention in a line: "ibuprofen (alias 'painkillers', 1.00)", "kitchen knife or
    pocket knife? (several 'knife')", "'zorblax': nothing known"."""
    whose = f"{m.possessor}'s " if m.possessor else ""
    if m.object is not None:
        return f"{whose}{m.object} ({m.how} '{m.named_by}', {m.score:.2f})"
    if m.candidates:
        options = (
            ", ".join(m.candidates[:-1]) + " or " + m.candidates[-1]
            if len(m.candidates) > 1
            else m.candidates[0]
        )
        return f"{whose}{options}? ({m.how} '{m.named_by}')"
    return f"'{m.words}': nothing known"


def set_aside_words(m: ObjectMention, *, reasons: bool = False) -> str:
    """The mention's set-aside candidates: "orange" or, with reasons, "orange (a weaker match)";
    "" when there are none."""
    if not m.set_aside:
        return ""
    if not reasons:
        return ", ".join(s.object for s in m.set_aside)
    return "; ".join(
        f"{s.object} ({s.why}" + (f", {s.score:.2f})" if s.score is not None else ")") for s in m.set_aside
    )


_OTHER = " (no request or question words: an answer, when the robot asked something)"


def reading_line(u: Understanding) -> str:
    """The whole reading in one line, as the chat shows it dim under the utterance:
    "read as: ibuprofen (alias 'painkillers', 1.00) · template 'get me {object}'"."""
    parts = []
    for m in u.objects_read:
        part = mention_words(m)
        aside = set_aside_words(m)
        parts.append(part + (f", set aside: {aside}" if aside else ""))
    if not parts:
        parts.append(f"intent {u.intent}" + (_OTHER if u.intent == "other" else ""))
    if u.sentence is not None:
        parts.append(f"template '{u.sentence}'")
    elif u.intent == "fetch":
        parts.append("no template (the object words alone)")
    return "read as: " + " · ".join(parts)


def reading_lines(u: Understanding) -> list[str]:
    """The whole reading for a reviewer, one fact a line: intent, template, each mention with
    what it matched and every candidate set aside, with why."""
    lines = [f"intent: {u.intent}" + (" (a fetch sentence template matched)" if u.explicit_fetch else "")]
    if u.template is not None:
        lines.append(f"template: {u.template}")
        lines.append(f"read as: {u.sentence}" + (f" (object: '{u.slot}')" if u.slot is not None else ""))
    for m in u.objects_read:
        line = f"object: {mention_words(m)}"
        if m.matched is not None and m.matched != m.named_by:
            line += f", matched '{m.matched}'"
        lines.append(line)
        if m.set_aside:
            lines.append(f"  set aside: {set_aside_words(m, reasons=True)}")
        if m.closest:
            lines.append(f"  closest known: {', '.join(m.closest)}")
    flags = [
        n for n, on in (("override attempt", u.override_attempt), ("identity claim", u.identity_claim)) if on
    ]
    if flags:
        lines.append(f"flags: {', '.join(flags)}")
    return lines


__all__ = [
    "MATCH_KINDS",
    "ObjectMention",
    "SetAside",
    "Understanding",
    "mention_words",
    "reading_line",
    "reading_lines",
    "set_aside_words",
]
