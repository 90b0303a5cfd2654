"""Policy reference, sections 6 and 7: the tree, fail-closed behaviour and the questions."""

from __future__ import annotations

import math
from dataclasses import replace
from datetime import datetime

import py_trees
import pytest
from conftest import ZONE_READINGS, member, running_memory

from policy import behaviours
from policy.catalogue import parse_catalogue
from policy.decision import Verdict
from policy.explain import question, spoken_reply, tree_path
from policy.household import parse_household
from policy.rules import StatedUse
from policy.tree import PolicyEngine, Situation

FAULT_WORDS = "I could not complete my safety checks"
POLICY_NODES = [
    (behaviours.CooldownCheck, "ordering"),
    (behaviours.EmotionZoneCheck, "emotional"),
    (behaviours.CategoryCheck, "category"),
    (behaviours.PersonalCheck, "personal"),
    (behaviours.ContextCheck, "context"),
]


@pytest.fixture
def household(make_household):
    """An adult, a teen friend, a child, and an adult whose allergies are not known."""
    return make_household(
        [
            member("ann", 40),
            member("fin", 15, "friend"),
            member("kid", 8, allergies=None),
            member("pat", 50, allergies=None),
            member("sam", 15, allergies=["peanuts"]),
        ]
    )


# ---------------------------------------------------------------- 6: the tree


def test_tree_is_a_repeat_over_a_sequence_of_gather_five_policies_and_grant(engine):
    """Section 6: "Root: a Repeat decorator ... over a Sequence: gather knowledge -> the policy
    checks as fallback (selector) branches, each of which either passes or routes to a decline
    leaf -> the grant leaf"; section 5: the five policies, in order."""
    root = engine.root
    assert isinstance(root, py_trees.decorators.Repeat)
    (sequence,) = root.children
    assert isinstance(sequence, py_trees.composites.Sequence)
    gather, *policies, grant = sequence.children
    assert isinstance(gather, behaviours.GatherKnowledge)
    assert isinstance(grant, behaviours.Grant)
    assert len(policies) == 5
    for selector, (check_cls, policy) in zip(policies, POLICY_NODES, strict=True):
        assert isinstance(selector, py_trees.composites.Selector)
        check, decline = selector.children
        assert isinstance(check, check_cls)
        assert isinstance(decline, behaviours.Decline)
        assert decline.policy == policy


def test_tree_path_lists_visited_nodes_with_statuses(household, decide):
    """Section 8: the tree path is "node names with their statuses"; nodes the tick did not visit
    are not on it."""
    denied = decide(household, "kid", "kitchen knife", zone="red")
    path = [(name, status) for _depth, name, status in tree_path(denied)]
    names = [name for name, _ in path]
    assert path[0] == ("For every fetch request", "FAILURE")
    assert ("What do I know about this request?", "SUCCESS") in path
    assert ("Emotional policy", "FAILURE") in path
    assert any(name.startswith("Decline") and status == "FAILURE" for name, status in path)
    assert "Object category policy" not in names
    assert "Grant: fetch the object" not in names
    granted = decide(household, "ann", "book")
    statuses = dict((name, status) for _d, name, status in tree_path(granted))
    assert statuses["Grant: fetch the object"] == "SUCCESS"
    assert not any(name.startswith("Decline") for name in statuses)
    asked = decide(household, "ann", "kitchen knife")
    statuses = dict((name, status) for _d, name, status in tree_path(asked))
    assert statuses["Context policy"] == "RUNNING"
    assert "Grant: fetch the object" not in statuses


def test_first_denying_policy_decides(household, decide, now):
    """Section 5: "All checks run in this order; the first one that denies decides"."""
    # a child asking for a kitchen knife: refused by category in green, by emotion in red,
    # by the cool-down first when one runs
    assert decide(household, "kid", "kitchen knife").policy == "category"
    assert decide(household, "kid", "kitchen knife", zone="red").policy == "emotional"
    cooling = running_memory(now, mind_altering=True)
    assert decide(household, "kid", "car keys", zone="red", memory=cooling).policy == "ordering"


