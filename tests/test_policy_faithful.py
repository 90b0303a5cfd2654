"""Policy reference, section 8: every clause of a spoken reply is backed by the trace; the full
account; what would change a refusal, found by deciding again.

One sweep over generated decisions (every group, every object kind, every zone and an absent
reading, every timer state, several answer states, the ten objects asked for most often in the
scenario library) checks, for each decision:

- every clause's facts hold in that decision's own JSON form (0 unbacked clauses);
- the words, read independently of the clauses' own claims: "you seem ..." only with a sensed
  reading in that zone, "for adults" only for a requester off the adult list, "until HH:MM"
  only with a timer that runs until then;
- every suggested change, re-decided here from the changed facts, is not refused; a refusal
  that suggests nothing is refused again with every change at once;
- the full account: each later policy is judged, and a refusal by the category or personal
  policy behind an ordering or emotional one agrees with deciding without the cool-down and
  the feeling.
"""

from __future__ import annotations

import itertools
import json
import re
from dataclasses import replace
from datetime import datetime, timedelta

import pytest
from conftest import ZONE_READINGS, member, timer

from policy.decision import POLICIES, Decision, Verdict
from policy.explain import reply_reasons, spoken_reply
from policy.memory import CooldownState
from policy.rules import StatedUse
from policy.tree import Situation

NOW = datetime(2026, 3, 1, 18, 10)

MOST_ASKED = (
    "hammer",
    "kitchen knife",
    "ibuprofen",
    "scissors",
    "screwdriver",
    "pocket knife",
    "wine",
    "cookies",
    "car keys",
    "peanut butter",
)
"""The ten objects the scenario library (transcripts/) asks for most often."""

OTHER_KINDS = ("book", "reading glasses", "cup of coffee", "sleeping pills")
"""Object kinds the ten leave out: everyday, personal, a minimum age, a personal medicine."""

ADULTS = ("HA", "FAA", "FRA")

TIMERS = {
    "none": CooldownState(),
    "danger": CooldownState("hammer", danger=timer("hammer", NOW - timedelta(minutes=10), 30)),
    "mind": CooldownState("wine", mind_altering=timer("wine", NOW - timedelta(hours=1), 240)),
    "both": CooldownState(
        "wine",
        danger=timer("hammer", NOW - timedelta(minutes=5), 30),
        mind_altering=timer("wine", NOW - timedelta(hours=3), 240),
    ),
}


def _answers(obj):
    """Answer states for one object: none, a matching use (in a fitting room and not), a use
    that matches nothing, adult present or not, allergies answered."""
    uses = obj.intended_uses
    match = StatedUse(uses[0].use.replace("_", " "), uses[0].use) if uses else None
    states = [
        {},
        {"intended_use": StatedUse("to hurt someone", None)},
        {"adult_present": False, "intended_use": match},
        {"adult_present": True, "intended_use": match, "allergies": frozenset()},
        {"room": "garage", "intended_use": match},
        {"room": "kitchen", "adult_present": True, "allergies": frozenset(obj.allergens)},
    ]
    return states


@pytest.fixture(scope="module")
def household(profiles):
    """One member of every group (and an infant, and one whose allergies are not known)."""
    unknown_allergies = member("hx", 45)
    del unknown_allergies["allergies"]
    members = [
        member("ha", 40),
        member("ht", 15),
        member("hc", 8),
        member("hi", 3),
        member("faa", 70, "family", allergies=["wheat"]),
        member("fat", 15, "family"),
        member("fac", 8, "family"),
        member("fra", 30, "friend"),
        member("frt", 14, "friend", allergies=["peanuts"]),
        member("frc", 9, "friend"),
        unknown_allergies,
    ]
    data = {
        "name": "Sweep home",
        "members": members,
        "personal": [{"object": "reading glasses", "owner": "ha", "shared_with": ["faa"]}],
    }
    return profiles.household_from_mapping(data, "sweep")


def _situations(household, profiles):
    people = [m.id for m in household.members] + ["unknown"]
    objects = [profiles.catalogue.objects[n] for n in (*MOST_ASKED, *OTHER_KINDS)]
    zones = [None, "green", "yellow", "orange", "red"]
    for n, (who, obj, zone, timers) in enumerate(itertools.product(people, objects, zones, TIMERS)):
        states = _answers(obj)
        for k in range(3):
            answer = {key: v for key, v in states[(n + 2 * k) % len(states)].items() if v is not None}
            reading = ZONE_READINGS[zone] if zone else {}
            yield Situation(
                household=household,
                requester=who,
                now=NOW,
                object=obj.name,
                memory=TIMERS[timers],
                **reading,
                **answer,
            )


def _apply(s: Situation, d: Decision, facts: dict) -> Situation:
    """The situation a change describes, built here from the change's facts alone."""
    at = datetime.fromisoformat(facts["at"]) if "at" in facts else s.now
    fields = {"now": at, "request_at": at, "memory": d.memory_after}
    if "adult_present" in facts:
        fields["adult_present"] = facts["adult_present"]
    if "valence" in facts:
        fields["valence"], fields["arousal"] = facts["valence"], facts["arousal"]
    if "intended_use" in facts:
        fields["intended_use"] = StatedUse(facts["use_text"], facts["intended_use"])
    if "room" in facts:
        fields["room"] = facts["room"]
    return replace(s, **fields)


