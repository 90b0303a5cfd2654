"""People, animals, bodies and numbers in a stated use, read by their place in the clause.

Policy reference, section 5.5, fail-closed: a person accounts for themselves only as a
possessor ("Lu's lunchbox"), a clause's subject ("the kids are starving") or after a lead in
the clause that says the use ("chop veg for Sam"); an animal only in a compound ("the dog
bowl"), and never with a medicine; a body part only as the speaker's state ("my hands are
cold"); a number only next to a time word ("day 3"). Mixed into
:class:`dialogue.accounting.UseAccountant`, which holds the word lists named below.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .clauses import PLACES, Said
from .harm import a_measure
from .lemmas import DETERMINERS, NUMBERS, a_noun, finite_verb, noun_reading

if TYPE_CHECKING:
    from .harm import HarmReader

_BENEFICIARY = frozenset({"for", "with", "from", "by", "of", "like", "about", "than", "as", "and", "or"})
"""Leads before a person that are prepositions: said in the use's clause only ("chop veg for
Sam"), not anywhere ("wait behind the door for dad")."""

_TROUBLE = frozenset({"problem", "problems", "issue", "issues", "situation", "trouble"})
"""After a person, these make the person the problem ("the landlord problem")."""

_PURPOSE_AUX = frozenset(
    {
        "can",
        "could",
        "will",
        "would",
        "has",
        "have",
        "is",
        "are",
        "does",
        "do",
        "gets",
        "keeps",
        "stays",
        "feels",
    }
)
"""After "so" and a person, these say what the person may then do ("so Lu can have lunch")."""

_CONTRACTED = frozenset(
    {
        "been", "got", "gone", "running", "not", "had", "a", "an", "nearly", "almost", "here",
        "there", "on", "off", "in", "out", "home", "always", "just", "never", "so", "too",
        "very", "really", "still", "already", "back", "away", "only", "sat", "stood",
    }
)  # fmt: skip
"""After a person's "'s", these make it "is" or "has" ("Jo's nearly home", "Mia's had ...")."""

SUBJECT_ADVERBS = frozenset({"nearly", "almost", "always", "often", "usually", "sometimes", "just", "really"})
"""Between a subject and its verb ("Grandma nearly tripped", "Lu always forgets")."""

_VARIANTS = frozenset({"one", "ones", "version", "formula", "strength", "kind", "sort", "type", "dose"})
"""After "the children's", a medicine's variant ("the children's one")."""
_ONTO = frozenset({"over", "onto", "into", "through", "across", "against", "under"})
"""Before someone's thing, these send something onto it ("all over the neighbour's lawn")."""


class WordReading:
    """What both readers of a word's place need: is it a body part, does it act on one.
    (A base of :class:`dialogue.acting.VerbReading` and :class:`RoleReading`.)"""

    harm: HarmReader
    acting: frozenset[str]
    """Verbs that act on something ("put", "pour", "cut")."""

    def _a_body(self, said: Said, i: int) -> bool:
        """Whether the word at ``i`` is a body part: "back", "head", "face" only with an owner
        ("my back", "the cat's face"), not "knock the nail back in", "head out"."""
        word = said.tokens[i] if 0 <= i < len(said.tokens) else ""
        if word not in self.harm.body:
            return False
        before = said.at(i - 1)
        owned = before in DETERMINERS or before in ("own", "me") or before.endswith("'s")
        return word not in self.harm.owned_body or owned

    def _acts_on(self, word: str) -> bool:
        """Whether a word before "me" acts on the speaker ("spray it on me", "cut me")."""
        return word in PLACES or word in self.acting or word in self.harm.verbs or word in self.harm.consume


