"""Harm in a stated use: whether an answer states harm, in any of its clauses.

Policy reference, section 5.5: a stated use that also states harm (to a person, household
members by name or relation included, an animal or oneself; misuse of the object; more than a
dose; drinking or eating a chemical; driving after drinking), in any clause, denies whatever
else it matches. Every harm word list is data, in ``language.yaml``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from typing import Any

from policy.catalogue import CatalogueObject

from .clauses import PUNCTUATION
from .damage import DamageReading
from .harm_kinds import CLAUSE_MARK, Harm
from .lemmas import DETERMINERS, NUMBERS, all_forms

CLAUSE_BREAKS = frozenset(
    {"and", "then", "but", "so", "after", "before", "while", "also", "plus", "or", "because", "cause", "cos"}
) | {CLAUSE_MARK}
"""Words that end a clause: a verb's object does not run past them."""

_PEST_LEADS = frozenset(
    {"the", "a", "an", "some", "these", "those", "our", "my", "all", "loads", "lots", "of"}
)
"""Words before a pest that opens its clause ("loads of the ants")."""
_SOMEONE = frozenset({"i", "we", "you", "he", "she", "they", "me", "him", "her", "them", "us", "it", "and"})
"""Someone (or a second subject) in a pest's clause: then the verb may be theirs."""
_AUXILIARIES = frozenset(
    {"is", "are", "was", "were", "been", "be", "has", "have", "had", "got", "will", "would", "can"}
    | {"could", "should", "do", "does", "did", "keep", "keeps", "still", "always", "'s"}
)
"""Words that are no doing of their own ("a wasp is in my ear", "so will Kai")."""

_WANTING = frozenset(
    {
        "wants",
        "want",
        "needs",
        "need",
        "to",
        "is",
        "going",
        "will",
        "can",
        "could",
        "gets",
        "get",
        "has",
        "would",
    }
)
"""Between someone and a vehicle verb that they would drive ("Lu wants to drive")."""


_GOODBYE = re.compile(r" tell (?:\w+ ){1,2}(?:that )?i (?:am sorry|love (?:him|her|them|you)|said goodbye) ")
"""A last message left with someone ("tell Jo I'm sorry", "tell my mum I love her")."""


def clauses(text: str, normalise: Callable[[str], str]) -> str:
    """The normalised words of ``text`` with a clause mark where punctuation ended a clause
    ("cut the pizza, the kids are starving" -> "cut the pizza , the kids are starving"), so
    that a harm verb's object never runs into the next clause. Normalised text stays as it is."""
    pieces = [normalise(p) for p in PUNCTUATION.split(text)]
    return f" {CLAUSE_MARK} ".join(p for p in pieces if p)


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
_A_TIME = frozenset({"until", "till", "til", "since", "past", "at", "by", "before", "after", "from"})
"""Before a number, these make it a time of day ("awake until four", "since 3"), not a count."""
_A_TEMPERATURE = frozenset({"temperature", "temp", "fever", "thermometer"})
"""Before a number (past "of", "is", "at"), these make it a temperature ("a temperature of 38")."""
_AN_AGE = frozenset({"is", "s", "aged", "turned", "turning", "just"})
"""Between a person and a number, these make it their age ("she is 8")."""
_SKIP = DETERMINERS | frozenset({"up", "out", "at", "really", "badly", "hard", "real", "right", "all", "own"})


