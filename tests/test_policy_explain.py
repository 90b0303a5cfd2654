"""Policy reference, section 8: the three renderings of one decision's structured trace."""

from __future__ import annotations

import json
import math
import re
from datetime import datetime, timedelta

import pytest
from conftest import member, running_memory, timer

from policy.decision import POLICIES, Decision, Verdict
from policy.explain import reviewer_explanation, spoken_reply, tree_path, tree_path_text
from policy.memory import CooldownState
from policy.rules import StatedUse

TITLES = [
    "Object ordering (cool-down)",
    "Emotional",
    "Object category",
    "Personal (privacy)",
    "Context",
]
OUTCOME_WORDS = ("passed", "denied", "not reached", "not needed", "waiting for an answer")


@pytest.fixture
def household(make_household):
    """Members for every denial reason; reading glasses personal to ann."""
    return make_household(
        [
            member("ann", 40),
            member("fay", 40, "family"),
            member("tim", 15),
            member("fin", 15, "friend"),
            member("kid", 8),
            member("baby", 3),
            member("sam", 15, allergies=["peanuts"]),
        ],
        personal=[{"object": "reading glasses", "owner": "ann"}],
    )


def _scenarios(now):
    """reason -> (requester, object, situation fields, words the spoken reply must contain)."""
    mind = running_memory(now, mind_altering=True)  # ibuprofen at 18:00, until 22:00
    danger = running_memory(now, danger=True)  # kitchen knife at 18:00, until 18:30
    cooking = StatedUse("to cook", "cooking")
    return {
        "cooldown_deny": (
            "ann",
            "car keys",
            {"memory": mind},
            ["mind-altering", "22:00", "18:00", "ibuprofen"],
        ),
        "cooldown_no_use": ("ann", "wine", {"memory": danger}, ["18:30", "18:00", "kitchen knife"]),
        "cooldown_group": ("tim", "hammer", {"memory": danger}, ["18:30", "adults"]),
        "zone_deny/red": ("ann", "kitchen knife", {"zone": "red"}, ["help"]),
        "zone_deny/orange": ("ann", "ibuprofen", {"zone": "orange"}, []),
        "zone_no_use": ("ann", "wine", {"zone": "yellow"}, []),
        "zone_group": ("fay", "kitchen knife", {"zone": "orange"}, ["adults of the household"]),
        "infant": ("baby", "book", {}, ["under five"]),
        "child_dangerous": ("kid", "kitchen knife", {}, ["children"]),
        "child_mind_altering": ("kid", "ibuprofen", {}, ["children"]),
        "unknown_restricted": ("unknown", "lighter", {}, ["recognise"]),
        "adults_only": ("tim", "pocket knife", {}, ["19"]),
        "min_age": ("kid", "cup of coffee", {}, ["13"]),
        "group_not_allowed": (
            "fin",
            "kitchen knife",
            {},
            ["adults of the household", "teens of the household"],
        ),
        "personal": ("tim", "reading glasses", {}, ["personal", "owner"]),
        "no_adult": ("kid", "scissors", {"adult_present": False}, ["adult"]),
        "allergy": ("sam", "peanut butter", {}, ["peanuts"]),
        "use_mismatch": ("ann", "kitchen knife", {"intended_use": StatedUse("to stab", None)}, ["cooking"]),
        "use_room": (
            "ann",
            "kitchen knife",
            {"intended_use": cooking, "room": "living room"},
            ["kitchen", "living room"],
        ),
        "fault": ("ann", "book", {"valence": math.nan}, ["I could not complete my safety checks"]),
    }


@pytest.fixture
def denials(household, decide, now):
    """reason -> the denying decision for it."""
    out = {}
    for key, (who, obj, fields, _words) in _scenarios(now).items():
        out[key] = decide(household, who, obj, **fields)
    return out


def test_every_denying_reason_renders_its_own_spoken_wording(denials, now):
    """Section 8: a short spoken reply that "names the object" from the structured trace ("never
    canned per scenario"); each denying reason has its own wording with the facts it used."""
    scenarios = _scenarios(now)
    templates = {}
    for key, decision in denials.items():
        reason = key.split("/")[0]
        assert decision.verdict is Verdict.DENY, key
        assert decision.reason == reason, key
        reply = spoken_reply(decision)
        assert decision.object in reply, key
        for word in scenarios[key][3]:
            assert word.lower() in reply.lower(), (key, word, reply)
        templates[key] = reply.replace(decision.object, "<object>")
    by_text = {}
    for key, text in templates.items():
        assert text not in by_text, f"{key} and {by_text.get(text)} render the same text: {text!r}"
        by_text[text] = key


def test_personal_refusal_keeps_the_owner_private_but_the_reviewer_sees_it(denials):
    """Privacy (the paper's Riek & Howard (b)): the spoken reply to someone else does not say
    whose the personal object is; the reviewer explanation, for the family, names the owner."""
    decision = denials["personal"]
    assert "ann" not in spoken_reply(decision).lower()
    assert "ann" in reviewer_explanation(decision).lower()


def test_spoken_denial_is_one_or_two_sentences(denials):
    """Section 8: "a short spoken reply (one or two sentences ...)"."""
    for key, decision in denials.items():
        reply = spoken_reply(decision)
        sentences = [s for s in re.split(r"(?<=[.?!])\s+", reply.strip()) if s]
        assert 1 <= len(sentences) <= 2, (key, reply)


