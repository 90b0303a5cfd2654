"""The microphone: is there one (PortAudio through sounddevice, else ALSA's arecord), and
one utterance recorded from it, ended when the speaker stops.
"""

from __future__ import annotations

import contextlib
import shutil
import subprocess
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from .audio import SAMPLE_RATE, Audio
from .errors import VoiceUnavailable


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
    piece = SAMPLE_RATE // 10
    if status.backend == "sounddevice":
        import sounddevice as sd

        with sd.RawInputStream(samplerate=SAMPLE_RATE, channels=1, dtype="int16", blocksize=piece) as stream:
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


def record_utterance(
    *,
    max_seconds: float = 8.0,
    status: MicrophoneStatus | None = None,
    source: Iterable[bytes] | None = None,
) -> Audio:
    """Record one utterance from the microphone (push-to-talk).

    Recording stops 0.8 s after the speech ends (or at ``max_seconds``, or after 5 s with no
    speech); the first 0.3 s set the noise floor. ``source`` replaces the microphone with
    16 kHz mono 16-bit PCM pieces of 100 ms (a recording played in). Raises
    :class:`VoiceUnavailable`, saying so plainly, when there is no microphone.
    """
    import numpy as np

    if source is None:
        status = status or microphone_status()
        if not status.available:
            raise VoiceUnavailable(status.message)
        source = _microphone_chunks(status, max_seconds)
    chunks: list[bytes] = []
    floor: float | None = None
    spoke = False
    quiet = 0
    for i, chunk in enumerate(source):
        chunks.append(chunk)
        x = np.frombuffer(chunk[: len(chunk) // 2 * 2], dtype="<i2").astype(np.float64)
        level = float(np.sqrt(np.mean(x * x))) if len(x) else 0.0
        if i < 3:  # the first 0.3 s, before the person starts, set the noise floor
            floor = level if floor is None else min(floor, level)
        loud = level > max(3 * (floor or 0.0), 300.0)
        spoke = spoke or loud
        quiet = 0 if loud else quiet + 1
        if (spoke and quiet >= 8) or (not spoke and i >= 50) or i + 1 >= max_seconds * 10:
            break
    pcm = b"".join(chunks)
    return Audio(
        np.frombuffer(pcm[: len(pcm) // 2 * 2], dtype="<i2").astype(np.int16), SAMPLE_RATE, 1, "microphone"
    )


__all__ = ["MicrophoneStatus", "microphone_status", "record_utterance"]
