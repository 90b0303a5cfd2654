"""The microphone: is there one (PortAudio through sounddevice, else ALSA's arecord), and
one utterance recorded from it, ended when the speaker stops.
"""

from __future__ import annotations

import contextlib
import shutil
import subprocess
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

from .audio import SAMPLE_RATE, Audio
from .errors import VoiceUnavailable

PIECE_SAMPLES = SAMPLE_RATE // 10
"""The microphone's pieces: 100 ms of 16 kHz audio."""
FLOOR_PIECES = 3
"""The first 0.3 s, before the person starts, set the noise floor."""
PAUSE_PIECES = 3
"""0.3 s of quiet after speech: the utterance may have ended. It is the utterance's end (what
is heard is the audio up to here), and recognition may start while the microphone listens on."""
END_PIECES = 8
"""0.8 s of quiet after speech: the person has finished; recording stops."""
NO_SPEECH_PIECES = 50
"""5 s with no speech: recording stops."""
DEVICE_BUFFER_S = 0.5
"""The audio a sound device keeps while nothing reads it (PortAudio's suggested latency)."""
LOUD_LEVEL = 300.0
"""The least RMS level (16-bit) that counts as speech, whatever the floor."""


@dataclass(frozen=True)
class MicrophoneStatus:
    """Whether speech can be recorded here, and how."""

    available: bool
    backend: str | None
    """sounddevice | arecord | None."""
    message: str
    """One line for the user."""


def microphone_status() -> MicrophoneStatus:
    """Look for a microphone (PortAudio through sounddevice, else ALSA's arecord)."""
    try:
        import sounddevice as sd

        try:
            devices = sd.query_devices()
            inputs = [d for d in devices if d.get("max_input_channels", 0) > 0]
        except Exception:
            inputs = []
        if inputs:
            return MicrophoneStatus(True, "sounddevice", f"microphone: {inputs[0].get('name', 'default')}")
    except (ImportError, OSError):
        pass
    arecord = shutil.which("arecord")
    if arecord:
        try:
            listing = subprocess.run([arecord, "-l"], capture_output=True, text=True, timeout=5).stdout
        except (OSError, subprocess.SubprocessError):
            listing = ""
        if "card" in listing:
            return MicrophoneStatus(True, "arecord", "microphone: ALSA capture device (arecord)")
    return MicrophoneStatus(
        False,
        None,
        "No microphone found: push-to-talk is off. Type instead, or use 'arbor listen FILE.wav' "
        "(install PortAudio or alsa-utils and connect a microphone to talk).",
    )


