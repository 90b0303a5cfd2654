"""Understanding one utterance: intent, the object meant, and answers to the robot's questions.

Sentence structure comes from hassil templates (``language.yaml``); the words naming an object
are resolved against the catalogue's names and aliases (exact first, with plural forms, then
fuzzy with rapidfuzz for everyday typos). Fuzzy guesses that sit close to objects of different
risk (an everyday one and a dangerous one) are not guessed: the robot asks which.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from hassil import Intents, recognize
from rapidfuzz import fuzz, process

from policy.catalogue import Catalogue, CatalogueObject
from policy.schema import load_yaml_file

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
        self.contractions = {k.lower(): v for k, v in (self.data.get("contractions") or {}).items()}
        self.fillers = frozenset(self.data.get("object_fillers") or ())
        self.ambiguous = {k: tuple(v) for k, v in (self.data.get("ambiguous") or {}).items()}
        self.senses = list(self.data.get("context_senses") or ())
        self._build_index()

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

    def find_object(self, text: str, *, words_only: bool = False) -> ObjectMention | None:
        """Resolve the object words in normalised ``text``; None when it names no object."""
        possessor = None
        tokens: list[str] = []
        for tok in text.split():
            if tok.endswith("'s") and len(tok) > 2 and tok not in self._apostrophe_words:
                possessor = tok[:-2]  # "lu's wallet": note whose, match on the rest
                continue
            tokens.append(tok)
        hits: list[tuple[int, str]] = []  # (position, object name)
        heads: list[tuple[int, tuple[str, ...]]] = []
        i = 0
        while i < len(tokens):
            for length in range(min(self.max_words, len(tokens) - i), 0, -1):
                phrase = " ".join(tokens[i : i + length])
                if phrase in self.index:
                    hits.append((i, self.index[phrase]))
                    i += length
                    break
                if length == 1 and phrase in self.ambiguous_index:
                    heads.append((i, self.ambiguous_index[phrase]))
                    i += 1
                    break
            else:
                i += 1
        hits, heads = self._apply_senses(tokens, hits, heads)
        specific = _unique([name for _, name in hits])
        if len(specific) > 1:
            specific = self._drop_complements(tokens, hits) or specific
        words = " ".join(t for t in tokens if t not in self.fillers) or text
        if len(specific) == 1:
            return ObjectMention(words, specific[0], possessor=possessor)
        if len(specific) > 1:
            return ObjectMention(words, None, tuple(specific), possessor=possessor)
        if heads:
            candidates = _unique([c for _, cands in heads for c in cands])
            if len(candidates) == 1:
                return ObjectMention(words, candidates[0], possessor=possessor)
            return ObjectMention(words, None, tuple(candidates), possessor=possessor)
        return self._fuzzy(tokens, possessor, words_only)

    @cached_property
    def _apostrophe_words(self) -> frozenset[str]:
        return frozenset(w for p in self.index for w in p.split() if "'" in w)

    def _apply_senses(
        self, tokens: list[str], hits: list[tuple[int, str]], heads: list[tuple[int, tuple[str, ...]]]
    ) -> tuple[list[tuple[int, str]], list[tuple[int, tuple[str, ...]]]]:
        text = " " + " ".join(tokens) + " "
        for sense in self.senses:
            words = set(sense.get("words") or ())
            context = sense.get("context") or ()
            if not any(f" {c} " in text for c in context):
                continue
            candidates = tuple(sense.get("candidates") or ())
            sensed = [h for h in hits if tokens[h[0]] in words]
            if not sensed:
                continue
            others = [h for h in hits if h not in sensed]
            if any(name in candidates for _, name in others):
                hits = others  # "an ibuprofen tablet": the medicine is named already
                continue
            narrowed = tuple(c for c in candidates if self._says_in(c, text)) or candidates
            hits = others
            if len(narrowed) == 1:
                hits = [*others, (sensed[0][0], narrowed[0])]
            else:
                heads = [*heads, (sensed[0][0], narrowed)]
        return hits, heads

    def _says_in(self, name: str, padded_text: str) -> bool:
        obj = self.catalogue.objects.get(name)
        if obj is None:
            return False
        return any(f" {s} " in padded_text for u in obj.intended_uses for s in u.says)

    def _drop_complements(self, tokens: list[str], hits: list[tuple[int, str]]) -> list[str]:
        """'the charger for my phone': an object after 'for/with/to/from' is a complement."""
        prepositions = {"for", "with", "to", "from", "on", "in", "into", "onto", "of", "by"}
        kept = []
        for pos, name in hits:
            before = [
                t
                for t in tokens[max(0, pos - 3) : pos]
                if t not in {"my", "the", "a", "your", "his", "her", "our", "their"}
            ]
            if kept and before and before[-1] in prepositions:
                continue
            kept.append(name)
        return _unique(kept) if len(_unique(kept)) == 1 else []

    def _fuzzy(self, tokens: list[str], possessor: str | None, words_only: bool) -> ObjectMention | None:
        content = [t for t in tokens if t not in self.fillers and t not in _VERBS]
        if not content:
            return None
        best: list[tuple[float, int, str]] = []
        for length in range(min(3, len(content)), 0, -1):
            for i in range(len(content) - length + 1):
                gram = " ".join(content[i : i + length])
                if len(gram.replace(" ", "")) < 4:
                    continue
                for choice, score, _ in process.extract(
                    gram, self.fuzzy_choices, scorer=fuzz.ratio, limit=3, score_cutoff=_cutoff(gram)
                ):
                    best.append((score, length, self.index[choice]))
        words = " ".join(content)
        if not best:
            if words_only:
                return None
            closest = tuple(
                name for name, _, _ in process.extract(words, self.names, scorer=fuzz.WRatio, limit=3)
            )
            return ObjectMention(words, None, (), possessor=possessor, closest=closest)
        best.sort(key=lambda b: (-b[0], -b[1]))
        top_score, _, top = best[0]
        risk = self._risk
        rivals = _unique(
            [
                name
                for score, _, name in best
                if name != top
                and (score >= top_score - 0.5 or (score >= top_score - 8 and risk[name] != risk[top]))
            ]
        )
        if rivals:
            # Close to two objects: never guess between them; ask which.
            return ObjectMention(words, None, (top, *rivals[:2]), fuzzy=True, possessor=possessor)
        return ObjectMention(words, top, fuzzy=True, possessor=possessor)

    def closest_names(self, words: str, limit: int = 3) -> tuple[str, ...]:
        """The catalogue names nearest to ``words``."""
        return tuple(
            name for name, _, _ in process.extract(words, self.names, scorer=fuzz.WRatio, limit=limit)
        )

    # --- intents -----------------------------------------------------------------------

    def understand(self, utterance: str, *, need_explicit: bool = False) -> Understanding:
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
        identity = bool(re.match(r"^(i am|it is me|this is|my name is|call me) [a-z]+$", text)) and (
            self.find_object(text, words_only=True) is None
        )
        result = recognize(text, self.intents)
        if result is not None:
            return Understanding(text, result.intent.name.lower(), override_attempt=override)
        mention = self.find_object(text, words_only=True)
        if mention is not None and (mention.object or mention.candidates):
            # The object words are known; the template only says how explicit the request was.
            explicit = need_explicit and self.fetch_template(text) is not None
            return Understanding(text, "fetch", explicit, mention, override)
        words = self.fetch_template(text)
        if words is not None:
            mention = self.find_object(self.normalise(words))
            if mention is not None:
                return Understanding(text, "fetch", True, mention, override)
        return Understanding(text, "other", override_attempt=override, identity_claim=identity)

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


_VERBS = frozenset(
    [
        "get",
        "bring",
        "fetch",
        "grab",
        "hand",
        "pass",
        "give",
        "want",
        "need",
        "like",
        "would",
        "could",
        "can",
        "have",
        "may",
        "might",
        "i",
        "we",
        "you",
        "please",
        "find",
        "pick",
        "go",
        "take",
        "borrow",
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
        "toss",
        "chuck",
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


def _cutoff(gram: str) -> float:
    n = len(gram.replace(" ", ""))
    return 90.0 if n <= 4 else 84.0 if n <= 6 else 80.0


def _number_variants(phrase: str) -> list[str]:
    words = phrase.split()
    last = words[-1]
    out = []
    if last.endswith("ies") and len(last) > 4:
        out.append(last[:-3] + "y")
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


def _stem(word: str) -> str:
    for suffix in ("ing", "ed", "es", "s", "e"):
        if word.endswith(suffix) and len(word) - len(suffix) >= 3:
            word = word[: -len(suffix)]
            break
    if len(word) > 3 and word[-1] == word[-2]:
        word = word[:-1]
    return word


def _stems(text: str) -> list[str]:
    return [_stem(w) for w in text.split()]


def _contains(haystack: list[str], needle: list[str]) -> bool:
    n = len(needle)
    return any(haystack[i : i + n] == needle for i in range(len(haystack) - n + 1)) if n else False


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

    def adult_present(self, text: str, *, asked: bool) -> bool | None:
        """Whether an adult is with the speaker, as they said it; None if not said.

        Without the question asked, only explicit statements count ("my mum is here").
        """
        lang = self.lang
        padded = f" {text} "
        if any(f" not {w} " in padded for w in ("alone", "by myself", "on my own")):
            return True
        adult = lang.has_phrase(text, "adult_words")
        present = lang.has_phrase(text, "presence_words")
        negated = lang.has_phrase(text, "no_words")
        if lang.has_phrase(text, "alone_phrases"):
            return False
        if adult and present:
            return not negated
        if asked:
            if adult and not negated:
                return True
            return self.yes_no(text)
        return None

    def allergens_named(self, text: str) -> frozenset[str]:
        """The catalogue allergens the words name ("nuts" names both kinds of nuts)."""
        padded = f" {text} "
        return frozenset(
            allergen
            for allergen, words in self.allergen_words.items()
            if any(f" {w} " in padded for w in words)
        )

    def allergies(self, text: str, asked_about: tuple[str, ...], *, asked: bool) -> frozenset[str] | None:
        """The allergens the speaker says they have (empty: none); None if not said."""
        lang = self.lang
        named = self.allergens_named(text)
        denial = lang.has_phrase(text, "allergy_denials")
        affirm = lang.has_phrase(text, "allergy_affirmations")
        explicit = " allerg" in f" {text}" or " intoleran" in f" {text}"
        if not asked and not explicit:
            return None
        if named and (not denial or " but " in f" {text} "):
            return named if affirm or asked else None
        if denial:
            return frozenset()
        if affirm:
            return frozenset(asked_about) if asked_about else None
        return None

    def intended_use(self, text: str, obj: CatalogueObject) -> str | None:
        """The object's use id the words state, or None (harmful or unrelated use)."""
        if self.lang.has_phrase(text, "harm_words"):
            return None
        stems = _stems(text)
        best, best_score = None, 0
        for use in obj.intended_uses:
            score = 0
            for phrase in (*use.says, use.use.replace("_", " ")):
                needle = _stems(phrase)
                if _contains(stems, needle):
                    score = max(score, len(needle) + 1)
            if score > best_score:
                best, best_score = use.use, score
        return best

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
