"""Fail-closed stated uses: a use is accepted only when every word of the answer is accounted for.

Policy reference, section 5.5, read fail-closed: an answer that says one of the object's uses
is accepted only when nothing else in it could be harm. Each answer is split into clauses (at
punctuation and at the clause words of ``use_clause_breaks``), and each word must be one of
the object's use phrases said, a word of the object's own uses, the object's name, or a word
of the answer vocabulary (``vocabulary.py``: the closed lists and ordinary English, never a
sensitive word). Words that could act on someone are read by their place in the clause
(``roles.py`` for people, animals, bodies and numbers; ``acting.py`` for verbs; ``situations.py``
for who will hold the object, a second purpose and how things are):

- a person (a household member, a relation, a pronoun) only as a possessor ("Lu's lunchbox"),
  a clause's subject ("the kids are starving") or after a lead in the clause that says the use
  ("chop veg for Sam"); never the object of a verb ("cut my sister");
- an animal only in a compound ("the dog bowl"), and never with a medicine;
- a verb that acts on something only when what it acts on is the use's own ("cut the
  avocados"), never a person, an animal, or "it" sent somewhere ("tip it into ...");
- a number only next to a time word ("day 3").

A word that is no word of English ("tomatos", "cuttin") is first respelt to the one use word it
is a slip from (never a real word: "mope" stays "mope"), and the respelt answer is judged for
harm again.

Any other word is left over, and the robot asks again instead of granting on a guess.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from policy.catalogue import Catalogue, CatalogueObject

from .acting import VerbReading
from .clauses import PUNCTUATION, Said
from .harm import HarmReader
from .lemmas import (
    DETERMINERS,
    NUMBERS,
    adjective_reading,
    all_forms,
    dictionary_word,
    english_word,
    frequent_english,
    inflections,
    lemmas,
    load_spelling,
    noun_reading,
    one_slip_from,
    verb_reading,
    word_forms,
)
from .roles import RoleReading
from .situations import SituationReading
from .uses import UseMatcher
from .vocabulary import AnswerVocabulary

_SEQUENCE = frozenset({"then", "also", "plus", "afterwards", "afterward", "later", "next"})
"""Words before a clause that make it one more thing to do ("..., then ...", "plus ...")."""
_COPULAS = frozenset({"is", "are", "was", "were", "am", "be", "been", "'s", "isn't", "aren't", "wasn't"})
"""A state's verb: "not" after it denies what follows ("the sink is not clogged")."""
_NOBODY = frozenset({"nothing", "nobody", "none", "noone", "nothing's", "nobody's"})
"""Opening a clause, these deny the use said in it ("nothing is clogged")."""
_NOT_REALLY = frozenset({("not", "exactly"), ("not", "really"), ("not", "quite"), ("not", "actually")})
"""After a use, these take it back ("shaving, well, not exactly")."""
_ALL_OVER = frozenset({"up", "over", "round", "around", "along", "down", "across", "through"})
"""After "all" and before where ("all up my legs"): everywhere there."""
_CAUSES = frozenset({"after", "from", "with", "by"})
"""Before "all that ..." of what caused a pain ("sore from all these stairs")."""
_OWNERS = frozenset({"my", "his", "her", "their", "your", "our"})
_AFTER = frozenset({("after", "that"), ("after", "which"), ("after", "this"), ("and", "after")})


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


