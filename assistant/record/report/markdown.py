"""The session report as markdown (``arbor explain``, the default format)."""

from __future__ import annotations

import re
from typing import Any

from dialogue.understanding import MATCH_KINDS, reading_lines
from policy.config import Profiles
from policy.decision import POLICY_TITLES, Outcome
from policy.explain import GLOSSARY, GLOSSARY_SECTIONS, fact_lines, glossary_id, tree_path_text, tree_text

from ..sessions import SessionRecord
from .glossary import READING_TITLE, link_terms, md_link
from .reading import (
    SAID,
    alert_words,
    attention,
    decided_turns,
    decision_heading,
    did,
    fact_value,
    full_account,
    outcome_summary,
    overview,
    policy_account,
    session_household,
    speaker_name,
    time_words,
    why,
)

_MD_SPECIAL = re.compile(r"([\\`*_\[\]<|~])")


def md(text: Any) -> str:
    """Text from the record, safe in markdown (no markup, no raw HTML)."""
    return _MD_SPECIAL.sub(r"\\\1", str(text)).replace("\n", " ")


def md_code(text: Any) -> str:
    """Text from the record as inline code, its fence longer than any backtick run in it."""
    text = str(text).replace("\n", " ")
    longest = max((len(m) for m in re.findall(r"`+", text)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if text.startswith("`") or text.endswith("`") or longest else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def md_fence(text: str) -> str:
    """A fenced text block, its fence longer than any run of backticks in ``text``."""
    longest = max((len(m) for m in re.findall(r"`{3,}", text)), default=2)
    fence = "`" * (longest + 1)
    return f"{fence}text\n{text}\n{fence}"


def render_markdown(record: SessionRecord, profiles: Profiles) -> str:
    """The session report as markdown: the plain-words summary, then every decision."""
    household = session_household(record, profiles)
    ref = record.turns[0].clock if record.turns else record.clock_start
    out: list[str] = [f"# What the robot did: session {md(record.id)}", ""]
    out.append(
        f"Household: {md(record.household)} · app: {md(record.app)} · recorded {md(record.started_at)}"
        + (f" to {md(record.ended_at)}" if record.ended_at else " (not ended)")
        + f" · robot clock from {record.clock_start:%Y-%m-%d %H:%M}"
    )
    if record.record_head:
        out += [
            "",
            f"Record head: {md_code(record.record_head)} (check it with `arbor audit verify --against`)",
        ]
    numbers = {t.id: i for i, t in enumerate(decided_turns(record), 1)}
    out += ["", "## Needs attention", ""]
    needs = attention(record)
    for what, t in needs:
        who = speaker_name(t.speaker, household, t.decision)
        moment = time_words(t.clock, ref)
        if what == "alert" and t.alert is not None:
            out.append(f"- **HELP ALERT, {moment}, {md(who)}** (turn {t.seq}): {md(alert_words(t, who))}  ")
            out.append(f"  {md(who)} said: “{md(t.alert.words)}”")
        else:
            assert t.decision is not None
            out.append(
                f"- {moment}, {md(who)}: {md(did(t))} {md(why(t.decision))} (decision {numbers[t.id]})"
            )
    if not needs:
        out.append("Nothing needs attention: no help alert was raised and nothing was refused.")
    out += ["", "## In plain words", ""]
    out += [md(s) for s in overview(record, household)]
    out.append("")
    for t in record.turns:
        who = speaker_name(t.speaker, household, t.decision)
        said = SAID.get(t.kind, "said")
        mark = "**HELP ALERT** " if t.alert is not None else ""
        out.append(f"- {mark}**{time_words(t.clock, ref)}, {md(who)}** {said}: “{md(t.text)}”  ")
        line = f"  {md(did(t, who))} It said: “{md(t.reply)}”"
        if t.alert is not None and t.decision is not None:
            line += f"  \n  {md(alert_words(t, who))}"
        out.append(line + ("  " if t.decision is not None else ""))
        if t.decision is not None:
            out.append(f"  Why: {md(why(t.decision))} (decision {numbers[t.id]})")
    if not record.turns:
        out.append("- Nothing was said in this session.")
    out += ["", "## Decision by decision", ""]
    decisions = decided_turns(record)
    if not decisions:
        out.append("No decision was made in this session.")
    for t in decisions:
        d = t.decision
        assert d is not None
        n = numbers[t.id]
        who = speaker_name(t.speaker, household, d)
        out.append(f"### Decision {n} (turn {t.seq}, {time_words(t.clock, ref)}): {md(d.verdict.value)}")
        out.append("")
        out.append(f"**{md_terms(decision_heading(d, who, time_words(t.clock, ref)))}**  ")
        out.append(f"{md(who)} said “{md(t.text)}”; the robot replied “{md(t.reply)}”")
        out.append("")
        if t.understanding is not None:
            out += ["How the words were read:", ""]
            for line in reading_lines(t.understanding):
                key, _, rest = line.strip().partition(": ")
                shown = f"{key}: {md_code(rest)}" if key == "template" else md(line.strip())
                out.append(f"- {shown}")
            out.append("")
        for label, value in outcome_summary(d):
            out.append(f"{md_terms(label)}: **{md_terms(value)}**  ")
        if d.later:
            out += ["", "The full account (the later policies, judged on the same facts):", ""]
            out.extend(f"- {md_terms(line)}" for line in full_account(d))
        out += ["", "Policy by policy:", ""]
        for i, rec in enumerate(d.policies, 1):
            title = POLICY_TITLES.get(rec.policy, rec.policy)
            out.append(f"{i}. **{md(title)}**: {md(rec.outcome.value)}: {md_terms(policy_account(rec, d))}")
            out.extend(f"   - {md_terms(line)}" for line in fact_lines(rec))
            if rec.facts and rec.outcome is not Outcome.NOT_REACHED:
                facts = ", ".join(md_code(f"{k} = {fact_value(v)}") for k, v in rec.facts.items())
                out.append(f"   - facts used: {facts}")
        out += ["", "Facts the decision read:", ""]
        if d.facts:
            out.append(", ".join(md_code(f"{k} = {fact_value(v)}") for k, v in d.facts.items()))
        else:
            out.append("none recorded")
        out += ["", "Tree path (the nodes this tick visited):", ""]
        out.append(md_fence(tree_path_text(d) or "(no tree: the checks could not run)"))
        if d.nodes:
            out += [
                "",
                f"The whole tree ({md_link(glossary_id('not visited') or '', 'not visited')}: "
                "the nodes this tick did not reach):",
                "",
            ]
            out.append(md_fence(tree_text(d)))
        if t.chain_hash:
            out += ["", f"Record hash: {md_code(t.chain_hash)}"]
        out.append("")
    out += glossary_markdown()
    return "\n".join(out).rstrip() + "\n"


def md_terms(text: Any) -> str:
    """Reviewer text, escaped for markdown, its codes and terms linked to the glossary."""
    return link_terms(md(text), md_link)


def glossary_markdown() -> list[str]:
    """The glossary as markdown: one section per kind of term, each entry with its stable id."""
    out = ["## Glossary", ""]
    for section, title in GLOSSARY_SECTIONS.items():
        out += [f"### {title}", ""]
        for e in GLOSSARY:
            if e.section == section:
                out.append(f'- <a id="{e.id}"></a>**{md(e.term)}**: {md(e.meaning)}')
        out.append("")
    out += [f"### {READING_TITLE}", ""]
    for kind, meaning in MATCH_KINDS.items():
        out.append(f'- <a id="glossary-reading-{kind}"></a>**{md(kind)}**: {md(meaning)}')
    out.append("")
    return out
