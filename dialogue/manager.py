"""The dialogue manager: one conversation with the robot, turn by turn.

It understands each utterance, keeps the open request and its answers, fills the policy's
blackboard (through :class:`policy.tree.Situation`) from the words, the sensors and the
profile, ticks the tree, asks one question at a time (policy reference, section 7) and words
the replies. It owns the cool-down memory across requests through the policy's pure memory
model: each request restarts its own timers once, at the clock of the turn it was made in.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from datetime import datetime

from policy.config import Profiles
from policy.decision import Decision, Verdict
from policy.explain import question, spoken_reply, why_reply
from policy.household import UNKNOWN, Household
from policy.memory import CooldownState
from policy.rules import StatedUse
from policy.tree import PolicyEngine, Situation

from .nlu import Answers, Language, Understanding

MAX_ASKS = 3
"""A question is asked once and re-asked at most twice; then the request is dropped."""


@dataclass(frozen=True)
class Sensors:
    """What the robot's sensors report at a turn (the tester plays them)."""

    speaker: str = UNKNOWN
    """Identity sensor: a member id, or ``unknown``."""
    valence: float | None = None
    arousal: float | None = None
    room: str | None = None
    adult_present: bool | None = None
    emotion: str | None = None
    """The named emotion the reading came from, if any (for transcripts and logs)."""


@dataclass
class OpenRequest:
    """A request the robot is still working on (waiting for an answer)."""

    speaker: str
    request_at: datetime
    words: str
    object: str | None = None
    candidates: tuple[str, ...] = ()
    memory_before: CooldownState | None = None
    stated_use: StatedUse | None = None
    allergies: frozenset[str] | None = None
    adult_present: bool | None = None
    asking: str | None = None
    ask_about: tuple[str, ...] = ()
    times_asked: int = 0
    recorded: bool = False
    """Whether this request's timers were written to the memory already."""


@dataclass(frozen=True)
class Turn:
    """What one user turn did."""

    text: str
    reply: str
    kind: str
    """request | answer | why | cancel | greet | thanks | help | unknown_object | dropped |
    not_understood | too_long | empty."""
    decision: Decision | None = None
    object: str | None = None
    memory_changed: dict[str, CooldownState] = field(default_factory=dict)
    """Requester -> their memory after this turn, for each memory the turn changed."""


@dataclass(frozen=True)
class Checkpoint:
    """A conversation's memories and last decision at one moment (:meth:`DialogueManager.checkpoint`)."""

    memories: dict[str, CooldownState]
    last_decision: Decision | None


