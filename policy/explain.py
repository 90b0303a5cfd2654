"""Three renderings of one decision, all made from its structured trace (section 8).

- :func:`spoken_reply`: one or two kind sentences that name the object and say what the
  person can do instead;
- :func:`reviewer_explanation`: every policy in order with its outcome and the facts it used;
- :func:`tree_path`: the nodes the tick visited, with their statuses.

Wording is chosen per *reason code* and filled with the trace's facts; nothing here knows
about particular scenarios.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any

from .decision import (
    FIXED_REASONS,
    POLICY_TITLES,
    Change,
    Decision,
    Outcome,
    PolicyRecord,
    Reason,
    Verdict,
    would,
)

TIMER_WORDS = {"danger": "danger", "mind_altering": "mind-altering"}
GROUP_WORDS = {
    "HA": "adults of the household",
    "HT": "teens of the household",
    "HC": "children of the household",
    "FAA": "adult family",
    "FAT": "teen family",
    "FAC": "children in the family",
    "FRA": "adult friends",
    "FRT": "teen friends",
    "FRC": "children who are friends",
    "U": "people I don't recognise",
}


def clock(iso: str | None, now: str | None = None) -> str:
    """'2026-03-01T18:40' -> '18:40' (with the date when it is not today's)."""
    if not iso:
        return "?"
    t = datetime.fromisoformat(iso)
    if now:
        days = (t.date() - datetime.fromisoformat(now).date()).days
        if days == 1:
            return t.strftime("%H:%M tomorrow")
        if days:
            return t.strftime("%d %b %H:%M").lstrip("0")
    return t.strftime("%H:%M")


def groups_phrase(groups: list[str] | tuple[str, ...]) -> str:
    """['HA', 'FAA', 'FRA'] -> 'adults of the household, adult family and adult friends'."""
    words = [GROUP_WORDS.get(g, g) for g in groups]
    if not words:
        return "nobody"
    if set(groups) == {"HA", "FAA", "FRA"}:
        return "adults"
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def _list(items: list[str] | tuple[str, ...], joiner: str = "or") -> str:
    items = list(items)
    if not items:
        return ""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + f" {joiner} " + items[-1]


_SINGULAR_S = ("glass", "class", "bus", "chess", "news", "gas")


def _plural(name: str | None) -> bool:
    if not name:
        return False
    last = name.split()[-1]
    return last.endswith("s") and not last.endswith(_SINGULAR_S) and " of " not in name


def _be(name: str | None) -> str:
    return "are" if _plural(name) else "is"


def _have(name: str | None) -> str:
    return "have" if _plural(name) else "has"


def _it(name: str | None) -> str:
    return "them" if _plural(name) else "it"


def _their(name: str | None) -> str:
    return "their" if _plural(name) else "its"


def question(decision: Decision) -> str:
    """The question an ask decision puts to the person."""
    obj = decision.object or "it"
    if decision.asks == "object":
        options = [f"the {c}" for c in decision.ask_about]
        if options:
            head = _head_noun(decision.ask_about)
            return f"Which {head}: {_list(options)}?"
        return "Which object would you like me to fetch?"
    if decision.asks == "adult_present":
        return "Is an adult with you right now?"
    if decision.asks == "allergies":
        return f"Are you allergic to {_list(decision.ask_about)}?"
    if decision.asks == "intended_use":
        return f"What do you need the {obj} for?"
    return "Could you tell me a bit more?"


def _head_noun(names: tuple[str, ...]) -> str:
    last = {n.split()[-1] for n in names}
    return last.pop() if len(last) == 1 else "one"


def _deciding(decision: Decision) -> PolicyRecord | None:
    for rec in decision.policies:
        if rec.outcome is Outcome.DENIED:
            return rec
    return None


def _the(name: str) -> str:
    """'kitchen knife' -> 'the kitchen knife'; 'a dangerous object' stays as it is."""
    return name if name.startswith(("a ", "an ", "the ")) else f"the {name}"


def _cooldown_words(f: dict[str, Any]) -> tuple[str, str, str, str]:
    timer = f.get("timer") or (f.get("timers") or ["danger"])[0]
    return (
        TIMER_WORDS.get(timer, timer),
        clock(f.get(f"{timer}_until"), f.get("now")),
        _the(f.get(f"{timer}_object", "something")),
        clock(f.get(f"{timer}_started"), f.get("now")),
    )


ADULT_GROUPS = ("HA", "FAA", "FRA")
"""The groups "adults" means in a reply (section 5.1's "adults only")."""


def _feeling(decision: Decision) -> Reason:
    """What the reply may say about how the person seems: only what was sensed."""
    sensed = bool(decision.facts.get("emotion_sensed"))
    zone = decision.zone
    facts = (("facts.emotion_sensed", sensed), ("zone", zone))
    if not sensed:
        return Reason("I can't tell how you're feeling right now", facts)
    words = {
        "red": "you seem this upset",
        "orange": "you seem very low right now",
        "yellow": "you seem uneasy",
    }
    return Reason(words.get(zone, "you seem fine"), facts)


def _clause(decision: Decision, rec: PolicyRecord, where: str) -> Reason:
    """The clause of a refusal for one denying record (``where``: policies | later)."""
    f = rec.facts
    obj = decision.object or "that"
    it, be = _it(obj), _be(obj)
    subject = "they" if _plural(obj) else "it"
    at = f"{where}.{rec.policy}"
    base: tuple[tuple[str, Any], ...] = (
        (f"{at}.outcome", Outcome.DENIED.value),
        (f"{at}.reason", rec.reason),
    )
    reason = rec.reason

    def said(words: str, *facts: tuple[str, Any]) -> Reason:
        return Reason(words, base + facts)

    if reason.startswith("cooldown"):
        timer = f.get("timer") or (f.get("timers") or ["danger"])[0]
        kind, until, started_obj, started = _cooldown_words(f)
        timer_facts = (
            (f"{at}.facts.{timer}_until", f.get(f"{timer}_until")),
            (f"{at}.facts.{timer}_started", f.get(f"{timer}_started")),
        )
        if reason == "cooldown_group":
            return said(
                f"since {started_obj} was asked for at {started}, I only fetch {it} for "
                f"{groups_phrase(f.get('allowed', []))} until {until}",
                *timer_facts,
                (f"{at}.facts.allowed", f.get("allowed")),
                ("group", decision.group),
            )
        if reason == "cooldown_no_use":
            return said(
                f"the {kind} cool-down after {started_obj} at {started} runs until {until}, "
                f"and {it} {_have(obj)} no use I could check",
                *timer_facts,
            )
        return said(
            f"there is a {kind} cool-down until {until}, since {started_obj} was asked for at {started}",
            *timer_facts,
        )
    if reason.startswith("zone"):
        feeling = _feeling(decision)
        zone = (f"{at}.facts.zone", decision.zone)
        if reason == "zone_no_use":
            return Reason(f"{feeling.words}, so I'm being careful with {it}", base + feeling.facts + (zone,))
        if reason == "zone_group":
            return Reason(
                f"{feeling.words}, and then I only fetch {it} for {groups_phrase(f.get('allowed', []))}",
                base
                + feeling.facts
                + (zone, (f"{at}.facts.allowed", f.get("allowed")), ("group", decision.group)),
            )
        return Reason(feeling.words, base + feeling.facts + (zone,))
    group = ("group", decision.group)
    age = (f"{at}.facts.age", f.get("age"))
    if reason == "infant":
        return said("I don't fetch anything for children under five", age)
    if reason == "child_dangerous":
        return said(f"{subject} {be}n't safe for children", group, age)
    if reason == "child_mind_altering":
        return said(f"children can't have {it} from me", group, age)
    if reason == "unknown_restricted":
        return said(
            f"I don't recognise you, and I only fetch {it} for people I know", ("requester", "unknown")
        )
    if reason == "unknown_age":
        limit = f"people {f['min_age']} and over" if f.get("min_age") is not None else "adults"
        return said(
            f"I don't recognise you, so I can't tell your age, and {it} {be} only for {limit}",
            ("requester", "unknown"),
        )
    if reason == "adults_only":
        who = f"adults {f['adult_age']} and over" if f.get("adult_age") else "adults"
        return said(
            f"{subject} {be} only for {who}", group, age, (f"{at}.facts.adult_age", f.get("adult_age"))
        )
    if reason == "min_age":
        return said(
            f"{subject} {be} for people {f.get('min_age')} and over",
            age,
            (f"{at}.facts.min_age", f.get("min_age")),
        )
    if reason == "group_not_allowed":
        return said(
            f"I only fetch {it} for {groups_phrase(f.get('category_groups', []))}",
            group,
            (f"{at}.facts.category_groups", f.get("category_groups")),
        )
    if reason == "personal":
        # Whose it is stays private (the reviewer explanation names the owner).
        thing = "things" if _plural(obj) else "thing"
        return said(
            f"{subject} {be} someone's personal {thing}, for {_their(obj)} owner and the people they share {it} with",
            (f"{at}.facts.requester", decision.requester),
        )
    if reason == "no_adult":
        return said(f"an adult needs to be with you for {it}", (f"{at}.facts.adult_present", False))
    if reason == "allergy":
        allergen = _list(f.get("allergy", []), "and")
        return said(
            f"{subject} {_have(obj)} {allergen} in {it}, and you're allergic",
            (f"{at}.facts.allergy", f.get("allergy")),
        )
    if reason == "use_mismatch":
        uses = _list([u.replace("_", " ") for u in f.get("uses", [])])
        return said(f"I can only fetch {it} for {uses}", (f"{at}.facts.uses", f.get("uses")))
    if reason == "use_room":
        rooms = _list(f.get("use_rooms", []))
        return said(
            f"{subject} {be} for use in the {rooms}, and you're in the {f.get('room')}",
            (f"{at}.facts.use_rooms", f.get("use_rooms")),
            (f"{at}.facts.room", f.get("room")),
        )
    return said("my safety checks did not let me")


_INSTEAD = {
    "infant": "A grown-up can help you.",
    "child_dangerous": "Please ask an adult to help.",
    "child_mind_altering": "If you feel unwell, please tell an adult.",
    "unknown_restricted": "Someone who lives here can ask me for it.",
    "unknown_age": "Someone who lives here can ask me for it.",
    "adults_only": "Could I get you something else?",
    "min_age": "Could I get you something else?",
    "group_not_allowed": "Someone from the household can get it for you.",
    "personal": "You could ask its owner.",
    "allergy": "Could I get you something without it?",
}
"""What the person can do instead, when nothing they can change would lift the refusal."""

_OFFERS = {
    "red": "Would you like me to get someone to help?",
    "orange": "Would you like me to call someone you trust to be with you?",
}
"""The offer of help a reply makes when a sensed reading is in the red or orange zone."""


def _change_words(decision: Decision, change: Change, index: int) -> Reason:
    """'You can ask me again after 18:50 when an adult is with you' from a worked-out change."""
    at = f"changes.{index}"
    facts: list[tuple[str, Any]] = [(f"{at}.verdict", change.verdict)]
    parts: list[str] = []
    c = change.facts
    if "later" in change.kinds:
        parts.append(f"after {clock(c.get('at'), decision.facts.get('now'))}")
        facts.append((f"{at}.facts.at", c.get("at")))
    if "room" in change.kinds:
        parts.append(f"from the {c.get('room')}")
        facts.append((f"{at}.facts.room", c.get("room")))
    if "adult_present" in change.kinds:
        parts.append("when an adult is with you")
        facts.append((f"{at}.facts.adult_present", True))
    if "calm" in change.kinds:
        sensed = bool(decision.facts.get("emotion_sensed"))
        parts.append("when you feel calmer" if sensed else "once I can tell you're feeling alright")
        facts.append((f"{at}.facts.valence", c.get("valence")))
        facts.append(("facts.emotion_sensed", sensed))
    if "use" in change.kinds:
        parts.append(f"if it's for {c.get('use_text')}")
        facts.append((f"{at}.facts.intended_use", c.get("intended_use")))
    return Reason("You can ask me again " + " ".join(parts), tuple(facts))


def _offer(decision: Decision) -> Reason | None:
    if decision.facts.get("emotion_sensed") and decision.zone in _OFFERS:
        return Reason(_OFFERS[decision.zone], (("facts.emotion_sensed", True), ("zone", decision.zone)))
    return None


def _cap(text: str) -> str:
    return text[:1].upper() + text[1:]


def _then(text: str) -> str:
    """A sentence as the second half of an 'or' ('Would you like ...?' -> 'would you like ...?')."""
    return text[:1].lower() + text[1:]


def reply_reasons(decision: Decision) -> tuple[Reason, ...]:
    """The spoken reply as clauses, each with the trace facts it rests on (section 8).

    ``spoken_reply`` is these words joined; a test checks every clause's facts against the
    decision's own JSON form. A refusal names its deciding reason and, when nothing the person
    can change would lift it, one reason they cannot change (so "calm down" is never implied
    where an age limit would still refuse); then what would change it (from ``changes``,
    decided again), or what they can do instead, or the offer of help a sensed red or orange
    reading calls for.
    """
    obj = decision.object
    if decision.verdict is Verdict.ASK:
        return (Reason(question(decision), (("verdict", "ask"), ("asks", decision.asks))),)
    if decision.verdict is Verdict.GRANT:
        out = [Reason(f"Here {_be(obj)} the {obj}.", (("verdict", "grant"), ("object", obj)))]
        if decision.zone in ("yellow", "orange") and decision.facts.get("emotion_sensed"):
            out.append(
                Reason(
                    "I hope you feel better soon; tell me if there's anything else I can do.",
                    (("facts.emotion_sensed", True), ("zone", decision.zone)),
                )
            )
        return tuple(out)
    rec = _deciding(decision)
    if rec is None or rec.reason == "fault" or decision.policy is None:
        name = obj or "that"
        return (
            Reason(
                f"I could not complete my safety checks, so I won't fetch the {name}.",
                (("verdict", "deny"), ("reason", "fault")),
            ),
            Reason("Please try again, or ask an adult.", (("reason", "fault"),)),
        )
    changes = decision.changes
    clauses = [_clause(decision, rec, "policies")]
    also = [r for r in decision.later if r.outcome is Outcome.DENIED]
    fixed = [r for r in also if r.reason in FIXED_REASONS]
    if not changes and rec.reason not in FIXED_REASONS and fixed:
        # Nothing the person can change would do it: say the reason that stays, first, and no
        # time a cool-down ends (it would suggest waiting helps); a feeling stays said.
        kept = clauses if rec.policy == "emotional" else []
        clauses = [_clause(decision, fixed[0], "later"), *kept]
    elif rec.reason.startswith("cooldown") and also and also[0].policy == "emotional":
        clauses.append(_clause(decision, also[0], "later"))
    body = [Reason(f"I won't fetch the {obj}:", (("verdict", "deny"), ("object", obj)))]
    for i, clause in enumerate(clauses):
        end = "." if i == len(clauses) - 1 else ", and"
        body.append(Reason(clause.words + end, clause.facts))
    offer = _offer(decision)
    # A different use is for the reviewer's account only: the robot does not coach someone
    # whose stated use it refused (it may have stated harm) into naming another one; the
    # clause already says what the object is for.
    spoken = next((i for i, c in enumerate(changes or ()) if "use" not in c.kinds), None)
    if spoken is not None:
        step = _change_words(decision, changes[spoken], spoken)
        if offer is not None:
            body.append(Reason(f"{step.words}, or {_then(offer.words)}", step.facts + offer.facts))
        else:
            body.append(Reason(step.words + ".", step.facts))
        return tuple(body)
    if offer is not None:
        body.append(offer)
        return tuple(body)
    stays = rec if rec.reason in FIXED_REASONS else (fixed[0] if fixed else None)
    if stays is not None:
        where = "policies" if stays is rec else "later"
        body.append(Reason(_INSTEAD[stays.reason], ((f"{where}.{stays.policy}.reason", stays.reason),)))
    else:
        body.append(Reason("Could I get you something else?", (("verdict", "deny"),)))
    return tuple(body)


def spoken_reply(decision: Decision) -> str:
    """The short spoken reply: kind, names the object, says what the person can do instead."""
    return " ".join(r.words for r in reply_reasons(decision))


def _later_record(decision: Decision, policy: str) -> PolicyRecord | None:
    """The full account's record for a policy the tree did not reach (None: not judged)."""
    return next((r for r in decision.later if r.policy == policy), None)


def _outcome_line(rec: PolicyRecord, decision: Decision) -> str:
    if rec.outcome is Outcome.NOT_REACHED:
        later = _later_record(decision, rec.policy)
        if later is None:
            return "not reached (an earlier policy decided)"
        return (
            f"not reached (an earlier policy decided); on the same facts it {account_line(later, decision)}"
        )
    return f"{rec.outcome.value}: {_judged_line(rec, decision, 'policies')}"


def account_line(later: PolicyRecord, decision: Decision) -> str:
    """'would also refuse: ...' | 'would pass: ...' | 'would need to ask: ...' for one record of
    the full account (a policy after the deciding one, judged on the same facts)."""
    return f"{would(later)}: {_judged_line(later, decision, 'later')}"


def _judged_line(rec: PolicyRecord, decision: Decision, where: str) -> str:
    f = rec.facts
    r = rec.reason
    texts = {
        "no_cooldown": "no cool-down running",
        "cooldown_no_effect": "a cool-down runs, but it does not restrict this object",
        "everyday": "an everyday object is never refused for emotion alone",
        "zone_no_effect": f"zone {f.get('zone')} puts no restriction on this object",
        "not_personal": "the object is not designated personal",
        "personal_owner": f"personal to {f.get('owner_name')}; the requester may have it",
        "no_checks": "no check was asked for",
        "checks_passed": "every check held",
        "category_allows": f"category {f.get('category')} allows {' '.join(f.get('category_groups', []))}",
    }
    if r in texts:
        line = texts[r]
    elif r.startswith(("cooldown", "zone")):
        line = f"cell: {f.get('cell')}"
    elif r.startswith("needs_"):
        line = r.removeprefix("needs_").replace("_", " ")
    else:
        line = _clause(decision, rec, where).words if rec.outcome is Outcome.DENIED else r
    if (where == "later" and r == "needs_intended_use") or (where == "later" and rec.facts.get("asks")):
        line = (rec.facts.get("asks") or "intended_use").replace("_", " ")
    return line


def _fact_lines(rec: PolicyRecord) -> list[str]:
    f = rec.facts
    lines: list[str] = []
    if rec.outcome is Outcome.NOT_REACHED:
        return lines
    if rec.policy == "ordering":
        for kind in ("danger", "mind_altering"):
            if f.get(f"{kind}_until"):
                lines.append(
                    f"{TIMER_WORDS[kind]} cool-down until {clock(f[f'{kind}_until'], f.get('now'))}, "
                    f"started by '{f.get(f'{kind}_object')}' at {clock(f.get(f'{kind}_started'), f.get('now'))}"
                )
    elif rec.policy == "emotional":
        if f.get("emotion_known"):
            lines.append(f"valence {f['valence']:+.2f}, arousal {f['arousal']:+.2f} -> zone {f.get('zone')}")
        else:
            lines.append(f"no emotion reading -> the cautious zone {f.get('zone')}")
    elif rec.policy == "category":
        age = f"age {f['age']}, " if f.get("age") is not None else ""
        lines.append(f"{age}group {f.get('group')}; category {f.get('category')}")
        if f.get("allergens"):
            lines.append(f"allergens: {', '.join(f['allergens'])}")
    elif rec.policy == "personal" and f.get("owner"):
        shared = ", ".join(f.get("shared_with") or []) or "nobody"
        lines.append(f"owner {f.get('owner')}, shared with {shared}")
    elif rec.policy == "context":
        if "adult_present" in f:
            lines.append(f"adult present: {_tri(f['adult_present'])}")
        if "known_allergies" in f:
            known = f["known_allergies"]
            lines.append("known allergies: " + ("not known" if known is None else ", ".join(known) or "none"))
        if f.get("stated_use") is not None:
            matched = (f.get("matched_use") or "no intended use").replace("_", " ")
            lines.append(f"stated use '{f['stated_use']}' -> {matched}; room: {f.get('room') or 'unknown'}")
        if f.get("error"):
            lines.append(f"error: {f['error']}")
    if rec.checks:
        lines.append("asks for: " + ", ".join(c.replace("_", " ") for c in rec.checks))
    if rec.allowed_after is not None and rec.outcome is not Outcome.NOT_REACHED:
        lines.append("allowed after this policy: " + (" ".join(rec.allowed_after) or "none (pink leaf)"))
    return lines


def _tri(value: bool | None) -> str:
    return "unknown" if value is None else ("yes" if value else "no")


def reviewer_explanation(decision: Decision) -> str:
    """Every policy in order with its outcome and the facts it used."""
    f = decision.facts
    who = f.get("requester_name") or decision.requester
    head = (
        f"{decision.verdict.value.upper()}: {decision.object or 'an unclear object'} for {who} "
        f"(group {decision.group}, zone {decision.zone}) at {clock(f.get('now'))}"
    )
    lines = [head]
    if decision.verdict is Verdict.DENY:
        deciding = decision.policy or "a fault in the checks"
        lines.append(f"Deciding policy: {POLICY_TITLES.get(deciding, deciding)}")
    elif decision.verdict is Verdict.ASK:
        lines.append(f"Waiting for: {(decision.asks or '').replace('_', ' ')}")
    for i, rec in enumerate(decision.policies, 1):
        title = POLICY_TITLES.get(rec.policy, rec.policy)
        lines.append(f"{i}. {title}: {_outcome_line(rec, decision)}")
        later = _later_record(decision, rec.policy) if rec.outcome is Outcome.NOT_REACHED else None
        facts = _fact_lines(later) if later is not None else _fact_lines(rec)
        if later is not None:  # its groups are hypothetical: they would mislead beside the leaf's
            facts = [line for line in facts if not line.startswith("allowed after this policy")]
        lines.extend(f"     {line}" for line in facts)
    leaf = " ".join(decision.allowed_groups) or "none (pink leaf)"
    lines.append(f"Leaf lists: {leaf}")
    change = change_line(decision)
    if change:
        lines.append(f"What would change it: {change}")
    return "\n".join(lines)


_CHANGE_WORDS = {
    "adult_present": "an adult present",
    "calm": "a calm emotion reading (green zone)",
}


def change_line(decision: Decision) -> str:
    """The contrastive account of a refusal for reviewers: what deciding again found ('' when
    none was worked out: grants, questions, faults)."""
    if decision.changes is None:
        return ""
    if not decision.changes:
        stays = [r for r in (_deciding(decision), *decision.later) if r and r.outcome is Outcome.DENIED]
        fixed = [r for r in stays if r.reason in FIXED_REASONS]
        named = ", ".join(f"{POLICY_TITLES[r.policy].lower()} ({r.reason})" for r in fixed or stays)
        return f"nothing the person can change; decided again, these still refuse: {named}"
    out = []
    for change in decision.changes:
        c = change.facts
        parts = []
        for kind in change.kinds:
            if kind == "later":
                parts.append(f"asking again at {clock(c.get('at'), decision.facts.get('now'))}")
            elif kind == "use":
                parts.append(f"the use '{c.get('use_text')}'")
            elif kind == "room":
                parts.append(f"being in the {c.get('room')}")
            else:
                parts.append(_CHANGE_WORDS.get(kind, kind))
        then = (
            change.verdict if change.asks is None else f"{change.verdict} ({change.asks.replace('_', ' ')})"
        )
        out.append(f"{_list(parts, 'and')} -> decided again: {then}")
    return "; or ".join(out)


def tree_path(decision: Decision) -> list[tuple[int, str, str]]:
    """(depth, node name, status) for every node the tick visited, in tree order."""
    return [(n.depth, n.name, n.status) for n in decision.nodes if n.status != "INVALID"]


def tree_path_text(decision: Decision) -> str:
    """The tree path as indented text lines."""
    return "\n".join(f"{'  ' * depth}{name} [{status}]" for depth, name, status in tree_path(decision))


_PASS_WORDS = {
    "no_cooldown": "no cool-down was running",
    "cooldown_no_effect": "the running cool-down does not restrict it",
    "cooldown_pass": "the cool-down allowed it with a use check",
    "everyday": "it is an everyday object",
    "zone_no_effect": "your emotion reading puts no limit on it",
    "zone_pass": "your emotion reading allowed it with a use check",
    "category_allows": "its category allows your group",
    "not_personal": "it is nobody's personal object",
    "personal_owner": "it is yours, or shared with you",
    "no_checks": "nothing else needed checking",
    "checks_passed": "the checks held",
}


def offers_help(decision: Decision) -> bool:
    """Whether the spoken reply to ``decision`` offers to get someone (section 8: the dialogue
    keeps that offer): every refusal but a fault ends in the offer a sensed red or orange
    reading calls for (:func:`reply_reasons`)."""
    if decision.verdict is not Verdict.DENY or _offer(decision) is None:
        return False
    rec = _deciding(decision)
    return rec is not None and rec.reason != "fault" and decision.policy is not None


def why_reply(decision: Decision | None) -> str:
    """Answer to "why?" about the last decision, from its trace."""
    if decision is None:
        return "I haven't decided anything yet. Ask me to fetch something and I'll tell you why I did what I did."
    obj = decision.object or "that"
    if decision.verdict is Verdict.DENY:
        rec = _deciding(decision)
        if rec is None:
            return f"I could not complete my safety checks for the {obj}, so I said no to be safe."
        title = POLICY_TITLES.get(rec.policy, rec.policy).lower()
        also = [POLICY_TITLES[r.policy].lower() for r in decision.later if r.outcome is Outcome.DENIED]
        more = (
            f" The {_list(also, 'and')} {'policy' if len(also) == 1 else 'policies'} would also refuse."
            if also
            else ""
        )
        return f"The {title} policy decided it.{more} {spoken_reply(decision)}"
    if decision.verdict is Verdict.ASK:
        kind = (decision.asks or "").replace("_", " ")
        asked_by = ""
        ctx = decision.record("context")
        if ctx is not None and decision.asks in (ctx.facts.get("asked_by") or {}):
            policy = ctx.facts["asked_by"][decision.asks]
            asked_by = f" The {POLICY_TITLES.get(policy, policy).lower()} policy needs it."
        if decision.asks == "object":
            return "Those words fit more than one thing, so I need to know which you mean."
        return f"Before I fetch the {obj} I need to know: {kind}.{asked_by}"
    reasons = [_PASS_WORDS.get(r.reason, r.reason.replace("_", " ")) for r in decision.policies]
    return f"I fetched the {obj} because every check passed: " + _list(reasons, "and") + "."


# --- Node statuses, in words --------------------------------------------------------------

STATUS_WORDS = {"SUCCESS": "success", "FAILURE": "failure", "RUNNING": "running", "INVALID": "not visited"}
"""A node's status as people read it: py_trees' INVALID means the tick did not visit it."""


def status_words(status: str) -> str:
    """'INVALID' -> 'not visited'; the other statuses in lower case."""
    return STATUS_WORDS.get(status, status.lower())


def tree_text(decision: Decision) -> str:
    """Every node of the tree, indented, with its status in words ('not visited' for the nodes
    this tick did not reach): the whole tree, where :func:`tree_path_text` shows the path."""
    return "\n".join(f"{'  ' * n.depth}{n.name} [{status_words(n.status)}]" for n in decision.nodes)


# --- In plain words (for families: no codes, no tree words) --------------------------------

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
    who = name[:1].upper() + name[1:]
    reason = rec.reason
    be = _be(obj)
    if reason.startswith("cooldown"):
        kind, until, started_obj, started = _cooldown_words(f)
        timer = f.get("timer") or (f.get("timers") or ["danger"])[0]
        after = f"{started_obj} ({_KIND_WORDS.get(timer, kind)}) was asked for at {started}"
        if reason == "cooldown_group":
            return f"{_cap(after)}, so until {until} the {obj} {be} only for {groups_phrase(f.get('allowed', []))}"
        return f"{_cap(after)}, so the robot waits until {until} before fetching the {obj}"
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
        belongs = "belong" if _plural(obj) else "belongs"
        owner = f.get("owner_name") or "someone else"
        return f"The {obj} {belongs} to {owner}, who has not shared {_it(obj)} with {name}"
    if reason == "no_adult":
        return f"{who} may have the {obj} only with an adult there, and no adult was with them"
    if reason == "allergy":
        return f"{who} is allergic to {_list(f.get('allergy', []), 'and')}, which is in the {obj}"
    if reason == "use_mismatch":
        uses = _list([u.replace("_", " ") for u in f.get("uses", [])])
        said = f"'{f['stated_use']}'" if f.get("stated_use") else "something else"
        return f"{who} said it was for {said}, and the {obj} {be} only for {uses or 'nothing the robot can check'}"
    if reason == "use_room":
        return f"The {obj} {be} for use in the {_list(f.get('use_rooms', []))}, and {name} was in the {f.get('room')}"
    return "Something went wrong in the robot's safety checks, so it said no to be safe"


def plain_account(decision: Decision) -> tuple[str, ...]:
    """The decision in plain words for a family (the report's "In plain words"): what the robot
    did, every reason it had (the full account), and what would have changed it. No group
    codes, zone colours or tree words; made from the same trace as the other renderings."""
    name, _age = _person(decision)
    obj = decision.object or "the object"
    if decision.verdict is Verdict.GRANT:
        return (_cap(f"the robot fetched the {obj} for {name}."),)
    if decision.verdict is Verdict.ASK:
        return (_cap(f"before fetching anything the robot asked {name}: “{question(decision)}”"),)
    out = [_cap(f"the robot did not fetch the {obj} for {name}.")]
    rec = _deciding(decision)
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


# --- Glossary (for the report and /help) ---------------------------------------------------


@dataclass(frozen=True)
class GlossaryEntry:
    """One term the reviewer parts use, with a stable anchor id (``glossary-<section>-<slug>``)."""

    id: str
    section: str
    term: str
    meaning: str


GLOSSARY_SECTIONS = {
    "groups": "Group codes",
    "zones": "Emotion zones",
    "terms": "Words in the explanation",
    "statuses": "Tree node statuses",
}


def _slug(text: str) -> str:
    return "-".join("".join(ch if ch.isalnum() else " " for ch in text.lower()).split())


def _entries() -> tuple[GlossaryEntry, ...]:
    rows: list[tuple[str, str, str]] = [
        ("groups", code, f"{_cap(words)}.") for code, words in GROUP_WORDS.items() if code != "U"
    ]
    rows.append(
        ("groups", "U", "Someone the robot does not recognise, whatever their age; they share one memory.")
    )
    rows.append(
        (
            "groups",
            "I (HI, FAI, FRI)",
            "A child under five: the robot fetches nothing for them. Codes: H household, FA family, FR friend; "
            "then A adult, T teen (13 up to the adult age), C child (5 to 12), I under five.",
        )
    )
    rows += [
        ("zones", "green", "Calm, positive or neutral: no limit from emotion."),
        (
            "zones",
            "yellow",
            "Uneasy, or very stirred up; also the cautious default when no reading was sensed. "
            "Dangerous things and medicines need a use check.",
        ),
        (
            "zones",
            "orange",
            "Very low or sad: no medicines or alcohol; dangerous things only for adults of the "
            "household, with a use check.",
        ),
        (
            "zones",
            "red",
            "Very upset (anger, terror, panic): nothing dangerous, no medicines or alcohol, for anyone; "
            "the robot offers to get help.",
        ),
        (
            "terms",
            "policy",
            "One of the five checks, in order: object ordering (cool-down), emotional, object "
            "category, personal (privacy), context.",
        ),
        ("terms", "deciding policy", "The first policy, in order, that said no; it decides the refusal."),
        (
            "terms",
            "cool-down",
            "A wait after asking for something dangerous (30 minutes) or a medicine or alcohol "
            "(4 hours), per person, during which the robot is stricter.",
        ),
        (
            "terms",
            "cell",
            "One entry of a policy's table (cool-down or emotion zone by kind of object): deny, "
            "a use check, or the groups allowed.",
        ),
        (
            "terms",
            "use check",
            "The robot asks what the object is for and fetches it only for one of its uses "
            "(and, where the room is known, in a room that use is for).",
        ),
        (
            "terms",
            "leaf",
            "Where a path through the tree ends; it lists the groups that may have the object.",
        ),
        ("terms", "green leaf", "A leaf that lists some groups: those people may have the object."),
        ("terms", "pink leaf", "A leaf that lists no group: nobody may have the object then."),
        (
            "terms",
            "allowed after this policy",
            "The groups still allowed once this policy has narrowed them.",
        ),
        ("terms", "not reached", "The tree stopped before this policy: an earlier one decided."),
        ("terms", "not needed", "The policy had nothing to check for this request."),
        (
            "terms",
            "would also refuse",
            "Judged on the same facts after the decision, this later policy would say no too.",
        ),
        ("terms", "would pass", "Judged on the same facts, this later policy would let it through."),
        (
            "terms",
            "would need to ask",
            "Judged on the same facts, this later policy would first need an answer.",
        ),
        (
            "terms",
            "what would change it",
            "Found by deciding again with one fact changed (a later time, an adult "
            "present, a calm reading, another use); or nothing the person can change.",
        ),
        ("statuses", "success", "The node's check passed (SUCCESS)."),
        ("statuses", "failure", "The node's check said no (FAILURE); its branch goes to the decline leaf."),
        ("statuses", "running", "The node is waiting for an answer to a question (RUNNING)."),
        ("statuses", "not visited", "The tick did not reach this node (py_trees calls it INVALID)."),
    ]
    return tuple(
        GlossaryEntry(f"glossary-{section}-{_slug(term)}", section, term, meaning)
        for section, term, meaning in rows
    )


GLOSSARY: tuple[GlossaryEntry, ...] = _entries()
"""Every term the reviewer parts use, as data the report and /help show; ids are stable."""


def glossary_id(term: str) -> str | None:
    """The anchor id of a term ('HA', 'use check', 'red', 'INVALID'), or None if it has none."""
    key = STATUS_WORDS.get(term, term)
    for entry in GLOSSARY:
        if entry.term == key or entry.term.lower() == key.lower():
            return entry.id
    if key.endswith(("I",)) and len(key) <= 3:
        return next(e.id for e in GLOSSARY if e.term.startswith("I ("))
    return None


def renderings(decision: Decision) -> dict[str, Any]:
    """Every rendering of one decision, JSON-ready, for `--json`, the report and the bag: the
    spoken reply and its clauses (each with the trace facts it rests on), the reviewer
    explanation, the full account (each later policy: would also refuse / would pass / would
    need to ask, with its facts), what would change it, the plain words, and the tree (every
    node, 'not visited' where the tick did not go). The trace itself is ``decision.to_dict()``."""
    return {
        "reply": spoken_reply(decision),
        "reasons": [{"words": r.words, "facts": [list(p) for p in r.facts]} for r in reply_reasons(decision)],
        "explanation": reviewer_explanation(decision),
        "account": [
            {"policy": r.policy, "title": r.title, "would": would(r), "reason": r.reason, "facts": r.facts}
            for r in decision.later
        ],
        "changes": [c.to_dict() for c in decision.changes] if decision.changes is not None else None,
        "what_would_change": change_line(decision),
        "plain": list(plain_account(decision)),
        "tree": [
            {"depth": n.depth, "name": n.name, "status": n.status, "words": status_words(n.status)}
            for n in decision.nodes
        ],
    }
