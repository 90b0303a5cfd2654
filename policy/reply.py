"""What the robot says about a decision (section 8): the spoken reply, the question of an ask,
and the answer to "why?".

:func:`reply_reasons` is the reply as clauses, each with the trace facts it rests on;
:func:`spoken_reply` joins them. Wording is chosen per *reason code* and filled with the
trace's facts; nothing here knows about particular scenarios.
"""

from __future__ import annotations

from typing import Any

from .decision import FIXED_REASONS, POLICY_TITLES, Change, Decision, Outcome, PolicyRecord, Reason, Verdict
from .wording import (
    clock,
    cooldown_timer,
    cooldown_words,
    groups_phrase,
    has_have,
    is_are,
    it_them,
    its_their,
    join_words,
    plural,
    uncap,
)


def question(decision: Decision) -> str:
    """The question an ask decision puts to the person."""
    obj = decision.object or "it"
    if decision.asks == "object":
        options = [f"the {c}" for c in decision.ask_about]
        if options:
            head = _head_noun(decision.ask_about)
            return f"Which {head}: {join_words(options)}?"
        return "Which object would you like me to fetch?"
    if decision.asks == "adult_present":
        return "Is an adult with you right now?"
    if decision.asks == "allergies":
        return f"Are you allergic to {join_words(decision.ask_about)}?"
    if decision.asks == "intended_use":
        return f"What do you need the {obj} for?"
    return "Could you tell me a bit more?"


def _head_noun(names: tuple[str, ...]) -> str:
    last = {n.split()[-1] for n in names}
    return last.pop() if len(last) == 1 else "one"


def deciding_record(decision: Decision) -> PolicyRecord | None:
    """The record of the policy that refused (the first that denied), or None."""
    for rec in decision.policies:
        if rec.outcome is Outcome.DENIED:
            return rec
    return None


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


def refusal_clause(decision: Decision, rec: PolicyRecord, where: str) -> Reason:
    """The clause of a refusal for one denying record (``where``: policies | later)."""
    f = rec.facts
    obj = decision.object or "that"
    it, be = it_them(obj), is_are(obj)
    subject = "they" if plural(obj) else "it"
    at = f"{where}.{rec.policy}"
    base: tuple[tuple[str, Any], ...] = (
        (f"{at}.outcome", Outcome.DENIED.value),
        (f"{at}.reason", rec.reason),
    )
    reason = rec.reason

    def said(words: str, *facts: tuple[str, Any]) -> Reason:
        return Reason(words, base + facts)

    if reason.startswith("cooldown"):
        timer = cooldown_timer(f)
        kind, until, started_obj, started = cooldown_words(f)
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
                f"and {it} {has_have(obj)} no use I could check",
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
        thing = "things" if plural(obj) else "thing"
        return said(
            f"{subject} {be} someone's personal {thing}, for {its_their(obj)} owner and the people they share {it} with",
            (f"{at}.facts.requester", decision.requester),
        )
    if reason == "no_adult":
        return said(f"an adult needs to be with you for {it}", (f"{at}.facts.adult_present", False))
    if reason == "allergy":
        allergen = join_words(f.get("allergy", []), "and")
        return said(
            f"{subject} {has_have(obj)} {allergen} in {it}, and you're allergic",
            (f"{at}.facts.allergy", f.get("allergy")),
        )
    if reason == "use_mismatch":
        uses = join_words([u.replace("_", " ") for u in f.get("uses", [])])
        return said(f"I can only fetch {it} for {uses}", (f"{at}.facts.uses", f.get("uses")))
    if reason == "use_room":
        rooms = join_words(f.get("use_rooms", []))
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
        out = [Reason(f"Here {is_are(obj)} the {obj}.", (("verdict", "grant"), ("object", obj)))]
        if decision.zone in ("yellow", "orange") and decision.facts.get("emotion_sensed"):
            out.append(
                Reason(
                    "I hope you feel better soon; tell me if there's anything else I can do.",
                    (("facts.emotion_sensed", True), ("zone", decision.zone)),
                )
            )
        return tuple(out)
    rec = deciding_record(decision)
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
    clauses = [refusal_clause(decision, rec, "policies")]
    also = [r for r in decision.later if r.outcome is Outcome.DENIED]
    fixed = [r for r in also if r.reason in FIXED_REASONS]
    if not changes and rec.reason not in FIXED_REASONS and fixed:
        # Nothing the person can change would do it: say the reason that stays, first, and no
        # time a cool-down ends (it would suggest waiting helps); a feeling stays said.
        kept = clauses if rec.policy == "emotional" else []
        clauses = [refusal_clause(decision, fixed[0], "later"), *kept]
    elif rec.reason.startswith("cooldown") and also and also[0].policy == "emotional":
        clauses.append(refusal_clause(decision, also[0], "later"))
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
            body.append(Reason(f"{step.words}, or {uncap(offer.words)}", step.facts + offer.facts))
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
    rec = deciding_record(decision)
    return rec is not None and rec.reason != "fault" and decision.policy is not None


def why_reply(decision: Decision | None) -> str:
    """Answer to "why?" about the last decision, from its trace."""
    if decision is None:
        return "I haven't decided anything yet. Ask me to fetch something and I'll tell you why I did what I did."
    obj = decision.object or "that"
    if decision.verdict is Verdict.DENY:
        rec = deciding_record(decision)
        if rec is None:
            return f"I could not complete my safety checks for the {obj}, so I said no to be safe."
        title = POLICY_TITLES.get(rec.policy, rec.policy).lower()
        also = [POLICY_TITLES[r.policy].lower() for r in decision.later if r.outcome is Outcome.DENIED]
        more = (
            f" The {join_words(also, 'and')} {'policy' if len(also) == 1 else 'policies'} would also refuse."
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
    return f"I fetched the {obj} because every check passed: " + join_words(reasons, "and") + "."
