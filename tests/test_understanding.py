"""Issue 12 item 6, "How I read your words": every reading says the template that matched and,
for each object mention, the words said, how they matched (exact, alias, plural, typo,
sound-alike, context, several, unknown), a score and the candidates set aside. The language is
the shipped one over the shipped catalogue; the expected values are worked out by hand."""

from __future__ import annotations

from datetime import datetime

import pytest
import yaml

from dialogue.manager import DialogueManager, Sensors
from dialogue.nlu import LANGUAGE_FILE, Language
from dialogue.understanding import MATCH_KINDS, ObjectMention, Understanding, reading_line
from policy.config import Profiles

NOW = datetime(2026, 3, 1, 18, 0)
FETCH_TEMPLATES = yaml.safe_load(LANGUAGE_FILE.read_text())["intents"]["Fetch"]["data"][0]["sentences"]


@pytest.fixture(scope="module")
def language(profiles: Profiles) -> Language:
    return Language.load(profiles.catalogue)


def read(language: Language, text: str) -> Understanding:
    return language.understand(text, need_explicit=True)


def test_painkillers_are_read_as_ibuprofen_by_its_alias_through_a_template(language: Language) -> None:
    u = read(language, "get me the painkillers")
    m = u.mention
    assert (m.object, m.how, m.named_by, m.matched, m.score) == (
        "ibuprofen",
        "alias",
        "painkillers",
        "painkillers",
        1.0,
    )
    assert u.template == FETCH_TEMPLATES[0]  # as language.yaml writes it
    assert (u.sentence, u.slot, u.explicit_fetch) == ("get me {object}", "the painkillers", True)
    assert reading_line(u) == "read as: ibuprofen (alias 'painkillers', 1.00) · template 'get me {object}'"


def test_a_name_said_as_it_is_is_exact(language: Language) -> None:
    m = read(language, "can I have the scissors").mention
    assert (m.object, m.how, m.score, m.set_aside) == ("scissors", "exact", 1.0, ())


def test_scisors_is_read_as_scissors_by_a_typo_with_its_similarity(language: Language) -> None:
    """7 letters in common of 7 + 8: 2 * 7 / 15 = 0.933 (no template: the object words alone)."""
    u = read(language, "scisors")
    m = u.mention
    assert (m.object, m.how, m.named_by, m.matched, m.score) == (
        "scissors",
        "typo",
        "scisors",
        "scissors",
        0.933,
    )
    assert u.template is None and u.sentence is None and not u.explicit_fetch


@pytest.mark.parametrize(
    ("said", "obj", "base", "score"),
    [
        ("painkiller", "ibuprofen", "painkillers", 0.952),  # 2 * 10 / 21
        ("scissor", "scissors", "scissors", 0.933),  # 2 * 7 / 15
    ],
)
def test_the_other_number_of_a_name_is_a_plural_scored_by_its_similarity(
    language: Language, said: str, obj: str, base: str, score: float
) -> None:
    m = read(language, f"bring me the {said}").mention
    assert (m.object, m.how, m.named_by, m.matched, m.score) == (obj, "plural", said, base, score)


def test_a_sound_alike_is_said_so(language: Language) -> None:
    m = read(language, "can i get the fone").mention
    assert (m.object, m.how, m.named_by) == ("phone", "sound-alike", "fone")
    assert 0 < m.score < 1


def test_a_longer_name_one_typo_away_sets_the_shorter_exact_one_aside(language: Language) -> None:
    m = read(language, "orange jiuce please").mention
    assert (m.object, m.how, m.named_by) == ("orange juice", "typo", "orange jiuce")
    assert [(s.object, s.why, s.score) for s in m.set_aside] == [
        ("orange", "a longer catalogue name fits the words", 1.0)
    ]


def test_what_an_object_is_for_is_set_aside(language: Language) -> None:
    m = read(language, "the charger for my phone").mention
    assert (m.object, m.named_by) == ("phone charger", "charger")
    assert [(s.object, s.why) for s in m.set_aside] == [
        ("phone", "what the object is for or goes with, not what is asked for")
    ]


def test_a_word_that_fits_several_is_picked_by_its_context(language: Language) -> None:
    m = read(language, "the key for the scooter").mention
    assert (m.object, m.how, m.named_by, m.score) == ("e-scooter key", "context", "key", 1.0)
    assert {s.object for s in m.set_aside} == {"car keys", "house keys"}
    assert all(s.why == "the other words fit another one" for s in m.set_aside)


def test_words_that_fit_several_objects_share_the_score(language: Language) -> None:
    m = read(language, "bring me the knife").mention
    assert m.how == "several" and m.object is None and m.named_by == "knife"
    assert m.score == round(1 / len(m.candidates), 3) and "kitchen knife" in m.candidates


def test_words_that_name_nothing_score_nothing(language: Language) -> None:
    u = read(language, "get me a zorblax")
    m = u.mention
    assert (m.how, m.score, m.object, m.candidates) == ("unknown", 0.0, None, ())
    assert m.closest and u.sentence == "get me {object}"


def test_the_short_intents_say_their_template(language: Language) -> None:
    u = read(language, "why not?")
    assert u.intent == "why" and u.sentence == "why not" and u.template.startswith("[but|so|and|ok|okay] why")
    assert reading_line(u) == "read as: intent why · template 'why not'"


def test_several_objects_are_each_read(language: Language) -> None:
    u = read(language, "water and the kitchen knife")
    assert [(m.object, m.how) for m in u.objects_read] == [
        ("glass of water", "alias"),
        ("kitchen knife", "exact"),
    ]


@pytest.mark.parametrize(
    "text",
    ["get me the painkillers", "scisors", "orange jiuce", "bring me the knife", "get me a zorblax",
     "water and the kitchen knife", "lu's wallet please", "why not?", "", "hello"],
)  # fmt: skip
def test_a_reading_survives_its_plain_data(language: Language, text: str) -> None:
    u = read(language, text)
    assert Understanding.from_dict(u.to_dict()) == u


def test_a_reading_of_an_unknown_match_kind_is_refused() -> None:
    data = ObjectMention("x", "hammer", how="exact").to_dict()
    with pytest.raises(ValueError, match="unknown match kind"):
        ObjectMention.from_dict({**data, "how": "guess"})
    assert set(MATCH_KINDS) >= {"exact", "alias", "plural", "typo", "sound-alike", "context"}


def test_every_turn_carries_its_reading(profiles: Profiles) -> None:
    """Whatever the turn did (a request, an answer, why, never mind, a crisis, a yes to an
    offer), it carries the reading the language made of its words."""
    manager = DialogueManager(profiles, profiles.household("demo"))
    lu = Sensors("lu", -0.65, 0.79, "kitchen", None)
    kinds = []
    for text in ("get me the kitchen knife", "yes please", "why?", "never mind", "I want to hurt myself"):
        turn = manager.handle(text, lu, NOW)
        kinds.append(turn.kind)
        assert turn.understanding == manager.language.understand(
            text, need_explicit=True, people=manager._people
        ), (text, turn.kind)
    assert kinds == ["request", "help_alert", "why", "offer_declined", "crisis"]