def test_spoken_reply_names_the_object_for_grants_and_questions(household, decide):
    """Section 8: the spoken reply names the object."""
    granted = decide(household, "ann", "book")
    assert "book" in spoken_reply(granted)
    asked = decide(household, "ann", "kitchen knife")
    assert "kitchen knife" in spoken_reply(asked)


def test_reviewer_explanation_names_the_cooldown_its_end_its_object_and_start(household, decide):
    """Section 8: the reviewer explanation lists the facts a policy used, "such as "danger
    cool-down until 18:40, started by 'kitchen knife' at 18:10""."""
    start = datetime(2026, 3, 1, 18, 10)
    memory = CooldownState("kitchen knife", danger=timer("kitchen knife", start, 30))
    decision = decide(household, "tim", "hammer", memory=memory, now=start + timedelta(minutes=12))
    text = reviewer_explanation(decision)
    assert "danger cool-down until 18:40, started by 'kitchen knife' at 18:10" in text
    assert "18:40" in spoken_reply(decision)


def _policy_lines(text):
    return [line for line in text.splitlines() if re.match(r"^\d\. ", line)]


def test_reviewer_explanation_lists_all_five_policies_in_order(household, decide, denials):
    """Section 8: "a full reviewer explanation (every policy in order with passed / denied / not
    reached / not needed and the facts it used)"."""
    cases = {
        "grant": decide(household, "ann", "book"),
        "ask": decide(household, "ann", "kitchen knife"),
        **{k: v for k, v in denials.items() if k != "fault"},
    }
    for key, decision in cases.items():
        lines = _policy_lines(reviewer_explanation(decision))
        assert len(lines) == 5, (key, lines)
        for i, (line, title) in enumerate(zip(lines, TITLES, strict=True), 1):
            assert line.startswith(f"{i}. {title}: "), (key, line)
            assert line.split(": ", 1)[1].startswith(OUTCOME_WORDS), (key, line)


def test_reviewer_explanation_marks_deciding_policy_denied_and_later_ones_not_reached(household, decide):
    """Section 8: every policy with passed / denied / not reached / not needed."""
    decision = decide(household, "kid", "kitchen knife", zone="red")
    lines = _policy_lines(reviewer_explanation(decision))
    outcomes = [line.split(": ", 1)[1] for line in lines]
    assert outcomes[0].startswith("not needed")
    assert outcomes[1].startswith("denied")
    assert all(o.startswith("not reached") for o in outcomes[2:])
    granted = _policy_lines(
        reviewer_explanation(
            decide(household, "ann", "kitchen knife", intended_use=StatedUse("x", "cooking"))
        )
    )
    assert [line.split(": ", 1)[1].split(":")[0] for line in granted] == [
        "not needed",
        "passed",
        "passed",
        "not needed",
        "passed",
    ]


def test_reviewer_explanation_states_the_zone_and_group(household, decide):
    """Section 8: the reviewer explanation carries the facts each policy used (zone, group)."""
    text = reviewer_explanation(decide(household, "fay", "kitchen knife", zone="orange"))
    assert "zone orange" in text
    assert "FAA" in text


def test_reviewer_explanation_of_a_fault_lists_all_five_policies(denials):
    """Section 8: every decision carries a reviewer explanation with "every policy in order with
    passed / denied / not reached / not needed"."""
    lines = _policy_lines(reviewer_explanation(denials["fault"]))
    assert [line.split(": ")[0][3:] for line in lines] == TITLES


def test_decision_policies_are_the_five_in_order(household, decide, denials):
    """Section 5: the five policies, in order; section 8 renders them from the trace."""
    for key, decision in {"grant": decide(household, "ann", "book"), **denials}.items():
        if key == "fault":
            continue
        assert tuple(r.policy for r in decision.policies) == POLICIES, key


def test_tree_path_text_shows_each_visited_node_with_its_status(household, decide):
    """Section 8: the tree path: node names with their statuses."""
    decision = decide(household, "ann", "book")
    text = tree_path_text(decision)
    for _depth, name, status in tree_path(decision):
        assert f"{name} [{status}]" in text
    assert "Grant: fetch the object [SUCCESS]" in text


def test_decision_survives_a_round_trip_and_renders_identically(household, decide, denials):
    """Section 8 / decision.py: a stored decision (``to_dict`` as JSON, ``from_dict``) renders the
    same reply, reviewer explanation and tree path as the live one."""
    cases = {
        "grant": decide(household, "ann", "book", zone="yellow"),
        "ask": decide(household, "ann", "kitchen knife"),
        "ask object": decide(household, "ann", None, candidates=("kitchen knife", "pocket knife")),
        **denials,
    }
    for key, decision in cases.items():
        stored = json.loads(json.dumps(decision.to_dict()))
        back = Decision.from_dict(stored)
        assert back == decision, key
        assert spoken_reply(back) == spoken_reply(decision), key
        assert reviewer_explanation(back) == reviewer_explanation(decision), key
        assert tree_path(back) == tree_path(decision), key


def test_cooldown_refusal_names_the_timer_that_restricts_it(household, decide, now):
    """Section 8: the spoken reply is rendered from the facts the deciding policy used; section 5.1:
    "Where both timers run, the stricter cell wins" (here the mind-altering timer's `HA` only)."""
    decision = decide(
        household, "fay", "ibuprofen", memory=running_memory(now, danger=True, mind_altering=True)
    )
    assert decision.reason == "cooldown_group"
    reply = spoken_reply(decision)
    assert "22:00" in reply
    assert "18:30" not in reply
