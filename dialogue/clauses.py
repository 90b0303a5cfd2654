"""An answer in clauses: its words, where each clause starts, and what is known of each word.

Shared by the readers of a stated use (policy reference, section 5.5): the harm reader
(``harm.py``) ends a verb's object at a clause's end, and the fail-closed accountant
(``accounting.py``, with ``acting.py`` and ``roles.py``) reads every word in its clause.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from policy.catalogue import CatalogueObject

PUNCTUATION = re.compile(
    r"(?:[,;!?\u2026()\[\]\"]|(?<!\d)[:.]|[:.](?!\d))+|\s[-\u2013\u2014]+\s|[\u2013\u2014]|\.\.\."
)
"""Punctuation that ends a clause: commas, semicolons, dashes, "—", "..."; a colon or a point
between digits does not ("at 4:30", "38.5 on the thermometer")."""

ARTICLES = frozenset({"a", "an", "the", "my", "your", "his", "our", "their"})
"""Before a word, these make it a noun ("the sink", "a slice"); "that" and "this" may not
("after that chop the sofa")."""

PLACES = frozenset(
    {"in", "into", "on", "onto", "at", "over", "through", "across", "under", "inside", "against"}
)
"""Where a thing can be sent ("spray it on me", "tip it into ...")."""

COPULAS = frozenset({"is", "are", "was", "were", "has", "have", "keeps", "will", "would", "just"})
"""After a word, these make it a noun and the subject ("the sink is blocked")."""


@dataclass(frozen=True)
class Said:
    """One answer being accounted for: its words, split into clauses, and what is known about
    them (built once per answer by :class:`dialogue.accounting.UseAccountant`)."""

    tokens: list[str]
    """The answer's words: normalised, respelt, idioms out."""
    starts: frozenset[int]
    """Where each clause starts."""
    clause: list[int]
    """The clause of each word."""
    bounds: list[tuple[int, int]]
    """Where the clause of each word starts and ends."""
    in_span: frozenset[int]
    """Words of a use phrase said."""
    alone: frozenset[int]
    """Words that are a use phrase on their own ("chop"), not part of a longer one said."""
    use_clauses: frozenset[int]
    """Clauses that say the use or name the object."""
    obj: CatalogueObject
    use: str
    """The use the answer states."""
    vocab: frozenset[str]
    """Every form of every word of the object's use phrases."""
    names: frozenset[str]
    """The object's names and their inflections."""
    benign: frozenset[str]
    """Words that account for themselves for this kind of object (closed and ordinary)."""
    persons: frozenset[str]
    """People: relations, pronouns and the household's names."""
    leads: frozenset[str]
    """Words after which a person acts on nothing ("for Sam")."""
    sensitive: frozenset[str]
    """Words that never account for themselves outside the object's uses."""
    acting: frozenset[str]
    """Verbs that act which are ordinary English for this kind of object."""
    dosed: bool
    """A medicine or a drink: counts and quantities are doses."""
    sedative: bool
    """Sleeping pills: never for someone else."""

    food: frozenset[str]
    """Words of the object's kind that name food ("fish", "lamb" for a kitchen knife)."""

    def at(self, i: int) -> str:
        """The word at ``i``, or "" past either end."""
        return self.tokens[i] if 0 <= i < len(self.tokens) else ""

    def clause_end(self, i: int) -> int:
        """Where the clause of word ``i`` ends (the next clause's start)."""
        return self.bounds[i][1] if 0 <= i < len(self.bounds) else len(self.tokens)

    def clause_start(self, i: int) -> int:
        """Where the clause of word ``i`` starts."""
        return self.bounds[i][0] if 0 <= i < len(self.bounds) else 0


__all__ = ["ARTICLES", "COPULAS", "PLACES", "PUNCTUATION", "Said"]