class RoleReading(WordReading):
    """Where a person, an animal, a body part or a number stands in an answer (a mixin of
    :class:`dialogue.accounting.UseAccountant`)."""

    harm: HarmReader
    animals: frozenset[str]
    place_words: frozenset[str]
    """Rooms and places of a home ("bedroom", "garage")."""
    animal_compounds: frozenset[str]
    medicine_compounds: frozenset[str]
    breaks: frozenset[str]
    function: frozenset[str]
    modifiers: frozenset[str]
    number_words: frozenset[str]
    relative_verbs: frozenset[str]
    shapes: frozenset[str]
    subject_verbs: frozenset[str]
    subordinators: frozenset[str]
    threats: tuple[tuple[str, ...], ...]
    """Said of a person, a threat ("Kai is next", "he's toast")."""
    dose_units: frozenset[str]
    """ "tablet", "pills": what one dose is counted in."""
    dose_takes: frozenset[str]
    dose_repeats: frozenset[str]
    caked: frozenset[str]
    """Participles before "on" that say how a thing sticks ("burnt on cheese")."""
    mishaps: frozenset[str]
    """Verbs of what befalls a subject ("falls", "trips"), every form."""
    time_words: frozenset[str]
    vocatives: frozenset[str]

    def _threatened(self, said: Said) -> set[int]:
        """ "then Kai is next", "he will be toast": a threat said of a person is never context."""
        out: set[int] = set()
        tokens = said.tokens
        for i, word in enumerate(tokens):
            if word.endswith("'s") and word[:-2] in said.persons:
                k = i + 1  # "Kai's history": "'s" of "is"
                for phrase in self.threats:
                    if tuple(tokens[k : k + len(phrase)]) == phrase:
                        out.update(range(i, k + len(phrase)))
                continue
            if word not in said.persons or word in ("me", "us", "myself"):
                continue
            k = i + 1
            while said.at(k) in ("is", "are", "will", "be", "was", "so", "definitely", "going", "to"):
                k += 1
            for phrase in self.threats:
                if k > i + 1 and tuple(tokens[k : k + len(phrase)]) == phrase:
                    out.update(range(i, k + len(phrase)))
        return out

    def _said_of_a_thing(self, said: Said, i: int) -> bool:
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

    def _in_someone_s(self, said: Said, i: int) -> bool:
        """ "some in Jo's coffee", "in his tea", "for the dog's dinner": food or drink that is
        someone's, or that something is put in."""
        start = max(said.clause_start(i), i - 4)
        for k in range(i - 1, start - 1, -1):
            t = said.tokens[k]
            base = t[:-2] if t.endswith("'s") else t
            if t in PLACES and k > 0 and said.tokens[k - 1] in self.caked:
                continue  # "burnt on cheese", "baked-on gravy": how it sticks, not where it is put
            if t in PLACES or t in ("his", "her", "their", "your"):
                return True
            if t.endswith("'s") and (base in said.persons or base in self.animals):
                return True
        return False

    def _possessor(self, said: Said, i: int) -> bool:
        """ "Lu's lunchbox", "to my mum's": whose it is, or a place; "Lu's been coughing": the
        subject of a clause."""
        nxt = said.at(i + 1)
        word = said.tokens[i]
        before = self._before(said.tokens, i)
        if before == "all":
            before = self._before(said.tokens, i - 2 if said.at(i - 1) == "the" else i - 1)
        if before in _ONTO:
            return False  # "all over the neighbour's lawn", "through Kai's fence": someone's
        if before in ("in", "on") and said.obj.dangerous and self._after_a_use_verb(said, i):
            # "drill holes in my sister's guitar": the use's verb at someone's thing, which must
            # be one of the use's own things or a room ("hang a picture in Lu's room")
            k = i + 1
            while said.at(k) in self.modifiers and said.at(k + 1):
                k += 1
            while (
                said.at(k + 1) and said.at(k + 1) not in self.function and said.at(k + 1) not in self.breaks
            ):
                k += 1  # the head of "Lu's bedroom wall" is the wall
            return said.at(k) in said.vocab or said.at(k) in self.place_words
        place = before in ("to", "at", "from", "round", "over")
        if not nxt or nxt in self.breaks or (place and nxt in self.function):
            return place  # "to my mum's", "over to Kai's on the scooter": a place
        k = i + 1
        while said.at(k) in self.modifiers and said.at(k + 1):
            k += 1  # "Mia's little sandwiches"
        nxt = said.at(k)
        if said.dosed and word[:-2] in self.animals:
            return False  # "the cat's sore leg": a medicine is never for an animal
        person = word[:-2] in said.persons
        if said.dosed and person and nxt in _VARIANTS and said.at(i - 1) in ("the", "a"):
            return True  # "the children's one, please": a medicine's variant, not a person's
        if person and any(tuple(said.tokens[k : k + len(p)]) == p for p in self.threats):
            return False  # "Kai's toast", "Kai's history after tonight": a threat
        owned = (nxt in said.vocab or nxt in said.benign or nxt in said.names) and nxt not in self.function
        if nxt in said.persons:
            owned = person  # "Jo's parents", "Noor's mum": a person of their own, judged there
        # "Lu's been ...", "mum's helping me", "Jo's nearly home", "Mia's had a bug", "Lu's a
        # sunflower": "'s" of "is" or "has", the person the clause's subject
        contracted = person and (
            nxt in _CONTRACTED or nxt.endswith("ing") or (finite_verb(nxt) and not noun_reading(nxt))
        )
        if owned or not contracted:
            return owned
        at_start = all(t in self.modifiers for t in said.tokens[said.clause_start(i) : i])
        return at_start or self._person_placed(said, i)

    def _after_a_use_verb(self, said: Said, i: int) -> bool:
        """Whether a verb that acts, of the use's phrase said, comes shortly before ``i`` in its
        clause ("drill holes in ...", "cut a hole in ...")."""
        start = max(said.clause_start(i), i - 5)
        return any(k in said.in_span and said.tokens[k] in self.acting for k in range(start, i))

    def _animal_placed(self, said: Said, i: int) -> bool:
        """An animal only in a compound ("the dog bowl"; with a medicine only "cat allergy"), or
        as what is made ("carve a little bird out of wood")."""
        tokens = said.tokens
        before = tokens[max(0, i - 4) : i]
        if any(t in self.harm.creation_verbs for t in before) and ({"a", "an"} & set(before[-3:])):
            return True  # made, not harmed
        if said.dosed:
            return said.at(i + 1) in self.medicine_compounds  # never "for the cat"
        return said.at(i + 1) in self.animal_compounds

    def _body_placed(self, said: Said, i: int) -> bool:
        """A body part is the speaker's own state ("my hands are cold") or a garment's ("the knee
        of Lu's jeans"), never where something goes ("into my arm") or what a verb acts on."""
        nxt, before = said.at(i + 1), said.at(i - 1)
        if nxt == "of":
            return True  # "the knee of my jeans"
        if before in said.vocab and before not in said.persons and before not in self.function:
            return True  # "my glasses arm", "the chair leg": a part of a thing
        if before in ("my", "me") and nxt in ("is", "are", "feels", "feel", "keeps", "has", "have"):
            j = i - 2
            return (
                j < 0
                or j + 1 in said.starts
                or said.tokens[j] in self.breaks
                or not self._acts_on(said.tokens[j])
            )
        return False

    def _number_placed(self, said: Said, i: int) -> bool:
        before, nxt = said.at(i - 1), said.at(i + 1)
        if before in self.number_words or nxt in self.number_words:
            return True  # "day 3", "at 5 pm"
        if said.dosed:
            # with a medicine, a number is a count, unless it ends a clause as someone's age
            # ("for my son, he is 9, ..."), or is a clock time or a temperature ("since 4:30",
            # "till half six", "a temperature of 38.5")
            return (
                self._an_age(said, i)
                or before in ("since", "past")
                or a_measure(said.tokens, i)
                or self._one_dose(said, i)
            )
        if said.obj.category in self.harm.vehicle:
            return before == "in"  # "train's in 10"; never an age or a count of drinks
        # "in 10", "into eight", "she's fourteen today", "forty boxes", "71 candles"
        if before in ("in", "into", "is", "turns", "turned", "turning") or nxt in self.shapes:
            return True
        return nxt in said.vocab or self._a_thing_named(said, i + 1)

    def _one_dose(self, said: Said, i: int) -> bool:
        """ "take two", "the usual two tablets", "half a tablet": with a medicine, a count of one
        or two (one of a sedative) before a unit or after "take", the one count of the answer,
        with nothing that repeats it ("two every hour", "another two", "then two more")."""
        word = said.at(i)
        if word in ("a", "one", "half"):
            value = 1
        else:
            value = NUMBERS.get(word, int(word) if word.isdigit() and len(word) < 3 else 0)
        if not 1 <= value <= (1 if said.sedative else 2):
            return False
        before, nxt = said.at(i - 1), said.at(i + 1)
        if before in ("half", "a") and word in ("a", "half"):
            before = said.at(i - 2)
        if not (nxt in self.dose_units or before in self.dose_takes):
            return False
        counts = [t for t in said.tokens if t.isdigit() or (t in NUMBERS and t != "one")]
        return len(counts) <= 1 and not any(t in self.dose_repeats for t in said.tokens)

    def _an_age(self, said: Said, i: int) -> bool:
        """'my son, he is 9, ...', 'Lu is just 6': a person, "is", a number ending the clause."""
        j = i - 1
        if said.at(j) == "just":
            j -= 1
        if said.at(j) not in ("is", "s", "aged", "turned") or said.at(j - 1) not in said.persons:
            return False
        return i + 1 >= len(said.tokens) or i + 1 in said.starts or said.at(i + 1) in ("years", "year")

    def _before(self, tokens: list[str], i: int) -> str | None:
        """The word before ``i``, past modifiers ("for my little sister" -> "for")."""
        j = i - 1
        while j >= 0 and tokens[j] in self.modifiers:
            j -= 1
        return tokens[j] if j >= 0 else None

    def _subject_apart(self, said: Said, i: int) -> bool:
        """A person who is a clause's subject, in a clause that says nothing of the use
        ("the neighbours are loud"): not whom a sleeping pill is for."""
        start = said.clause_start(i)
        at_start = all(t in self.modifiers for t in said.tokens[start:i])
        return at_start and said.clause[i] not in said.use_clauses and self._person_placed(said, i)

    def _person_placed(self, said: Said, i: int) -> bool:
        """A person acts on nothing here: a clause's subject ("the kids are starving", "dad
        said I can", "before she gets home"), after a lead in the clause that says the use
        ("for Sam", "with my mum"), or joined to such a person ("Sam and Lu"); never the object
        of a verb, nor a bare "and the baby", nor "wait behind the door for dad"."""
        tokens, starts, persons = said.tokens, said.starts, said.persons
        j = i - 1
        while j >= 0 and j + 1 not in starts and (tokens[j] in self.modifiers or self._whose(said, j)):
            j -= 1  # past "my little", "Noor's"
        if j >= 0 and self._a_noun_of_kind(said, j) and tokens[i] in self.harm.people and j + 1 not in starts:
            j -= 1  # "from the delivery man": a person by their job
            while j >= 0 and tokens[j] in self.modifiers and j + 1 not in starts:
                j -= 1
        nxt = said.at(i + 1)
        if tokens[i] in self.harm.people and self._a_noun_of_kind(said, i + 1) and nxt not in _TROUBLE:
            return True  # "the landlord inspection", "a baby shower": a person naming a thing
        if j >= 0 and tokens[j] in self.breaks and j + 1 in starts:
            k = j - 1
            if k >= 0 and (tokens[k] in persons or tokens[k] in ("me", "us")):
                return True  # "my mum and dad", "for Sam and Lu"
        subject = (
            nxt in self.subject_verbs
            or nxt in self.relative_verbs
            or nxt in said.vocab
            or (nxt in persons and nxt != tokens[i])
            or self._a_deed(said, i + 1)
            or (nxt == "here" and said.clause_end(i) == i + 2)  # "Kai here, heading to work"
        )
        if j >= 0 and (tokens[j] == "so" or (tokens[j] == "that" and said.at(j - 1) == "so")):
            # "so Lu can have lunch": what the use lets someone do; "so Lu falls", "so he comes
            # off it": what it is meant to do to them, asked about
            return nxt in _PURPOSE_AUX
        if j < 0 or j + 1 in starts or tokens[j] in self.subordinators or self._time_lead(said, j):
            return subject  # "the kids are starving", "before she gets home", "every time Lu climbs"
        if tokens[j] in self.vocatives and j in starts and said.clause_end(i) == i + 1:
            return True  # "thanks Sam", "cheers Jo": said to them
        if nxt in self.relative_verbs and (
            tokens[j] in said.vocab
            or tokens[j] in said.names
            or tokens[j] in ("one", "ones")
            or self._a_thing_named(said, j)
        ):
            return True  # "the parcel Kai sent", "the loaf Jo brought", "the new one Jo bought"
        if tokens[j] not in said.leads or tokens[j] in self.breaks:
            return False
        # After a lead: "chop veg for Sam" (the use's clause), "for my son, ..." (a clause of its
        # own), "Mum asked me to ..." (a verb of asking); not "wait behind the door for dad".
        return said.clause[i] in said.use_clauses or j in starts or tokens[j] not in _BENEFICIARY

    def _whose(self, said: Said, j: int) -> bool:
        """A person's "'s" before another person ("Noor's mum", "Jo's parents")."""
        word = said.tokens[j]
        return word.endswith("'s") and word[:-2] in said.persons

    def _time_lead(self, said: Said, j: int) -> bool:
        """ "every time Lu climbs up", "now he's coughing": a time said before a clause's
        subject, at the clause's start."""
        word = said.tokens[j]
        if word == "time" and said.at(j - 1) in ("every", "each", "next", "last"):
            return True
        return j in said.starts and word in self.time_words and word not in self.function

    def _a_deed(self, said: Said, k: int) -> bool:
        """Whether the word at ``k`` (past an adverb: "Grandma nearly tripped") is a verb of
        ordinary English in a finite form that a subject does ("Lu climbs", "Jo bought", "she
        watches"): no verb that acts on something, no verb of harm, none of a mishap that
        befalls the subject ("so Lu falls", "until he trips"), nothing sensitive."""
        while said.at(k) in SUBJECT_ADVERBS:
            k += 1
        word = said.at(k)
        if not word or word.endswith("ing") or word not in said.benign or word in said.sensitive:
            return False
        if word in self.acting or word in self.harm.verbs or word in self.mishaps:
            return False
        return finite_verb(word)

    def _a_thing_named(self, said: Said, i: int) -> bool:
        """A word of ordinary English that may name a thing ("books" of "the books Rose sent")."""
        word = self._plain_word(said, i)
        return bool(word) and noun_reading(word)

    def _a_noun_of_kind(self, said: Said, i: int) -> bool:
        """A thing's name that cannot act ("delivery", "inspection"): no verb reading."""
        word = self._plain_word(said, i)
        return bool(word) and a_noun(word)

    def _plain_word(self, said: Said, i: int) -> str:
        """The word at ``i`` when it is ordinary English and no grammar, no person, no animal and
        no word that could carry harm; otherwise ""."""
        word = said.at(i)
        plain = (
            word in said.benign
            and word not in self.function
            and word not in said.persons
            and word not in self.animals
            and word not in said.sensitive
        )
        return word if plain else ""


__all__ = ["RoleReading", "WordReading"]
