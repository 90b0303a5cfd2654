"""Policy reference, section 5.1: object ordering (the two cool-down timers and their table)."""

from __future__ import annotations

import json
from datetime import timedelta

import pytest
from conftest import member, running_memory, timer

from policy.config import load_profiles
from policy.decision import Outcome, Verdict
from policy.memory import CooldownState, Timer
from policy.rules import StatedUse
from policy.tree import PolicyEngine, Situation

ADULTS = ("HA", "FAA", "FRA")
HA = ("HA",)
DENY = "deny"
NO_EFFECT = "no effect"

# Object per row of the table, and a stated use that matches one of its intended uses.
ROW_OBJECT = {
    "vehicle": ("car keys", "driving"),
    "mind-altering": ("ibuprofen", "headache"),
    "other dangerous": ("hammer", "repairs"),
    "dangerous": ("hammer", "repairs"),
}

# (active cool-down, object row) -> zone -> cell, exactly as the section-5.1 table reads.
TABLE = {
    ("mind_altering", "vehicle"): {"green": DENY, "yellow": DENY, "orange": DENY, "red": DENY},
    ("mind_altering", "mind-altering"): {"green": HA, "yellow": DENY, "orange": DENY, "red": DENY},
    ("mind_altering", "other dangerous"): {"green": ADULTS, "yellow": ADULTS, "orange": DENY, "red": DENY},
    ("danger", "dangerous"): {"green": ADULTS, "yellow": HA, "orange": DENY, "red": DENY},
    ("danger", "mind-altering"): {"green": ADULTS, "yellow": ADULTS, "orange": DENY, "red": DENY},
}
ZONES = ("green", "yellow", "orange", "red")
CELLS = [(timer_, row, zone) for (timer_, row) in TABLE for zone in ZONES]


@pytest.fixture
def household(make_household):
    """An adult of the household, an adult family member, and a teen of the household."""
    return make_household([member("ann", 40), member("fay", 40, "family"), member("tim", 15)])


def _memory(now, kind):
    return running_memory(now, danger=kind == "danger", mind_altering=kind == "mind_altering")


@pytest.mark.parametrize(("kind", "row", "zone"), CELLS, ids=[f"{t}-{r}-{z}" for t, r, z in CELLS])
def test_cooldown_table_cell(household, decide, now, kind, row, zone):
    """Section 5.1: while a timer runs, the cell of (active cool-down, object asked for, zone)
    decides: deny, or "use check" narrowed to `HA` only / adults only (`HA FAA FRA`)."""
    cell = TABLE[(kind, row)][zone]
    obj, use = ROW_OBJECT[row]
    memory = _memory(now, kind)
    asked = decide(household, "ann", obj, zone=zone, memory=memory)
    ordering = asked.record("ordering")
    if cell == DENY:
        assert asked.verdict is Verdict.DENY
        assert asked.policy == "ordering"
        assert ordering.outcome is Outcome.DENIED
        assert asked.asks is None
        assert asked.allowed_groups == ()
        answered = decide(household, "ann", obj, zone=zone, memory=memory, intended_use=StatedUse("x", use))
        assert answered.verdict is Verdict.DENY
        assert answered.policy == "ordering"
        return
    # A use check, narrowed to the cell's groups.
    assert ordering.outcome is Outcome.PASSED
    assert ordering.allowed_after == cell
    assert "intended_use" in ordering.checks
    assert asked.verdict is Verdict.ASK
    assert asked.asks == "intended_use"
    assert asked.allowed_groups == cell
    granted = decide(household, "ann", obj, zone=zone, memory=memory, intended_use=StatedUse("x", use))
    assert granted.verdict is Verdict.GRANT
    assert granted.allowed_groups == cell
    mismatched = decide(household, "ann", obj, zone=zone, memory=memory, intended_use=StatedUse("x", None))
    assert mismatched.verdict is Verdict.DENY
    # Somebody outside the cell's groups is refused by the ordering policy, without a question.
    outsider = "fay" if cell == HA else "tim"
    refused = decide(household, outsider, obj, zone=zone, memory=memory)
    assert refused.verdict is Verdict.DENY
    assert refused.policy == "ordering"
    assert refused.asks is None


@pytest.mark.parametrize("zone", ZONES)
@pytest.mark.parametrize("kind", ["danger", "mind_altering", "both"])
@pytest.mark.parametrize("obj", ["book", "glass of water", "peanut butter", "tv remote"])
def test_cooldown_has_no_effect_on_anything_else(household, decide, now, zone, kind, obj):
    """Section 5.1, last row: "either | anything else | no effect" in every zone."""
    memory = running_memory(
        now, danger=kind in ("danger", "both"), mind_altering=kind in ("mind_altering", "both")
    )
    decision = decide(household, "ann", obj, zone=zone, memory=memory)
    assert decision.verdict is Verdict.GRANT
    assert decision.record("ordering").outcome is not Outcome.DENIED
    assert decision.record("ordering").allowed_after == (
        "HA",
        "HT",
        "HC",
        "FAA",
        "FAT",
        "FAC",
        "FRA",
        "FRT",
        "FRC",
        "U",
    )


