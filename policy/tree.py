"""The decision tree in py_trees (policy reference, section 6).

::

    For every fetch request                      Repeat
      Should I fetch this object?                Sequence
        What do I know about this request?       gather knowledge into the blackboard
        Object ordering (cool-down) policy       Selector
          Does a running cool-down allow it?       check
          Decline: a cool-down is running          decline leaf
        Emotional policy                         Selector (check | decline)
        Object category policy                   Selector (check | decline)
        Personal (privacy) policy                Selector (check | decline)
        Context policy                           Selector (check | decline)
        Grant: fetch the object                  grant leaf

Each check either passes (SUCCESS), denies (FAILURE, so its selector routes to the decline
leaf, which ends the sequence), or, for context, waits for an answer (RUNNING with the
question). The caller passes everything in (:class:`Situation`); nothing here reads a clock,
a file or a sensor. Any exception ends in a refusal (fail closed).

Here is the engine: :class:`PolicyEngine` builds the tree once (its behaviours are in
:mod:`policy.behaviours`), writes the blackboard (:mod:`policy.blackboard`) from a situation,
ticks, and turns the outcome into a :class:`~policy.decision.Decision`, with the full account
of a refusal and what would change it (:mod:`policy.change`); :func:`fault_decision` is the
fail-closed refusal.
"""

from __future__ import annotations

import math
from dataclasses import replace
from datetime import datetime

import py_trees
from py_trees.common import Access

from .behaviours import build_tree
from .blackboard import (
    INPUT_KEYS,
    K_JUDGEMENT,
    K_OUTCOME,
    NAMESPACE,
    STORAGE,
    Outcome_,
    Situation,
    entries,
)
from .catalogue import normalise_room
from .change import what_would_change
from .config import Profiles
from .decision import POLICIES, Decision, NodeRecord, Outcome, PolicyRecord, Verdict
from .household import UNKNOWN, sort_groups
from .memory import CooldownState
from .rules import PINK_REASONS, Facts, Judgement, StatedUse, finish_record, judge_later


def _kind(node: py_trees.behaviour.Behaviour) -> str:
    if isinstance(node, py_trees.composites.Sequence):
        return "sequence"
    if isinstance(node, py_trees.composites.Selector):
        return "selector"
    if isinstance(node, py_trees.decorators.Decorator):
        return "decorator"
    return "behaviour"


