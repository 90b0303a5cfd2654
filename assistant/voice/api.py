"""The small interface the chat (and any other front end) uses to talk and listen.

:class:`Voice` puts the voice layer in front of one conversation's
:class:`~dialogue.manager.DialogueManager`:

- ``voice.speech`` / ``voice.microphone``: is speech out (espeak-ng) or a microphone there,
  and if not, why (an :class:`Availability`, one line for the user either way);
- ``voice.speak(text)``: say a reply without blocking (cuts the one being spoken short);
- ``voice.record()``: one utterance from the microphone, ended when the speaker stops (and
  heard while the microphone makes sure of that);
- ``voice.hear(audio)``: recognise it in the confirmation gate's CURRENT context, so that a
  "yes" to "Did you say the beer?" is listened for as one (call off the UI thread);
- ``voice.respond(heard, sensors, now)``: pass what was heard through the gate
  (:class:`dialogue.confirm.VoiceGate`) to the dialogue; typed words go through
  ``voice.respond_text`` while a confirmation is open.

This module imports nothing heavy: numpy and pocketsphinx load when the first utterance is
recorded or heard, and the recogniser is built in a background thread from the start.
"""

from __future__ import annotations

import contextlib
import threading
from dataclasses import dataclass, replace
from datetime import datetime
from pathlib import Path
from typing import TYPE_CHECKING

from dialogue.confirm import Heard, VoiceGate, VoiceTurn
from dialogue.manager import DialogueManager, Sensors

from .errors import VoiceUnavailable
from .hearing_note import BOTH_NOTE, OFF_NOTE, whisper_wanted
from .speech import DEFAULT_SPEED, DEFAULT_VOICE, Speaker, audio_output_problem, espeak_binary

if TYPE_CHECKING:  # pragma: no cover - typing only
    from collections.abc import Iterable

    from .audio import Audio
    from .early import EarlyHearing
    from .hearing import Hearing
    from .microphone import MicrophoneStatus
    from .recogniser import Recogniser, Recognition


@dataclass(frozen=True)
class Availability:
    """Whether a voice feature can be used here, and one line saying how or why not."""

    available: bool
    message: str


def speech_availability(speaker: Speaker | None = None) -> Availability:
    """Whether replies can be spoken (espeak-ng installed), and how they will be heard."""
    if speaker is None:
        if espeak_binary() is None:
            return Availability(False, "voice off: espeak-ng is not installed (apt-get install espeak-ng)")
        return Availability(True, "voice on")
    if not speaker.available:
        return Availability(False, speaker.status)
    problem = audio_output_problem(speaker.player)
    if problem is not None:
        return Availability(False, f"{problem}; replies are synthesised but not heard")
    return Availability(True, speaker.status)


def microphone_availability() -> Availability:
    """Whether speech can be recorded here (a microphone through PortAudio or ALSA)."""
    from .microphone import microphone_status

    status = microphone_status()
    return Availability(status.available, status.message)


