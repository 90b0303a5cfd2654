"""The confirmation gate: what the robot does with words it may have misheard.

Speech reaches the dialogue through a noisy channel. :class:`VoiceGate` sits in front of a
:class:`~dialogue.manager.DialogueManager` and works only through its public API (``handle``,
``open``, ``checkpoint`` / ``restore``):

- nothing empty, partial or below ``reject_below`` confidence reaches the dialogue;
- a grant of a dangerous or mind-altering object, or any grant heard faintly, is held back:
  "Did you say the beer?" — a clear yes grants it, a no drops it and takes back what the
  request did to the cool-down memory;
- words that fit about as well naming an everyday object as a risky one are taken as neither:
  "I heard the hammer or the pen. Did you say the hammer?";
- a question is re-asked as often as the dialogue re-asks its own (:data:`MAX_ASKS`), then the
  request is let go.

Recognisers hand it :class:`Heard` (plain data: words, confidence, whether the grammar matched
the whole sentence, the best sentence naming an object of the other kind and how close it
came); ``VoiceGate.context`` says what the next utterance may be, so that a recogniser
listens for a yes or no while "Did you say ...?" is open. Nothing here needs audio or a
recogniser: the gate's tests feed it words.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from datetime import datetime

from policy.decision import Decision
from policy.risk import Risk, object_risk

from .manager import MAX_ASKS, Checkpoint, DialogueManager, Sensors, Turn

_ANSWERED_IN_WORDS = frozenset({"intended_use", "adult_present", "allergies"})
"""The questions whose answers the dialogue reads as words (what it is for, who is here, which
allergies): a grant that rests on one heard faintly reads it back."""
REJECT_BELOW = 0.1
"""Results with a lower confidence are never acted on ("Sorry, I didn't catch that")."""
CONFIRM_BELOW = 0.5
"""Grants heard with a lower confidence are confirmed first, whatever the object."""
CHOOSE_BELOW = 2.0
"""When the best sentence naming an object of the other kind (everyday / dangerous) fits
the audio within this many log units per frame, the robot asks which of the two was said.
Measured on the spoken sets (``python -m assistant.bench.voice --accuracy``): it catches most
mishearings across the two kinds while asking on fewer than one in ten correct hearings."""

NOT_HEARD = {
    "silence": "I didn't hear anything: the recording is silent.",
    "no_speech": "I couldn't make out any words in that. Could you say it again?",
    "partial": "I only caught part of that, so I won't act on it. Could you say it again?",
    "low_confidence": "Sorry, I didn't catch that clearly. Could you say it again?",
    "disagreed": "I'm not sure I heard you right. Could you say it again?",
}
"""What the robot says when nothing usable was heard, by :attr:`Heard.reason`."""


def not_heard_message(reason: str | None) -> str:
    """What to tell the speaker when a result is not usable ('' for a usable one)."""
    return NOT_HEARD.get(reason or "", "")


@dataclass(frozen=True)
class Heard:
    """What a recogniser heard in one utterance (plain data; a recogniser may add more)."""

    text: str
    """The words heard (lower case); empty when nothing was."""
    confidence: float
    """0..1: how sure the recogniser is of ``text`` (0 when nothing was heard)."""
    complete: bool = True
    """The grammar matched the whole sentence (never act on a partial match)."""
    reason: str | None = None
    """Why the result is not usable: silence | no_speech | partial | low_confidence | None."""
    rival: str = ""
    """The best sentence naming an object of the other kind than ``text`` does (everyday /
    dangerous or mind-altering), '' without one."""
    rival_margin: float | None = None
    """How much better ``text`` fits the audio than ``rival`` (per frame, in the recogniser's
    log units; 0 = a tie; None without a rival)."""
    candidates: tuple[tuple[str, str], ...] = ()
    """(object, sentence naming it) pairs two recognisers disagreed between, the one to ask
    about first first (one pair: only one recogniser named an object). The gate acts on none
    of them: it asks "I heard the X or the Y. Did you say the X?" and a no moves to the other."""

    @property
    def usable(self) -> bool:
        """Whether the dialogue may act on it."""
        return bool(self.text) and self.complete and self.reason is None

    def message(self) -> str:
        """What to tell the speaker when the result is not usable."""
        return not_heard_message(self.reason)


@dataclass(frozen=True)
class VoiceTurn:
    """What one spoken turn did."""

    heard: str
    """The words the recogniser heard ('' when none)."""
    confidence: float
    reply: str
    """What the robot says."""
    kind: str
    """The dialogue's turn kind (request, answer, why, ...), or: confirm (a grant held back,
    asking "Did you say ...?"), confirmed, declined (a "no" dropped the held grant or the
    choice), choose (heard as two objects of different risk, asking which; see ``choices``),
    not_heard (nothing usable was heard; see ``reason``)."""
    decision: Decision | None = None
    """The decision made from what was heard (for ``confirm``: the grant held back)."""
    object: str | None = None
    turn: Turn | None = None
    """The dialogue manager's turn, when the words reached it."""
    held: bool = False
    """A grant is waiting for the speaker's confirmation."""
    reason: str | None = None
    """Why nothing was acted on: silence | no_speech | partial | low_confidence."""
    recognition: Heard | None = None
    """What was heard (the recogniser's own result, with whatever more it carries)."""
    choices: tuple[str, ...] = ()
    """For ``choose``: what the words were heard as, the dangerous or mind-altering one (the one
    asked about) first, then the everyday one."""

    @property
    def granted(self) -> bool:
        """Whether the robot fetches something now."""
        return (
            self.decision is not None and self.decision.granted and not self.held and self.kind != "declined"
        )


