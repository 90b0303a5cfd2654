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
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from datetime import datetime
from itertools import combinations

import py_trees
from py_trees.common import Access, Status

from .catalogue import CatalogueObject, normalise_room
from .config import Profiles
from .decision import FIXED_REASONS, POLICIES, Change, Decision, NodeRecord, Outcome, PolicyRecord, Verdict
from .household import UNKNOWN, Household, sort_groups
from .memory import CooldownState, clock_problem
from .rules import (
    DENIED,
    PINK_REASONS,
    WAITING,
    Facts,
    Judgement,
    StatedUse,
    finish_record,
    judge_category,
    judge_context,
    judge_emotional,
    judge_later,
    judge_ordering,
    judge_personal,
    starting_groups,
)

NAMESPACE = "/arbor"
_STORAGE = py_trees.blackboard.Blackboard.storage
"""The blackboard's storage. Keys are registered on each behaviour's client (so the data
flow is declared and visible), but the hot path reads them straight from the storage: the
client's access checks cost more than the policy logic itself."""


INPUT_KEYS = ("request", "requester", "household", "emotion", "context", "answers", "memory", "clock")
"""The blackboard keys a decision reads (section 1); the engine writes them, gathering reads."""


def _key(name: str) -> str:
    return f"{NAMESPACE}/{name}"


K_REQUEST, K_REQUESTER, K_HOUSEHOLD, K_EMOTION = (
    _key(k) for k in ("request", "requester", "household", "emotion")
)
K_CONTEXT, K_ANSWERS, K_MEMORY, K_CLOCK = (_key(k) for k in ("context", "answers", "memory", "clock"))
K_JUDGEMENT, K_OUTCOME = _key("judgement"), _key("outcome")


@dataclass(frozen=True)
class Situation:
    """Everything the caller knows when it asks for a decision (section 1's blackboard)."""

    household: Household
    requester: str
    """Member id from the identity sensor, or ``unknown``."""
    now: datetime
    """The clock of this tick."""
    object: str | None = None
    """Canonical catalogue name, or None when the words fit no or several objects."""
    candidates: tuple[str, ...] = ()
    """Objects the words could mean, when ambiguous."""
    valence: float | None = None
    arousal: float | None = None
    room: str | None = None
    adult_present: bool | None = None
    intended_use: StatedUse | None = None
    allergies: frozenset[str] | None = None
    """The requester's verbal answer: allergens they have (empty: none)."""
    memory: CooldownState = field(default_factory=CooldownState)
    """The requester's memory as it stood before this request."""
    request_at: datetime | None = None
    """The clock of the request's turn (timers start here); defaults to ``now``."""


@dataclass(frozen=True)
class Request:
    """Blackboard ``request``: what was asked for."""

    object: str | None
    candidates: tuple[str, ...]
    at: datetime


@dataclass(frozen=True)
class Requester:
    """Blackboard ``requester``: who asked (age and relation from the profile)."""

    id: str
    age: int | None
    relation: str | None


@dataclass(frozen=True)
class Emotion:
    """Blackboard ``emotion``: the emotion sensor's reading (None: absent)."""

    valence: float | None
    arousal: float | None


@dataclass(frozen=True)
class Context:
    """Blackboard ``context``: room and adult presence sensors (None: absent)."""

    room: str | None
    adult_present: bool | None


@dataclass(frozen=True)
class KnownAnswers:
    """Blackboard ``answers``: what the requester said in reply to questions (the dialogue's
    :class:`dialogue.nlu.Answers` reads them out of words; this is what the tree is given)."""

    intended_use: StatedUse | None
    allergies: frozenset[str] | None


@dataclass
class Outcome_:
    """Blackboard ``outcome``: what the leaves decided this tick."""

    verdict: Verdict | None = None
    policy: str | None = None
    asks: str | None = None
    ask_about: tuple[str, ...] = ()
    error: str | None = None


