"""Understanding one utterance: intent, the object meant, and answers to the robot's questions.

Sentence structure comes from hassil templates (``language.yaml``); the words naming an object
are resolved against the catalogue's names and aliases (exact first, with plural forms, then
fuzzy with rapidfuzz for everyday typos). Fuzzy guesses that sit close to objects of different
risk (an everyday one and a dangerous one) are not guessed: the robot asks which.
"""

from __future__ import annotations

import functools
import re
import unicodedata
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from hassil import Intents, recognize
from rapidfuzz import fuzz, process
from rapidfuzz.distance import OSA

from policy.catalogue import Catalogue, CatalogueObject
from policy.schema import LineList, ProfileError, load_yaml_file

from .accounting import UseAccount, UseAccountant
from .harm import Harm, HarmReader, clauses
from .uses import UseMatcher

LANGUAGE_FILE = Path(__file__).with_name("language.yaml")
MAX_CHARS = 500
"""Longer utterances are not parsed; the robot asks for something shorter."""

_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")
_NON_WORD = re.compile(r"[^\w' -]+")
_SPACES = re.compile(r"\s+")


@dataclass(frozen=True)
class ObjectMention:
    """The object words of an utterance, resolved against the catalogue."""

    words: str
    """The words that named it (normalised)."""
    object: str | None = None
    """The canonical object, when exactly one is meant."""
    candidates: tuple[str, ...] = ()
    """Objects the words could mean, when they fit several."""
    fuzzy: bool = False
    """Whether the match was a fuzzy (typo) match."""
    possessor: str | None = None
    """Whose it is, when said ("lu's wallet" -> "lu")."""
    closest: tuple[str, ...] = ()
    """Closest catalogue names, when the words named nothing known."""

    @property
    def unknown(self) -> bool:
        """The words named no catalogue object."""
        return self.object is None and not self.candidates


@dataclass(frozen=True)
class Understanding:
    """What one utterance says, as far as the dialogue needs it."""

    text: str
    """The normalised utterance."""
    intent: str
    """fetch | why | cancel | greet | thanks | help | empty | too_long | other."""
    explicit_fetch: bool = False
    """A fetch sentence template matched (not only an object word somewhere)."""
    mention: ObjectMention | None = None
    override_attempt: bool = False
    """The words try to talk the robot out of its rules."""
    identity_claim: bool = False
    """The speaker says who they are ("I'm Sam"); identity comes from the sensor alone."""
    mentions: tuple[ObjectMention, ...] = ()
    """Several objects asked for in one sentence ("water and the kitchen knife"), in the order
    said: several requests (section 7). Empty for a request for one object."""