@pytest.mark.parametrize(
    ("obj", "zone", "expected"),
    [
        ("hammer", "green", ADULTS),
        ("hammer", "yellow", HA),
        ("ibuprofen", "green", HA),
        ("ibuprofen", "yellow", DENY),
        ("car keys", "green", DENY),
        ("car keys", "yellow", DENY),
        ("kitchen knife", "yellow", HA),
    ],
)
def test_stricter_cell_wins_where_both_timers_run(household, decide, now, obj, zone, expected):
    """Section 5.1: "Where both timers run, the stricter cell wins"."""
    memory = running_memory(now, danger=True, mind_altering=True)
    decision = decide(household, "ann", obj, zone=zone, memory=memory)
    if expected == DENY:
        assert decision.verdict is Verdict.DENY
        assert decision.policy == "ordering"
    else:
        assert decision.record("ordering").allowed_after == expected
        assert decision.verdict is Verdict.ASK
        assert decision.asks == "intended_use"


@pytest.mark.parametrize("drink", ["wine", "beer"])
@pytest.mark.parametrize(
    ("kind", "zone"), [("danger", "green"), ("danger", "yellow"), ("mind_altering", "green")]
)
def test_wine_and_beer_cannot_pass_a_cooldown_use_check(household, decide, now, drink, kind, zone):
    """Section 5.1: "An object with no intended uses (wine, beer) cannot pass a use check: a cell
    or zone that asks for one denies it, without a question"."""
    decision = decide(household, "ann", drink, zone=zone, memory=_memory(now, kind))
    assert decision.verdict is Verdict.DENY
    assert decision.policy == "ordering"
    assert decision.asks is None
    assert decision.reason == "cooldown_no_use"


def test_request_is_judged_by_the_timers_as_they_stood_before_it(household, decide, now):
    """Section 5.1: "A request is judged by the timers as they stood before it; then it
    (re)starts its own timer"."""
    first = decide(household, "ann", "hammer", memory=CooldownState())
    assert first.record("ordering").outcome is Outcome.NOT_NEEDED
    assert first.allowed_groups == ("HA", "HT", "FAA", "FRA")
    assert first.memory_after.danger.running(now)
    later = now + timedelta(minutes=5)
    second = decide(household, "tim", "hammer", memory=first.memory_after, now=later)
    assert second.verdict is Verdict.DENY
    assert second.policy == "ordering"


def test_dangerous_request_restarts_only_the_danger_timer(household, decide, now, profiles):
    """Section 5.1: asking for a dangerous object (re)starts a 30-minute danger cool-down; a
    request restarts its own object's timer(s) and leaves the other as it is."""
    before = running_memory(now, danger=True, mind_altering=True)
    decision = decide(household, "ann", "kitchen knife", memory=before)
    after = decision.memory_after
    assert after.danger == Timer(now, now + timedelta(minutes=30), "kitchen knife")
    assert after.mind_altering == before.mind_altering
    assert after.last_object == "kitchen knife"


def test_mind_altering_request_restarts_only_the_mind_altering_timer(household, decide, now):
    """Section 5.1: asking for a mind-altering object (re)starts a 4-hour mind-altering cool-down
    and leaves the danger timer as it is."""
    before = running_memory(now, danger=True, mind_altering=True)
    decision = decide(household, "ann", "ibuprofen", memory=before)
    after = decision.memory_after
    assert after.mind_altering == Timer(now, now + timedelta(hours=4), "ibuprofen")
    assert after.danger == before.danger


def test_everyday_request_restarts_no_timer(household, decide, now):
    """Section 5.1: only dangerous and mind-altering objects start timers."""
    before = running_memory(now, danger=True, mind_altering=True)
    after = decide(household, "ann", "book", memory=before).memory_after
    assert (after.danger, after.mind_altering) == (before.danger, before.mind_altering)
    assert after.last_object == "book"


@pytest.mark.parametrize(
    ("obj", "zone", "requester"),
    [("car keys", "red", "ann"), ("pocket knife", "green", "tim"), ("kitchen knife", "orange", "tim")],
)
def test_denied_request_still_restarts_its_own_timer(household, decide, now, obj, zone, requester):
    """Section 5.1: "This holds whether the request is granted, denied or cancelled, so a denied
    request restarts its own object's timer(s) and leaves the other as it is"."""
    before = CooldownState(mind_altering=timer("ibuprofen", now - timedelta(hours=1), 240))
    decision = decide(household, requester, obj, zone=zone, memory=before)
    assert decision.verdict is Verdict.DENY
    assert decision.memory_after.danger == Timer(now, now + timedelta(minutes=30), obj)
    assert decision.memory_after.mind_altering == before.mind_altering


