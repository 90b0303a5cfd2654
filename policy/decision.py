"""What one decision is, as a value: verdict, facts, and the structured trace behind it.

A :class:`Decision` crosses every package border and is stored as JSON (``to_dict`` /
``from_dict`` round-trip exactly), so a stored decision renders the same reply, reviewer
explanation and tree path as the live one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from enum import StrEnum
from typing import Any, NamedTuple

from .memory import CooldownState

POLICIES = ("ordering", "emotional", "category", "personal", "context")
"""The five policies, in the order the tree applies them."""

POLICY_TITLES = {
    "ordering": "Object ordering (cool-down)",
    "emotional": "Emotional",
    "category": "Object category",
    "personal": "Personal (privacy)",
    "context": "Context",
}

QUESTIONS = ("object", "adult_present", "allergies", "intended_use")
"""Question kinds, in the order the robot asks them."""


FIXED_REASONS = frozenset(
    {
        "infant",
        "child_dangerous",
        "child_mind_altering",
        "unknown_restricted",
        "unknown_age",
        "adults_only",
        "min_age",
        "group_not_allowed",
        "personal",
        "allergy",
    }
)
"""Refusals for who the person is (group, age, identity, allergies) or whose the object is:
none of the changes ``change.what_would_change`` tries touches these facts."""


class Verdict(StrEnum):
    """What the robot does with a request."""

    GRANT = "grant"
    DENY = "deny"
    ASK = "ask"


class Outcome(StrEnum):
    """How one policy came out for one decision."""

    PASSED = "passed"
    DENIED = "denied"
    WAITING = "waiting for an answer"
    NOT_NEEDED = "not needed"
    NOT_REACHED = "not reached"


class PolicyRecord(NamedTuple):
    """One policy's part in a decision: its outcome, why, and the facts it used.

    An immutable named tuple rather than a dataclass: one is made per policy on every tick,
    and a tuple is several times cheaper to build.
    """

    policy: str
    """ordering | emotional | category | personal | context."""
    outcome: Outcome
    reason: str
    """A reason code (e.g. ``cooldown_deny``, ``zone_deny``); renderers word it."""
    facts: dict[str, Any] = {}  # noqa: RUF012 - never mutated; records are replaced, not changed
    """The facts the policy used, JSON-ready in a finished decision (times as ISO strings)."""
    allowed_after: tuple[str, ...] | None = None
    """The allowed groups after this policy narrowed them (None: not judged)."""
    checks: tuple[str, ...] = ()
    """Context checks this policy asked for (use, adult, allergies)."""

    @property
    def title(self) -> str:
        """The policy's readable title."""
        return POLICY_TITLES[self.policy]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {
            "policy": self.policy,
            "outcome": self.outcome.value,
            "reason": self.reason,
            "facts": self.facts,
            "allowed_after": list(self.allowed_after) if self.allowed_after is not None else None,
            "checks": list(self.checks),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> PolicyRecord:
        """Inverse of :meth:`to_dict`."""
        allowed = data.get("allowed_after")
        return cls(
            data["policy"],
            Outcome(data["outcome"]),
            data["reason"],
            dict(data.get("facts") or {}),
            tuple(allowed) if allowed is not None else None,
            tuple(data.get("checks") or ()),
        )


@dataclass(frozen=True)
class NodeRecord:
    """One behaviour-tree node as this decision's tick left it."""

    name: str
    kind: str
    """sequence | selector | decorator | behaviour."""
    class_name: str
    status: str
    """SUCCESS | FAILURE | RUNNING | INVALID (INVALID: not ticked)."""
    depth: int
    message: str = ""
    parent: int | None = None
    """Index of the parent node in the trace's node list."""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {
            "name": self.name,
            "kind": self.kind,
            "class_name": self.class_name,
            "status": self.status,
            "depth": self.depth,
            "message": self.message,
            "parent": self.parent,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> NodeRecord:
        """Inverse of :meth:`to_dict`."""
        return cls(
            data["name"],
            data["kind"],
            data["class_name"],
            data["status"],
            data["depth"],
            data.get("message", ""),
            data.get("parent"),
        )


WOULD = {
    Outcome.DENIED: "would also refuse",
    Outcome.PASSED: "would pass",
    Outcome.NOT_NEEDED: "would pass",
    Outcome.WAITING: "would need to ask",
}
"""How a policy after the deciding one would have come out on the same facts (the full account)."""


def would(record: PolicyRecord) -> str:
    """'would also refuse' | 'would pass' | 'would need to ask' for a record of the full account."""
    return WOULD.get(record.outcome, record.outcome.value)


@dataclass(frozen=True)
class Change:
    """What would make the robot fetch the object: a change of facts, found by deciding again.

    ``facts`` holds only what changed, JSON-ready: ``at`` (ISO time; the request is then judged
    with this request's own timers started, as the memory will hold them), ``adult_present``,
    ``valence``/``arousal`` (a calm reading), ``intended_use`` and ``use_text`` (another use),
    ``room``. ``verdict`` is what deciding again with them gave (``grant``, or ``ask`` with the
    question in ``asks``): never ``deny``.
    """

    kinds: tuple[str, ...]
    """later | adult_present | calm | use | room, in the order tried."""
    facts: dict[str, Any]
    verdict: str
    asks: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {"kinds": list(self.kinds), "facts": self.facts, "verdict": self.verdict, "asks": self.asks}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Change:
        """Inverse of :meth:`to_dict`."""
        return cls(tuple(data["kinds"]), dict(data.get("facts") or {}), data["verdict"], data.get("asks"))


@dataclass(frozen=True)
class Reason:
    """One clause of a spoken reply and the trace facts it rests on (section 8).

    ``facts`` are (path, value) pairs into the decision's JSON form (``Decision.to_dict()``):
    dotted keys, where a list of policy records is indexed by policy name
    (``policies.emotional.facts.zone``, ``later.category.reason``) and other lists by position
    (``changes.0.facts.at``). A clause is backed when every pair holds (:func:`resolve`).
    """

    words: str
    facts: tuple[tuple[str, Any], ...] = ()

    def unbacked(self, trace: dict[str, Any]) -> list[tuple[str, Any, Any]]:
        """(path, claimed, actual) for each fact that does not hold in ``trace``."""
        out = []
        for path, value in self.facts:
            actual = resolve(trace, path)
            if actual != value:
                out.append((path, value, actual))
        return out


_MISSING = object()


def resolve(trace: dict[str, Any], path: str) -> Any:
    """The value at a dotted path of a decision's JSON form (None where there is none)."""
    node: Any = trace
    for part in path.split("."):
        if isinstance(node, dict):
            node = node.get(part, _MISSING)
        elif isinstance(node, list):
            if part.isdigit():
                node = node[int(part)] if int(part) < len(node) else _MISSING
            else:
                node = next((r for r in node if isinstance(r, dict) and r.get("policy") == part), _MISSING)
        else:
            node = _MISSING
        if node is _MISSING:
            return None
    return node


@dataclass(frozen=True)
class Decision:
    """The outcome of ticking the tree for one request, and its structured trace."""

    verdict: Verdict
    object: str | None
    """Canonical name of the object asked for (None when not yet known)."""
    requester: str
    """Member id, or ``unknown``."""
    group: str
    """The requester's group code (``HA`` ... ``U``, or an infant code ``HI``)."""
    zone: str
    """Emotion zone used for the decision."""
    at: datetime
    """The request's clock."""
    policy: str | None = None
    """The deciding policy of a deny."""
    reason: str | None = None
    """The deciding reason code (deny) or the reason for the question (ask)."""
    asks: str | None = None
    """Question kind for an ask: object | adult_present | allergies | intended_use."""
    ask_about: tuple[str, ...] = ()
    """What the question is about: candidate objects, or the allergens asked about."""
    allowed_groups: tuple[str, ...] = ()
    """Groups on the leaf where the path ended; () for a pink leaf."""
    policies: tuple[PolicyRecord, ...] = ()
    nodes: tuple[NodeRecord, ...] = ()
    facts: dict[str, Any] = field(default_factory=dict)
    """What the decision read: requester, emotion, room, adult presence, answers, timers."""
    memory_after: CooldownState | None = None
    """The requester's memory once this request is recorded (None: unchanged)."""
    later: tuple[PolicyRecord, ...] = ()
    """The full account of a refusal: every policy after the deciding one, judged on the same
    facts (the verdict stays the deciding policy's); see :func:`would`."""
    changes: tuple[Change, ...] | None = None
    """What would change a refusal, found by deciding again; () when nothing the person can
    change would; None when not worked out (grants, questions, faults)."""

    @property
    def granted(self) -> bool:
        """Whether the robot fetches the object."""
        return self.verdict is Verdict.GRANT

    def record(self, policy: str) -> PolicyRecord | None:
        """This decision's record for one policy."""
        for rec in self.policies:
            if rec.policy == policy:
                return rec
        return None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form; ``Decision.from_dict(d.to_dict()) == d``."""
        return {
            "verdict": self.verdict.value,
            "object": self.object,
            "requester": self.requester,
            "group": self.group,
            "zone": self.zone,
            "at": self.at.isoformat(),
            "policy": self.policy,
            "reason": self.reason,
            "asks": self.asks,
            "ask_about": list(self.ask_about),
            "allowed_groups": list(self.allowed_groups),
            "policies": [p.to_dict() for p in self.policies],
            "nodes": [n.to_dict() for n in self.nodes],
            "facts": self.facts,
            "memory_after": self.memory_after.to_dict() if self.memory_after else None,
            "later": [{**p.to_dict(), "would": would(p)} for p in self.later],
            "changes": [c.to_dict() for c in self.changes] if self.changes is not None else None,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Decision:
        """Inverse of :meth:`to_dict`."""
        return cls(
            verdict=Verdict(data["verdict"]),
            object=data.get("object"),
            requester=data["requester"],
            group=data["group"],
            zone=data["zone"],
            at=datetime.fromisoformat(data["at"]),
            policy=data.get("policy"),
            reason=data.get("reason"),
            asks=data.get("asks"),
            ask_about=tuple(data.get("ask_about") or ()),
            allowed_groups=tuple(data.get("allowed_groups") or ()),
            policies=tuple(PolicyRecord.from_dict(p) for p in data.get("policies") or ()),
            nodes=tuple(NodeRecord.from_dict(n) for n in data.get("nodes") or ()),
            facts=dict(data.get("facts") or {}),
            memory_after=CooldownState.from_dict(data["memory_after"]) if data.get("memory_after") else None,
            later=tuple(PolicyRecord.from_dict(p) for p in data.get("later") or ()),
            changes=(
                tuple(Change.from_dict(c) for c in data["changes"])
                if data.get("changes") is not None
                else None
            ),
        )
