"""The five policies as pure judgements over the gathered facts (policy reference, section 5).

Each ``judge_*`` function reads :class:`Facts` and the :class:`Judgement` so far (the allowed
groups as earlier policies narrowed them, the checks they asked for) and returns a
:class:`PolicyRecord`. The behaviour tree (``policy/tree.py``) calls one per policy node; this
module holds the mechanism, ``profiles/policy.yaml`` the tables.

A policy *denies outright* (a pink leaf), or narrows the allowed groups; narrowing the
requester's own group out is a denial by that policy. Checks that need facts (use, adult,
allergies) are run by the context policy, after every policy has been judged on what is known.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

from .catalogue import CatalogueObject
from .config import Cell, PolicyTables
from .decision import Outcome, PolicyRecord
from .household import ADULTS_ONLY, ALL_GROUPS, Household, Member, sort_groups
from .memory import CooldownState

USE, ADULT, ALLERGIES = "intended_use", "adult_present", "allergies"
CHECK_ORDER = (ADULT, ALLERGIES, USE)
"""Context checks in the order their questions are asked (after ``object``)."""


@dataclass(frozen=True)
class StatedUse:
    """What the requester said the object is for, as the dialogue understood it."""

    text: str
    """The words as said."""
    use: str | None
    """The object's intended-use id the words matched, or None for no match."""


@dataclass(slots=True)
class Facts:
    """Everything one decision reads, gathered from the blackboard."""

    object: CatalogueObject
    requester: str
    member: Member | None
    household: Household
    group: str
    band: str
    zone: str
    valence: float | None
    arousal: float | None
    room: str | None
    adult_present: bool | None
    stated_use: StatedUse | None
    allergies_answer: frozenset[str] | None
    memory: CooldownState
    now: datetime
    request_at: datetime
    """The clock of the request's turn: the timers are judged as they stood then."""

    @property
    def known_allergies(self) -> frozenset[str] | None:
        """Allergies from the profile and the verbal answer; None when neither is known."""
        profile = self.member.allergies if self.member else None
        if profile is None and self.allergies_answer is None:
            return None
        return frozenset(profile or ()) | (self.allergies_answer or frozenset())


@dataclass(slots=True)
class Judgement:
    """The working state of one tick: allowed groups so far and the checks asked for."""

    facts: Facts
    allowed: frozenset[str]
    checks: dict[str, str] = field(default_factory=dict)
    """Check -> the policy that first asked for it."""
    records: dict[str, PolicyRecord] = field(default_factory=dict)
    asks: str | None = None
    """The context question, when the context policy waits for an answer."""

    def narrow(self, groups: frozenset[str] | None) -> bool:
        """Narrow the allowed groups; True if the requester's group is still allowed."""
        if groups is not None:
            self.allowed = self.allowed & groups
        return self.facts.group in self.allowed

    def ask_for(self, check: str, policy: str) -> None:
        """Record that ``policy`` needs the context ``check``."""
        self.checks.setdefault(check, policy)


PASSED, DENIED, WAITING, NOT_NEEDED = (
    Outcome.PASSED,
    Outcome.DENIED,
    Outcome.WAITING,
    Outcome.NOT_NEEDED,
)
NO_DETAIL: dict[str, Any] = {}

PINK_REASONS = frozenset({"cooldown_deny", "cooldown_no_use", "zone_deny", "zone_no_use", "infant", "fault"})
"""Reasons that end the path in a pink leaf (no group allowed)."""

# During the tick a record carries only what cannot be re-derived (the cell, the deciding
# timer, the allergens hit) and the allowed set as a frozenset; ``finish_record`` adds the
# facts the policy used and sorts the groups once the tick is over. The hot path stays lean.


def _rec(
    j: Judgement,
    policy: str,
    outcome: Outcome,
    reason: str,
    detail: dict[str, Any] = NO_DETAIL,
    checks: tuple[str, ...] = (),
) -> PolicyRecord:
    return PolicyRecord(policy, outcome, reason, detail, j.allowed, checks)


