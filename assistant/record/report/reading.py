"""What the report says about a session, read from the record: the words both formats share.

Who spoke (the member's name), when (the robot's clock), what the robot did and why, the
session's overview, what needs a person's attention, and each decision's summary lines; all
from the stored turns and their decisions' traces, never from text written per scenario.
:mod:`.markdown` and :mod:`.page` only lay these words out.
"""

from __future__ import annotations

from collections.abc import Iterable
from datetime import datetime
from typing import Any

from policy.config import Profiles
from policy.decision import POLICY_TITLES, Decision, Outcome, PolicyRecord, Verdict
from policy.explain import (
    TIMER_WORDS,
    account_line,
    change_line,
    clock,
    fact_lines,
    outcome_line,
    plain_account,
    why_reply,
)
from policy.household import Household
from policy.schema import ProfileError

from ..export import session_household as recorded_household
from ..sessions import SessionRecord, TurnRecord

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

SAID = {"request": "asked", "answer": "answered", "why": "asked", "cancel": "said"}
"""What the speaker did, by turn kind ("said" for the others)."""


def session_household(record: SessionRecord, profiles: Profiles) -> Household | None:
    """The session's household as recorded, or None when its profile is gone."""
    try:
        return recorded_household(record, profiles)
    except (ProfileError, OSError):
        return None


def speaker_name(speaker: str | None, household: Household | None, decision: Decision | None = None) -> str:
    """The member's name, from the decision's facts or the household profile."""
    if not speaker or speaker == "unknown" or (decision is not None and decision.requester == "unknown"):
        return UNKNOWN_WORDS
    if decision is not None and decision.facts.get("requester_name"):
        return str(decision.facts["requester_name"])
    member = household.member(speaker) if household is not None else None
    return member.name if member is not None else speaker


def time_words(moment: datetime, reference: datetime) -> str:
    """The robot's clock at ``moment`` ("18:40"), with the day when it is not ``reference``'s."""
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


def outcome_summary(d: Decision) -> list[tuple[str, str]]:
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


def fact_words(rec: PolicyRecord) -> list[str]:
    """The reviewer's fact lines of one policy, without the group bookkeeping."""
    return [
        line for line in fact_lines(rec) if not line.startswith(("allowed after this policy", "asks for:"))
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


def policy_account(rec: PolicyRecord, decision: Decision) -> str:
    """The outcome line of one policy without the leading outcome word."""
    line = outcome_line(rec, decision)
    prefix = f"{rec.outcome.value}: "
    return line[len(prefix) :] if line.startswith(prefix) else line


def fact_value(value: Any) -> str:
    """A trace fact's value as a reviewer reads it (yes/no, signed readings, lists joined)."""
    if value is None:
        return "unknown"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:+.2f}"
    if isinstance(value, list | tuple):
        return ", ".join(fact_value(v) for v in value) or "none"
    if isinstance(value, dict):
        return "; ".join(f"{k}: {fact_value(v)}" for k, v in value.items()) or "none"
    return str(value)


def decided_turns(record: SessionRecord) -> list[TurnRecord]:
    """The session's turns that made a decision, in order (decision 1, 2, ...)."""
    return [t for t in record.turns if t.decision is not None]


def overview(record: SessionRecord, household: Household | None) -> list[str]:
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
        span = f"from {start:%H:%M} to {time_words(end, start)}"
    people: list[str] = []
    for t in turns:
        who = speaker_name(t.speaker, household, t.decision)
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
                who = (
                    speaker_name(requester, household)
                    if requester != "unknown"
                    else "people it does not recognise"
                )
                running.append(
                    f"a {TIMER_WORDS.get(kind, kind)} cool-down for {who} until "
                    f"{time_words(timer.until, record.clock_start)} (started by the {timer.object} at "
                    f"{time_words(timer.started, record.clock_start)})"
                )
    if running:
        sentences.append("When the session began, " + "; ".join(running) + " was running.")
    return sentences


def decision_heading(decision: Decision, who: str, moment: str) -> str:
    """A decision's heading line: verdict, object, who, group, zone and when."""
    return (
        f"{decision.verdict.value.upper()}: {decision.object or 'an unclear object'} for {who} "
        f"(group {decision.group}, zone {decision.zone}) at {moment}"
    )