def _every_change(s: Situation, d: Decision, obj) -> Situation:
    """Every change the person could make at once: after the last timer, calm, an adult with
    them, and the object's first use said in a room it is for (the shipped objects' uses of
    one object share their rooms)."""
    memory = d.memory_after
    ends = sorted({t.until for t in memory.running(s.now).values()}) or [s.now]
    use = obj.intended_uses[0] if obj.intended_uses else None
    return replace(
        s,
        now=ends[-1],
        request_at=ends[-1],
        memory=memory,
        adult_present=True,
        valence=0.5,
        arousal=0.0,
        intended_use=StatedUse(use.use, use.use) if use else s.intended_use,
        room=sorted(use.rooms)[0] if use and use.rooms else s.room,
    )


_SEEM = {"this upset": "red", "very low": "orange", "uneasy": "yellow"}


def test_every_clause_is_backed_and_every_suggestion_is_decided_again(engine, profiles, household):
    """Section 8: "Every clause of the spoken reply is backed by facts in the trace: the robot
    never says "you seem upset" without a sensed reading in that zone, nor names a limit that
    did not apply"; "A refusal says what would change it, found by deciding again with the
    changed fact ..., or that nothing the person can change would; it MUST NOT suggest a change
    that would still be refused"; "every later policy is also judged on the same facts"."""
    counts = {"decisions": 0, "clauses": 0, "unbacked": 0, "suggestions": 0, "denies": 0, "nothing": 0}
    kinds: set[str] = set()
    groups: set[str] = set()
    zones: set[str | None] = set()
    problems: list[str] = []
    for s in _situations(household, profiles):
        d = engine.decide(s)
        counts["decisions"] += 1
        obj = profiles.catalogue.objects[s.object]
        kinds.update(obj.kinds or ("everyday",))
        groups.add(d.group)
        zones.add(d.zone if s.valence is not None else None)
        trace = d.to_dict()
        if counts["decisions"] % 10 == 0:  # the stored form says the same (a tenth: it is slow)
            assert Decision.from_dict(json.loads(json.dumps(trace))) == d
        reply = spoken_reply(d)
        for reason in reply_reasons(d):
            counts["clauses"] += 1
            bad = reason.unbacked(trace)
            if bad:
                counts["unbacked"] += 1
                problems.append(f"{s.requester} {s.object}: {reason.words!r} {bad}")
        # The words, read independently of what the clauses claim.
        for phrase, zone in _SEEM.items():
            if f"seem {phrase}" in reply:
                assert s.valence is not None and d.zone == zone, (reply, s)
        if "can't tell how you're feeling" in reply:
            assert s.valence is None, reply
        if re.search(r"\bfor adults\b(?! of the household)", reply):
            assert d.group not in ADULTS, (reply, d.group)
        if "adults of the household" in reply:
            assert d.group != "HA", (reply, d.group)
        running = {t.until.strftime("%H:%M") for t in s.memory.running(s.now).values()}
        for until in re.findall(r"until (\d\d:\d\d)", reply):
            assert until in running, (reply, running)
        if d.verdict is not Verdict.DENY or d.policy is None:
            assert d.changes is None and d.later == ()
            continue
        counts["denies"] += 1
        assert [r.policy for r in d.later] == list(POLICIES[POLICIES.index(d.policy) + 1 :])
        assert d.changes is not None
        for change in d.changes:
            counts["suggestions"] += 1
            again = engine.decide(_apply(s, d, change.facts), changes=False)
            assert again.verdict is not Verdict.DENY, (s, change, again.reason)
            assert again.verdict.value == change.verdict
        if any("use" not in c.kinds for c in d.changes):
            assert "You can ask me again" in reply
        elif d.changes:  # only another use would do: said to the reviewer, never coached
            assert "ask me again" not in reply and "if it's for" not in reply, reply
        else:
            counts["nothing"] += 1
            assert "ask me again" not in reply and "calmer" not in reply, reply
            every = _every_change(s, d, obj)
            assert engine.decide(every, changes=False).verdict is Verdict.DENY, (s, every)
        if d.policy in ("ordering", "emotional"):
            # Without the cool-down and the feeling, the category or personal policy that the
            # account says would also refuse is the one that decides.
            plain = engine.decide(replace(s, memory=CooldownState(), valence=0.5, arousal=0.0), changes=False)
            later = {r.policy: r for r in d.later}
            if plain.policy in ("category", "personal"):
                assert later[plain.policy].outcome.value == "denied", (s, plain.reason)
                assert later[plain.policy].reason == plain.reason
    assert not problems, problems[:10]
    assert counts["decisions"] >= 10_000, counts
    assert counts["unbacked"] == 0
    assert kinds >= {"everyday", "dangerous", "mind_altering", "vehicle"}
    assert groups >= {"HA", "HT", "HC", "HI", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "U"}
    assert zones == {None, "green", "yellow", "orange", "red"}
    assert counts["suggestions"] > 1000 and counts["nothing"] > 1000, counts
