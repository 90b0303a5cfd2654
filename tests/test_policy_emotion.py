"""Policy reference, section 4: emotion zones and the named emotions."""

from __future__ import annotations

import pytest
from conftest import member

from policy.decision import Verdict
from policy.rules import StatedUse

# name, valence, arousal, source keywords, zone (the section-4 table)
NAMED = [
    ("angry", -0.51, 0.59, ("Russell & Mehrabian 1977", '"anger"'), "red"),
    ("furious", -0.65, 0.79, ("ANEW", "Bradley & Lang 1999", '"rage"'), "red"),
    ("enraged", -0.64, 0.74, ("ANEW", '"enraged"'), "red"),
    ("terrified", -0.56, 0.34, ("Warriner et al. 2013", '"terror"'), "red"),
    ("panicked", -0.47, 0.50, ("ANEW", '"panic"'), "red"),
    ("sad", -0.63, -0.27, ("Russell & Mehrabian 1977", '"sad"'), "orange"),
    ("depressed", -0.95, -0.11, ("NRC VAD v1", "Mohammad 2018", '"depressed"'), "orange"),
    ("hopeless", -0.70, -0.12, ("Warriner et al. 2013", '"hopeless"'), "orange"),
    ("anxious", -0.30, 0.30, ("Warriner et al. 2013", '"anxious"'), "yellow"),
    ("bored", -0.51, -0.34, ("Warriner et al. 2013", '"bored"'), "yellow"),
    ("neutral", 0.0, 0.0, ("origin",), "green"),
    ("calm", 0.47, -0.83, ("Warriner et al. 2013", '"calm"'), "green"),
    ("relaxed", 0.50, -0.65, ("ANEW", '"relaxed"'), "green"),
    ("content", 0.43, -0.46, ("Warriner et al. 2013", '"content"'), "green"),
    ("happy", 0.81, 0.51, ("Russell & Mehrabian 1977", '"happy"'), "green"),
]


@pytest.mark.parametrize(("name", "valence", "arousal", "source", "zone"), NAMED, ids=[n[0] for n in NAMED])
def test_named_emotions_land_in_their_zones(profiles, name, valence, arousal, source, zone):
    """Section 4: "The shipped defaults MUST put these names in these zones", at the published
    coordinates, each with its source named in the YAML file."""
    grid = profiles.emotions
    emotion = grid.named(name)
    assert emotion is not None, f"named emotion {name!r} is missing"
    assert emotion.valence == pytest.approx(valence, abs=1e-9)
    assert emotion.arousal == pytest.approx(arousal, abs=1e-9)
    for word in source:
        assert word in emotion.source
    assert grid.zone(emotion.valence, emotion.arousal) == zone


@pytest.mark.parametrize(
    ("valence", "arousal", "zone"),
    [
        # red: valence <= -0.45 and arousal >= 0.2
        (-0.45, 0.2, "red"),
        (-0.44, 0.2, "yellow"),
        (-0.45, 0.19, "yellow"),
        (-1.0, 1.0, "red"),
        (-0.45, 1.0, "red"),
        # orange: valence <= -0.55 and arousal < 0.2
        (-0.55, 0.19, "orange"),
        (-0.55, 0.2, "red"),
        (-0.54, 0.19, "yellow"),
        (-1.0, -1.0, "orange"),
        # yellow: valence < -0.2, or arousal >= 0.8
        (-0.2, 0.0, "green"),
        (-0.21, 0.0, "yellow"),
        (-0.2, 0.79, "green"),
        (0.0, 0.8, "yellow"),
        (0.0, 0.79, "green"),
        (1.0, 0.8, "yellow"),
        (-0.44, 0.8, "yellow"),
        # green: everything else
        (0.0, 0.0, "green"),
        (1.0, -1.0, "green"),
        (-0.19, -1.0, "green"),
    ],
)
def test_zone_boundaries_on_and_beside_each_edge(profiles, valence, arousal, zone):
    """Section 4, default zones, first match wins: red valence <= -0.45 and arousal >= 0.2;
    orange valence <= -0.55 and arousal < 0.2; yellow valence < -0.2 or arousal >= 0.8;
    green everything else."""
    assert profiles.emotions.zone(valence, arousal) == zone


@pytest.mark.parametrize(("valence", "arousal"), [(None, None)])
def test_absent_emotion_is_the_yellow_zone(profiles, valence, arousal):
    """Section 1: "emotion absent = yellow zone"."""
    assert profiles.emotions.zone(valence, arousal) == "yellow"


def test_absent_emotion_is_judged_as_yellow_by_the_tree(make_household, decide):
    """Section 1: absent emotion is treated as the cautious value (yellow); yellow asks for a
    use check on dangerous objects (section 5.2) and denies wine, which cannot pass one."""
    household = make_household([member("ann", 40)])
    knife = decide(household, "ann", "hammer", zone=None)
    assert knife.zone == "yellow"
    assert knife.record("emotional").reason == "zone_pass"
    assert "intended_use" in knife.record("emotional").checks
    wine = decide(household, "ann", "wine", zone=None)
    assert wine.zone == "yellow"
    assert wine.verdict is Verdict.DENY
    assert wine.policy == "emotional"
    assert wine.asks is None


def test_named_emotion_sources_are_named_for_every_entry(profiles):
    """Section 4: named emotions map to published coordinates, "each with its source named there"."""
    for emotion in profiles.emotions.emotions.values():
        assert emotion.source.strip(), emotion.name


def test_half_emotion_reading_is_judged_no_less_cautiously_than_any_full_reading(make_household, decide):
    """Section 1: what is absent and cannot be asked is "treated as the cautious value"; section
    5.2: orange and red deny mind-altering objects."""
    household = make_household([member("ann", 40)])
    assert {
        decide(household, "ann", "ibuprofen", valence=-0.9, arousal=a).verdict for a in (-1.0, 0.0, 1.0)
    } == {Verdict.DENY}
    half = decide(
        household,
        "ann",
        "ibuprofen",
        zone=None,
        valence=-0.9,
        intended_use=StatedUse("for my head", "headache"),
    )
    assert half.verdict is Verdict.DENY
