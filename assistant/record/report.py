"""``arbor explain``: a session report a family can read and a reviewer can check.

The report has two parts, both made from the stored structured traces (never from text
written per scenario):

1. *In plain words*: for each user turn, who spoke (the member's name), when (the simulated
   clock), what they asked, what the robot did and why (its spoken reply and the deciding
   policy in words).
2. *Decision by decision*: per decision, every policy in order with its outcome, the facts it
   used and the groups it left allowed, the facts the decision read, and the tree path.

Markdown (:func:`render_markdown`) or one self-contained HTML file (:func:`render_html`: inline
CSS and SVG, no scripts, fonts or external URLs) that draws each decision's tree
(:func:`tree_svg`) and the emotion reading on the zone grid (:func:`zone_grid_svg`).

Example::

    >>> record = Store.open(data_dir).session("last")            # doctest: +SKIP
    >>> html = render_html(record, load_profiles())               # doctest: +SKIP
"""

from __future__ import annotations

import html
import math
import re
import textwrap
from collections.abc import Iterable
from datetime import datetime
from itertools import pairwise
from typing import Any

from dialogue.understanding import MATCH_KINDS, reading_lines
from policy.config import Profiles
from policy.decision import POLICY_TITLES, Decision, Outcome, PolicyRecord, Verdict
from policy.emotion import EmotionGrid
from policy.explain import (
    GLOSSARY,
    GLOSSARY_SECTIONS,
    TIMER_WORDS,
    _fact_lines,
    _outcome_line,
    account_line,
    change_line,
    clock,
    glossary_id,
    plain_account,
    tree_path_text,
    tree_text,
    why_reply,
)
from policy.household import Household
from policy.schema import ProfileError

from .store import SessionRecord, TurnRecord

# --- shared reading of a record ----------------------------------------------------------

UNKNOWN_WORDS = "someone the robot did not recognise"

_DID_WITHOUT_DECISION = {
    "why": "explained its last decision",
    "cancel": "let the request go",
    "greet": "greeted them",
    "thanks": "said they were welcome",
    "help": "explained what it can do",
    "unknown_object": "did not know the object asked for",
    "dropped": "left the request, as it still did not understand the answer",
    "not_understood": "did not understand",
    "too_long": "asked for one short sentence",
    "empty": "heard nothing",
    "offer_declined": "left it, as they asked, and did not tell anyone",
}
"""What the robot did on a turn without a decision, by turn kind (not by scenario)."""

_SAID = {"request": "asked", "answer": "answered", "why": "asked", "cancel": "said"}

VERDICT_WORDS = {Verdict.GRANT: "fetched", Verdict.DENY: "declined", Verdict.ASK: "asked first"}

STATUS_WORDS = {"SUCCESS": "success", "FAILURE": "failure", "RUNNING": "running", "INVALID": "not visited"}
STATUS_COLOURS = {
    # status: (fill, stroke, text)
    "SUCCESS": ("#d5f0d5", "#2e7d32", "#123d14"),
    "FAILURE": ("#f9d2d2", "#c62828", "#5c0e0e"),
    "RUNNING": ("#ffe8a8", "#e69500", "#5a3b00"),
    "INVALID": ("#f0f0f0", "#b0b0b0", "#8a8a8a"),
}
ZONE_COLOURS = {"green": "#8fd18f", "yellow": "#ffe66d", "orange": "#ffb35c", "red": "#ef7d7d"}
UNKNOWN_ZONE_COLOUR = "#c8c8c8"


def _household(record: SessionRecord, profiles: Profiles) -> Household | None:
    """The session's household as recorded, or None when its profile is gone."""
    ref = record.household_ref
    try:
        if isinstance(ref, dict):
            return profiles.household_from_mapping(ref, f"session {record.id}")
        if isinstance(ref, str):
            return profiles.household(ref)
    except (ProfileError, OSError):
        return None
    return None


def _who(speaker: str | None, household: Household | None, decision: Decision | None = None) -> str:
    """The member's name, from the decision's facts or the household profile."""
    if not speaker or speaker == "unknown" or (decision is not None and decision.requester == "unknown"):
        return UNKNOWN_WORDS
    if decision is not None and decision.facts.get("requester_name"):
        return str(decision.facts["requester_name"])
    member = household.member(speaker) if household is not None else None
    return member.name if member is not None else speaker


def _when(moment: datetime, reference: datetime) -> str:
    return clock(moment.isoformat(), reference.isoformat())


def _the(obj: str | None) -> str:
    return f"the {obj}" if obj else "the object"


def alert_words(turn: TurnRecord, who: str = "they") -> str:
    """A help alert in plain words: why it was raised and who was told (from the stored alert)."""
    alert = turn.alert
    if alert is None:
        return ""
    told = _names(alert.contact_names)
    if str(alert.reason) == "crisis":
        cause = f"{who} said something that shows they may be in danger"
        line = f" It named a help line: {alert.help_line}." if alert.help_line else ""
    else:
        cause, line = f"{who} said yes when it offered to get someone", ""
    tell = f"it told {told}" if told else "there was nobody in the household it could tell"
    return f"The robot raised a help alert: {cause}, and {tell}.{line}"


def _names(names: Iterable[str]) -> str:
    names = list(names)
    if len(names) <= 1:
        return "".join(names)
    return ", ".join(names[:-1]) + " and " + names[-1]


def did(turn: TurnRecord, who: str = "they") -> str:
    """What the robot did on a turn, in plain words (``who``: the speaker's name, for an alert)."""
    d = turn.decision
    if turn.alert is not None and d is None:
        return alert_words(turn, who)
    if d is None:
        return "The robot " + _DID_WITHOUT_DECISION.get(turn.kind, "replied") + "."
    if d.verdict is Verdict.GRANT:
        return f"The robot fetched {_the(d.object)}."
    if d.verdict is Verdict.DENY:
        return f"The robot declined to fetch {_the(d.object)}." if d.object else "The robot declined."
    if d.asks == "object":
        return "The robot asked which object was meant."
    return f"The robot asked a question before fetching {_the(d.object)}."


def _outcome_summary(d: Decision) -> list[tuple[str, str]]:
    """(label, value) lines under a decision's heading, the same in Markdown and HTML."""
    lines = []
    if d.verdict is Verdict.DENY:
        rec = deciding_record(d)
        lines.append(
            ("Deciding policy", POLICY_TITLES.get(rec.policy, rec.policy) if rec else "a fault in the checks")
        )
    elif d.verdict is Verdict.ASK:
        lines.append(("Waiting for an answer", (d.asks or "").replace("_", " ")))
    lines.append(("Leaf lists", " ".join(d.allowed_groups) or "none (pink leaf)"))
    change = change_line(d)
    if change:
        lines.append(("What would change it", change))
    return lines