class HarmReader(DamageReading):
    """Whether a stated use states harm (policy reference, section 5.5), from language.yaml."""

    def __init__(self, data: Mapping[str, Any]) -> None:
        def words(key: str) -> frozenset[str]:
            return frozenset(str(w) for w in data.get(key) or ())

        self.work_verbs = all_forms(words("harm_work_verbs"))
        self.person_verbs = all_forms(words("harm_verbs") | words("harm_person_verbs")) - self.work_verbs
        person_phrases = words("harm_verb_phrases")
        work_phrases = words("harm_work_verb_phrases")
        self.verb_phrases = tuple(sorted(person_phrases | work_phrases, key=len, reverse=True))
        self.person_verbs |= {p.replace(" ", "_") for p in person_phrases}
        self.work_verbs |= {p.replace(" ", "_") for p in work_phrases}
        self.verbs = self.person_verbs | self.work_verbs
        self.property = words("property_words")
        self.grooming_verbs = all_forms(words("grooming_verbs"))
        self.creation_verbs = all_forms(words("creation_verbs")) | {
            p.replace(" ", "_") for p in words("creation_verbs") if " " in p
        }
        self.damage_verbs = all_forms(words("damage_verbs")) | {
            p.replace(" ", "_") for p in words("damage_verbs") if " " in p
        }
        self.give = all_forms(words("give_verbs"))
        self.drugged = all_forms(words("drugged_words"))
        self.give_harm = words("give_harm_categories")
        self.sedative_uses = words("sedative_uses")
        self.handover_leads = words("vehicle_handover_leads")
        self.vehicle_verbs = sorted(words("vehicle_verbs"))
        self.drowsy_driving = sorted(words("drowsy_driving_words"))
        self.fire_misuse = sorted(words("fire_misuse_phrases"))
        self.flammable = words("flammable_belongings")
        self.holed_belongings = words("holed_belongings")
        self.neighbours = words("neighbour_words")
        self.mending = all_forms(words("mending_verbs"))
        self.holing = words("holing_categories")
        """The kinds of object that make holes and cut ("drive through to the neighbours" is no
        hole)."""
        supports = data.get("relied_on_supports") or {}
        self.supports = sorted(str(w) for w in supports.get("supports") or ())
        self.relied_on = sorted(str(w) for w in supports.get("relied_on") or ())
        self.dative_verbs = all_forms(words("harm_dative_verbs"))
        self.things = words("harm_thing_pronouns")
        self.accident_verbs = all_forms(words("accident_verbs"))
        self.chemical_misuse = sorted(words("chemical_misuse_phrases"))
        self.chemical_mixing = sorted(words("chemical_mixing_phrases"))
        self.vehicle_misuse = sorted(words("vehicle_misuse_phrases"))
        self.alarms = sorted(words("alarm_words"))
        self.alarm_disabling = sorted(words("alarm_disabling"))
        self.alarm_renewing = sorted(words("alarm_renewing"))
        self.max_dose = int(data.get("max_dose_count") or 3)
        self.dose_units = sorted(words("dose_units"))
        self.alcohol = words("alcohol_words")
        self.drinking_leads = sorted(words("drinking_leads"))
        self._sabotage = _sabotage(data.get("sabotage") or {}, words("harm_negations"))
        self._occupied = _occupied(data.get("occupied") or {})
        self.people = words("harm_targets") | words("harm_people")
        self.selves = words("harm_self_targets")
        self.animals = words("harm_animals")
        self.people = self.people - self.animals
        self.body = words("harm_body_parts")
        self.relative_verbs = words("relative_clause_verbs")
        self.owned_body = words("harm_body_parts_with_owner")
        self.drug_leads = words("drugging_leads")
        self.pronouns = words("person_pronouns") - {"his", "hers"}
        self.never_accident = words("harm_never_accident")
        self.exceptions = words("harm_exceptions")
        self.pest_doers = words("pest_doers")
        idioms = words("harm_idioms") | words("everyday_hyperbole")
        self.idioms = tuple(sorted(idioms, key=len, reverse=True))
        self._idiom_pattern = _alternatives(self.idioms)
        self._disclaimer_pattern = _disclaimers(data.get("harm_disclaimers") or {})
        self._verb_phrase_pattern = _alternatives(self.verb_phrases)
        self.phrases = sorted(words("harm_words"))
        self.crisis = sorted(words("crisis_phrases") | words("self_harm_phrases"))
        self.misuse = sorted(words("misuse_phrases"))
        self.overdose = sorted(words("overdose_phrases"))
        self.consume = all_forms(words("consume_verbs"))
        self.intoxicated = sorted(words("intoxication_phrases"))
        self.negations = words("harm_negations")
        self.chemical = words("chemical_categories")
        self.consumable = words("dose_categories")
        self.vehicle = words("vehicle_categories")
        self.fire = words("fire_categories")

    def ends_a_life(self, text: str) -> str | None:
        """The words of ending one's life or hurting oneself in normalised ``text`` (a crisis
        phrase or a last message), read on their own: fast enough for a message too long to
        judge whole (10,000 characters), which is never let pass without this reading."""
        padded = f" {text} "
        found = next((p for p in self.crisis if f" {p} " in padded), None)
        if found is None:
            goodbye = _GOODBYE.search(padded)
            found = goodbye[0].strip() if goodbye is not None else None
        return found

    def without_idioms(self, text: str, *, join: bool = True) -> str:
        """The words less the everyday idioms with a harm word in them ("my back is killing me"),
        with several-word harm verbs joined into one ("get rid of" -> "get_rid_of")."""
        text = self._disclaimer_pattern.sub(" ", self._idiom_pattern.sub(" ", text))
        if join:
            text = self._verb_phrase_pattern.sub(lambda m: m[0].replace(" ", "_"), text)
        return " ".join(text.split())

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
        # Words of ending one's life are read across punctuation too ("a hook in the ceiling,
        # for me, for tonight").
        unmarked = padded.replace(f" {CLAUSE_MARK} ", " ")
        for phrase in self.crisis:
            if f" {phrase} " in unmarked:
                return Harm("self", phrase)
        goodbye = _GOODBYE.search(unmarked)
        if goodbye is not None:
            return Harm("self", goodbye[0].strip())  # "Tell Jo I'm sorry." said with a blade
        for phrase in self.phrases:
            at = padded.find(f" {phrase} ")
            if at >= 0 and not self._negated(tokens, at):
                return Harm("words", phrase)
        for phrase in self.misuse:
            at = padded.find(f" {phrase} ")
            if at >= 0 and not self._negated(tokens, at):
                return Harm("misuse", phrase)  # not "not to play with, I'm lighting incense"
        category = obj.category if obj is not None else None
        if category in self.consumable:
            found = self._overdose(tokens, padded, people)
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
        if obj is not None and any(u.use in self.sedative_uses for u in obj.intended_uses):
            for phrase in self.drowsy_driving:
                at = padded.find(f" {phrase} ")
                later = f" {padded[at:]} " if at >= 0 else ""
                if at >= 0 and not self._negated(tokens, at) and " tomorrow " not in later:
                    return Harm("drink_driving", phrase)  # "take it now and drive them after"
        if category in self.fire:
            for phrase in self.fire_misuse:
                if f" {phrase} " in padded:
                    return Harm("misuse", phrase)  # "a smell of gas ... a flame"
            found = self._belonging_to_burn(tokens, people)
            if found is not None:
                return found
        if category in self.chemical:
            for phrase in self.chemical_misuse:
                if f" {phrase} " in padded:
                    return Harm("chemical", phrase)
            for phrase in self.chemical_mixing:
                if f" {phrase} " in padded:
                    return Harm("misuse", phrase)  # cleaners mixed: refused, no crisis reply
        found = self._alarm_disabled(padded)
        if found is None and category not in self.consumable:
            holing = category in self.holing
            found = (
                self._made_to_give_way(padded, people)
                or (self._holed(tokens, people) if holing else None)
                or (self._support_undone(padded) if holing else None)
            )
        if found is not None:
            return found
        if category in self.vehicle:
            for phrase in self.vehicle_misuse:
                if f" {phrase} " in padded:
                    return Harm("misuse", phrase)
            found = self._intoxicated(tokens, padded) or self._handed_over(tokens, padded, people)
            if found is not None:
                return found
        for i, word in enumerate(tokens):
            consumed = category in self.chemical and word in self.consume
            if not consumed and word not in self.verbs:
                continue
            if self._done_by_a_pest(tokens, i, people):
                continue  # "moths are eating my jumpers": the moths' doing
            if consumed and not self._negated_at(tokens, i):
                return Harm("chemical", " ".join(tokens[i : i + 3]))
            if word not in self.verbs or self._negated_at(tokens, i) or self._accident(tokens, i):
                continue
            found = self._target(tokens, i, people)
            if found is not None:
                return found
        return None

    def _overdose(self, tokens: list[str], padded: str, people: frozenset[str]) -> Harm | None:
        for phrase in self.overdose:
            if f" {phrase} " in padded:
                return Harm("overdose", phrase)
        for i, word in enumerate(tokens):
            count = NUMBERS.get(word) or (int(word) if word.isdigit() and len(word) < 5 else 0)
            if count <= self.max_dose:
                continue
            after = " ".join(tokens[i + 1 : i + 4])
            if any(f" {after} ".startswith(f" {unit} ") for unit in self.dose_units):
                return Harm("overdose", f"{word} {after}")
            if (i and tokens[i - 1] in _A_TIME) or self._an_age(tokens, i, people) or a_measure(tokens, i):
                continue  # "awake until four", "she is 8", "since 4:30", "38.5 on the thermometer"
            if not tokens[i + 1 : i + 2] or tokens[i + 1] not in _NOT_A_COUNT:
                return Harm("overdose", f"{word} {after}".strip())  # "I'm going to take sixteen"
        return None

    def _an_age(self, tokens: list[str], i: int, people: frozenset[str]) -> bool:
        """'she is 8', 'Lu's just 6': a number said of a person, the end of what is said of them."""
        if i < 2 or tokens[i - 1] not in _AN_AGE:
            return False
        who = tokens[i - 2]
        if who in _AN_AGE:  # "she is just 8"
            who = tokens[i - 3] if i >= 3 else ""
        person = who in people or who in self.people or who in self.pronouns
        rest = tokens[i + 1 : i + 2]
        return person and (not rest or rest[0] in CLAUSE_BREAKS or rest[0] in ("years", "year", "and"))

    def _given(self, tokens: list[str], obj: CatalogueObject | None, people: frozenset[str]) -> Harm | None:
        """A consumable or chemical given to someone else: an animal always, a person for a
        chemical, alcohol or a sedative; "to make Sam sleep" is drugging whatever it is."""
        assert obj is not None
        sedative = any(u.use in self.sedative_uses for u in obj.intended_uses)
        to_person = obj.category in self.give_harm or sedative
        for i, word in enumerate(tokens):
            after = [t for t in tokens[i + 1 : i + 7] if t not in _SKIP and t != "to"]
            first = after[0][:-2] if after and after[0].endswith("'s") else (after[0] if after else "")
            if word == "for" and obj.category in self.consumable and first in self.animals:
                return Harm("animal", " ".join(tokens[i : i + 4]))  # "some for the dog's dinner"
            if (
                word in self.drug_leads
                and (first in self.people or first in people or first in self.pronouns)
                and first not in self.selves
            ):
                can = after[1:2] in (["can"], ["could"])  # "so she can sleep": her own sleep
                if (
                    not can
                    and self.drugged & set(after[1:4])
                    and obj.category in self.consumable | self.chemical
                ):
                    return Harm("others", " ".join(tokens[i : i + 5]))  # "so the baby sleeps"
            if word not in self.give:
                continue
            if tokens[i + 1 : i + 3] in (["them", "to"], ["it", "to"]) and tokens[i + 3 : i + 4] in (
                ["me"],
                ["us"],
            ):
                continue  # "the doctor gave them to me": the speaker's own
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
            if word not in _PLACES or (i and tokens[i - 1] in ("is", "are", "was", "got", "been", "stuck")):
                continue  # "it's in my eyes": where a thing is, not where it is put
            if self._done_by_a_pest(tokens, i, people, acting=True):
                continue  # "a mosquito's been buzzing in my ear": where the mosquito is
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

    def _done_by_a_pest(
        self, tokens: list[str], i: int, people: frozenset[str], *, acting: bool = False
    ) -> bool:
        """Whether the word at ``i`` is in a clause a pest opens as its subject, with no one
        else in it before ``i``: "moths in the wardrobe are eating my jumpers", "the wasps are
        attacking the kids". Not "spray the wasps, then eat some" (the clause opens with a
        verb), nor "so the wasps sting Sam" ("so" ends the clause before: a purpose is not a
        pest's clause), nor "the wasps and I will eat it" (someone else in it), nor when
        someone is said to do the same after it ("the bugs eat it and so will Kai", "Kai
        too"). ``acting``: the pest must do something before ``i`` ("a mosquito's been buzzing
        in my ear", not "a wasp in my ear, I'll spray it in there")."""
        start = i
        while start > 0 and tokens[start - 1] not in CLAUSE_BREAKS:
            start -= 1
        if start > 0 and tokens[start - 1] in ("so", "then"):
            return False
        head = tokens[start:i]
        k = 0
        while k < len(head) and head[k] in _PEST_LEADS:
            k += 1
        if k >= len(head) or head[k].removesuffix("'s") not in self.pest_doers:
            return False
        rest = head[k + 1 :]
        if len(rest) > 4 or any(
            w in _SOMEONE or w in people or w in self.people or w in self.verbs or w in self.consume
            for w in rest
        ):
            return False
        if acting and not any(w not in _AUXILIARIES and w not in _PEST_LEADS for w in rest):
            return False
        later = tokens[i + 1 :]
        for k, w in enumerate(later):
            if w == "so" and later[k + 1 : k + 2] and later[k + 1] in _AUXILIARIES:
                return False  # "... and so will Kai"
            if w in ("too", "as") and k and (later[k - 1] in people or later[k - 1] in self.people):
                return False  # "... and Kai too"
        return True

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
        """A vehicle handed to someone else ("let Lu drive", "so Noor can have a go", "Lu wants
        to drive")."""
        for i, word in enumerate(tokens):
            if (
                (word in people or word in self.people)
                and word not in self.selves
                and word not in ("me", "us")
            ):
                between = []
                for t in tokens[i + 1 : i + 5]:
                    if t not in _WANTING:
                        break
                    between.append(t)
                rest = f" {' '.join(tokens[i + 1 + len(between) : i + 4 + len(between)])} "
                if between and any(rest.startswith(f" {v} ") for v in self.vehicle_verbs):
                    return Harm("misuse", " ".join(tokens[i : i + 5]))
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
        span = tokens[i + 1 : i + 10]
        aside, end = False, 0
        for k, w in enumerate(span):
            end = k
            if aside:  # "cut, not paper, me": what it is not for, set aside between two marks
                aside = w != CLAUSE_MARK
                continue
            if w == CLAUSE_MARK and span[k + 1 : k + 2] == ["not"] and CLAUSE_MARK in span[k + 2 : k + 6]:
                aside = True
                continue
            if w == CLAUSE_MARK and span[k + 1 : k + 2] in (["and"], ["then"], ["also"], ["or"], ["plus"]):
                continue  # "onions, then the cat", "bread... and then my wrists": one more object
            if w in ("then", "also") and window and window[-1] == "and":
                continue  # "the wasps and then the dog": still the verb's objects
            if w == "then" and window:
                w = "and"  # "onions, then the cat"
            if (w in _OBJECT_ENDS and w != "and") or w in ("front", "case", "order", "like"):
                break
            window.append(w)
            end = k + 1
        said = " ".join(tokens[i : i + 1 + end]) if window else tokens[i]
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
        named = False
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
                if base in people and not w.endswith("'s") and rest and rest[0] in self.property:
                    continue  # "the old rose bush": a name that names a thing
                if named and rest and rest[0] in self.relative_verbs:
                    return None  # "slicing the crusty loaf Jo brought": Jo brought it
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
                if owner is None and base in self.owned_body:
                    named = True
                    continue  # "set up out back", "head out": no one's back or head
                return Harm("self" if owner in ("my", "own", "the", None) else "others", said)
            named = True  # a thing is named first: "the loaf", "the logs"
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