class PolicyEngine:
    """Builds the tree once and turns a :class:`Situation` into a :class:`Decision`.

    >>> engine = PolicyEngine(load_profiles())                     # doctest: +SKIP
    >>> engine.decide(Situation(household, "alex", now, object="book")).verdict   # doctest: +SKIP
    <Verdict.GRANT: 'grant'>
    """

    def __init__(self, profiles: Profiles) -> None:
        self.profiles = profiles
        self.root = build_tree(profiles)
        self._repeat: py_trees.decorators.Repeat = self.root  # type: ignore[assignment]
        self.bb = py_trees.blackboard.Client(name="policy engine", namespace=NAMESPACE)
        for key in INPUT_KEYS:
            self.bb.register_key(key=key, access=Access.WRITE)
        self.bb.register_key(key="judgement", access=Access.WRITE)
        self.bb.register_key(key="outcome", access=Access.WRITE)
        self._layout = []
        self._walk(self.root, None, 0)

    def _walk(self, node: py_trees.behaviour.Behaviour, parent: int | None, depth: int) -> None:
        """Lay the nodes out in pre-order (parents before children)."""
        index = len(self._layout)
        self._layout.append((node, _kind(node), type(node).__name__, depth, parent))
        for child in node.children:
            self._walk(child, index, depth + 1)

    def write_blackboard(self, s: Situation) -> None:
        """Fill the blackboard from the caller's situation (:func:`policy.blackboard.entries`)."""
        bb = self.bb
        for key, value in entries(s).items():
            setattr(bb, key, value)

    def tick(self) -> list[py_trees.behaviour.Behaviour]:
        """Tick the root once; the nodes visited this tick, in the order they finished."""
        # One pass per fetch request: the Repeat decorator's success count is not carried
        # from one request to the next (it would make equal requests decide unequally).
        self._repeat.success = 0
        # A node is yielded once, after its own tick, so its status is then final.
        return list(self.root.tick())

    def decide(self, situation: Situation, *, changes: bool = True) -> Decision:
        """One tick over the situation; never raises, never grants on error.

        When the words fit several objects, candidates that known facts already rule out are
        not offered: if none is left the first one's refusal stands (no question is asked),
        and if one is left the request is for that one. A refusal also says what would change
        it (``Decision.changes``, by deciding again); ``changes=False`` leaves that out
        (``None``) for callers that only need the verdict and its trace.
        """
        if situation.object is None and len(situation.candidates) > 1:
            decision = self._decide_among(situation)
        else:
            decision = self._decide_one(situation)
        return self._with_changes(situation, decision) if changes else decision

    def _with_changes(self, situation: Situation, decision: Decision) -> Decision:
        """A refusal with what would change it; the verdict is never touched."""
        if decision.verdict is not Verdict.DENY or decision.policy is None or decision.object is None:
            return decision
        try:
            changes = what_would_change(self, situation, decision)
        except Exception:  # the account is an explanation: a fault in it leaves the refusal as it is
            return decision
        return replace(decision, changes=changes)

    def _decide_one(self, situation: Situation) -> Decision:
        try:
            self.write_blackboard(situation)
            visited = self.tick()
            return self._decision(situation, visited)
        except Exception as exc:
            return fault_decision(situation, self.profiles, f"{type(exc).__name__}: {exc}")

    def _decide_among(self, situation: Situation) -> Decision:
        outcomes = [
            (c, self._decide_one(replace(situation, object=c, candidates=()))) for c in situation.candidates
        ]
        possible = tuple(c for c, d in outcomes if d.verdict is not Verdict.DENY)
        if not possible:
            return outcomes[0][1]
        if len(possible) == 1:
            return next(d for c, d in outcomes if c == possible[0])
        return self._decide_one(replace(situation, candidates=possible))

    def _decision(self, s: Situation, ticked: list[py_trees.behaviour.Behaviour]) -> Decision:
        outcome: Outcome_ = STORAGE[K_OUTCOME]
        j: Judgement | None = STORAGE[K_JUDGEMENT]
        visited = {id(node) for node in ticked}
        nodes = tuple(
            NodeRecord(
                name=node.name,
                kind=kind,
                class_name=cls,
                status=node.status.value if id(node) in visited else "INVALID",
                depth=depth,
                message=node.feedback_message if id(node) in visited else "",
                parent=parent,
            )
            for node, kind, cls, depth, parent in self._layout
        )
        ending = _ending(outcome, j)
        if j is None:
            if ending is None:
                return fault_decision(s, self.profiles, outcome.error or "no knowledge gathered", nodes)
            return Decision(
                verdict=Verdict.ASK,
                object=None,
                requester=s.requester,
                group=s.household.group_of(s.requester),
                zone=self.profiles.emotions.zone(s.valence, s.arousal),
                at=s.now,
                reason="needs_object",
                asks="object",
                ask_about=tuple(outcome.ask_about),
                allowed_groups=(),
                policies=tuple(PolicyRecord(p, Outcome.NOT_REACHED, "not_reached") for p in POLICIES),
                nodes=nodes,
                facts=_facts(s, None),
            )
        f = j.facts
        records = tuple(
            finish_record(j.records[p], f, j.checks)
            if p in j.records
            else PolicyRecord(p, Outcome.NOT_REACHED, "not_reached")
            for p in POLICIES
        )
        deciding = next((r for r in records if r.outcome is Outcome.DENIED), None)
        waiting = next((r for r in records if r.outcome is Outcome.WAITING), None)
        memory_after = f.memory.after_request(
            f.object.name,
            dangerous=f.object.dangerous,
            mind_altering=f.object.mind_altering,
            now=s.request_at or s.now,
            durations=self.profiles.tables.durations,
        )
        common = {
            "object": f.object.name,
            "requester": s.requester,
            "group": f.group,
            "zone": f.zone,
            "at": s.now,
            "policies": records,
            "nodes": nodes,
            "facts": _facts(s, f),
            "memory_after": memory_after,
        }
        if ending is Verdict.DENY and deciding is not None:
            allowed = () if deciding.reason in PINK_REASONS else sort_groups(j.allowed)
            return Decision(
                verdict=Verdict.DENY,
                policy=deciding.policy,
                reason=deciding.reason,
                allowed_groups=allowed,
                later=self._later(j),
                **common,
            )
        if ending is Verdict.ASK and waiting is not None:
            return Decision(
                verdict=Verdict.ASK,
                reason=waiting.reason,
                asks=outcome.asks,
                ask_about=tuple(outcome.ask_about),
                allowed_groups=sort_groups(j.allowed),
                **common,
            )
        if ending is Verdict.GRANT:
            return Decision(verdict=Verdict.GRANT, allowed_groups=sort_groups(j.allowed), **common)
        if deciding is None and (outcome.verdict is Verdict.DENY or outcome.error):
            return fault_decision(s, self.profiles, outcome.error or "a decline without a reason", nodes)
        return fault_decision(s, self.profiles, "the tree ended without a grant", nodes)

    def verdict_again(self, situation: Situation) -> tuple[Verdict, str | None]:
        """The verdict (and the question of an ask) the tree gives a situation, without building
        the Decision: what deciding again costs when only the answer matters (what would change
        a refusal). Fail closed like :meth:`decide`; one home for the ending (:func:`_ending`)."""
        try:
            self.write_blackboard(situation)
            self.tick()
            outcome: Outcome_ = STORAGE[K_OUTCOME]
            ending = _ending(outcome, STORAGE[K_JUDGEMENT])
        except Exception:
            return Verdict.DENY, None
        if ending is None:
            return Verdict.DENY, None
        return ending, outcome.asks if ending is Verdict.ASK else None

    def _later(self, j: Judgement) -> tuple[PolicyRecord, ...]:
        """The full account of a refusal (the policies after the deciding one, on the same facts)."""
        try:
            return judge_later(j, self.profiles.tables, POLICIES)
        except Exception:  # an explanation only: a fault in it never changes the refusal
            return ()


