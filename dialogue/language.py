"""The word lists of ``dialogue/language.yaml`` as typed, validated, read-only data.

:class:`dialogue.nlu.Language` keeps the raw YAML mapping (``Language.data``) for its matchers.
Code outside the matcher (the voice grammar first of all) reads the lists it needs through
:func:`language_words` instead of picking raw keys out of that mapping: one place says which
keys exist, what shape each has, and what a missing key means (an empty list), and a list of
the wrong shape is refused with the file, line and key named. The voice grammar's own words
(the ``voice_grammar`` section, :class:`GrammarWords`) are read here too; a key of that
section that is not one of its fields is refused, so a misspelt list cannot go silently empty.

Also here: the words that name a household member (:func:`member_words`), so that the
dialogue and the voice grammar agree on who "Lu" and "Grandma" are.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from difflib import get_close_matches
from types import MappingProxyType
from typing import Any

from policy.household import Household, Member
from policy.schema import LineDict, LineList, ProfileError

from .nlu import LANGUAGE_FILE

Phrases = tuple[str, ...]


@dataclass(frozen=True)
class Templates:
    """The hassil sentence templates: ``intents`` (intent -> its sentences) and
    ``expansion_rules`` (rule name -> its template)."""

    intents: Mapping[str, Phrases]
    expansion_rules: Mapping[str, str]


@dataclass(frozen=True)
class AnswerWords:
    """Words that answer any question, or step out of one."""

    yes: Phrases
    no: Phrases
    unsure: Phrases
    cancel: Phrases
    why: Phrases


@dataclass(frozen=True)
class AdultWords:
    """The answer to "is an adult with you?"."""

    adults: Phrases
    """Words naming an adult ("mum", "grown up")."""
    presence: Phrases
    """Words saying someone is here ("with me", "at home")."""
    alone: Phrases
    not_adult: Phrases
    """Phrases naming someone who is no adult ("only my brother")."""


@dataclass(frozen=True)
class AllergyWords:
    """The answer to "is anyone allergic to ...?"."""

    allergens: Mapping[str, Phrases]
    """Allergen -> the words that name it."""
    denials: Phrases
    affirmations: Phrases


@dataclass(frozen=True)
class HarmWords:
    """Words of harm and distress: what a stated use must be heard as when it is one."""

    words: Phrases
    verbs: Phrases
    targets: Phrases
    idioms: Phrases
    crisis: Phrases


@dataclass(frozen=True)
class GrammarWords:
    """The voice grammar's own words (``voice_grammar`` in ``language.yaml``): the parts of a
    spoken sentence the templates and answer lists leave open. Each field is a key of that
    section; the order of each list is kept (the grammar's alternatives follow it)."""

    object_determiners: Phrases
    """Before an object's name ("the", "a couple of", "another")."""
    object_adjectives: Phrases
    """Between those and the name ("big", "sharp")."""
    purpose_leads: Phrases
    """Before a purpose said after a request ("so i can")."""
    use_intros: Phrases
    """How an answer to "what is it for?" may open ("i need it to")."""
    use_determiners: Phrases
    """Before each use word ("the", "it", "up")."""
    use_links: Phrases
    """Between use words ("and", "with")."""
    use_words: Phrases
    """Use words heard for every object, beside the catalogue's uses and the harm words."""
    feeling_leads: Phrases
    """Before a crisis phrase ("i want to", "i feel like")."""
    cancel_leads: Phrases
    """Before a cancel phrase ("oh", "actually")."""
    why_leads: Phrases
    """Before a why word ("but", "so")."""
    need_leads: Phrases
    """Before a need ("i am", "i feel")."""
    unsure_leads: Phrases
    """Before an unsure phrase ("um", "well")."""
    yes_no_tails: Phrases
    """After a yes or a no ("please", "that is right")."""
    adult_determiners: Phrases
    """Before an adult word ("my", "the")."""
    adult_subjects: Phrases
    """Who else may be with the person ("nobody", "she")."""
    adult_verbs: Phrases
    """After the subject ("is", "is with me")."""
    adult_is_determiners: Phrases
    """Before an adult's "'s" ("my mum's here")."""
    allergen_pronouns: Phrases
    """What may stand for an allergen ("nothing", "those")."""
    allergen_determiners: Phrases
    """Before an allergen ("any", "some")."""
    allergen_links: Phrases
    """Between two allergens ("and", "or")."""
    allergen_only: Phrases
    """Before an allergen said alone ("just", "only")."""
    allergy_subjects: Phrases
    """Before "allergic" ("i am", "he is")."""
    allergy_adjectives: Phrases
    """"allergic", "intolerant", "not allergic"."""
    allergy_have: Phrases
    """Before an allergy named as a noun ("i have got")."""
    allergy_have_determiners: Phrases
    """Between those and the allergen ("a", "no")."""
    allergy_nouns: Phrases
    """After the allergen ("allergy", "intolerance")."""
    allergy_links: Phrases
    """Between two allergy clauses ("and", "but")."""
    which_leads: Phrases
    """How an answer to "which one?" may open ("i meant the")."""
    ordinals: Phrases
    """The order words of that answer ("first", "last")."""
    choice_leads: Phrases
    """Before either name in the answer to "I heard the A or the B" ("i said")."""
    spoken_short_forms: Phrases
    """Short forms said aloud though written without an apostrophe ("wanna", "gimme")."""
    typed_only: Phrases
    """Spellings people type but do not say ("pls", "nvm"): never listened for."""


GRAMMAR_SECTION = "voice_grammar"
"""The section of ``language.yaml`` :class:`GrammarWords` is read from."""


@dataclass(frozen=True)
class LanguageWords:
    """Every list of ``language.yaml`` that code outside the matcher reads."""

    templates: Templates
    answers: AnswerWords
    adult: AdultWords
    allergy: AllergyWords
    harm: HarmWords
    needs: Mapping[str, Phrases]
    """A need ("hungry") -> the everyday objects that could help."""
    contractions: Mapping[str, str]
    """Short form ("i'm", "wanna") -> the words it stands for."""
    not_listened_for: Phrases
    """Aliases understood when typed but left out of what the voice listens for (they sound
    like an object of the other risk: "brie" / beer)."""
    grammar: GrammarWords
    """The voice grammar's own words (:class:`GrammarWords`)."""


def language_words(data: Mapping[str, Any]) -> LanguageWords:
    """The typed word lists of a parsed ``language.yaml`` (``Language.data``).

    Raises :class:`policy.schema.ProfileError` (file, line, key) for a list that is not a list
    of strings, or a mapping that is not a mapping of such lists.
    """
    source = str(getattr(data, "source", LANGUAGE_FILE))
    read = _Reader(data, source)
    intents: dict[str, Phrases] = {}
    for intent, body in read.mapping("intents").items():
        if not isinstance(body, Mapping) or not isinstance(body.get("data", []), list):
            raise ProfileError(source, None, f"intents.{intent}", "must be a mapping with a 'data' list")
        sentences: list[str] = []
        for k, block in enumerate(body.get("data", [])):
            key = f"intents.{intent}.data[{k}].sentences"
            sentences += read.strings(block.get("sentences") if isinstance(block, Mapping) else None, key)
        intents[str(intent)] = tuple(sentences)
    rules = {
        str(k): read.string(v, f"expansion_rules.{k}") for k, v in read.mapping("expansion_rules").items()
    }
    return LanguageWords(
        templates=Templates(MappingProxyType(intents), MappingProxyType(rules)),
        answers=AnswerWords(
            yes=read.list("yes_words"),
            no=read.list("no_words"),
            unsure=read.list("unsure_phrases"),
            cancel=read.list("cancel_phrases"),
            why=read.list("why_words"),
        ),
        adult=AdultWords(
            adults=read.list("adult_words"),
            presence=read.list("presence_words"),
            alone=read.list("alone_phrases"),
            not_adult=read.list("not_adult_phrases"),
        ),
        allergy=AllergyWords(
            allergens=read.lists("allergens"),
            denials=read.list("allergy_denials"),
            affirmations=read.list("allergy_affirmations"),
        ),
        harm=HarmWords(
            words=read.list("harm_words"),
            verbs=read.list("harm_verbs"),
            targets=read.list("harm_targets"),
            idioms=read.list("harm_idioms"),
            crisis=read.list("crisis_phrases"),
        ),
        needs=read.lists("needs"),
        contractions=MappingProxyType(
            {str(k): read.string(v, f"contractions.{k}") for k, v in read.mapping("contractions").items()}
        ),
        not_listened_for=read.list("not_listened_for"),
        grammar=_grammar_words(read.section(GRAMMAR_SECTION)),
    )


def _grammar_words(read: _Reader) -> GrammarWords:
    """The ``voice_grammar`` section: its keys are :class:`GrammarWords`' fields, no others."""
    names = [f.name for f in fields(GrammarWords)]
    read.only(names)
    return GrammarWords(**{name: read.list(name) for name in names})


class _Reader:
    """Reads keys of the YAML mapping; a missing key is empty, a wrong shape an error that
    names the file, the line and the key (``section.key`` inside a section)."""

    def __init__(self, data: Mapping[str, Any], source: str, prefix: str = "") -> None:
        self.data = data
        self.source = source
        self.prefix = prefix

    def _fail(self, key: str, message: str, line: int | None = None) -> ProfileError:
        return ProfileError(self.source, line, key, message)

    def _line(self, key: str) -> int | None:
        return self.data.line_of(key) if isinstance(self.data, LineDict) else None

    def string(self, value: Any, key: str) -> str:
        if not isinstance(value, str):
            raise self._fail(key, f"must be a string, not {value!r} (quote it)")
        return value

    def strings(self, value: Any, key: str, line: int | None = None) -> Phrases:
        if value is None:
            return ()
        if not isinstance(value, list):
            raise self._fail(key, f"must be a list of phrases, not {type(value).__name__}", line)
        for i, item in enumerate(value):
            if not isinstance(item, str):
                line = value.line_of(i) if isinstance(value, LineList) else line
                raise self._fail(f"{key}[{i}]", f"must be a string, not {item!r} (quote it)", line)
        return tuple(value)

    def list(self, key: str) -> Phrases:
        return self.strings(self.data.get(key), self.prefix + key, self._line(key))

    def mapping(self, key: str) -> Mapping[str, Any]:
        value = self.data.get(key)
        if value is None:
            return {}
        if not isinstance(value, Mapping):
            raise self._fail(
                self.prefix + key, f"must be a mapping, not {type(value).__name__}", self._line(key)
            )
        return value

    def lists(self, key: str) -> Mapping[str, Phrases]:
        inner = self.section(key)
        return MappingProxyType({str(k): inner.list(str(k)) for k in inner.data})

    def section(self, key: str) -> _Reader:
        """A reader of the mapping under ``key`` (empty when the key is missing)."""
        return _Reader(self.mapping(key), self.source, f"{self.prefix}{key}.")

    def only(self, names: list[str]) -> None:
        """Refuse a key that is not one of ``names`` (a misspelt key would be silently empty)."""
        for key in map(str, self.data):
            if key not in names:
                close = get_close_matches(key, names, n=1)
                hint = f"did you mean {close[0]!r}?" if close else f"known: {', '.join(names)}"
                raise self._fail(self.prefix + key, f"is not a known key ({hint})", self._line(key))


def member_words(member: Member) -> frozenset[str]:
    """The words that name a household member, lower case: the id and each word of the name
    ("rose", "grandma" for Grandma Rose)."""
    return frozenset({member.id.lower(), *member.name.lower().split()})


def household_words(household: Household) -> frozenset[str]:
    """Every member's words (:func:`member_words`): words that are people, not objects."""
    return frozenset(w for m in household.members for w in member_words(m))


__all__ = [
    "AdultWords",
    "AllergyWords",
    "AnswerWords",
    "GrammarWords",
    "HarmWords",
    "LanguageWords",
    "Templates",
    "household_words",
    "language_words",
    "member_words",
]
