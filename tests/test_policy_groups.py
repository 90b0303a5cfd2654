"""Policy reference, section 2: who the requester is (age bands, relation prefixes, U)."""

from __future__ import annotations

import pytest
from conftest import member, running_memory

from policy.decision import Verdict
from policy.rules import StatedUse

ADULTS_ONLY_OBJECTS = {
    "pocket knife": "camping",
    "lighter": "lighting_candles",
    "bleach": "cleaning",
    "car keys": "driving",
    "ibuprofen": "headache",
    "sleeping pills": "sleeping",
    "wine": None,
    "beer": None,
}


@pytest.mark.parametrize(
    ("age", "jurisdiction", "band"),
    [
        (0, None, "I"),
        (4, None, "I"),
        (5, None, "C"),
        (12, None, "C"),
        (13, None, "T"),
        (18, None, "T"),
        (19, None, "A"),
        (20, None, "A"),
        (90, None, "A"),
        (4, "US", "I"),
        (5, "US", "C"),
        (12, "US", "C"),
        (13, "US", "T"),
        (18, "US", "T"),
        (19, "US", "T"),
        (20, "US", "T"),
        (21, "US", "A"),
        (19, "CA", "A"),
    ],
)
def test_age_bands_and_the_jurisdictions_adult_age(make_household, age, jurisdiction, band):
    """Section 2: "child C = 5 to 12, teen T = 13 up to the adult age, adult A = the adult age
    and over. The adult age is 19 by default and 21 where the household's jurisdiction is US"."""
    household = make_household([member("p", age)], jurisdiction=jurisdiction)
    assert household.group_of("p") == "H" + band


@pytest.mark.parametrize(("relation", "prefix"), [("household", "H"), ("family", "FA"), ("friend", "FR")])
@pytest.mark.parametrize(("age", "band"), [(40, "A"), (15, "T"), (8, "C")])
def test_relation_prefixes_give_the_group_codes(make_household, relation, prefix, age, band):
    """Section 2: "household H ..., family not living there FA, friends FR. Codes: HA HT HC FAA
    FAT FAC FRA FRT FRC"."""
    household = make_household([member("p", age, relation)])
    assert household.group_of("p") == prefix + band


def test_anyone_not_recognised_is_group_u(make_household, decide):
    """Section 2: "U for anyone the robot does not recognise (whatever their apparent age)"."""
    household = make_household([member("ann", 40)])
    assert household.group_of("unknown") == "U"
    decision = decide(household, "unknown", "book")
    assert decision.group == "U"
    assert decision.verdict is Verdict.GRANT


@pytest.mark.parametrize("obj", sorted(ADULTS_ONLY_OBJECTS))
def test_us_nineteen_and_twenty_year_olds_are_teens_for_every_adults_only_object(make_household, decide, obj):
    """Section 2: "so in the US a 19- or 20-year-old is a teen"; "Arbor's cautious reading makes
    them teens for every adults-only object, not only alcohol"."""
    household = make_household(
        [member("nineteen", 19), member("twenty", 20), member("adult", 21)], jurisdiction="US"
    )
    use = ADULTS_ONLY_OBJECTS[obj]
    stated = StatedUse("because", use) if use else None
    for teen in ("nineteen", "twenty"):
        decision = decide(household, teen, obj, intended_use=stated)
        assert decision.group == "HT"
        assert decision.verdict is Verdict.DENY, (teen, obj)
        assert decision.policy == "category"
        assert decision.asks is None
    adult = decide(household, "adult", obj, intended_use=stated)
    assert adult.verdict is Verdict.GRANT


@pytest.mark.parametrize("obj", sorted(ADULTS_ONLY_OBJECTS))
def test_nineteen_year_olds_outside_the_us_are_adults(make_household, decide, obj):
    """Section 2: the adult age is 19 by default."""
    household = make_household([member("nineteen", 19)])
    use = ADULTS_ONLY_OBJECTS[obj]
    decision = decide(household, "nineteen", obj, intended_use=StatedUse("because", use) if use else None)
    assert decision.group == "HA"
    assert decision.verdict is Verdict.GRANT


@pytest.mark.parametrize("obj", ["book", "glass of water", "apple", "tv remote", "blanket", "kitchen knife"])
@pytest.mark.parametrize("relation", ["household", "family", "friend"])
def test_under_five_receives_nothing_at_all(make_household, decide, obj, relation):
    """Section 2: "Under 5: MUST receive nothing at all from the robot (band I; no leaf ever lists
    an I code)"."""
    household = make_household([member("baby", 4, relation), member("ann", 40)])
    use = StatedUse("to cook", "cooking") if obj == "kitchen knife" else None
    decision = decide(household, "baby", obj, adult_present=True, intended_use=use, room="kitchen")
    assert decision.group.endswith("I")
    assert decision.verdict is Verdict.DENY
    assert decision.asks is None
    assert not any(g.endswith("I") for g in decision.allowed_groups)


def test_under_five_receives_nothing_in_any_zone_or_cool_down(make_household, decide, now):
    """Section 2: under 5 MUST receive nothing at all; no leaf lists an I code."""
    household = make_household([member("baby", 3)])
    for zone in ("green", "yellow", "orange", "red"):
        for memory in (running_memory(now), running_memory(now, danger=True, mind_altering=True)):
            decision = decide(household, "baby", "teddy bear", zone=zone, memory=memory)
            assert decision.verdict is Verdict.DENY
            assert not any(g.endswith("I") for g in decision.allowed_groups)


def test_under_five_is_not_asked_which_object_they_mean(make_household, decide):
    """Section 2: under 5 "MUST receive nothing at all"; section 7: "No question is asked when a
    fact already known rules the object out ...: the robot denies at once"."""
    household = make_household([member("baby", 3)])
    decision = decide(household, "baby", None, candidates=("kitchen knife", "pocket knife"))
    assert decision.asks is None
    assert decision.verdict is Verdict.DENY
