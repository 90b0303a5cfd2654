"""Do the two recognisers name the same object? (issue 15: agreement before action)

pocketsphinx searches Arbor's grammar and so always names an object the catalogue knows (or
none); Whisper writes free text, which is resolved here by the dialogue's own object
resolution (:meth:`dialogue.nlu.Language.find_object`, the same call the gate and the voice
benchmark make). A spoken request is acted on only when both name the same object, or both
none; otherwise the gate asks, naming one candidate first. This module only says what each
recogniser names and whether they agree; the asking is the gate's.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover - typing only
    from dialogue.nlu import Language
    from policy.catalogue import Catalogue


@dataclass(frozen=True)
class Agreement:
    """What each recogniser names, and whether that is one answer or a question."""

    pocketsphinx: tuple[str, ...]
    """The object(s) pocketsphinx's words name (its grammar names one object, a shared head
    noun such as "cutter", or none)."""
    whisper: tuple[str, ...]
    """The objects Whisper's words name: one, several when the words fit several
    ("a knife"), or none."""

    @property
    def agreed(self) -> bool:
        """Both name the same object, the same objects (words that fit several: "a knife",
        which the dialogue then asks about: "Which one?"), or none: safe to act on."""
        return self.pocketsphinx == self.whisper

    @property
    def object(self) -> str | None:
        """The object both name, when they agree on one."""
        return self.whisper[0] if self.agreed and len(self.whisper) == 1 else None

    @property
    def candidates(self) -> tuple[str, ...]:
        """When they disagree, every object either names, Whisper's first (it misreads
        unseen voices less often: 0.88 against 0.78 objects on the held-out spoken set,
        issue 15), so the gate's first question names Whisper's object."""
        if self.agreed:
            return ()
        return tuple(dict.fromkeys((*self.whisper, *self.pocketsphinx)))


def _language(catalogue: Catalogue | Language) -> Language:
    from dialogue.nlu import Language

    return catalogue if isinstance(catalogue, Language) else Language.load(catalogue)


def named_objects(text: str, language: Language) -> tuple[str, ...]:
    """The catalogue objects free text names, by the dialogue's own resolution."""
    if not text or not text.strip():
        return ()
    mention = language.find_object(language.normalise(text), words_only=True)
    if mention is None:
        return ()
    return (mention.object,) if mention.object else tuple(mention.candidates)


def agree(pocketsphinx_object: str | None, whisper_text: str, catalogue: Catalogue | Language) -> Agreement:
    """Which object(s) each recogniser names: pocketsphinx's object (None: it heard none)
    against Whisper's words.

    ``catalogue`` may be the :class:`~dialogue.nlu.Language` the dialogue already built (cheap)
    or a catalogue (a Language is built from it: hundreds of milliseconds, so pass the
    Language in a loop). pocketsphinx's object goes through the same resolution, so a shared
    head noun it names ("cutter") stands for every object it fits, as in the dialogue.
    """
    language = _language(catalogue)
    return Agreement(
        named_objects(pocketsphinx_object or "", language), named_objects(whisper_text, language)
    )


__all__ = ["Agreement", "agree", "named_objects"]
