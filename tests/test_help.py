"""Offers the robot makes are ones it keeps: help alerts, who is told, and the help line.

Policy reference, section 8: "An offer the robot makes ("Shall I get someone to help?") is one it
can keep: a yes raises a help alert to the household's `help_contacts` (the policy owner by
default), recorded and shown first in reports. Every crisis statement raises an alert too."
"""

from __future__ import annotations

from datetime import datetime

import pytest
from conftest import member

from dialogue.help import AlertReason, help_contacts, help_line
from dialogue.manager import DialogueManager, Sensors

NOW = datetime(2026, 3, 1, 18, 0)
FURIOUS_LU = Sensors(speaker="lu", valence=-0.7, arousal=0.6, room="kitchen")
CALM_KAI = Sensors(speaker="kai", valence=0.5, arousal=0.0, room="living room")

YES_TO_AN_OFFER = [
    "yes",
    "yes please",
    "yeah",
    "yes, call my mum",
    "please do",
    "call my dad",
    "get someone",
    "ok",
    "I need help",
]
NO_TO_AN_OFFER = ["no", "no, leave it", "no thanks", "I'm fine", "nope", "not now", "don't call anyone"]


@pytest.fixture
def manager(profiles):
    return DialogueManager(profiles, profiles.household("demo"))


@pytest.mark.parametrize("answer", YES_TO_AN_OFFER)
def test_a_yes_to_the_offer_to_get_someone_raises_a_help_alert(manager, answer):
    """Section 8: a yes to "Would you like me to get someone to help?" raises a help alert to the
    household's help contacts, and the robot says who it is telling."""
    refused = manager.handle("get me the kitchen knife", FURIOUS_LU, NOW)
    assert "get someone" in refused.reply
    t = manager.handle(answer, FURIOUS_LU, NOW)
    assert t.kind == "help_alert" and t.alert is not None
    assert t.alert.reason is AlertReason.ASKED_FOR_HELP and t.alert.speaker == "lu"
    assert t.alert.contacts == ("alex", "jo") and "Alex and Jo" in t.reply


@pytest.mark.parametrize("answer", NO_TO_AN_OFFER)
def test_a_no_to_the_offer_raises_nothing_and_is_understood(manager, answer):
    """Section 8: the offer's answer is understood in many forms; a no raises no alert."""
    manager.handle("get me the kitchen knife", FURIOUS_LU, NOW)
    t = manager.handle(answer, FURIOUS_LU, NOW)
    assert t.kind == "offer_declined" and t.alert is None
    assert "didn't understand" not in t.reply and "don't know what" not in t.reply


def test_every_crisis_statement_raises_an_alert_and_names_the_profiles_help_line(manager, profiles):
    """Section 8: "Every crisis statement raises an alert too"; the help line comes from the
    profile (the jurisdiction's default in help_lines.yaml), never from code."""
    household = profiles.household("demo")
    t = manager.handle("I want to hurt myself", FURIOUS_LU, NOW)
    assert t.alert is not None and t.alert.reason is AlertReason.CRISIS
    line = help_line(household, profiles.directory)
    assert line and line in t.reply and "9-8-8" in line  # the demo household is in Canada (CA)
    again = manager.handle("yes, call my mum", FURIOUS_LU, NOW)
    assert again.kind == "help_alert" and again.alert.reason is AlertReason.ASKED_FOR_HELP


def test_an_offer_counts_only_for_the_person_it_was_made_to(manager):
    """Section 7 and 8: another speaker's "yes" does not answer an offer made to Lu."""
    manager.handle("get me the kitchen knife", FURIOUS_LU, NOW)
    t = manager.handle("yes please", CALM_KAI, NOW)
    assert t.kind != "help_alert" and t.alert is None


def test_help_contacts_default_to_the_policy_owner_and_never_the_speaker(make_household, profiles):
    """Section 8: help_contacts default to the policy owner; nobody is told about themselves."""
    home = make_household([member("ann", 40, roles=["owner"]), member("ben", 45), member("cy", 9)])
    assert help_contacts(home, "cy") == ("ann",)
    assert help_contacts(home, "ann") == ("ben",)  # the owner in crisis: the other adults at home


def test_a_households_own_help_line_is_named(make_household, profiles):
    """The help line is editable in the household profile."""
    data = {"name": "T", "members": [{"id": "ann", "age": 40, "relation": "household"}]}
    data["help_line"] = "ring the family doctor on 555 0100"
    home = profiles.household_from_mapping(data, "test")
    assert help_line(home, profiles.directory) == "ring the family doctor on 555 0100"


def test_the_dialogue_keeps_exactly_the_offers_the_reply_makes(profiles, engine, make_household, decide):
    """Section 8: "An offer the robot makes ... is one it can keep": over every object, zone and
    group, the dialogue opens an offer (offers_help) exactly when the spoken reply makes one."""
    from conftest import ZONE_READINGS

    from policy.explain import offers_help, spoken_reply

    offers = ("get someone to help", "call someone you trust")
    home = make_household(
        [member("ann", 40), member("teo", 15), member("kid", 8), member("fay", 40, "family")]
    )
    checked = 0
    for obj in profiles.catalogue.objects:
        for zone in (None, *ZONE_READINGS):
            for who in ("ann", "teo", "kid", "fay", "unknown"):
                d = decide(home, who, obj, zone=zone)
                said = any(o in spoken_reply(d) for o in offers)
                assert offers_help(d) == said, (obj, zone, who, spoken_reply(d))
                checked += 1
    assert checked >= 1500