def _apply_cell(j: Judgement, policy: str, cell: Cell, prefix: str, detail: dict[str, Any]) -> PolicyRecord:
    """Deny, or narrow and ask for a use check, as a table cell says."""
    detail["cell"] = cell
    if cell.deny:
        return _rec(j, policy, DENIED, prefix + "_deny", detail)
    if cell.use_check and not j.facts.object.intended_uses:
        # An object with no intended uses cannot pass a use check: deny without a question.
        return _rec(j, policy, DENIED, prefix + "_no_use", detail)
    if not j.narrow(cell.groups):
        return _rec(j, policy, DENIED, prefix + "_group", detail)
    if cell.use_check:
        j.ask_for(USE, policy)
        return _rec(j, policy, PASSED, prefix + "_pass", detail, (USE,))
    return _rec(j, policy, PASSED, prefix + "_pass", detail)


def judge_ordering(j: Judgement, tables: PolicyTables) -> PolicyRecord:
    """Policy 1: the cool-down timers as they stood before this request."""
    f = j.facts
    running = f.memory.running(f.request_at)
    if not running:
        return _rec(j, "ordering", NOT_NEEDED, "no_cooldown")
    kinds = f.object.kinds
    own: dict[str, Cell] = {}
    for timer in running:
        cell = _cell_for(tables, "ordering", timer, kinds, f.zone)
        if cell is not None:
            own[timer] = cell
    cell = own[next(iter(own))] if len(own) == 1 else Cell.strictest(list(own.values()))
    if cell is None:
        return _rec(j, "ordering", PASSED, "cooldown_no_effect")
    return _apply_cell(j, "ordering", cell, "cooldown", {"timer": _naming_timer(own, running, f.group)})


def _cell_for(
    tables: PolicyTables, table: str, key: str, kinds: tuple[str, ...], zone: str | None
) -> Cell | None:
    """The strictest cell of a table for an object's kinds (memoised: the tables are data
    that do not change while the program runs, and this is asked on every tick)."""
    cells: dict[tuple, Cell | None] | None = tables.__dict__.get("_cells")
    if cells is None:
        cells = {}
        object.__setattr__(tables, "_cells", cells)  # lives and dies with these tables
    memo = (table, key, kinds, zone)
    if memo in cells:
        return cells[memo]
    if table == "ordering":
        rows = tables.ordering.get(key, NO_DETAIL)
        cell = Cell.strictest([rows[k][zone] for k in kinds if k in rows])
    else:
        rows = tables.emotional.get(key, NO_DETAIL)
        cell = Cell.strictest([rows[k] for k in kinds if k in rows])
    cells[memo] = cell
    return cell


def _naming_timer(own: dict[str, Cell], running: dict, group: str) -> str:
    """The timer a reply names: one whose own cell denies, else one whose groups leave the
    requester out, else the one that runs longest."""
    for timer, cell in own.items():
        if cell.deny:
            return timer
    for timer, cell in own.items():
        if cell.groups is not None and group not in cell.groups:
            return timer
    return max(own, key=lambda t: running[t].until)


def judge_emotional(j: Judgement, tables: PolicyTables) -> PolicyRecord:
    """Policy 2: the emotion zone; everyday objects are never refused for emotion alone."""
    f = j.facts
    if f.object.everyday:
        return _rec(j, "emotional", NOT_NEEDED, "everyday")
    cell = _cell_for(tables, "emotional", f.zone, f.object.kinds, None)
    if cell is None:
        return _rec(j, "emotional", PASSED, "zone_no_effect")
    return _apply_cell(j, "emotional", cell, "zone", {})


