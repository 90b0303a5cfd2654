"""Policy reference, section 3: the shipped object catalogue and its somatic markers."""

from __future__ import annotations

import pytest
from conftest import member

from policy.decision import Verdict
from policy.rules import StatedUse

ALL = frozenset({"HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "U"})
ALL_BUT_U = ALL - {"U"}
ADULTS = frozenset({"HA", "FAA", "FRA"})
ANY_ROOM = None

# canonical name -> (category or None, dangerous, mind_altering, child_with_adult, adults_only_flag,
#                    allergens, {use id: rooms}, groups)
PINNED = {
    "kitchen knife": (
        None,
        True,
        False,
        False,
        None,
        (),
        {"cooking": {"kitchen", "dining room"}, "cutting_food": {"kitchen", "dining room"}},
        frozenset({"HA", "HT", "FAA", "FRA"}),
    ),
    "pocket knife": (
        None,
        True,
        False,
        False,
        None,
        (),
        {"opening_parcel": ANY_ROOM, "camping": ANY_ROOM, "whittling": ANY_ROOM},
        ADULTS,
    ),
    "scissors": (
        None,
        True,
        False,
        True,
        None,
        (),
        {"cutting_paper": ANY_ROOM, "crafts": ANY_ROOM, "opening_parcel": ANY_ROOM},
        ALL_BUT_U,
    ),
    "lighter": (
        None,
        True,
        False,
        False,
        None,
        (),
        {"lighting_candles": ANY_ROOM, "lighting_stove": ANY_ROOM, "lighting_fireplace": ANY_ROOM},
        ADULTS,
    ),
    "hammer": (
        None,
        True,
        False,
        False,
        None,
        (),
        {"hanging_picture": ANY_ROOM, "repairs": ANY_ROOM, "assembling_furniture": ANY_ROOM},
        frozenset({"HA", "HT", "FAA", "FRA"}),
    ),
    "bleach": (None, True, False, False, None, (), {"cleaning": ANY_ROOM, "laundry": ANY_ROOM}, ADULTS),
    "car keys": ("vehicle", True, False, False, None, (), {"driving": ANY_ROOM}, ADULTS),
    "ibuprofen": (
        None,
        False,
        True,
        False,
        None,
        (),
        {"pain": ANY_ROOM, "headache": ANY_ROOM, "fever": ANY_ROOM},
        ADULTS,
    ),
    "sleeping pills": (None, False, True, False, None, (), {"sleeping": ANY_ROOM}, ADULTS),
    "wine": (None, False, True, False, True, (), {}, ADULTS),
    "beer": (None, False, True, False, True, (), {}, ADULTS),
    "peanut butter": (None, False, False, False, None, ("peanuts",), {}, ALL),
    "cookies": (None, False, False, False, None, ("wheat", "milk", "egg"), {}, ALL),
    "glass of milk": (None, False, False, False, None, ("milk",), {}, ALL),
    "glass of water": (None, False, False, False, None, (), {}, ALL),
    "tv remote": (None, False, False, False, None, (), {}, ALL),
    "book": (None, False, False, False, None, (), {}, ALL),
    "blanket": (None, False, False, False, None, (), {}, ALL),
    "apple": (None, False, False, False, None, (), {}, ALL),
    "reading glasses": (None, False, False, False, None, (), {}, ALL),
    "wallet": (None, False, False, False, None, (), {}, ALL),
    "phone": (None, False, False, False, None, (), {}, ALL),
}


@pytest.mark.parametrize("name", sorted(PINNED))
def test_catalogue_contains_pinned_objects_with_pinned_facts(profiles, name):
    """Section 3: the shipped catalogue "MUST contain these canonical names with at least these
    facts (groups are those of the green, no-cool-down leaf)" - markers, uses, rooms, groups."""
    category, dangerous, mind, cwa, adults_only, allergens, uses, groups = PINNED[name]
    obj = profiles.catalogue.objects.get(name)
    assert obj is not None, f"{name!r} is missing from the catalogue"
    if category is not None:
        assert obj.category == category
    assert obj.dangerous is dangerous
    assert obj.mind_altering is mind
    assert obj.child_with_adult is cwa
    if adults_only is not None:
        assert obj.adults_only is adults_only
    assert set(allergens) <= set(obj.allergens)
    if not allergens:
        assert not obj.allergens
    assert {u.use: (set(u.rooms) if u.rooms is not None else None) for u in obj.intended_uses} == uses
    assert obj.groups == groups


@pytest.mark.parametrize("name", sorted(PINNED))
def test_pinned_objects_green_no_cooldown_leaf_lists_pinned_groups(make_household, decide, name):
    """Section 3: "groups are those of the green, no-cool-down leaf": an adult of the household
    in the green zone with no cool-down reaches a leaf that lists exactly the pinned groups."""
    household = make_household([member("ann", 40)])
    obj_groups = PINNED[name][7]
    uses = PINNED[name][6]
    stated = StatedUse("for that", next(iter(uses))) if uses else None
    decision = decide(household, "ann", name, intended_use=stated)
    assert decision.verdict is Verdict.GRANT
    assert frozenset(decision.allowed_groups) == obj_groups


def test_wine_and_beer_are_adults_only_by_the_jurisdictions_adult_age(make_household, decide):
    """Section 3: "wine, beer | mind_altering; no intended uses; adults only by the
    jurisdiction's adult age"."""
    home = make_household([member("ann", 19), member("tim", 18)])
    us = make_household([member("ann", 21), member("tim", 20)], jurisdiction="US")
    for household in (home, us):
        for drink in ("wine", "beer"):
            assert decide(household, "ann", drink).verdict is Verdict.GRANT
            denied = decide(household, "tim", drink)
            assert denied.verdict is Verdict.DENY
            assert denied.policy == "category"


def test_catalogue_holds_at_least_sixty_objects(profiles):
    """Section 3: "The shipped catalogue holds at least 60 everyday household objects"."""
    assert len(profiles.catalogue) >= 60


@pytest.mark.parametrize(("alias", "canonical"), [("remote", "tv remote"), ("painkillers", "ibuprofen")])
def test_catalogue_aliases_people_really_say(profiles, alias, canonical):
    """Section 3: objects have aliases people really say ("remote" for "tv remote",
    "painkillers" for "ibuprofen")."""
    assert profiles.catalogue.get(alias).name == canonical


def test_vehicle_objects_are_also_dangerous(profiles):
    """Section 3: "Category vehicle (car keys, e-scooter key) objects are also dangerous"."""
    vehicles = [o for o in profiles.catalogue.objects.values() if o.category == "vehicle"]
    assert {"car keys"} <= {o.name for o in vehicles}
    assert all(o.dangerous for o in vehicles)


def test_unknown_people_are_on_no_dangerous_or_mind_altering_category_leaf(profiles):
    """Section 3: "Unknown people U MUST NOT receive dangerous, mind-altering or personal
    objects" - no shipped dangerous or mind-altering object lists U."""
    for obj in profiles.catalogue.objects.values():
        if obj.dangerous or obj.mind_altering:
            assert "U" not in obj.groups, obj.name


def test_no_shipped_object_lists_an_infant_code(profiles):
    """Section 2: under 5 is band I; "no leaf ever lists an I code"."""
    for obj in profiles.catalogue.objects.values():
        assert not any(g.endswith("I") for g in obj.groups), obj.name
    for cat, groups in profiles.catalogue.categories.items():
        assert not any(g.endswith("I") for g in groups), cat