class Voice:
    """Speech out and push-to-talk for one conversation, through the confirmation gate.

    ``speak=False`` keeps replies silent; ``listen=False`` never builds a recogniser (nor
    probes the microphone). A ``recogniser`` may be given (tests and benchmarks share one).
    ``whisper``: None hears with Whisper too when it is installed (unless ``ARBOR_WHISPER=0``),
    False never loads it, True always tries.
    """

    def __init__(
        self,
        manager: DialogueManager,
        *,
        speak: bool = True,
        listen: bool = True,
        voice: str = DEFAULT_VOICE,
        speed: int = DEFAULT_SPEED,
        play: bool = True,
        recogniser: Recogniser | Hearing | None = None,
        whisper: bool | None = None,
    ) -> None:
        self.manager = manager
        self.gate = VoiceGate(manager)
        """The confirmation gate every spoken (and, while it asks, typed) turn goes through."""
        self._speaker = Speaker(voice=voice, speed=speed, play=play) if speak else None
        self._listen = listen
        self._mic: MicrophoneStatus | None = None
        self._recogniser = recogniser
        self._whisper = whisper
        self._error: str | None = None
        self._early: EarlyHearing | None = None
        """The early hearing of the utterance :meth:`record` returned last (until :meth:`hear`)."""
        self.early_hearings = 0
        """How many early hearings the last recording started (one per pause after speech)."""
        self._ready = threading.Event()
        if recogniser is not None or not listen:
            self._ready.set()
        else:
            threading.Thread(target=self._build, name="arbor-recogniser", daemon=True).start()

    # --- speech out -----------------------------------------------------------------------

    @property
    def speech(self) -> Availability:
        """Whether replies are spoken, and how (or why not)."""
        if self._speaker is None:
            return Availability(False, "voice off")
        return speech_availability(self._speaker)

    def speak(self, text: str) -> None:
        """Say a reply without blocking; the one being spoken is cut short. Never raises."""
        if self._speaker is not None:
            self._speaker.say(text, interrupt=True)

    # --- speech in ------------------------------------------------------------------------

    @property
    def microphone(self) -> Availability:
        """Whether push-to-talk can record here, and how (or why not). Probed once."""
        from .microphone import MicrophoneStatus, microphone_status

        if self._mic is None:
            self._mic = (
                microphone_status() if self._listen else MicrophoneStatus(False, None, "listening is off")
            )
        return Availability(self._mic.available, self._mic.message)

    def record(self, *, max_seconds: float = 8.0, source: Iterable[bytes] | None = None) -> Audio:
        """One utterance from the microphone (or from ``source``: 100 ms PCM pieces).

        Once the recogniser is ready, the utterance is heard while the microphone waits the
        last half second to be sure it has ended (:class:`~assistant.voice.early.EarlyHearing`),
        so :meth:`hear` of the audio returned mostly only collects what was heard.
        Raises :class:`VoiceUnavailable` with a plain message when there is no microphone.
        """
        from .early import EarlyHearing
        from .microphone import record_utterance

        if source is None:
            if not self.microphone.available:
                raise VoiceUnavailable(self.microphone.message)
            if self._speaker is not None:
                self._speaker.stop()  # the robot stops talking when the person does
        rec = self._recogniser if self._ready.is_set() else None
        early = EarlyHearing(rec, self.gate.context) if rec is not None else None
        self._early = None
        audio = record_utterance(
            max_seconds=max_seconds,
            status=self._mic if source is None else None,
            source=source,
            on_pause=early.start if early is not None else None,
        )
        self._early = early
        self.early_hearings = early.started if early is not None else 0
        return audio

    @property
    def context(self) -> str:
        """The grammar context the next utterance is heard in (the gate's: "confirm" while
        "Did you say ...?" is open, the open question's, or "request")."""
        return self.gate.context

    @property
    def hearing(self) -> Availability:
        """Whether both recognisers hear (pocketsphinx and Whisper, acting when they agree), or
        one line saying why pocketsphinx hears alone. Cheap: nothing is loaded to answer."""
        if not self._listen:
            return Availability(False, "listening is off")
        note = getattr(self._recogniser, "note", "") if self._ready.is_set() else ""
        if note:
            return Availability(bool(getattr(self._recogniser, "both", False)), note)
        if self._whisper is False:
            return Availability(False, "Whisper is off (not asked for): voice uses pocketsphinx alone.")
        if self._whisper is None and not whisper_wanted():
            return Availability(False, OFF_NOTE)
        from .whisper import available

        ok, why = available()
        return Availability(ok, BOTH_NOTE if ok else why)

    def recogniser(self, timeout: float | None = 60) -> Recogniser | Hearing:
        """The recogniser, once built (waits up to ``timeout`` seconds for it)."""
        if not self._ready.wait(timeout) or self._recogniser is None:
            raise VoiceUnavailable(
                f"speech recognition is unavailable: {self._error}"
                if self._error
                else "speech recognition is still starting"
                if self._listen
                else "listening is off"
            )
        return self._recogniser

    def hear(self, audio: Audio | str | Path) -> Recognition:
        """Recognise one utterance (audio, or a WAV file) in the gate's current context."""
        from .audio import Audio, load_wav

        if not isinstance(audio, Audio):
            audio = load_wav(audio)
        early, self._early = self._early, None
        if early is not None:
            heard = early.take(audio, self.gate.context)
            if heard is not None:
                return heard
        return self.recogniser().recognise(audio, self.gate.context)

    def respond(self, heard: Heard, sensors: Sensors, now: datetime) -> VoiceTurn:
        """Pass what was heard through the gate to the dialogue (the reply is not spoken:
        the caller records the turn first, then calls :meth:`speak`)."""
        return self.gate.handle(heard, sensors, now)

    def respond_text(
        self, text: str, sensors: Sensors, now: datetime, *, confidence: float = 1.0
    ) -> VoiceTurn:
        """Words already known (typed while the gate asks "Did you say ...?") through the gate."""
        return self.gate.handle_text(text, sensors, now, confidence=confidence)

    def listen(self, sensors: Sensors, now: datetime, *, max_seconds: float = 8.0) -> VoiceTurn:
        """Record, hear and respond in one call (scripts; the chat splits it across threads)."""
        return self.respond(self.hear(self.record(max_seconds=max_seconds)), sensors, now)

    def close(self) -> None:
        """Stop speaking."""
        if self._speaker is not None:
            with contextlib.suppress(Exception):
                self._speaker.close()

    def _build(self) -> None:
        try:
            from .hearing import Hearing

            rec = Hearing.for_language(self.manager.language, self.manager.household, whisper=self._whisper)
            rec.prepare()
            self._recogniser = rec
        except Exception as exc:  # reported by recogniser(), never raised into the caller's thread
            self._error = str(exc)
        finally:
            self._ready.set()


