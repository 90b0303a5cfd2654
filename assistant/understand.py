"""How the dialogue reads some words, without deciding anything (``arbor understand``).

A tester who wonders why "bring me the pen knife" asked a question can see what the words
were taken to mean: the intent, whether a fetch sentence template matched and which words
filled its object slot, the object mention (how it matched: exactly, by a typo, or as one of
several candidates) and the catalogue's closest names when nothing matched.

    >>> from policy.config import load_profiles
    >>> r = understand(load_profiles(), "could you grab me the remote")   # doctest: +SKIP
    >>> r.intent, r.mention.object, r.mention.how                          # doctest: +SKIP
    ('fetch', 'tv remote', 'exact')
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from dialogue.answers import Answers
from dialogue.language import household_words
from dialogue.nlu import Language
from dialogue.understanding import ObjectMention
from policy.config import Profiles

from .sensors import parse_speaker


@dataclass(frozen=True)
class MentionReading:
    """The object words of the utterance and what they were resolved to."""

    words: str
    """The words that named it (normalised, fillers dropped)."""
    how: str
    """exact | typo (a fuzzy match) | several (candidates to choose from) | unknown."""
    object: str | None
    """The one object meant, when there is one."""
    candidates: tuple[str, ...]
    """The objects the words could mean, when they fit several."""
    closest: tuple[str, ...]
    """The closest everyday catalogue names, when the words named nothing known."""
    possessor: str | None
    """Whose it is, when said ("lu's wallet")."""


@dataclass(frozen=True)
class Reading:
    """How the dialogue reads one utterance (no decision, no state)."""

    said: str
    """The words as given."""
    text: str
    """The normalised words the matcher saw."""
    speaker: str
    intent: str
    """fetch | why | cancel | greet | thanks | help | empty | too_long | other."""
    explicit_fetch: bool
    """Whether a fetch sentence template matched (not only an object word somewhere)."""
    template_object: str | None
    """The words a fetch template's object slot took, when one matched."""
    mention: MentionReading | None
    override_attempt: bool
    """The words try to talk the robot out of its rules."""
    identity_claim: bool
    """The speaker says who they are (identity comes from the sensor alone)."""
    crisis: bool
    """The words say the speaker may hurt themselves (nothing is fetched)."""
    harmful: bool
    """The words say the object is meant to hurt someone."""

    def to_dict(self) -> dict[str, Any]:
        """Plain data for ``arbor understand --json``."""
        return asdict(self)


def _mention(m: ObjectMention) -> MentionReading:
    if m.object is not None:
        how = "typo" if m.fuzzy else "exact"
    elif m.candidates:
        how = "several"
    else:
        how = "unknown"
    return MentionReading(m.words, how, m.object, m.candidates, m.closest, m.possessor)


def understand(
    profiles: Profiles, text: str, *, household: str = "demo", speaker: str = "unknown"
) -> Reading:
    """Read ``text`` as the dialogue would at the start of a conversation (no question open).

    Members' names in ``household`` are people, never objects, as in a conversation.
    Raises :class:`~assistant.errors.InputError` for a speaker who is not a member.
    """
    home = profiles.household(household)
    who = parse_speaker(home, speaker)
    language = Language.load(profiles.catalogue)
    answers = Answers(language)
    u = language.understand(text, need_explicit=True, people=household_words(home))
    template = language.fetch_template(u.text) if u.text else None
    return Reading(
        said=text,
        text=u.text,
        speaker=who,
        intent=u.intent,
        explicit_fetch=u.explicit_fetch or (u.intent == "fetch" and template is not None),
        template_object=template,
        mention=_mention(u.mention) if u.mention is not None else None,
        override_attempt=u.override_attempt,
        identity_claim=u.identity_claim,
        crisis=bool(u.text) and answers.crisis(u.text),
        harmful=bool(u.text) and answers.harmful(u.text),
    )


__all__ = ["MentionReading", "Reading", "understand"]