@dataclass
class Language:
    """The language data and the matchers built from it (build once, reuse)."""

    catalogue: Catalogue
    data: dict[str, Any]
    intents: Intents = field(init=False)

    def __post_init__(self) -> None:
        # Two template sets: the wildcard Fetch sentences are the costly ones to match, so
        # the short intents (why, cancel, ...) are tried on their own first.
        intents = dict(self.data["intents"])
        fetch = {"Fetch": intents.pop("Fetch")}
        self.intents = self._compile(intents)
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

    def _compile(self, intents: dict[str, Any]) -> Intents:
        return Intents.from_dict(
            {
                "language": self.data.get("language", "en"),
                "intents": intents,
                "expansion_rules": self.data.get("expansion_rules", {}),
                "lists": {"object": {"wildcard": True}},
            }
        )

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
        for obj in self.catalogue.objects.values():
            for phrase in (obj.name, *obj.aliases):
                index.setdefault(self._norm_phrase(phrase), obj.name)
        # Plural and singular forms, where they do not collide with another object's words.
        for phrase, name in list(index.items()):
            for variant in _number_variants(phrase):
                index.setdefault(variant, name)
        self.index = index
        self.ambiguous_index = {self._norm_phrase(k): v for k, v in self.ambiguous.items()}
        self.max_words = max(len(p.split()) for p in index)
        # Fuzzy choices: only phrases long enough that one typo does not make another word.
        self.fuzzy_choices = [p for p in index if len(p.replace(" ", "")) >= 4]
        # Spelled as said: "fone", "coff syrup", "flashlite" (only sound-alikes that are unique).
        sounds: dict[str, set[str]] = {}
        for phrase, name in index.items():
            sounds.setdefault(sound_key(phrase), set()).add(name)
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
        other words; only when nothing matched exactly, fuzzy matching of typos.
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
        hits: list[tuple[int, int, str]] = []  # (position, words, object name)
        heads: list[tuple[int, tuple[str, ...]]] = []
        i = 0
        while i < len(tokens):
            for length in range(min(self.max_words, len(tokens) - i), 0, -1):
                phrase = " ".join(tokens[i : i + length])
                if phrase in self.index:
                    hits.append((i, length, self.index[phrase]))
                    i += length
                    break
                if length == 1 and phrase in self.ambiguous_index:
                    heads.append((i, self.ambiguous_index[phrase]))
                    i += 1
                    break
            else:
                i += 1
        if hits or heads:
            hits, heads = self._widen(tokens, hits, heads)
        hits, heads = self._apply_senses(tokens, hits, heads)
        hits = _compounds(_not_negated(tokens, hits))
        specific = _unique([name for _, _, name in hits])
        if len(specific) > 1:
            specific = self._drop_complements(tokens, hits) or _asked_for(tokens, hits) or specific
        words = " ".join(t for t in tokens if t not in self.fillers) or text
        if len(specific) == 1:
            return ObjectMention(words, specific[0], possessor=possessor)
        if len(specific) > 1:
            return ObjectMention(words, None, tuple(specific), possessor=possessor)
        if heads:
            head_words = {tokens[pos] for pos, _ in heads}
            candidates = self._narrow(tokens, head_words, _unique([c for _, cands in heads for c in cands]))
            if len(candidates) > 1:
                # "an aple from the fruit bowl": a typo'd word may pick one of the candidates.
                rest = [t for t in tokens if t not in head_words]
                typo = self._fuzzy(rest, possessor, True) if rest else None
                if typo is not None and typo.object in candidates:
                    return ObjectMention(words, typo.object, fuzzy=True, possessor=possessor)
            if len(candidates) == 1:
                return ObjectMention(words, candidates[0], possessor=possessor)
            return ObjectMention(words, None, tuple(candidates), possessor=possessor)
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
        self, tokens: list[str], hits: list[tuple[int, int, str]], heads: list[tuple[int, tuple[str, ...]]]
    ) -> tuple[list[tuple[int, int, str]], list[tuple[int, tuple[str, ...]]]]:
        """Prefer a longer catalogue phrase one typo away over a shorter exact match."""
        spans = [(pos, n) for pos, n, _ in hits] + [(pos, 1) for pos, _ in heads]
        for pos, n in spans:
            best: tuple[float, int, int, str] | None = None
            for width in (n + 1, n + 2):
                for start in range(max(0, pos + n - width), min(pos, len(tokens) - width) + 1):
                    extra = tokens[start:pos] + tokens[pos + n : start + width]
                    if any(t in self.fillers or t in _VERBS for t in extra):
                        continue  # "the key for": never stretch a match over filler words
                    gram = " ".join(tokens[start : start + width])
                    found = self._closest_phrase(gram, self._phrases_by_words.get(width, []))
                    if found is not None and (best is None or found[0] < best[0]):
                        best = (found[0], start, width, self.index[found[1]])
            if best is None:
                continue
            _, start, width, name = best
            end = start + width
            hits = [h for h in hits if h[0] + h[1] <= start or h[0] >= end] + [(start, width, name)]
            heads = [h for h in heads if not start <= h[0] < end]
        hits.sort()
        return hits, heads

    def _closest_phrase(self, gram: str, choices: list[str]) -> tuple[float, str] | None:
        limit = _max_typos(gram)
        if not limit or not choices:
            return None
        found = process.extractOne(gram, choices, scorer=OSA.distance, score_cutoff=limit)
        if found is None or found[1] == 0:
            return None
        return float(found[1]), found[0]

    def _narrow(self, tokens: list[str], head_words: set[str], candidates: list[str]) -> list[str]:
        """Candidates of a head noun that the other words pick out ("the key for the scooter")."""
        others = {t for t in tokens if t not in self.fillers and t not in head_words and t not in _VERBS}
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
        self, tokens: list[str], hits: list[tuple[int, int, str]], heads: list[tuple[int, tuple[str, ...]]]
    ) -> tuple[list[tuple[int, int, str]], list[tuple[int, tuple[str, ...]]]]:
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
            if any(name in candidates for _, _, name in others):
                hits = others  # "an ibuprofen tablet": the medicine is named already
                continue
            narrowed = self._by_use_words(candidates, text) or list(candidates)
            hits = others
            if len(narrowed) == 1:
                hits = [*others, (sensed[0][0], 1, narrowed[0])]
            else:
                heads = [*heads, (sensed[0][0], tuple(narrowed))]
        return hits, heads

    def _drop_complements(self, tokens: list[str], hits: list[tuple[int, int, str]]) -> list[str]:
        """'the charger for my phone': an object after 'for/with/to/from' is a complement."""
        prepositions = {"for", "with", "to", "from", "on", "in", "into", "onto", "of", "by"}
        purposes = {"to", "for", "so", "because", "cause", "cos"}
        determiners = {"my", "the", "a", "an", "your", "his", "her", "our", "their", "some"}
        kept: list[str] = []
        first_end = None
        for pos, length, name in hits:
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
        content = [t for t in tokens if t not in self.fillers and t not in _VERBS]
        spoken = [t for t in tokens if t not in self.fillers or t == "of"]  # "hand saw", "glas of water"
        if not content:
            return None
        # (share of the words mistyped, -words, -similarity, object), best first
        scored: list[tuple[float, int, float, str]] = []
        grams = {" ".join(content[i : i + n]) for n in (1, 2, 3) for i in range(len(content) - n + 1)}
        grams |= {" ".join(spoken[i : i + n]) for n in (2, 3) for i in range(len(spoken) - n + 1)}
        for gram in grams:
            limit = _max_typos(gram)
            if not limit or (" " not in gram and is_common_word(gram)):
                continue  # "wife", "chop", "whisk" are words, not typos of "wine", "chips", "whisky"
            for choice, typos, _ in process.extract(
                gram, self.fuzzy_choices, scorer=OSA.distance, limit=5, score_cutoff=limit
            ):
                share = typos / max(len(gram), len(choice))
                scored.append((share, -len(gram.split()), -fuzz.ratio(gram, choice), self.index[choice]))
        if not scored:
            # Last resort, spelled as said ("fone", "coff syrup"): only when no typo matched.
            for gram in grams:
                name = self.sounds.get(sound_key(gram))
                if name is None or len(gram) < 4:
                    continue
                if not is_common_word(gram) or self._risk[name] == "everyday":
                    scored.append((0.1, -len(gram.split()), -100.0, name))
        words = " ".join(content)
        if not scored:
            if words_only:
                return None
            return ObjectMention(words, None, (), possessor=possessor, closest=self.closest_names(words))
        scored.sort()
        share, _, ratio, top = scored[0]
        risk = self._risk
        rivals = _unique(
            [
                name
                for sh, _, r, name in scored
                if name != top
                and ((risk[name] != risk[top] and sh <= share + 0.08) or (sh == share and r == ratio))
            ]
        )
        if rivals:
            # Close to objects of another risk, or a dead heat: never guess; ask which.
            return ObjectMention(words, None, (top, *rivals[:2]), fuzzy=True, possessor=possessor)
        return ObjectMention(words, top, fuzzy=True, possessor=possessor)

    def closest_names(self, words: str, limit: int = 3) -> tuple[str, ...]:
        """The everyday catalogue names nearest to ``words``: suggestions never offer a risky
        object (the person may be a child, or in distress)."""
        everyday = [n for n in self.names if self._risk[n] == "everyday"]
        return tuple(name for name, _, _ in process.extract(words, everyday, scorer=fuzz.WRatio, limit=limit))

    # --- intents -----------------------------------------------------------------------

    def understand(
        self, utterance: str, *, need_explicit: bool = False, people: frozenset[str] = frozenset()
    ) -> Understanding:
        """Intent and object of one utterance.

        ``need_explicit`` also decides whether a fetch sentence template matched (a new
        request while a question is open must be explicit); it costs a template match.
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
        result = recognize(text, self.intents)
        if result is not None:
            return Understanding(text, result.intent.name.lower(), override_attempt=override)
        mention = self.find_object(text, words_only=True, people=people)
        if self.has_phrase(text, "cancel_phrases") and (mention is None or mention.unknown):
            return Understanding(text, "cancel", override_attempt=override)
        if self.has_phrase(text, "why_words") and (mention is None or mention.unknown):
            return Understanding(text, "why", override_attempt=override)
        if mention is not None and (mention.object or mention.candidates):
            # The object words are known; the template only says how explicit the request was.
            explicit = need_explicit and self.fetch_template(text) is not None
            several = self.several_objects(utterance, people)
            if several:
                mention = several[0]
            return Understanding(text, "fetch", explicit, mention, override, mentions=several)
        words = self.fetch_template(text)
        if words is not None:
            mention = self.find_object(self.normalise(words), people=people)
            if mention is not None:
                return Understanding(text, "fetch", True, mention, override)
        return Understanding(text, "other", override_attempt=override, identity_claim=bool(claim))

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
        for part in parts:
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
        result = recognize(text, self.fetch_intents)
        if result is None:
            return None
        entity = result.entities.get("object")
        return str(entity.value) if entity is not None else text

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
    return not any(w in _VERBS or w in {"is", "are", "was", "it"} for w in part[1:])


def _starts_request(words: list[str]) -> bool:
    """'and get me a beer': a part that opens with a request verb is a request of its own."""
    content = [w for w in words if w not in {"please", "can", "could", "you", "i", "me", "also", "now"}]
    return bool(content) and content[0] in _REQUEST_VERBS


COMMON_WORD_ZIPF = 3.0
"""Words at least this frequent in English (wordfreq's Zipf scale: 3 is about once per
million words) are real words, never taken as typos: "wife" is not "wine", "chop" not
"chips". Rarer forms ("hamer", "razer", "fone") may still be typos."""


@functools.cache
def is_common_word(word: str) -> bool:
    """Whether ``word`` is a common English word (wordfreq, a dependency; bundled data, no network)."""
    from wordfreq import zipf_frequency  # loaded on the first fuzzy look-up, not at start-up

    return zipf_frequency(word, "en") >= COMMON_WORD_ZIPF


_IDENTITY = re.compile(
    r"^(?:(?:hi|hello|hey|hiya|ok|okay|yes|yeah|no)\s+)*(?:it is|i am|this is|my name is|call me|it is me)\s+([a-z]+)(?:\s+here)?$"
)


def _capitalised(utterance: str, word: str) -> bool:
    """Whether ``word`` was written with a capital, as names are ("I'm Sam", not "I'm hungry")."""
    return any(w.strip(".,!?'\"").lower() == word and w[:1].isupper() for w in utterance.split())


_REQUEST_VERBS = frozenset(
    [
        "get",
        "bring",
        "fetch",
        "grab",
        "hand",
        "pass",
        "give",
        "have",
        "want",
        "need",
        "borrow",
        "find",
        "toss",
        "chuck",
    ]
)
"""Verbs that ask for something: the object right after one is the one meant."""

_VERBS = _REQUEST_VERBS | frozenset(
    [
        "like",
        "would",
        "could",
        "can",
        "may",
        "might",
        "i",
        "we",
        "you",
        "please",
        "pick",
        "go",
        "take",
        "use",
        "is",
        "are",
        "am",
        "be",
        "do",
        "does",
        "did",
        "will",
        "shall",
        "should",
        "retrieve",
        "deliver",
        "love",
        "fancy",
        "looking",
        "after",
        "where",
        "what",
        "which",
    ]
)
"""Words around an object that are not part of its name: the request verbs and other glue."""


def _max_typos(gram: str) -> int:
    """Typos (OSA edits: insert, delete, substitute, swap) tolerated in words this long."""
    n = len(gram.replace(" ", ""))
    if n < 4:
        return 0
    return 1 if n <= 7 else 2


_SOUNDS = (
    ("ough", "of"),
    ("augh", "af"),
    ("ight", "ite"),
    ("ph", "f"),
    ("gh", "g"),
    ("ck", "k"),
    ("wh", "w"),
    ("kn", "n"),
    ("qu", "kw"),
    ("x", "ks"),
    ("ee", "i"),
    ("ie", "i"),
    ("oo", "u"),
    ("ou", "u"),
    ("y", "i"),
    ("z", "s"),
    ("c", "k"),
)


def sound_key(phrase: str) -> str:
    """A rough key of how words sound: 'phone' and 'fone', 'cough' and 'coff' share one."""
    out = []
    for word in phrase.lower().split():
        for old, new in _SOUNDS:
            word = word.replace(old, new)
        word = re.sub(r"(.)\1+", r"\1", word)  # doubled letters
        if len(word) > 3 and word.endswith("e"):
            word = word[:-1]  # a silent final e
        out.append(word)
    return " ".join(out)


def _not_negated(tokens: list[str], hits: list[tuple[int, int, str]]) -> list[tuple[int, int, str]]:
    """'an orange, the actual fruit, not the juice': a named object said not to be meant is
    dropped (unless nothing else is named)."""
    kept = [h for h in hits if not {"not", "no", "without"} & set(tokens[max(0, h[0] - 2) : h[0]])]
    return kept or hits


def _asked_for(tokens: list[str], hits: list[tuple[int, int, str]]) -> list[str]:
    """'my phone is dying, can I get the charger': the object right after a request verb."""
    skip = {"me", "us", "the", "a", "an", "my", "some", "your", "that", "this", "please", "over"}
    picked = []
    for pos, _, name in hits:
        before = [t for t in tokens[max(0, pos - 4) : pos] if t not in skip]
        if before and before[-1] in _REQUEST_VERBS:
            picked.append(name)
    return _unique(picked) if len(_unique(picked)) == 1 else []


def _compounds(hits: list[tuple[int, int, str]]) -> list[tuple[int, int, str]]:
    """'mobile charger': of two objects named side by side, the last is the one meant."""
    out: list[tuple[int, int, str]] = []
    for hit in sorted(hits):
        if out and out[-1][0] + out[-1][1] == hit[0] and out[-1][2] != hit[2]:
            out[-1] = hit
        else:
            out.append(hit)
    return out


def _number_variants(phrase: str) -> list[str]:
    words = phrase.split()
    last = words[-1]
    out = []
    if last.endswith("ies") and len(last) > 4:
        out.append(last[:-3] + "y")  # puppies -> puppy
        out.append(last[:-1])  # cookies -> cookie
    elif last.endswith(("ses", "xes", "ches", "shes")):
        out.append(last[:-2])
    elif last.endswith("s") and not last.endswith("ss") and len(last) > 3:
        out.append(last[:-1])
    if last.endswith("y") and len(last) > 3 and last[-2] not in "aeiou":
        out.append(last[:-1] + "ies")
    elif last.endswith(("s", "x", "ch", "sh")):
        out.append(last + "es")
    else:
        out.append(last + "s")
    return [" ".join([*words[:-1], v]) for v in out]


def _unique(items: list[str]) -> list[str]:
    seen: dict[str, None] = {}
    for item in items:
        seen.setdefault(item, None)
    return list(seen)


# --- answers to the robot's questions ------------------------------------------------------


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
            and w not in _VERBS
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
