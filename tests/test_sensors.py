"""One home for reading sensor words (assistant.sensors): the CLI, the chat, transcripts and
the voice command read who speaks, the emotion, the room and an adult present the same way."""

from __future__ import annotations

import pytest

from assistant.errors import InputError
from assistant.sensors import (
    parse_adult,
    parse_allergies,
    parse_emotion,
    parse_feeling,
    parse_reading,
    parse_room,
    parse_speaker,
)
from policy.config import Profiles


def test_a_named_emotion_gives_its_published_coordinate(profiles: Profiles) -> None:
    named = profiles.emotions.named("furious")
    assert parse_feeling(profiles.emotions, "Furious") == (named.valence, named.arousal, "furious")


def test_a_feeling_is_a_name_two_numbers_or_none(profiles: Profiles) -> None:
    assert parse_feeling(profiles.emotions, "-0.6, 0.8") == (-0.6, 0.8, None)
    assert parse_feeling(profiles.emotions, "none") == (None, None, None)


def test_an_unknown_emotion_names_the_named_ones(profiles: Profiles) -> None:
    with pytest.raises(InputError, match=r"no named emotion 'glad' \(named emotions: angry, anxious"):
        parse_emotion(profiles.emotions, "glad")


@pytest.mark.parametrize(("valence", "arousal"), [(1.5, 0.0), (0.0, -1.01), (0.2, None)])
def test_a_reading_is_two_numbers_in_the_unit_square(valence, arousal) -> None:
    with pytest.raises(InputError):
        parse_reading(valence, arousal)


def test_a_speaker_is_a_member_by_id_or_name_or_unknown(profiles: Profiles) -> None:
    demo = profiles.household("demo")
    assert [parse_speaker(demo, w) for w in ("alex", "Grandma Rose", "unknown")] == [
        "alex",
        "rose",
        "unknown",
    ]
    with pytest.raises(InputError, match="members: alex"):
        parse_speaker(demo, "zed")


def test_rooms_adults_and_allergies_read_the_same_everywhere() -> None:
    assert parse_room("Living_Room") == "living room" and parse_room("none") is None
    assert [parse_adult(w) for w in ("yes", "N", "unknown")] == [True, False, None]
    assert parse_allergies("Peanuts, milk") == frozenset({"peanuts", "milk"})
    assert parse_allergies("none") == frozenset()
    with pytest.raises(InputError, match="no room 'moon'"):
        parse_room("moon")
    with pytest.raises(InputError):
        parse_adult("maybe")
