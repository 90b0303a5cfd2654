"""Push-to-talk hears an utterance while the microphone waits to be sure it has ended
(issue 15 item 2: the recognisers overlap the recording, so the common case adds little).

The endpointer's rule is tested on pieces of known level; the early hearing with the real
pocketsphinx recogniser on espeak-ng speech (with both recognisers in tests/test_whisper.py).
No timing is asserted: what is tested is that the early result is the one the turn would
have had, that it is used only for the very audio it heard, and that one talked past leaves
the recogniser as it was.
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from assistant.voice.audio import SAMPLE_RATE, Audio
from assistant.voice.early import EarlyHearing
from assistant.voice.microphone import END_PIECES, PAUSE_PIECES, Endpointer, record_utterance

PIECE = SAMPLE_RATE // 10


def piece(level: float) -> bytes:
    """100 ms of a tone whose RMS level is ``level`` (16-bit)."""
    t = np.arange(PIECE) / SAMPLE_RATE
    return (np.sin(2 * np.pi * 220 * t) * level * np.sqrt(2)).astype("<i2").tobytes()


QUIET, LOUD = piece(20), piece(3000)


def pieces_of(audio: Audio) -> list[bytes]:
    pcm = audio.samples.astype("<i2").tobytes()
    return [pcm[i : i + 2 * PIECE] for i in range(0, len(pcm), 2 * PIECE)]


def test_the_utterance_ends_a_pause_after_the_last_loud_piece() -> None:
    ends = Endpointer()
    script = [QUIET] * 3 + [LOUD] * 10 + [QUIET] * 20
    paused_at, stopped_at = [], None
    for i, p in enumerate(script):
        stop = ends.add(p)
        if ends.paused:
            paused_at.append(i)
        if stop:
            stopped_at = i
            break
    assert paused_at == [12 + PAUSE_PIECES]  # once, on the third quiet piece after speech
    assert stopped_at == 12 + END_PIECES  # recording stops after 0.8 s of quiet
    assert ends.utterance_pieces == 13 + PAUSE_PIECES


def test_a_person_who_pauses_and_goes_on_is_heard_whole() -> None:
    ends = Endpointer()
    script = [QUIET] * 3 + [LOUD] * 5 + [QUIET] * 5 + [LOUD] * 4 + [QUIET] * 10
    pauses = 0
    for p in script:
        stop = ends.add(p)
        pauses += ends.paused
        if stop:
            break
    assert pauses == 2 and ends.utterance_pieces == 17 + PAUSE_PIECES


def test_no_speech_stops_after_five_seconds_and_keeps_everything() -> None:
    ends = Endpointer()
    n = 0
    for p in [QUIET] * 80:
        n += 1
        if ends.add(p):
            break
    assert n == 51 and not ends.spoke and ends.utterance_pieces == 51


def test_record_utterance_hands_on_pause_the_utterance_it_returns() -> None:
    said: list[Audio] = []
    script = [QUIET] * 3 + [LOUD] * 6 + [QUIET] * 12
    audio = record_utterance(source=iter(script), on_pause=said.append)
    assert len(said) == 1 and np.array_equal(said[0].samples, audio.samples)
    assert len(audio.samples) == (9 + PAUSE_PIECES) * PIECE
    # Spoken past the pause: the first early audio is not the utterance, the second is.
    said.clear()
    script = [QUIET] * 3 + [LOUD] * 6 + [QUIET] * 4 + [LOUD] * 3 + [QUIET] * 12
    audio = record_utterance(source=iter(script), on_pause=said.append)
    assert len(said) == 2 and len(said[0].samples) < len(audio.samples)
    assert np.array_equal(said[1].samples, audio.samples)


# --- with the real recogniser ------------------------------------------------------------------

pytest.importorskip("pocketsphinx")
NEEDS_ESPEAK = pytest.mark.skipif(
    shutil.which("espeak-ng") is None, reason="espeak-ng is not installed (apt-get install espeak-ng)"
)


@pytest.fixture(scope="module")
def make(profiles):
    from assistant.voice.recogniser import Recogniser
    from dialogue.nlu import Language

    language = Language.load(profiles.catalogue)
    home = profiles.household("demo")

    def build() -> Recogniser:
        rec = Recogniser.for_language(language, home)
        rec.prepare(["request"])
        return rec

    return build


def said(text: str, voice: str = "en-us+f2") -> np.ndarray:
    from assistant.voice import synthesise, wav_bytes_to_audio

    return wav_bytes_to_audio(synthesise(text, voice=voice)).samples


def as_recorded(*parts: np.ndarray) -> list[bytes]:
    quiet = np.zeros(round(0.4 * SAMPLE_RATE), np.int16)
    gap = np.zeros(round(0.05 * SAMPLE_RATE), np.int16)
    body = [x for p in parts for x in (p, gap)][:-1]
    return pieces_of(Audio(np.concatenate([quiet, *body, np.zeros(SAMPLE_RATE, np.int16), quiet])))


@NEEDS_ESPEAK
def test_the_early_hearing_is_what_the_utterance_would_have_been_heard_as(make) -> None:
    rec, twin = make(), make()
    early = EarlyHearing(rec, "request")
    audio = record_utterance(
        source=iter(as_recorded(said("could you bring me a glass of water please"))), on_pause=early.start
    )
    heard = early.take(audio, "request")
    alone = twin.recognise(audio, "request")
    assert early.started == 1 and heard is not None
    assert (heard.text, heard.confidence) == (alone.text, alone.confidence) == (heard.text, alone.confidence)
    assert heard.text == "could you bring me a glass of water please"
    assert rec.utterances == twin.utterances == 1


@NEEDS_ESPEAK
def test_an_early_hearing_talked_past_is_thrown_away_and_leaves_no_trace(make) -> None:
    rec, twin = make(), make()
    early = EarlyHearing(rec, "request")
    first, then = said("could you bring me a glass of water"), said("please")
    script = as_recorded(first)
    # The person goes on after 0.5 s of quiet (a pause, not the end).
    cut = next(
        i for i in range(len(script) - 1, 0, -1) if np.abs(np.frombuffer(script[i], "<i2")).max() > 300
    )
    script = script[: cut + 6] + as_recorded(then)[4:]
    audio = record_utterance(source=iter(script), on_pause=early.start)
    heard = early.take(audio, "request")
    assert early.started == 2 and heard is not None
    alone = twin.recognise(audio, "request")
    assert heard.text == alone.text == "could you bring me a glass of water please"
    # Only the utterance counts: the recogniser heard one, its voice took in one's frames.
    assert rec.utterances == twin.utterances == 1
    assert rec.adaptation()[2] == twin.adaptation()[2]


@NEEDS_ESPEAK
def test_an_early_hearing_counts_only_for_its_own_audio_and_context(make) -> None:
    rec = make()
    before = rec.adaptation()
    early = EarlyHearing(rec, "request")
    audio = record_utterance(source=iter(as_recorded(said("get me the hammer"))), on_pause=early.start)
    assert early.take(audio, "confirm") is None  # the question changed: heard again
    assert rec.utterances == before[3] and rec.adaptation()[1] == before[1]
    early = EarlyHearing(rec, "request")
    record_utterance(source=iter(as_recorded(said("get me the hammer"))), on_pause=early.start)
    other = Audio(said("bring me the tv remote"))
    assert early.take(other, "request") is None


@NEEDS_ESPEAK
def test_a_failing_early_hearing_is_heard_again_never_taken(make) -> None:
    class Failing:
        def __init__(self) -> None:
            self.calls = 0

        def recognise(self, audio: Audio, context: str) -> None:
            self.calls += 1
            raise RuntimeError("decoder fell over")

    failing = Failing()
    early = EarlyHearing(failing, "request")
    audio = record_utterance(source=iter(as_recorded(said("get me the hammer"))), on_pause=early.start)
    assert early.take(audio, "request") is None and failing.calls == 1


@NEEDS_ESPEAK
def test_push_to_talk_hears_early_through_the_voice_layer(make, profiles) -> None:
    from assistant.voice import Voice
    from dialogue.manager import DialogueManager
    from dialogue.nlu import Language

    rec, twin = make(), make()
    home = profiles.household("demo")
    manager = DialogueManager(profiles, home, language=Language.load(profiles.catalogue))
    voice = Voice(manager, speak=False, recogniser=rec)
    audio = voice.record(source=iter(as_recorded(said("bring me the tv remote"))))
    assert voice.early_hearings == 1
    heard = voice.hear(audio)
    assert heard.text == twin.recognise(audio, "request").text == "bring me the tv remote"
    # A recording not heard, then another audio heard: the early one is not used for it.
    voice.record(source=iter(as_recorded(said("get me the hammer"))))
    other = Audio(said("could you bring me a glass of water please"))
    assert voice.hear(other).text == twin.recognise(other, "request").text
