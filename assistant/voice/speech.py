"""Speech out: espeak-ng in a subprocess.

:func:`synthesise` / :func:`write_wav` speak text into WAV data or a file; :class:`Speaker`
speaks replies in a background thread (played with ``paplay``/``aplay`` when one is installed,
otherwise synthesised only) and never blocks the caller; :func:`first_audio_ms` times
espeak-ng's start (the reply-latency benchmark's last step).
"""

from __future__ import annotations

import contextlib
import os
import queue
import shutil
import subprocess
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from .errors import VoiceError, VoiceUnavailable

DEFAULT_VOICE = "en-us"
DEFAULT_SPEED = 175
"""espeak-ng's words per minute."""


def espeak_binary() -> str | None:
    """Path of the ``espeak-ng`` executable, or None when it is not installed."""
    return shutil.which("espeak-ng")


def require_espeak() -> str:
    """The path of espeak-ng; raises :class:`VoiceUnavailable` (saying how to install it) without it."""
    path = espeak_binary()
    if path is None:
        raise VoiceUnavailable(
            "espeak-ng is not installed (Debian: apt-get install espeak-ng); speech output is off"
        )
    return path


def _espeak_args(voice: str, speed: int, pitch: int | None) -> list[str]:
    args = [require_espeak(), "-v", voice, "-s", str(int(speed))]
    if pitch is not None:
        args += ["-p", str(int(pitch))]
    return args


def _clean_for_speech(text: str) -> str:
    # espeak-ng reads a leading '-' as an option and treats some markup specially.
    text = " ".join(str(text).split())
    return text.lstrip("-") or " "


def synthesise(
    text: str, *, voice: str = DEFAULT_VOICE, speed: int = DEFAULT_SPEED, pitch: int | None = None
) -> bytes:
    """Speak ``text`` with espeak-ng and return the WAV file's bytes (22.05 kHz mono)."""
    proc = subprocess.run(
        [*_espeak_args(voice, speed, pitch), "--stdout", "--", _clean_for_speech(text)],
        capture_output=True,
        check=False,
        timeout=60,
    )
    if proc.returncode != 0 or len(proc.stdout) <= 44:
        raise VoiceError(f"espeak-ng failed: {proc.stderr.decode(errors='replace').strip() or 'no audio'}")
    return _fix_wav_sizes(proc.stdout)


def _fix_wav_sizes(data: bytes) -> bytes:
    """espeak-ng --stdout cannot seek back to fill in the RIFF sizes; fill them in."""
    if data[:4] != b"RIFF" or data[8:12] != b"WAVE":
        return data
    out = bytearray(data)
    out[4:8] = (len(data) - 8).to_bytes(4, "little")
    pos = 12
    while pos + 8 <= len(out):
        chunk, size = bytes(out[pos : pos + 4]), int.from_bytes(out[pos + 4 : pos + 8], "little")
        if chunk == b"data":
            out[pos + 4 : pos + 8] = (len(out) - pos - 8).to_bytes(4, "little")
            break
        pos += 8 + size
    return bytes(out)


def write_wav(
    text: str,
    path: str | Path,
    *,
    voice: str = DEFAULT_VOICE,
    speed: int = DEFAULT_SPEED,
    pitch: int | None = None,
) -> Path:
    """Speak ``text`` into the WAV file ``path`` (made, with its folders, if missing)."""
    path = Path(path)
    if path.parent and not path.parent.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
    proc = subprocess.run(
        [*_espeak_args(voice, speed, pitch), "-w", str(path), "--", _clean_for_speech(text)],
        capture_output=True,
        check=False,
        timeout=60,
    )
    if proc.returncode != 0 or not path.exists():
        raise VoiceError(f"espeak-ng failed: {proc.stderr.decode(errors='replace').strip() or 'no file'}")
    return path


def audio_player() -> list[str] | None:
    """The command that plays a WAV stream from stdin (``aplay``/``paplay``), or None."""
    for name, args in (("paplay", []), ("aplay", ["-q", "-"])):
        path = shutil.which(name)
        if path:
            return [path, *args]
    return None


def audio_output_problem(player: list[str] | None) -> str | None:
    """Why ``player`` cannot be heard here (no sound card, no sound server), or None when it can
    (or this cannot tell). A player being installed is not the same as a device to play on."""
    if player is None:
        return "no audio player is installed (alsa-utils' aplay or pulseaudio-utils' paplay)"
    name = Path(player[0]).name
    if name == "paplay":
        runtime = os.environ.get("XDG_RUNTIME_DIR")
        if os.environ.get("PULSE_SERVER") or (runtime and Path(runtime, "pulse", "native").exists()):
            return None
        return "no PulseAudio sound server is running"
    try:
        cards = Path("/proc/asound/cards").read_text(encoding="utf-8", errors="replace")
    except OSError:
        return "no sound card found (ALSA reports none)"
    if not cards.strip() or "no soundcards" in cards.lower():
        return "no sound card found (ALSA reports none)"
    return None


@dataclass
class SpokenReply:
    """One reply the :class:`Speaker` spoke (or tried to)."""

    text: str
    queued_at: float
    """``time.perf_counter()`` when ``say()`` was called."""
    first_audio_at: float | None = None
    """When espeak-ng produced the first audio samples."""
    done_at: float | None = None
    played: bool = False
    """Whether a player played it (False: synthesised only)."""
    error: str | None = None

    @property
    def latency_ms(self) -> float | None:
        """Milliseconds from ``say()`` to the first audio, when it got that far."""
        if self.first_audio_at is None:
            return None
        return (self.first_audio_at - self.queued_at) * 1000


