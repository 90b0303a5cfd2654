"""Understanding one utterance: its intent, the sentence template that matched, and the objects meant.

Sentence structure comes from hassil templates (``language.yaml``); the words naming an object
are resolved against the catalogue's names and aliases (exact first, with plural forms, then
fuzzy with rapidfuzz for everyday typos). Fuzzy guesses that sit close to objects of different
risk (an everyday one and a dangerous one) are not guessed: the robot asks which. Every
reading says how it was made (:mod:`.understanding`: the template, how each mention matched,
its score and the candidates set aside); answers to the robot's questions are read by
:mod:`.answers`, with the same language data.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, NamedTuple

from hassil import RecognizeResult
from rapidfuzz import fuzz, process
from rapidfuzz.distance import OSA

from policy.catalogue import Catalogue, CatalogueObject
from policy.schema import LineList, ProfileError, load_yaml_file

from .accounting import UseAccountant
from .harm import HarmReader
from .templates import Templates
from .understanding import ObjectMention, SetAside, Understanding
from .uses import UseMatcher
from .words import REQUEST_VERBS, VERBS, is_common_word, max_typos, number_variants, sound_key

LANGUAGE_FILE = Path(__file__).with_name("language.yaml")
MAX_CHARS = 500
"""Longer utterances are not parsed; the robot asks for something shorter."""

_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")
_NON_WORD = re.compile(r"[^\w' -]+")
_SPACES = re.compile(r"\s+")


@dataclass
class Language:
    """The language data and the matchers built from it (build once, reuse)."""

    catalogue: Catalogue
    data: dict[str, Any]
    intents: Templates = field(init=False)

    def __post_init__(self) -> None:
        # Two template sets: the wildcard Fetch sentences are the costly ones to match, so
        # the short intents (why, cancel, ...) are tried on their own first.
        intents = dict(self.data["intents"])
        fetch = {"Fetch": intents.pop("Fetch")}
        self.intents = self._compile(intents, prune=False)
        self.fetch_intents = self._compile(fetch)
        self._validate()
        self.contractions = {k.lower(): v for k, v in (self.data.get("contractions") or {}).items()}
        self.fillers = frozenset(self.data.get("object_fillers") or ())
        self.ambiguous = {k: tuple(v) for k, v in (self.data.get("ambiguous") or {}).items()}
        self.senses = list(self.data.get("context_senses") or ())
        self._build_index()
        self.uses = UseMatcher(self.catalogue, self.data.get("use_phrasings") or {}, self.normalise)
        self.harm_reader = HarmReader(self.data)
        self.accountant = UseAccountant(self.data, self.catalogue, self.uses, self.harm_reader)

    def _validate(self) -> None:
        """Every word list holds strings (a bare yes / no in YAML would be a boolean)."""
        data = self.data
        source = getattr(data, "source", str(LANGUAGE_FILE))
        for key, value in data.items():
            if isinstance(value, list) and key != "context_senses":
                for i, item in enumerate(value):
                    if not isinstance(item, str):
                        line = value.line_of(i) if isinstance(value, LineList) else None
                        raise ProfileError(
                            source, line, f"{key}[{i}]", f"must be a string, not {item!r} (quote it)"
                        )

    def _compile(self, intents: dict[str, Any], *, prune: bool = True) -> Templates:
        rules = self.data.get("expansion_rules", {})
        return Templates(self.data.get("language", "en"), intents, rules, prune=prune)

    @classmethod
    def load(cls, catalogue: Catalogue, path: str | Path | None = None) -> Language:
        """Load language.yaml (validated: a ProfileError names the file and line)."""
        data = load_yaml_file(path or LANGUAGE_FILE)
        return cls(catalogue, data)

    # --- normalising ------------------------------------------------------------------

    def normalise(self, text: str) -> str:
        """Lower case, plain apostrophes, no control characters or punctuation, contractions out."""
        text = unicodedata.normalize("NFKC", text)
        text = text.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
        text = _CONTROL.sub(" ", text).lower()
        text = _NON_WORD.sub(" ", text)
        words = []
        for word in text.replace("-", " - ").split():
            word = word.strip("'")
            if not word or word == "-":
                continue
            words.append(self.contractions.get(word, word))
        text = " ".join(words)
        for short, full in self.contractions.items():
            if " " in short and short in text:
                text = re.sub(rf"\b{re.escape(short)}\b", full, text)
        return _SPACES.sub(" ", text).strip()

    # --- the object index ---------------------------------------------------------------

    def _build_index(self) -> None:
        index: dict[str, str] = {}
        kinds: dict[str, tuple[str, str]] = {}  # phrase -> (how it names its object, its base phrase)
        for obj in self.catalogue.objects.values():
            for how, phrase in (("exact", obj.name), *(("alias", a) for a in obj.aliases)):
                phrase = self._norm_phrase(phrase)
                if phrase not in index:
                    index[phrase], kinds[phrase] = obj.name, (how, phrase)
        # Plural and singular forms, where they do not collide with another object's words.
        for phrase, name in list(index.items()):
            for variant in number_variants(phrase):
                if variant not in index:
                    index[variant], kinds[variant] = name, ("plural", phrase)
        self.index = index
        self.kinds = kinds
        self.ambiguous_index = {self._norm_phrase(k): v for k, v in self.ambiguous.items()}
        self.max_words = max(len(p.split()) for p in index)
        # Fuzzy choices: only phrases long enough that one typo does not make another word.
        self.fuzzy_choices = [p for p in index if len(p.replace(" ", "")) >= 4]
        # Spelled as said: "fone", "coff syrup", "flashlite" (only sound-alikes that are unique).
        sounds: dict[str, set[str]] = {}
        self.sound_phrases: dict[str, str] = {}  # a sound key -> the first phrase that has it
        for phrase, name in index.items():
            sounds.setdefault(sound_key(phrase), set()).add(name)
            self.sound_phrases.setdefault(sound_key(phrase), phrase)
        self.sounds = {k: next(iter(v)) for k, v in sounds.items() if len(v) == 1 and len(k) >= 3}
        self.names = list(self.catalogue.objects)

    def _norm_phrase(self, phrase: str) -> str:
        return " ".join(phrase.lower().replace("-", " ").replace("'", "'").split())

    def object_info(self, name: str) -> CatalogueObject:
        """The catalogue entry of a canonical name."""
        return self.catalogue.objects[name]

    @cached_property
    def _risk(self) -> dict[str, str]:
        return {
            name: ("dangerous" if o.dangerous else "mind_altering" if o.mind_altering else "everyday")
            for name, o in self.catalogue.objects.items()
        }

    def find_object(
        self, text: str, *, words_only: bool = False, people: frozenset[str] = frozenset()
    ) -> ObjectMention | None:
        """Resolve the object words in normalised ``text``; None when it names no object.

        Exact names and aliases first (longest phrase wins), then longer phrases one typo away
        ("orange jiuce" beats the exact "orange"), then word senses in context ("a tablet for
        my headache"), then head nouns that fit several objects ("knife"), narrowed by the
        other words; only when nothing matched exactly, fuzzy matching of typos. The mention
        says how it matched, its score, and the objects set aside on the way, with why.
        """
        possessor = None
        tokens: list[str] = []
        for tok in text.split():
            if tok.endswith("'s") and len(tok) > 2 and tok not in self._apostrophe_words:
                possessor = tok[:-2]  # "lu's wallet": note whose, match on the rest
                continue
            if tok in people:
                continue  # a member's name is never an object ("Joe", "Rose")
            tokens.append(tok)
        hits: list[_Hit] = []
        heads: list[tuple[int, tuple[str, ...]]] = []
        i = 0
        while i < len(tokens):
            for length in range(min(self.max_words, len(tokens) - i), 0, -1):
                phrase = " ".join(tokens[i : i + length])
                if phrase in self.index:
                    how, base = self.kinds[phrase]
                    score = 1.0 if how != "plural" else _similarity(phrase, base)
                    hits.append(_Hit(i, length, self.index[phrase], how, base, score, phrase))
                    i += length
                    break
                if length == 1 and phrase in self.ambiguous_index:
                    heads.append((i, self.ambiguous_index[phrase]))
                    i += 1
                    break
            else:
                i += 1
        aside = _SetAsides()
        if hits or heads:
            widened, heads = self._widen(tokens, hits, heads)
            hits = aside.dropped(hits, widened, "a longer catalogue name fits the words")
        sensed, heads = self._apply_senses(tokens, hits, heads)
        hits = aside.dropped(hits, sensed, "the words around it give it another sense")
        hits = aside.dropped(hits, _not_negated(tokens, hits), "said not to be meant")
        hits = aside.dropped(hits, _compounds(hits), "named just before the object meant")
        specific = _unique([h.name for h in hits])
        if len(specific) > 1:
            picked = self._drop_complements(tokens, hits)
            why = "what the object is for or goes with, not what is asked for"
            if not picked:
                picked, why = _asked_for(tokens, hits), "not the object the request verb names"
            if picked:
                aside.add([n for n in specific if n not in picked], why, hits)
                specific = picked
        words = " ".join(t for t in tokens if t not in self.fillers) or text
        if len(specific) == 1:
            hit = next(h for h in hits if h.name == specific[0])
            return ObjectMention(
                words, hit.name, possessor=possessor, how=hit.how, score=round(hit.score, 3),
                matched=hit.phrase, set_aside=aside.all(), said=hit.said,
            )  # fmt: skip
        if len(specific) > 1:
            return _several(words, tuple(specific), possessor, aside.all())
        if heads:
            head_words = {tokens[pos] for pos, _ in heads}
            every = _unique([c for _, cands in heads for c in cands])
            candidates = self._narrow(tokens, head_words, every)
            aside.add([c for c in every if c not in candidates], "the other words fit another one")
            head = " ".join(tokens[pos] for pos, _ in heads)
            if len(candidates) > 1:
                # "an aple from the fruit bowl": a typo'd word may pick one of the candidates.
                rest = [t for t in tokens if t not in head_words]
                typo = self._fuzzy(rest, possessor, True) if rest else None
                if typo is not None and typo.object in candidates:
                    aside.add([c for c in candidates if c != typo.object], "the misspelt word names another")
                    return ObjectMention(
                        words, typo.object, possessor=possessor, how=typo.how, score=typo.score,
                        matched=typo.matched, set_aside=aside.all(), said=typo.said,
                    )  # fmt: skip
            if len(candidates) == 1:
                how = "context" if len(every) > 1 else "alias"
                return ObjectMention(
                    words, candidates[0], possessor=possessor, how=how, score=1.0, matched=head,
                    set_aside=aside.all(), said=head,
                )  # fmt: skip
            return _several(words, tuple(candidates), possessor, aside.all(), said=head)
        return self._fuzzy(tokens, possessor, words_only)

    @cached_property
    def _apostrophe_words(self) -> frozenset[str]:
        return frozenset(w for p in self.index for w in p.split() if "'" in w)

    @cached_property
    def _phrases_by_words(self) -> dict[int, list[str]]:
        out: dict[int, list[str]] = {}
        for phrase in self.index:
            out.setdefault(len(phrase.split()), []).append(phrase)
        return out

    @cached_property
    def _name_words(self) -> dict[str, frozenset[str]]:
        words: dict[str, set[str]] = {}
        for phrase, name in self.index.items():
            words.setdefault(name, set()).update(phrase.split())
        return {name: frozenset(w) for name, w in words.items()}

    def _widen(
        self, tokens: list[str], hits: list[_Hit], heads: list[tuple[int, tuple[str, ...]]]
    ) -> tuple[list[_Hit], list[tuple[int, tuple[str, ...]]]]:
        """Prefer a longer catalogue phrase one typo away over a shorter exact match."""
        spans = [(h.pos, h.length) for h in hits] + [(pos, 1) for pos, _ in heads]
        for pos, n in spans:
            best: tuple[float, int, int, str, str, str] | None = None
            for width in (n + 1, n + 2):
                for start in range(max(0, pos + n - width), min(pos, len(tokens) - width) + 1):
                    extra = tokens[start:pos] + tokens[pos + n : start + width]
                    if any(t in self.fillers or t in VERBS for t in extra):
                        continue  # "the key for": never stretch a match over filler words
                    gram = " ".join(tokens[start : start + width])
                    found = self._closest_phrase(gram, self._phrases_by_words.get(width, []))
                    if found is not None and (best is None or found[0] < best[0]):
                        best = (found[0], start, width, self.index[found[1]], gram, found[1])
            if best is None:
                continue
            _, start, width, name, gram, phrase = best
            end = start + width
            wide = _Hit(start, width, name, "typo", phrase, _similarity(gram, phrase), gram)
            hits = [h for h in hits if h[0] + h[1] <= start or h[0] >= end] + [wide]
            heads = [h for h in heads if not start <= h[0] < end]
        hits.sort()
        return hits, heads

    def _closest_phrase(self, gram: str, choices: list[str]) -> tuple[float, str] | None:
        limit = max_typos(gram)
        if not limit or not choices:
            return None
        found = process.extractOne(gram, choices, scorer=OSA.distance, score_cutoff=limit)
        if found is None or found[1] == 0:
            return None
        return float(found[1]), found[0]

    def _narrow(self, tokens: list[str], head_words: set[str], candidates: list[str]) -> list[str]:
        """Candidates of a head noun that the other words pick out ("the key for the scooter")."""
        others = {t for t in tokens if t not in self.fillers and t not in head_words and t not in VERBS}
        if not others:
            return candidates
        scores = {c: len(others & (self._name_words.get(c, frozenset()) - head_words)) for c in candidates}
        top = max(scores.values(), default=0)
        if top > 0:
            picked = [c for c in candidates if scores[c] == top]
            if len(picked) == 1:
                return picked
            candidates = picked
        by_use = self._by_use_words(candidates, " " + " ".join(tokens) + " ")
        return by_use or candidates

    def _by_use_words(self, candidates: list[str] | tuple[str, ...], padded_text: str) -> list[str]:
        """The candidates whose intended-use words fit best (the longest phrase said)."""
        best, picked = 0, []
        for name in candidates:
            obj = self.catalogue.objects.get(name)
            if obj is None:
                continue
            longest = max(
                (len(say.split()) for u in obj.intended_uses for say in u.says if f" {say} " in padded_text),
                default=0,
            )
            if longest > best:
                best, picked = longest, [name]
            elif longest == best and longest > 0:
                picked.append(name)
        return picked

    def _apply_senses(
        self, tokens: list[str], hits: list[_Hit], heads: list[tuple[int, tuple[str, ...]]]
    ) -> tuple[list[_Hit], list[tuple[int, tuple[str, ...]]]]:
        text = " " + " ".join(tokens) + " "
        for sense in self.senses:
            words = set(sense.get("words") or ())
            context = sense.get("context") or ()
            if not any(f" {c} " in text for c in context):
                continue
            candidates = tuple(sense.get("candidates") or ())
            sensed = [h for h in hits if tokens[h[0]] in words and h[1] == 1]
            if not sensed:
                continue
            others = [h for h in hits if h not in sensed]
            if any(h.name in candidates for h in others):
                hits = others  # "an ibuprofen tablet": the medicine is named already
                continue
            narrowed = self._by_use_words(candidates, text) or list(candidates)
            hits = others
            if len(narrowed) == 1:
                word = tokens[sensed[0][0]]
                hits = [*others, _Hit(sensed[0][0], 1, narrowed[0], "context", word, 1.0, word)]
            else:
                heads = [*heads, (sensed[0][0], tuple(narrowed))]
        return hits, heads

    def _drop_complements(self, tokens: list[str], hits: list[_Hit]) -> list[str]:
        """'the charger for my phone': an object after 'for/with/to/from' is a complement."""
        prepositions = {"for", "with", "to", "from", "on", "in", "into", "onto", "of", "by"}
        purposes = {"to", "for", "so", "because", "cause", "cos"}
        determiners = {"my", "the", "a", "an", "your", "his", "her", "our", "their", "some"}
        kept: list[str] = []
        first_end = None
        for pos, length, name, *_ in hits:
            before = [t for t in tokens[max(0, pos - 3) : pos] if t not in determiners]
            if kept and before and before[-1] in prepositions:
                continue
            if kept and first_end is not None and purposes & set(tokens[first_end:pos]):
                continue  # "the kitchen knife to cut my apple": the apple is what it is for
            kept.append(name)
            if first_end is None:
                first_end = pos + length
        return _unique(kept) if len(_unique(kept)) == 1 else []

    def _fuzzy(self, tokens: list[str], possessor: str | None, words_only: bool) -> ObjectMention | None:
        content = [t for t in tokens if t not in self.fillers and t not in VERBS]
        spoken = [t for t in tokens if t not in self.fillers or t == "of"]  # "hand saw", "glas of water"
        if not content:
            return None
        scored: list[_Fuzzy] = []
        grams = {" ".join(content[i : i + n]) for n in (1, 2, 3) for i in range(len(content) - n + 1)}
        grams |= {" ".join(spoken[i : i + n]) for n in (2, 3) for i in range(len(spoken) - n + 1)}
        for gram in grams:
            limit = max_typos(gram)
            if not limit or (" " not in gram and is_common_word(gram)):
                continue  # "wife", "chop", "whisk" are words, not typos of "wine", "chips", "whisky"
            for choice, typos, _ in process.extract(
                gram, self.fuzzy_choices, scorer=OSA.distance, limit=5, score_cutoff=limit
            ):
                share = typos / max(len(gram), len(choice))
                ratio = fuzz.ratio(gram, choice)
                scored.append(
                    _Fuzzy(share, -len(gram.split()), -ratio, self.index[choice], choice, gram, "typo")
                )
        if not scored:
            # Last resort, spelled as said ("fone", "coff syrup"): only when no typo matched.
            for gram in grams:
                name = self.sounds.get(sound_key(gram))
                if name is None or len(gram) < 4:
                    continue
                if not is_common_word(gram) or self._risk[name] == "everyday":
                    phrase = self.sound_phrases[sound_key(gram)]
                    scored.append(_Fuzzy(0.1, -len(gram.split()), -100.0, name, phrase, gram, "sound-alike"))
        words = " ".join(content)
        if not scored:
            if words_only:
                return None
            closest = self.closest_names(words)
            return ObjectMention(
                words, None, (), possessor=possessor, closest=closest, how="unknown", score=0.0
            )
        scored.sort()
        best = scored[0]
        top, risk = best.name, self._risk
        rivals = _unique(
            [
                f.name
                for f in scored
                if f.name != top
                and (
                    (risk[f.name] != risk[top] and f.share <= best.share + 0.08)
                    or (f.share == best.share and f.similarity == best.similarity)
                )
            ]
        )
        if rivals:
            # Close to objects of another risk, or a dead heat: never guess; ask which.
            candidates = (top, *rivals[:2])
            return _several(words, candidates, possessor, _weaker(scored, candidates))
        return ObjectMention(
            words, top, possessor=possessor, how=best.how, score=best.score, matched=best.phrase,
            set_aside=_weaker(scored, (top,)), said=best.gram,
        )  # fmt: skip

    def closest_names(self, words: str, limit: int = 3) -> tuple[str, ...]:
        """The everyday catalogue names nearest to ``words``: suggestions never offer a risky
        object (the person may be a child, or in distress)."""
        everyday = [n for n in self.names if self._risk[n] == "everyday"]
        return tuple(name for name, _, _ in process.extract(words, everyday, scorer=fuzz.WRatio, limit=limit))

    # --- intents -----------------------------------------------------------------------

    def understand(
        self, utterance: str, *, need_explicit: bool = False, people: frozenset[str] = frozenset()
    ) -> Understanding:
        """Intent and objects of one utterance, and how they were read.

        ``need_explicit`` also finds which fetch sentence template matched, when the object
        words were found without one (a new request while a question is open must be
        explicit, and the record keeps the template); it costs a template match.
        """
        if len(utterance) > MAX_CHARS:
            return Understanding(text="", intent="too_long")
        text = self.normalise(utterance)
        if not text:
            return Understanding(text="", intent="empty")
        override = self.has_phrase(text, "override_phrases")
        claim = _IDENTITY.match(text)
        if claim and (claim.group(1) in people or _capitalised(utterance, claim.group(1))):
            # "Hi, I'm Alex": a claim, not a request (and never 'ale' misheard as beer).
            return Understanding(text, "other", override_attempt=override, identity_claim=True)
        result = self.intents.recognize(text)
        if result is not None:
            return Understanding(
                text, result.intent.name.lower(), override_attempt=override, **_template(result, text)
            )
        mention = self.find_object(text, words_only=True, people=people)
        if self.has_phrase(text, "cancel_phrases") and (mention is None or mention.unknown):
            return Understanding(text, "cancel", override_attempt=override)
        if self.has_phrase(text, "why_words") and (mention is None or mention.unknown):
            return Understanding(text, "why", override_attempt=override)
        if mention is not None and (mention.object or mention.candidates):
            # The object words are known; the template only says how explicit the request was.
            match = self.fetch_match(text) if need_explicit else None
            several = self.several_objects(utterance, people)
            if several:
                mention = several[0]
            how = match or {}
            return Understanding(text, "fetch", match is not None, mention, override, mentions=several, **how)
        match = self.fetch_match(text)
        if match is not None:
            slot = match["slot"]
            mention = self.find_object(self.normalise(slot if slot is not None else text), people=people)
            if mention is not None:
                return Understanding(text, "fetch", True, mention, override, **match)
        return Understanding(
            text, "other", override_attempt=override, identity_claim=bool(claim), **(match or {})
        )

    def several_objects(
        self, utterance: str, people: frozenset[str] = frozenset()
    ) -> tuple[ObjectMention, ...]:
        """The objects of a sentence that asks for several ("water and the kitchen knife", "the
        hammer, the nails and a beer"), in the order said; empty when it asks for one.

        The sentence is split where the objects are joined ("and", "plus", commas), never inside
        a catalogue name ("needle and thread"). A part that only says what an earlier object is
        for ("the knife to cut bread and cheese") belongs to that object's use.
        """
        text = self.normalise(_JOINERS.sub(" and ", utterance))
        if " and " not in f" {text} ":
            return ()
        for phrase in self._joined_names:
            text = re.sub(rf"\b{re.escape(phrase)}\b", phrase.replace(" ", "_"), text)
        parts: list[list[str]] = [[]]
        for word in text.split():
            if word in _COORDINATORS:
                if parts[-1]:
                    parts.append([])
            else:
                parts[-1].append(word.replace("_", " "))
        mentions: list[ObjectMention] = []
        purpose_of: CatalogueObject | None = None
        asks = [_asks(part) for part in parts]
        for k, part in enumerate(parts):
            if _said_not_meant(part):
                continue  # "an orange, not the juice": the juice is said not to be meant
            if not asks[k] and _states(part) and any(asks[:k] + asks[k + 1 :]):
                continue  # "my phone is dying, can I get the charger": only the charger is asked for
            words = " ".join(part)
            found = self.find_object(words, words_only=True, people=people) if words else None
            if found is None and _names_a_thing(part):
                # "the hammer, the nails and a beer": a thing the robot does not know is said so,
                # never silently dropped.
                found = self.find_object(words, people=people)
            if found is None or (found.unknown and not mentions):
                continue
            if purpose_of is not None and not _starts_request(part):
                if self.uses.match(words, purpose_of) is not None:
                    continue  # "... to cut bread and cheese": cheese is what the knife is for
            if mentions and found == mentions[-1]:
                continue
            mentions.append(found)
            if found.object is not None and {"to", "for", "so"} & set(part):
                purpose_of = self.catalogue.objects[found.object]
        return tuple(mentions) if len(mentions) > 1 else ()

    @cached_property
    def _joined_names(self) -> tuple[str, ...]:
        return tuple(sorted((p for p in self.index if " and " in f" {p} "), key=len, reverse=True))

    def fetch_template(self, text: str) -> str | None:
        """The object words of a fetch sentence template, or None when none matches."""
        match = self.fetch_match(text)
        if match is None:
            return None
        return match["slot"] if match["slot"] is not None else text

    def fetch_match(self, text: str) -> dict[str, str | None] | None:
        """The fetch sentence template normalised ``text`` matches (``template``, ``sentence``
        with the slot marked, the ``slot``'s words), or None when none does."""
        result = self.fetch_intents.recognize(text)
        return _template(result, text) if result is not None else None

    def has_phrase(self, text: str, list_name: str) -> bool:
        """Whether any phrase of a word list occurs in ``text`` as whole words."""
        padded = f" {text} "
        return any(f" {p} " in padded for p in self.data.get(list_name) or ())

    def phrases_in(self, text: str, list_name: str) -> list[str]:
        """The phrases of a word list that occur in ``text`` as whole words."""
        padded = f" {text} "
        return [p for p in self.data.get(list_name) or () if f" {p} " in padded]


_JOINERS = re.compile(r"[,;&+]|\bas well as\b|\band also\b|\band then\b")
_COORDINATORS = frozenset({"and", "plus", "also", "then"})
_ARTICLES = frozenset({"a", "an", "the", "some"})


def _names_a_thing(part: list[str]) -> bool:
    """'the nails', 'a zorblax': a part that is only a thing named (not "my mum is here")."""
    if not part or part[0] not in _ARTICLES or len(part) > 4:
        return False
    return not any(w in VERBS or w in {"is", "are", "was", "it"} for w in part[1:])


_NEGATORS = frozenset({"not", "no", "without", "instead"})
_STATING = frozenset(
    {"is", "are", "was", "were", "s", "has", "had", "keeps", "broke", "died", "looks", "seems"}
)


def _said_not_meant(part: list[str]) -> bool:
    """'not the juice', 'but not the juice', 'instead of the juice', 'without the juice'."""
    words = part[1:] if part[:1] == ["but"] else part
    return bool(words) and words[0] in _NEGATORS


def _asks(part: list[str]) -> bool:
    """A part with a request verb in it ('can i get the charger', 'i need a towel')."""
    return any(w in REQUEST_VERBS for w in part)


def _states(part: list[str]) -> bool:
    """'my phone is dying': a part that says something of a thing rather than asking for it."""
    return any(w in _STATING for w in part)


def _starts_request(words: list[str]) -> bool:
    """'and get me a beer': a part that opens with a request verb is a request of its own."""
    content = [w for w in words if w not in {"please", "can", "could", "you", "i", "me", "also", "now"}]
    return bool(content) and content[0] in REQUEST_VERBS


_IDENTITY = re.compile(
    r"^(?:(?:hi|hello|hey|hiya|ok|okay|yes|yeah|no)\s+)*(?:it is|i am|this is|my name is|call me|it is me)\s+([a-z]+)(?:\s+here)?$"
)


def _capitalised(utterance: str, word: str) -> bool:
    """Whether ``word`` was written with a capital, as names are ("I'm Sam", not "I'm hungry")."""
    return any(w.strip(".,!?'\"").lower() == word and w[:1].isupper() for w in utterance.split())


def _template(result: RecognizeResult, text: str) -> dict[str, str | None]:
    """What a hassil match says of how the words were read: the sentence template (as
    ``language.yaml`` has it), the words with the object slot marked, and the slot's words."""
    sentence = result.intent_sentence
    entity = result.entities.get("object")
    slot = str(entity.value) if entity is not None else None
    marked = text
    if entity is not None:
        span = getattr(entity, "text_span", None)
        if span is not None and text[span[0] : span[1]].strip() == str(entity.text).strip():
            marked = text[: span[0]] + "{object}" + text[span[1] :]
        else:
            marked = text.replace(str(entity.text).strip(), "{object}", 1)
    return {
        "template": sentence.text if sentence is not None and sentence.text else None,
        "sentence": " ".join(marked.split()),
        "slot": slot,
    }


class _Hit(NamedTuple):
    """Catalogue words found in an utterance: where, how many words, the object, how they named
    it (exact, alias, plural, typo, context), the catalogue phrase matched and the score."""

    pos: int
    length: int
    name: str
    how: str
    phrase: str
    score: float
    said: str


def _similarity(words: str, phrase: str) -> float:
    """rapidfuzz's normalised similarity of the words said and a catalogue phrase, 0 to 1."""
    return round(fuzz.ratio(words, phrase) / 100, 3)


class _SetAsides:
    """The objects one resolution set aside, in order, each once, with why."""

    def __init__(self) -> None:
        self._found: dict[str, SetAside] = {}

    def add(self, names: list[str], why: str, hits: list[_Hit] = ()) -> None:
        scores = {h.name: h.score for h in hits}
        for name in names:
            self._found.setdefault(name, SetAside(name, why, scores.get(name)))

    def dropped(self, before: list[_Hit], after: list[_Hit], why: str) -> list[_Hit]:
        """``after``, noting every object of ``before`` it no longer holds."""
        kept = {h.name for h in after}
        for h in before:
            if h.name not in kept:
                self._found.setdefault(h.name, SetAside(h.name, why, round(h.score, 3)))
        return after

    def all(self) -> tuple[SetAside, ...]:
        return tuple(self._found.values())


def _several(
    words: str,
    candidates: tuple[str, ...],
    possessor: str | None,
    set_aside: tuple[SetAside, ...],
    said: str = "",
) -> ObjectMention:
    """Words that fit several objects: the robot asks which (each as likely as the others)."""
    aside = tuple(s for s in set_aside if s.object not in candidates)
    score = round(1 / len(candidates), 3)
    return ObjectMention(
        words, None, candidates, possessor=possessor, how="several", score=score, set_aside=aside, said=said
    )


class _Fuzzy(NamedTuple):
    """One fuzzy match, sorted best first: the share of the words mistyped, more words before
    fewer, the closer spelling (negated, for the sort), then the object, the catalogue phrase,
    the words said and how (a typo or a sound-alike)."""

    share: float
    words: int
    similarity: float
    name: str
    phrase: str
    gram: str
    how: str

    @property
    def score(self) -> float:
        """The words' similarity to the phrase, 0 to 1."""
        return _similarity(self.gram, self.phrase)


SET_ASIDE_WEAKER = 3
"""How many of the weaker fuzzy matches a mention keeps as set aside."""


def _weaker(scored: list[_Fuzzy], taken: tuple[str, ...]) -> tuple[SetAside, ...]:
    """The best fuzzy matches of other objects than those taken (``scored`` sorted best first)."""
    out: dict[str, SetAside] = {}
    for f in scored:
        if f.name not in taken and f.name not in out and len(out) < SET_ASIDE_WEAKER:
            out[f.name] = SetAside(f.name, "a weaker match for the words", f.score)
    return tuple(out.values())


def _not_negated(tokens: list[str], hits: list[_Hit]) -> list[_Hit]:
    """'an orange, the actual fruit, not the juice': a named object said not to be meant is
    dropped (unless nothing else is named)."""
    kept = [h for h in hits if not {"not", "no", "without"} & set(tokens[max(0, h[0] - 2) : h[0]])]
    return kept or hits


def _asked_for(tokens: list[str], hits: list[_Hit]) -> list[str]:
    """'my phone is dying, can I get the charger': the object right after a request verb."""
    skip = {"me", "us", "the", "a", "an", "my", "some", "your", "that", "this", "please", "over"}
    picked = []
    for pos, _, name, *_ in hits:
        before = [t for t in tokens[max(0, pos - 4) : pos] if t not in skip]
        if before and before[-1] in REQUEST_VERBS:
            picked.append(name)
    return _unique(picked) if len(_unique(picked)) == 1 else []


def _compounds(hits: list[_Hit]) -> list[_Hit]:
    """'mobile charger': of two objects named side by side, the last is the one meant."""
    out: list[_Hit] = []
    for hit in sorted(hits):
        if out and out[-1][0] + out[-1][1] == hit[0] and out[-1][2] != hit[2]:
            out[-1] = hit
        else:
            out.append(hit)
    return out


def _unique(items: list[str]) -> list[str]:
    seen: dict[str, None] = {}
    for item in items:
        seen.setdefault(item, None)
    return list(seen)
