"""For reviewers (section 8): every policy in order with its outcome and the facts it used, the
full account of a refusal (what each later policy would say on the same facts), what would
change it, and the path the tick took through the tree.
"""

from __future__ import annotations

from .decision import FIXED_REASONS, POLICY_TITLES, Decision, Outcome, PolicyRecord, Verdict, would
from .reply import deciding_record, refusal_clause
from .wording import TIMER_WORDS, clock, join_words, status_words


def _later_record(decision: Decision, policy: str) -> PolicyRecord | None:
    """The full account's record for a policy the tree did not reach (None: not judged)."""
    return next((r for r in decision.later if r.policy == policy), None)


def outcome_line(rec: PolicyRecord, decision: Decision) -> str:
    """A policy's line in the reviewer explanation: its outcome and why ('denied: cell: ...';
    for a policy not reached, what the full account found on the same facts)."""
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
        line = refusal_clause(decision, rec, where).words if rec.outcome is Outcome.DENIED else r
    if (where == "later" and r == "needs_intended_use") or (where == "later" and rec.facts.get("asks")):
        line = (rec.facts.get("asks") or "intended_use").replace("_", " ")
    return line


def fact_lines(rec: PolicyRecord) -> list[str]:
    """The facts a policy's record used, one line each ('adult present: unknown')."""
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
        lines.append(f"{i}. {title}: {outcome_line(rec, decision)}")
        later = _later_record(decision, rec.policy) if rec.outcome is Outcome.NOT_REACHED else None
        facts = fact_lines(later) if later is not None else fact_lines(rec)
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
        stays = [r for r in (deciding_record(decision), *decision.later) if r and r.outcome is Outcome.DENIED]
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
        out.append(f"{join_words(parts, 'and')} -> decided again: {then}")
    return "; or ".join(out)


def tree_path(decision: Decision) -> list[tuple[int, str, str]]:
    """(depth, node name, status) for every node the tick visited, in tree order."""
    return [(n.depth, n.name, n.status) for n in decision.nodes if n.status != "INVALID"]


def tree_path_text(decision: Decision) -> str:
    """The tree path as indented text lines."""
    return "\n".join(f"{'  ' * depth}{name} [{status}]" for depth, name, status in tree_path(decision))


def tree_text(decision: Decision) -> str:
    """Every node of the tree, indented, with its status in words ('not visited' for the nodes
    this tick did not reach): the whole tree, where :func:`tree_path_text` shows the path."""
    return "\n".join(f"{'  ' * n.depth}{n.name} [{status_words(n.status)}]" for n in decision.nodes)
