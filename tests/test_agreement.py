"""Agreement of the two recognisers on plain strings (issue 15): which object each names."""

from __future__ import annotations

from typing import Any

import pytest

from assistant.voice.agreement import Agreement, agree, named_objects


@pytest.fixture(scope="module")
def language(profiles: Any) -> Any:
    """The dialogue's language over the shipped catalogue (built once)."""
    from dialogue.nlu import Language

    return Language.load(profiles.catalogue)


def test_same_object_agrees(language: Any) -> None:
    """Whisper's free text, capitals and punctuation included, names pocketsphinx's object."""
    a = agree("hammer", "Can you get me the Hammer?", language)
    assert a.agreed and a.object == "hammer" and a.candidates == ()


def test_alias_agrees_with_the_canonical_name(language: Any) -> None:
    """Whisper's "the remote" and pocketsphinx's "tv remote" are one object."""
    assert agree("tv remote", "I need the remote.", language).object == "tv remote"


def test_both_none_agrees_on_nothing(language: Any) -> None:
    """Neither names an object: they agree, and there is no object to fetch."""
    a = agree(None, "Hello there.", language)
    assert a.agreed and a.object is None and a == Agreement((), ())


def test_different_objects_disagree_whisper_first(language: Any) -> None:
    """ "cough syrup" against "cup of coffee": not acted on; Whisper's object is named first."""
    a = agree("cup of coffee", "Can I have some cough syrup?", language)
    assert not a.agreed and a.object is None
    assert a.candidates == ("cough syrup", "cup of coffee")


def test_one_hears_an_object_the_other_none(language: Any) -> None:
    """An object heard by one recogniser only is no agreement (either way round)."""
    assert agree("pen", "Thank you.", language).candidates == ("pen",)
    assert agree(None, "bring me the hand saw", language).candidates == ("hand saw",)


def test_ambiguous_words_are_no_agreement(language: Any) -> None:
    """Whisper's "a knife" fits several knives: even pocketsphinx's one knife is not agreed on."""
    a = agree("kitchen knife", "Could you get me a knife?", language)
    assert not a.agreed
    assert a.candidates[0] in ("kitchen knife", "bread knife", "pocket knife")
    assert set(a.candidates) == {"kitchen knife", "bread knife", "pocket knife"}


def test_pocketsphinx_head_noun_resolves_like_the_dialogue(language: Any) -> None:
    """pocketsphinx's shared head noun "cutter" stands for both cutters: Whisper's one is not agreed."""
    a = agree("cutter", "pass me the box cutter", language)
    assert a.pocketsphinx == ("pizza cutter", "box cutter") and not a.agreed


def test_answers_name_no_object(language: Any) -> None:
    """Yes/no answers name nothing (their agreement is the gate's yes/no check, not this)."""
    assert named_objects("Yes, please.", language) == ()
    assert named_objects("", language) == ()


def test_a_catalogue_is_accepted(profiles: Any) -> None:
    """A bare catalogue works too (a Language is built from it)."""
    assert agree("wrench", "I need a wrench", profiles.catalogue).object == "wrench"
