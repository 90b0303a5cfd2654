"""The session report as one self-contained HTML page: inline CSS (``report.css``) and SVG, no
scripts, fonts or external URLs."""

from __future__ import annotations

from collections.abc import Iterable
from datetime import datetime
from functools import cache
from html import escape as _E
from importlib.resources import files
from typing import Any

from dialogue.understanding import MATCH_KINDS, reading_lines
from policy.config import Profiles
from policy.decision import POLICY_TITLES, Decision, Outcome
from policy.explain import (
    GLOSSARY,
    GLOSSARY_SECTIONS,
    STATUS_WORDS,
    account_line,
    change_line,
    glossary_id,
    tree_path_text,
    tree_text,
)
from policy.household import Household

from ..sessions import SessionRecord, TurnRecord
from .figures import STATUS_COLOURS, tree_svg, zone_grid_svg
from .glossary import READING_TITLE, html_link, link_terms
from .reading import (
    SAID,
    alert_words,
    attention,
    decided_turns,
    deciding_record,
    decision_heading,
    did,
    fact_value,
    fact_words,
    full_account,
    outcome_summary,
    overview,
    policy_account,
    session_household,
    speaker_name,
    time_words,
    why,
)


@cache
def stylesheet() -> str:
    """The page's CSS (``report.css``, shipped with the package), inlined into every page."""
    return files(__package__).joinpath("report.css").read_text(encoding="utf-8")


def _codes_html(codes: Iterable[str]) -> str:
    return " ".join(html_link(glossary_id(c), _E(c)) if glossary_id(c) else _E(c) for c in codes)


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
    rows = "".join(f"<dt>{_E(str(k))}</dt><dd>{_E(fact_value(v))}</dd>" for k, v in items)
    return f'<dl class="facts">{rows}</dl>' if rows else '<p class="muted">none recorded</p>'


def _policy_table(decision: Decision) -> str:
    rows = []
    deciding = deciding_record(decision)
    for i, rec in enumerate(decision.policies, 1):
        title = POLICY_TITLES.get(rec.policy, rec.policy)
        lines = fact_words(rec)
        if rec.checks and rec.outcome is not Outcome.NOT_REACHED:
            lines.append("asks for: " + ", ".join(c.replace("_", " ") for c in rec.checks))
        facts = "".join(f"<li>{html_terms(line)}</li>" for line in lines)
        raw = ""
        if rec.facts and rec.outcome is not Outcome.NOT_REACHED:
            raw = f"<details><summary>all facts used</summary>{_fact_list(rec.facts.items())}</details>"
        allowed = (
            "—"
            if rec.allowed_after is None or rec.outcome is Outcome.NOT_REACHED
            else (_codes_html(rec.allowed_after) or html_terms("none (pink leaf)"))
        )
        mark = " (deciding)" if rec is deciding else ""
        later = next((r for r in decision.later if r.policy == rec.policy), None)
        would = f' data-would="{_E(account_line(later, decision).split(":")[0])}"' if later else ""
        outcome_id = glossary_id(rec.outcome.value)
        outcome = _E(rec.outcome.value)
        if outcome_id:
            outcome = html_link(outcome_id, outcome)
        rows.append(
            f'<tr class="policy policy-{_E(rec.policy)}" data-outcome="{_E(rec.outcome.value)}"{would}>'
            f"<td>{i}</td><td>{_E(title)}{_E(mark)}</td>"
            f'<td class="outcome"><span class="{_OUTCOME_CLASS.get(rec.outcome, "")}">'
            f"{outcome}</span></td>"
            f"<td>{html_terms(policy_account(rec, decision))}</td>"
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
    who = speaker_name(t.speaker, household, d)
    moment = time_words(t.clock, record_ref)
    parts = [f'<article class="decision verdict-{_E(d.verdict.value)}" id="decision-{n}">']
    parts.append(
        f"<h3>{_badge(d)} Decision {n} · turn {t.seq}: {html_terms(decision_heading(d, who, moment))}</h3>"
    )
    parts.append(
        f'<p><span class="who">{_E(who)}</span> said <q class="said">{_E(t.text)}</q>; '
        f"the robot replied <q>{_E(t.reply)}</q></p>"
    )
    if t.understanding is not None:
        items = "".join(f"<li>{_E(line.strip())}</li>" for line in reading_lines(t.understanding))
        parts.append(f'<div class="reading"><h4>How the words were read</h4><ul>{items}</ul></div>')
    summary = [
        f"{html_terms(label)}: <strong>{html_terms(value)}</strong>" for label, value in outcome_summary(d)
    ]
    parts.append(f"<p>{' · '.join(summary)}</p>")
    if d.later:
        items = "".join(f"<li>{html_terms(line)}</li>" for line in full_account(d))
        parts.append(
            '<div class="full-account"><h4>The full account: the later policies, judged on the same '
            f"facts</h4><ul>{items}</ul></div>"
        )
    change = change_line(d)
    if change:
        parts.append(
            f'<p class="what-would-change">{html_terms("What would change it")}: {html_terms(change)}</p>'
        )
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
            f"<details><summary>The whole tree as text ({html_terms('not visited')}: the nodes this tick did "
            f'not reach)</summary><pre class="whole-tree">{_E(tree_text(d))}</pre></details>'
        )
    if t.chain_hash:
        parts.append(f'<p class="muted">Record hash: <code>{_E(t.chain_hash)}</code></p>')
    parts.append("</article>")
    return "\n".join(parts)


def html_terms(text: Any) -> str:
    """Reviewer text, HTML-escaped, its codes and terms linked to the glossary."""
    return link_terms(_E(str(text)), html_link)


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
    household = session_household(record, profiles)
    ref = record.turns[0].clock if record.turns else record.clock_start
    numbers = {t.id: i for i, t in enumerate(decided_turns(record), 1)}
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
        who = speaker_name(t.speaker, household, t.decision)
        moment = time_words(t.clock, ref)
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
    body += [f'<p class="overview">{_E(s)}</p>' for s in overview(record, household)]
    body.append('<ol class="turns">')
    for t in record.turns:
        d = t.decision
        who = speaker_name(t.speaker, household, d)
        verdict = f" verdict-{d.verdict.value}" if d is not None else ""
        verdict += " alert" if t.alert is not None else ""
        item = [
            f'<li class="turn kind-{_E(t.kind)}{verdict}" id="turn-{t.seq}">',
            '<span class="badge alert">HELP ALERT</span> ' if t.alert is not None else "",
            f'<div><span class="when">{_E(time_words(t.clock, ref))}</span> <span class="who">{_E(who)}</span> '
            f'{_E(SAID.get(t.kind, "said"))}: <q class="said">{_E(t.text)}</q></div>',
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
    decisions = decided_turns(record)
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
        f"<style>\n{stylesheet()}</style>\n</head>\n<body>\n" + "\n".join(body) + "\n</body>\n</html>\n"
    )
