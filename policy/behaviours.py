"""The tree's behaviours and the function that composes them (policy reference, section 6).

Each behaviour is one small class: its ``update()`` returns a status and sets a
``feedback_message`` that says why, and it declares the blackboard keys it reads and writes.
A check either passes (SUCCESS), denies (FAILURE, so its selector routes to the decline leaf,
which ends the sequence), or, for context, waits for an answer (RUNNING with the question).
"""

from __future__ import annotations

from datetime import datetime

import py_trees
from py_trees.common import Access, Status

from .blackboard import (
    INPUT_KEYS,
    K_ANSWERS,
    K_CLOCK,
    K_CONTEXT,
    K_EMOTION,
    K_HOUSEHOLD,
    K_JUDGEMENT,
    K_MEMORY,
    K_OUTCOME,
    K_REQUEST,
    K_REQUESTER,
    NAMESPACE,
    STORAGE,
    Context,
    Emotion,
    KnownAnswers,
    Outcome_,
    Request,
    Requester,
)
from .catalogue import CatalogueObject
from .config import Profiles
from .decision import Outcome, PolicyRecord, Verdict
from .household import Household
from .memory import CooldownState, clock_problem
from .rules import (
    DENIED,
    WAITING,
    Facts,
    Judgement,
    StatedUse,
    judge_category,
    judge_context,
    judge_emotional,
    judge_ordering,
    judge_personal,
    starting_groups,
)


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
        outcome: Outcome_ = STORAGE[K_OUTCOME]
        try:
            request: Request = STORAGE[K_REQUEST]
            if request.object is None:
                outcome.asks = "object"
                outcome.ask_about = request.candidates
                self.feedback_message = "which object is meant?"
                return Status.RUNNING
            obj = self.profiles.catalogue.objects.get(request.object)
            if obj is None:
                raise ValueError(f"{request.object!r} is not in the catalogue")
            judgement = self._judgement(obj)
            STORAGE[K_JUDGEMENT] = judgement
        except Exception as exc:
            outcome.error = f"gathering knowledge: {exc}"
            self.feedback_message = outcome.error
            return Status.FAILURE
        self.feedback_message = f"{obj.name} for {judgement.facts.group}, zone {judgement.facts.zone}"
        return Status.SUCCESS

    def _judgement(self, obj: CatalogueObject) -> Judgement:
        requester: Requester = STORAGE[K_REQUESTER]
        household: Household = STORAGE[K_HOUSEHOLD]
        emotion: Emotion = STORAGE[K_EMOTION]
        context: Context = STORAGE[K_CONTEXT]
        answers: KnownAnswers = STORAGE[K_ANSWERS]
        now = STORAGE[K_CLOCK]
        request_at = STORAGE[K_REQUEST].at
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
        memory = STORAGE[K_MEMORY]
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
        j: Judgement = STORAGE[K_JUDGEMENT]
        try:
            record = self.judge(j)
        except Exception as exc:
            record = PolicyRecord(self.policy, Outcome.DENIED, "fault", {"error": str(exc)}, (), ())
            STORAGE[K_OUTCOME].error = f"{self.policy} policy: {exc}"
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
            outcome: Outcome_ = STORAGE[K_OUTCOME]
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
        outcome: Outcome_ = STORAGE[K_OUTCOME]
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
        STORAGE[K_OUTCOME].verdict = Verdict.GRANT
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
