"""Policy reference, section 8: the three renderings of one decision's structured trace."""

from __future__ import annotations

import json
import math
import re
from datetime import datetime, timedelta

import pytest
from conftest import member, running_memory, timer

from policy.decision import POLICIES, Decision, Verdict, would
from policy.explain import (
    GLOSSARY,
    GLOSSARY_SECTIONS,
    STATUS_WORDS,
    glossary_id,
    plain_words,
    renderings,
    reviewer_explanation,
    spoken_reply,
    tree_path,
    tree_path_text,
    tree_text,
)
from policy.memory import CooldownState
from policy.rules import StatedUse
from policy.tree import Situation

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


# --- Issue 12: faithful replies, the full account, what would change it, plain words ----------


@pytest.fixture
def demo(profiles):
    """The demo household (Lu 8, Sam 15, Kai a friend, Alex's sleeping pills)."""
    return profiles.household("demo")


def test_no_reading_is_never_said_to_be_a_feeling(demo, decide):
    """Section 8: "the robot never says "you seem upset" without a sensed reading in that
    zone"; section 1: emotion absent = the cautious yellow zone."""
    decision = decide(demo, "kai", "beer", zone=None)
    assert decision.zone == "yellow" and decision.verdict is Verdict.DENY
    reply = spoken_reply(decision)
    assert "seem" not in reply
    assert "can't tell how you're feeling" in reply


def test_a_refusal_for_age_behind_a_feeling_does_not_suggest_calming_down(demo, decide):
    """Section 8: "it MUST NOT suggest a change that would still be refused": furious Lu (8) is
    refused the kitchen knife by the emotional policy, and the category policy would also refuse
    her, so the reply names her age and suggests nothing she could change."""
    decision = decide(demo, "lu", "kitchen knife", zone="red")
    assert decision.policy == "emotional"
    later = {r.policy: r for r in decision.later}
    assert later["category"].outcome.value == "denied" and later["category"].reason == "child_dangerous"
    assert decision.changes == ()
    reply = spoken_reply(decision)
    assert "children" in reply and "help" in reply
    assert "calmer" not in reply and "ask me again" not in reply.lower()
    assert "Lu is 8, and the kitchen knife is not for children" in plain_words(decision)


def test_a_cooldown_refusal_of_an_adults_only_object_names_no_time_to_wait(demo, decide, now):
    """Section 8: the reply never names a limit that did not apply, nor suggests a change that
    would still be refused: Sam (15) inside a cool-down is not told "for adults until ..."."""
    decision = decide(demo, "sam", "sleeping pills", memory=running_memory(now, mind_altering=True))
    assert decision.policy == "ordering"
    reply = spoken_reply(decision)
    assert "until" not in reply and "only for adults" in reply
    assert decision.changes == ()
    text = reviewer_explanation(decision)
    assert "would also refuse" in text and "nothing the person can change" in text


def test_a_cooldown_refusal_says_when_asking_again_would_work_decided_again(engine, demo, decide, now):
    """Section 8: "A refusal says what would change it, found by deciding again with the changed
    fact (a later time ...)"; section 5.1: the refused request restarts its own timer, so the
    time said is when that one ends, and deciding again then does not refuse."""
    memory = CooldownState("kitchen knife", danger=timer("kitchen knife", now - timedelta(minutes=10), 30))
    decision = decide(demo, "sam", "hammer", memory=memory)
    assert decision.policy == "ordering" and decision.changes
    change = decision.changes[0]
    assert change.kinds == ("later",)
    at = datetime.fromisoformat(change.facts["at"])
    assert at == now + timedelta(minutes=30)  # this request's own timer, not the old 18:30
    assert f"ask me again after {at:%H:%M}" in spoken_reply(decision)
    again = engine.decide(
        Situation(demo, "sam", at, object="hammer", valence=0.5, arousal=0.0, memory=decision.memory_after)
    )
    assert again.verdict is not Verdict.DENY
    assert "What would change it: asking again at" in reviewer_explanation(decision)


def test_the_full_account_is_in_the_trace_the_explanation_and_the_json(demo, decide):
    """Section 8: "every later policy is also judged on the same facts ("would also refuse",
    "would pass", "would need to ask"), so a reviewer sees every reason, not only the first"."""
    decision = decide(demo, "alex", "kitchen knife", zone="red")
    words = {r.policy: would(r) for r in decision.later}
    assert words == {"category": "would pass", "personal": "would pass", "context": "would need to ask"}
    assert decision.verdict is Verdict.DENY and decision.policy == "emotional"  # the verdict stays
    lines = _policy_lines(reviewer_explanation(decision))
    assert lines[2].startswith("3. Object category: not reached") and "would pass" in lines[2]
    assert "would need to ask: intended use" in lines[4]
    data = json.loads(json.dumps(decision.to_dict()))
    assert [(r["policy"], r["would"]) for r in data["later"]] == list(words.items())
    assert Decision.from_dict(data) == decision
    shown = renderings(decision)
    assert [a["would"] for a in shown["account"]] == list(words.values())
    assert shown["changes"][0]["kinds"] == ["calm"]


def test_unvisited_nodes_read_not_visited(household, decide):
    """Issue 12, item 7: nodes the tick did not visit read "not visited", never "INVALID"."""
    decision = decide(household, "ann", "book")
    text = tree_text(decision)
    assert "INVALID" not in text
    unvisited = [n for n in decision.nodes if n.status == "INVALID"]
    assert unvisited and all(f"{n.name} [not visited]" in text for n in unvisited)
    assert {t["words"] for t in renderings(decision)["tree"]} <= set(STATUS_WORDS.values())


_CODES = re.compile(r"\b(HA|HT|HC|HI|FAA|FAT|FAC|FRA|FRT|FRC|U|INVALID|SUCCESS|FAILURE)\b")
_TREE_WORDS = ("zone", "leaf", "cell", "use check", "policy", "node", "group", "pink", "cool-down")


def test_plain_words_use_no_codes_or_tree_words(household, decide, denials, now):
    """Issue 12, item 7: the family's reading uses no codes or tree words ("Lu is 8, and the
    kitchen knife is not for children", not "group HC")."""
    cases = {
        "grant": decide(household, "ann", "book"),
        "ask": decide(household, "ann", "kitchen knife"),
        **denials,
    }
    for key, decision in cases.items():
        text = plain_words(decision)
        assert decision.object in text, key
        assert not _CODES.search(text), (key, text)
        assert not any(w in text.lower() for w in _TREE_WORDS), (key, text)


def test_glossary_covers_every_code_and_term_with_stable_ids():
    """Issue 12, item 7: a glossary (group codes, zone names, "use check", leaf colours, node
    statuses) as data the report and /help can show, with stable anchors."""
    ids = [e.id for e in GLOSSARY]
    assert len(ids) == len(set(ids))
    assert all(re.fullmatch(r"glossary-[a-z]+-[a-z0-9-]+", i) for i in ids)
    assert {e.section for e in GLOSSARY} == set(GLOSSARY_SECTIONS)
    for term in ("HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "U", "HI"):
        assert glossary_id(term) and glossary_id(term).startswith("glossary-groups-"), term
    for term in ("green", "yellow", "orange", "red"):
        assert glossary_id(term) == f"glossary-zones-{term}"
    for term in ("use check", "cell", "pink leaf", "green leaf", "would also refuse", "not reached"):
        assert glossary_id(term), term
    assert glossary_id("INVALID") == "glossary-statuses-not-visited"
    assert glossary_id("HA") == "glossary-groups-ha"  # stable: the report and /help link to it
