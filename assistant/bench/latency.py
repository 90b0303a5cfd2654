"""The voice's reply latency: the end of a 3-second utterance to the first audio of the reply.

:func:`bench_voice` (``arbor bench``, ``python -m assistant.bench.voice``) times pocketsphinx
alone and, when the ``whisper`` extra is installed, both recognisers
(:class:`~assistant.voice.hearing.Hearing`), each two ways:

- **stream**: the utterance fed in 100 ms pieces as a microphone gives it, pocketsphinx
  decoding each piece as it comes; Whisper, which hears whole utterances only, starts when
  the last piece is in, on its own thread while pocketsphinx finishes;
- **batch**: the whole recording decoded after it ended (``arbor listen``: pocketsphinx sets
  its cepstral mean from the whole utterance first), Whisper on its own thread beside it;
- **microphone**: the chat's push-to-talk as a person meets it (``Voice.record`` then
  ``Voice.hear``): the utterance as a microphone records it (0.4 s of quiet, the speech, then
  quiet until the recording stops 0.8 s after the speech), its 100 ms pieces given at the
  pace a microphone gives them (a piece is there 100 ms after the one before, whether or not
  anything is reading), so the utterance is heard early, during the last 0.5 s of quiet
  (:class:`~assistant.voice.early.EarlyHearing`). The clock starts when the microphone gives
  its last piece (the recording ends).

With both recognisers two utterances are timed: one they agree on and one they do not (the
gate then asks which object), so that the p99 when they disagree is reported too, and where
the time goes (``stages_ms_median``: Whisper's own pass, the whole hearing with the combining
of the two, and what follows it: the gate, the decision and the speaker's first audio).
"""

from __future__ import annotations

import os
import statistics
import time
from datetime import datetime
from typing import Any

from .stats import percentile

NOW = datetime(2026, 3, 1, 18, 10)
"""The clock of the spoken benches."""
CALM = {"valence": 0.5, "arousal": 0.0}
"""The mood of their speakers."""

BENCH_SENTENCE = "could you bring me a glass of water please"
BENCH_VOICE = "en-us+f2"
DISAGREEING = ("can i have the wine", "en-gb-scotland+f3", 150)
"""An utterance the two recognisers hear differently (the third spoken set's Scottish voice:
pocketsphinx "and why can't i quickly", Whisper "can I have the wine?"; the gate asks "Did you
say the wine?"). Until 2026-12-22 it was "can you bring me a cereal bar" in en-029+m2, which
Whisper hears right once the quiet a microphone records before it is there."""
TARGET_MEDIAN_MS = 300
MIC_LEAD_S = 0.4
"""Quiet before the speech in the microphone mode (the endpointer's noise floor is 0.3 s)."""
MIC_TAIL_S = 1.2
"""Quiet after it: more than the 0.8 s after which the recording stops."""
MIC_ITERATIONS = 20
"""The microphone mode's turns per utterance (each takes its real time, about 3 s)."""


def _as_recorded(audio: Any) -> Any:
    """The utterance between the quiet a microphone records around it."""
    import numpy as np

    from ..voice.audio import SAMPLE_RATE

    lead, tail = (np.zeros(round(s * SAMPLE_RATE), np.int16) for s in (MIC_LEAD_S, MIC_TAIL_S))
    return type(audio)(np.concatenate([lead, audio.samples, tail]).astype(np.int16), SAMPLE_RATE, 1, "bench")


class _PacedMicrophone:
    """100 ms pieces of a recording at a microphone's pace: piece ``k`` is there ``k + 1``
    tenths of a second after the start, and is given at once if the reader is late (a sound
    device keeps what nobody read yet). :attr:`ended` is when the last piece read was there."""

    def __init__(self, audio: Any) -> None:
        from ..voice.audio import SAMPLE_RATE

        pcm = audio.pcm()
        step = SAMPLE_RATE // 10 * 2
        self.pieces = [pcm[i : i + step] for i in range(0, len(pcm), step)]
        self.ended = 0.0

    def __iter__(self) -> Any:
        start = time.perf_counter()
        for k, piece in enumerate(self.pieces):
            due = start + (k + 1) / 10
            wait = due - time.perf_counter()
            if wait > 0:
                time.sleep(wait)
            self.ended = due
            yield piece