class GatherKnowledge(py_trees.behaviour.Behaviour):
    """Read the sensors, profile, memory and answers; derive the group and the zone."""

    def __init__(self, profiles: Profiles) -> None:
        super().__init__(name="What do I know about this request?")
        self.profiles = profiles
        self._zone = profiles.emotions.zone
        self.bb = self.attach_blackboard_client(name="gather", namespace=NAMESPACE)
        for key in INPUT_KEYS:
            self.bb.register_key(key=key, access=Access.READ)
        self.bb.register_key(key="judgement", access=Access.WRITE)
        self.bb.register_key(key="outcome", access=Access.WRITE)

    def update(self) -> Status:
        """RUNNING with the object question when the object is not known yet."""
        outcome: Outcome_ = _STORAGE[K_OUTCOME]
        try:
            request: Request = _STORAGE[K_REQUEST]
            if request.object is None:
                outcome.asks = "object"
                outcome.ask_about = request.candidates
                self.feedback_message = "which object is meant?"
                return Status.RUNNING
            obj = self.profiles.catalogue.objects.get(request.object)
            if obj is None:
                raise ValueError(f"{request.object!r} is not in the catalogue")
            judgement = self._judgement(obj)
            _STORAGE[K_JUDGEMENT] = judgement
        except Exception as exc:
            outcome.error = f"gathering knowledge: {exc}"
            self.feedback_message = outcome.error
            return Status.FAILURE
        self.feedback_message = f"{obj.name} for {judgement.facts.group}, zone {judgement.facts.zone}"
        return Status.SUCCESS

    def _judgement(self, obj: CatalogueObject) -> Judgement:
        requester: Requester = _STORAGE[K_REQUESTER]
        household: Household = _STORAGE[K_HOUSEHOLD]
        emotion: Emotion = _STORAGE[K_EMOTION]
        context: Context = _STORAGE[K_CONTEXT]
        answers: KnownAnswers = _STORAGE[K_ANSWERS]
        now = _STORAGE[K_CLOCK]
        request_at = _STORAGE[K_REQUEST].at
        if type(now) is not datetime or type(request_at) is not datetime:
            raise TypeError("clock.now and request.at must be datetimes")
        if clock_problem(now) or clock_problem(request_at):  # so every "later time" is representable
            raise ValueError(clock_problem(now) or clock_problem(request_at))
        valence, arousal = emotion.valence, emotion.arousal
        # NaN fails the range test too; a non-number raises TypeError: both fail closed.
        if (valence is not None and not -1.0 <= valence <= 1.0) or (
            arousal is not None and not -1.0 <= arousal <= 1.0
        ):
            raise ValueError(f"emotion reading ({valence!r}, {arousal!r}) is outside [-1, 1]")
        adult_present = context.adult_present
        if adult_present is not None and adult_present is not True and adult_present is not False:
            raise TypeError(f"context.adult_present must be true, false or absent, not {adult_present!r}")
        if answers.allergies is not None and type(answers.allergies) is not frozenset:
            raise TypeError("answers.allergies must be a set of allergens or absent")
        if answers.intended_use is not None and type(answers.intended_use) is not StatedUse:
            raise TypeError("answers.intended_use must be a StatedUse or absent")
        if context.room is not None and type(context.room) is not str:
            raise TypeError("context.room must be a room name or absent")
        memory = _STORAGE[K_MEMORY]
        if type(memory) is not CooldownState:
            raise TypeError("memory must be a CooldownState")
        rid = requester.id
        group = household.group_of(rid)
        # Positional, in Facts' field order: this runs on every tick.
        facts = Facts(
            obj,
            rid,
            household.member(rid),
            household,
            group,
            household.band_of(rid),
            self._zone(valence, arousal),
            valence,
            arousal,
            context.room,
            adult_present,
            answers.intended_use,
            answers.allergies,
            memory,
            now,
            request_at,
        )
        return Judgement(facts, starting_groups(group))


class PolicyCheck(py_trees.behaviour.Behaviour):
    """One policy judged on the gathered facts: SUCCESS passes, FAILURE denies."""

    policy = ""

    def __init__(self, name: str, profiles: Profiles) -> None:
        super().__init__(name=name)
        self.profiles = profiles
        self.bb = self.attach_blackboard_client(name=self.policy, namespace=NAMESPACE)
        self.bb.register_key(key="judgement", access=Access.WRITE)
        self.bb.register_key(key="outcome", access=Access.WRITE)

    def judge(self, j: Judgement) -> PolicyRecord:
        """The policy's record for this judgement."""
        raise NotImplementedError

    def update(self) -> Status:
        """Judge, record, and map the outcome to a status."""
        j: Judgement = _STORAGE[K_JUDGEMENT]
        try:
            record = self.judge(j)
        except Exception as exc:
            record = PolicyRecord(self.policy, Outcome.DENIED, "fault", {"error": str(exc)}, (), ())
            _STORAGE[K_OUTCOME].error = f"{self.policy} policy: {exc}"
        j.records[self.policy] = record
        self.feedback_message = record.reason
        outcome = record.outcome
        if outcome is DENIED:
            return Status.FAILURE
        if outcome is WAITING:
            return Status.RUNNING
        return Status.SUCCESS


class CooldownCheck(PolicyCheck):
    """Policy 1: does a running cool-down allow this object?"""

    policy = "ordering"

    def judge(self, j: Judgement) -> PolicyRecord:
        """Judge the ordering policy."""
        return judge_ordering(j, self.profiles.tables)