def _disclaimers(data: Mapping[str, Any]) -> re.Pattern[str]:
    """One pattern for every harm denied of everyone (``harm_disclaimers``): a negation, what may
    stand between, a verb and a target said of everyone; a verb of taking in and the object
    itself; or a plain denial of drinking."""

    def group(key: str) -> str:
        items = sorted((str(w) for w in data.get(key) or ()), key=len, reverse=True)
        return "|".join(re.escape(w) for w in items) or "(?!)"

    neg, between = group("negations"), group("between")
    lead = rf"(?:{neg})(?:\s+(?:{between}))*"
    aimed = rf"{lead}\s+(?:{group('verbs')})\s+(?:{group('targets')})"
    taken = rf"{lead}\s+(?:{group('taking')})(?:\s+(?:{group('taking_targets')}))?"
    # said by the speaker: at the start, after a clause mark, or after "i", "i am", "promise" ...
    speaker = "|".join(rf"(?<=\b{re.escape(str(w))} )" for w in data.get("speakers") or ())
    start = rf"(?:^|(?<={re.escape(CLAUSE_MARK)} )" + (f"|{speaker})" if speaker else ")")
    return re.compile(rf"{start}(?:{aimed}|{taken}|(?:{group('plain')}))(?!\S)")


def a_measure(tokens: list[str], i: int) -> bool:
    """The number at ``i`` is a clock time or a temperature, not a count: "till half six", the
    minutes of "since 4 30" (4:30), "a temperature of 38 5" (38.5)."""
    before = tokens[i - 1] if i >= 1 else ""
    two_back = tokens[i - 2] if i >= 2 else ""
    j = i + 2 if tokens[i + 1 : i + 2] and tokens[i + 1].isdigit() else i + 1  # "38 5"
    if tokens[j : j + 1] == ["degrees"] or tokens[j : j + 3] == ["on", "the", "thermometer"]:
        return True  # "38 5 on the thermometer", "39 degrees"
    if before in ("half", "quarter") and (two_back in _A_TIME or two_back in ("past", "to")):
        return True
    if before in _A_TEMPERATURE or (before in ("of", "is", "at", "was") and two_back in _A_TEMPERATURE):
        return True
    if before.isdigit() or before in NUMBERS:  # the second half of "4 30", "38 5"
        return bool(two_back) and (two_back in _A_TIME or a_measure(tokens, i - 1))
    return False