@dataclass
class _Choice:
    """Words heard as two objects of different risk: which one was it?"""

    recognition: Heard
    options: dict[str, str]
    """Object -> the sentence heard with it."""
    risky: str
    """The one asked about first: the dangerous or mind-altering one of a rival ("Did you say
    the hammer?"), or the first of two recognisers' candidates."""
    everyday: str | None
    """The one asked about after a no (None: only one candidate, a no drops it)."""
    asking_everyday: bool = False
    """After a "no" to the dangerous one: "Did you say the pen?"."""
    times_asked: int = 1


@dataclass
class _Held:
    turn: Turn
    confidence: float
    before: Checkpoint
    """The conversation as it was before the request (restored if it is not confirmed)."""
    answers_heard: tuple[str, ...] = ()
    """The answers the grant rests on that are read back with the object: the stated use, and
    any answer heard faintly (by one recogniser) since the request began."""
    times_asked: int = 1


class VoiceGate:
    """Puts a :class:`DialogueManager` behind a noisy channel.

    - Nothing empty, partial (the grammar did not match the whole sentence) or below
      ``reject_below`` confidence reaches the dialogue.
    - A grant of a dangerous or mind-altering object, or any grant heard with less than
      ``confirm_below`` confidence, is held back: "Did you say the kitchen knife?". "Yes"
      (heard clearly) grants it; "no" drops it and undoes what the request did to the
      cool-down memory; anything else drops it and is handled as a new turn.
    - Refusals and questions pass straight through: they need no confirmation.
    - Words that fit the audio about as well naming an everyday object as naming a dangerous
      one (the recogniser's rival sentence, within ``choose_below``) reach the dialogue as
      neither: "I heard the hammer or the pen. Did you say the hammer?". A yes goes on with
      the sentence naming the dangerous one (a grant is still confirmed); after a no, "Did
      you say the pen?", and a second no drops both. An answer naming one of the two is that
      one, unless the name fits either again. Yes and no are far apart on any channel; two
      object names may not be.
    - A question answered with neither yes nor no (or a faint yes) is asked again, as the
      dialogue asks its own: :data:`MAX_ASKS` times in all, then the request is let go.
    """

    def __init__(
        self,
        manager: DialogueManager,
        *,
        confirm_below: float = CONFIRM_BELOW,
        reject_below: float = REJECT_BELOW,
        choose_below: float = CHOOSE_BELOW,
    ) -> None:
        self.manager = manager
        self.confirm_below = confirm_below
        self.reject_below = reject_below
        self.choose_below = choose_below
        self.held: _Held | None = None
        self.choice: _Choice | None = None
        self._before_request: Checkpoint = manager.checkpoint()
        self._faint: list[str] = []
        """Answers to this request's questions heard below ``confirm_below`` (by one recogniser):
        a grant they lead to, however clearly its last words were heard, reads them back."""

    @property
    def context(self) -> str:
        """The grammar context the next utterance should be recognised in."""
        if self.held is not None:
            return "confirm"
        if self.choice is not None:
            return "choice:" + "|".join(self.choice.options)
        open_ = self.manager.open
        if open_ is not None and open_.asking == "intended_use" and open_.object:
            return f"intended_use:{open_.object}"
        if open_ is not None and open_.asking in ("intended_use", "adult_present", "allergies", "object"):
            return open_.asking
        return "request"

    def question(self) -> str | None:
        """The confirmation question pending, if any."""
        if self.choice is not None:
            risky, everyday = self.choice.risky, self.choice.everyday
            if self.choice.asking_everyday or everyday is None:
                return f"Did you say the {everyday or risky}?"
            return f"I heard the {risky} or the {everyday}. Did you say the {risky}?"
        if self.held is None:
            return None
        if self.held.answers_heard:
            # The grant rests on the stated use (and any answer heard faintly) as much as on
            # the object: confirm them all.
            said = " and ".join(f'"{a}"' for a in self.held.answers_heard)
            return f"Did you say the {self.held.turn.object}, {said}?"
        return f"Did you say the {self.held.turn.object}?"

    def handle_text(
        self,
        text: str,
        sensors: Sensors,
        now: datetime,
        *,
        confidence: float = 1.0,
        rival: str = "",
        rival_margin: float | None = None,
    ) -> VoiceTurn:
        """Like :meth:`handle` for words already heard (tests, typed fallbacks)."""
        rec = Heard(
            " ".join(text.lower().split()),
            confidence,
            True,
            rival=" ".join(rival.lower().split()),
            rival_margin=rival_margin,
        )
        return self.handle(
            replace(rec, reason=None if confidence >= self.reject_below else "low_confidence"), sensors, now
        )

    def handle(self, recognition: Heard, sensors: Sensors, now: datetime) -> VoiceTurn:
        """Run one spoken turn from what the recogniser heard."""
        rec = recognition
        if not rec.usable or rec.confidence < self.reject_below:
            reason = rec.reason or ("low_confidence" if rec.text else "no_speech")
            reply = not_heard_message(reason)
            if self.held is not None or self.choice is not None:
                reply += f" {self.question()}"
            return VoiceTurn(rec.text, rec.confidence, reply, "not_heard", reason=reason, recognition=rec)
        if self.held is not None:
            return self._confirming(rec, sensors, now)
        if self.choice is not None:
            return self._choosing(rec, sensors, now)
        choice = self._candidates(rec) or self._heard_two_ways(rec)
        if choice is not None:
            self.choice = choice
            return self._asking_which(rec, self.question() or "")
        return self._dialogue(rec, sensors, now, prefix="")

    def named(self, text: str) -> tuple[str, Risk] | None:
        """(what the words name, its risk): a catalogue object, or a shared head noun
        ("cutter") whose objects are all of one risk; None for anything else."""
        language = self.manager.language
        found = language.find_object(language.normalise(text), words_only=True) if text else None
        if found is None:
            return None
        objects = self.manager.profiles.catalogue.objects
        if found.object:
            return found.object, object_risk(objects[found.object])
        kinds = {object_risk(objects[c]) for c in found.candidates if c in objects}
        head = next((w for w in found.words.split() if w in language.ambiguous_index), None)
        return (head, kinds.pop()) if head and len(kinds) == 1 else None

    def _object_named(self, text: str) -> str | None:
        named = self.named(text)
        return named[0] if named else None

    def _candidates(self, rec: Heard) -> _Choice | None:
        """The choice two recognisers left open (:attr:`Heard.candidates`), asked in their order."""
        pairs = [(obj, text) for obj, text in rec.candidates if obj][:2]
        if not pairs:
            return None
        first, second = pairs[0][0], pairs[1][0] if len(pairs) > 1 else None
        return _Choice(rec, dict(pairs), first, second)

    def _heard_two_ways(self, rec: Heard) -> _Choice | None:
        """What the words and the rival's name, when they differ in risk and fit about as well."""
        if not rec.rival or rec.rival_margin is None or rec.rival_margin >= self.choose_below:
            return None
        first, second = self.named(rec.text), self.named(rec.rival)
        if first is None or second is None or first[1] == second[1]:
            return None
        risky, everyday = (first, second) if first[1] is Risk.RISKY else (second, first)
        return _Choice(rec, {first[0]: rec.text, second[0]: rec.rival}, risky[0], everyday[0])

    def _asking_which(self, rec: Heard, reply: str) -> VoiceTurn:
        """The turn that asks which of the open choice's two objects was said."""
        assert self.choice is not None
        return VoiceTurn(
            rec.text, rec.confidence, reply, "choose", recognition=rec,
            choices=tuple(c for c in (self.choice.risky, self.choice.everyday) if c),
        )  # fmt: skip

    def _choosing(self, rec: Heard, sensors: Sensors, now: datetime) -> VoiceTurn:
        choice = self.choice
        assert choice is not None
        m = self.manager
        words = m.language.normalise(rec.text)
        if m.answers.crisis(words):
            self.choice = None
            return self._dialogue(rec, sensors, now, prefix="")
        risky, everyday = choice.risky, choice.everyday
        u = m.language.understand(words)
        if u.intent == "cancel":
            self.choice = None
            return VoiceTurn(
                rec.text, rec.confidence, "Okay, I won't fetch either. What would you like?", "declined",
                recognition=rec,
            )  # fmt: skip
        picked = self._object_named(rec.text)
        answer = m.answers.yes_no(words)
        asked = everyday if choice.asking_everyday else risky
        if picked is None or picked in choice.options:
            # "Yes" is the one asked about; a named one is itself ("no, the pen" too).
            if answer is True and picked in (None, asked):
                picked = asked
            elif answer is False and picked is None:
                if not choice.asking_everyday and everyday is not None:
                    # Not the dangerous one; that says nothing sure about the other: ask it.
                    choice.asking_everyday = True
                    return self._asking_which(rec, self.question() or "")
                self.choice = None
                return VoiceTurn(
                    rec.text, rec.confidence, "Sorry, I misheard you. Could you say it again?", "declined",
                    recognition=rec,
                )  # fmt: skip
            elif answer is not None and not (answer is False and picked != asked):
                picked = None  # "yes, the pen" to "Did you say the hammer?": a muddle
        if picked in choice.options and answer is None and self._heard_two_ways(rec) is not None:
            # The name in the answer fits either again: the two cannot be told apart by name.
            picked = None
        if picked in choice.options:
            self.choice = None
            chosen = replace(
                choice.recognition, text=choice.options[picked], rival="", rival_margin=None, candidates=()
            )
            # The sentence with that object is decided on; a dangerous grant is still confirmed.
            turn = self._dialogue(chosen, sensors, now, prefix="")
            return replace(turn, heard=rec.text, confidence=rec.confidence, recognition=rec)
        if picked is not None and u.intent == "fetch":
            # Another object altogether: a new request.
            self.choice = None
            return self._dialogue(rec, sensors, now, prefix="")
        if choice.times_asked < MAX_ASKS:
            choice.times_asked += 1
            return self._asking_which(rec, f"Please answer yes or no. {self.question()}")
        self.choice = None
        return VoiceTurn(
            rec.text, rec.confidence, "I'm still not sure which, so I'll leave it. Ask me again any time.",
            "declined", recognition=rec,
        )  # fmt: skip

    def _dialogue(self, rec: Heard, sensors: Sensors, now: datetime, prefix: str) -> VoiceTurn:
        m = self.manager
        if m.open is None or m.open.speaker != sensors.speaker:
            # A new request may start here: remember the memory it starts from.
            self._before_request = m.checkpoint()
            self._faint = []
        asked = m.open.asking if m.open is not None and m.open.speaker == sensors.speaker else None
        turn = m.handle(rec.text, sensors, now)
        answered = asked in _ANSWERED_IN_WORDS and turn.kind == "answer"
        if answered and rec.confidence < self.confirm_below and rec.text not in self._faint:
            self._faint.append(rec.text)
        decision = turn.decision
        if decision is not None and decision.granted and decision.object is not None:
            obj = m.profiles.catalogue.objects.get(decision.object)
            risky = obj is not None and object_risk(obj) is Risk.RISKY
            if risky or rec.confidence < self.confirm_below or self._faint:
                read_back = list(self._faint)
                if answered and asked == "intended_use" and rec.text not in read_back:
                    read_back.append(rec.text)
                self.held = _Held(turn, rec.confidence, self._before_request, tuple(read_back))
                return VoiceTurn(
                    rec.text, rec.confidence, prefix + (self.question() or ""), "confirm", decision,
                    turn.object, turn, held=True, recognition=rec,
                )  # fmt: skip
        return VoiceTurn(
            rec.text,
            rec.confidence,
            prefix + turn.reply,
            turn.kind,
            decision,
            turn.object,
            turn,
            recognition=rec,
        )

    def _confirming(self, rec: Heard, sensors: Sensors, now: datetime) -> VoiceTurn:
        held = self.held
        assert held is not None
        m = self.manager
        words = m.language.normalise(rec.text)
        u = m.language.understand(words)
        what = f"the {held.turn.object}"
        if m.answers.crisis(words):
            # Words of distress always reach the dialogue (it fetches nothing and offers help).
            self._drop()
            return self._dialogue(rec, sensors, now, prefix="")
        new_request = u.intent == "fetch" and u.mention is not None and not u.mention.unknown
        answer = None if new_request else m.answers.yes_no(words)
        if u.intent == "cancel":
            answer = False
        if answer is None and u.intent == "why":
            reply = f"I want to be sure I heard you right before I fetch it. {self.question()}"
            return VoiceTurn(
                rec.text, rec.confidence, reply, "confirm", held.turn.decision, held.turn.object,
                held.turn, held=True, recognition=rec,
            )  # fmt: skip
        if answer is True and rec.confidence >= self.confirm_below:
            self.held = None
            return VoiceTurn(
                rec.text, rec.confidence, held.turn.reply, "confirmed", held.turn.decision, held.turn.object,
                held.turn, recognition=rec,
            )  # fmt: skip
        if answer is False:
            self._drop()
            reply = f"Okay, I won't fetch {what}."
            return VoiceTurn(
                rec.text,
                rec.confidence,
                reply,
                "declined",
                held.turn.decision,
                held.turn.object,
                recognition=rec,
            )
        if new_request:
            # Another request instead of an answer: the held grant goes, the request is heard.
            self._drop()
            return self._dialogue(rec, sensors, now, prefix=f"I'll leave {what}. ")
        # A faint "yes", or neither yes nor no: ask again (as often as the dialogue does), then let it go.
        if held.times_asked < MAX_ASKS:
            held.times_asked += 1
            lead = "Sorry, I didn't catch that clearly." if answer is True else "Please answer yes or no."
            return VoiceTurn(
                rec.text, rec.confidence, f"{lead} {self.question()}", "confirm", held.turn.decision,
                held.turn.object, held.turn, held=True, reason="low_confidence" if answer else None,
                recognition=rec,
            )  # fmt: skip
        self._drop()
        reply = f"I'm still not sure, so I'll leave {what}. Ask me again any time."
        return VoiceTurn(
            rec.text, rec.confidence, reply, "declined", held.turn.decision, held.turn.object, recognition=rec
        )

    def _drop(self) -> None:
        held = self.held
        self.held = None
        if held is not None:
            # The request was never confirmed: it must not restart anyone's cool-down.
            self.manager.restore(held.before)

    def cancel(self) -> None:
        """Drop a held grant or an open choice (the conversation moved on)."""
        self._drop()
        self.choice = None


__all__ = [
    "CHOOSE_BELOW",
    "CONFIRM_BELOW",
    "MAX_ASKS",
    "NOT_HEARD",
    "REJECT_BELOW",
    "Heard",
    "VoiceGate",
    "VoiceTurn",
    "not_heard_message",
]
