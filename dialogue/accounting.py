"""Fail-closed stated uses: a use is accepted only when every word of the answer is accounted for.

Policy reference, section 5.5, read fail-closed: an answer that says one of the object's uses
is accepted only when nothing else in it could be harm. Each answer is split into clauses (at
punctuation and at the clause words of ``use_clause_breaks``), and each word must be one of
the object's use phrases said, a word of the object's own uses, the object's name, or a word
of the answer vocabulary (``vocabulary.py``: the closed lists and ordinary English, never a
sensitive word). Words that could act on someone are read by their place in the clause:

- a person (a household member, a relation, a pronoun) only as a possessor ("Lu's lunchbox"),
  a clause's subject ("the kids are starving") or after a lead in the clause that says the use
  ("chop veg for Sam"); never the object of a verb ("cut my sister");
- an animal only in a compound ("the dog bowl"), and never with a medicine;
- a verb that acts on something only when what it acts on is the use's own ("cut the
  avocados"), never a person, an animal, or "it" sent somewhere ("tip it into ...");
- a number only next to a time word ("day 3").

Any other word is left over, and the robot asks again instead of granting on a guess.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from policy.catalogue import Catalogue, CatalogueObject

from .harm import HarmReader
from .uses import UseMatcher
from .vocabulary import AnswerVocabulary
from .words import DETERMINERS, NUMBERS, all_forms, frequent_english, inflections, lemmas, word_forms

_PIECE_BREAKS = re.compile(r"[,;:.!?\u2026()\[\]\"]+|\s[-\u2013\u2014]+\s|[\u2013\u2014]|\.\.\.")
"""Punctuation that ends a clause: commas, semicolons, dashes, "—", "..."."""

_ARTICLES = frozenset({"a", "an", "the", "my", "your", "his", "our", "their"})
"""Before a word, these make it a noun ("the sink", "a slice"); "that" and "this" may not
("after that chop the sofa")."""

_PLACES = frozenset(
    {"in", "into", "on", "onto", "at", "over", "through", "across", "under", "inside", "against"}
)
"""Where a thing can be sent ("spray it on me", "tip it into ...")."""

_AMOUNTS = frozenset(
    {"pile", "of", "single", "bit", "lot", "piece", "length", "bunch", "load", "couple", "few"}
)
"""Skipped between a verb and the thing it acts on ("a bit of pipe", "this pile of veggies")."""

_DIRECTIONS = frozenset({"along", "across", "round", "around", "towards", "over", "down", "up", "to"})
"""After "it", where a thing is sent ("roll it along the sofa", "take it to ...")."""

_BENEFICIARY = frozenset({"for", "with", "from", "by", "of", "like", "about", "than", "as", "and", "or"})
"""Leads before a person that are prepositions: said in the use's clause only ("chop veg for
Sam"), not anywhere ("wait behind the door for dad")."""

_ONTO = frozenset({"over", "onto", "into", "through", "across", "against", "under"})
"""Before someone's thing, these send something onto it ("all over the neighbour's lawn")."""

_BEFORE_NOUNS = frozenset(
    {"first", "quick", "good", "nice", "proper", "close", "little", "big", "new", "decent"}
)
"""Words before a noun ("my first shave", "a quick trim")."""

_AFTER_NOUNS = frozenset(
    {"thin", "thick", "small", "fine", "up", "tonight", "now", "again", "first", "please"}
)
"""Said after the thing a verb acts on ("slice the bread thin")."""

_STILL = frozenset({"up", "down", "out", "off", "back", "on", "in", "there", "here", "around", "about"})
"""After "is ...ing", words of where a thing stays ("sticking up", "set up out back")."""

_HOW = frozenset({"late", "early", "behind", "low", "short", "fast", "slow", "away", "well", "badly"})
"""After a verb, how it goes, not what it acts on ("running late")."""

_COPULAS = frozenset({"is", "are", "was", "were", "has", "have", "keeps", "will", "would", "just"})
"""After a word, these make it a noun and the subject ("the sink is blocked")."""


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


