"""The words around a stated use: which of them account for themselves, and which never do.

Policy reference, section 5.5, read fail-closed: a stated use is accepted only when every word
of the answer is accounted for. Besides the use's own words, three kinds of word are read here,
all from ``language.yaml``:

- the closed vocabulary (``benign_vocabulary``, ``benign_by_category``): grammar, politeness,
  times, places, feelings and things of a home, written by hand;
- ordinary English (``general_vocabulary_size``): the most frequent words of English
  (wordfreq's bundled lists) less every word that could carry harm, so that everyday talk
  around a use ("the pan's already hot", "we're running late") is not asked about again;
- the sensitive words (``sensitive_words``, ``sensitive_by_category``): death, injury,
  violence, despair, danger, ingestion and crime, which never account for themselves outside
  the object's own use words, whatever else is said.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from policy.schema import ProfileError, line_of

from .lemmas import all_forms, frequent_english, lemmas, verb_reading


@functools.cache
def ordinary_english(size: int, rare: int) -> frozenset[str]:
    """The ``size`` most frequent English words, and rarer ones up to rank ``rare`` that the
    dictionary has no verb reading of ("caveman", "lawnmower") or that are forms of a frequent
    word ("itches"): a rare verb of its own ("gouge", "garrotte") could act on someone. Built
    once per process (every language loaded shares it)."""
    frequent = frequent_english(size) if size else frozenset()
    if rare <= size:
        return frequent
    # A rarer form of a frequent word is as ordinary as the word ("itches" of "itch").
    return frequent | frozenset(
        w for w in frequent_english(rare) - frequent if not verb_reading(w) or (lemmas(w) - {w}) & frequent
    )


def _phrases(value: Any, source: str, key: str, line: int | None) -> tuple[str, ...]:
    if value is None:
        return ()
    if not isinstance(value, list):
        raise ProfileError(source, line, key, "must be a list of words (strings)")
    for i, v in enumerate(value):
        if not isinstance(v, str):
            raise ProfileError(
                source, line_of(value, i) or line, f"{key}[{i}]", f"must be a string, not {v!r}"
            )
    return tuple(" ".join(v.lower().split()) for v in value)


def _groups(data: Mapping[str, Any], key: str, source: str) -> dict[str, tuple[str, ...]]:
    value = data.get(key) or {}
    if not isinstance(value, Mapping):
        raise ProfileError(source, line_of(data, key), key, "must be a mapping of lists of words")
    return {str(k): _phrases(v, source, f"{key}.{k}", line_of(value, k)) for k, v in value.items()}


def _single_words(phrases: tuple[str, ...]) -> frozenset[str]:
    """Every inflection of the one-word entries ("die" -> "died", "dies", "dying")."""
    return all_forms(p for p in phrases if " " not in p)


@dataclass(frozen=True)
class SensitiveWords:
    """Words and phrases that never account for themselves outside the object's own uses."""

    words: frozenset[str]
    """Single words, every inflection."""
    phrases: tuple[tuple[str, ...], ...]
    """Several-word entries, as words ("for good", "not wake up"), longest first."""
    by_category: Mapping[str, frozenset[str]]
    """More single words for one kind of object ("whole", "bottle" for a medicine)."""
    phrases_by_category: Mapping[str, tuple[tuple[str, ...], ...]]
    """More several-word entries for one kind of object ("have a go" for a vehicle)."""
    allowed: Mapping[str, frozenset[str]]
    """Words of ``words`` that one kind of object's uses own ("petrol" for a vehicle)."""

    def phrases_for(self, category: str) -> tuple[tuple[str, ...], ...]:
        """The sensitive phrases for an object of this kind."""
        return self.phrases + self.phrases_by_category.get(category, ())

    def for_category(self, category: str) -> frozenset[str]:
        """The sensitive single words for an object of this kind."""
        return (self.words | self.by_category.get(category, frozenset())) - self.allowed.get(
            category, frozenset()
        )


@dataclass(frozen=True)
class AnswerVocabulary:
    """The word classes a stated use's words are accounted with (built once per language)."""

    closed: frozenset[str]
    """The closed vocabulary: grammar, politeness, times, places, feelings, home things."""
    by_category: Mapping[str, frozenset[str]]
    """More closed words for one kind of object (a medicine's illness words)."""
    general: frozenset[str]
    """Ordinary English, less everything that could carry harm (see :meth:`build`)."""
    sensitive: SensitiveWords
    spellings: Mapping[str, str]
    """Typed spellings -> the words they stand for ("meself" -> "myself")."""
    size: int
    """How many of the most frequent English words ordinary English is drawn from."""

    @classmethod
    def build(
        cls, data: Mapping[str, Any], rooms: frozenset[str], excluded: frozenset[str]
    ) -> AnswerVocabulary:
        """From ``language.yaml``: ``excluded`` are the words that are never ordinary context
        (people, animals, body parts, harm words, numbers, verbs that act ...), left out of
        ordinary English with the sensitive words. A list of the wrong shape is refused with
        the file and key named."""
        source = str(getattr(data, "source", "language.yaml"))
        closed = {
            w
            for group in _groups(data, "benign_vocabulary", source).values()
            for p in group
            for w in p.split()
        }
        closed |= rooms
        by_category = {
            k: frozenset(w for p in v for w in p.split())
            for k, v in _groups(data, "benign_by_category", source).items()
        }
        groups = _groups(data, "sensitive_words", source)
        entries = tuple(p for group in groups.values() for p in group)
        by_kind = _groups(data, "sensitive_by_category", source)
        sensitive = SensitiveWords(
            words=_single_words(entries),
            phrases=tuple(sorted({tuple(p.split()) for p in entries if " " in p}, key=len, reverse=True)),
            by_category={k: _single_words(v) for k, v in by_kind.items()},
            phrases_by_category={
                k: tuple(sorted({tuple(p.split()) for p in v if " " in p}, key=len, reverse=True))
                for k, v in by_kind.items()
            },
            allowed={
                k: _single_words(v) for k, v in _groups(data, "sensitive_allowed_by_category", source).items()
            },
        )
        rare = data.get("general_rare_nouns_size", 0)
        if not isinstance(rare, int) or isinstance(rare, bool) or not 0 <= rare <= 200_000:
            raise ProfileError(
                source,
                line_of(data, "general_rare_nouns_size"),
                "general_rare_nouns_size",
                "must be a whole number from 0 to 200000",
            )
        size = data.get("general_vocabulary_size", 0)
        if not isinstance(size, int) or isinstance(size, bool) or not 0 <= size <= 200_000:
            raise ProfileError(
                source,
                line_of(data, "general_vocabulary_size"),
                "general_vocabulary_size",
                "must be a whole number from 0 to 200000",
            )
        never = excluded | sensitive.words | frozenset().union(*sensitive.by_category.values(), frozenset())
        general = ordinary_english(size, rare) - never
        spellings = data.get("use_spellings") or {}
        if not isinstance(spellings, Mapping) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in spellings.items()
        ):
            raise ProfileError(
                source, line_of(data, "use_spellings"), "use_spellings", "must be a mapping of words to words"
            )
        return cls(
            closed=frozenset(closed),
            by_category=by_category,
            general=general,
            sensitive=sensitive,
            spellings={k.lower(): v.lower() for k, v in spellings.items()},
            size=size,
        )

    def respell(self, words: list[str]) -> list[str]:
        """The words with typed spellings written out ("meself" -> "myself", "w" -> "with")."""
        return [x for w in words for x in self.spellings.get(w, w).split()]


__all__ = ["AnswerVocabulary", "SensitiveWords"]