class Speaker:
    """Speaks replies in a background thread: ``say()`` returns at once, never blocking.

    Replies are spoken in order; ``say(text, interrupt=True)`` cuts the current one short.
    With no player installed (or ``play=False``) the replies are synthesised only, so the
    timing is the same and nothing is heard. Without espeak-ng ``available`` is False and
    ``say()`` only records the reply.
    """

    def __init__(
        self,
        *,
        voice: str = DEFAULT_VOICE,
        speed: int = DEFAULT_SPEED,
        play: bool = True,
        on_error: Callable[[str], None] | None = None,
    ) -> None:
        self.voice = voice
        self.speed = speed
        self.available = espeak_binary() is not None
        self.player = audio_player() if play else None
        self.on_error = on_error
        self.spoken: list[SpokenReply] = []
        self._queue: queue.Queue[SpokenReply | None] = queue.Queue()
        self._current: list[subprocess.Popen[bytes]] = []
        self._lock = threading.Lock()
        self._idle = threading.Event()
        self._idle.set()
        self._thread = threading.Thread(target=self._run, name="arbor-speaker", daemon=True)
        self._closed = False
        self._thread.start()

    @property
    def status(self) -> str:
        """One line for the user: how replies will be spoken."""
        if not self.available:
            return "voice off: espeak-ng is not installed (apt-get install espeak-ng)"
        if self.player is None:
            return "voice on (no audio player found: replies are synthesised but not heard)"
        return f"voice on ({Path(self.player[0]).name})"

    def say(self, text: str, *, interrupt: bool = False) -> SpokenReply:
        """Queue ``text`` to be spoken and return at once."""
        reply = SpokenReply(text=str(text), queued_at=time.perf_counter())
        self.spoken.append(reply)
        if self._closed:
            reply.error = "speaker closed"
            return reply
        if not self.available:
            reply.error = "espeak-ng is not installed"
            return reply
        if interrupt:
            self.stop()
        self._idle.clear()
        self._queue.put(reply)
        return reply

    def stop(self) -> None:
        """Drop queued replies and cut the one being spoken short."""
        with contextlib.suppress(queue.Empty):
            while True:
                self._queue.get_nowait()
        with self._lock:
            for proc in self._current:
                with contextlib.suppress(OSError):
                    proc.kill()

    def wait(self, timeout: float | None = None) -> bool:
        """Block until every queued reply is done (for tests and scripts); False on timeout."""
        if not self._idle.wait(timeout):
            return False
        return self._queue.empty()

    def close(self) -> None:
        """Stop speaking and end the background thread."""
        self._closed = True
        self.stop()
        self._queue.put(None)
        self._thread.join(timeout=2)

    def __enter__(self) -> Speaker:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _run(self) -> None:
        while True:
            item = self._queue.get()
            if item is None:
                return
            try:
                self._speak(item)
            except Exception as exc:  # never let the thread die; report instead
                item.error = str(exc)
                if self.on_error is not None:
                    with contextlib.suppress(Exception):
                        self.on_error(str(exc))
            finally:
                item.done_at = time.perf_counter()
                if self._queue.empty():
                    self._idle.set()

    def _speak(self, item: SpokenReply) -> None:
        synth = subprocess.Popen(
            [*_espeak_args(self.voice, self.speed, None), "--stdout", "--", _clean_for_speech(item.text)],
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
        )
        player = None
        if self.player is not None:
            try:
                player = subprocess.Popen(
                    self.player, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
                )
            except OSError:
                player = None
        with self._lock:
            self._current = [p for p in (synth, player) if p is not None]
        try:
            assert synth.stdout is not None
            received = 0
            while True:
                chunk = (
                    synth.stdout.read1(4096) if hasattr(synth.stdout, "read1") else synth.stdout.read(4096)
                )
                if not chunk:
                    break
                received += len(chunk)
                if item.first_audio_at is None and received > 44:
                    item.first_audio_at = time.perf_counter()
                if player is not None and player.stdin is not None:
                    try:
                        player.stdin.write(chunk)
                    except (BrokenPipeError, OSError):
                        player = None
            synth.wait(timeout=60)
            if player is not None and player.stdin is not None:
                with contextlib.suppress(BrokenPipeError, OSError):
                    player.stdin.close()
                player.wait(timeout=120)
                item.played = player.returncode == 0
        finally:
            with self._lock:
                self._current = []


def first_audio_ms(text: str, *, voice: str = DEFAULT_VOICE, speed: int = DEFAULT_SPEED) -> float:
    """Milliseconds from starting espeak-ng to its first audio samples (reply latency)."""
    start = time.perf_counter()
    proc = subprocess.Popen(
        [*_espeak_args(voice, speed, None), "--stdout", "--", _clean_for_speech(text)],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
    )
    assert proc.stdout is not None
    received = 0
    first = None
    while True:
        chunk = proc.stdout.read1(4096)
        if not chunk:
            break
        received += len(chunk)
        if first is None and received > 44:
            first = time.perf_counter()
    proc.wait()
    if first is None:
        raise VoiceError("espeak-ng produced no audio")
    return (first - start) * 1000


__all__ = [
    "DEFAULT_SPEED",
    "DEFAULT_VOICE",
    "Speaker",
    "SpokenReply",
    "audio_player",
    "espeak_binary",
    "first_audio_ms",
    "require_espeak",
    "synthesise",
    "write_wav",
]
