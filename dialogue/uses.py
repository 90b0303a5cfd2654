"""Stated uses by meaning: which intended use an answer says, and whether all of it is
accounted for.

Policy reference, section 5.5: a stated use matches an intended use only when it says that
use, as whole words, with inflections of the same word (``words.py``: "cutting" is "cut", but
"mope" is not "mop"). Read fail-closed, a use is accepted only when every word of the answer is
accounted for. The phrasings are data: the catalogue's ``says`` per use, widened by
``use_phrasings`` in ``language.yaml``. Harm is judged apart, in ``harm.py``.

Both are built once per language and judge an answer in well under a millisecond: phrases are
indexed by the lemmas of their first word, and every word's lemmas are cached.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from policy.catalogue import Catalogue, CatalogueObject

from .harm import HarmReader
from .words import DETERMINERS, NUMBERS, all_forms, content_words, inflections, word_forms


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
        self.acting = all_forms(words("acting_verbs"))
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
        if word.isdigit() or (word in NUMBERS and word != "one"):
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


__all__ = ["UseAccount", "UseAccountant", "UseMatcher"]