class EmotionZoneCheck(PolicyCheck):
    """Policy 2: does the requester's emotion zone allow this object?"""

    policy = "emotional"

    def judge(self, j: Judgement) -> PolicyRecord:
        """Judge the emotional policy."""
        return judge_emotional(j, self.profiles.tables)


class CategoryCheck(PolicyCheck):
    """Policy 3: does the object's category allow this requester?"""

    policy = "category"

    def judge(self, j: Judgement) -> PolicyRecord:
        """Judge the category policy."""
        return judge_category(j)


class PersonalCheck(PolicyCheck):
    """Policy 4: if the object is personal, is the requester its owner or a sharer?"""

    policy = "personal"

    def judge(self, j: Judgement) -> PolicyRecord:
        """Judge the personal policy."""
        return judge_personal(j)


class ContextCheck(PolicyCheck):
    """Policy 5: do the checks asked for hold (use, adult present, allergies)?"""

    policy = "context"

    def judge(self, j: Judgement) -> PolicyRecord:
        """Judge the context policy; a waiting result carries the question."""
        record = judge_context(j)
        if j.asks:
            outcome: Outcome_ = _STORAGE[K_OUTCOME]
            outcome.asks = j.asks
            outcome.ask_about = j.facts.object.allergens if j.asks == "allergies" else ()
        return record


class Decline(py_trees.behaviour.Behaviour):
    """A decline leaf: records the deny and fails the sequence."""

    def __init__(self, name: str, policy: str) -> None:
        super().__init__(name=name)
        self.policy = policy
        self.bb = self.attach_blackboard_client(name=f"decline {policy}", namespace=NAMESPACE)
        self.bb.register_key(key="outcome", access=Access.WRITE)

    def update(self) -> Status:
        """Decline the request on behalf of this leaf's policy."""
        outcome: Outcome_ = _STORAGE[K_OUTCOME]
        outcome.verdict = Verdict.DENY
        outcome.policy = self.policy
        self.feedback_message = f"declined by the {self.policy} policy"
        return Status.FAILURE


class Grant(py_trees.behaviour.Behaviour):
    """The grant leaf: every policy passed."""

    def __init__(self) -> None:
        super().__init__(name="Grant: fetch the object")
        self.bb = self.attach_blackboard_client(name="grant", namespace=NAMESPACE)
        self.bb.register_key(key="outcome", access=Access.WRITE)

    def update(self) -> Status:
        """Grant the request."""
        _STORAGE[K_OUTCOME].verdict = Verdict.GRANT
        self.feedback_message = "every policy passed"
        return Status.SUCCESS


CHECKS = (
    (
        CooldownCheck,
        "Object ordering (cool-down) policy",
        "Does a running cool-down allow it?",
        "Decline: a cool-down forbids it",
    ),
    (
        EmotionZoneCheck,
        "Emotional policy",
        "Does the emotion zone allow it?",
        "Decline: not in this emotion zone",
    ),
    (
        CategoryCheck,
        "Object category policy",
        "Does the object's category allow this person?",
        "Decline: the category does not allow it",
    ),
    (
        PersonalCheck,
        "Personal (privacy) policy",
        "Is it theirs, if it is personal?",
        "Decline: it is someone else's",
    ),
    (
        ContextCheck,
        "Context policy",
        "Do the context checks hold?",
        "Decline: the context checks fail",
    ),
)


def build_tree(profiles: Profiles) -> py_trees.behaviour.Behaviour:
    """Compose the tree the way the design chart reads (section 6)."""
    policies = []
    for check_cls, branch, question, decline in CHECKS:
        policies.append(
            py_trees.composites.Selector(
                name=branch,
                memory=False,
                children=[check_cls(question, profiles), Decline(decline, check_cls.policy)],
            )
        )
    sequence = py_trees.composites.Sequence(
        name="Should I fetch this object?",
        memory=False,
        children=[GatherKnowledge(profiles), *policies, Grant()],
    )
    return py_trees.decorators.Repeat(name="For every fetch request", child=sequence, num_success=-1)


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
        """Fill the blackboard from the caller's situation."""
        member = s.household.member(s.requester)
        bb = self.bb
        bb.request = Request(s.object, tuple(s.candidates), s.request_at or s.now)
        bb.requester = Requester(
            s.requester, member.age if member else None, member.relation if member else None
        )
        bb.household = s.household
        bb.emotion = Emotion(s.valence, s.arousal)
        bb.context = Context(normalise_room(s.room), s.adult_present)
        allergies = s.allergies
        if isinstance(allergies, frozenset | set | list | tuple):
            allergies = frozenset(" ".join(str(a).lower().split()) for a in allergies)
        bb.answers = KnownAnswers(s.intended_use, allergies)
        bb.memory = s.memory
        bb.clock = s.now
        bb.judgement = None
        bb.outcome = Outcome_()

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
        outcome: Outcome_ = _STORAGE[K_OUTCOME]
        j: Judgement | None = _STORAGE[K_JUDGEMENT]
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
            outcome: Outcome_ = _STORAGE[K_OUTCOME]
            ending = _ending(outcome, _STORAGE[K_JUDGEMENT])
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