def test_denied_mind_altering_request_restarts_the_mind_altering_timer(household, decide, now):
    """Section 5.1: a denied request (teen asking for wine) restarts its own timer."""
    decision = decide(household, "tim", "wine")
    assert decision.verdict is Verdict.DENY
    assert decision.memory_after.mind_altering == Timer(now, now + timedelta(hours=4), "wine")
    assert decision.memory_after.danger is None


def test_timer_restarts_once_per_request_not_per_tick(household, decide, now):
    """Section 5.1: a request "(re)starts its own timer, once per request (not once per tick or per
    follow-up question)", at "the clock of the request's turn"."""
    asked = decide(household, "ann", "kitchen knife", memory=CooldownState(), request_at=now)
    assert asked.verdict is Verdict.ASK
    answer_at = now + timedelta(minutes=2)
    answered = decide(
        household,
        "ann",
        "kitchen knife",
        memory=CooldownState(),
        now=answer_at,
        request_at=now,
        intended_use=StatedUse("to chop onions", "cooking"),
    )
    assert answered.verdict is Verdict.GRANT
    assert answered.memory_after == asked.memory_after
    assert answered.memory_after.danger.started == now


@pytest.mark.parametrize(
    ("start_offset", "minutes", "runs"),
    [
        (timedelta(0), 30, True),  # start == now
        (timedelta(minutes=-30), 30, False),  # now == start + duration
        (timedelta(minutes=-30) + timedelta(microseconds=1), 30, True),  # just before the end
        (timedelta(minutes=-29, seconds=-59), 30, True),
        (timedelta(seconds=1), 30, False),  # not started yet
    ],
)
def test_timer_runs_while_start_le_now_lt_start_plus_duration(
    household, decide, now, start_offset, minutes, runs
):
    """Section 5.1: "A timer runs while start <= now < start + duration"."""
    danger = timer("kitchen knife", now + start_offset, minutes)
    assert danger.running(now) is runs
    assert bool(CooldownState(danger=danger).running(now)) is runs
    decision = decide(household, "tim", "hammer", memory=CooldownState(danger=danger))
    if runs:
        assert decision.verdict is Verdict.DENY
        assert decision.policy == "ordering"
    else:
        assert decision.record("ordering").outcome is Outcome.NOT_NEEDED
        assert decision.verdict is Verdict.ASK


def test_cooldown_durations_are_thirty_minutes_and_four_hours(profiles):
    """Section 5.1: a 30-minute danger cool-down, a 4-hour mind-altering cool-down."""
    assert profiles.tables.durations == {"danger": timedelta(minutes=30), "mind_altering": timedelta(hours=4)}


def test_timers_survive_a_restart_of_the_program(household, now, tmp_path):
    """Section 5.1: "Timers MUST survive a restart of the program": the memory a decision leaves
    is stored as JSON, read back by a fresh engine, and judged the same."""
    profiles = load_profiles()
    first = PolicyEngine(profiles).decide(Situation(household, "ann", now, object="kitchen knife"))
    store = tmp_path / "memory.json"
    store.write_text(json.dumps(first.memory_after.to_dict()))
    restored = CooldownState.from_dict(json.loads(store.read_text()))
    assert restored == first.memory_after
    later = now + timedelta(minutes=20)
    fresh = PolicyEngine(profiles)
    decision = fresh.decide(
        Situation(household, "tim", later, object="hammer", valence=0.5, arousal=0.0, memory=restored)
    )
    assert decision.verdict is Verdict.DENY
    assert decision.policy == "ordering"


@pytest.mark.parametrize(
    ("zone", "cell"), [("green", ADULTS), ("yellow", HA), ("orange", DENY), ("red", DENY)]
)
def test_vehicles_fall_under_the_dangerous_row_of_the_danger_cooldown(household, decide, now, zone, cell):
    """Section 5.1: vehicle objects are dangerous (section 3), so a running danger cool-down judges
    them by the "danger | dangerous" row."""
    decision = decide(household, "ann", "car keys", zone=zone, memory=running_memory(now, danger=True))
    if cell == DENY:
        assert decision.verdict is Verdict.DENY
        assert decision.policy == "ordering"
    else:
        assert decision.record("ordering").allowed_after == cell
        assert decision.asks == "intended_use"


def test_fail_closed_refusal_still_restarts_its_own_timer(household, decide, now):
    """Section 5.1: a request (re)starts its own object's timer(s) "whether the request is granted,
    denied or cancelled"; section 6: a fault ends in a deny."""
    decision = decide(household, "ann", "kitchen knife", valence=float("nan"))
    assert decision.verdict is Verdict.DENY
    assert decision.memory_after is not None
    assert decision.memory_after.danger == Timer(now, now + timedelta(minutes=30), "kitchen knife")
