"""The word lists of ``dialogue/language.yaml`` as typed, validated, read-only data.

:class:`dialogue.nlu.Language` keeps the raw YAML mapping (``Language.data``) for its matchers.
Code outside the matcher (the voice grammar first of all) reads the lists it needs through
:func:`language_words` instead of picking raw keys out of that mapping: one place says which
keys exist, what shape each has, and what a missing key means (an empty list), and a list of
the wrong shape is refused with the file, line and key named.

Also here: the words that name a household member (:func:`member_words`), so that the
dialogue and the voice grammar agree on who "Lu" and "Grandma" are.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from policy.household import Household, Member
from policy.schema import LineList, ProfileError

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
    )


class _Reader:
    """Reads keys of the YAML mapping; a missing key is empty, a wrong shape an error."""

    def __init__(self, data: Mapping[str, Any], source: str) -> None:
        self.data = data
        self.source = source

    def _fail(self, key: str, message: str, line: int | None = None) -> ProfileError:
        return ProfileError(self.source, line, key, message)

    def string(self, value: Any, key: str) -> str:
        if not isinstance(value, str):
            raise self._fail(key, f"must be a string, not {value!r} (quote it)")
        return value

    def strings(self, value: Any, key: str) -> Phrases:
        if value is None:
            return ()
        if not isinstance(value, list):
            raise self._fail(key, f"must be a list of phrases, not {type(value).__name__}")
        for i, item in enumerate(value):
            if not isinstance(item, str):
                line = value.line_of(i) if isinstance(value, LineList) else None
                raise self._fail(f"{key}[{i}]", f"must be a string, not {item!r} (quote it)", line)
        return tuple(value)

    def list(self, key: str) -> Phrases:
        return self.strings(self.data.get(key), key)

    def mapping(self, key: str) -> Mapping[str, Any]:
        value = self.data.get(key)
        if value is None:
            return {}
        if not isinstance(value, Mapping):
            raise self._fail(key, f"must be a mapping, not {type(value).__name__}")
        return value

    def lists(self, key: str) -> Mapping[str, Phrases]:
        return MappingProxyType({str(k): self.strings(v, f"{key}.{k}") for k, v in self.mapping(key).items()})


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
    "HarmWords",
    "LanguageWords",
    "Templates",
    "household_words",
    "language_words",
    "member_words",
]