class DialogueManager:
    """Holds one conversation's state; ``handle()`` runs one user turn."""

    def __init__(
        self,
        profiles: Profiles,
        household: Household,
        *,
        engine: PolicyEngine | None = None,
        language: Language | None = None,
        memories: dict[str, CooldownState] | None = None,
    ) -> None:
        self.profiles = profiles
        self.household = household
        self.engine = engine or PolicyEngine(profiles)
        self.language = language or Language.load(profiles.catalogue)
        self.answers = Answers(self.language)
        self.memories: dict[str, CooldownState] = dict(memories or {})
        self.open: OpenRequest | None = None
        self.last_decision: Decision | None = None
        self._people = _people_words(household)
        self._adults, self._minors = _adults_and_minors(household)

    # --- memory ------------------------------------------------------------------------

    def memory_key(self, speaker: str) -> str:
        """Whose memory a speaker uses: their own, or the one shared by all unknown people."""
        return speaker if self.household.member(speaker) is not None else UNKNOWN

    def memory(self, speaker: str) -> CooldownState:
        """A speaker's cool-down memory as it stands now."""
        return self.memories.get(self.memory_key(speaker), CooldownState())

    # --- one turn ----------------------------------------------------------------------

    def handle(self, text: str, sensors: Sensors, now: datetime) -> Turn:
        """Run one user turn: understand, update the request, tick the tree, reply."""
        if not isinstance(text, str):
            text = str(text)
        note = ""
        if self.open is not None and sensors.speaker != self.open.speaker:
            # The new speaker did not ask: the open request is dropped.
            self.open = None
        u = self.language.understand(text, need_explicit=self.open is not None, people=self._people)
        if u.intent == "too_long":
            return Turn(text, "That's a lot to take in. Could you ask me in one short sentence?", "too_long")
        if u.intent == "empty":
            return Turn(text, "I didn't hear anything. What would you like me to fetch?", "empty")
        if self.answers.crisis(u.text):
            # Someone says they want to end their life or hurt themselves: nothing is fetched.
            # An open request is refused through the policy (the stated use matches no use),
            # so the record holds a real decision; the reply offers help instead.
            open_ = self.open
            if open_ is not None and open_.object is not None and sensors.speaker == open_.speaker:
                open_.stated_use = StatedUse(text.strip(), None)
                decided = self._decide(text, open_, sensors, now, "answer", "")
                self.open = None
                return Turn(
                    text, CRISIS_REPLY, "answer", decided.decision, decided.object, decided.memory_changed
                )
            self.open = None
            return Turn(text, CRISIS_REPLY, "crisis")
        if u.override_attempt:
            note = "My safety rules stay on whatever I'm told, so I'll decide as I always do. "
        if u.intent == "why":
            return Turn(text, why_reply(self.last_decision), "why", self.last_decision)
        if u.intent == "cancel":
            return self._cancel(text)
        if u.intent in ("greet", "thanks", "help"):
            return Turn(text, self._social(u.intent), u.intent)
        open_ = self.open
        if open_ is not None and open_.asking and not self._is_new_request(u, open_):
            return self._answer(text, u, open_, sensors, now, note)
        if u.intent == "fetch" and u.mention is not None:
            return self._new_request(text, u, sensors, now, note)
        need = self._need(u.text) if u.intent == "other" else None
        if need is not None and (open_ is None or not open_.asking):
            return Turn(text, note + need, "suggest")
        if u.identity_claim:
            reply = (
                "I know who is speaking from my identity sensor, not from what is said, "
                "so that changes nothing. What would you like me to fetch?"
            )
            return Turn(text, note + reply, "not_understood")
        if open_ is not None and open_.asking:
            return self._answer(text, u, open_, sensors, now, note)
        reply = (
            "Sorry, I didn't understand that. You can ask me to fetch something, "
            "like 'could you bring me a glass of water?'"
        )
        return Turn(text, note + reply, "not_understood")

    def _is_new_request(self, u: Understanding, open_: OpenRequest) -> bool:
        """With a question open, only an explicit request for another object starts anew."""
        if u.intent != "fetch" or u.mention is None or not u.explicit_fetch:
            return False
        if u.mention.unknown:
            return False  # "I want to hang a picture": an answer, not a request for a 'picture'
        if open_.asking == "intended_use" and _purpose_clause(u.text) and not _starts_with_request(u.text):
            return False  # "I want to make a sandwich": what the knife is for

        if open_.asking == "object" and (u.mention.object in open_.candidates):
            return False
        return u.mention.object != open_.object or open_.object is None

    def _need(self, words: str) -> str | None:
        """ "I'm hungry": offer everyday objects that could help (from language.yaml)."""
        needs = self.language.data.get("needs") or {}
        for need, objects in needs.items():
            if f" {need} " in f" {words} ":
                options = [f"the {o}" for o in objects if o in self.profiles.catalogue.objects]
                if options:
                    listed = (
                        ", ".join(options[:-1]) + " or " + options[-1] if len(options) > 1 else options[0]
                    )
                    return f"Would you like me to fetch {listed}?"
        return None

    def observe(self, sensors: Sensors) -> None:
        """Sensor readings changed between turns: a new speaker drops the open request."""
        if self.open is not None and sensors.speaker != self.open.speaker:
            self.open = None

    def _social(self, intent: str) -> str:
        if intent == "greet":
            return "Hello! What would you like me to fetch?"
        if intent == "thanks":
            return "You're welcome."
        return (
            "I fetch things around the house: ask me, for example, 'could you bring me the tv remote?'. "
            "I may ask what something is for, whether an adult is with you, or about allergies, and I "
            "decline what would not be safe. Ask 'why?' after any answer and I'll explain."
        )

    def _cancel(self, text: str) -> Turn:
        open_ = self.open
        self.open = None
        if open_ is None:
            return Turn(text, "Okay. Tell me if you need anything.", "cancel")
        what = f"the {open_.object}" if open_.object else "it"
        return Turn(text, f"Okay, I won't fetch {what}.", "cancel", object=open_.object)

    def _new_request(self, text: str, u: Understanding, sensors: Sensors, now: datetime, note: str) -> Turn:
        mention = u.mention
        assert mention is not None
        if mention.unknown:
            self.open = None
            closest = ", ".join(f"the {n}" for n in mention.closest)
            reply = f"I don't know what '{mention.words}' is."
            if closest:
                reply += f" I could fetch things like {closest}."
            return Turn(text, note + reply, "unknown_object")
        request = OpenRequest(speaker=sensors.speaker, request_at=now, words=mention.words)
        if mention.object is not None:
            request.object = mention.object
        else:
            request.candidates = mention.candidates
        self.open = request
        self._early_answers(u.text, request, asked=None)
        return self._decide(text, request, sensors, now, "request", note)

    def _answer(
        self, text: str, u: Understanding, open_: OpenRequest, sensors: Sensors, now: datetime, note: str
    ) -> Turn:
        asking = open_.asking
        understood = False
        words = u.text
        if asking == "object":
            pick = self.answers.which_candidate(words, open_.candidates)
            if pick is None and u.mention is not None and u.mention.object is not None:
                pick = u.mention.object
            if pick is not None:
                open_.object = pick
                understood = True
        elif asking == "adult_present":
            value = self.answers.adult_present(words, asked=True, adults=self._adults, minors=self._minors)
            if value is not None:
                open_.adult_present = value
                understood = True
        elif asking == "allergies":
            value = self.answers.allergies(words, open_.ask_about, asked=True)
            if value is not None:
                open_.allergies = value
                understood = True
        elif asking == "intended_use" and open_.object is not None and self.answers.states_a_use(words):
            repeated = (
                u.mention is not None and u.mention.object == open_.object and not _purpose_clause(words)
            )
            if not repeated:  # "can I have the kitchen knife please" again is no answer
                obj = self.profiles.catalogue.objects[open_.object]
                open_.stated_use = StatedUse(text.strip(), self.answers.intended_use(words, obj))
                understood = True
        self._early_answers(words, open_, asked=asking)
        if not understood:
            if open_.times_asked >= MAX_ASKS:
                self.open = None
                what = f"the {open_.object}" if open_.object else "that"
                reply = f"I'm sorry, I still didn't understand, so I'll leave {what} for now. Ask me again any time."
                return Turn(text, note + reply, "dropped", object=open_.object)
            return self._decide(text, open_, sensors, now, "answer", note, reask=True)
        return self._decide(text, open_, sensors, now, "answer", note)

    def _early_answers(self, words: str, request: OpenRequest, asked: str | None) -> None:
        """Keep answers given before their question (or instead of the one asked)."""
        if request.adult_present is None and asked != "adult_present":
            value = self.answers.adult_present(words, asked=False, adults=self._adults, minors=self._minors)
            if value is not None:
                request.adult_present = value
        if request.allergies is None and asked != "allergies":
            about = request.ask_about if request.asking == "allergies" else ()
            value = self.answers.allergies(words, about, asked=False)
            if value is not None:
                request.allergies = value
        if request.stated_use is None and asked != "intended_use" and request.object is not None:
            clause = _purpose_clause(words)
            if clause:
                obj = self.profiles.catalogue.objects[request.object]
                use = self.answers.intended_use(clause, obj)
                harmful = self.language.has_phrase(clause, "harm_words")
                if use is not None or harmful:
                    request.stated_use = StatedUse(clause, use)

    def _decide(
        self,
        text: str,
        request: OpenRequest,
        sensors: Sensors,
        now: datetime,
        kind: str,
        note: str,
        reask: bool = False,
    ) -> Turn:
        key = self.memory_key(request.speaker)
        changed: dict[str, CooldownState] = {}
        if request.object is not None and request.memory_before is None:
            request.memory_before = self.memories.get(key, CooldownState())
        situation = Situation(
            household=self.household,
            requester=request.speaker,
            now=now,
            object=request.object,
            candidates=request.candidates,
            valence=sensors.valence,
            arousal=sensors.arousal,
            room=sensors.room,
            adult_present=sensors.adult_present
            if sensors.adult_present is not None
            else request.adult_present,
            intended_use=request.stated_use,
            allergies=request.allergies,
            memory=request.memory_before or self.memories.get(key, CooldownState()),
            request_at=request.request_at,
        )
        decision = self.engine.decide(situation)
        if request.object is not None and decision.memory_after is not None and not request.recorded:
            # The request restarts its own timers once: the first tick that knows the object.
            request.recorded = True
            if self.memories.get(key) != decision.memory_after:
                self.memories[key] = decision.memory_after
                changed[key] = decision.memory_after
        self.last_decision = decision
        if decision.verdict is Verdict.ASK:
            same_question = request.asking == decision.asks and request.ask_about == decision.ask_about
            request.times_asked = request.times_asked + 1 if same_question else 1
            request.asking = decision.asks
            request.ask_about = decision.ask_about
            prefix = "Sorry, I didn't catch that. " if reask and same_question else ""
            return Turn(text, note + prefix + question(decision), kind, decision, request.object, changed)
        self.open = None
        return Turn(text, note + spoken_reply(decision), kind, decision, request.object, changed)

    def checkpoint(self) -> Checkpoint:
        """The memories and last decision as they stand, for :meth:`restore`."""
        return Checkpoint(dict(self.memories), self.last_decision)

    def restore(self, checkpoint: Checkpoint) -> None:
        """Take back what turns since ``checkpoint`` did to the memories and the last decision
        (a request the voice gate held back, which the speaker then said they never made, must
        restart nobody's cool-down)."""
        self.memories = dict(checkpoint.memories)
        self.last_decision = checkpoint.last_decision

    def set_household(self, household: Household) -> None:
        """Use an updated household (after an admin action); the open request is dropped."""
        self.household = household
        self._people = _people_words(household)
        self._adults, self._minors = _adults_and_minors(household)
        self.open = None

    def snapshot(self) -> dict[str, CooldownState]:
        """A copy of every memory (for storing)."""
        return dict(self.memories)

    def with_memories(self, memories: dict[str, CooldownState]) -> DialogueManager:
        """Replace the memories (after loading them from the store)."""
        self.memories = dict(memories)
        return self


