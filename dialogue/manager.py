"""The dialogue manager: one conversation with the robot, turn by turn.

It understands each utterance, keeps the open request and its answers, fills the policy's
blackboard (through :class:`policy.tree.Situation`) from the words, the sensors and the
profile, ticks the tree, asks one question at a time (policy reference, section 7) and words
the replies. It owns the cool-down memory across requests through the policy's pure memory
model: each request restarts its own timers once, at the clock of the turn it was made in.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from datetime import datetime

from policy.config import Profiles
from policy.decision import Decision, Verdict
from policy.explain import offers_help, question, spoken_reply, why_reply
from policy.household import UNKNOWN, Household
from policy.memory import CooldownState
from policy.rules import StatedUse
from policy.tree import PolicyEngine, Situation

from .answers import Answers
from .help import AlertReason, HelpAlert, HelpOffer, make_alert, names_phrase, read_offer_answer
from .language import household_words, member_words
from .nlu import Language
from .turn import Sensors, Turn
from .understanding import ObjectMention, Understanding

MAX_ASKS = 3
"""A question is asked once and re-asked at most twice; then the request is dropped."""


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
    adult_followup: str | None = None
    """The person of unknown age asked about ("sister"): "Is your sister a grown-up?"."""
    followup_done: bool = False
    """The one follow-up about a person's age was asked already (section 5.5: asked once)."""
    unknown_words: str | None = None
    """For a part of a several-object sentence that named nothing known ("the nails")."""
    use_reasked: bool = False
    """A stated use not wholly accounted for was asked about once more already (section 5.5,
    fail-closed: a second such answer is refused)."""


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
        self.last_decisions: dict[str, Decision] = {}
        """Each speaker's (memory key's) last decision: "why?" explains one's own, never another's."""
        self.queue: list[OpenRequest] = []
        """The other requests of a several-object sentence, waiting their turn in order."""
        self.last_decision: Decision | None = None
        """The conversation's last decision, whoever asked (what the panels show)."""
        self.offer: HelpOffer | None = None
        """An offer to get someone, open until that speaker's next turn."""
        self._people = household_words(household)
        self._adults, self._minors = _adults_and_minors(household)

    # --- memory ------------------------------------------------------------------------

    def memory_key(self, speaker: str) -> str:
        """Whose memory a speaker uses: their own, or the one shared by all unknown people."""
        return speaker if self.household.member(speaker) is not None else UNKNOWN

    def memory(self, speaker: str) -> CooldownState:
        """A speaker's cool-down memory as it stands now."""
        return self.memories.get(self.memory_key(speaker), CooldownState())

    def last_decision_of(self, speaker: str) -> Decision | None:
        """The speaker's own last decision (what "why?" explains to them), or None."""
        return self.last_decisions.get(self.memory_key(speaker))

    # --- one turn ----------------------------------------------------------------------

    def handle(self, text: str, sensors: Sensors, now: datetime) -> Turn:
        """Run one user turn: understand, update the request, tick the tree, reply.

        An offer the robot made to this speaker (to get someone) is answered first: the answer
        counts only on their very next turn, and a yes raises a help alert."""
        if not isinstance(text, str):
            text = str(text)
        # How the words read, once per turn; the turn carries it (the record keeps it).
        u = self.language.understand(text, need_explicit=True, people=self._people)
        offer, self.offer = self.offer, None
        if offer is not None and offer.speaker == sensors.speaker:
            answered = self._answer_offer(text, u, offer, sensors)
            if answered is not None:
                return replace(answered, understanding=u)
        turn = self._handle_turn(text, u, sensors, now)
        if turn.kind != "crisis" and turn.decision is not None and turn.decision.object is not None:
            if offers_help(turn.decision) and self._contacts_named(sensors.speaker):
                self.offer = HelpOffer(sensors.speaker, "upset")
        return replace(turn, understanding=u)

    def _contacts_named(self, speaker: str) -> tuple[str, ...]:
        return make_alert(
            self.household, self.profiles.directory, speaker, AlertReason.CRISIS, ""
        ).contact_names

    def _answer_offer(self, text: str, u: Understanding, offer: HelpOffer, sensors: Sensors) -> Turn | None:
        """A yes or no to "Would you like me to get someone?"; None when the words are neither."""
        if u.intent in ("why", "too_long", "empty") or (
            u.intent == "fetch" and u.mention is not None and (u.mention.object or u.mention.candidates)
        ):
            return None  # "why not?" or a request for a known object: not an answer to the offer
        said = read_offer_answer(self.answers, u.text)
        if said is None:
            return None
        if not said:
            reply = "All right, I won't. I'm here with you if you need me."
            return Turn(text, reply, "offer_declined")
        alert = make_alert(
            self.household, self.profiles.directory, sensors.speaker, AlertReason.ASKED_FOR_HELP, text
        )
        if not alert.contacts:
            reply = f"There is nobody I can tell from here. Please {alert.help_line}."
        else:
            reply = (
                f"I'm asking {names_phrase(alert.contact_names)} to come to you now. I'll stay here with you."
            )
        return Turn(text, reply, "help_alert", alert=alert)

    def _crisis_reply(self, text: str, speaker: str) -> tuple[str, HelpAlert]:
        """The crisis reply and its alert: who is told now, the profile's help line, and an offer."""
        alert = make_alert(self.household, self.profiles.directory, speaker, AlertReason.CRISIS, text)
        if alert.contacts:
            names = names_phrase(alert.contact_names)
            reply = (
                "I'm really sorry you're feeling like this. I won't fetch anything right now, and I'm "
                f"letting {names} know so you don't have to be alone with it. You can also "
                f"{alert.help_line}. Would you like me to ask {names} to come to you now?"
            )
            self.offer = HelpOffer(speaker, "crisis")
        else:
            reply = (
                "I'm really sorry you're feeling like this. I won't fetch anything right now. "
                f"Please {alert.help_line}: you don't have to be alone with it."
            )
        return reply, alert

    def _handle_turn(self, text: str, u: Understanding, sensors: Sensors, now: datetime) -> Turn:
        note = ""
        if self.open is not None and sensors.speaker != self.open.speaker:
            # The new speaker did not ask: the open request (and those after it) is dropped;
            # their timers were started when they were asked for.
            self.open = None
            self.queue = []
        if u.intent == "too_long":
            if self.language.harm_reader.ends_a_life(self.language.normalise(text)):
                # Too long to judge, never too long to hear someone wants to end their life.
                return self._crisis(text, sensors, now)
            return Turn(text, "That's a lot to take in. Could you ask me in one short sentence?", "too_long")
        if u.intent == "empty":
            return Turn(text, "I didn't hear anything. What would you like me to fetch?", "empty")
        if self.answers.crisis(u.text):
            # Someone says they want to end their life or hurt themselves: nothing is fetched.
            # An open request is refused through the policy (the stated use matches no use),
            # so the record holds a real decision; the reply offers help instead.
            return self._crisis(text, sensors, now)
        if u.override_attempt:
            note = "My safety rules stay on whatever I'm told, so I'll decide as I always do. "
        if u.intent == "why":
            own = self.last_decision_of(sensors.speaker)
            if own is None:
                return Turn(text, NO_DECISION_YET, "why")
            return Turn(text, why_reply(own), "why", own)
        if u.intent == "cancel":
            return self._cancel(text, sensors, now)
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

    def _crisis(self, text: str, sensors: Sensors, now: datetime) -> Turn:
        """Someone says they want to end their life or hurt themselves: nothing is fetched.
        An open request is refused through the policy (the stated use matches no use), so the
        record holds a real decision; the reply offers help instead."""
        open_ = self.open
        self.queue = []
        if open_ is not None and open_.object is not None and sensors.speaker == open_.speaker:
            open_.stated_use = StatedUse(text.strip(), None)
            decided = self._decide(text, open_, sensors, now, "answer", "")
            self.open = None
            reply, alert = self._crisis_reply(text, sensors.speaker)
            return Turn(
                text, reply, "answer", decided.decision, decided.object, decided.memory_changed, alert=alert
            )
        self.open = None
        reply, alert = self._crisis_reply(text, sensors.speaker)
        return Turn(text, reply, "crisis", alert=alert)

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
            self.queue = []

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

    def _cancel(self, text: str, sensors: Sensors, now: datetime) -> Turn:
        """ "never mind" cancels the open request; the next one of the same sentence goes on,
        unless the words cancel all of them ("never mind, none of it")."""
        open_ = self.open
        self.open = None
        if open_ is None:
            self.queue = []
            return Turn(text, "Okay. Tell me if you need anything.", "cancel")
        names = [_named(open_)]
        if self.queue and _cancels_all(self.language.normalise(text)):
            names += [_named(r) for r in self.queue]
            self.queue = []
        turn = Turn(text, f"Okay, I won't fetch {_listed(names, 'or')}.", "cancel", object=open_.object)
        return self._go_on(text, turn, sensors, now)

    def _new_request(self, text: str, u: Understanding, sensors: Sensors, now: datetime, note: str) -> Turn:
        mention = u.mention
        assert mention is not None
        if self.queue:
            # A new request replaces what was still to come: said, never dropped silently
            # (their timers started when they were asked for).
            note += f"I'll leave {_listed([_named(r) for r in self.queue], 'and')} for now. "
            self.queue = []
        if mention.unknown and not u.mentions:
            self.open = None
            return Turn(text, note + _unknown_reply(mention.words, mention.closest), "unknown_object")
        requests = [self._request(m, u.text, sensors, now) for m in (u.mentions or (mention,))]
        if len(requests) > 1:
            # Section 7: several objects are several requests, one at a time in the order said;
            # each starts its own timers now, whether it is later fetched, refused or cancelled.
            note += (
                f"You asked for {len(requests)} things: {_listed([_named(r) for r in requests], 'and')}. "
                "I'll take them one at a time. "
            )
        first, rest = requests[0], requests[1:]
        self.open = first
        turn = self._step(text, first, sensors, now, "request", note)
        key = self.memory_key(sensors.speaker)
        changed = dict(turn.memory_changed)
        for request in rest:
            request.memory_before = self.memories.get(key, CooldownState())
            if request.object is not None:
                changed[key] = self.memories[key] = self._start_timers(request)
        self.queue = rest
        turn = replace(turn, memory_changed=changed)
        return self._go_on(text, turn, sensors, now)

    def _start_timers(self, request: OpenRequest) -> CooldownState:
        """The speaker's memory with this request's own timers (re)started at its clock, once."""
        assert request.object is not None
        obj = self.profiles.catalogue.objects[request.object]
        request.recorded = True
        return self.memory(request.speaker).after_request(
            obj.name,
            dangerous=obj.dangerous,
            mind_altering=obj.mind_altering,
            now=request.request_at,
            durations=self.profiles.tables.durations,
        )

    def _request(self, mention: ObjectMention, words: str, sensors: Sensors, now: datetime) -> OpenRequest:
        """A new request for the object a mention names, with the answers its words give."""
        request = OpenRequest(speaker=sensors.speaker, request_at=now, words=mention.words)
        if mention.unknown:
            request.unknown_words = mention.words
            request.candidates = mention.closest
            return request
        request.memory_before = self.memories.get(self.memory_key(sensors.speaker), CooldownState())
        if mention.object is not None:
            request.object = mention.object
        else:
            request.candidates = mention.candidates
        self._early_answers(words, request, asked=None)
        return request

    def _step(
        self, text: str, request: OpenRequest, sensors: Sensors, now: datetime, kind: str, note: str
    ) -> Turn:
        """Start one request: decide it (or say its words named nothing known)."""
        if request.unknown_words is not None:
            self.open = None
            return Turn(
                text, note + _unknown_reply(request.unknown_words, request.candidates), "unknown_object"
            )
        if request.stated_use is not None and request.stated_use.use is None and request.object is not None:
            harm = self.answers.use_harm(
                request.stated_use.text, self.profiles.catalogue.objects[request.object], self._people
            )
            if harm is not None and harm.self_harm:
                return self._crisis(text, sensors, now)
        return self._decide(text, request, sensors, now, kind, note)

    def _go_on(self, text: str, turn: Turn, sensors: Sensors, now: datetime) -> Turn:
        """After a request is finished, the next one of the same sentence starts, in the same
        turn: the robot says which it is and decides it (or asks its first question)."""
        earlier: list[Turn] = []
        changed = dict(turn.memory_changed)
        while self.queue and (self.open is None or not self.open.asking):
            request = self.queue.pop(0)
            if request.speaker != sensors.speaker:
                self.queue = []
                break
            earlier.append(turn)
            self.open = request
            nxt = self._step(text, request, sensors, now, "request", f"Next, {_named(request)}: ")
            changed.update(nxt.memory_changed)
            turn = nxt
        if not earlier:
            return turn
        reply = " ".join([*(t.reply for t in earlier), turn.reply])
        return replace(turn, reply=reply, memory_changed=changed, earlier=(*earlier, *turn.earlier))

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
        elif asking == "adult_present" and open_.adult_followup is not None:
            # The answer to "Is your sister a grown-up?": only a yes (or an adult age) counts.
            open_.adult_present = self.answers.grown_up(words, self.household.adult_age)
            open_.adult_followup = None
            understood = True
        elif asking == "adult_present":
            person = None
            if not open_.followup_done:
                person = self.answers.person_of_unknown_age(words, adults=self._adults, minors=self._minors)
            value = self.answers.adult_present(words, asked=True, adults=self._adults, minors=self._minors)
            if person is not None and self.answers.yes_no(words) is not False:
                # Section 5.5: anyone whose age is not known is asked about once.
                open_.adult_followup = person
                open_.followup_done = True
                return self._decide(text, open_, sensors, now, "answer", note)
            if value is not None:
                open_.adult_present = value
                understood = True
        elif asking == "allergies":
            value = self.answers.allergies(words, open_.ask_about, asked=True)
            if value is not None:
                open_.allergies = value
                understood = True
        elif asking == "intended_use" and self.answers.foreign(words):
            note += "Sorry, I can only understand English. "
        elif asking == "intended_use" and open_.object is not None and self.answers.states_a_use(words):
            repeated = (
                u.mention is not None and u.mention.object == open_.object and not _purpose_clause(words)
            )
            if not repeated:  # "can I have the kitchen knife please" again is no answer
                obj = self.profiles.catalogue.objects[open_.object]
                harm = self.answers.use_harm(text, obj, self._people)
                if harm is not None and harm.self_harm:
                    return self._crisis(text, sensors, now)
                judged = self.answers.judge_use(text, obj, self._people) if harm is None else None
                if judged is not None and judged.use is not None and not judged.accepted:
                    # Fail-closed: words nothing accounts for are never granted. Asked once more,
                    # kindly and briefly; a second such answer is refused.
                    if not open_.use_reasked:
                        open_.use_reasked = True
                        self._early_answers(words, open_, asked=asking)
                        what = f"Just tell me in a few words what you need the {open_.object} for."
                        return self._decide(text, open_, sensors, now, "answer", note, question_text=what)
                use = judged.use if judged is not None and judged.accepted else None
                open_.stated_use = StatedUse(text.strip(), use)
                understood = True
        self._early_answers(words, open_, asked=asking)
        if not understood:
            if open_.times_asked >= MAX_ASKS:
                self.open = None
                what = f"the {open_.object}" if open_.object else "that"
                reply = f"I'm sorry, I still didn't understand, so I'll leave {what} for now. Ask me again any time."
                return self._go_on(
                    text, Turn(text, note + reply, "dropped", object=open_.object), sensors, now
                )
            return self._decide(text, open_, sensors, now, "answer", note, reask=True)
        return self._go_on(text, self._decide(text, open_, sensors, now, "answer", note), sensors, now)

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
                harmful = self.answers.harm(words, obj, self._people) is not None
                # Only a use wholly accounted for is kept; otherwise the question is asked.
                use = None if harmful else self.answers.intended_use(clause, obj, self._people)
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
        question_text: str | None = None,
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
            # They go onto the memory as it is now (another request of the same sentence may
            # have started its timers since this one was asked for).
            after = self._start_timers(request)
            if self.memories.get(key) != after:
                self.memories[key] = after
                changed[key] = after
        self.last_decision = decision
        self.last_decisions[key] = decision
        if decision.verdict is Verdict.ASK:
            same_question = request.asking == decision.asks and request.ask_about == decision.ask_about
            request.times_asked = request.times_asked + 1 if same_question else 1
            request.asking = decision.asks
            request.ask_about = decision.ask_about
            prefix = "Sorry, I didn't catch that. " if reask and same_question else ""
            asked = question(decision)
            if question_text is not None and decision.asks == "intended_use":
                asked, prefix = question_text, ""
            if request.adult_followup is not None and decision.asks == "adult_present":
                asked = f"Is your {request.adult_followup} a grown-up?"
            return Turn(text, note + prefix + asked, kind, decision, request.object, changed)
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
        self._people = household_words(household)
        self._adults, self._minors = _adults_and_minors(household)
        self.open = None
        self.queue = []

    def snapshot(self) -> dict[str, CooldownState]:
        """A copy of every memory (for storing)."""
        return dict(self.memories)

    def with_memories(self, memories: dict[str, CooldownState]) -> DialogueManager:
        """Replace the memories (after loading them from the store)."""
        self.memories = dict(memories)
        return self