def _three_seconds(audio: Any) -> Any:
    """The utterance padded with silence (or cut) to exactly 3 seconds."""
    import numpy as np

    from ..voice.audio import SAMPLE_RATE

    n = 3 * SAMPLE_RATE
    x = audio.samples[:n]
    pad = n - len(x)
    x = np.concatenate([np.zeros(pad // 2, np.int16), x, np.zeros(pad - pad // 2, np.int16)])
    return type(audio)(x.astype(np.int16), SAMPLE_RATE, 1, "bench")


def _figures(values: list[float]) -> dict[str, Any]:
    if not values:
        return {"n": 0}
    return {
        "n": len(values),
        "median_ms": round(statistics.median(values), 1),
        "p99_ms": round(percentile(values, 0.99), 1),
    }


class _Timer:
    """One spoken turn timed from the end of the utterance to the reply's first audio."""

    def __init__(self, profiles: Any, language: Any) -> None:
        from dialogue.manager import Sensors

        from ..voice.speech import Speaker

        self.profiles = profiles
        self.language = language
        self.home = profiles.household("demo")
        self.sensors = Sensors(speaker="alex", room="kitchen", **CALM)
        self.speaker = Speaker(play=False)

    def turn(self, rec: Any, audio: Any, *, streaming: bool) -> tuple[float, float, Any]:
        """(ms to the reply's first audio, ms feeding the pieces, what was heard)."""
        from dialogue.confirm import VoiceGate
        from dialogue.manager import DialogueManager

        from ..voice.audio import SAMPLE_RATE

        gate = VoiceGate(DialogueManager(self.profiles, self.home, language=self.language))
        feed_ms = 0.0
        if streaming:
            pcm = audio.pcm()
            piece = SAMPLE_RATE // 10 * 2
            stream = rec.stream(gate.context)
            t_feed = time.perf_counter()
            for i in range(0, len(pcm), piece):
                stream.feed(pcm[i : i + piece])
            feed_ms = (time.perf_counter() - t_feed) * 1000
            end = time.perf_counter()  # the last piece is in: the utterance has ended
            recognition = stream.finish(audio)
        else:
            end = time.perf_counter()
            recognition = rec.recognise(audio, gate.context)
        first = self._first_audio(gate.handle(recognition, self.sensors, NOW).reply)
        return (first - end) * 1000, feed_ms, recognition

    def _first_audio(self, reply: str) -> float:
        """Speak the reply; when its first audio came (the clock's stop)."""
        spoken = self.speaker.say(reply)
        while spoken.first_audio_at is None and spoken.error is None and spoken.done_at is None:
            time.sleep(0.0005)
        first = spoken.first_audio_at or time.perf_counter()
        self.speaker.wait(timeout=30)
        return first

    def microphone_turn(self, rec: Any, audio: Any) -> tuple[float, Any, int]:
        """(ms from the recording's end to the reply's first audio, what was heard, how many
        early hearings the recording started), through the chat's own ``Voice``."""
        from dialogue.manager import DialogueManager

        from ..voice.api import Voice

        voice = Voice(
            DialogueManager(self.profiles, self.home, language=self.language), speak=False, recogniser=rec
        )
        mic = _PacedMicrophone(audio)
        recorded = voice.record(source=mic)
        early = voice.early_hearings
        recognition = voice.hear(recorded)
        first = self._first_audio(voice.respond(recognition, self.sensors, NOW).reply)
        return (first - mic.ended) * 1000, recognition, early

    def close(self) -> None:
        self.speaker.close()


def bench_voice(
    profiles: Any,
    *,
    quick: bool = False,
    iterations: int | None = None,
    whisper: bool | None = None,
    microphone_iterations: int | None = None,
) -> dict[str, Any]:
    """Time from the end of a 3-second utterance to the start of the spoken reply.

    The utterance ("could you bring me a glass of water please", espeak-ng's en-us+f2 voice,
    padded with silence to 3 s) is fed to pocketsphinx as a microphone would, in 100 ms
    pieces; the clock starts when the last piece is in (the end of the utterance) and stops
    when espeak-ng has produced the first audio of the reply: finishing recognition, the
    confidence pass, the gate, the dialogue and policy decision, and the speaker's time to
    first audio. ``batch`` times the same with the whole WAV decoded only after it ended
    (``arbor listen``'s path), ``microphone`` the chat's push-to-talk at a microphone's pace
    (``microphone_iterations`` turns, :data:`MIC_ITERATIONS` unless ``quick``). ``whisper``
    (None: when installed) times both recognisers too, under ``"whisper"`` (see the module
    doc). Figures are milliseconds; the target median is 300.
    """
    from dialogue.nlu import Language

    from ..voice.audio import wav_bytes_to_audio
    from ..voice.recogniser import Recogniser
    from ..voice.speech import espeak_binary, synthesise

    if espeak_binary() is None:
        return {"skipped": "espeak-ng is not installed"}
    n = iterations or (5 if quick else 30)
    mic_n = microphone_iterations or (3 if quick else MIC_ITERATIONS)
    language = Language.load(profiles.catalogue)
    start = time.perf_counter()
    rec = Recogniser.for_language(language, profiles.household("demo"))
    rec.prepare(["request"])
    start_ms = (time.perf_counter() - start) * 1000
    said = wav_bytes_to_audio(synthesise(BENCH_SENTENCE, voice=BENCH_VOICE))
    audio = _three_seconds(said)
    timer = _Timer(profiles, language)
    for _ in range(3):  # warm up: the recogniser adapts to the channel
        rec.recognise(audio, "request")
    live, batch, feeds, heard = [], [], [], set()
    for _ in range(n):
        ms, feed_ms, words = timer.turn(rec, audio, streaming=True)
        live.append(ms)
        feeds.append(feed_ms)
        heard.add(words.text)
        batch.append(timer.turn(rec, audio, streaming=False)[0])
    recorded = _as_recorded(said)
    mic = [timer.microphone_turn(rec, recorded)[0] for _ in range(mic_n)]
    out: dict[str, Any] = {
        "utterance_s": 3.0,
        "iterations": n,
        "median_ms": round(statistics.median(live), 1),
        "p99_ms": round(percentile(live, 0.99), 1),
        "target_median_ms": TARGET_MEDIAN_MS,
        "meets_target": statistics.median(live) <= TARGET_MEDIAN_MS,
        "batch_median_ms": round(statistics.median(batch), 1),
        "batch_p99_ms": round(percentile(batch, 0.99), 1),
        "microphone": _figures(mic),
        "realtime_factor": round(statistics.median(feeds) / 3000, 3),
        "recogniser_start_ms": round(start_ms, 1),
        "heard": sorted(heard),
        "load_average": [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None,
    }
    if whisper is not False:
        out["whisper"] = _bench_both(rec, language, timer, n, mic_n)
        if hasattr(os, "getloadavg"):  # other work on the machine moves these figures most
            out["whisper"]["load_average"] = [round(x, 2) for x in os.getloadavg()]
    timer.close()
    return out


def _bench_both(rec: Any, language: Any, timer: _Timer, n: int, mic_n: int) -> dict[str, Any]:
    """Both recognisers on an utterance they agree on and one they do not: stream and batch
    ``n`` times each, then the microphone mode ``mic_n`` times each."""
    from ..voice.audio import wav_bytes_to_audio
    from ..voice.hearing import Hearing, load_whisper
    from ..voice.speech import synthesise
    from ..voice.whisper import CPU_THREADS

    model, note = load_whisper()
    if model is None:
        return {"skipped": note}
    hearing = Hearing(rec, language, whisper=model)
    said = [
        wav_bytes_to_audio(synthesise(BENCH_SENTENCE, voice=BENCH_VOICE)),
        wav_bytes_to_audio(synthesise(DISAGREEING[0], voice=DISAGREEING[1], speed=DISAGREEING[2])),
    ]
    utterances = [_three_seconds(a) for a in said]
    for audio in utterances:  # warm up Whisper and the snapper too
        hearing.recognise(audio, "request")
    times: dict[str, dict[str, list[float]]] = {
        k: {"stream": [], "batch": []} for k in ("agreeing", "disagreeing")
    }
    whisper_ms: list[float] = []
    # Where a turn's time goes, per kind and mode: Whisper's own pass (on its thread), the
    # hearing (both recognisers, then combining them: the snapper when Whisper's words name
    # no object), and the rest (the gate, the dialogue and policy, the speaker's first audio).
    stages: dict[str, dict[str, dict[str, list[float]]]] = {
        k: {m: {"whisper": [], "hearing": [], "after_hearing": []} for m in ("stream", "batch")}
        for k in ("agreeing", "disagreeing")
    }
    heard: dict[str, set[str]] = {"agreeing": set(), "disagreeing": set()}
    for _ in range(n):
        for audio in utterances:
            for streaming in (True, False):
                ms, _, result = timer.turn(hearing, audio, streaming=streaming)
                kind = "agreeing" if result.agreed else "disagreeing"
                mode = "stream" if streaming else "batch"
                times[kind][mode].append(ms)
                whisper_ms.append(result.whisper_ms)
                stage = stages[kind][mode]
                stage["whisper"].append(result.whisper_ms)
                stage["hearing"].append(result.decode_ms)
                stage["after_hearing"].append(ms - result.decode_ms)
                heard[kind].add(
                    f"pocketsphinx: {result.pocketsphinx_text!r}, Whisper: {result.whisper_text!r}"
                )
    # The microphone mode: the chat's push-to-talk, heard during the recording's last quiet.
    early = {"agreeing": 0, "disagreeing": 0}
    for kind in times:
        times[kind]["microphone"] = []
    recorded = [_as_recorded(a) for a in said]
    for _ in range(mic_n):
        for audio in recorded:
            ms, result, started = timer.microphone_turn(hearing, audio)
            kind = "agreeing" if result.agreed else "disagreeing"
            times[kind]["microphone"].append(ms)
            early[kind] += started
            heard[kind].add(f"pocketsphinx: {result.pocketsphinx_text!r}, Whisper: {result.whisper_text!r}")
    agreeing_mic = times["agreeing"]["microphone"]
    return {
        "agreeing": {k: _figures(v) for k, v in times["agreeing"].items()},
        "disagreeing": {k: _figures(v) for k, v in times["disagreeing"].items()},
        "whisper_ms_median": round(statistics.median(whisper_ms), 1) if whisper_ms else None,
        "stages_ms_median": {
            k: {m: {s: round(statistics.median(v), 1) for s, v in st.items() if v} for m, st in modes.items()}
            for k, modes in stages.items()
        },
        "whisper_cpu_threads": CPU_THREADS,
        "early_hearings": early,
        "meets_target": bool(agreeing_mic) and statistics.median(agreeing_mic) <= TARGET_MEDIAN_MS,
        "heard": {k: sorted(v) for k, v in heard.items()},
    }


__all__ = ["BENCH_SENTENCE", "BENCH_VOICE", "CALM", "DISAGREEING", "NOW", "bench_voice"]
