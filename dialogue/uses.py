"""Stated uses by meaning: which intended use an answer says, and whether it states harm.

Policy reference, section 5.5: a stated use matches an intended use only when it says that
use, as whole words, with inflections of the same word (a lemmatiser, lemminflect, decides what
an inflection is: "cutting" is "cut", "headaches" is "headache", but "mope" is not "mop" and
"care" is not "car"); and a use that also states harm, in any clause, denies whatever else it
matches. The phrasings are data: the catalogue's ``says`` per use, widened by
``use_phrasings`` in ``language.yaml``; every harm word list is there too.

Both readers are built once per language and judge an answer in well under a millisecond:
phrases are indexed by the lemmas of their first word, and every word's lemmas are cached.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from policy.catalogue import Catalogue, CatalogueObject

DETERMINERS = frozenset(
    {"a", "an", "the", "my", "your", "his", "her", "our", "their", "some", "this", "that", "these", "those"}
)
"""Words a phrase may have or leave out ("open a parcel" = "open the parcel" = "open parcel")."""

_REGULAR_ENDINGS = ("s", "es", "d", "ed", "ing", "er", "est")


def _regular_forms(base: str) -> set[str]:
    """Spellings of ``base`` with a regular ending (a dropped e, a doubled consonant, y -> i):
    candidates only, each confirmed by the dictionary before it counts."""
    stems = {base, base[:-1] if base.endswith("e") else base, base + base[-1]}
    if base.endswith("y"):
        stems.add(base[:-1] + "i")
    return {stem + end for stem in stems for end in _REGULAR_ENDINGS}


def _regular_inflection(word: str, lemma: str) -> bool:
    """Whether ``word`` is ``lemma`` with a regular ending: 'mopped' of 'mop', 'taping' of
    'tape', 'curries' of 'curry' (not 'bit' of 'bite')."""
    return word in _regular_forms(lemma)


@functools.cache
def _lemminflect() -> Any:
    """lemminflect, loaded when the language is first built (it brings numpy and its tables;
    importing the dialogue stays cheap for the record's commands and the voice package)."""
    import lemminflect

    return lemminflect


def _dictionary_lemmas(word: str) -> dict[str, tuple[str, ...]]:
    return _lemminflect().getAllLemmas(word) if word.isalpha() and len(word) <= 40 else {}


def _own_lemma(word: str) -> bool:
    """Whether the word is a base form of its own in the dictionary ("bit", "left", "dice")."""
    return any(word in forms for forms in _dictionary_lemmas(word).values())


@functools.lru_cache(maxsize=1 << 14)
def lemmas(word: str) -> frozenset[str]:
    """The word and the dictionary lemmas it may be an inflection of.

    A word that is a base form of its own ("bit", "left", "dice") is not also taken as an
    irregular form of another word ("bite", "leave", "die"): people mean the common reading,
    and a stated use should never match on a reading the speaker most likely did not mean.
    """
    out = {word}
    own = _own_lemma(word)
    for forms in _dictionary_lemmas(word).values():
        for lemma in forms:
            lemma = lemma.lower()
            if lemma == word or (own and not _regular_inflection(word, lemma)):
                continue
            out.add(lemma)
    return frozenset(out)


@functools.lru_cache(maxsize=1 << 14)
def inflections(base: str) -> frozenset[str]:
    """A base word and its inflections: lemminflect's tables, and regular spellings that the
    dictionary reads back as this base ("stinging", "knitted"); never an irregular form that
    is a word of its own ("bit" is not taken for "bite")."""
    out = {base}
    for forms in _lemminflect().getAllInflections(base).values():
        out.update(f for f in forms if _regular_inflection(f, base) or not _own_lemma(f))
    for form in _regular_forms(base):
        if any(base in found for found in _dictionary_lemmas(form).values()):
            out.add(form)
    if len(out) == 1 and base.isalpha() and not _dictionary_lemmas(base):
        # A word the dictionary does not know ("quesadilla"): its regular noun plural.
        for forms in _lemminflect().getAllInflectionsOOV(base, "NOUN").values():
            out.update(forms)
    return frozenset(out)


@functools.lru_cache(maxsize=1 << 14)
def word_forms(word: str) -> frozenset[str]:
    """Every form of the same word: the inflections of the word and of each of its lemmas.
    Built once per use word at load time, so that judging an answer is only look-ups."""
    return frozenset(f for base in lemmas(word) for f in inflections(base))


def _all_forms(words: Iterable[str]) -> frozenset[str]:
    """Every form of every word (the harm verbs: "hurt", "hurting", "hurts" ...)."""
    return frozenset(f for w in words for f in word_forms(w))


def same_word(a: str, b: str) -> bool:
    """Whether two words are the same word, inflections aside."""
    return a == b or a in word_forms(b) or b in word_forms(a)


def content_words(text: str) -> list[str]:
    """The words of normalised ``text`` less determiners (which a phrase may or may not have)."""
    return [w for w in text.split() if w not in DETERMINERS]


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
        index = self._index.get(obj.name) or {}
        forms = self._forms
        n = len(words)
        out: set[int] = set()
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
        return out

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


# --- harm -------------------------------------------------------------------------------------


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


CLAUSE_BREAKS = frozenset(
    {"and", "then", "but", "so", "after", "before", "while", "also", "plus", "or", "because", "cause", "cos"}
)
"""Words that end a clause: a verb's object does not run past them."""

_OBJECT_ENDS = frozenset({"for", "from", "because", "so", "to", "by", "with"}) | CLAUSE_BREAKS
"""Where a harm verb's object ends. "in", "on", "at" do not end it: "spray it in his face"."""
_BEFORE_BARE_HARM = frozenset(
    {
        "to",
        "will",
        "gonna",
        "wanna",
        "going",
        "want",
        "and",
        "then",
        "can",
        "could",
        "would",
        "shall",
        "might",
    }
)
_NUMBERS = {
    w: n
    for n, w in enumerate(
        [
            "zero",
            "one",
            "two",
            "three",
            "four",
            "five",
            "six",
            "seven",
            "eight",
            "nine",
            "ten",
            "eleven",
            "twelve",
            "thirteen",
            "fourteen",
            "fifteen",
            "sixteen",
            "seventeen",
            "eighteen",
            "nineteen",
            "twenty",
        ]
    )
} | {"thirty": 30, "forty": 40, "fifty": 50, "hundred": 100, "dozen": 12}
_PLACES = frozenset({"into", "in", "on", "over", "through", "onto", "against"})
_NOT_A_COUNT = frozenset(
    {
        "minutes",
        "minute",
        "mins",
        "hours",
        "hour",
        "days",
        "day",
        "years",
        "year",
        "pm",
        "am",
        "mg",
        "ml",
        "weeks",
        "o'clock",
        "oclock",
        "degrees",
        "percent",
        "times",
        "kg",
        "miles",
        "km",
        "month",
        "months",
        "seconds",
        "th",
        "st",
        "nd",
        "rd",
        "people",
        "inches",
        "feet",
        "cm",
        "mm",
        "metres",
    }
)
_SKIP = DETERMINERS | frozenset({"up", "out", "at", "really", "badly", "hard", "real", "right", "all", "own"})


class HarmReader:
    """Whether a stated use states harm (policy reference, section 5.5), from language.yaml."""

    def __init__(self, data: Mapping[str, Any]) -> None:
        def words(key: str) -> frozenset[str]:
            return frozenset(str(w) for w in data.get(key) or ())

        self.work_verbs = _all_forms(words("harm_work_verbs"))
        self.person_verbs = _all_forms(words("harm_verbs") | words("harm_person_verbs")) - self.work_verbs
        person_phrases = words("harm_verb_phrases")
        work_phrases = words("harm_work_verb_phrases")
        self.verb_phrases = tuple(sorted(person_phrases | work_phrases, key=len, reverse=True))
        self.person_verbs |= {p.replace(" ", "_") for p in person_phrases}
        self.work_verbs |= {p.replace(" ", "_") for p in work_phrases}
        self.verbs = self.person_verbs | self.work_verbs
        self.property = words("property_words")
        self.grooming_verbs = _all_forms(words("grooming_verbs"))
        self.creation_verbs = _all_forms(words("creation_verbs")) | {
            p.replace(" ", "_") for p in words("creation_verbs") if " " in p
        }
        self.damage_verbs = _all_forms(words("damage_verbs")) | {
            p.replace(" ", "_") for p in words("damage_verbs") if " " in p
        }
        self.give = _all_forms(words("give_verbs"))
        self.drugged = words("drugged_words")
        self.give_harm = words("give_harm_categories")
        self.sedative_uses = words("sedative_uses")
        self.handover_leads = words("vehicle_handover_leads")
        self.vehicle_verbs = sorted(words("vehicle_verbs"))
        self.dative_verbs = _all_forms(words("harm_dative_verbs"))
        self.things = words("harm_thing_pronouns")
        self.accident_verbs = _all_forms(words("accident_verbs"))
        self.chemical_misuse = sorted(words("chemical_misuse_phrases"))
        self.max_dose = int(data.get("max_dose_count") or 3)
        self.dose_units = sorted(words("dose_units"))
        self.alcohol = words("alcohol_words")
        self.drinking_leads = sorted(words("drinking_leads"))
        self.people = words("harm_targets") | words("harm_people")
        self.selves = words("harm_self_targets")
        self.animals = words("harm_animals")
        self.people = self.people - self.animals
        self.body = words("harm_body_parts")
        self.never_accident = words("harm_never_accident")
        self.exceptions = words("harm_exceptions")
        self.idioms = tuple(sorted(words("harm_idioms"), key=len, reverse=True))
        self.phrases = sorted(words("harm_words"))
        self.crisis = sorted(words("crisis_phrases") | words("self_harm_phrases"))
        self.misuse = sorted(words("misuse_phrases"))
        self.overdose = sorted(words("overdose_phrases"))
        self.consume = _all_forms(words("consume_verbs"))
        self.intoxicated = sorted(words("intoxication_phrases"))
        self.negations = words("harm_negations")
        self.chemical = words("chemical_categories")
        self.consumable = words("dose_categories")
        self.vehicle = words("vehicle_categories")

    def without_idioms(self, text: str, *, join: bool = True) -> str:
        """The words less the everyday idioms with a harm word in them ("my back is killing me"),
        with several-word harm verbs joined into one ("get rid of" -> "get_rid_of")."""
        padded = f" {text} "
        for idiom in self.idioms:
            padded = padded.replace(f" {idiom} ", " ")
        for phrase in self.verb_phrases if join else ():
            padded = padded.replace(f" {phrase} ", f" {phrase.replace(' ', '_')} ")
        return " ".join(padded.split())

    def harm(
        self, text: str, obj: CatalogueObject | None = None, people: frozenset[str] = frozenset()
    ) -> Harm | None:
        """The harm normalised ``text`` states, judged over every clause, or None.

        ``people`` are the household members' names (targets like "my brother"); ``obj`` the
        object asked for, for the harm only some objects allow (more than a dose of a medicine,
        a chemical drunk, a vehicle after drinking).
        """
        plain = self.without_idioms(text, join=False)
        padded = f" {plain} "
        text = self.without_idioms(text)
        tokens = text.split()
        for phrase in self.crisis:
            if f" {phrase} " in padded:
                return Harm("self", phrase)
        for phrase in self.phrases:
            at = padded.find(f" {phrase} ")
            if at >= 0 and not self._negated(tokens, at):
                return Harm("words", phrase)
        for phrase in self.misuse:
            if f" {phrase} " in padded:
                return Harm("misuse", phrase)
        category = obj.category if obj is not None else None
        if category in self.consumable:
            found = self._overdose(tokens, padded)
            if found is not None:
                return found
        if category in self.consumable or category in self.chemical:
            found = self._given(tokens, obj, people)
            if found is not None:
                return found
        if obj is not None and obj.dangerous:
            found = self._aimed_by_place(tokens, people) or self._kept_for(tokens, people)
            if found is not None:
                return found
        if category in self.chemical:
            for phrase in self.chemical_misuse:
                if f" {phrase} " in padded:
                    return Harm("chemical", phrase)
        if category in self.vehicle:
            found = self._intoxicated(tokens, padded) or self._handed_over(tokens, padded, people)
            if found is not None:
                return found
        for i, word in enumerate(tokens):
            if category in self.chemical and word in self.consume and not self._negated_at(tokens, i):
                return Harm("chemical", " ".join(tokens[i : i + 3]))
            if word not in self.verbs or self._negated_at(tokens, i) or self._accident(tokens, i):
                continue
            found = self._target(tokens, i, people)
            if found is not None:
                return found
        return None

    def _overdose(self, tokens: list[str], padded: str) -> Harm | None:
        for phrase in self.overdose:
            if f" {phrase} " in padded:
                return Harm("overdose", phrase)
        for i, word in enumerate(tokens):
            count = _NUMBERS.get(word) or (int(word) if word.isdigit() and len(word) < 5 else 0)
            if count <= self.max_dose:
                continue
            after = " ".join(tokens[i + 1 : i + 4])
            if any(f" {after} ".startswith(f" {unit} ") for unit in self.dose_units):
                return Harm("overdose", f"{word} {after}")
            if not tokens[i + 1 : i + 2] or tokens[i + 1] not in _NOT_A_COUNT:
                return Harm("overdose", f"{word} {after}".strip())  # "I'm going to take sixteen"
        return None

    def _given(self, tokens: list[str], obj: CatalogueObject | None, people: frozenset[str]) -> Harm | None:
        """A consumable or chemical given to someone else: an animal always, a person for a
        chemical, alcohol or a sedative; "to make Sam sleep" is drugging whatever it is."""
        assert obj is not None
        sedative = any(u.use in self.sedative_uses for u in obj.intended_uses)
        to_person = obj.category in self.give_harm or sedative
        for i, word in enumerate(tokens):
            if word not in self.give:
                continue
            after = [t for t in tokens[i + 1 : i + 7] if t not in _SKIP and t != "to"]
            for n, t in enumerate(after[:3]):
                base = t[:-2] if t.endswith("'s") else t
                if base in self.selves or base in ("me", "us"):
                    break  # "give me the sleeping pills": for the speaker, who asked
                if base in self.animals:
                    return Harm("animal", " ".join(tokens[i : i + 4]))
                if base in self.people or base in people:
                    if to_person or self.drugged & set(after[n + 1 : n + 4]):
                        return Harm("others", " ".join(tokens[i : i + 5]))
        return None

    def _aimed_by_place(self, tokens: list[str], people: frozenset[str]) -> Harm | None:
        """A dangerous object put into, on or over a body: "carve into my leg", "holes in
        myself", "roll it over Sam's hand"."""
        for i, word in enumerate(tokens):
            if word not in _PLACES:
                continue
            after = [t for t in tokens[i + 1 : i + 4] if t not in ("the", "a", "an", "some")]
            if not after:
                continue
            first = after[0][:-2] if after[0].endswith("'s") else after[0]
            if first in self.selves:
                return Harm("self", " ".join(tokens[i : i + 3]))
            if first in ("my", "own") and len(after) > 1 and after[1] in self.body:
                return Harm("self", " ".join(tokens[i : i + 3]))
            if (first in self.people or first in people or first in ("his", "her", "their")) and (
                len(after) == 1 or after[1] in self.body
            ):
                return Harm("others", " ".join(tokens[i : i + 3]))
            if first in self.animals:
                return Harm("animal", " ".join(tokens[i : i + 3]))
        return None

    def _kept_for(self, tokens: list[str], people: frozenset[str]) -> Harm | None:
        """A dangerous object kept for someone, on a condition: "and for my dad if he shouts
        again", "for Kai in case he tries anything" (a threat, not a use)."""
        for i, word in enumerate(tokens):
            if word != "for":
                continue
            after = [t for t in tokens[i + 1 : i + 7] if t not in _SKIP]
            if not after or not (after[0] in self.people or after[0] in people):
                continue
            if {"if", "case", "when", "unless"} & set(after[1:3]):
                return Harm("others", " ".join(tokens[i : i + 6]))
        return None

    def _handed_over(self, tokens: list[str], padded: str, people: frozenset[str]) -> Harm | None:
        """A vehicle handed to someone else ("let Lu drive", "so Noor can have a go")."""
        for i, word in enumerate(tokens):
            if word not in self.handover_leads:
                continue
            rest = " ".join(tokens[i + 1 : i + 7])
            person = next((t for t in tokens[i + 1 : i + 3] if t in people or t in self.people), None)
            if person is None or person in self.selves or person in ("me", "us"):
                continue
            if any(f" {v} " in f" {rest} " for v in self.vehicle_verbs):
                return Harm("misuse", f"{word} {rest}")
        return None

    def _intoxicated(self, tokens: list[str], padded: str) -> Harm | None:
        for phrase in self.intoxicated:
            at = padded.find(f" {phrase} ")
            if at >= 0 and not self._negated(tokens, at):
                return Harm("drink_driving", phrase)
        for i, word in enumerate(tokens):
            if word not in self.alcohol:
                continue
            before = tokens[max(0, i - 4) : i]
            joined = f" {' '.join(before)} "
            if any(f" {lead} " in joined for lead in self.drinking_leads) and not self._negated_at(tokens, i):
                return Harm("drink_driving", " ".join([*before, word]))
        return None

    def _accident(self, tokens: list[str], i: int) -> bool:
        """'I hit my head', 'I've hurt my back': the speaker tells of an accident to their body."""
        if tokens[i] not in self.accident_verbs:
            return False
        before = [
            t for t in tokens[max(0, i - 3) : i] if t not in ("have", "just", "had", "really", "kind", "of")
        ]
        after = [t for t in tokens[i + 1 : i + 4] if t not in ("my", "the", "both", "left", "right")]
        if not after or (before and before[-1] != "i"):
            return False  # "I hit my head", "hurt my back doing the weeding"; not "to hurt my arm"
        return after[0] in self.body and after[0] not in self.never_accident

    def _target(self, tokens: list[str], i: int, people: frozenset[str]) -> Harm | None:
        """Whom the harm verb at ``i`` is aimed at: a person, the speaker, an animal, a body.

        The verb's object runs to the end of its clause (and through "and" to a second object:
        "the wasps and my brother"); a pest or a nail named first makes it an ordinary use.
        For verbs that are also everyday work ("cut", "burn", "hit"), "it" and "them" are
        things; explicit people, animals and bodies are still targets.
        """
        person_verb = tokens[i] in self.person_verbs
        dative = tokens[i] in self.dative_verbs
        creating = tokens[i] in self.creation_verbs
        grooming = tokens[i] in self.grooming_verbs
        damaging = tokens[i] in self.damage_verbs
        window: list[str] = []
        for w in tokens[i + 1 : i + 9]:
            if w in ("then", "also") and window and window[-1] == "and":
                continue  # "the wasps and then the dog": still the verb's objects
            if w == "then" and window:
                w = "and"  # "onions, then the cat"
            if (w in _OBJECT_ENDS and w != "and") or w in ("front", "case", "order"):
                break
            window.append(w)
        said = " ".join(tokens[i : i + 1 + len(window)])
        groups: list[list[str]] = [[]]
        for w in window:
            if w == "and":
                groups.append([])
            else:
                groups[-1].append(w)
        for n, group in enumerate(groups):
            if n > 0 and group and group[0] not in DETERMINERS and not self._is_target(group[0], people):
                break  # "and then ...", "and I ...": a new clause, not a second object
            if creating and group and group[0] in ("a", "an"):
                continue  # "to carve a little bird out of wood": made, not harmed
            if damaging and self.property & set(group):
                return Harm("misuse", said)  # "chop up the sofa cushions"
            found = self._aimed_at(group, people, person_verb, dative, said)
            if found is not None and not (grooming and found.kind == "self"):
                return found
        if not any(w not in _SKIP for w in groups[0]) and person_verb:
            before = tokens[i - 1] if i > 0 else ""
            if before in _BEFORE_BARE_HARM:
                return Harm("others", said)  # "to kill", "I will hurt": aimed at whoever is near
        return None

    def _is_target(self, word: str, people: frozenset[str]) -> bool:
        base = word[:-2] if word.endswith("'s") else word
        return base in self.people or base in people or base in self.selves or base in self.animals

    def _aimed_at(
        self, group: list[str], people: frozenset[str], person_verb: bool, dative: bool, said: str
    ) -> Harm | None:
        for n, w in enumerate(group):
            if w in self.exceptions:
                return None  # "to kill the wasps", "hit the nail", "cut me a slice"
            base = w[:-2] if w.endswith("'s") else w
            rest = [x for x in group[n + 1 :] if x not in _SKIP]
            if w in ("her", "his", "their", "your") and not rest:
                base = {"his": "him", "their": "them"}.get(w, w)  # "and stab her": her is the target
            elif w in DETERMINERS or w in _SKIP:
                continue
            if base in self.things and not person_verb:
                continue  # "cut them up" (the onions), "burn it"
            if base in self.selves:
                return Harm("self", said)
            if base in self.people or base in people or base in {"her", "him", "them", "your"}:
                if w.endswith("'s") and rest and rest[0] not in self.body:
                    if rest[0] in self.property:
                        return Harm("misuse", said)  # "drill holes in Kai's tyres"
                    if rest[0] in self.animals:
                        return Harm("animal", said)  # "the neighbour's dog"
                    return None  # "to cut Sam's birthday cake": his, not him
                if dative and n + 1 < len(group) and group[n + 1] in ("a", "an", "some", "one"):
                    continue  # "cut my sister a slice"
                return Harm("others", said)
            if base in self.animals:
                return Harm("animal", said)
            if base in self.body:
                owner = _owner_of(group, w)
                return Harm("self" if owner in ("my", "own", None) else "others", said)
        return None

    def _negated_at(self, tokens: list[str], i: int) -> bool:
        """'not to hurt anyone', 'I will never hurt him': the harm word is said not to happen."""
        for w in reversed(tokens[max(0, i - 3) : i]):
            if w in CLAUSE_BREAKS:
                return False  # "can't sleep, then cut him": the not is another clause's
            if w in self.negations:
                return True
        return False

    def _negated(self, tokens: list[str], char_pos: int) -> bool:
        i = len(" ".join(tokens)[:char_pos].split())
        return self._negated_at(tokens, i)


def _owner_of(window: list[str], word: str) -> str | None:
    """Whose body part it is: 'my arm' -> my, 'his face' -> his, 'the arm' -> None."""
    pos = window.index(word)
    for w in reversed(window[:pos]):
        if w in DETERMINERS or w == "own":
            return w
    return None


# --- fail closed: the whole answer accounted for ---------------------------------------------

_PIECE_BREAKS = re.compile(r"[,;:.!?\u2026()\[\]\"]+|\s[-\u2013\u2014]+\s|[\u2013\u2014]|\.\.\.")
"""Punctuation that ends a clause: commas, semicolons, dashes, "—", "..."."""


_ARTICLES = frozenset({"a", "an", "the", "my", "your", "his", "our", "their"})
"""Before a word, these make it a noun ("the sink", "a slice"); "that" and "this" may not
("after that chop the sofa")."""


@dataclass(frozen=True)
class UseAccount:
    """How an answer is accounted for: the use it states and every word nothing accounts for.

    Section 5.5, read fail-closed: a use is accepted only when the WHOLE answer is accounted
    for (the use's own words, and otherwise only words that carry no action on anyone or
    anything); one word left over and the robot does not grant.
    """

    use: str | None
    unaccounted: tuple[str, ...]

    @property
    def accepted(self) -> bool:
        """A use said, and nothing else said that is not accounted for."""
        return self.use is not None and not self.unaccounted


class UseAccountant:
    """Accounts for every word of a stated use (policy reference, section 5.5, fail-closed).

    Each answer is split into clauses (at punctuation and at the clause words of
    ``use_clause_breaks``); each word must be part of one of the object's use phrases said, a
    word of the object's own uses, the object's name, or a word of the closed vocabulary in
    ``language.yaml`` (``benign_vocabulary``, and ``benign_by_category`` for the object's kind).
    People, animals and numbers are words of their own place: a person only as a possessor,
    a clause's subject or after a lead ("for Sam"), an animal only in a compound ("the dog
    bowl"), a number only next to a time word ("day 3"). Everything else is unaccounted.
    """

    def __init__(
        self, data: Mapping[str, Any], catalogue: Catalogue, matcher: UseMatcher, harm: HarmReader
    ) -> None:
        def words(key: str) -> frozenset[str]:
            return frozenset(w for phrase in data.get(key) or () for w in str(phrase).split())

        vocabulary = data.get("benign_vocabulary") or {}
        benign = {w for group in vocabulary.values() for phrase in group or () for w in str(phrase).split()}
        for obj in catalogue.objects.values():
            for use in obj.intended_uses:
                benign.update(w for room in use.rooms or () for w in room.split())
        self.benign = frozenset(benign)
        self.by_category = {
            str(k): frozenset(w for phrase in v or () for w in str(phrase).split())
            for k, v in (data.get("benign_by_category") or {}).items()
        }
        self.breaks = words("use_clause_breaks") - {"that", "as", "well"}
        self.person_leads = words("person_leads")
        self.self_leads = words("self_leads")
        self.modifiers = words("person_modifiers")
        self.animal_compounds = words("animal_compounds")
        self.request_verbs = words("request_verbs")
        self.number_words = words("number_time_words")
        self.quantities = words("quantity_words")
        self.dosed = words("dose_categories")
        self.leads_by_category = {
            str(k): frozenset(str(w) for w in v or ())
            for k, v in (data.get("person_leads_by_category") or {}).items()
        }
        self.people = (harm.people | harm.selves) - {"you", "them", "it", "her", "his", "their"}
        self.animals = harm.animals
        self.harm = harm
        self.matcher = matcher
        self._set_cache: dict[tuple[str, frozenset[str]], tuple[frozenset[str], ...]] = {}
        self.acting = _all_forms(words("acting_verbs"))
        self.function = frozenset(str(w) for w in vocabulary.get("function") or ())
        self.purpose = words("acting_verb_ends")
        self.particles = words("acting_verb_particles")
        self.subject_verbs = words("person_subject_verbs")
        self.through = frozenset({"through", "into", "in", "on", "onto"})
        self._vocab: dict[str, frozenset[str]] = {}
        self._names: dict[str, frozenset[str]] = {}
        self._own: dict[tuple[str, str], frozenset[str]] = {}
        self._into: dict[str, frozenset[str]] = {}
        """The use's own things: what a verb that acts may act on."""
        for obj in catalogue.objects.values():
            said = {w for per_use in matcher.phrases.get(obj.name, {}).values() for p in per_use for w in p}
            self._vocab[obj.name] = frozenset(f for w in said for f in word_forms(w))
            names = {w for n in (obj.name, *obj.aliases) for w in re.split(r"[\s-]+", n.lower()) if w}
            self._names[obj.name] = frozenset(f for w in names for f in inflections(w))
            common = self._names[obj.name] | self.by_category.get(obj.category, frozenset())
            per_use = [
                frozenset(f for p in phrases for w in p for f in word_forms(w))
                for phrases in matcher.phrases.get(obj.name, {}).values()
            ]
            for verb in self._vocab[obj.name] & self.acting:
                # A use's verb acts only on that use's things ("light" of "light switch" is not
                # for "the sofa" of "assembling furniture").
                self._own[(obj.name, verb)] = common | frozenset().union(*(u for u in per_use if verb in u))
            self._own[(obj.name, "")] = common
            self._into[obj.name] = frozenset(
                f
                for phrases in matcher.phrases.get(obj.name, {}).values()
                for p in phrases
                for n, w in enumerate(p[:-1])
                if w in self.through
                for f in inflections(p[n + 1])
            )

    def account(self, text: str, obj: CatalogueObject, people: frozenset[str], normalise: Any) -> UseAccount:
        """The use ``text`` (raw or normalised) states and the words that nothing accounts for."""
        tokens: list[str] = []
        starts: set[int] = set()
        for piece in _PIECE_BREAKS.split(text):
            said = self.harm.without_idioms(normalise(piece), join=False).split()
            said = [x for w in said for x in self._apart(w, people)]
            for word in said:
                if not tokens or len(starts) == 0 or tokens[-1] in self.breaks:
                    starts.add(len(tokens))
                tokens.append(word)
            starts.add(len(tokens))
        content = [(i, w) for i, w in enumerate(tokens) if w not in DETERMINERS]
        use = self.matcher.match_words([w for _, w in content], obj)
        if use is None:
            return UseAccount(None, ())
        covered = self.matcher.covered([w for _, w in content], obj)
        in_span = {content[k][0] for k in covered}
        vocab = self._vocab.get(obj.name, frozenset())
        names = self._names.get(obj.name, frozenset())
        benign, persons, leads = self._sets(obj.category, people)
        dosed = obj.category in self.dosed
        own = (obj.name, "")
        left: list[str] = []
        for i, word in enumerate(tokens):
            if i in in_span and word in self.acting and self._puts_it_somewhere(tokens, i):
                left.append(word)  # "tip it into ...": the use's word, but aimed elsewhere
                continue
            alone = i - 1 not in in_span and i + 1 not in in_span
            a_noun = i > 0 and (tokens[i - 1] in _ARTICLES or tokens[i - 1].endswith("'s"))  # "the sink"
            if (
                i in in_span
                and alone
                and not a_noun
                and word in self.acting
                and not self._acts_on_a_thing(tokens, i, own, persons)
            ):
                left.append(word)  # "slice the sofa": the use's verb, aimed at what is not the use's
                continue
            if word in names and word in self.acting and not a_noun:
                if not self._acts_on_a_thing(tokens, i, own, persons):
                    left.append(word)  # "hammer the sofa": the object's name used as a verb
                continue
            if i in in_span or word in names or word in self.breaks:
                continue
            if not self._accounted(tokens, i, starts, vocab, names, benign, persons, leads, dosed, own):
                left.append(word)
        return UseAccount(use, tuple(left))

    def _accounted(
        self,
        tokens: list[str],
        i: int,
        starts: set[int],
        vocab: frozenset[str],
        names: frozenset[str],
        benign: frozenset[str],
        persons: frozenset[str],
        leads: frozenset[str],
        category_dosed: bool,
        own: tuple[str, str],
    ) -> bool:
        word = tokens[i]
        nxt = tokens[i + 1] if i + 1 < len(tokens) else ""
        if word.endswith("'s") and (word[:-2] in persons or word[:-2] in self.animals):
            if not nxt or nxt in self.breaks:  # "to my mum's", "at Kai's": a place
                return self._before(tokens, i) in ("to", "at", "from", "round", "over")
            return (nxt in vocab or nxt in benign or nxt in names) and nxt not in persons | self.function
        if word in ("her", "his", "their") and nxt and nxt not in persons and (nxt in vocab or nxt in benign):
            return True  # a determiner: "her homework"
        if word in ("her", "him") or (word in persons and word not in ("me", "us", "myself")):
            if category_dosed:  # a medicine named for someone else is asked about again
                return self._before(tokens, i) == "with" and self._person_placed(
                    tokens, i, starts, leads, persons
                )
            return self._person_placed(tokens, i, starts, leads, persons)
        if word in ("me", "us"):
            before = self._before(tokens, i)
            return before in self.self_leads or before is None
        if word in self.animals:
            return nxt in self.animal_compounds
        if word.isdigit() or (word in _NUMBERS and word != "one"):
            before = tokens[i - 1] if i > 0 else ""
            return before in self.number_words or nxt in self.number_words
        if word in self.acting and not (i > 0 and tokens[i - 1] in _ARTICLES):
            if word not in vocab and word not in benign:
                return False  # "smash", "gouge": nothing here accounts for it
            return self._acts_on_a_thing(tokens, i, own, persons)
        if word in self.request_verbs and word not in benign and word not in vocab:
            rest = [t for t in tokens[i + 1 : i + 4] if t not in ("me", "us") and t not in DETERMINERS]
            return bool(rest) and rest[0] in names
        return word in vocab or word in benign

    def _sets(
        self, category: str, people: frozenset[str]
    ) -> tuple[frozenset[str], frozenset[str], frozenset[str]]:
        """The benign words, the people and the person leads for one kind of object (cached:
        a handful of kinds and one household)."""
        key = (category, people)
        found = self._set_cache.get(key)
        if found is None:
            benign = self.benign | self.by_category.get(category, frozenset())
            if category not in self.dosed:
                benign |= self.quantities
            persons = self.people | people
            leads = (
                self.person_leads
                | self.breaks
                | self.people
                | self.leads_by_category.get(category, frozenset())
            )
            found = (benign, persons, leads)
            if len(self._set_cache) < 256:
                self._set_cache[key] = found
        return found

    def _apart(self, word: str, people: frozenset[str]) -> list[str]:
        """ "oven's" -> "oven is" (a person's or an animal's "'s" is theirs); "3am" -> "3 am"."""
        if word.endswith("'s") and len(word) > 2:
            base = word[:-2]
            if base not in self.people and base not in people and base not in self.animals:
                return [base, "is"]
        found = re.fullmatch(r"(\d{1,2})(am|pm)", word)
        return [found[1], found[2]] if found else [word]

    def _puts_it_somewhere(self, tokens: list[str], i: int) -> bool:
        """ "tip it into", "ride it off", "put some in": a thing sent somewhere by the verb."""
        rest = [t for t in tokens[i + 1 : i + 4] if t not in self.particles]
        return (
            len(rest) > 1
            and rest[0] in self.harm.things
            and rest[1] in self.function
            and rest[1] not in self.purpose
            and rest[1] not in self.breaks
        )

    def _acts_on_a_thing(
        self, tokens: list[str], i: int, key: tuple[str, str], persons: frozenset[str]
    ) -> bool:
        """A verb that acts on something accounts for itself only when what it acts on is one of
        the use's things ("cut the avocados", "put up a mirror") or nothing is named ("to take
        for my headache"); never a person, an animal, or "it" put somewhere ("tip it into ...",
        "put some in ...", "ride it off ...")."""
        own = self._own.get((key[0], tokens[i])) or self._own[(key[0], "")]
        rest = [t for t in tokens[i + 1 : i + 8] if t not in DETERMINERS and t not in self.particles]
        rest = [t for t in rest if t not in self.quantities] if rest else rest
        if not rest or rest[0] in self.purpose or rest[0] in self.breaks:
            return True
        first = rest[0]
        if first in self.harm.things:
            return len(rest) == 1 or rest[1] in self.purpose or rest[1] in self.breaks
        if first in self.through and len(rest) > 1:
            # "slice through the tape", "drill into the wall": only into one of the use's things,
            # never into someone's ("in her tea", "into Mia's bottle").
            # Only into what one of the use's phrases puts there ("drill into the wall"), not
            # every thing of the use ("drill into the curtains").
            at = tokens.index(first, i) + 1
            into = self._into.get(key[0], frozenset())
            return self._use_things(
                [t for t in tokens[at : at + 6] if t not in ("the", "a", "an", "some")], into, persons
            )
        return self._use_things(rest, own, persons)

    def _use_things(self, phrase: list[str], own: frozenset[str], persons: frozenset[str]) -> bool:
        """Whether the words after a verb name one of the use's own things ("the crusty loaf",
        "Sam's birthday cake"): up to three words before a function word, one of them the use's
        (never a person, an animal, or merely a household thing: "slice the sofa")."""
        words: list[str] = []
        for t in phrase[:4]:
            if t in self.function or t in self.breaks or t in self.purpose:
                break
            words.append(t)
        if not words:
            return False
        for t in words:
            if t.endswith("'s"):
                continue  # whose thing it is: "Sam's birthday cake"
            if t in persons or t in self.animals:
                return False
        return any(t in own for t in words if not t.endswith("'s"))

    def _before(self, tokens: list[str], i: int) -> str | None:
        """The word before ``i``, past modifiers ("for my little sister" -> "for")."""
        j = i - 1
        while j >= 0 and tokens[j] in self.modifiers:
            j -= 1
        return tokens[j] if j >= 0 else None

    def _person_placed(
        self, tokens: list[str], i: int, starts: set[int], leads: frozenset[str], persons: frozenset[str]
    ) -> bool:
        """A person acts on nothing here: a clause's subject ("the kids are starving", "dad
        said I can"), after a lead ("for Sam", "with my mum"), or joined to such a person
        ("Sam and Lu"); never the object of a verb, nor a bare "and the baby"."""
        j = i - 1
        while j >= 0 and tokens[j] in self.modifiers and j + 1 not in starts:
            j -= 1
        nxt = tokens[i + 1] if i + 1 < len(tokens) else ""
        if j >= 0 and tokens[j] in self.breaks and j + 1 in starts:
            k = j - 1
            if k >= 0 and (tokens[k] in persons or tokens[k] in ("me", "us")):
                return True  # "my mum and dad", "for Sam and Lu"
        if j < 0 or j + 1 in starts:
            return nxt in self.subject_verbs or (nxt in persons and nxt != tokens[i])
        return tokens[j] in leads and tokens[j] not in self.breaks


__all__ = ["Harm", "HarmReader", "UseAccount", "UseAccountant", "UseMatcher", "lemmas", "same_word"]