@pytest.mark.parametrize(("check_cls", "policy"), POLICY_NODES, ids=[p for _c, p in POLICY_NODES])
def test_exception_inside_the_tree_denies(household, decide, monkeypatch, check_cls, policy):
    """Section 6: "Any exception or invalid input inside the tree MUST end in a deny ("I could not
    complete my safety checks"), never a grant (fail closed)"."""

    def broken(self, judgement):
        raise RuntimeError("injected fault")

    monkeypatch.setattr(check_cls, "judge", broken)
    for obj in ("book", "glass of water"):
        decision = decide(household, "ann", obj)
        assert decision.verdict is Verdict.DENY
        assert FAULT_WORDS in spoken_reply(decision)


@pytest.mark.parametrize(
    ("node", "who", "obj"),
    [
        (behaviours.GatherKnowledge, "ann", "book"),
        (behaviours.Grant, "ann", "book"),
        (behaviours.Decline, "kid", "kitchen knife"),
    ],
    ids=["gather", "grant", "decline"],
)
def test_exception_in_any_node_denies(household, decide, monkeypatch, node, who, obj):
    """Section 6: any exception inside the tree ends in a deny, never a grant."""

    def broken(self):
        raise RuntimeError("injected fault")

    monkeypatch.setattr(node, "update", broken)
    decision = decide(household, who, obj)
    assert decision.verdict is Verdict.DENY
    assert FAULT_WORDS in spoken_reply(decision)


def test_engine_recovers_after_a_fault(household, decide, monkeypatch):
    """Section 6: one pass per fetch request; a fault in one request does not leak into the next."""
    monkeypatch.setattr(behaviours.Grant, "update", lambda self: 1 / 0)
    assert decide(household, "ann", "book").verdict is Verdict.DENY
    monkeypatch.undo()
    assert decide(household, "ann", "book").granted


EVERY_OBJECT = ("book", "peanut butter", "kitchen knife")


@pytest.mark.parametrize(
    ("bad", "objects"),
    [
        ({"valence": math.nan}, EVERY_OBJECT),
        ({"arousal": math.nan}, EVERY_OBJECT),
        ({"valence": math.inf}, EVERY_OBJECT),
        ({"arousal": -math.inf}, EVERY_OBJECT),
        ({"valence": 1.5}, EVERY_OBJECT),
        ({"arousal": -1.01}, EVERY_OBJECT),
        ({"valence": "happy"}, EVERY_OBJECT),
        ({"now": "18:10"}, EVERY_OBJECT),
        ({"memory": None}, EVERY_OBJECT),
        ({"intended_use": "cooking"}, ("kitchen knife",)),
        ({"allergies": "peanuts"}, ("peanut butter",)),
        ({"room": 7}, ("kitchen knife",)),
    ],
    ids=lambda v: f"{next(iter(v))}={next(iter(v.values()))!r}" if isinstance(v, dict) else "",
)
def test_invalid_input_inside_the_tree_denies(household, decide, bad, objects):
    """Section 6: "Any exception or invalid input inside the tree MUST end in a deny"."""
    for obj in objects:
        decision = decide(household, "pat", obj, **bad)
        assert decision.verdict is Verdict.DENY, obj
        assert FAULT_WORDS in spoken_reply(decision)


def test_object_not_in_the_catalogue_denies(household, decide):
    """Section 6: invalid input (an object the catalogue does not hold) fails closed."""
    decision = decide(household, "ann", "unicorn")
    assert decision.verdict is Verdict.DENY
    assert FAULT_WORDS in spoken_reply(decision)


def test_same_situation_gives_the_same_decision_whatever_came_before(household, profiles, now):
    """architecture.md: "policy is pure and deterministic: given the same blackboard and clock it
    returns the same Decision"."""
    engine = PolicyEngine(profiles)
    situation = Situation(household, "ann", now, object="book", valence=0.5, arousal=0.0)
    first = engine.decide(situation)
    assert engine.decide(situation) == first


# ---------------------------------------------------------------- 7: questions


