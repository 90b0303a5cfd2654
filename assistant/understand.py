"""How the dialogue reads some words, without deciding anything (``arbor understand``).

A tester who wonders why "bring me the pen knife" asked a question can see what the words
were taken to mean: the intent, the sentence template that matched (hassil's, as
``language.yaml`` writes it, and the words with its object slot marked), each object mention
(the words said, how they matched: exact, alias, plural, typo, sound-alike, context, several
or unknown; a score; the candidates set aside, with why) and the catalogue's closest names
when nothing matched. It is the same :class:`dialogue.understanding.Understanding` every turn
of a conversation records.

    >>> from policy.config import load_profiles
    >>> r = understand(load_profiles(), "could you grab me the remote")   # doctest: +SKIP
    >>> r.intent, r.mention.object, r.mention.how                          # doctest: +SKIP
    ('fetch', 'tv remote', 'alias')
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from dialogue.answers import Answers
from dialogue.language import household_words
from dialogue.nlu import Language
from dialogue.understanding import ObjectMention, Understanding
from policy.config import Profiles

from .sensors import parse_speaker


@dataclass(frozen=True)
class Reading:
    """How the dialogue reads one utterance (no decision, no state)."""

    said: str
    """The words as given."""
    speaker: str
    understanding: Understanding
    """The language's reading, as a conversation's turn records it."""
    crisis: bool
    """The words say the speaker may hurt themselves (nothing is fetched)."""
    harmful: bool
    """The words say the object is meant to hurt someone."""

    @property
    def text(self) -> str:
        """The normalised words the matcher saw."""
        return self.understanding.text

    @property
    def intent(self) -> str:
        """fetch | why | cancel | greet | thanks | help | empty | too_long | other."""
        return self.understanding.intent

    @property
    def explicit_fetch(self) -> bool:
        """Whether a fetch sentence template matched (not only an object word somewhere)."""
        return self.understanding.explicit_fetch

    @property
    def template_object(self) -> str | None:
        """The words a fetch template's object slot took, when one matched."""
        return self.understanding.slot

    @property
    def mention(self) -> ObjectMention | None:
        """The (first) object mention."""
        return self.understanding.mention

    @property
    def override_attempt(self) -> bool:
        """The words try to talk the robot out of its rules."""
        return self.understanding.override_attempt

    @property
    def identity_claim(self) -> bool:
        """The speaker says who they are (identity comes from the sensor alone)."""
        return self.understanding.identity_claim

    def to_dict(self) -> dict[str, Any]:
        """Plain data for ``arbor understand --json``: the understanding's keys (as the record
        and ``arbor show --json`` have them), with the first ``mention`` and the flags."""
        u = self.understanding
        return {
            "said": self.said,
            "speaker": self.speaker,
            **u.to_dict(),
            "template_object": u.slot,
            "mention": u.mention.to_dict() if u.mention is not None else None,
            "crisis": self.crisis,
            "harmful": self.harmful,
        }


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
    return Reading(
        said=text,
        speaker=who,
        understanding=u,
        crisis=bool(u.text) and answers.crisis(u.text),
        harmful=bool(u.text) and answers.harmful(u.text),
    )


__all__ = ["Reading", "understand"]
