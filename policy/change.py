"""What would change a refusal, found by deciding again (policy reference, section 8).

A refusal's account names the facts the person can change (the time, an adult with them, a
calm reading, another use, the room) that would lift it; each is checked by asking the tree
again (:meth:`policy.tree.PolicyEngine.verdict_again`), never guessed.
"""

from __future__ import annotations

from dataclasses import replace
from itertools import combinations
from typing import Protocol

from .blackboard import Situation
from .config import Profiles
from .decision import FIXED_REASONS, Change, Decision, Outcome, Verdict
from .rules import StatedUse


class Redecider(Protocol):
    """What deciding again needs of the engine (:class:`policy.tree.PolicyEngine` is one)."""

    profiles: Profiles

    def verdict_again(self, situation: Situation) -> tuple[Verdict, str | None]:
        """The verdict (and the question of an ask) the tree gives a situation."""
        ...


CALM = (0.0, 0.0)
"""The reading a "calm" change tries: the origin, green in the shipped zones (checked)."""


def what_would_change(engine: Redecider, s: Situation, d: Decision) -> tuple[Change, ...]:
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
