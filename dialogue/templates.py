"""hassil sentence templates, matched against one utterance with their word lists pruned.

Most of the cost of matching a fetch sentence is hassil trying, at every place the open
``{object}`` wildcard might end, each alternative of the word-list rules around it (``lead``'s
fillers, ``over``, ``tail``'s courtesies: some eighty phrases). An alternative whose words are
not all in the utterance cannot match it, so :meth:`Templates.recognize` hands hassil, for
that utterance only, each such rule with those alternatives left out (one of them is kept
when none is present, so the rule still cannot match). The sentences matched are the same,
and so is the first match (only alternatives that fail are gone, the order of the rest is
kept): identical on 15,431 sentences, a fetch sentence matched in about half the time
(0.48 against 0.90 ms a sentence, measured in one process; ``tests/test_templates.py`` checks
the sameness).

hassil caches a template's required words on first use with the rules of that call
(``Sentence.get_required_clauses``), so they are computed here first with the full rules.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

from hassil import Intents, RecognizeResult, recognize
from hassil.expression import Sentence
from hassil.parse_expression import parse_sentence

_WORD_LIST = re.compile(r"^\((?P<alts>[a-z' ]+(?:\|[a-z' ]+)+)\)$")
"""A rule that is one choice of plain words: ``(get|bring|pick up)``."""
_SPLIT = re.compile(r"[\s_-]+")
"""hassil also reads "pick-up" as "pick up"."""
_MAX_PRUNED = 4096
"""Pruned rules kept for reuse (one per rule and set of its words present)."""


class Templates:
    """One set of hassil intents (``intents`` as ``language.yaml`` has them) and its rules."""

    def __init__(
        self, language: str, intents: Mapping[str, Any], rules: Mapping[str, str], *, prune: bool = True
    ) -> None:
        """``prune``: hand hassil the rules pruned to each utterance's words (worth it where a
        wildcard makes hassil search for every alternative: the fetch sentences; for the short
        intents the pruning costs more than it saves)."""
        self.intents = Intents.from_dict(
            {
                "language": language,
                "intents": dict(intents),
                "expansion_rules": dict(rules),
                "lists": {"object": {"wildcard": True}},
            }
        )
        self._lists: dict[str, tuple[str, ...]] = {}
        for name, body in rules.items() if prune else ():
            found = _WORD_LIST.match(str(body).strip())
            if found is not None:
                self._lists[name] = tuple(a.strip() for a in found["alts"].split("|"))
        for intent in self.intents.intents.values():
            for data in intent.data:
                for sentence in data.sentences:
                    sentence.get_required_clauses(self.intents.expansion_rules)
        self._pruned: dict[tuple[str, tuple[str, ...]], Sentence] = {}

    def recognize(self, text: str) -> RecognizeResult | None:
        """hassil's first match of the normalised ``text``, or None."""
        words = set(_SPLIT.split(text))
        rules: dict[str, Sentence] = {}
        for name, alternatives in self._lists.items():
            kept = tuple(a for a in alternatives if all(w in words for w in a.split()))
            if len(kept) == len(alternatives):
                continue
            rules[name] = self._rule(name, kept or alternatives[:1])
        return recognize(text, self.intents, expansion_rules=rules or None)

    def _rule(self, name: str, kept: tuple[str, ...]) -> Sentence:
        key = (name, kept)
        rule = self._pruned.get(key)
        if rule is None:
            rule = parse_sentence(f"({'|'.join(kept)})", keep_text=True)
            if len(self._pruned) < _MAX_PRUNED:
                self._pruned[key] = rule
        return rule


__all__ = ["Templates"]