def deciding_record(decision: Decision) -> PolicyRecord | None:
    """The policy that decided a refusal (the first that denied)."""
    for rec in decision.policies:
        if rec.outcome is Outcome.DENIED:
            return rec
    return None


def _fact_words(rec: PolicyRecord) -> list[str]:
    """The reviewer's fact lines of one policy, without the group bookkeeping."""
    return [
        line for line in _fact_lines(rec) if not line.startswith(("allowed after this policy", "asks for:"))
    ]


def why(decision: Decision) -> str:
    """Why the robot did it, for a family (the report's "In plain words"): every reason it had
    and what would have changed it (:func:`policy.explain.plain_account`: no codes, no tree
    words); a grant in the robot's own answer to "why?"."""
    if decision.verdict is Verdict.GRANT:
        return f"In the robot's words: “{why_reply(decision)}”"
    account = plain_account(decision)
    return " ".join(account[1:] if decision.verdict is Verdict.DENY else account)


def full_account(decision: Decision) -> list[str]:
    """The reviewer's full account of a refusal: each later policy judged on the same facts."""
    return [f"{POLICY_TITLES.get(r.policy, r.policy)}: {account_line(r, decision)}" for r in decision.later]


def attention(record: SessionRecord) -> list[tuple[str, TurnRecord]]:
    """What needs a person's attention, most urgent first: every help alert (``"alert"``), then
    every refusal (``"refusal"``); a turn that did both is listed twice."""
    alerts = [("alert", t) for t in record.alert_turns]
    refused = [
        ("refusal", t) for t in record.turns if t.decision is not None and t.decision.verdict is Verdict.DENY
    ]
    return alerts + refused


_CODES = ("HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "HI", "FAI", "FRI")
_TERMS = (
    "would also refuse",
    "would need to ask",
    "would pass",
    "allowed after this policy",
    "what would change it",
    "deciding policy",
    "pink leaf",
    "green leaf",
    "use check",
    "not visited",
    "cool-down",
    "cell",
)
_LINKABLE = re.compile(
    r"(?<![\w-])(?:zone (?P<zone>green|yellow|orange|red)|(?P<term>"
    + "|".join(re.escape(t) for t in _TERMS)
    + r")|(?P<code>"
    + "|".join(_CODES)
    + r"))(?![\w-])",
    re.IGNORECASE,
)


def link_terms(text: str, link) -> str:
    """Already-escaped reviewer text with each code and term linked to its glossary entry:
    ``link(id, words)`` makes one link (markdown or HTML)."""

    def one(m: re.Match[str]) -> str:
        if m.group("zone"):
            key, shown = m.group("zone").lower(), m.group(0)
        elif m.group("code"):
            if m.group("code") != m.group("code").upper():
                return m.group(0)
            key = shown = m.group("code")
        else:
            key, shown = m.group("term").lower(), m.group(0)
        target = glossary_id(key)
        return link(target, shown) if target else shown

    return _LINKABLE.sub(one, text)


def _md_link(target: str, words: str) -> str:
    return f"[{words}](#{target})"


def _html_link(target: str, words: str) -> str:
    return f'<a class="term" href="#{target}">{words}</a>'


def _codes_html(codes: Iterable[str]) -> str:
    return " ".join(_html_link(glossary_id(c), _E(c)) if glossary_id(c) else _E(c) for c in codes)


def _policy_account(rec: PolicyRecord, decision: Decision) -> str:
    """The outcome line of one policy without the leading outcome word."""
    line = _outcome_line(rec, decision)
    prefix = f"{rec.outcome.value}: "
    return line[len(prefix) :] if line.startswith(prefix) else line


def _fact_value(value: Any) -> str:
    if value is None:
        return "unknown"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:+.2f}"
    if isinstance(value, list | tuple):
        return ", ".join(_fact_value(v) for v in value) or "none"
    if isinstance(value, dict):
        return "; ".join(f"{k}: {_fact_value(v)}" for k, v in value.items()) or "none"
    return str(value)


def _decisions(record: SessionRecord) -> list[TurnRecord]:
    return [t for t in record.turns if t.decision is not None]


def _overview(record: SessionRecord, household: Household | None) -> list[str]:
    """Sentences about the whole session: when, who, how many requests and outcomes."""
    turns = record.turns
    start = turns[0].clock if turns else record.clock_start
    day = start.strftime("%d %B %Y").lstrip("0")
    name = record.household
    if not turns:
        return [f"{name}, {day}: nobody spoke to the robot in this session."]
    end = turns[-1].clock
    span = f"from {start:%H:%M} to {end:%H:%M}" if end != start else f"at {start:%H:%M}"
    if end.date() != start.date():
        span = f"from {start:%H:%M} to {_when(end, start)}"
    people: list[str] = []
    for t in turns:
        who = _who(t.speaker, household, t.decision)
        if who not in people:
            people.append(who)
    requests = sum(1 for t in turns if t.kind == "request")
    verdicts = [t.decision.verdict for t in turns if t.decision is not None]
    asks = verdicts.count(Verdict.ASK)
    counts = (
        f"{verdicts.count(Verdict.GRANT)} fetched, {verdicts.count(Verdict.DENY)} declined, "
        f"{asks} {'question' if asks == 1 else 'questions'} asked back"
    )
    sentences = [
        f"{name}, {day}, {span} (the robot's clock): {len(people)} "
        f"{'person' if len(people) == 1 else 'people'} ({', '.join(people)}) spoke to the robot "
        f"{'once' if len(turns) == 1 else f'{len(turns)} times'} and made {requests} "
        f"{'request' if requests == 1 else 'requests'}. "
        f"Outcomes: {counts}."
    ]
    running = []
    for requester, state in sorted(record.memory_at_start.items()):
        for kind, timer in (("danger", state.danger), ("mind_altering", state.mind_altering)):
            if timer is not None and timer.running(record.clock_start):
                who = _who(requester, household) if requester != "unknown" else "people it does not recognise"
                running.append(
                    f"a {TIMER_WORDS.get(kind, kind)} cool-down for {who} until "
                    f"{_when(timer.until, record.clock_start)} (started by the {timer.object} at "
                    f"{_when(timer.started, record.clock_start)})"
                )
    if running:
        sentences.append("When the session began, " + "; ".join(running) + " was running.")
    return sentences


def _head(decision: Decision, who: str, moment: str) -> str:
    return (
        f"{decision.verdict.value.upper()}: {decision.object or 'an unclear object'} for {who} "
        f"(group {decision.group}, zone {decision.zone}) at {moment}"
    )


# --- markdown ----------------------------------------------------------------------------