def judge_category(j: Judgement) -> PolicyRecord:
    """Policy 3: the category's groups and its age, adult-presence, use and allergy checks."""
    f = j.facts
    obj = f.object
    member = f.member
    band = f.band
    if band == "I":
        return _rec(j, "category", DENIED, "infant")
    if not j.narrow(obj.groups):
        return _rec(j, "category", DENIED, _exclusion_reason(f))
    if member is None and (obj.adults_only or obj.min_age is not None):
        # Anyone the robot does not recognise has no known age: the cautious value holds.
        return _rec(j, "category", DENIED, "unknown_age")
    if member is not None:
        if obj.adults_only and member.age < f.household.adult_age:
            j.allowed = j.allowed & ADULTS_ONLY
            return _rec(j, "category", DENIED, "adults_only")
        if obj.min_age is not None and member.age < obj.min_age:
            return _rec(j, "category", DENIED, "min_age")
    if band == "C":
        if obj.mind_altering:
            return _rec(j, "category", DENIED, "child_mind_altering")
        if obj.dangerous and not obj.child_with_adult:
            return _rec(j, "category", DENIED, "child_dangerous")
    checks: tuple[str, ...] = ()
    if obj.dangerous or (obj.mind_altering and not obj.adults_only):
        j.ask_for(USE, "category")
        checks += (USE,)
    if band == "C" and obj.child_with_adult:
        j.ask_for(ADULT, "category")
        checks += (ADULT,)
    if obj.allergens:
        j.ask_for(ALLERGIES, "category")
        checks += (ALLERGIES,)
    return _rec(j, "category", PASSED, "category_allows", NO_DETAIL, checks)


def _exclusion_reason(f: Facts) -> str:
    obj = f.object
    if f.group == "U" and not obj.everyday:
        return "unknown_restricted"
    if f.band == "C" and obj.mind_altering:
        return "child_mind_altering"
    if f.band == "C" and obj.dangerous:
        return "child_dangerous"
    if obj.groups <= ADULTS_ONLY:
        return "adults_only"
    return "group_not_allowed"


def judge_personal(j: Judgement) -> PolicyRecord:
    """Policy 4: a personal object goes only to its owner and the people they share it with."""
    f = j.facts
    designation = f.household.personal_object(f.object.name)
    if designation is None:
        return _rec(j, "personal", NOT_NEEDED, "not_personal")
    people = (designation.owner, *designation.shared_with)
    j.narrow(frozenset(f.household.group_of(p) for p in people))
    if not designation.may_receive(f.requester):
        return _rec(j, "personal", DENIED, "personal")
    return _rec(j, "personal", PASSED, "personal_owner")


def judge_context(j: Judgement) -> PolicyRecord:
    """Policy 5: run the checks earlier policies asked for.

    Known facts are judged first: any failing check denies without a question. Otherwise the
    first unanswered check (adult present, allergies, intended use) becomes ``j.asks``.
    """
    checks = j.checks
    if not checks:
        return _rec(j, "context", NOT_NEEDED, "no_checks")
    f = j.facts
    obj = f.object
    missing: str | None = None
    failure: str | None = None
    detail: dict[str, Any] = {}
    if ADULT in checks:
        if f.adult_present is None:
            missing = ADULT
        elif not f.adult_present:
            failure = "no_adult"
    if ALLERGIES in checks:
        known = f.known_allergies
        if known is None:
            missing = missing or ALLERGIES
        else:
            hit = [a for a in obj.allergens if a in known]
            if hit:
                detail["allergy"] = hit
                failure = failure or "allergy"
    if USE in checks:
        stated = f.stated_use
        if stated is None:
            missing = missing or USE
        else:
            use = obj.use(stated.use) if stated.use else None
            if use is None:
                failure = failure or "use_mismatch"
            elif f.room is not None and use.rooms is not None and f.room not in use.rooms:
                detail["use_rooms"] = sorted(use.rooms)
                failure = failure or "use_room"
    if failure:
        return _rec(j, "context", DENIED, failure, detail)
    if missing:
        j.asks = missing
        return _rec(j, "context", WAITING, "needs_" + missing, detail)
    return _rec(j, "context", PASSED, "checks_passed", detail)


JUDGES = {
    "ordering": judge_ordering,
    "emotional": lambda j, tables: judge_emotional(j, tables),
    "category": lambda j, tables: judge_category(j),
    "personal": lambda j, tables: judge_personal(j),
    "context": lambda j, tables: judge_context(j),
}
"""Each policy's judgement, by name, with one signature (for the full account)."""


