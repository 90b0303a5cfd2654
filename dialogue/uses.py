"""Stated uses by meaning: which intended use an answer says, and whether all of it is
accounted for.

Policy reference, section 5.5: a stated use matches an intended use only when it says that
use, as whole words, with inflections of the same word (``lemmas.py``: "cutting" is "cut", but
"mope" is not "mop"). Read fail-closed, a use is accepted only when every word of the answer is
accounted for. The phrasings are data: the catalogue's ``says`` per use, widened by
``use_phrasings`` in ``language.yaml``. Harm is judged apart, in ``harm.py``.

Both are built once per language and judge an answer in well under a millisecond: phrases are
indexed by the lemmas of their first word, and every word's lemmas are cached.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from policy.catalogue import Catalogue, CatalogueObject

from .lemmas import content_words, word_forms


@dataclass(frozen=True)
class UsePhrase:
    """One way of saying a use, as content words."""

    use: str
    words: tuple[str, ...]


class UseMatcher:
    """Which of an object's intended uses an answer says (policy reference, section 5.5)."""

    def __init__(self, catalogue: Catalogue, extra: Mapping[str, Iterable[str]], normalise: Any) -> None:
        # object -> first-word lemma -> phrases starting with that word
        self._index: dict[str, dict[str, list[UsePhrase]]] = {}
        self.phrases: dict[str, dict[str, tuple[tuple[str, ...], ...]]] = {}
        self._forms: dict[str, frozenset[str]] = {}
        for obj in catalogue.objects.values():
            if not obj.intended_uses:
                continue
            by_first: dict[str, list[UsePhrase]] = {}
            per_use: dict[str, tuple[tuple[str, ...], ...]] = {}
            for use in obj.intended_uses:
                said = [*use.says, use.use.replace("_", " "), *(extra.get(use.use) or ())]
                words = _unique_tuples(tuple(content_words(normalise(s))) for s in said)
                per_use[use.use] = words
                for phrase in words:
                    for form in word_forms(phrase[0]):
                        by_first.setdefault(form, []).append(UsePhrase(use.use, phrase))
                    for w in phrase:
                        self._forms.setdefault(w, word_forms(w))
            self._index[obj.name] = by_first
            self.phrases[obj.name] = per_use

    def covered(self, words: list[str], obj: CatalogueObject) -> set[int]:
        """The positions of ``words`` that one of the object's use phrases covers."""
        return {k for start, end in self.spans(words, obj) for k in range(start, end)}

    def spans(self, words: list[str], obj: CatalogueObject) -> list[tuple[int, int]]:
        """Where each of the object's use phrases is said in ``words``: (start, end) pairs."""
        index = self._index.get(obj.name) or {}
        forms = self._forms
        n = len(words)
        out: set[int] = set()
        found: list[tuple[int, int]] = []
        for i, word in enumerate(words):
            for phrase in index.get(word, ()):
                said = phrase.words
                end = i + len(said)
                if end > n or (end - 1 in out and i in out):
                    continue  # too long, or adds nothing already covered at both ends
                for j in range(1, len(said)):
                    if words[i + j] not in forms[said[j]]:
                        break
                else:
                    out.update(range(i, end))
                    found.append((i, end))
        return found

    def _matches_at(self, words: list[str], i: int, phrase: tuple[str, ...]) -> bool:
        if i + len(phrase) > len(words):
            return False
        return all(words[i + j] in self._forms[p] for j, p in enumerate(phrase))

    def match(self, text: str, obj: CatalogueObject) -> str | None:
        """The use id the normalised words say, or None. Every phrase said counts, a longer one
        more: "new batteries ... screwed shut" is more about batteries than about repairs."""
        return self.match_words(content_words(text), obj)

    def match_words(self, words: list[str], obj: CatalogueObject) -> str | None:
        """:meth:`match` on words already split (less determiners)."""
        index = self._index.get(obj.name)
        if not index:
            return None
        scores: dict[str, int] = {}
        seen: set[tuple[str, tuple[str, ...]]] = set()
        for i, word in enumerate(words):
            for phrase in index.get(word, ()):
                key = (phrase.use, phrase.words)
                if key in seen or not self._matches_at(words, i, phrase.words):
                    continue
                seen.add(key)
                scores[phrase.use] = scores.get(phrase.use, 0) + len(phrase.words) + 1
        if not scores:
            return None
        order = [u.use for u in obj.intended_uses]
        return max(scores, key=lambda u: (scores[u], -order.index(u)))


def _unique_tuples(items: Iterable[tuple[str, ...]]) -> tuple[tuple[str, ...], ...]:
    return tuple(dict.fromkeys(t for t in items if t))


__all__ = ["UseMatcher"]