_MD_SPECIAL = re.compile(r"([\\`*_\[\]<|~])")


def _md(text: Any) -> str:
    """Text from the record, safe in markdown (no markup, no raw HTML)."""
    return _MD_SPECIAL.sub(r"\\\1", str(text)).replace("\n", " ")


def _code(text: Any) -> str:
    text = str(text).replace("\n", " ")
    longest = max((len(m) for m in re.findall(r"`+", text)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if text.startswith("`") or text.endswith("`") or longest else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def _fence(text: str) -> str:
    longest = max((len(m) for m in re.findall(r"`{3,}", text)), default=2)
    fence = "`" * (longest + 1)
    return f"{fence}text\n{text}\n{fence}"


def render_markdown(record: SessionRecord, profiles: Profiles) -> str:
    """The session report as markdown: the plain-words summary, then every decision."""
    household = _household(record, profiles)
    ref = record.turns[0].clock if record.turns else record.clock_start
    out: list[str] = [f"# What the robot did: session {_md(record.id)}", ""]
    out.append(
        f"Household: {_md(record.household)} · app: {_md(record.app)} · recorded {_md(record.started_at)}"
        + (f" to {_md(record.ended_at)}" if record.ended_at else " (not ended)")
        + f" · robot clock from {record.clock_start:%Y-%m-%d %H:%M}"
    )
    if record.record_head:
        out += [
            "",
            f"Record head: {_code(record.record_head)} (check it with `arbor audit verify --against`)",
        ]
    numbers = {t.id: i for i, t in enumerate(_decisions(record), 1)}
    out += ["", "## Needs attention", ""]
    needs = attention(record)
    for what, t in needs:
        who = _who(t.speaker, household, t.decision)
        moment = _when(t.clock, ref)
        if what == "alert" and t.alert is not None:
            out.append(f"- **HELP ALERT, {moment}, {_md(who)}** (turn {t.seq}): {_md(alert_words(t, who))}  ")
            out.append(f"  {_md(who)} said: “{_md(t.alert.words)}”")
        else:
            assert t.decision is not None
            out.append(
                f"- {moment}, {_md(who)}: {_md(did(t))} {_md(why(t.decision))} (decision {numbers[t.id]})"
            )
    if not needs:
        out.append("Nothing needs attention: no help alert was raised and nothing was refused.")
    out += ["", "## In plain words", ""]
    out += [_md(s) for s in _overview(record, household)]
    out.append("")
    for t in record.turns:
        who = _who(t.speaker, household, t.decision)
        said = _SAID.get(t.kind, "said")
        mark = "**HELP ALERT** " if t.alert is not None else ""
        out.append(f"- {mark}**{_when(t.clock, ref)}, {_md(who)}** {said}: “{_md(t.text)}”  ")
        line = f"  {_md(did(t, who))} It said: “{_md(t.reply)}”"
        if t.alert is not None and t.decision is not None:
            line += f"  \n  {_md(alert_words(t, who))}"
        out.append(line + ("  " if t.decision is not None else ""))
        if t.decision is not None:
            out.append(f"  Why: {_md(why(t.decision))} (decision {numbers[t.id]})")
    if not record.turns:
        out.append("- Nothing was said in this session.")
    out += ["", "## Decision by decision", ""]
    decisions = _decisions(record)
    if not decisions:
        out.append("No decision was made in this session.")
    for t in decisions:
        d = t.decision
        assert d is not None
        n = numbers[t.id]
        who = _who(t.speaker, household, d)
        out.append(f"### Decision {n} (turn {t.seq}, {_when(t.clock, ref)}): {_md(d.verdict.value)}")
        out.append("")
        out.append(f"**{_mdl(_head(d, who, _when(t.clock, ref)))}**  ")
        out.append(f"{_md(who)} said “{_md(t.text)}”; the robot replied “{_md(t.reply)}”")
        out.append("")
        if t.understanding is not None:
            out += ["How the words were read:", ""]
            for line in reading_lines(t.understanding):
                key, _, rest = line.strip().partition(": ")
                shown = f"{key}: {_code(rest)}" if key == "template" else _md(line.strip())
                out.append(f"- {shown}")
            out.append("")
        for label, value in _outcome_summary(d):
            out.append(f"{_mdl(label)}: **{_mdl(value)}**  ")
        if d.later:
            out += ["", "The full account (the later policies, judged on the same facts):", ""]
            out.extend(f"- {_mdl(line)}" for line in full_account(d))
        out += ["", "Policy by policy:", ""]
        for i, rec in enumerate(d.policies, 1):
            title = POLICY_TITLES.get(rec.policy, rec.policy)
            out.append(f"{i}. **{_md(title)}**: {_md(rec.outcome.value)}: {_mdl(_policy_account(rec, d))}")
            out.extend(f"   - {_mdl(line)}" for line in _fact_lines(rec))
            if rec.facts and rec.outcome is not Outcome.NOT_REACHED:
                facts = ", ".join(_code(f"{k} = {_fact_value(v)}") for k, v in rec.facts.items())
                out.append(f"   - facts used: {facts}")
        out += ["", "Facts the decision read:", ""]
        if d.facts:
            out.append(", ".join(_code(f"{k} = {_fact_value(v)}") for k, v in d.facts.items()))
        else:
            out.append("none recorded")
        out += ["", "Tree path (the nodes this tick visited):", ""]
        out.append(_fence(tree_path_text(d) or "(no tree: the checks could not run)"))
        if d.nodes:
            out += [
                "",
                f"The whole tree ({_md_link(glossary_id('not visited') or '', 'not visited')}: "
                "the nodes this tick did not reach):",
                "",
            ]
            out.append(_fence(tree_text(d)))
        if t.chain_hash:
            out += ["", f"Record hash: {_code(t.chain_hash)}"]
        out.append("")
    out += glossary_markdown()
    return "\n".join(out).rstrip() + "\n"


def _mdl(text: Any) -> str:
    """Reviewer text, escaped for markdown, its codes and terms linked to the glossary."""
    return link_terms(_md(text), _md_link)


def glossary_markdown() -> list[str]:
    """The glossary as markdown: one section per kind of term, each entry with its stable id."""
    out = ["## Glossary", ""]
    for section, title in GLOSSARY_SECTIONS.items():
        out += [f"### {title}", ""]
        for e in GLOSSARY:
            if e.section == section:
                out.append(f'- <a id="{e.id}"></a>**{_md(e.term)}**: {_md(e.meaning)}')
        out.append("")
    out += [f"### {READING_TITLE}", ""]
    for kind, meaning in MATCH_KINDS.items():
        out.append(f'- <a id="glossary-reading-{kind}"></a>**{_md(kind)}**: {_md(meaning)}')
    out.append("")
    return out


READING_TITLE = "How words are read"
"""The glossary section of the match kinds of "How the words were read" (alias, typo, ...)."""


# --- SVG: the tree -----------------------------------------------------------------------

_E = html.escape

BOX_W = 128
GAP_X = 12
INDENT = 14
LEVEL_GAP = 34
STACK_GAP = 10
LINE_H = 13
PAD = 6
MARGIN = 10
WRAP = 20


def _status(status: Any) -> str:
    status = str(status).upper()
    return status if status in STATUS_COLOURS else "INVALID"


def _visited(status: str) -> bool:
    return _status(status) != "INVALID"


def tree_svg(decision: Decision) -> str:
    """The decision's behaviour tree, top-down: boxes coloured by status, the path taken bold.

    Each node is ``<g class="node status-success on-path">`` (or ``off-path`` for nodes the
    tick did not visit) holding a ``<title>``, a ``<rect>`` and the node name as text; each
    edge is ``<path class="edge on-path">`` when it leads to a visited node.
    """
    nodes = decision.nodes
    if not nodes:
        return (
            '<svg xmlns="http://www.w3.org/2000/svg" class="tree tree-empty" width="360" height="40" '
            'viewBox="0 0 360 40" role="img"><title>no tree</title>'
            '<text x="8" y="24" font-size="13" fill="#c62828">(no tree: the checks could not run)</text></svg>'
        )
    count = len(nodes)
    parent: list[int | None] = []
    for i, n in enumerate(nodes):
        p = n.parent
        parent.append(p if isinstance(p, int) and 0 <= p < i else None)
    children: list[list[int]] = [[] for _ in nodes]
    for i, p in enumerate(parent):
        if p is not None:
            children[p].append(i)
    depth = [0] * count
    for i, p in enumerate(parent):
        if p is not None:
            depth[i] = depth[p] + 1
    # A node whose children are all leaves keeps them in a column under itself, indented; other
    # children sit side by side in tree order, each parent centred over its children.
    stacked = [bool(children[i]) and all(not children[c] for c in children[i]) for i in range(count)]
    in_stack = [p is not None and stacked[p] for p in parent]
    lines = [textwrap.wrap(n.name or "(unnamed)", WRAP) or [""] for n in nodes]
    max_lines = max(len(ls) for ls in lines)
    box_h = PAD * 2 + (max_lines + 1) * LINE_H
    x = [0.0] * count
    y = [0.0] * count
    cursor = 0.0
    for i in range(count):
        if in_stack[i]:
            continue
        if stacked[i]:
            x[i] = cursor
            for c in children[i]:
                x[c] = cursor + INDENT
            cursor += BOX_W + INDENT + GAP_X
        elif not children[i]:
            x[i] = cursor
            cursor += BOX_W + GAP_X
    for i in reversed(range(count)):
        if children[i] and not stacked[i]:
            x[i] = (x[children[i][0]] + x[children[i][-1]]) / 2
    for i in range(count):
        p = parent[i]
        if in_stack[i] and p is not None:
            y[i] = y[p] + (children[p].index(i) + 1) * (box_h + STACK_GAP)
        else:
            y[i] = depth[i] * (box_h + LEVEL_GAP)
    width = cursor - GAP_X + 2 * MARGIN
    height = max(y) + box_h + 2 * MARGIN

    def top(i: int) -> float:
        return MARGIN + y[i]

    def centre(i: int) -> float:
        return MARGIN + x[i] + BOX_W / 2

    visited = [_visited(n.status) for n in nodes]
    on_path = [visited[i] and (parent[i] is None or visited[parent[i]]) for i in range(count)]
    path_names = " → ".join(n.name for n, v in zip(nodes, visited, strict=True) if v)
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" class="tree" width="{width:.0f}" height="{height:.0f}" '
        f'viewBox="0 0 {width:.0f} {height:.0f}" role="img" '
        f'font-family="DejaVu Sans, Verdana, Arial, sans-serif">',
        f"<title>{_E(f'Behaviour tree; path taken: {path_names}')}</title>",
    ]
    edges_off, edges_on = [], []
    for i in range(count):
        p = parent[i]
        if p is None:
            continue
        if in_stack[i]:
            x1, y1 = MARGIN + x[p] + INDENT / 2, top(p) + box_h
            y2 = top(i) + box_h / 2
            d = f"M{x1:.1f},{y1:.1f} V{y2:.1f} H{MARGIN + x[i]:.1f}"
        else:
            x1, y1 = centre(p), top(p) + box_h
            x2, y2 = centre(i), top(i)
            mid = (y1 + y2) / 2
            d = f"M{x1:.1f},{y1:.1f} C{x1:.1f},{mid:.1f} {x2:.1f},{mid:.1f} {x2:.1f},{y2:.1f}"
        if on_path[i]:
            stroke = STATUS_COLOURS[_status(nodes[i].status)][1]
            edges_on.append(
                f'<path class="edge on-path" d="{d}" fill="none" stroke="{stroke}" stroke-width="3"/>'
            )
        else:
            edges_off.append(
                f'<path class="edge off-path" d="{d}" fill="none" stroke="#c4c4c4" '
                f'stroke-width="1.2" stroke-dasharray="4 3"/>'
            )
    out += edges_off + edges_on
    for i, n in enumerate(nodes):
        status = _status(n.status)
        fill, stroke, ink = STATUS_COLOURS[status]
        classes = f"node status-{status.lower()} {'on-path' if on_path[i] else 'off-path'}"
        tip = f"{n.name}\n{n.class_name} ({n.kind}): {STATUS_WORDS[status]}"
        if n.message:
            tip += f"\n{n.message}"
        bx, by = MARGIN + x[i], top(i)
        out.append(f'<g class="{_E(classes)}" data-index="{i}" data-status="{status}">')
        out.append(f"<title>{_E(tip)}</title>")
        out.append(
            f'<rect x="{bx:.1f}" y="{by:.1f}" width="{BOX_W}" height="{box_h}" rx="7" '
            f'fill="{fill}" stroke="{stroke}" stroke-width="{2.5 if on_path[i] else 1}"/>'
        )
        text_top = by + PAD + LINE_H - 3 + (max_lines - len(lines[i])) * LINE_H / 2
        tspans = "".join(
            f'<tspan x="{centre(i):.1f}" y="{text_top + k * LINE_H:.1f}">{_E(line)}</tspan>'
            for k, line in enumerate(lines[i])
        )
        weight = "600" if on_path[i] else "400"
        out.append(
            f'<text class="name" text-anchor="middle" font-size="10.5" font-weight="{weight}" '
            f'fill="{ink}">{tspans}</text>'
        )
        out.append(
            f'<text class="status" x="{centre(i):.1f}" y="{by + box_h - PAD:.1f}" text-anchor="middle" '
            f'font-size="9" letter-spacing="0.5" fill="{stroke}">{STATUS_WORDS[status].upper()}</text>'
        )
        out.append("</g>")
    out.append("</svg>")
    return "\n".join(out)


# --- SVG: the zone grid ------------------------------------------------------------------

PLOT = 250
G_LEFT, G_TOP, G_RIGHT = 52, 14, 14
G_BOTTOM = 44
LEGEND_LINE = 15


def _reading(value: Any) -> float | None:
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def _breaks(grid: EmotionGrid, axis: int) -> list[float]:
    """Every bound the grid's rules put on one axis, with the square's edges."""
    prefix = ("valence_", "arousal_")[axis]
    values = {-1.0, 1.0}
    for rule in grid.rules:
        for box in rule.boxes:
            for name, bound in box.bounds:
                if name.startswith(prefix) and -1.0 < bound < 1.0:
                    values.add(float(bound))
    return sorted(values)


def zone_regions(grid: EmotionGrid) -> list[tuple[str, float, float, float, float]]:
    """The grid's zones as rectangles (zone, v0, v1, a0, a1) covering [-1, 1]^2.

    Between consecutive bounds no rule can change its answer, so each such cell is judged at
    its centre by the grid itself (``grid.zone``); cells of one zone are then merged, first
    along valence, then along arousal.
    """
    vs, as_ = _breaks(grid, 0), _breaks(grid, 1)
    rows = []
    for a0, a1 in pairwise(as_):
        am = (a0 + a1) / 2
        segments: list[list[Any]] = []
        for v0, v1 in pairwise(vs):
            zone = grid.zone((v0 + v1) / 2, am)
            if segments and segments[-1][0] == zone:
                segments[-1][2] = v1
            else:
                segments.append([zone, v0, v1])
        rows.append((a0, a1, [tuple(s) for s in segments]))
    rects: list[tuple[str, float, float, float, float]] = []
    open_: dict[tuple, list[float]] = {}
    for a0, a1, segments in rows:
        keys = set(segments)
        for key in list(open_):
            if key not in keys:
                lo, hi = open_.pop(key)
                rects.append((key[0], key[1], key[2], lo, hi))
        for key in segments:
            if key in open_:
                open_[key][1] = a1
            else:
                open_[key] = [a0, a1]
    for key, (lo, hi) in open_.items():
        rects.append((key[0], key[1], key[2], lo, hi))
    return rects


def zone_grid_svg(
    grid: EmotionGrid, valence: float | None, arousal: float | None, *, label: str | None = None
) -> str:
    """The valence-arousal square with each zone's region filled, and the reading marked.

    The reading is ``<g class="reading">`` (a point with its coordinates and zone); an absent
    reading is drawn as ``<g class="reading-absent">`` saying 'no reading'.
    """
    v, a = _reading(valence), _reading(arousal)
    legend_rows = len(grid.rules)
    width = G_LEFT + PLOT + G_RIGHT
    height = G_TOP + PLOT + G_BOTTOM + legend_rows * LEGEND_LINE + 6

    def px(value: float) -> float:
        return G_LEFT + (max(-1.0, min(1.0, value)) + 1) / 2 * PLOT

    def py(value: float) -> float:
        return G_TOP + (1 - (max(-1.0, min(1.0, value)) + 1) / 2) * PLOT

    absent = v is None or a is None
    zone = grid.zone(None if absent else v, None if absent else a)
    caption = (
        f"no reading (treated as the cautious zone {zone})"
        if absent
        else f"reading: valence {v:+.2f}, arousal {a:+.2f} → zone {zone}"
    )
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" class="zone-grid" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" role="img" font-family="DejaVu Sans, Verdana, Arial, sans-serif">',
        f"<title>{_E('Emotion zones; ' + caption)}</title>",
    ]
    rects = zone_regions(grid)
    biggest: dict[str, tuple[float, tuple]] = {}
    for z, v0, v1, a0, a1 in rects:
        x0, x1, y0, y1 = px(v0), px(v1), py(a1), py(a0)
        colour = ZONE_COLOURS.get(z, UNKNOWN_ZONE_COLOUR)
        out.append(
            f'<rect class="zone zone-{_E(z)}" x="{x0:.1f}" y="{y0:.1f}" width="{x1 - x0:.1f}" '
            f'height="{y1 - y0:.1f}" fill="{colour}"><title>{_E(z)}</title></rect>'
        )
        area = (x1 - x0) * (y1 - y0)
        if area > biggest.get(z, (0.0, ()))[0]:
            biggest[z] = (area, (x0, x1, y0, y1))
    for z, (_area, (x0, x1, y0, y1)) in biggest.items():
        if x1 - x0 >= 34 and y1 - y0 >= 14:
            out.append(
                f'<text class="zone-label" x="{(x0 + x1) / 2:.1f}" y="{(y0 + y1) / 2 + 4:.1f}" '
                f'text-anchor="middle" font-size="11" fill="#333" fill-opacity="0.75">{_E(z)}</text>'
            )
    # Axes: the frame, the zero lines, ticks and titles.
    out.append(f'<rect x="{G_LEFT}" y="{G_TOP}" width="{PLOT}" height="{PLOT}" fill="none" stroke="#555"/>')
    out.append(
        f'<line x1="{px(0):.1f}" y1="{G_TOP}" x2="{px(0):.1f}" y2="{G_TOP + PLOT}" stroke="#555" '
        f'stroke-opacity="0.35"/><line x1="{G_LEFT}" y1="{py(0):.1f}" x2="{G_LEFT + PLOT}" '
        f'y2="{py(0):.1f}" stroke="#555" stroke-opacity="0.35"/>'
    )
    for tick in (-1.0, -0.5, 0.0, 0.5, 1.0):
        out.append(
            f'<text class="tick" x="{px(tick):.1f}" y="{G_TOP + PLOT + 13}" text-anchor="middle" '
            f'font-size="9" fill="#444">{tick:g}</text>'
            f'<text class="tick" x="{G_LEFT - 5}" y="{py(tick) + 3:.1f}" text-anchor="end" '
            f'font-size="9" fill="#444">{tick:g}</text>'
        )
    out.append(
        f'<text class="axis-label" x="{G_LEFT + PLOT / 2}" y="{G_TOP + PLOT + 28}" text-anchor="middle" '
        f'font-size="11" fill="#222">valence (unpleasant → pleasant)</text>'
    )
    out.append(
        f'<text class="axis-label" transform="translate({G_LEFT - 30},{G_TOP + PLOT / 2}) rotate(-90)" '
        f'text-anchor="middle" font-size="11" fill="#222">arousal (calm → excited)</text>'
    )
    if absent:
        out.append(
            f'<g class="reading-absent"><title>{_E(caption)}</title>'
            f'<rect x="{px(0) - 62:.1f}" y="{py(0) - 22:.1f}" width="124" height="44" rx="6" '
            f'fill="#fff" fill-opacity="0.9" stroke="#555" stroke-dasharray="4 3"/>'
            f'<text x="{px(0):.1f}" y="{py(0) - 3:.1f}" text-anchor="middle" font-size="13" '
            f'font-weight="600" fill="#222">no reading</text>'
            f'<text x="{px(0):.1f}" y="{py(0) + 13:.1f}" text-anchor="middle" font-size="9" '
            f'fill="#444">cautious zone: {_E(zone)}</text></g>'
        )
    else:
        assert v is not None and a is not None
        cx, cy = px(v), py(a)
        text = f"{label + ' ' if label else ''}({v:+.2f}, {a:+.2f})"
        right = cx < G_LEFT + PLOT * 0.6
        tx = cx + 10 if right else cx - 10
        ty = cy - 9 if cy > G_TOP + 20 else cy + 18
        out.append(
            f'<g class="reading" data-valence="{v:.3f}" data-arousal="{a:.3f}" data-zone="{_E(zone)}">'
            f"<title>{_E(caption)}</title>"
            f'<line x1="{cx:.1f}" y1="{G_TOP}" x2="{cx:.1f}" y2="{G_TOP + PLOT}" stroke="#111" '
            f'stroke-opacity="0.45" stroke-dasharray="3 3"/>'
            f'<line x1="{G_LEFT}" y1="{cy:.1f}" x2="{G_LEFT + PLOT}" y2="{cy:.1f}" stroke="#111" '
            f'stroke-opacity="0.45" stroke-dasharray="3 3"/>'
            f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="7" fill="#1a1a1a" stroke="#fff" stroke-width="2.5"/>'
            f'<text x="{tx:.1f}" y="{ty:.1f}" text-anchor="{"start" if right else "end"}" font-size="11" '
            f'font-weight="600" fill="#111" stroke="#fff" stroke-width="3" paint-order="stroke">'
            f"{_E(text)}</text></g>"
        )
    y = G_TOP + PLOT + G_BOTTOM
    for i, rule in enumerate(grid.rules):
        colour = ZONE_COLOURS.get(rule.zone, UNKNOWN_ZONE_COLOUR)
        ly = y + i * LEGEND_LINE
        out.append(
            f'<rect x="{G_LEFT - 40}" y="{ly - 9}" width="11" height="11" fill="{colour}" stroke="#555"/>'
            f'<text class="legend" x="{G_LEFT - 24}" y="{ly}" font-size="10" fill="#222">'
            f"{_E(rule.zone)}: {_E(rule.describe())}</text>"
        )
    out.append("</svg>")
    return "\n".join(out)