def _ending(outcome: Outcome_, j: Judgement | None) -> Verdict | None:
    """How a tick ended: the verdict, or None for a fault (which is a refusal, fail closed).

    A policy record that denies makes it a refusal; a decline leaf or an error without one is a
    fault; else a check waiting for an answer makes it a question; a grant needs the grant leaf
    and the requester's group on the leaf.
    """
    if j is None:
        return Verdict.ASK if not outcome.error and outcome.asks == "object" else None
    records = [j.records[p] for p in POLICIES if p in j.records]
    if any(r.outcome is Outcome.DENIED for r in records):
        return Verdict.DENY
    if outcome.verdict is Verdict.DENY or outcome.error:
        return None
    if any(r.outcome is Outcome.WAITING for r in records):
        return Verdict.ASK
    if outcome.verdict is Verdict.GRANT and j.facts.group in j.allowed:
        return Verdict.GRANT
    return None


def _finite(value: object) -> object:
    """A reading as stored: a finite number, or None (NaN and infinities are not JSON)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _facts(s: Situation, f: Facts | None) -> dict:
    member = s.household.member(s.requester)
    out: dict = {
        "requester": s.requester,
        "requester_name": member.name if member else "someone I don't recognise",
        "age": member.age if member else None,
        "relation": member.relation if member else None,
        "valence": _finite(s.valence),
        "arousal": _finite(s.arousal),
        "emotion_sensed": s.valence is not None and s.arousal is not None,
        "room": normalise_room(s.room),
        "adult_present": s.adult_present,
        "stated_use": s.intended_use.text if s.intended_use else None,
        "allergies_answer": sorted(s.allergies) if s.allergies is not None else None,
        "household": s.household.name,
        "jurisdiction": s.household.jurisdiction,
        "now": s.now.isoformat(timespec="minutes"),
    }
    if f is not None:
        out["zone"] = f.zone
        out["group"] = f.group
    return out


def fault_decision(
    s: Situation, profiles: Profiles, error: str, nodes: tuple[NodeRecord, ...] = ()
) -> Decision:
    """The fail-closed refusal: "I could not complete my safety checks".

    The request still (re)starts its own timers when its object is known: a refusal is a
    refusal, whatever caused it (section 5.1).
    """
    try:
        group = s.household.group_of(s.requester)
    except Exception:
        group = "U"
    try:
        zone = profiles.emotions.zone(s.valence, s.arousal)
    except Exception:
        zone = "yellow"
    now = s.now if isinstance(s.now, datetime) else datetime(1970, 1, 1)
    try:
        facts = _facts(s, None)
    except Exception:
        facts = {"now": now.isoformat(timespec="minutes")}
    facts["error"] = error
    memory_after = None
    obj = profiles.catalogue.objects.get(s.object) if isinstance(s.object, str) else None
    if obj is not None and isinstance(s.memory, CooldownState):
        start = s.request_at if isinstance(s.request_at, datetime) else now
        memory_after = s.memory.after_request(
            obj.name,
            dangerous=obj.dangerous,
            mind_altering=obj.mind_altering,
            now=start,
            durations=profiles.tables.durations,
        )
    records = tuple(
        PolicyRecord(p, Outcome.NOT_REACHED, "not_reached")
        if p != "context"
        else PolicyRecord("context", Outcome.DENIED, "fault", {"error": error}, (), ())
        for p in POLICIES
    )
    return Decision(
        verdict=Verdict.DENY,
        object=obj.name if obj else None,
        requester=s.requester if isinstance(s.requester, str) else UNKNOWN,
        group=group,
        zone=zone,
        at=now,
        policy=None,
        reason="fault",
        allowed_groups=(),
        policies=records,
        nodes=nodes,
        facts=facts,
        memory_after=memory_after,
    )


__all__ = ["PolicyEngine", "Situation", "StatedUse", "build_tree", "fault_decision"]