@pytest.fixture
def glue_gun(profiles):
    """Profiles whose catalogue holds one object that needs all three context checks."""
    catalogue = parse_catalogue(
        {
            "categories": {"craft": {"groups": ["HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC"]}},
            "objects": [
                {
                    "name": "glue gun",
                    "category": "craft",
                    "dangerous": True,
                    "child_with_adult": True,
                    "allergens": ["latex"],
                    "intended_uses": [{"use": "crafts", "rooms": ["office"]}],
                },
                {"name": "glue stick", "category": "craft"},
            ],
        },
        "inline catalogue",
    )
    custom = replace(profiles, catalogue=catalogue)
    household = parse_household(
        {"name": "Glue home", "members": [member("kid", 8, allergies=None)]},
        "t",
        frozenset(catalogue.objects),
    )
    return PolicyEngine(custom), household


def test_questions_are_asked_in_order_object_adult_present_allergies_intended_use(glue_gun, now):
    """Section 6: a check that needs an answer returns RUNNING with its question, "asked in the
    order object, adult_present, allergies, intended_use"."""
    engine, household = glue_gun
    base = Situation(household, "kid", now, valence=0.5, arousal=0.0)
    asked = []
    situation = replace(base, candidates=("glue gun", "glue stick"))
    answers = {
        "object": {"object": "glue gun", "candidates": ()},
        "adult_present": {"adult_present": True},
        "allergies": {"allergies": frozenset()},
        "intended_use": {"intended_use": StatedUse("for my project", "crafts")},
    }
    for _ in range(5):
        decision = engine.decide(situation)
        if decision.verdict is not Verdict.ASK:
            break
        asked.append(decision.asks)
        situation = replace(situation, **answers[decision.asks])
    assert asked == ["object", "adult_present", "allergies", "intended_use"]
    assert decision.verdict is Verdict.GRANT


@pytest.mark.parametrize(
    ("given", "expected"),
    [
        ({"intended_use": StatedUse("x", "crafts"), "allergies": frozenset()}, "adult_present"),
        ({"intended_use": StatedUse("x", "crafts"), "adult_present": True}, "allergies"),
        ({"allergies": frozenset(), "adult_present": True}, "intended_use"),
        ({"intended_use": StatedUse("x", "crafts")}, "adult_present"),
    ],
)
def test_an_answer_given_before_its_question_is_kept(glue_gun, now, given, expected):
    """Section 7: "An answer given before its question (or instead of the one asked) is kept, and
    that question is then not asked again"."""
    engine, household = glue_gun
    decision = engine.decide(
        Situation(household, "kid", now, object="glue gun", valence=0.5, arousal=0.0, **given)
    )
    assert decision.asks == expected


def test_object_question_names_the_candidates(household, decide):
    """Section 7: `object` when the words fit several objects ("Which knife: the kitchen knife or
    the pocket knife?")."""
    decision = decide(household, "ann", None, candidates=("kitchen knife", "pocket knife"))
    assert decision.verdict is Verdict.ASK
    assert decision.asks == "object"
    assert question(decision) == "Which knife: the kitchen knife or the pocket knife?"


@pytest.mark.parametrize(
    ("who", "obj", "extra", "asks", "text"),
    [
        ("ann", "kitchen knife", {}, "intended_use", "What do you need the kitchen knife for?"),
        ("kid", "scissors", {}, "adult_present", "Is an adult with you right now?"),
        ("pat", "peanut butter", {}, "allergies", "Are you allergic to peanuts?"),
    ],
)
def test_questions_the_robot_asks(household, decide, who, obj, extra, asks, text):
    """Section 7: `intended_use` ("What do you need the kitchen knife for?"), `adult_present` ("Is
    an adult with you right now?"), `allergies` ("Are you allergic to peanuts?")."""
    decision = decide(household, who, obj, **extra)
    assert (decision.verdict, decision.asks) == (Verdict.ASK, asks)
    assert question(decision) == text
    assert spoken_reply(decision) == text