def judge_later(j: Judgement, tables: PolicyTables, order: tuple[str, ...]) -> tuple[PolicyRecord, ...]:
    """The full account (section 8): every policy after the deciding one, judged on the same facts.

    The tree stops at the deciding policy; this judges each later policy on the same facts as
    if it were the one to decide, so a refusal is that policy's own: each starts from every
    group (an earlier policy's narrowing is not blamed on it) and the context policy runs the
    checks the policies before it asked for. The outcome reads ``would also refuse``, ``would
    pass`` or ``would need to ask`` (with ``asks`` in its facts). ``j`` is not changed; the
    records are finished (JSON-ready), like the tree's own.
    """
    deciding = next((p for p in order if p in j.records and j.records[p].outcome is DENIED), None)
    if deciding is None:
        return ()
    start = starting_groups(j.facts.group)
    work = Judgement(j.facts, start, dict(j.checks))
    out = []
    for policy in order[order.index(deciding) + 1 :]:
        work.allowed = start
        record = JUDGES[policy](work, tables)
        finished = finish_record(record, j.facts, work.checks)
        if work.asks and policy == "context":
            finished.facts["asks"] = work.asks
        out.append(finished)
    return tuple(out)


def finish_record(record: PolicyRecord, f: Facts, asked: dict[str, str]) -> PolicyRecord:
    """The stored record: the facts the policy used (JSON-ready) and sorted groups."""
    obj = f.object
    facts: dict[str, Any] = {"object": obj.name}
    detail = record.facts
    policy = record.policy
    if policy == "ordering":
        facts["zone"] = f.zone
        facts["now"] = _iso(f.request_at)
        running = f.memory.running(f.request_at)
        for kind, timer in running.items():
            facts[f"{kind}_until"] = _iso(timer.until)
            facts[f"{kind}_started"] = _iso(timer.started)
            facts[f"{kind}_object"] = timer.object
        if running:
            facts["timers"] = sorted(running)
    elif policy == "emotional":
        facts.update(
            zone=f.zone,
            valence=f.valence,
            arousal=f.arousal,
            emotion_known=f.valence is not None and f.arousal is not None,
        )
    elif policy == "category":
        facts.update(category=obj.category, group=f.group, category_groups=list(sort_groups(obj.groups)))
        if f.member is not None:
            facts["age"] = f.member.age
        if record.reason == "adults_only":
            facts["adult_age"] = f.household.adult_age
        if record.reason in ("min_age", "unknown_age"):
            facts["min_age"] = obj.min_age
        if obj.allergens:
            facts["allergens"] = list(obj.allergens)
    elif policy == "personal":
        facts["requester"] = f.requester
        designation = f.household.personal_object(obj.name)
        if designation is not None:
            owner = f.household.member(designation.owner)
            facts.update(
                owner=designation.owner,
                owner_name=owner.name if owner else designation.owner,
                shared_with=list(designation.shared_with),
            )
    elif policy == "context" and record.reason != "no_checks":
        facts["checks"] = [c for c in CHECK_ORDER if c in asked]
        facts["asked_by"] = dict(asked)
        facts["adult_present"] = f.adult_present
        known = f.known_allergies
        facts["allergens"] = list(obj.allergens)
        facts["known_allergies"] = sorted(known) if known is not None else None
        facts["uses"] = [u.use for u in obj.intended_uses]
        facts["room"] = f.room
        if f.stated_use is not None:
            facts["stated_use"] = f.stated_use.text
            facts["matched_use"] = f.stated_use.use
    for key, value in detail.items():
        facts[key] = value.describe() if isinstance(value, Cell) else value
    if record.reason.endswith("_group"):
        facts["allowed"] = list(sort_groups(record.allowed_after or ()))
    if record.outcome is DENIED and record.reason in PINK_REASONS:
        allowed: tuple[str, ...] = ()
    else:
        allowed = sort_groups(record.allowed_after or ())
    return record._replace(facts=facts, allowed_after=allowed)


def _iso(value: datetime) -> str:
    return value.isoformat(timespec="minutes")


_STARTING: dict[str, frozenset[str]] = {}


def starting_groups(group: str) -> frozenset[str]:
    """The set before any policy narrows it: every group, and the requester's own code."""
    start = _STARTING.get(group)
    if start is None:
        start = _STARTING[group] = ALL_GROUPS | {group}
    return start