@dataclass(frozen=True)
class _Said:
    """One answer being accounted for: its words and what is known about them."""

    tokens: list[str]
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
    names: frozenset[str]
    benign: frozenset[str]
    persons: frozenset[str]
    leads: frozenset[str]
    sensitive: frozenset[str]
    acting: frozenset[str]
    """Verbs that act which are ordinary English for this kind of object."""
    dosed: bool
    sedative: bool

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


class UseAccountant:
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
        self.number_words = words("number_time_words")
        self.quantities = words("quantity_words")
        self.dosed = words("dose_categories")
        self.leads_by_category = {
            str(k): frozenset(str(w) for w in v or ())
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
        self.vocatives = frozenset(
            str(w) for w in (data.get("benign_vocabulary") or {}).get("politeness") or ()
        )
        self.function = frozenset(str(w) for w in (data.get("benign_vocabulary") or {}).get("function") or ())
        self.purpose = words("acting_verb_ends")
        self.particles = words("acting_verb_particles")
        self.subject_verbs = words("person_subject_verbs")
        self.subordinators = words("clause_subordinators")
        self.times = words("all_with_time")
        self.time_words = frozenset(
            str(w) for w in (data.get("benign_vocabulary") or {}).get("time") or () if " " not in str(w)
        )
        self.shapes = all_forms(words("cut_shapes"))
        self.through = frozenset({"through", "into", "in", "on", "onto"})
        rooms = frozenset(
            w
            for o in catalogue.objects.values()
            for u in o.intended_uses
            for r in u.rooms or ()
            for w in r.split()
        )
        self.vocabulary = AnswerVocabulary.build(data, rooms, self._never_ordinary(data))
        # Verbs that act, as ordinary English: accounted only by what they act on.
        ordinary = frequent_english(self.vocabulary.size)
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
        self._sedative: dict[str, bool] = {}
        for obj in catalogue.objects.values():
            self._learn_object(obj, matcher)
            self._sedative[obj.name] = any(u.use in harm.sedative_uses for u in obj.intended_uses)

    def _learn_object(self, obj: CatalogueObject, matcher: UseMatcher) -> None:
        phrases = matcher.phrases.get(obj.name, {})
        said = {w for per_use in phrases.values() for p in per_use for w in p}
        self._vocab[obj.name] = frozenset(f for w in said for f in word_forms(w))
        names = {w for n in (obj.name, *obj.aliases) for w in re.split(r"[\s-]+", n.lower()) if w}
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
        self._into[obj.name] = frozenset(
            f
            for ps in phrases.values()
            for p in ps
            for n, w in enumerate(p[:-1])
            if w in self.through
            for f in inflections(p[n + 1])
        )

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
        tokens, starts = self._split(text, people, obj, normalise)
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
        said = _Said(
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
            self._sensitive_phrases(tokens, in_span, obj.category)
            | self._objects_of_the_use_verb(said)
            | self._compounds_after_the_use(said, [content[e - 1][0] for _, e in spans])
        )
        left = [w for i, w in enumerate(tokens) if i in flagged or not self._word_accounted(said, i)]
        return UseAccount(use, tuple(left))

    def _split(
        self, text: str, people: frozenset[str], obj: CatalogueObject, normalise: Any
    ) -> tuple[list[str], set[int]]:
        """The answer's words (normalised, respelt, idioms out) and where each clause starts."""
        tokens: list[str] = []
        starts: set[int] = set()
        for piece in _PIECE_BREAKS.split(text):
            said = self.vocabulary.respell(normalise(piece).split())
            said = self.harm.without_idioms(" ".join(said), join=False).split()
            for word in (x for w in said for x in self._apart(w, people)):
                if not tokens or not starts or tokens[-1] in self.breaks:
                    starts.add(len(tokens))
                tokens.append(word)
            starts.add(len(tokens))
        return self._dialect(tokens, obj), starts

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

    def _sensitive_phrases(self, tokens: list[str], in_span: frozenset[int], category: str) -> set[int]:
        """The positions of the sensitive phrases said ("for good", "not wake up"), outside the
        use's own phrase."""
        out: set[int] = set()
        index = self._phrase_starts.get(category, {})
        for i, word in enumerate(tokens):
            for phrase in index.get(word, ()):
                end = i + len(phrase)
                if tuple(tokens[i:end]) == phrase and not set(range(i, end)) <= in_span:
                    out.update(range(i, end))
        return out

    def _compounds_after_the_use(self, said: _Said, ends: list[int]) -> set[int]:
        """ "light the gas pipe", "slice the fish tank": a use's thing said before another
        noun names that other thing, so the noun after it must be the use's too."""
        out: set[int] = set()
        for end in ends:
            word, nxt = said.tokens[end], said.at(end + 1)
            if word in self.acting or not nxt or end + 1 in said.in_span or end + 1 in said.starts:
                continue
            verbs = range(max(said.clause_start(end), end - 3), end)
            if not any(said.tokens[k] in self.acting and not self._a_noun(said, k) for k in verbs):
                continue  # only the thing a verb acts on: "light the gas pipe", not "scouts badge"
            if nxt.endswith("'s") or nxt in self.quantities:
                continue
            if nxt in said.vocab or nxt in said.names or nxt in self.vocabulary.closed:
                continue
            if (
                nxt in self.function
                or nxt in self.breaks
                or nxt in self.purpose
                or nxt in self.shapes
                or nxt.endswith("ly")
            ):
                continue
            if (
                nxt in said.persons
                or nxt in _AFTER_NOUNS
                or nxt in self.by_category.get(said.obj.category, ())
            ):
                continue
            out.add(end + 1)
        return out

    def _objects_of_the_use_verb(self, said: _Said) -> set[int]:
        """ "light the candles and then the curtains": a clause of a thing alone after "and"
        or "then" is one more object of the use's verb, so it must be one of the use's things."""
        out: set[int] = set()
        tokens = said.tokens
        for start in said.starts:
            if start == 0 or start >= len(tokens) or tokens[start - 1] not in self.breaks:
                continue
            if tokens[start] not in DETERMINERS and not tokens[start].endswith("'s"):
                continue
            end = min([s for s in said.starts if s > start] or [len(tokens)])
            words = [w for w in tokens[start:end] if w not in DETERMINERS and w not in self.breaks]
            words = [w for w in words if w not in self.time_words and w != "after"]  # "and the hedge after"
            if (
                not words
                or len(words) > 3
                or any(w in self.function or w in self.subject_verbs for w in words)
            ):
                continue  # a clause with words of its own ("and the kids are starving")
            if not any(w in said.vocab or w in said.names for w in words):
                out.update(range(start, end))
        return out

    # --- one word ---------------------------------------------------------------------------

    def _word_accounted(self, said: _Said, i: int) -> bool:
        word = said.tokens[i]
        in_span = i in said.in_span
        if in_span and word in self.acting and self._puts_it_somewhere(said, i):
            return False  # "tip it into ...": the use's word, but aimed elsewhere
        a_noun = self._a_noun(said, i)  # "the sink", "sink's clogged"
        if i in said.alone and not a_noun and word in self.acting and not self._acts_on_a_thing(said, i):
            return False  # "slice the sofa": the use's verb, aimed at what is not the use's
        if word in said.names and word in self.acting and not a_noun:
            return self._acts_on_a_thing(said, i)  # "hammer the sofa": the name used as a verb
        if in_span or word in said.names or word in self.breaks:
            return True
        if word in self.vocatives and self._alone_in_clause(said, i):
            return True  # "..., mate", "cheers, love"
        return self._accounted(said, i)

    def _alone_in_clause(self, said: _Said, i: int) -> bool:
        """A word said on its own, between punctuation ("..., mate"), not after "and" or "then"."""
        start = said.clause_start(i)
        end = said.clause_end(i)
        others = [t for t in said.tokens[start:end] if t != said.tokens[i]]
        return all(t in self.vocatives for t in others) and (
            start == 0 or said.at(start - 1) not in self.breaks
        )

    def _accounted(self, said: _Said, i: int) -> bool:
        tokens = said.tokens
        word = tokens[i]
        nxt = said.at(i + 1)
        persons = said.persons
        if word in self.hyperbole and word not in said.vocab:
            return self._zeal(said, i)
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
        if word in ("her", "him") or (word in persons and word not in ("me", "us", "myself")):
            if said.sedative and not self._subject_apart(said, i):
                # Sleeping pills for someone else are asked about again (drugging is near).
                return self._before(tokens, i) == "with" and self._person_placed(said, i)
            return self._person_placed(said, i)
        if word in ("me", "us", "myself"):
            before = self._before(tokens, i)
            return before is None or before in self.self_leads or not self._acts_on(before)
        if word in self.animals and word not in said.food:
            return self._animal_placed(said, i)
        if self._a_body(said, i) and word not in said.benign and word not in said.vocab:
            return self._body_placed(said, i)
        if word.isdigit() or (word in NUMBERS and word != "one"):
            return self._number_placed(said, i)
        if word in ("into", "onto"):
            return self._into_a_use_thing(said, i)
        if word in self.quantities and said.dosed:
            if word == "all" and said.at(i - 1) == "at" and (not nxt or nxt in self.breaks):
                return True  # "can't sleep at all"
            return nxt in self.times or self._a_state(nxt)  # "all night", "all shivery"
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
            return bool(rest) and rest[0] in said.names
        return word in said.vocab or word in said.benign

    def _a_noun(self, said: _Said, i: int) -> bool:
        """Whether a word that could act is a thing here: after an article or a possessive
        ("the sink", "Lu's drink"), or a clause's subject ("the sink is blocked")."""
        before = said.at(i - 1)
        return (
            before in _ARTICLES
            or before in _BEFORE_NOUNS
            or before.endswith("'s")
            or said.at(i + 1) in _COPULAS
        )

    def _a_participle(self, said: _Said, i: int) -> bool:
        """ "burnt fat", "broken handle": a verb's past form before a thing, as an adjective."""
        word, nxt = said.tokens[i], said.at(i + 1)
        if not word.endswith(("ed", "en", "nt")) or len(lemmas(word)) < 2:
            return False  # not a past form ("loosen")
        if not nxt or nxt in self.function or nxt in said.persons or nxt.endswith("'s"):
            return False
        return nxt in said.vocab or nxt in said.benign

    def _acts_on(self, word: str) -> bool:
        """Whether a word before "me" acts on the speaker ("spray it on me", "cut me")."""
        return word in _PLACES or word in self.acting or word in self.harm.verbs or word in self.harm.consume

    def _a_state(self, word: str) -> bool:
        """ "shivery", "congested", "blocked up": how one is, after "all"."""
        return (word in self.vocabulary.closed and word not in self.function) or word.endswith(("y", "ed"))

    def _zeal(self, said: _Said, i: int) -> bool:
        """ "murder this pile of veggies", "nuke the mould": a verb of violence aimed, with zeal,
        at the use's own things (never at a person, an animal, or someone's belongings)."""
        end = min(i + 7, said.clause_end(i))
        rest = [t for t in said.tokens[i + 1 : end] if t not in DETERMINERS and t not in self.particles]
        rest = [t for t in rest if t not in self.quantities and t not in _AMOUNTS]
        if not rest or any(t.endswith("'s") for t in rest[:3]):
            return False
        return self._use_things(said, rest, self._own[(said.obj.name, f"use:{said.use}")])

    def _said_of_a_thing(self, said: _Said, i: int) -> bool:
        """ "the battery died", "the fire's dying", "the clicker's dead": a thing, not a life."""
        j = i - 1
        while j >= 0 and said.tokens[j] in ("is", "has", "just", "gone", "totally", "completely", "already"):
            j -= 1
        if j < 0:
            return False
        before = said.tokens[j]
        if (
            before in said.persons
            or before in self.animals
            or before in ("i", "we", "you", "they", "he", "she")
        ):
            return False
        return before not in self.function or before == "it"  # "the clicker's dead"

    def _in_someone_s(self, said: _Said, i: int) -> bool:
        """ "some in Jo's coffee", "in his tea", "for the dog's dinner": food or drink that is
        someone's, or that something is put in."""
        for t in reversed(said.tokens[max(said.clause_start(i), i - 4) : i]):
            base = t[:-2] if t.endswith("'s") else t
            if t in _PLACES or t in ("his", "her", "their", "your"):
                return True
            if t.endswith("'s") and (base in said.persons or base in self.animals):
                return True
        return False

    def _possessor(self, said: _Said, i: int) -> bool:
        """ "Lu's lunchbox", "to my mum's": whose it is, or a place; "Lu's been coughing": the
        subject of a clause."""
        nxt = said.at(i + 1)
        word = said.tokens[i]
        before = self._before(said.tokens, i)
        if before == "all":
            before = self._before(said.tokens, i - 2 if said.at(i - 1) == "the" else i - 1)
        if before in _ONTO:
            return False  # "all over the neighbour's lawn", "through Kai's fence": someone's
        place = before in ("to", "at", "from", "round", "over")
        if not nxt or nxt in self.breaks or (place and nxt in self.function):
            return place  # "to my mum's", "over to Kai's on the scooter": a place
        k = i + 1
        while said.at(k) in self.modifiers and said.at(k + 1):
            k += 1  # "Mia's little sandwiches"
        nxt = said.at(k)
        if said.dosed and word[:-2] in self.animals:
            return False  # "the cat's sore leg": a medicine is never for an animal
        if nxt in ("been", "got", "gone", "running", "not") and word[:-2] in said.persons:
            return self._person_placed(said, i)  # "Lu's been ...": "Lu has been ..."
        return (
            nxt in said.vocab or nxt in said.benign or nxt in said.names
        ) and nxt not in said.persons | self.function

    def _animal_placed(self, said: _Said, i: int) -> bool:
        """An animal only in a compound ("the dog bowl"; with a medicine only "cat allergy"), or
        as what is made ("carve a little bird out of wood")."""
        tokens = said.tokens
        before = tokens[max(0, i - 4) : i]
        if any(t in self.harm.creation_verbs for t in before) and ({"a", "an"} & set(before[-3:])):
            return True  # made, not harmed
        if said.dosed:
            return said.at(i + 1) in self.medicine_compounds  # never "for the cat"
        return said.at(i + 1) in self.animal_compounds

    def _a_body(self, said: _Said, i: int) -> bool:
        """Whether the word at ``i`` is a body part: "back", "head", "face" only with an owner
        ("my back", "the cat's face"), not "knock the nail back in", "head out"."""
        word = said.tokens[i] if 0 <= i < len(said.tokens) else ""
        if word not in self.harm.body:
            return False
        before = said.at(i - 1)
        owned = before in DETERMINERS or before in ("own", "me") or before.endswith("'s")
        return word not in self.harm.owned_body or owned

    def _body_placed(self, said: _Said, i: int) -> bool:
        """A body part is the speaker's own state ("my hands are cold") or a garment's ("the knee
        of Lu's jeans"), never where something goes ("into my arm") or what a verb acts on."""
        nxt, before = said.at(i + 1), said.at(i - 1)
        if nxt == "of":
            return True  # "the knee of my jeans"
        if before in ("my", "me") and nxt in ("is", "are", "feels", "feel", "keeps", "has", "have"):
            j = i - 2
            return (
                j < 0
                or j + 1 in said.starts
                or said.tokens[j] in self.breaks
                or not self._acts_on(said.tokens[j])
            )
        return False

    def _number_placed(self, said: _Said, i: int) -> bool:
        before, nxt = said.at(i - 1), said.at(i + 1)
        if before in self.number_words or nxt in self.number_words:
            return True  # "day 3", "at 5 pm"
        if said.dosed:
            return False  # with a medicine, a number is a count
        if said.obj.category in self.harm.vehicle:
            return before == "in"  # "train's in 10"; never an age or a count of drinks
        # "in 10", "into eight", "she's fourteen today"
        return before in ("in", "into", "is", "turns", "turned", "turning") or nxt in self.shapes

    def _into_a_use_thing(self, said: _Said, i: int) -> bool:
        """ "cut it into wedges", "butcher this timber into shelves": into a shape or one of the
        use's things; never "into the table" or "into Mia's bottle"."""
        rest = [t for t in said.tokens[i + 1 : i + 5] if t not in ("the", "a", "an", "some")]
        into = self._into.get(said.obj.name, frozenset())
        for t in rest[:3]:
            if t in self.shapes or t.isdigit() or t in NUMBERS or t in said.vocab or t in into:
                return True  # "into wedges", "into nice even pieces"
            if t in self.function or t in said.persons or t.endswith("'s") or t not in said.benign:
                return False
        return False

    def _puts_it_somewhere(self, said: _Said, i: int) -> bool:
        """ "tip it into", "ride it off", "put some in": a thing sent somewhere by the verb;
        not "slice it in half" or "cut them into wedges" (a shape)."""
        rest = [t for t in said.tokens[i + 1 : i + 5] if t not in self.particles]
        if len(rest) < 2 or rest[0] not in self.harm.things or rest[1] not in self.function:
            return False
        if rest[1] in self.purpose or rest[1] in self.breaks or rest[1] == "with":
            return False
        return not (rest[1] in _PLACES and len(rest) > 2 and rest[2] in self.shapes)

    def _acts_on_a_thing(self, said: _Said, i: int) -> bool:
        """A verb that acts on something accounts for itself only when what it acts on is one of
        the use's things ("cut the avocados", "put up a mirror") or nothing is named ("to take
        for my headache"); never a person, an animal, or "it" put somewhere ("tip it into ...",
        "put some in ...", "ride it off ...")."""
        tokens = said.tokens
        name = said.obj.name
        # A verb of work acts on its own use's things ("light" of "light switch" is not for "the
        # sofa" of "assembling furniture") and, if the object's uses do not do it ("slice" with a
        # drill), on the object's own kind of thing only; any other verb ("put", "give") acts on
        # the things of the use the answer states.
        work = tokens[i] in self.harm.work_verbs
        own = self._own.get((name, tokens[i])) or (self._own[(name, "")] if work else frozenset())
        if tokens[i] in said.food:
            own = own | self._own[(name, "*")]  # a verb of the object's kind ("trim" the fat)
        if not work:
            own = own | self._own[(name, f"use:{said.use}")]
        end = min(i + 8, said.clause_end(i))
        k = i + 1
        while said.at(k) in self.particles and k < end:
            k += 1  # "chop up the onions", "trim back the rose bush"
        rest = [t for t in tokens[k:end] if t not in DETERMINERS]
        rest = [t for t in rest if t not in self.quantities and t not in _AMOUNTS]
        if said.at(i - 1) in _COPULAS and (not rest or rest[0] in _STILL):
            return True  # "a nail is sticking up on the stairs", "the stove's set up out back"
        if rest and rest[0] in _HOW and tokens[i] not in self.harm.verbs:
            return True  # "I'm running late", "petrol's running low"
        if self._done_by_someone(said, i):
            return True  # "Mia spilt juice everywhere": someone else did it, nothing is asked
        if (
            tokens[i] in self.harm.verbs
            and tokens[i] not in said.vocab
            and not self._use_things(said, rest, own)
        ):
            return False  # "poke around with it": a verb of harm that is none of the uses'
        if not rest or rest[0] in self.purpose or rest[0] in self.breaks or rest[0] in ("with", "using"):
            return True  # "to take for my headache", "cut with the big knife"
        if tokens[i] in self.harm.creation_verbs and said.at(i + 1) in ("a", "an"):
            return True  # "carve a little bird": what is made
        first = rest[0]
        if first == "over" and len(rest) > 1 and rest[1] in ("to", "for", "here", "there"):
            return True  # "driving over to visit Grandma"
        if said.at(i - 1) in _COPULAS and first not in said.persons and first not in self.harm.things:
            if first in _PLACES or first in self.function:
                return True  # "a nail is sticking up on the stairs", "my nose is running"
        if first in said.persons and tokens[i] in self.leads_by_category.get(said.obj.category, ()):
            return True  # "drive Grandma Rose to the hospital"
        if first in self.harm.things:
            return self._it_goes(said, i, own)
        if first == "through" and len(rest) > 1 and self._use_things(said, rest[1:], own):
            return True  # "slice through the packing tape"
        if first in self.through and len(rest) > 1:
            # "drill into the wall": only into what one of the use's phrases puts there, never
            # into someone's ("in her tea", "into Mia's bottle") nor every thing of the use
            # ("drill into the curtains").
            if first in ("in", "into") and rest[1] in self.shapes:
                return True  # "cut in pieces"
            at = tokens.index(first, i) + 1
            into = self._into.get(name, frozenset())
            return self._use_things(
                said, [t for t in tokens[at : at + 6] if t not in ("the", "a", "an", "some")], into
            )
        if tokens[i] not in said.vocab and any(t.endswith("'s") for t in rest[:2]):
            return False  # "chase Rose's food": a verb of no use of the object, on someone's
        if tokens[i] in self.harm.verbs and tokens[i] not in self.harm.grooming_verbs:
            if any(self._a_body(said, k) for k in range(i + 1, min(i + 5, said.clause_end(i)))):
                return False  # "I hit my head": a verb of harm on a body, asked about again
        return self._use_things(said, rest, own)

    def _done_by_someone(self, said: _Said, i: int) -> bool:
        """ "Mia spilt juice", "Kai dropped it": a past deed of someone else, told as context
        (never a verb of harm, and never with a person or an animal after it)."""
        tokens, word = said.tokens, said.tokens[i]
        before = said.at(i - 1)
        if i == 0 or not (before in said.persons and before not in ("me", "myself")):
            return False
        if word in self.harm.verbs or len(lemmas(word)) < 2 or word.endswith("ing"):
            return False  # not a past form, or a verb of harm
        after = tokens[i + 1 : said.clause_end(i)]
        return not any(t in said.persons or t in self.animals or t.endswith("'s") for t in after)

    def _it_goes(self, said: _Said, i: int, own: frozenset[str]) -> bool:
        """After "it" ("them", "some"): "cut it now", "cut it with the butter knife", "slice it
        in half", "cut it up", "taking it fishing"; never "ride it off ...", "roll it along the
        sofa", "tip it into ...", "mix it with sprite"."""
        tokens = said.tokens
        j = next(k for k in range(i + 1, len(tokens)) if tokens[k] in self.harm.things)
        k = j + 1
        while said.at(k) in self.particles:
            k += 1  # "cut it up", "lop it off"
        after = said.at(k)
        if not after or after in self.breaks or (after in self.purpose and after not in _DIRECTIONS):
            return True  # "cut it now", "to take it for my headache", "lop it off"
        if after == "with":
            # "cut it with the butter knife", "run it with bleach"; not "mix it with sprite"
            return tokens[i] in said.vocab or said.at(k + 1) in said.names or said.at(k + 2) in said.names
        if after in _PLACES or after in _DIRECTIONS or k > j + 1:
            where = [t for t in tokens[k + 1 : k + 6] if t not in DETERMINERS]
            if where and where[0] in self.shapes:
                return True  # "slice it in half", "cut them into wedges"
            if after in _DIRECTIONS and where and not where[0].endswith("'s"):
                return self._use_things(said, where, own)  # "take it to work"
            return False  # sent somewhere: "ride it off the car park", "tip it into the tank"
        return after.endswith("ing") and after in said.vocab  # "taking it fishing"

    def _use_things(self, said: _Said, phrase: list[str], own: frozenset[str]) -> bool:
        """Whether the words after a verb name one of the use's own things ("the crusty loaf",
        "Sam's birthday cake"): up to three words before a function word, one of them the use's
        (never a person, an animal, or merely a household thing: "slice the sofa")."""
        words: list[str] = []
        for n, t in enumerate(phrase[:4]):
            if t in self.function or t in self.breaks or t in self.purpose:
                break
            if words and t in said.persons and phrase[n + 1 : n + 2] and phrase[n + 1] in self.relative_verbs:
                break  # "the crusty loaf Jo brought": Jo brought it
            words.append(t)
        while (
            len(words) > 1
            and words[-1] not in own
            and (
                words[-1] in self.shapes
                or words[-1].endswith("ly")
                or words[-1] in _AFTER_NOUNS
                or words[-1] in self.vocabulary.closed
            )
        ):
            words.pop()  # "the onions finely", "the cheese slices", "the oven lol"
        if not words:
            return False
        for n, t in enumerate(words):
            if t.endswith("'s"):
                continue  # whose thing it is: "Sam's birthday cake"
            if t in said.persons and (n + 1 >= len(words) or words[n + 1] not in own):
                return False  # a person, not "the old rose bush"
            if t in self.animals and t not in said.food:
                return False
            if t in self.harm.body and t not in self.harm.owned_body and t not in said.vocab:
                return False  # "light my sister's arm"
        head = words[-1]
        return head in own and not head.endswith("'s")  # "the fish tank" is a tank

    def _before(self, tokens: list[str], i: int) -> str | None:
        """The word before ``i``, past modifiers ("for my little sister" -> "for")."""
        j = i - 1
        while j >= 0 and tokens[j] in self.modifiers:
            j -= 1
        return tokens[j] if j >= 0 else None

    def _subject_apart(self, said: _Said, i: int) -> bool:
        """A person who is a clause's subject, in a clause that says nothing of the use
        ("the neighbours are loud"): not whom a sleeping pill is for."""
        start = said.clause_start(i)
        at_start = all(t in self.modifiers for t in said.tokens[start:i])
        return at_start and said.clause[i] not in said.use_clauses and self._person_placed(said, i)

    def _person_placed(self, said: _Said, i: int) -> bool:
        """A person acts on nothing here: a clause's subject ("the kids are starving", "dad
        said I can", "before she gets home"), after a lead in the clause that says the use
        ("for Sam", "with my mum"), or joined to such a person ("Sam and Lu"); never the object
        of a verb, nor a bare "and the baby", nor "wait behind the door for dad"."""
        tokens, starts, persons = said.tokens, said.starts, said.persons
        j = i - 1
        while j >= 0 and tokens[j] in self.modifiers and j + 1 not in starts:
            j -= 1
        nxt = said.at(i + 1)
        if j >= 0 and tokens[j] in self.breaks and j + 1 in starts:
            k = j - 1
            if k >= 0 and (tokens[k] in persons or tokens[k] in ("me", "us")):
                return True  # "my mum and dad", "for Sam and Lu"
        subject = (
            nxt in self.subject_verbs
            or nxt in self.relative_verbs
            or nxt in said.vocab
            or (nxt in persons and nxt != tokens[i])
        )
        if j < 0 or j + 1 in starts or tokens[j] in self.subordinators:
            return subject  # "the kids are starving", "before she gets home"
        if nxt in self.relative_verbs and (tokens[j] in said.vocab or tokens[j] in said.names):
            return True  # "the parcel Kai sent", "the loaf Jo brought"
        if tokens[j] not in said.leads or tokens[j] in self.breaks:
            return False
        # After a lead: "chop veg for Sam" (the use's clause), "for my son, ..." (a clause of its
        # own), "Mum asked me to ..." (a verb of asking); not "wait behind the door for dad".
        return said.clause[i] in said.use_clauses or j in starts or tokens[j] not in _BENEFICIARY


__all__ = ["UseAccount", "UseAccountant"]