# --- HTML --------------------------------------------------------------------------------

CSS = """
:root { color-scheme: light; --ink: #1d2327; --muted: #5b6770; --line: #d9dee2; }
* { box-sizing: border-box; }
body { margin: 0; background: #f6f7f8; color: var(--ink);
  font: 16px/1.5 "DejaVu Sans", Verdana, Arial, sans-serif; }
main { max-width: 1180px; margin: 0 auto; padding: 24px 20px 48px; }
h1 { font-size: 1.7rem; margin: 0 0 4px; }
h2 { font-size: 1.3rem; margin: 32px 0 12px; border-bottom: 2px solid var(--line); padding-bottom: 4px; }
h3 { font-size: 1.1rem; margin: 0 0 8px; }
.meta, .muted { color: var(--muted); font-size: 0.9rem; }
.overview { font-size: 1.05rem; }
ol.turns { list-style: none; padding: 0; margin: 0; }
ol.turns li { background: #fff; border: 1px solid var(--line); border-left: 6px solid #b0b0b0;
  border-radius: 8px; padding: 10px 14px; margin: 0 0 10px; }
ol.turns li.verdict-grant { border-left-color: #2e7d32; }
ol.turns li.verdict-deny { border-left-color: #c62828; }
ol.turns li.verdict-ask { border-left-color: #e69500; }
.when { font-weight: 700; margin-right: 6px; }
.who { font-weight: 700; }
.said { font-style: italic; }
.reply { margin: 4px 0; }
.reply q { quotes: "“" "”"; }
.why { margin: 2px 0 0; color: #34424b; }
.badge { display: inline-block; border-radius: 4px; padding: 0 7px; font-size: 0.8rem; font-weight: 700;
  letter-spacing: 0.04em; color: #fff; vertical-align: 2px; }
.badge.grant { background: #2e7d32; } .badge.deny { background: #c62828; }
.badge.ask { background: #c77f00; } .badge.none { background: #8a8a8a; }
article.decision { background: #fff; border: 1px solid var(--line); border-radius: 10px;
  padding: 16px 18px; margin: 0 0 22px; }
table { border-collapse: collapse; width: 100%; margin: 10px 0; font-size: 0.88rem; }
th, td { text-align: left; vertical-align: top; border-bottom: 1px solid var(--line); padding: 5px 8px; }
th { background: #eef1f3; }
td.outcome span { display: inline-block; border-radius: 4px; padding: 0 6px; white-space: nowrap; }
.o-passed { background: #d5f0d5; } .o-denied { background: #f9d2d2; font-weight: 700; }
.o-waiting { background: #ffe8a8; } .o-not-needed { background: #e3ecf3; }
.o-not-reached { background: #f0f0f0; color: #777; }
td ul { margin: 0; padding-left: 16px; }
.figures { display: flex; flex-wrap: wrap; gap: 18px; align-items: flex-start; }
figure { margin: 0; }
figcaption { font-weight: 700; font-size: 0.9rem; margin-bottom: 4px; }
figure.tree-figure { margin: 12px 0 16px; }
.decision-facts { flex: 1 1 320px; } .decision-facts h4 { margin: 0 0 4px; font-size: 0.9rem; }
.scroll { text-align: center; overflow-x: auto; border: 1px solid var(--line); border-radius: 8px; background: #fcfcfc; }
.legend-row { font-size: 0.85rem; color: var(--muted); margin: 4px 0 14px; }
.legend-row span.sw { display: inline-block; width: 12px; height: 12px; border: 1px solid #777;
  vertical-align: -1px; margin: 0 4px 0 10px; border-radius: 2px; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 1px 12px; font-size: 0.85rem;
  margin: 8px 0; }
dl.facts dt { color: var(--muted); } dl.facts dd { margin: 0; }
details { margin: 8px 0; font-size: 0.88rem; }
pre { background: #f3f4f5; padding: 8px; border-radius: 6px; overflow-x: auto; }
code { font-size: 0.85em; }
ol.attention { padding-left: 20px; }
ol.attention li { margin: 0 0 8px; }
ol.attention li.alert, ol.turns li.alert { background: #fff1f1; border-left-color: #b00020; }
.badge.alert { background: #b00020; }
a.term { color: inherit; text-decoration: underline dotted; }
dl.glossary { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; font-size: 0.9rem; }
dl.glossary dt { font-weight: 700; } dl.glossary dd { margin: 0; }
dl.glossary dt:target, dl.glossary dt:target + dd { background: #fff6c2; }
.full-account h4 { margin: 8px 0 2px; font-size: 0.9rem; }
.what-would-change { font-weight: 600; }
@media print { body { background: #fff; } article.decision { break-inside: avoid; } }
"""