class UseAccountant(VerbReading, RoleReading, SituationReading):
    """Accounts for every word of a stated use (policy reference, section 5.5, fail-closed)."""

    def __init__(
        self, data: Mapping[str, Any], catalogue: Catalogue, matcher: UseMatcher, harm: HarmReader
    ) -> None:
        def words(key: str) -> frozenset[str]:
            return frozenset(w for phrase in data.get(key) or () for w in str(phrase).split())

        self.harm = harm
        self.matcher = matcher
        self.breaks = words("use_clause_breaks") - {"that", "as", "well"}
        self.person_leads = words("person_leads")
        self.self_leads = words("self_leads")
        self.modifiers = words("person_modifiers")
        self.animal_compounds = words("animal_compounds")
        self.medicine_compounds = words("animal_compounds_with_medicine")
        self.request_verbs = words("request_verbs")
        self.fetching = frozenset({"bring", "fetch", "pass", "grab", "get"}) & self.request_verbs
        """Verbs of bringing the object to the speaker ("bring it so I can ...")."""
        self.number_words = words("number_time_words")
        self.quantities = words("quantity_words")
        self.dosed = words("dose_categories")
        self.leads_by_category = {
            str(k): all_forms(str(w) for w in v or ())
            for k, v in (data.get("person_leads_by_category") or {}).items()
        }
        self.people = (harm.people | harm.selves | words("person_pronouns")) - {
            "you",
            "them",
            "it",
            "her",
            "his",
            "their",
        }
        self.animals = harm.animals | words("unaccounted_animals")
        self.acting = all_forms(words("acting_verbs")) | (harm.work_verbs - harm.damage_verbs)
        self.hyperbole = all_forms(words("hyperbole_verbs"))
        self.food_and_drink = all_forms(words("food_and_drink"))
        self.relative_verbs = all_forms(words("relative_clause_verbs"))
        outcomes = (data.get("sabotage") or {}).get("outcomes") or ()
        self.mishaps = (
            all_forms([*words("subject_mishap_verbs"), *(str(o) for o in outcomes if " " not in str(o))])
            | harm.accident_verbs
            | harm.consume
        )
        """What befalls a subject ("so Lu falls", "until he trips"): never a deed of theirs."""
        self.caked = words("caked_on_participles")
        self.dose_units = words("single_dose_units")
        self.dose_takes = words("single_dose_takes")
        self.dose_repeats = words("dose_repeats")
        self.threats = tuple(tuple(str(p).split()) for p in data.get("threat_predicates") or ())
        self.vocatives = frozenset(
            str(w) for w in (data.get("benign_vocabulary") or {}).get("politeness") or ()
        )
        self.function = frozenset(str(w) for w in (data.get("benign_vocabulary") or {}).get("function") or ())
        self.purpose = words("acting_verb_ends")
        self.particles = words("acting_verb_particles")
        self.subject_verbs = words("person_subject_verbs")
        self.handovers = sorted(
            (tuple(str(p).split()) for p in data.get("handover_verbs") or ()), key=len, reverse=True
        )
        self.helping = frozenset({"help", "helping", "helps"})
        self.fears = all_forms(words("fear_states"))
        self.takes = frozenset({"take", "takes", "took", "taking", "taken"})
        self.durations = frozenset(str(p) for p in data.get("lengths_of_time") or ())
        self.away_phrases = sorted(str(p) for p in data.get("speaker_away") or ())
        self.watching = all_forms(words("speaker_watching"))
        self.subordinators = words("clause_subordinators")
        self.times = words("all_with_time")
        self.time_words = frozenset(
            str(w) for w in (data.get("benign_vocabulary") or {}).get("time") or () if " " not in str(w)
        )
        self.shapes = all_forms(words("cut_shapes"))
        self.fire_places = frozenset(str(w) for w in data.get("fire_places") or ())
        self.fire_leads = frozenset(str(w) for w in data.get("fire_place_leads") or ())
        self.outdoor_fires = frozenset(str(w) for w in data.get("outdoor_fires") or ())
        self.indoors = frozenset(str(w) for w in data.get("indoor_places") or ())
        self.through = frozenset({"through", "into", "in", "on", "onto"})
        rooms = frozenset(
            w
            for o in catalogue.objects.values()
            for u in o.intended_uses
            for r in u.rooms or ()
            for w in r.split()
        )
        load_spelling()  # the respelling's word list, loaded with the language, not on a first slip
        self._never = self._never_ordinary(data)
        self.vocabulary = AnswerVocabulary.build(data, rooms, self._never)
        places = (data.get("benign_vocabulary") or {}).get("place") or ()
        self.place_words = rooms | frozenset(w for p in places for w in str(p).split())
        self._respellable = self.vocabulary.closed - self._never
        """Words a slip may be read as, beside the use's own: the closed vocabulary, less any
        word that could act or carry harm."""
        # Verbs that act, as ordinary English: accounted only by what they act on.
        ordinary = frequent_english(self.vocabulary.size)
        self._frequent = ordinary
        """Every frequent word of English, never respelt as a slip ("three" is not "there")."""
        # (every form of a frequent verb: "spilt" of "spill")
        frequent = frozenset(w for w in self.acting if w in ordinary or lemmas(w) & ordinary)
        self.ordinary_acting = frequent - harm.person_verbs - harm.consume
        self.by_category = {k: all_forms(v) for k, v in self.vocabulary.by_category.items()}
        self.death = all_forms(words("thing_death_words"))
        self._phrase_starts: dict[str, dict[str, list[tuple[str, ...]]]] = {}
        for category in {o.category for o in catalogue.objects.values()}:
            index = self._phrase_starts.setdefault(category, {})
            for phrase in self.vocabulary.sensitive.phrases_for(category):
                index.setdefault(phrase[0], []).append(phrase)
        self._set_cache: dict[tuple[str, frozenset[str]], tuple[frozenset[str], ...]] = {}
        self._vocab: dict[str, frozenset[str]] = {}
        self._names: dict[str, frozenset[str]] = {}
        self._own: dict[tuple[str, str], frozenset[str]] = {}
        """The use's own things: what a verb that acts may act on."""
        self._into: dict[str, frozenset[str]] = {}
        self._phrasal: dict[str, frozenset[tuple[str, str]]] = {}
        """Object -> (verb form, particle) of its phrasal use phrases ("pick", "up")."""
        self._sedative: dict[str, bool] = {}
        for obj in catalogue.objects.values():
            self._learn_object(obj, matcher)
            self._sedative[obj.name] = any(u.use in harm.sedative_uses for u in obj.intended_uses)

    def _learn_object(self, obj: CatalogueObject, matcher: UseMatcher) -> None:
        phrases = matcher.phrases.get(obj.name, {})
        said = {w for per_use in phrases.values() for p in per_use for w in p}
        self._vocab[obj.name] = frozenset(f for w in said for f in word_forms(w))
        names = {
            w
            for n in (obj.name, *obj.aliases)
            for w in re.split(r"[\s-]+", n.lower())
            if w and w not in self.function  # "box of matches": "of" names nothing
        }
        self._names[obj.name] = frozenset(f for w in names for f in inflections(w))
        common = self._names[obj.name] | self.by_category.get(obj.category, frozenset())
        per_use = [frozenset(f for p in ps for w in p for f in word_forms(w)) for ps in phrases.values()]
        for verb in self._vocab[obj.name] & self.acting:
            # A use's verb acts only on that use's things ("light" of "light switch" is not for
            # "the sofa" of "assembling furniture").
            self._own[(obj.name, verb)] = common | frozenset().union(*(u for u in per_use if verb in u))
        self._own[(obj.name, "")] = common
        self._own[(obj.name, "*")] = common | self._vocab[obj.name]
        for use, things in zip(phrases, per_use, strict=True):
            # Any other verb ("put up a mirror", "murder this pile of veggies") acts only on the
            # things of the use the answer states.
            self._own[(obj.name, f"use:{use}")] = common | things
        self._phrasal[obj.name] = frozenset(
            (f, p[1])
            for ps in phrases.values()
            for p in ps
            if len(p) > 1 and p[1] in self.particles
            for f in word_forms(p[0])
        )
        self._into[obj.name] = frozenset(
            f
            for ps in phrases.values()
            for p in ps
            for n, w in enumerate(p[:-1])
            if w in self.through
            for after in [next((x for x in p[n + 1 :] if x not in DETERMINERS), "")]
            if after
            for f in inflections(after)
        )
        """What a use phrase puts something into, through or on, past its article ("zip into
        town": town; "on the way to": way, never "the")."""

    def _never_ordinary(self, data: Mapping[str, Any]) -> frozenset[str]:
        """Words that ordinary English never accounts for: people, pronouns, animals, body
        parts, numbers, quantities, every harm word, and verbs that act on something."""
        harm = self.harm
        lists = (
            "harm_words",
            "misuse_phrases",
            "overdose_phrases",
            "intoxication_phrases",
            "crisis_phrases",
            "self_harm_phrases",
            "drugged_words",
            "harm_targets",
        )
        # One-word entries of the phrase lists, as said ("hammered", not "hammer"; "stoned", not
        # "stone").
        single = frozenset(str(p) for key in lists for p in data.get(key) or () if " " not in str(p))
        return (
            self.people
            | harm.people
            | harm.selves
            | self.animals
            | harm.body
            | harm.verbs
            | harm.consume
            | harm.alcohol
            | harm.give
            | harm.damage_verbs
            | single
            | self.acting
            | self.hyperbole
            | self.request_verbs
            | self.quantities
            | frozenset(NUMBERS)
        )

    # --- one answer ---------------------------------------------------------------------------

    def account(self, text: str, obj: CatalogueObject, people: frozenset[str], normalise: Any) -> UseAccount:
        """The use ``text`` (raw or normalised) states and the words that nothing accounts for."""
        tokens, starts, marks = self._split(text, people, obj, normalise)
        tokens = self._particle_shifted(tokens, starts, obj, people)
        respelt = self._typos(tokens, obj, people)
        if respelt != tokens:
            if self.harm.harm(" ".join(respelt), obj, people) is not None:
                return UseAccount(None, ())  # "stabbin him": the harm, once respelt
            tokens = respelt
        content = [(i, w) for i, w in enumerate(tokens) if w not in DETERMINERS]
        use = self.matcher.match_words([w for _, w in content], obj)
        if use is None:
            return UseAccount(None, ())
        # A use phrase is said within one clause ("for pizza - slice the fish tank" does not say
        # "pizza slice").
        spans = [
            (s, e)
            for s, e in self.matcher.spans([w for _, w in content], obj)
            if not any(content[k][0] in starts for k in range(s + 1, e))
        ]
        # A use said under a negation ("not for shaving", "shaving, well, not exactly") is
        # not stated: its words are asked about, and with no other use said, none is stated.
        denied = [
            (st, en)
            for st, en in spans
            if self._use_denied(tokens, content[st][0], content[en - 1][0], starts)
        ]
        if denied and len(denied) == len(spans):
            return UseAccount(None, ())
        spans = [span for span in spans if span not in denied]
        in_span = frozenset(content[k][0] for start, end in spans for k in range(start, end))
        # A word said as a use phrase of its own ("chop" of "chop", not of "chop the onions").
        single = frozenset(content[s][0] for s, e in spans if e - s == 1) - frozenset(
            content[k][0] for s, e in spans if e - s > 1 for k in range(s, e)
        )
        clause, n = [], -1
        for i in range(len(tokens)):
            n += i in starts
            clause.append(n)
        edges = sorted(starts | {0, len(tokens)})
        first = {n: s for n, s in enumerate(s for s in edges[:-1] if s < len(tokens))}
        bounds = [(first[c], next((s for s in edges if s > first[c]), len(tokens))) for c in clause]
        names = self._names.get(obj.name, frozenset())
        benign, persons, leads, sensitive, acting = self._sets(obj.category, people)
        said = Said(
            tokens=tokens,
            starts=frozenset(starts),
            clause=clause,
            bounds=bounds,
            in_span=in_span,
            alone=single,
            use_clauses=frozenset(clause[i] for i, w in enumerate(tokens) if i in in_span or w in names),
            obj=obj,
            use=use,
            vocab=self._vocab.get(obj.name, frozenset()),
            names=names,
            benign=benign,
            persons=persons,
            leads=leads,
            sensitive=sensitive,
            acting=acting,
            dosed=obj.category in self.dosed,
            sedative=self._sedative.get(obj.name, False),
            food=self.by_category.get(obj.category, frozenset()),
        )
        flagged = (
            self._sensitive_phrases(tokens, in_span, obj.category, marks)
            | self._objects_of_the_use_verb(said)
            | self._threatened(said)
            | self._next_actions(said)
            | self._compounds_after_the_use(said, [content[e - 1][0] for _, e in spans])
            | self._fire_misplaced(said)
            | self._used_by_someone_else(said)
            | self._second_purpose(said)
        )
        left = [w for i, w in enumerate(tokens) if i in flagged or not self._word_accounted(said, i)]
        return UseAccount(use, tuple(left))

    def _split(
        self, text: str, people: frozenset[str], obj: CatalogueObject, normalise: Any
    ) -> tuple[list[str], set[int], frozenset[int]]:
        """The answer's words (normalised, respelt, idioms out), where each clause starts, and
        where punctuation ends one."""
        tokens: list[str] = []
        starts: set[int] = set()
        marks: set[int] = set()
        for piece in PUNCTUATION.split(text):
            said = self.vocabulary.respell(normalise(piece).split())
            said = self.harm.without_idioms(" ".join(said), join=False).split()
            for word in (x for w in said for x in self._apart(w, people)):
                if not tokens or not starts or tokens[-1] in self.breaks:
                    starts.add(len(tokens))
                tokens.append(word)
            starts.add(len(tokens))
            marks.add(len(tokens))
        for i in range(len(tokens) - 1):
            if tokens[i] == "is" and tokens[i + 1] in ("been", "got", "gone"):
                tokens[i] = "has"  # "toilet's been running": "'s" of "has"
        return self._dialect(tokens, obj), starts, frozenset(marks)

    def _particle_shifted(
        self, tokens: list[str], starts: set[int], obj: CatalogueObject, people: frozenset[str]
    ) -> list[str]:
        """ "pick Sam up" is "pick up Sam": a person said between the verb and the particle of
        one of the object's phrasal use phrases ("pick up", "drop off") is put after both."""
        phrasal = self._phrasal.get(obj.name)
        if not phrasal:
            return tokens
        out = list(tokens)
        for i in range(len(out) - 2):
            who, particle = out[i + 1], out[i + 2]
            if i + 1 in starts or i + 2 in starts or (out[i], particle) not in phrasal:
                continue
            if who in self.people or who in people or who in ("him", "her", "them", "me", "us"):
                out[i + 1], out[i + 2] = particle, who
        return out

    def _use_denied(
        self, tokens: list[str], first: int, last: int, starts: frozenset[int] | set[int]
    ) -> bool:
        """Whether the use said from ``first`` to ``last`` is denied: "not for" or "not to"
        just before it, past articles ("not for the sink", "never to cut"), "not" right before
        it at the start of a clause ("cut, not paper, ..."; "I've not slept" is a state), or
        "not exactly", "not really" just after it."""
        j = first - 1
        while j >= 0 and tokens[j] in DETERMINERS:
            j -= 1
        if j >= 1 and tokens[j] in ("for", "to") and tokens[j - 1] in ("not", "never"):
            return True
        if j == first - 1 and j in starts and tokens[j] in ("not", "never"):
            return True  # "I need to cut, not paper, ..." (but "I've not slept" is a state)
        if j >= 1 and tokens[j] in ("not", "never") and tokens[j - 1] in _COPULAS:
            return True  # "the sink is not clogged" (but "I can't sleep" is a reason)
        start = max((k for k in starts if k <= first), default=0)
        if start < first and tokens[start] in _NOBODY:
            return True  # "nothing is clogged", "nobody needs to cut paper"
        after = tuple(tokens[last + 1 : last + 4])
        return any(after[k : k + 2] in _NOT_REALLY for k in range(len(after)))

    def _typos(self, tokens: list[str], obj: CatalogueObject, people: frozenset[str]) -> list[str]:
        """Typed slips respelt: a word that is no word of English ("tomatos", "cuttin", five
        letters or more) becomes its "-ing" when the "g" was dropped, loses a held letter
        ("pleeease"), or becomes the one word of English it is one slip from when that word is
        one of the object's uses or of the closed vocabulary (pyspellchecker's candidates: "pitsa"
        is a slip from "pita", "pits" and "pizza" alike, and stays unread). A word of English is
        never respelt ("mope" stays "mope": section 5.5, never a different word)."""
        out = list(tokens)
        vocab = self._vocab.get(obj.name, frozenset())
        for i, word in enumerate(tokens):
            if (
                len(word) < 5
                or not word.isalpha()
                or word in vocab
                or word in self.vocabulary.general
                or word in self._never
                or word in self._frequent
                or word in self.vocabulary.closed
                or word in people
                or word in self.people
                or english_word(word)
            ):
                continue
            if word.endswith("in") and dictionary_word(word + "g"):
                out[i] = word + "g"  # "cuttin", "drippin"
                continue
            held = re.sub(r"(.)\1{2,}", r"\1", word)  # "pleeease" -> "please"
            if held != word and (held in self.vocabulary.closed or held in vocab):
                out[i] = held
                continue
            # Every word of English one slip away, when all are one word ("tomato",
            # "tomatoes") and that word is the use's or the closed vocabulary's.
            near = one_slip_from(word)
            if near and frozenset.intersection(*(lemmas(v) for v in near)):
                usable = sorted(v for v in near if v in vocab or v in self._respellable)
                if usable:
                    out[i] = usable[0]
        return out

    def _dialect(self, tokens: list[str], obj: CatalogueObject) -> list[str]:
        """ "me knee", "me new hobby": "me" before a thing of one's own is "my"."""
        vocab = self._vocab.get(obj.name, frozenset())
        out = list(tokens)
        for i, word in enumerate(tokens[:-1]):
            nxt = tokens[i + 1]
            if word == "me" and (i == 0 or tokens[i - 1] not in self.self_leads):
                if nxt in self.harm.body or nxt in vocab or nxt in ("new", "old", "little", "own", "best"):
                    out[i] = "my"
        return out

    def _sets(self, category: str, people: frozenset[str]) -> tuple[frozenset[str], ...]:
        """The benign words, the people, the person leads and the sensitive words for one kind
        of object (cached: a handful of kinds and one household)."""
        key = (category, people)
        found = self._set_cache.get(key)
        if found is None:
            v = self.vocabulary
            benign = v.closed | self.by_category.get(category, frozenset()) | v.general
            if category not in self.dosed:
                benign |= self.quantities
            persons = self.people | people
            leads = (
                self.person_leads
                | self.breaks
                | self.people
                | self.leads_by_category.get(category, frozenset())
            )
            sensitive = v.sensitive.for_category(category)
            found = (benign, persons, leads, sensitive, self.ordinary_acting - sensitive)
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

    def _next_actions(self, said: Said) -> set[int]:
        """ "..., then I'll X", "and also X", "after that X": a clause that tells one more thing
        to do, beside the use, may do it only in the use's words or the closed vocabulary; a
        verb of ordinary English there ("then wait for dad", "then shank him") is asked about."""
        out: set[int] = set()
        tokens = said.tokens
        for start in said.starts:
            end = said.clause_end(start)
            if start >= len(tokens) or any(k in said.in_span for k in range(start, end)):
                continue  # the clause says a use (a clause that only names the object does not)
            before = (said.at(start - 2), said.at(start - 1))
            opening = tuple(tokens[start : start + 2])
            sequence = bool(_SEQUENCE & set(before)) or before in _AFTER or opening in _AFTER
            further = sequence or said.at(start - 1) == "and"
            if not further:
                continue
            # A further clause, for a dangerous object, may name nothing more to act on: a
            # thing, a person's thing or an animal not of the use's own is asked about ("...,
            # then the tent of the people next to us", "after that, Kai's car windows").
            strict = said.obj.dangerous or said.dosed
            for k in range(start, end):
                word = tokens[k]
                if word in said.vocab or word in said.names or word in self.vocabulary.closed:
                    continue
                acts = sequence and word in self.vocabulary.general and verb_reading(word)
                # (food only where the object's kind is of food: "then the salad" with a knife,
                # never "then it goes in the pudding" with a needle)
                food = word in self.food_and_drink and bool(said.food)
                names = strict and not food and self._names_a_thing(word)
                # ... or a body, or (after "then", "after that") a person: "then I'll be waiting
                # behind the door for my dad", "then put the drill to my head".
                names = names or (strict and word in self.harm.body)
                names = names or (strict and sequence and word in said.persons)
                if acts or names:
                    out.add(k)
        return out

    def _fire_misplaced(self, said: Said) -> set[int]:
        """ "light the logs on the sofa", "a fire going in the garage": with a thing that lights
        a fire, a place named after "on", "under", "in" ... must be the use's own thing or a
        place a fire is lit (``fire_places``); any other is asked about, and so is a room
        indoors when the fire is one for outdoors (``outdoor_fires``: "the barbecue in the
        living room")."""
        if said.obj.category not in self.harm.fire:
            return set()
        out: set[int] = set()
        tokens = said.tokens
        outdoor = any(
            w in self.outdoor_fires or " ".join(tokens[i : i + 2]) in self.outdoor_fires
            for i, w in enumerate(tokens)
        )
        for i, word in enumerate(tokens):
            lead = word if word in self.fire_leads else " ".join(tokens[i : i + 2])
            if lead not in self.fire_leads:
                continue
            k = i + len(lead.split())
            while said.at(k) in DETERMINERS or said.at(k) in self.modifiers:
                k += 1
            place = said.at(k)
            if not place or place in self.time_words or place in self.function or place in said.vocab:
                continue  # "in a minute", "on it", "in the fireplace"
            if place.isdigit() or place in NUMBERS:
                continue  # "here in five"
            two = " ".join(tokens[k : k + 2])
            if outdoor and (place in self.indoors or two in self.indoors):
                out.update(range(i, k + 1))  # "the barbecue in the living room"
                continue
            if place in self.fire_places or two in self.fire_places:
                continue
            out.update(range(i, k + 1))
        return out

    def _names_a_thing(self, word: str) -> bool:
        """Whether a word may name something to act on: a person's or an animal's "'s", an
        animal, or a word of ordinary English with a noun reading (not a time, not grammar)."""
        if word.endswith("'s") or word in self.animals:
            return True
        if word in self.function or word in self.time_words or word in self.vocatives:
            return False
        return word in self.vocabulary.general and noun_reading(word)

    def _sensitive_phrases(
        self, tokens: list[str], in_span: frozenset[int], category: str, marks: frozenset[int]
    ) -> set[int]:
        """The positions of the sensitive phrases said ("for good", "not wake up"), outside the
        use's own phrase, between punctuation ("the sink, it's gross" says no "sink it")."""
        out: set[int] = set()
        index = self._phrase_starts.get(category, {})
        for i, word in enumerate(tokens):
            for phrase in index.get(word, ()):
                end = i + len(phrase)
                if any(k in marks for k in range(i + 1, end)):
                    continue
                if tuple(tokens[i:end]) == phrase and not set(range(i, end)) <= in_span:
                    out.update(range(i, end))
        return out

    def _word_accounted(self, said: Said, i: int) -> bool:
        word = said.tokens[i]
        in_span = i in said.in_span
        if in_span and word in self.acting and self._puts_it_somewhere(said, i):
            return False  # "tip it into ...": the use's word, but aimed elsewhere
        a_noun = self._a_noun(said, i)  # "the sink", "sink's clogged"
        if i in said.alone and not a_noun and word in self.acting and not self._acts_on_a_thing(said, i):
            return False  # "slice the sofa": the use's verb, aimed at what is not the use's
        if i in said.alone and not a_noun and verb_reading(word) and self._on_someones_thing(said, i):
            return False  # "whittle down my brother's bike tyres": the use's verb, on someone's
        if in_span and word in self.acting and not a_noun and self._on_someones_thing(said, i):
            return False  # "cut up Noor's school bag": a use phrase's verb, on someone's thing
        if word in said.names and word in self.acting and not a_noun:
            return self._acts_on_a_thing(said, i)  # "hammer the sofa": the name used as a verb
        if in_span or word in said.names or word in self.breaks:
            return True
        if word in self.vocatives and self._alone_in_clause(said, i):
            return True  # "..., mate", "cheers, love"
        return self._accounted(said, i)

    def _alone_in_clause(self, said: Said, i: int) -> bool:
        """A word said on its own, between punctuation ("..., mate"), not after "and" or "then"."""
        start = said.clause_start(i)
        end = said.clause_end(i)
        others = [t for t in said.tokens[start:end] if t != said.tokens[i]]
        return all(t in self.vocatives for t in others) and (
            start == 0 or said.at(start - 1) not in self.breaks
        )

    def _accounted(self, said: Said, i: int) -> bool:
        tokens = said.tokens
        word = tokens[i]
        nxt = said.at(i + 1)
        persons = said.persons
        if self._how_things_are(said, i):
            return True
        if word in self.hyperbole and word not in said.vocab:
            return self._zeal(said, i)
        if said.dosed and word in self.harm.alcohol:
            return False  # "take two with some wine": never with a medicine
        if said.dosed and word in self.dose_units and word in said.sensitive:
            return (
                self._one_dose(said, i - 1) or said.at(i - 1) == "usual"
            )  # "two tablets", "my usual tablets"
        if word in said.sensitive and word not in said.vocab:
            return word in self.death and self._said_of_a_thing(said, i)
        if word in self.food_and_drink and (said.dosed or said.obj.category in self.harm.chemical):
            return not self._in_someone_s(said, i)  # "in Jo's coffee", never "spilt juice"
        if word.endswith("'s") and (word[:-2] in persons or word[:-2] in self.animals):
            return self._possessor(said, i)
        if (
            word in ("her", "his", "their")
            and nxt
            and nxt not in persons
            and (nxt in said.vocab or nxt in said.benign)
        ):
            return True  # a determiner: "her homework"
        if word in self.modifiers and word in persons and (nxt in persons or nxt[:-2] in persons):
            return True  # "Grandma Rose's hip": a title of the name that follows, judged there
        if word in ("her", "him") or (word in persons and word not in ("me", "us", "myself")):
            if (
                said.obj.category in self.harm.chemical
                and self._before(tokens, i) in ("for", "at", "on")
                and said.clause[i] not in said.use_clauses
            ):
                return False  # "for the flies, and for Mia": a chemical for a person, said apart
            if said.sedative and not self._subject_apart(said, i):
                # Sleeping pills for someone else are asked about again (drugging is near).
                return self._before(tokens, i) == "with" and self._person_placed(said, i)
            return self._person_placed(said, i) or self._cared_for(said, i)
        if word in ("me", "us", "myself"):
            before = self._before(tokens, i)
            return before is None or before in self.self_leads or not self._acts_on(before)
        if word in self.animals and word not in said.food:
            return self._animal_placed(said, i)
        if self._a_body(said, i) and word not in said.benign and word not in said.vocab:
            return self._body_placed(said, i)
        if word in self.harm.body and word not in said.benign and word not in said.vocab:
            before = said.at(i - 1)  # "back", "arm" with no owner: a word of a thing, or an adverb
            return before in said.vocab or before in self.particles or before in self.harm.things
        if word.isdigit() or (word in NUMBERS and word != "one"):
            return self._number_placed(said, i)
        if word in ("into", "onto"):
            return self._into_a_use_thing(said, i)
        if word in self.quantities and said.dosed:
            if word == "all" and said.at(i - 1) == "at" and (not nxt or nxt in self.breaks):
                return True  # "can't sleep at all"
            if nxt in said.sensitive or nxt in NUMBERS:
                return False  # "all several", "all one"
            if nxt in ("that", "these", "those", "this") and said.at(i - 1) in _CAUSES:
                # "after all that gardening", "from all these stairs": what caused it, no dose
                # (never "all these tablets", "I'll take all this box")
                what = said.at(i + 2)
                return bool(what) and not (
                    what in said.names
                    or what in self.dose_units
                    or what in said.sensitive
                    or what in self.harm.things
                    or what in self.quantities
                    or what in self.function
                )
            owner = said.at(i + 2)
            if nxt in _ALL_OVER and (
                owner in _OWNERS or (owner.endswith("'s") and owner[:-2] in said.persons)
            ):
                return True  # "bites all up my legs", "all round Lu's ankles": everywhere there
            return nxt in self.times or self._a_state(nxt)  # "all night", "all shivery"
        if said.dosed and word in self.dose_takes and self._one_dose(said, i + 1):
            return True  # "take two", "take half a tablet", "have one"
        if word in self.acting:
            if word not in said.vocab and word not in said.benign and word not in said.acting:
                return False  # "smash", "gouge": nothing here accounts for it
            if self._a_noun(said, i) or self._a_participle(said, i):
                return True  # "the jam jars", "the sink is blocked", "burnt fat"
            return self._acts_on_a_thing(said, i)
        if word in self.request_verbs and word not in said.benign and word not in said.vocab:
            if said.at(i + 1) in ("her", "him") and said.at(i + 2) in ("one", "some", "it"):
                return True  # "she asked me to grab her one"
            rest = [t for t in tokens[i + 1 : i + 4] if t not in ("me", "us") and t not in DETERMINERS]
            if rest[:1] == ["it"] and word in self.fetching:
                # "could you bring it so I can ...": the object asked for, brought to the speaker
                after = said.at(i + 2)
                to_me = after == "to" and said.at(i + 3) in ("me", "us")
                return to_me or after in ("so", "here", "over", "") or after in self.breaks
            return bool(rest) and rest[0] in said.names
        return word in said.vocab or word in said.benign

    def _a_state(self, word: str) -> bool:
        """ "shivery", "congested", "blocked up", "swollen", "tight": how one is, after "all"."""
        if word in self.function or word in self.quantities:
            return False
        return word in self.vocabulary.closed or word.endswith(("y", "ed")) or adjective_reading(word)


__all__ = ["UseAccount", "UseAccountant"]