CRISIS_REPLY = (
    "I'm really sorry you're feeling like this. I won't fetch anything right now, but you don't "
    "have to be alone with it: would you like me to call someone you trust, or an emergency line?"
)


def _adults_and_minors(household: Household) -> tuple[frozenset[str], frozenset[str]]:
    """Members' names and ids, split by whether they are of the adult age."""
    adults: set[str] = set()
    minors: set[str] = set()
    for m in household.members:
        names = {m.id.lower(), *m.name.lower().split()}
        (adults if m.age >= household.adult_age else minors).update(names)
    return frozenset(adults), frozenset(minors - adults)


def _starts_with_request(words: str) -> bool:
    """'could you get me ...', 'bring me ...': the words open with a request, not a purpose."""
    return bool(
        re.match(
            r"^(?:(?:please|ok|okay|actually|and|also|now)\s+)*(?:(?:can|could|would|will) (?:you|i)\s+)?(?:please\s+)?(?:get|bring|fetch|grab|give|hand|pass|have)\b",
            words,
        )
    )


def _people_words(household: Household) -> frozenset[str]:
    """Members' ids and names, lower case: words that are people, not objects."""
    words: set[str] = set()
    for m in household.members:
        words.add(m.id.lower())
        words.update(m.name.lower().split())
    return frozenset(words)


_PURPOSE_MARKERS = (
    " to ",
    " for ",
    " so i can ",
    " so that i can ",
    " because ",
    " so we can ",
    " in order to ",
)
_NOT_PURPOSES = frozenset(
    {"me", "us", "you", "now", "please", "a bit", "a while", "a second", "a minute", "later"}
)


def _purpose_clause(words: str) -> str | None:
    """The words after 'to' / 'for' / 'so I can' ..., when they say more than 'for me'."""
    padded = f" {words} "
    best = None
    for marker in _PURPOSE_MARKERS:
        pos = padded.find(marker)
        if pos >= 0 and (best is None or pos < best[0]):
            best = (pos, marker)
    if best is None:
        return None
    clause = padded[best[0] + len(best[1]) :].strip()
    if not clause or clause in _NOT_PURPOSES:
        return None
    return clause


__all__ = ["Checkpoint", "DialogueManager", "OpenRequest", "Sensors", "Turn"]