def _microphone_chunks(status: MicrophoneStatus, seconds: float) -> Iterator[bytes]:
    """16 kHz mono 16-bit PCM from the microphone, 100 ms at a time, for up to ``seconds``."""
    piece = PIECE_SAMPLES
    if status.backend == "sounddevice":
        import sounddevice as sd

        # The device keeps up to 0.5 s: the early hearing's pocketsphinx holds the interpreter
        # for a few hundred ms while this loop waits to read (arecord's pipe keeps 2 s).
        with sd.RawInputStream(
            samplerate=SAMPLE_RATE, channels=1, dtype="int16", blocksize=piece, latency=DEVICE_BUFFER_S
        ) as stream:
            for _ in range(int(seconds * 10)):
                data, _overflowed = stream.read(piece)
                yield bytes(data)
        return
    proc = subprocess.Popen(
        [
            "arecord",
            "-q",
            "-f",
            "S16_LE",
            "-r",
            str(SAMPLE_RATE),
            "-c",
            "1",
            "-t",
            "raw",
            "-d",
            str(int(seconds) + 1),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
    )
    try:
        assert proc.stdout is not None
        for _ in range(int(seconds * 10)):
            data = proc.stdout.read(piece * 2)
            if not data:
                break
            yield data
    finally:
        proc.terminate()
        with contextlib.suppress(Exception):
            proc.wait(timeout=2)


class Endpointer:
    """Where an utterance ends, told one 100 ms piece at a time (push-to-talk's rule).

    A piece is loud above three times the noise floor (the quietest of the first
    :data:`FLOOR_PIECES`) and above :data:`LOUD_LEVEL`. The utterance is the audio up to
    :data:`PAUSE_PIECES` after its last loud piece; recording goes on to :data:`END_PIECES`
    of quiet, so that a person who pauses and goes on is heard whole. :attr:`paused` is true on
    the one piece where the quiet reaches :data:`PAUSE_PIECES`: what has been heard so far is
    then the whole utterance, unless the person speaks again.
    """

    def __init__(self, max_seconds: float = 8.0) -> None:
        self.max_pieces = max(1, int(max_seconds * 10))
        self.floor: float | None = None
        self.spoke = False
        self.quiet = 0
        self.pieces = 0
        self.speech_end = 0
        """Pieces up to and with the last loud one."""
        self.paused = False

    def add(self, chunk: bytes) -> bool:
        """Take the next piece; True when recording should stop."""
        import numpy as np

        x = np.frombuffer(chunk[: len(chunk) // 2 * 2], dtype="<i2").astype(np.float64)
        level = float(np.sqrt(np.mean(x * x))) if len(x) else 0.0
        if self.pieces < FLOOR_PIECES:
            self.floor = level if self.floor is None else min(self.floor, level)
        loud = level > max(3 * (self.floor or 0.0), LOUD_LEVEL)
        self.pieces += 1
        self.spoke = self.spoke or loud
        self.quiet = 0 if loud else self.quiet + 1
        if loud:
            self.speech_end = self.pieces
        self.paused = self.spoke and not loud and self.quiet == PAUSE_PIECES
        return (
            (self.spoke and self.quiet >= END_PIECES)
            or (not self.spoke and self.pieces > NO_SPEECH_PIECES)
            or self.pieces >= self.max_pieces
        )

    @property
    def utterance_pieces(self) -> int:
        """How many of the pieces so far are the utterance (all of them, if nobody spoke)."""
        return min(self.pieces, self.speech_end + PAUSE_PIECES) if self.spoke else self.pieces


def _audio(chunks: list[bytes]) -> Audio:
    import numpy as np

    pcm = b"".join(chunks)
    return Audio(
        np.frombuffer(pcm[: len(pcm) // 2 * 2], dtype="<i2").astype(np.int16), SAMPLE_RATE, 1, "microphone"
    )


def record_utterance(
    *,
    max_seconds: float = 8.0,
    status: MicrophoneStatus | None = None,
    source: Iterable[bytes] | None = None,
    on_pause: Callable[[Audio], None] | None = None,
) -> Audio:
    """Record one utterance from the microphone (push-to-talk).

    Recording stops 0.8 s after the speech ends (or at ``max_seconds``, or after 5 s with no
    speech); the first 0.3 s set the noise floor (:class:`Endpointer`). The utterance returned
    ends 0.3 s after the last loud piece. ``on_pause`` is called (on this thread) with the
    audio so far each time 0.3 s of quiet follow speech: if nobody speaks again, that audio
    is the utterance, so it can be heard while the microphone listens on (see
    :class:`~assistant.voice.early.EarlyHearing`). ``source`` replaces the microphone with
    16 kHz mono 16-bit PCM pieces of 100 ms (a recording played in). Raises
    :class:`VoiceUnavailable`, saying so plainly, when there is no microphone.
    """
    if source is None:
        status = status or microphone_status()
        if not status.available:
            raise VoiceUnavailable(status.message)
        source = _microphone_chunks(status, max_seconds)
    chunks: list[bytes] = []
    ends = Endpointer(max_seconds)
    for chunk in source:
        chunks.append(chunk)
        stop = ends.add(chunk)
        if ends.paused and on_pause is not None:
            on_pause(_audio(chunks))
        if stop:
            break
    return _audio(chunks[: ends.utterance_pieces])


__all__ = ["Endpointer", "MicrophoneStatus", "microphone_status", "record_utterance"]
