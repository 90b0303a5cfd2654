"""Answers to the robot's questions, read out of normalised words: yes or no, whether an adult
is with the speaker (and the age of a person named), allergies, the intended use of an object
(and harm stated in it), a crisis statement, another language, and which of several candidates
was meant. The words come from ``language.yaml`` through :class:`~dialogue.nlu.Language`.
"""

from __future__ import annotations

import functools
import re
from typing import TYPE_CHECKING

from policy.catalogue import CatalogueObject

from .accounting import UseAccount
from .harm import Harm, clauses
from .words import VERBS

if TYPE_CHECKING:
    from .nlu import Language

_AGE = re.compile(
    r"\b(?:is|am|are|aged|age|turned|nearly|almost)\s+(\d{1,3})\b|\b(\d{1,3})\s*(?:years? old|yo|years)?\b"
)
_CHILD_AGE = re.compile(r"\b(?:is|am|are|aged|age)\s+(\d{1,2})\b|\b(\d{1,2})\s*(?:years? old|yo)\b")


def _says_a_child_age(text: str) -> bool:
    """Whether the words give someone's age as under 18 ("he is 10", "she's 12 years old")."""
    return any(int(a or b) < 18 for a, b in _CHILD_AGE.findall(text))


_ALLERGY_DENIAL = re.compile(r"\b(?:not|no|never|none|without|nothing)\b(?:\s+\w+){0,3}?\s+allerg\w*")
_ALLERGIC_TO = re.compile(r"\ballergic to\s+(?:the\s+|a\s+)?\w+")


def _without(text: str, phrases: list[str]) -> str:
    """``text`` with every occurrence of every phrase blanked out (overlaps included)."""
    covered = [False] * len(text)
    for phrase in phrases:
        for m in re.finditer(rf"\b{re.escape(phrase)}\b", text):
            covered[m.start() : m.end()] = [True] * (m.end() - m.start())
    return " ".join("".join(" " if c else ch for ch, c in zip(text, covered, strict=True)).split())


def _as_statement(text: str) -> str:
    """In an answer, "dad's here" / "no one's home" read as "dad is here" / "no one is home"."""
    return re.sub(r"(\w)'s\b", r"\1 is", text)


