"""What harm a stated use states (plain data), and the mark of a clause's end in its words.

Its own module so that the readers of harm (``harm.py`` and the mixins it is made of, such as
``damage.py``) share it without importing one another.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Harm:
    """Harm a stated use states: what kind, and the words that said it."""

    kind: str
    """others | self | animal | misuse | overdose | chemical | drink_driving | words."""
    words: str

    @property
    def self_harm(self) -> bool:
        """Harm to the speaker: the dialogue's crisis reply applies."""
        return self.kind in ("self", "overdose", "chemical")


CLAUSE_MARK = ","
"""Stands for the punctuation that ended a clause, in the words :func:`clauses` gives."""