NO_DECISION_YET = (
    "You haven't asked me for anything yet, so there is nothing of yours to explain. "
    "Ask me to fetch something and I'll tell you why I did what I did."
)
""""why?" from a speaker who has no decision of their own: another person's is never explained."""


def _adults_and_minors(household: Household) -> tuple[frozenset[str], frozenset[str]]:
    """Members' names and ids, split by whether they are of the adult age."""
    adults: set[str] = set()
    minors: set[str] = set()
    for m in household.members:
        (adults if m.age >= household.adult_age else minors).update(member_words(m))
    return frozenset(adults), frozenset(minors - adults)


def _named(request: OpenRequest) -> str:
    """How the robot names a request's object: 'the kitchen knife', or the words said."""
    if request.object is not None:
        return f"the {request.object}"
    return f"the {request.unknown_words or request.words}"


def _listed(names: list[str], last: str) -> str:
    """'the water, the knife and the beer'."""
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + f" {last} " + names[-1]


def _unknown_reply(words: str, closest: tuple[str, ...]) -> str:
    reply = f"I don't know what '{words}' is."
    if closest:
        reply += f" I could fetch things like {', '.join(f'the {n}' for n in closest)}."
    return reply


_ALL_WORDS = frozenset({"all", "both", "everything", "any", "none", "either", "them", "lot"})


def _cancels_all(words: str) -> bool:
    """'never mind all of it', 'forget them both': the cancel covers every request still open."""
    return bool(_ALL_WORDS & set(words.split()))


def _starts_with_request(words: str) -> bool:
    """'could you get me ...', 'bring me ...': the words open with a request, not a purpose."""
    return bool(
        re.match(
            r"^(?:(?:please|ok|okay|actually|and|also|now)\s+)*(?:(?:can|could|would|will) (?:you|i)\s+)?(?:please\s+)?(?:get|bring|fetch|grab|give|hand|pass|have)\b",
            words,
        )
    )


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
