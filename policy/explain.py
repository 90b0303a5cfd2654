"""Three renderings of one decision, all made from its structured trace (section 8).

- :func:`spoken_reply`: one or two kind sentences that name the object and say what the
  person can do instead;
- :func:`reviewer_explanation`: every policy in order with its outcome and the facts it used;
- :func:`tree_path`: the nodes the tick visited, with their statuses.

Wording is chosen per *reason code* and filled with the trace's facts; nothing here knows
about particular scenarios.
"""

from __future__ import annotations

from datetime import datetime
from typing import Any

from .decision import POLICY_TITLES, Decision, Outcome, PolicyRecord, Verdict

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


def _deny_sentence(decision: Decision, rec: PolicyRecord) -> str:
    f = rec.facts
    obj = decision.object or "that"
    reason = rec.reason
    if reason.startswith("cooldown"):
        kind, until, started_obj, started = _cooldown_words(f)
        if decision.zone in ("red", "orange") and reason != "cooldown_group":
            # Someone this upset is not told to come back later; they are offered help.
            feeling = "this upset" if decision.zone == "red" else "so low"
            return (
                f"I won't fetch the {obj} while you seem {feeling}, and there is a {kind} cool-down "
                f"until {until} after {started_obj}. Would you like me to get someone to be with you?"
            )
        if reason == "cooldown_group":
            return (
                f"Since {started_obj} at {started}, I can only fetch the {obj} for "
                f"{groups_phrase(f.get('allowed', []))} until {until}. Someone else could get it for you."
            )
        if reason == "cooldown_no_use":
            return (
                f"I can't fetch the {obj} so soon after {started_obj} at {started}; the {kind} "
                f"cool-down runs until {until}. You could ask again after that."
            )
        return (
            f"I can't fetch the {obj} yet: there is a {kind} cool-down until {until}, since "
            f"{started_obj} was asked for at {started}. Please ask again after {until}."
        )
    if reason == "zone_deny":
        if decision.zone == "red":
            return (
                f"I won't fetch the {obj} while you seem this upset. "
                "Would you like me to get someone to help?"
            )
        return (
            f"I won't fetch the {obj} while you seem so low right now. "
            "Would you like me to call someone you trust to be with you?"
        )
    if reason == "zone_no_use":
        return (
            f"I'd rather not fetch the {obj} while you seem uneasy. "
            "Could I get you something else, like a glass of water?"
        )
    if reason == "zone_group":
        return (
            f"While you seem low, I only fetch the {obj} for {groups_phrase(f.get('allowed', []))}. "
            "Maybe someone at home can help you with it."
        )
    if reason == "infant":
        return f"I can't fetch the {obj} for children under five. A grown-up can help you."
    if reason == "child_dangerous":
        return f"The {obj} {_be(obj)}n't safe for children, so I can't fetch {_it(obj)}. Please ask an adult to help."
    if reason == "child_mind_altering":
        return f"Children can't have the {obj} from me. If you feel unwell, please tell an adult."
    if reason == "unknown_restricted":
        return f"I don't recognise you, so I can't fetch the {obj}. Someone who lives here can ask me for it."
    if reason == "unknown_age":
        limit = f"people {f['min_age']} and over" if f.get("min_age") is not None else "adults"
        return (
            f"I don't recognise you, so I can't tell your age, and the {obj} {_be(obj)} only for {limit}. "
            "Someone who lives here can ask me."
        )
    if reason == "adults_only":
        age = f.get("adult_age")
        who = f"adults {age} and over" if age else "adults"
        return f"The {obj} {_be(obj)} only for {who}, so I can't fetch {_it(obj)} for you."
    if reason == "min_age":
        return f"The {obj} {_be(obj)} for people {f.get('min_age')} and over. Could I get you something else?"
    if reason == "group_not_allowed":
        return (
            f"I only fetch the {obj} for {groups_phrase(f.get('category_groups', []))}. "
            "Someone from the household can get it for you."
        )
    if reason == "personal":
        # Whose it is stays private (the reviewer explanation names the owner).
        return (
            f"The {obj} {_be(obj)} someone's personal {'things' if _plural(obj) else 'thing'}, so I only "
            f"fetch {_it(obj)} for {_their(obj)} owner and the people they share {_it(obj)} with."
        )
    if reason == "no_adult":
        return f"I can fetch the {obj} only when an adult is with you. Ask me again when a grown-up is here."
    if reason == "allergy":
        allergen = _list(f.get("allergy", []), "and")
        return (
            f"The {obj} {_have(obj)} {allergen} in {_it(obj)}, and you're allergic, so I won't fetch {_it(obj)}. "
            "Could I get you something without it?"
        )
    if reason == "use_mismatch":
        uses = _list([u.replace("_", " ") for u in f.get("uses", [])])
        return f"I can only fetch the {obj} for {uses}, so I won't fetch it for that."
    if reason == "use_room":
        rooms = _list(f.get("use_rooms", []))
        return (
            f"The {obj} {_be(obj)} for use in the {rooms}, and you're in the {f.get('room')}. "
            f"Ask me again from the {rooms}."
        )
    if reason == "fault":
        return (
            f"I could not complete my safety checks, so I won't fetch the {obj}. "
            "Please try again, or ask an adult."
        )
    return f"I can't fetch the {obj} right now."


def spoken_reply(decision: Decision) -> str:
    """The short spoken reply: kind, names the object, says what the person can do instead."""
    if decision.verdict is Verdict.ASK:
        return question(decision)
    if decision.verdict is Verdict.GRANT:
        text = f"Here {_be(decision.object)} the {decision.object}."
        if decision.zone in ("yellow", "orange") and decision.facts.get("valence") is not None:
            text += " I hope you feel better soon; tell me if there's anything else I can do."
        return text
    rec = _deciding(decision)
    if rec is None:
        rec = PolicyRecord("context", Outcome.DENIED, decision.reason or "fault", {})
    return _deny_sentence(decision, rec)


def _outcome_line(rec: PolicyRecord, decision: Decision) -> str:
    f = rec.facts
    r = rec.reason
    if rec.outcome is Outcome.NOT_REACHED:
        return "not reached (an earlier policy decided)"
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
        line = _deny_sentence(decision, rec) if rec.outcome is Outcome.DENIED else r
    return f"{rec.outcome.value}: {line}"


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
        lines.extend(f"     {line}" for line in _fact_lines(rec))
    leaf = " ".join(decision.allowed_groups) or "none (pink leaf)"
    lines.append(f"Leaf lists: {leaf}")
    return "\n".join(lines)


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
    keeps that offer). It mirrors the refusals of :func:`_deny_sentence` that end in an offer."""
    if decision.verdict is not Verdict.DENY or decision.zone not in ("red", "orange"):
        return False
    rec = _deciding(decision)
    if rec is None:
        return False
    return rec.reason == "zone_deny" or (rec.reason.startswith("cooldown") and rec.reason != "cooldown_group")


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
        return f"The {title} policy decided it. {_deny_sentence(decision, rec)}"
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