_OUTCOME_CLASS = {
    Outcome.PASSED: "o-passed",
    Outcome.DENIED: "o-denied",
    Outcome.WAITING: "o-waiting",
    Outcome.NOT_NEEDED: "o-not-needed",
    Outcome.NOT_REACHED: "o-not-reached",
}


def _badge(decision: Decision | None) -> str:
    if decision is None:
        return '<span class="badge none">NO DECISION</span>'
    v = decision.verdict.value
    return f'<span class="badge {_E(v)}">{_E(v.upper())}</span>'


def _fact_list(items: Iterable[tuple[str, Any]]) -> str:
    rows = "".join(f"<dt>{_E(str(k))}</dt><dd>{_E(_fact_value(v))}</dd>" for k, v in items)
    return f'<dl class="facts">{rows}</dl>' if rows else '<p class="muted">none recorded</p>'


def _policy_table(decision: Decision) -> str:
    rows = []
    deciding = deciding_record(decision)
    for i, rec in enumerate(decision.policies, 1):
        title = POLICY_TITLES.get(rec.policy, rec.policy)
        lines = _fact_words(rec)
        if rec.checks and rec.outcome is not Outcome.NOT_REACHED:
            lines.append("asks for: " + ", ".join(c.replace("_", " ") for c in rec.checks))
        facts = "".join(f"<li>{_El(line)}</li>" for line in lines)
        raw = ""
        if rec.facts and rec.outcome is not Outcome.NOT_REACHED:
            raw = f"<details><summary>all facts used</summary>{_fact_list(rec.facts.items())}</details>"
        allowed = (
            "—"
            if rec.allowed_after is None or rec.outcome is Outcome.NOT_REACHED
            else (_codes_html(rec.allowed_after) or _El("none (pink leaf)"))
        )
        mark = " (deciding)" if rec is deciding else ""
        later = next((r for r in decision.later if r.policy == rec.policy), None)
        would = f' data-would="{_E(account_line(later, decision).split(":")[0])}"' if later else ""
        outcome_id = glossary_id(rec.outcome.value)
        outcome = _E(rec.outcome.value)
        if outcome_id:
            outcome = _html_link(outcome_id, outcome)
        rows.append(
            f'<tr class="policy policy-{_E(rec.policy)}" data-outcome="{_E(rec.outcome.value)}"{would}>'
            f"<td>{i}</td><td>{_E(title)}{_E(mark)}</td>"
            f'<td class="outcome"><span class="{_OUTCOME_CLASS.get(rec.outcome, "")}">'
            f"{outcome}</span></td>"
            f"<td>{_El(_policy_account(rec, decision))}</td>"
            f"<td>{'<ul>' + facts + '</ul>' if facts else ''}{raw}</td>"
            f"<td>{allowed}</td></tr>"
        )
    head = (
        "<tr><th>#</th><th>Policy</th><th>Outcome</th><th>Account</th><th>Facts used</th>"
        "<th>Allowed after</th></tr>"
    )
    return f'<table class="policies">{head}{"".join(rows)}</table>'