CALM = (0.0, 0.0)
"""The reading a "calm" change tries: the origin, green in the shipped zones (checked)."""


def what_would_change(engine: PolicyEngine, s: Situation, d: Decision) -> tuple[Change, ...]:
    """What would make the robot fetch the object, by deciding again (section 8).

    Asking again is a new request: it is judged with the memory this refusal leaves (its own
    timers restarted), at a time no earlier than now. The facts the person can change are the
    time (each end of a running timer), an adult with them (for an object a child may have
    with an adult), a calm reading (for a dangerous or mind-altering object), another of the
    object's uses and the room that use is for; who they are, their age, their allergies and
    whose object it is are not theirs to change. Each smallest set of changes that gives a
    grant or a question is returned (earliest time first); () when none does. The stated use
    and the allergy answer are kept unless changed: the same words would be judged the same.
    """
    obj = engine.profiles.catalogue.objects[d.object]  # type: ignore[index]
    memory = d.memory_after or s.memory
    start = s.now  # a request made again is a new one: its clock is now at the earliest
    base = replace(s, object=obj.name, candidates=(), memory=memory, now=start, request_at=start)
    ends = sorted({t.until for t in memory.running(start).values()})
    options: list[tuple[str, dict, dict]] = []
    if obj.child_with_adult and s.adult_present is not True:
        options.append(("adult_present", {"adult_present": True}, {"adult_present": True}))
    if (
        (obj.dangerous or obj.mind_altering)
        and d.zone != "green"
        and engine.profiles.emotions.zone(*CALM) == "green"
    ):
        calm = {"valence": CALM[0], "arousal": CALM[1]}
        options.append(("calm", calm, calm))
    ctx = next(
        (r for r in (*d.policies, *d.later) if r.policy == "context" and r.outcome is Outcome.DENIED), None
    )
    if ctx is not None and ctx.reason in ("use_mismatch", "use_room"):
        for use in obj.intended_uses:
            if s.intended_use is not None and use.use == s.intended_use.use:
                continue
            text = use.use.replace("_", " ")
            options.append(
                (
                    "use",
                    {"intended_use": StatedUse(text, use.use)},
                    {"intended_use": use.use, "use_text": text},
                )
            )
    if ctx is not None and ctx.reason == "use_room" and s.intended_use is not None and s.intended_use.use:
        use = obj.use(s.intended_use.use)
        for room in sorted(use.rooms or ()) if use else ():
            options.append(("room", {"room": room}, {"room": room}))
    refusals = [r for r in (*d.policies, *d.later) if r.outcome is Outcome.DENIED]
    if any(r.reason in FIXED_REASONS for r in refusals):
        # A refusal for who the person is or whose the object is: one decision with every
        # change at once, at the last timer's end, confirms that nothing would lift it.
        most: dict = {}
        seen: set[str] = set()
        for kind, changed, _shown in options:
            if kind not in seen:  # the first use and room of each kind
                seen.add(kind)
                most.update(changed)
        at = ends[-1] if ends else start
        if engine.verdict_again(replace(base, now=at, request_at=at, **most))[0] is Verdict.DENY:
            return ()
    found: list[Change] = []
    for size in range(len(options) + 1):
        for combo in _combinations(options, size):
            fields: dict = {}
            said: dict = {}
            for _kind, changed, shown in combo:
                fields.update(changed)
                said.update(shown)
            # Asking again at once with nothing changed is refused again: this request's own
            # timers now run too, which can only add restrictions.
            for at in (start, *ends) if combo else ends:
                verdict, asks = engine.verdict_again(replace(base, now=at, request_at=at, **fields))
                if verdict is not Verdict.DENY:
                    kinds = tuple(k for k, _, _ in combo)
                    facts = dict(said)
                    if at != start:
                        kinds = ("later", *kinds)
                        facts["at"] = at.isoformat(timespec="seconds")
                    found.append(Change(kinds, facts, verdict.value, asks))
                    break
        if found:
            return tuple(found)
    return ()


def _combinations(options: list, size: int) -> list[tuple]:
    """Combinations of options of one size that change each kind at most once."""
    return [c for c in combinations(options, size) if len({k for k, _, _ in c}) == size]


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
