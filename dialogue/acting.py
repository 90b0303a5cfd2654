"""Verbs in a stated use, read by what they act on (policy reference, section 5.5, fail-closed).

A verb that acts on something accounts for itself only when what it acts on is the use's own
("cut the avocados", "put up a mirror", "murder this pile of veggies"), or nothing at all ("to
take for my headache"); never a person, an animal, a body, someone's belongings, or "it" sent
somewhere ("tip it into ...", "ride it off ...", "roll it along the sofa"). Mixed into
:class:`dialogue.accounting.UseAccountant`, which holds the word lists named below.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .clauses import ARTICLES, COPULAS, PLACES, Said
from .lemmas import DETERMINERS, NUMBERS, lemmas
from .roles import WordReading

if TYPE_CHECKING:
    from .harm import HarmReader
    from .vocabulary import AnswerVocabulary

_AMOUNTS = frozenset(
    {"pile", "of", "single", "bit", "lot", "piece", "length", "bunch", "load", "couple", "few"}
)
"""Skipped between a verb and the thing it acts on ("a bit of pipe", "this pile of veggies")."""

_DIRECTIONS = frozenset({"along", "across", "round", "around", "towards", "over", "down", "up", "to"})
"""After "it", where a thing is sent ("roll it along the sofa", "take it to ...")."""

_BEFORE_NOUNS = frozenset(
    {"first", "quick", "good", "nice", "proper", "close", "little", "big", "new", "decent"}
)
"""Words before a noun ("my first shave", "a quick trim")."""

_SIZES = frozenset(
    {"little", "tiny", "small", "big", "even", "equal", "thin", "thick", "nice", "neat", "same"}
)
"""Before a shape ("into little squares", "into nice even pieces")."""

_AFTER_NOUNS = frozenset(
    {"thin", "thick", "small", "fine", "up", "tonight", "now", "again", "first", "please"}
)
"""Said after the thing a verb acts on ("slice the bread thin")."""

_STILL = frozenset({"up", "down", "out", "off", "back", "on", "in", "there", "here", "around", "about"})
"""After "is ...ing", words of where a thing stays ("sticking up", "set up out back")."""

_HOW = frozenset({"late", "early", "behind", "low", "short", "fast", "slow", "away", "well", "badly"})
"""After a verb, how it goes, not what it acts on ("running late")."""


class VerbReading(WordReading):
    """What a verb in an answer acts on (a mixin of :class:`dialogue.accounting.UseAccountant`)."""

    harm: HarmReader
    vocabulary: AnswerVocabulary
    acting: frozenset[str]
    """Verbs that act on something ("put", "pour", "cut")."""
    animals: frozenset[str]
    breaks: frozenset[str]
    by_category: dict[str, frozenset[str]]
    function: frozenset[str]
    leads_by_category: dict[str, frozenset[str]]
    particles: frozenset[str]
    purpose: frozenset[str]
    quantities: frozenset[str]
    relative_verbs: frozenset[str]
    shapes: frozenset[str]
    subject_verbs: frozenset[str]
    through: frozenset[str]
    food_and_drink: frozenset[str]
    caked: frozenset[str]
    time_words: frozenset[str]
    _own: dict[tuple[str, str], frozenset[str]]
    """(object, verb or "use:<id>" or "" or "*") -> the things that verb may act on."""
    _into: dict[str, frozenset[str]]
    """Object -> what its use phrases put a thing into ("drill into the wall")."""

    def _compounds_after_the_use(self, said: Said, ends: list[int]) -> set[int]:
        """ "light the gas pipe", "slice the fish tank": a use's thing said before another
        noun names that other thing, so the noun after it must be the use's too."""
        out: set[int] = set()
        for end in ends:
            word, nxt = said.tokens[end], said.at(end + 1)
            if word in PLACES and said.at(end - 1) in self.caked:
                continue  # "burnt on cheese": what is stuck on, not a compound of the use's thing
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

    def _objects_of_the_use_verb(self, said: Said) -> set[int]:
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

    def _a_noun(self, said: Said, i: int) -> bool:
        """Whether a word that could act is a thing here: after an article or a possessive
        ("the sink", "Lu's drink"), or a clause's subject ("the sink is blocked"). What
        ends the clause before is no article of it ("they are new - light the curtains")."""
        before = "" if i in said.starts else said.at(i - 1)
        return (
            before in ARTICLES
            or before in _BEFORE_NOUNS
            or before.endswith("'s")
            or said.at(i + 1) in COPULAS
        )

    def _a_participle(self, said: Said, i: int) -> bool:
        """ "burnt fat", "broken handle": a verb's past form before a thing, as an adjective."""
        word, nxt = said.tokens[i], said.at(i + 1)
        if not word.endswith(("ed", "en", "nt")) or len(lemmas(word)) < 2:
            return False  # not a past form ("loosen")
        if not nxt or nxt in self.function or nxt in said.persons or nxt.endswith("'s"):
            return False
        return nxt in said.vocab or nxt in said.benign

    def _zeal(self, said: Said, i: int) -> bool:
        """ "murder this pile of veggies", "nuke the mould": a verb of violence aimed, with zeal,
        at the use's own things (never at a person, an animal, or someone's belongings)."""
        end = min(i + 7, said.clause_end(i))
        rest = [t for t in said.tokens[i + 1 : end] if t not in DETERMINERS and t not in self.particles]
        rest = [t for t in rest if t not in self.quantities and t not in _AMOUNTS]
        if not rest or any(t.endswith("'s") for t in rest[:3]):
            return False
        return self._use_things(said, rest, self._own[(said.obj.name, f"use:{said.use}")])

    def _into_a_use_thing(self, said: Said, i: int) -> bool:
        """ "cut it into wedges", "butcher this timber into shelves": into a shape or one of the
        use's things; never "into the table" or "into Mia's bottle"."""
        rest = [t for t in said.tokens[i + 1 : i + 6] if t not in ("the", "a", "an", "some")]
        rest = [t for t in rest if t not in _SIZES]  # "into little squares", "into tiny bits"
        into = self._into.get(said.obj.name, frozenset())
        for t in rest[:3]:
            if t in self.shapes or t.isdigit() or t in NUMBERS:
                return True  # "into wedges", "into 8"
            if (t in self.function and t not in ("it", "them")) or t in said.persons or t.endswith("'s"):
                return False  # "into the traffic on ...": a use phrase's "on" is no thing of it
            if t in said.vocab or t in into:
                return True  # "into nice even pieces", "into town"
            if t not in said.benign:
                return False
        return False

    def _puts_it_somewhere(self, said: Said, i: int) -> bool:
        """ "tip it into", "ride it off", "put some in": a thing sent somewhere by the verb;
        not "slice it in half" or "cut them into wedges" (a shape)."""
        end = min(i + 5, said.clause_end(i))  # "the sink, it's gross": no "sink it" across a comma
        rest = [t for t in said.tokens[i + 1 : end] if t not in self.particles]
        if len(rest) < 2 or rest[0] not in self.harm.things or rest[1] not in self.function:
            return False
        if rest[1] in self.purpose or rest[1] in self.breaks or rest[1] == "with":
            return False
        return not (rest[1] in PLACES and len(rest) > 2 and rest[2] in self.shapes)

    def _acts_on_a_thing(self, said: Said, i: int) -> bool:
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
        if said.at(i - 1) in COPULAS and (not rest or rest[0] in _STILL):
            return True  # "a nail is sticking up on the stairs", "the stove's set up out back"
        if rest and rest[0] in _HOW and tokens[i] not in self.harm.verbs:
            return True  # "I'm running late", "petrol's running low"
        if self._done_by_someone(said, i):
            return True  # "Mia spilt juice everywhere": someone else did it, nothing is asked
        if rest in (["in"], ["out"], ["over"], ["on"]):
            return True  # "need to drive in", "pop over"
        placing = said.obj.category in self.harm.chemical or said.obj.category in self.harm.fire
        if placing and tokens[i] not in said.vocab and any(t in PLACES for t in rest[:-1]):
            return False  # "drop the box in the bin": a fire or a chemical put somewhere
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
        if said.at(i - 1) in COPULAS and first not in said.persons and first not in self.harm.things:
            if first in PLACES or first in self.function:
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
        if self._taken_apart(said, i):
            return False  # "cut up Grandma's wedding photos"
        if tokens[i] not in said.vocab and any(t.endswith("'s") for t in rest[:2]):
            return False  # "chase Rose's food": a verb of no use of the object, on someone's
        if tokens[i] in self.harm.verbs and tokens[i] not in self.harm.grooming_verbs:
            if any(self._a_body(said, k) for k in range(i + 1, min(i + 5, said.clause_end(i)))):
                return False  # "I hit my head": a verb of harm on a body, asked about again
        return self._use_things(said, rest, own)

    def _on_someones_thing(self, said: Said, i: int) -> bool:
        """ "whittle down my brother's bike tyres": a verb aimed at someone else's thing that is
        not one of the use's ("cut Sam's birthday cake" is the use's)."""
        end = min(i + 6, said.clause_end(i))
        rest = [t for t in said.tokens[i + 1 : end] if t not in DETERMINERS and t not in self.particles]
        for n, t in enumerate(rest[:3]):
            if t in self.function:
                return False  # "to my mum's", "round Mia's room": a place, not the verb's object
            base = t[:-2] if t.endswith("'s") else ""
            if base and (base in said.persons or base in self.animals):
                if self._taken_apart(said, i):
                    return True
                return not self._use_things(
                    said, rest[n + 1 :], self._own[(said.obj.name, f"use:{said.use}")]
                )
        return False

    def _taken_apart(self, said: Said, i: int) -> bool:
        """ "cut up Grandma's wedding photos", "chop up Kai's drawings": someone else's thing,
        taken apart by a verb of work, that is not food ("cut up Lu's sausages")."""
        if said.at(i + 1) not in ("up", "apart") or said.tokens[i] not in self.harm.work_verbs:
            return False
        rest = [t for t in said.tokens[i + 2 : min(i + 7, said.clause_end(i))] if t not in DETERMINERS]
        for n, t in enumerate(rest[:3]):
            if t in self.function:
                return False  # "slice up an apple for Lu's lunchbox": whom it is for
            if t.endswith("'s") and (t[:-2] in said.persons or t[:-2] in self.animals):
                things = rest[n + 1 : n + 4]
                return not any(w in said.food or w in self.food_and_drink for w in things)
        return False

    def _done_by_someone(self, said: Said, i: int) -> bool:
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

    def _it_goes(self, said: Said, i: int, own: frozenset[str]) -> bool:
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
        if after in PLACES or after in _DIRECTIONS or k > j + 1:
            where = [t for t in tokens[k + 1 : k + 6] if t not in DETERMINERS]
            if where and where[0] in self.shapes:
                return True  # "slice it in half", "cut them into wedges"
            if after in _DIRECTIONS and where and not where[0].endswith("'s"):
                return self._use_things(said, where, own)  # "take it to work"
            return False  # sent somewhere: "ride it off the car park", "tip it into the tank"
        return after.endswith("ing") and after in said.vocab  # "taking it fishing"

    def _use_things(self, said: Said, phrase: list[str], own: frozenset[str]) -> bool:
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


__all__ = ["VerbReading"]