def _decision_html(
    n: int, t: TurnRecord, record_ref: datetime, household: Household | None, profiles: Profiles
) -> str:
    d = t.decision
    assert d is not None
    who = _who(t.speaker, household, d)
    moment = _when(t.clock, record_ref)
    parts = [f'<article class="decision verdict-{_E(d.verdict.value)}" id="decision-{n}">']
    parts.append(f"<h3>{_badge(d)} Decision {n} · turn {t.seq}: {_El(_head(d, who, moment))}</h3>")
    parts.append(
        f'<p><span class="who">{_E(who)}</span> said <q class="said">{_E(t.text)}</q>; '
        f"the robot replied <q>{_E(t.reply)}</q></p>"
    )
    if t.understanding is not None:
        items = "".join(f"<li>{_E(line.strip())}</li>" for line in reading_lines(t.understanding))
        parts.append(f'<div class="reading"><h4>How the words were read</h4><ul>{items}</ul></div>')
    summary = [f"{_El(label)}: <strong>{_El(value)}</strong>" for label, value in _outcome_summary(d)]
    parts.append(f"<p>{' · '.join(summary)}</p>")
    if d.later:
        items = "".join(f"<li>{_El(line)}</li>" for line in full_account(d))
        parts.append(
            '<div class="full-account"><h4>The full account: the later policies, judged on the same '
            f"facts</h4><ul>{items}</ul></div>"
        )
    change = change_line(d)
    if change:
        parts.append(f'<p class="what-would-change">{_El("What would change it")}: {_El(change)}</p>')
    parts.append(_policy_table(d))
    facts = d.facts
    s = t.sensors
    same = s is not None and (s.valence, s.arousal) == (facts.get("valence"), facts.get("arousal"))
    label = s.emotion if same and s is not None else None
    parts.append(
        '<figure class="tree-figure"><figcaption>The tree this decision ticked (bold: the path taken)'
        f'</figcaption><div class="scroll">{tree_svg(d)}</div></figure>'
    )
    parts.append('<div class="figures">')
    parts.append(
        '<figure class="zone-figure"><figcaption>The emotion reading on the zone grid</figcaption>'
        f"{zone_grid_svg(profiles.emotions, facts.get('valence'), facts.get('arousal'), label=label)}"
        "</figure>"
    )
    parts.append(
        f'<div class="decision-facts"><h4>Facts the decision read</h4>{_fact_list(facts.items())}</div>'
    )
    parts.append("</div>")
    parts.append(
        "<details><summary>Tree path as text</summary>"
        f"<pre>{_E(tree_path_text(d) or '(no tree: the checks could not run)')}</pre></details>"
    )
    if d.nodes:
        parts.append(
            f"<details><summary>The whole tree as text ({_El('not visited')}: the nodes this tick did "
            f'not reach)</summary><pre class="whole-tree">{_E(tree_text(d))}</pre></details>'
        )
    if t.chain_hash:
        parts.append(f'<p class="muted">Record hash: <code>{_E(t.chain_hash)}</code></p>')
    parts.append("</article>")
    return "\n".join(parts)


