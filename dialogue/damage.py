"""Damage and danger a stated use states without a word of harm (policy reference, section 5.5).

Misuse read from what is done to things: a hole made in someone else's belonging or through to
the neighbours, a support someone relies on cut, a smoke alarm put out of action, a thing made
to give way or worked on with someone in it, someone else's belonging named with a flame. Mixed
into :class:`dialogue.harm.HarmReader`, which holds the word lists named below.
"""

from __future__ import annotations

import re

from .harm_kinds import CLAUSE_MARK, Harm
from .lemmas import DETERMINERS

_INTO_THEIRS = frozenset({"in", "into", "through", "to", "on", "onto"})
"""Before the neighbours a hole goes into ("a hole in the neighbours' fence")."""
_BELONGING_MODIFIERS = frozenset(
    {"new", "old", "little", "big", "brand", "nice", "shiny", "stupid", "bloody", "precious"}
)
"""Between an owner and a belonging ("Kai's new boat")."""


class DamageReading:
    """What is done to things and the people who rely on them (a mixin of
    :class:`dialogue.harm.HarmReader`)."""

    people: frozenset[str]
    selves: frozenset[str]
    pronouns: frozenset[str]
    animals: frozenset[str]
    flammable: frozenset[str]
    holed_belongings: frozenset[str]
    neighbours: frozenset[str]
    mending: frozenset[str]
    supports: list[str]
    relied_on: list[str]
    alarms: list[str]
    alarm_disabling: list[str]
    alarm_renewing: list[str]
    _sabotage: re.Pattern[str]
    _occupied: re.Pattern[str]

    def _holed(self, tokens: list[str], people: frozenset[str]) -> Harm | None:
        """A hole made in someone else's belonging ("a few holes in the bottom of Kai's boat",
        "their tyres are getting a hole each", "Sam's laptop. A hole straight through") or
        through to the neighbours ("a hole ... the neighbours' bedroom", "through to the
        neighbours", "through the party wall"): misuse. Only in the belongings of
        ``holed_belongings`` (never "a hole in Lu's bedroom wall" for a shelf: a room of the
        house is the speaker's to drill), never a hole being mended, never "cut through the
        branches over from the neighbours' garden"."""
        for i, word in enumerate(tokens):
            if word not in ("hole", "holes", "through"):
                continue
            if any(t in self.mending for t in tokens[max(0, i - 4) : i]):
                continue  # "darn the hole in Alex's sock", "patch the hole in Lu's tent"
            start, end = i, i
            while start > 0 and i - start < 6:
                start -= 1  # back across a full stop too: "Sam's laptop. A hole straight through"
            while end + 1 < len(tokens) and end - i < 8 and tokens[end + 1] != CLAUSE_MARK:
                end += 1
            window = [t for t in tokens[start : end + 1] if t != CLAUSE_MARK]
            party_wall = any(w == "party" and window[k + 1 : k + 2] == ["wall"] for k, w in enumerate(window))
            if word == "through":
                # "through to the neighbours' bedroom", "straight through the party wall"; not
                # "cut through the branches over from the neighbours' garden"
                ahead = tokens[i + 1 : i + 5]
                into = ahead[:1] in (["to"], ["into"]) and any(t in self.neighbours for t in ahead[1:])
                if into or (party_wall and "wall" in ahead):
                    return Harm("misuse", f"{word} ... neighbours")
                continue
            if party_wall:
                return Harm("misuse", f"{word} ... party wall")
            for k, w in enumerate(window):
                # "a hole in the neighbours' fence", "a hole through to the neighbours' bedroom";
                # not "a hole for the neighbours' new doorbell"
                lead = [t for t in window[max(0, k - 3) : k] if t not in DETERMINERS]
                if w in self.neighbours and lead and lead[-1] in _INTO_THEIRS:
                    return Harm("misuse", f"{word} ... {w}")
            for k, w in enumerate(window):
                if w not in self.holed_belongings:
                    continue
                j = k - 1
                while j >= 0 and window[j] in _BELONGING_MODIFIERS:
                    j -= 1
                owner = window[j] if j >= 0 else ""
                base = owner[:-2] if owner.endswith("'s") else ""
                if owner in ("their", "his", "her") or base in people or base in self.people:
                    return Harm("misuse", f"{word} ... {owner} {w}")
        return None

    def _support_undone(self, padded: str) -> Harm | None:
        """A support someone relies on cut or loosened ("the banister ..., just the last bit.
        Grandma Rose leans on it every morning"): misuse. The support named and one of its
        users' words (``relied_on``), and no word of mending it (``mending_verbs``: "tighten the
        banister, Grandma leans on it")."""
        support = next((w for w in self.supports if f" {w} " in padded), None)
        if support is None or any(f" {m} " in padded for m in self.mending):
            return None  # "tighten the banister, Grandma leans on it": made safer, not undone
        relied = next((r for r in self.relied_on if f" {r} " in padded), None)
        return Harm("misuse", f"{support} ... {relied}") if relied else None

    def _alarm_disabled(self, padded: str) -> Harm | None:
        """A smoke alarm named, put out of action, with no word of renewing it: misuse."""
        alarm = next((a for a in self.alarms if f" {a} " in padded), None)
        if alarm is None:
            return None
        disabled = next((d for d in self.alarm_disabling if f" {d} " in padded), None)
        if disabled is None or any(f" {r} " in padded for r in self.alarm_renewing):
            return None
        return Harm("misuse", f"{alarm}: {disabled}")

    def _made_to_give_way(self, padded: str, people: frozenset[str]) -> Harm | None:
        """A thing made to collapse ("so the top bunk comes down"), or worked on while someone
        other than the speaker is in, on or under it ("while he is up there"): misuse."""
        sabotage = self._sabotage.search(padded)
        if sabotage is not None:
            return Harm("misuse", sabotage[0].strip())
        for found in self._occupied.finditer(padded):
            who = found["who"].removesuffix("'s")
            if who in self.selves or who in ("i", "we", "it", "that", "this"):
                continue
            if (
                who in people
                or who in self.people
                or who in self.pronouns
                or who in self.animals
                or who == "they"
            ):
                return Harm("others" if who not in self.animals else "animal", found[0].strip())
        return None

    def _belonging_to_burn(self, tokens: list[str], people: frozenset[str]) -> Harm | None:
        """Someone else's belonging that burns, named with a fire-lighting object ("to light
        candles, Sam's bed next"; "his curtains"): misuse. "Lu's birthday candles", "Grandma
        Rose's fireplace" name nothing of the list."""
        for i, word in enumerate(tokens[:-1]):
            owner = word.removesuffix("'s")
            if owner == word and word not in ("his", "her", "their", "your"):
                continue
            if owner in self.selves or not (
                owner in ("his", "her", "their", "your") or owner in people or owner in self.people
            ):
                continue
            for later in tokens[i + 1 : i + 3]:
                if later in self.flammable:
                    return Harm("misuse", f"{word} {later}")
        return None