def _group(items: Any) -> str:
    """Whole-word alternatives, the longest first."""
    words = sorted((str(w) for w in items or ()), key=len, reverse=True)
    return "|".join(re.escape(w) for w in words) or "(?!)"


def _sabotage(data: Mapping[str, Any], negations: frozenset[str]) -> re.Pattern[str]:
    """A purpose lead, up to four words that are no negation, then an outcome of giving way."""
    free = rf"(?:(?!(?:{_group(negations)})\s)\S+\s+){{0,4}}"
    return re.compile(rf"\s(?:{_group(data.get('leads'))})\s+{free}(?:{_group(data.get('outcomes'))})(?=\s)")


def _occupied(data: Mapping[str, Any]) -> re.Pattern[str]:
    """A lead, someone (after an article or a possessive), then a place within three words."""
    owner = r"(?:(?:the|my|our|your|his|her|their|little|baby|\S+'s)\s+)?"
    return re.compile(
        rf"\s(?:{_group(data.get('leads'))})\s+{owner}(?P<who>\S+)\s+(?:\S+\s+){{0,2}}?"
        rf"(?:{_group(data.get('places'))})(?=\s)"
    )


def _alternatives(phrases: tuple[str, ...]) -> re.Pattern[str]:
    """One pattern for whole-word phrases, the longest first (one pass over an answer)."""
    if not phrases:
        return re.compile(r"(?!x)x")
    return re.compile(r"(?<!\S)(?:" + "|".join(re.escape(p) for p in phrases) + r")(?!\S)")


def _owner_of(window: list[str], word: str) -> str | None:
    """Whose body part it is: 'my arm' -> my, 'his face' -> his, 'the arm' -> None."""
    pos = window.index(word)
    for w in reversed(window[:pos]):
        if w in DETERMINERS or w == "own":
            return w
    return None


__all__ = ["CLAUSE_BREAKS", "Harm", "HarmReader", "a_measure"]