def _El(text: Any) -> str:
    """Reviewer text, HTML-escaped, its codes and terms linked to the glossary."""
    return link_terms(_E(str(text)), _html_link)


def glossary_html() -> str:
    """The glossary section: every term the reviewer parts use, each with its stable id."""
    parts = ['<section id="glossary"><h2>Glossary</h2>']
    for section, title in GLOSSARY_SECTIONS.items():
        parts.append(f'<h3 id="glossary-{_E(section)}">{_E(title)}</h3><dl class="glossary">')
        for e in GLOSSARY:
            if e.section == section:
                parts.append(f'<dt id="{_E(e.id)}">{_E(e.term)}</dt><dd>{_E(e.meaning)}</dd>')
        parts.append("</dl>")
    parts.append(f'<h3 id="glossary-reading">{_E(READING_TITLE)}</h3><dl class="glossary">')
    for kind, meaning in MATCH_KINDS.items():
        parts.append(f'<dt id="glossary-reading-{_E(kind)}">{_E(kind)}</dt><dd>{_E(meaning)}</dd>')
    parts.append("</dl>")
    parts.append("</section>")
    return "\n".join(parts)


def render_html(record: SessionRecord, profiles: Profiles) -> str:
    """The session report as one self-contained HTML file (inline CSS and SVG, no scripts)."""
    household = _household(record, profiles)
    ref = record.turns[0].clock if record.turns else record.clock_start
    numbers = {t.id: i for i, t in enumerate(_decisions(record), 1)}
    body: list[str] = ["<main>", "<header>"]
    body.append(f"<h1>What the robot did: {_E(record.household)}</h1>")
    ended = f" to {_E(record.ended_at)}" if record.ended_at else " (not ended)"
    body.append(
        f'<p class="meta">Session <code>{_E(record.id)}</code> · app {_E(record.app)} · recorded '
        f"{_E(record.started_at)}{ended} · robot clock from {record.clock_start:%Y-%m-%d %H:%M}</p>"
    )
    if record.record_head:
        body.append(f'<p class="muted">Record head: <code>{_E(record.record_head)}</code></p>')
    body.append("</header>")
    body.append('<section id="attention"><h2>Needs attention</h2>')
    needs = attention(record)
    if needs:
        body.append('<ol class="attention">')
    for what, t in needs:
        who = _who(t.speaker, household, t.decision)
        moment = _when(t.clock, ref)
        if what == "alert" and t.alert is not None:
            body.append(
                f'<li class="alert alert-{_E(str(t.alert.reason))}" data-seq="{t.seq}">'
                f'<span class="badge alert">HELP ALERT</span> <span class="when">{_E(moment)}</span> '
                f'<span class="who">{_E(who)}</span>: {_E(alert_words(t, who))} {_E(who)} said '
                f'<q class="said">{_E(t.alert.words)}</q>. <a href="#turn-{t.seq}">Turn {t.seq}</a></li>'
            )
        else:
            assert t.decision is not None
            n = numbers[t.id]
            body.append(
                f'<li class="refusal" data-seq="{t.seq}">{_badge(t.decision)} <span class="when">{_E(moment)}'
                f'</span> <span class="who">{_E(who)}</span>: {_E(did(t))} {_E(why(t.decision))} '
                f'<a href="#decision-{n}">Decision {n}</a></li>'
            )
    body.append(
        "</ol>"
        if needs
        else '<p class="muted">Nothing needs attention: no help alert was raised and nothing was refused.</p>'
    )
    body.append("</section>")
    body.append('<section id="summary"><h2>In plain words</h2>')
    body += [f'<p class="overview">{_E(s)}</p>' for s in _overview(record, household)]
    body.append('<ol class="turns">')
    for t in record.turns:
        d = t.decision
        who = _who(t.speaker, household, d)
        verdict = f" verdict-{d.verdict.value}" if d is not None else ""
        verdict += " alert" if t.alert is not None else ""
        item = [
            f'<li class="turn kind-{_E(t.kind)}{verdict}" id="turn-{t.seq}">',
            '<span class="badge alert">HELP ALERT</span> ' if t.alert is not None else "",
            f'<div><span class="when">{_E(_when(t.clock, ref))}</span> <span class="who">{_E(who)}</span> '
            f'{_E(_SAID.get(t.kind, "said"))}: <q class="said">{_E(t.text)}</q></div>',
            f'<p class="reply">{_badge(d) if d is not None else ""} {_E(did(t, who))} It said: '
            f"<q>{_E(t.reply)}</q></p>",
        ]
        if t.alert is not None and d is not None:
            item.append(f'<p class="alert-words">{_E(alert_words(t, who))}</p>')
        if d is not None:
            n = numbers[t.id]
            item.append(
                f'<p class="why">Why: {_E(why(d))} <a href="#decision-{n}">Decision {n} in detail</a></p>'
            )
        item.append("</li>")
        body.append("".join(item))
    if not record.turns:
        body.append('<li class="turn">Nothing was said in this session.</li>')
    body.append("</ol></section>")
    body.append('<section id="decisions"><h2>Decision by decision</h2>')
    swatches = "".join(
        f'<span class="sw" style="background:{STATUS_COLOURS[s][0]};border-color:{STATUS_COLOURS[s][1]}">'
        f"</span>{_E(STATUS_WORDS[s])}"
        for s in STATUS_COLOURS
    )
    body.append(
        f'<p class="legend-row">Tree nodes:{swatches} · a bold box and line is the path this tick took; '
        "dashed lines lead to nodes it did not visit. Hover a box for its class and message.</p>"
    )
    decisions = _decisions(record)
    if not decisions:
        body.append('<p class="muted">No decision was made in this session.</p>')
    for t in decisions:
        body.append(_decision_html(numbers[t.id], t, ref, household, profiles))
    body.append("</section>")
    body.append(glossary_html())
    body.append("</main>")
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{_E(f'Arbor report: {record.household}, session {record.id}')}</title>\n"
        f"<style>{CSS}</style>\n</head>\n<body>\n" + "\n".join(body) + "\n</body>\n</html>\n"
    )


# --- the command -------------------------------------------------------------------------


__all__ = [
    "did",
    "render_html",
    "render_markdown",
    "tree_svg",
    "why",
    "zone_grid_svg",
    "zone_regions",
]