def listen_turn(
    source: str | Path | Audio,
    *,
    recogniser: Recogniser | Hearing,
    gate: VoiceGate,
    sensors: Sensors,
    now: datetime | None = None,
) -> VoiceTurn:
    """One spoken turn: load the WAV (any rate), recognise it in the context the dialogue is
    in (with a :class:`~assistant.voice.hearing.Hearing`: both recognisers, acted on when they
    agree), and pass it through the gate. Bad files raise :class:`AudioInputError`."""
    from .audio import Audio, load_wav

    audio = source if isinstance(source, Audio) else load_wav(source)
    recognition = recogniser.recognise(audio, gate.context)
    return gate.handle(recognition, sensors, now or datetime.now().replace(microsecond=0))


_DEFAULT_RECOGNISER: Recogniser | None = None


def record_from_microphone(
    *,
    recogniser: Recogniser | None = None,
    context: str = "request",
    max_seconds: float = 8.0,
    status: MicrophoneStatus | None = None,
) -> Recognition:
    """Record one utterance and recognise it in ``context`` (the chat's push-to-talk before
    :class:`Voice`; it cannot know the gate's context: use ``Voice.hear(Voice.record())``).

    The result's ``text`` is empty unless it is usable; the reason stays on the result.
    """
    global _DEFAULT_RECOGNISER
    from .microphone import record_utterance

    audio = record_utterance(max_seconds=max_seconds, status=status)
    if recogniser is None:
        if _DEFAULT_RECOGNISER is None:
            from dialogue.nlu import Language
            from policy.config import load_profiles

            from .recogniser import Recogniser

            _DEFAULT_RECOGNISER = Recogniser.for_language(Language.load(load_profiles().catalogue))
        recogniser = _DEFAULT_RECOGNISER
    result = recogniser.recognise(audio, context)
    return result if result.usable else replace(result, text="", words=())


__all__ = [
    "Availability",
    "Voice",
    "listen_turn",
    "microphone_availability",
    "record_from_microphone",
    "speech_availability",
]