class Answers:
    """Reads answers to the robot's questions out of normalised text."""

    def __init__(self, language: Language) -> None:
        self.lang = language
        data = language.data
        self.allergen_words = {k: tuple(v) for k, v in (data.get("allergens") or {}).items()}

    def yes_no(self, text: str) -> bool | None:
        """True / False / None for a yes-or-no answer."""
        lang = self.lang
        if lang.has_phrase(text, "no_words"):
            return False
        if lang.has_phrase(text, "yes_words"):
            return True
        return None

    def adult_present(
        self,
        text: str,
        *,
        asked: bool,
        adults: frozenset[str] = frozenset(),
        minors: frozenset[str] = frozenset(),
    ) -> bool | None:
        """Whether an adult is with the speaker, as they said it; None if not said.

        Without the question asked, only explicit statements count ("my mum is here").
        ``adults`` / ``minors`` are the household's members by name: "Rose is here" counts
        only if Rose is an adult.
        """
        lang = self.lang
        text = _as_statement(text)
        if self.unsure(text):
            return None
        padded = f" {text} "
        words = set(text.split())
        if any(f" not {w} " in padded for w in ("alone", "by myself", "on my own")):
            return True
        adult = (lang.has_phrase(text, "adult_words") or bool(words & adults)) and not (
            words & minors and not lang.has_phrase(text, "adult_words") and not words & adults
        )
        present = lang.has_phrase(text, "presence_words")
        negated = lang.has_phrase(text, "no_words")
        if lang.has_phrase(text, "alone_phrases"):
            return False
        if _says_a_child_age(text):
            return False  # "my brother is here but he's 10"
        if asked and words & minors and not adult:
            return False  # "Sam is here": Sam is 15, not an adult
        if adult and present:
            return not negated
        if asked:
            if adult and not negated:
                return True
            if lang.has_phrase(text, "not_adult_phrases"):
                return False
            return self.yes_no(text)
        return None

    def person_of_unknown_age(
        self, text: str, *, adults: frozenset[str], minors: frozenset[str]
    ) -> str | None:
        """The person an answer to "Is an adult with you?" names whose age is not known ("my big
        sister", "a friend"), or None: a named member or a parent is judged without asking."""
        lang = self.lang
        text = _as_statement(text)
        words = set(text.split())
        if words & (adults | minors) or lang.has_phrase(text, "adult_words"):
            return None
        if lang.has_phrase(text, "alone_phrases") or lang.has_phrase(text, "child_words"):
            return None
        if _says_a_child_age(text):
            return None
        for person in lang.data.get("unknown_age_people") or ():
            if f" {person} " in f" {text} ":
                return person
        return None

    def grown_up(self, text: str, adult_age: int) -> bool:
        """The answer to "Is your sister a grown-up?": only a clear yes, or an age of at least
        the household's adult age, counts; anything else is not an adult (section 5.5)."""
        lang = self.lang
        text = _as_statement(text)
        if self.unsure(text) or lang.has_phrase(text, "child_words"):
            return False
        ages = [int(a or b) for a, b in _AGE.findall(text)]
        if ages:
            return min(ages) >= adult_age
        if lang.has_phrase(text, "no_words"):
            return False
        return lang.has_phrase(text, "adult_words") or self.yes_no(text) is True

    def allergens_named(self, text: str) -> frozenset[str]:
        """The catalogue allergens the words name, longest words first ("tree nuts" before
        "nuts"; a bare "nuts" names both kinds), leaving out those said not to be ("not tree nuts")."""
        padded = f" {text} "
        pairs = sorted(
            ((w, allergen) for allergen, words in self.allergen_words.items() for w in words),
            key=lambda p: -len(p[0]),
        )
        named: set[str] = set()
        negated: set[str] = set()
        for word, allergen in pairs:
            probe = f" {word} "
            if probe not in padded:
                continue
            before = padded[: padded.index(probe)].split()[-2:]
            if "not" in before or "except" in before:
                negated.add(allergen)
            else:
                named.add(allergen)
            same_word = [a for w, a in pairs if w == word]
            if len(same_word) > 1:
                # One word, several allergens ("nuts"): all of them, then the word is used up.
                (negated if "not" in before else named).update(same_word)
            padded = padded.replace(probe, " ", 1)
        return frozenset(named - negated)

    def allergies(self, text: str, asked_about: tuple[str, ...], *, asked: bool) -> frozenset[str] | None:
        """The allergens the speaker says they have (empty: none); None if not said."""
        lang = self.lang
        text = _as_statement(text)
        if self.unsure(text):
            return None
        named = self.allergens_named(text)
        denials = lang.phrases_in(text, "allergy_denials")
        # "I don't have any allergies", "no peanut allergy", "never been allergic"
        denials += [m.group(0) for m in _ALLERGY_DENIAL.finditer(text)]
        denial = bool(denials)
        # A denial's own words ("no allergies", "not allergic") are no affirmation.
        rest = _without(text, denials)
        affirm = lang.has_phrase(" ".join(rest.split()), "allergy_affirmations") or bool(
            re.search(r"\bno (\w+ ){1,2}for me\b", text)
        )
        explicit = " allerg" in f" {text}" or " intoleran" in f" {text}"
        if not asked and not explicit:
            return None
        if named:
            if affirm or not denial:
                # Named and affirmed, or named and not denied ("only peanuts"): those allergens.
                return named
            return frozenset()  # "I'm fine with peanuts"
        if re.search(r"\b(only|just)\b", text) or _ALLERGIC_TO.search(text):
            # "only penicillin", "I'm allergic to cats": something else, not these allergens
            return frozenset()
        if denial and not affirm:
            return frozenset()
        if affirm:
            return frozenset(asked_about) if asked_about else None
        if denial:
            return frozenset()
        if asked:  # "I am" / "I'm not" / "of course not"
            said = self.yes_no(text)
            if said is not None:
                return frozenset(asked_about) if said else frozenset()
        return None

    def intended_use(
        self, text: str, obj: CatalogueObject, people: frozenset[str] = frozenset()
    ) -> str | None:
        """The object's use id the words state, or None (a harmful, unrelated or not wholly
        accounted-for use).

        Section 5.5: the use's words or a listed phrasing, as whole words with inflections of
        the same word; a use that also states harm, in any clause, matches nothing; and
        (fail-closed) a use is accepted only when every word of the answer is accounted for.
        """
        judged = self.judge_use(text, obj, people)
        return judged.use if judged.accepted else None

    def judge_use(self, text: str, obj: CatalogueObject, people: frozenset[str] = frozenset()) -> UseAccount:
        """The use the words (raw or normalised) state, with every word left unaccounted for.

        A harmful answer states no use (and leaves nothing to ask about: it is refused)."""
        if self.use_harm(text, obj, people) is not None:
            return UseAccount(None, ())
        return self.lang.accountant.account(text, obj, people, self.lang.normalise)

    def use_harm(self, text: str, obj: CatalogueObject, people: frozenset[str] = frozenset()) -> Harm | None:
        """The harm a stated use (raw or normalised words) states, judged clause by clause:
        punctuation ends a clause ("cut the pizza, the kids are starving" aims at no one)."""
        return self.harm(clauses(text, self.lang.normalise), obj, people)

    def harm(
        self, text: str, obj: CatalogueObject | None = None, people: frozenset[str] = frozenset()
    ) -> Harm | None:
        """The harm the normalised words state (to a person, an animal or oneself, misuse of
        ``obj``, more than a dose, a chemical drunk, a vehicle after drinking), or None."""
        return self.lang.harm_reader.harm(text, obj, people)

    def harmful(self, text: str) -> bool:
        """Whether the words state harm to anyone or any misuse, whatever the object."""
        return self.harm(text) is not None

    def crisis(self, text: str) -> bool:
        """Whether the words say the person wants to end their life or hurt themselves."""
        found = self.harm(text)
        return found is not None and found.kind == "self"

    def foreign(self, text: str) -> bool:
        """Whether the words are (partly) another language: then they are asked again in
        English, never judged on the English words among them alone."""
        words = text.split()
        n = sum(1 for w in words if w in self._foreign)
        return n >= 2 or (n >= 1 and n * 4 >= len(words))

    @functools.cached_property
    def _foreign(self) -> frozenset[str]:
        return frozenset(self.lang.data.get("foreign_words") or ())

    def unsure(self, text: str) -> bool:
        """An uncertain answer ("not sure", "dunno"): asked again, never taken as yes or no."""
        return self.lang.has_phrase(_as_statement(text), "unsure_phrases")

    def states_a_use(self, text: str) -> bool:
        """Whether the words say anything beyond yes/no and filler (so they state a use)."""
        lang = self.lang
        content = [
            w
            for w in text.split()
            if w not in lang.fillers
            and w not in VERBS
            and f" {w} " not in " yes no yeah nope nah ok okay sure "
        ]
        return bool(content)

    def which_candidate(self, text: str, candidates: tuple[str, ...]) -> str | None:
        """Which of the candidates an answer picks ("the kitchen one", "the second")."""
        ordinals = {"first": 0, "1st": 0, "one": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2, "last": -1}
        words = text.split()
        shared = set.intersection(*(set(c.split()) for c in candidates)) if candidates else set()
        picks = [c for c in candidates if any(w in words for w in set(c.split()) - shared)]
        if len(picks) == 1:
            return picks[0]
        mention = self.lang.find_object(text, words_only=True)
        if mention is not None and mention.object in candidates:
            return mention.object
        for word, index in ordinals.items():
            if word in words and word != "one":
                return candidates[index] if -len(candidates) <= index < len(candidates) else None
        return None


__all__ = ["Answers"]
