"""A decision in plain words, for families (the report's "In plain words", section 8): names,
ages and objects, never group codes, zone colours or tree words; made from the same trace as
the other renderings.
"""

from __future__ import annotations

from .decision import Decision, Outcome, PolicyRecord, Verdict
from .reply import deciding_record, question
from .wording import (
    cap,
    clock,
    cooldown_timer,
    cooldown_words,
    groups_phrase,
    is_are,
    it_them,
    join_words,
    plural,
)

_KIND_WORDS = {"danger": "something dangerous", "mind_altering": "a medicine or alcohol"}
_SEEMED = {"red": "very upset", "orange": "very low", "yellow": "uneasy", "green": "calm"}


def _person(decision: Decision) -> tuple[str, str]:
    """(name, age clause) of the person who asked, for a family's reading."""
    f = decision.facts
    if decision.requester == "unknown" or not f.get("requester_name"):
        return "the person asking", ""
    return f["requester_name"], f"is {f['age']}" if f.get("age") is not None else ""


_ONE_OF = {
    "HA": "an adult of the household",
    "HT": "a teen of the household",
    "HC": "a child of the household",
    "FAA": "an adult of the family",
    "FAT": "a teen of the family",
    "FAC": "a child of the family",
    "FRA": "an adult friend",
    "FRT": "a teen friend",
    "FRC": "a child who is a friend",
    "U": "someone the robot does not recognise",
}


def _group_word(group: str) -> str:
    """'FRT' -> 'a teen friend'."""
    return _ONE_OF.get(group, "in none of those groups")


def _plain_reason(decision: Decision, rec: PolicyRecord) -> str:
    """One refusal in a family's words: names, ages and objects, never codes."""
    f = rec.facts
    obj = decision.object or "the object"
    name, age = _person(decision)
    who = cap(name)
    reason = rec.reason
    be = is_are(obj)
    if reason.startswith("cooldown"):
        kind, until, started_obj, started = cooldown_words(f)
        timer = cooldown_timer(f)
        after = f"{started_obj} ({_KIND_WORDS.get(timer, kind)}) was asked for at {started}"
        if reason == "cooldown_group":
            return f"{cap(after)}, so until {until} the {obj} {be} only for {groups_phrase(f.get('allowed', []))}"
        return f"{cap(after)}, so the robot waits until {until} before fetching the {obj}"
    if reason.startswith("zone"):
        if decision.facts.get("emotion_sensed"):
            feeling = f"{who} seemed {_SEEMED.get(decision.zone, decision.zone)}"
        else:
            feeling = f"The robot could not tell how {name} was feeling, so it was careful"
        if reason == "zone_group":
            return f"{feeling}, and then the {obj} {be} only for {groups_phrase(f.get('allowed', []))}"
        return f"{feeling}, and then the robot does not fetch the {obj}"
    if reason == "infant":
        return f"{who} {age}, and the robot fetches nothing for children under five"
    if reason == "child_dangerous":
        return f"{who} {age}, and the {obj} {be} not for children"
    if reason == "child_mind_altering":
        return f"{who} {age}, and children cannot have the {obj} from the robot"
    if reason == "unknown_restricted":
        return f"The robot did not recognise the person asking, and the {obj} {be} only for people it knows"
    if reason == "unknown_age":
        return f"The robot did not recognise the person asking, so it cannot know their age, and the {obj} has an age limit"
    if reason == "adults_only":
        limit = f" ({f['adult_age']} and over)" if f.get("adult_age") else ""
        return f"{who} {age}, and the {obj} {be} only for adults{limit}"
    if reason == "min_age":
        return f"{who} {age}, and the {obj} {be} for people {f.get('min_age')} and over"
    if reason == "group_not_allowed":
        groups = groups_phrase(f.get("category_groups", []))
        return f"The {obj} {be} only for {groups}, and {name} is {_group_word(decision.group)}"
    if reason == "personal":
        belongs = "belong" if plural(obj) else "belongs"
        owner = f.get("owner_name") or "someone else"
        return f"The {obj} {belongs} to {owner}, who has not shared {it_them(obj)} with {name}"
    if reason == "no_adult":
        return f"{who} may have the {obj} only with an adult there, and no adult was with them"
    if reason == "allergy":
        return f"{who} is allergic to {join_words(f.get('allergy', []), 'and')}, which is in the {obj}"
    if reason == "use_mismatch":
        uses = join_words([u.replace("_", " ") for u in f.get("uses", [])])
        said = f"'{f['stated_use']}'" if f.get("stated_use") else "something else"
        return f"{who} said it was for {said}, and the {obj} {be} only for {uses or 'nothing the robot can check'}"
    if reason == "use_room":
        return f"The {obj} {be} for use in the {join_words(f.get('use_rooms', []))}, and {name} was in the {f.get('room')}"
    return "Something went wrong in the robot's safety checks, so it said no to be safe"


def plain_account(decision: Decision) -> tuple[str, ...]:
    """The decision in plain words for a family (the report's "In plain words"): what the robot
    did, every reason it had (the full account), and what would have changed it. No group
    codes, zone colours or tree words; made from the same trace as the other renderings."""
    name, _age = _person(decision)
    obj = decision.object or "the object"
    if decision.verdict is Verdict.GRANT:
        return (cap(f"the robot fetched the {obj} for {name}."),)
    if decision.verdict is Verdict.ASK:
        return (cap(f"before fetching anything the robot asked {name}: “{question(decision)}”"),)
    out = [cap(f"the robot did not fetch the {obj} for {name}.")]
    rec = deciding_record(decision)
    if rec is None or decision.policy is None:
        out.append(_plain_reason(decision, PolicyRecord("context", Outcome.DENIED, "fault")) + ".")
        return tuple(out)
    out.append(_plain_reason(decision, rec) + ".")
    also = [_plain_reason(decision, r) for r in decision.later if r.outcome is Outcome.DENIED]
    if also:
        rest = [r[:4].lower() + r[4:] if r.startswith(("The ", "Som")) else r for r in also[1:]]
        out.append("Even without that, it would have said no: " + "; and ".join([also[0], *rest]) + ".")
    if decision.changes:
        change = decision.changes[0]
        c = change.facts
        parts = []
        if "later" in change.kinds:
            parts.append(f"after {clock(c.get('at'), decision.facts.get('now'))}")
        if "adult_present" in change.kinds:
            parts.append("with an adult there")
        if "calm" in change.kinds:
            parts.append(
                "once calmer" if decision.facts.get("emotion_sensed") else "once it could tell they were calm"
            )
        if "use" in change.kinds:
            parts.append(f"for {c.get('use_text')}")
        if "room" in change.kinds:
            parts.append(f"from the {c.get('room')}")
        then = (
            "fetch it"
            if change.verdict == "grant"
            else "ask what it is for"
            if change.asks == "intended_use"
            else "ask one more question"
        )
        out.append(f"If {name} asked again {' '.join(parts)}, the robot would {then}.")
    elif decision.changes is not None:
        out.append(f"Nothing {name} can change would make the robot fetch the {obj}.")
    return tuple(out)


def plain_words(decision: Decision) -> str:
    """:func:`plain_account` as one paragraph."""
    return " ".join(plain_account(decision))