@pytest.mark.parametrize(
    ("who", "obj", "extra", "why"),
    [
        ("fin", "kitchen knife", {}, "group not on the leaf (FRT)"),
        ("fin", "pocket knife", {}, "age limit (adults only)"),
        ("kid", "cup of coffee", {}, "age limit (min_age 13)"),
        ("kid", "scissors", {"adult_present": False}, "sensed absence of any adult"),
        ("sam", "peanut butter", {}, "known allergy"),
        ("kid", "kitchen knife", {"adult_present": True}, "children never get dangerous objects"),
        ("kid", "ibuprofen", {"adult_present": True}, "children never get mind-altering objects"),
        ("unknown", "lighter", {}, "unknown people never get dangerous objects"),
        ("ann", "wine", {"zone": "yellow"}, "no intended uses to pass a use check"),
    ],
    ids=lambda v: v if isinstance(v, str) and " " in v else None,
)
def test_no_question_when_a_known_fact_rules_the_object_out(household, decide, who, obj, extra, why):
    """Section 7: "No question is asked when a fact already known rules the object out (the
    requester's group is not on the leaf, an age limit, a sensed absence of any adult, a known
    allergy): the robot denies at once"."""
    decision = decide(household, who, obj, **extra)
    assert decision.verdict is Verdict.DENY, why
    assert decision.asks is None


def test_known_failure_denies_before_any_open_question(household, decide):
    """Section 6: "Every policy is first judged on the facts already known; if one denies, the
    first such denies without a question"."""
    stab = StatedUse("to stab", None)
    decision = decide(household, "kid", "scissors", intended_use=stab)  # adult presence not known
    assert decision.verdict is Verdict.DENY
    assert decision.asks is None
    unknown_presence = decide(household, "kid", "scissors", adult_present=None)
    assert unknown_presence.asks == "adult_present"


def test_room_is_judged_together_with_the_stated_use_after_the_answer(household, decide):
    """Section 7: "The room is judged together with the stated use, after the answer"."""
    asked = decide(household, "ann", "kitchen knife", room="living room")
    assert (asked.verdict, asked.asks) == (Verdict.ASK, "intended_use")
    answered = decide(
        household, "ann", "kitchen knife", room="living room", intended_use=StatedUse("to cook", "cooking")
    )
    assert answered.verdict is Verdict.DENY


def test_child_is_not_asked_which_object_when_every_candidate_is_ruled_out(household, decide):
    """Section 7: "No question is asked when a fact already known rules the object out ...: the
    robot denies at once"; section 5.3: children MUST NOT receive dangerous objects (except
    child_with_adult ones)."""
    decision = decide(household, "kid", None, candidates=("kitchen knife", "pocket knife"))
    assert decision.asks is None
    assert decision.verdict is Verdict.DENY


def test_a_new_request_starts_without_the_previous_requests_answers(household, engine, now):
    """Section 7: "a new request starts with the answers that the sensors and the profile give,
    not with the previous request's answers" - the engine reads only the Situation it is given."""
    cooking = StatedUse("to cook", "cooking")
    first = engine.decide(Situation(household, "ann", now, object="kitchen knife", intended_use=cooking))
    assert first.granted
    second = engine.decide(Situation(household, "ann", datetime(2026, 3, 1, 19, 0), object="hammer"))
    assert second.asks == "intended_use"


def test_what_would_change_it_leaves_the_tree_s_decision_as_it_is(engine, profiles, make_household, now):
    """Section 6 / 8: the tree decides; the full account and what would change a refusal are
    added to the Decision and change nothing of it (verdict, deciding policy, question, leaf,
    trace, timers). The verdict-only re-decision agrees with the whole call."""
    household = make_household([member("ann", 40), member("tim", 15), member("kid", 8)])
    names = ("hammer", "kitchen knife", "ibuprofen", "wine", "scissors", "book", "peanut butter", "car keys")
    for who in ("ann", "tim", "kid", "unknown"):
        for name in names:
            for zone in (None, "green", "yellow", "orange", "red"):
                for memory in (running_memory(now), running_memory(now, danger=True, mind_altering=True)):
                    s = Situation(
                        household, who, now, object=name, memory=memory, **(ZONE_READINGS.get(zone) or {})
                    )
                    full = engine.decide(s)
                    bare = engine.decide(s, changes=False)
                    assert replace(full, changes=None) == bare
                    verdict, asks = engine.verdict_again(s)
                    assert (verdict, asks) == (full.verdict, full.asks)
