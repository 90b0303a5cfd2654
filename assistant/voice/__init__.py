"""Arbor's voice: speech out with espeak-ng, speech in with pocketsphinx, and the noisy-channel gate.

Speech out
    :func:`synthesise` / :func:`write_wav` run ``espeak-ng`` in a subprocess; :class:`Speaker`
    speaks replies in a background thread (played with ``aplay``/``paplay`` when one is
    installed, otherwise synthesised only) and never blocks the caller.

Speech in
    :func:`load_wav` reads a WAV file of any rate and channel count and resamples it to 16 kHz
    mono (it refuses other formats and over-long files with a clear :class:`AudioInputError`).
    :func:`build_grammar` turns the dialogue's own hassil sentence templates, the catalogue's
    names and aliases and the answer word lists into a grammar (:class:`VoiceGrammar`, JSGF
    text from :meth:`VoiceGrammar.jsgf`), one top rule per dialogue context: a new request,
    or the answer to the question the robot just asked (what the kitchen knife is for, ...).
    :class:`Recogniser` wraps ``pocketsphinx.Decoder`` with one finite-state search per
    context, built from the same rules (pocketsphinx's own JSGF compiler takes seconds and
    hundreds of MB on this grammar; ``compiler="jsgf"`` still uses it). Words missing from the
    pronunciation dictionary get pronunciations from espeak-ng's phonemes. The grammar is
    searched in two halves side by side (:func:`grammar_halves`: everyday object words, and
    dangerous or mind-altering ones). A result is text plus a confidence (grammar path vs. a
    free phone loop), the other half's best sentence (its rival) and how close it came, and
    says whether the grammar matched the whole sentence.

The noisy channel
    :class:`VoiceGate` wraps a :class:`dialogue.manager.DialogueManager`. It never acts on an
    empty, partial or low-confidence result; it holds back the grant of a dangerous or
    mind-altering object (or any grant heard with middling confidence) and first asks
    "Did you say the kitchen knife?" ("yes" grants, "no" drops it). Refusals need no
    confirmation. Words that fit about as well naming an everyday object as a dangerous one
    are taken as neither: the robot asks which, with yes/no questions.
    :func:`listen_turn` runs one spoken turn from a WAV file;
    :func:`record_from_microphone` / :class:`VoiceSession` serve the chat's push-to-talk.

Heavy imports (numpy, soundfile, pocketsphinx) happen inside the functions that need them.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import queue
import re
import shutil
import subprocess
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover - typing only
    import numpy as np

    from dialogue.manager import DialogueManager, Sensors, Turn
    from dialogue.nlu import Language
    from policy.decision import Decision
    from policy.household import Household

SAMPLE_RATE = 16000
"""The rate the recogniser works at (the acoustic model's)."""
MAX_SECONDS = 60.0
"""Longer recordings are refused: one turn is one sentence or two."""
DEFAULT_VOICE = "en-us"
DEFAULT_SPEED = 175
"""espeak-ng's words per minute."""
ACCENTS = ("en-gb",)
"""espeak-ng voices whose pronunciations are added as alternates to every grammar word (by
:meth:`Recogniser.for_language`): British English speakers are heard better, and US ones no
worse (on the spoken sets of :mod:`assistant.bench.voice`)."""
CONTEXTS = ("request", "intended_use", "adult_present", "allergies", "object", "confirm", "any")
"""Grammar contexts: what the next utterance may be (a request, or an answer to a question)."""
REJECT_BELOW = 0.1
"""Results with a lower confidence are never acted on ("Sorry, I didn't catch that")."""
CONFIRM_BELOW = 0.5
"""Grants heard with a lower confidence are confirmed first, whatever the object."""
NARROWBAND_BELOW = 11025
"""Audio recorded at a lower rate than this (8 kHz telephone audio) is band-limited."""
NARROWBAND_CONFIDENCE = 0.45
"""The highest confidence band-limited audio is given: below :data:`CONFIRM_BELOW`, so that
any grant heard in it is confirmed first (and above :data:`REJECT_BELOW`: it is still heard)."""
CHOOSE_BELOW = 2.0
"""When the best sentence naming an object of the other kind (everyday / dangerous) fits
the audio within this many log units per frame, the robot asks which of the two was said.
Measured on the spoken sets (``python -m assistant.bench.voice --accuracy``): it catches most
mishearings across the two kinds while asking on fewer than one in ten correct hearings."""
CONFIDENCE_MIDPOINT = 33.0
"""The ratio scored 0.5: requests that score below it are confirmed before a grant."""
CONFIDENCE_SCALE = 4.0
"""Confidence = logistic((ratio + MIDPOINT) / SCALE) of the per-frame likelihood ratio."""
ADAPT_FRAMES = 200
"""How far :meth:`Recogniser.recognise` moves the cepstral mean from the voice's (the model's,
cold) towards an utterance's own: ``n / (n + ADAPT_FRAMES)`` for ``n`` frames (10 ms), so a
3-second request moves it 0.6 of the way and a "yes" a fifth. Heard cold, as ``arbor listen``
always hears, object accuracy on the held-out voices of ``voice_bench`` went from 0.77 (one
feature pass of pocketsphinx's live mean) to 0.85."""
VOICE_FRAMES = 1500
"""The voice's mean follows the last ~15 seconds of whole utterances."""
DECODER_SETTINGS: dict[str, Any] = {"bestpath": False, "lw": 4.0}
"""pocketsphinx settings (bestpath lattices cost seconds on this grammar and gained nothing)."""


class VoiceError(Exception):
    """Base of the voice layer's errors."""


class AudioInputError(VoiceError):
    """Audio that cannot be used as a spoken turn (not a WAV, unreadable, empty, too long)."""


class VoiceUnavailable(VoiceError):
    """A voice component (espeak-ng, pocketsphinx, a player or microphone) is missing."""


# =========================================================================================
# Speech out: espeak-ng
# =========================================================================================


def espeak_binary() -> str | None:
    """Path of the ``espeak-ng`` executable, or None when it is not installed."""
    return shutil.which("espeak-ng")


def _require_espeak() -> str:
    path = espeak_binary()
    if path is None:
        raise VoiceUnavailable(
            "espeak-ng is not installed (Debian: apt-get install espeak-ng); speech output is off"
        )
    return path


def _espeak_args(voice: str, speed: int, pitch: int | None) -> list[str]:
    args = [_require_espeak(), "-v", voice, "-s", str(int(speed))]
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


def espeak_voices() -> list[str]:
    """The English voices espeak-ng offers (language codes such as ``en-us``, ``en-gb``)."""
    if espeak_binary() is None:
        return []
    proc = subprocess.run(
        [_require_espeak(), "--voices=en"], capture_output=True, text=True, check=False, timeout=20
    )
    voices = []
    for line in proc.stdout.splitlines()[1:]:
        parts = line.split()
        if len(parts) >= 2:
            voices.append(parts[1])
    return voices


def audio_player() -> list[str] | None:
    """The command that plays a WAV stream from stdin (``aplay``/``paplay``), or None."""
    for name, args in (("paplay", []), ("aplay", ["-q", "-"])):
        path = shutil.which(name)
        if path:
            return [path, *args]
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


# =========================================================================================
# Audio in: WAV files at any rate, resampled to 16 kHz mono
# =========================================================================================


@dataclass(frozen=True)
class Audio:
    """Speech ready for the recogniser: 16 kHz mono 16-bit samples."""

    samples: np.ndarray
    """int16 samples at :data:`SAMPLE_RATE`."""
    source_rate: int = SAMPLE_RATE
    source_channels: int = 1
    source: str = "<memory>"

    @property
    def seconds(self) -> float:
        """Duration in seconds."""
        return len(self.samples) / SAMPLE_RATE

    def pcm(self) -> bytes:
        """Raw little-endian 16-bit PCM, as pocketsphinx wants it."""
        return self.samples.astype("<i2", copy=False).tobytes()

    @property
    def rms(self) -> float:
        """Root-mean-square level, as a fraction of full scale."""
        import numpy as np

        if len(self.samples) == 0:
            return 0.0
        x = self.samples.astype(np.float64) / 32768.0
        return float(np.sqrt(np.mean(x * x)))


def resample(samples: np.ndarray, rate_in: int, rate_out: int = SAMPLE_RATE) -> np.ndarray:
    """Resample float samples (one channel) with a windowed-sinc low-pass and interpolation."""
    import numpy as np

    x = np.asarray(samples, dtype=np.float64)
    if rate_in == rate_out or len(x) == 0:
        return x
    if rate_out < rate_in:
        # Anti-alias: low-pass at 0.45 of the output rate before decimating.
        cutoff = 0.45 * rate_out / rate_in
        taps = 63
        n = np.arange(taps) - (taps - 1) / 2
        kernel = 2 * cutoff * np.sinc(2 * cutoff * n) * np.blackman(taps)
        kernel /= kernel.sum()
        x = np.convolve(x, kernel, mode="same")
    n_out = round(len(x) * rate_out / rate_in)
    t = np.arange(n_out) * (rate_in / rate_out)
    return np.interp(t, np.arange(len(x)), x)


def _to_audio(data: np.ndarray, rate: int, source: str) -> Audio:
    import numpy as np

    channels = 1 if data.ndim == 1 else data.shape[1]
    mono = data if data.ndim == 1 else data.mean(axis=1)
    mono = np.nan_to_num(np.asarray(mono, dtype=np.float64))
    mono = resample(mono, rate, SAMPLE_RATE)
    ints = np.clip(np.round(mono * 32767.0), -32768, 32767).astype(np.int16)
    return Audio(ints, rate, channels, source)


def load_wav(path: str | Path, *, max_seconds: float = MAX_SECONDS) -> Audio:
    """Read a WAV file (any rate, any channels, PCM or float) as 16 kHz mono.

    Raises :class:`AudioInputError` with a clear message for a missing file, a file that is
    not a WAV, an unreadable or empty WAV, or one longer than ``max_seconds``.
    """
    path = Path(path)
    if not path.exists():
        raise AudioInputError(f"{path}: no such file")
    if path.is_dir():
        raise AudioInputError(f"{path}: is a folder, not a WAV file")
    try:
        with path.open("rb") as fh:
            head = fh.read(12)
    except OSError as exc:
        raise AudioInputError(f"{path}: cannot be read ({exc.strerror or exc})") from exc
    if len(head) < 12 or head[:4] not in (b"RIFF", b"RIFX", b"RF64") or head[8:12] != b"WAVE":
        raise AudioInputError(f"{path}: is not a WAV file (expected a RIFF/WAVE header)")
    return _read_wav(path, str(path), max_seconds)


def wav_bytes_to_audio(data: bytes, *, max_seconds: float = MAX_SECONDS, source: str = "<bytes>") -> Audio:
    """Like :func:`load_wav`, for WAV data already in memory (espeak-ng's output)."""
    if len(data) < 12 or data[:4] not in (b"RIFF", b"RIFX", b"RF64") or data[8:12] != b"WAVE":
        raise AudioInputError(f"{source}: is not WAV data")
    return _read_wav(io.BytesIO(data), source, max_seconds)


def _read_wav(handle: Any, source: str, max_seconds: float) -> Audio:
    import soundfile as sf

    try:
        with sf.SoundFile(handle) as snd:
            if snd.format not in ("WAV", "WAVEX", "RF64"):
                raise AudioInputError(f"{source}: is not a WAV file ({snd.format})")
            rate, frames = snd.samplerate, snd.frames
            if rate <= 0:
                raise AudioInputError(f"{source}: has no sample rate")
            seconds = frames / rate
            if seconds > max_seconds:
                raise AudioInputError(
                    f"{source}: is {_duration(seconds)} long; a spoken turn may be at most "
                    f"{_duration(max_seconds)}. Record one request at a time."
                )
            if frames == 0:
                raise AudioInputError(f"{source}: holds no audio (0 samples)")
            data = snd.read(dtype="float32", always_2d=False)
    except AudioInputError:
        raise
    except Exception as exc:  # soundfile raises LibsndfileError / RuntimeError / ValueError
        raise AudioInputError(f"{source}: is not a readable WAV file ({exc})") from exc
    if len(data) == 0:
        raise AudioInputError(f"{source}: holds no audio (0 samples)")
    return _to_audio(data, rate, source)


def _duration(seconds: float) -> str:
    if seconds >= 90:
        return f"{seconds / 60:.1f} minutes"
    return f"{seconds:.1f} s"


def audio_from_samples(
    samples: Sequence[float] | np.ndarray, rate: int, *, source: str = "<samples>"
) -> Audio:
    """Audio from float samples in [-1, 1] at ``rate`` (one or more channels)."""
    import numpy as np

    return _to_audio(np.asarray(samples, dtype=np.float64), rate, source)


# =========================================================================================
# The grammar: hassil templates + catalogue + answer phrases -> JSGF
# =========================================================================================


@dataclass(frozen=True)
class Word:
    """A literal word of the grammar."""

    text: str


@dataclass(frozen=True)
class Seq:
    """Items one after another."""

    items: tuple[Node, ...]


@dataclass(frozen=True)
class Alt:
    """One of several alternatives."""

    options: tuple[Node, ...]


@dataclass(frozen=True)
class Opt:
    """An optional item."""

    item: Node


@dataclass(frozen=True)
class Ref:
    """A reference to a named rule."""

    name: str


@dataclass(frozen=True)
class Rep:
    """An item once or more (JSGF ``+``: one copy of the item in the search, looped)."""

    item: Node


Node = Word | Seq | Alt | Opt | Ref | Rep
"""A grammar expression."""

EMPTY = Seq(())

_TEMPLATE_TOKEN = re.compile(r"\s*(\(|\)|\[|\]|\||<[^>]+>|\{[^}]+\}|[^\s()\[\]|<>{}]+)")


class TemplateError(VoiceError):
    """A sentence template the grammar builder cannot read."""


def _words_of(phrase: str) -> list[str]:
    """A phrase as grammar words: lower case, hyphens split, other punctuation dropped."""
    phrase = phrase.lower().replace("\u2019", "'").replace("-", " ")
    out = []
    for w in re.sub(r"[^\w' ]+", " ", phrase).split():
        w = w.strip("'")
        if w:
            out.append(w)
    return out


def seq(*items: Node) -> Node:
    """A sequence, flattened (one item stands for itself)."""
    flat: list[Node] = []
    for item in items:
        if isinstance(item, Seq):
            flat.extend(item.items)
        else:
            flat.append(item)
    return flat[0] if len(flat) == 1 else Seq(tuple(flat))


def alt(*options: Node) -> Node:
    """Alternatives, de-duplicated, flattened and factored; an empty alternative makes it optional.

    Alternatives that start (or end) with the same item share it, so "kitchen knife |
    kitchen roll" becomes "kitchen (knife | roll)": the same language, a smaller search.
    """
    seen: dict[Node, None] = {}
    optional = False
    for option in options:
        for o in option.options if isinstance(option, Alt) else (option,):
            if o == EMPTY:
                optional = True
            else:
                seen.setdefault(o, None)
    # "nevermind" next to "never mind", "breadknife" next to "bread knife": one sound, one path.
    joined = {
        "".join(i.text for i in o.items)
        for o in seen
        if isinstance(o, Seq) and all(isinstance(i, Word) for i in o.items)
    }
    opts = [o for o in seen if not (isinstance(o, Word) and o.text in joined)]
    opts = _factor(opts, first=True)
    if len(opts) > 1:
        opts = _factor(opts, first=False)
    if not opts:
        return EMPTY
    node = opts[0] if len(opts) == 1 else Alt(tuple(opts))
    return opt(node) if optional else node


def _factor(options: list[Node], *, first: bool) -> list[Node]:
    groups: dict[Node, list[Node]] = {}
    for o in options:
        items = o.items if isinstance(o, Seq) else (o,)
        key = items[0] if first else items[-1]
        rest = items[1:] if first else items[:-1]
        groups.setdefault(key, []).append(seq(*rest) if rest else EMPTY)
    if len(groups) == len(options):
        return options
    out: list[Node] = []
    for key, rests in groups.items():
        if len(rests) == 1:
            rest = rests[0]
            out.append(seq(key, rest) if first else seq(rest, key))
        else:
            inner = alt(*rests)
            out.append(seq(key, inner) if first else seq(inner, key))
    return out


def opt(item: Node) -> Node:
    """An optional item."""
    if item == EMPTY or isinstance(item, Opt):
        return item
    return Opt(item)


def parse_template(text: str, contract: Callable[[list[str]], Node] | None = None) -> Node:
    """Parse hassil template syntax: words, ``(a|b)``, ``[optional]``, ``<rule>``, ``{list}``.

    ``{object}`` becomes a reference to the rule ``object``. ``contract`` turns a run of
    literal words into a node (used to allow "i'm" where the template says "i am").
    """
    tokens = [m.group(1) for m in _TEMPLATE_TOKEN.finditer(text)]
    pos = 0

    def words_node(run: list[str]) -> list[Node]:
        if not run:
            return []
        if contract is not None:
            return [contract(run)]
        return [Word(w) for w in run]

    def parse_alt(closing: str | None) -> Node:
        nonlocal pos
        options: list[Node] = []
        items: list[Node] = []
        run: list[str] = []
        while pos < len(tokens):
            tok = tokens[pos]
            pos += 1
            if tok == "|":
                items += words_node(run)
                run = []
                options.append(seq(*items) if items else EMPTY)
                items = []
            elif tok in (")", "]"):
                if tok != closing:
                    raise TemplateError(f"unbalanced {tok!r} in template {text!r}")
                items += words_node(run)
                options.append(seq(*items) if items else EMPTY)
                return alt(*options)
            elif tok in ("(", "["):
                items += words_node(run)
                run = []
                inner = parse_alt(")" if tok == "(" else "]")
                items.append(opt(inner) if tok == "[" else inner)
            elif tok.startswith("<"):
                items += words_node(run)
                run = []
                items.append(Ref(_rule_name(tok[1:-1])))
            elif tok.startswith("{"):
                items += words_node(run)
                run = []
                items.append(Ref(_rule_name(tok[1:-1].split(":")[0])))
            else:
                run += _words_of(tok)
        if closing is not None:
            raise TemplateError(f"missing {closing!r} in template {text!r}")
        items += words_node(run)
        options.append(seq(*items) if items else EMPTY)
        return alt(*options)

    return parse_alt(None)


def _rule_name(name: str) -> str:
    return re.sub(r"\W+", "_", name.strip().lower())


def phrases(items: Iterable[str], contract: Callable[[list[str]], Node] | None = None) -> Node:
    """Alternatives of literal phrases."""
    nodes = []
    for item in items:
        words = _words_of(item)
        if words:
            nodes.append(contract(words) if contract else seq(*(Word(w) for w in words)))
    return alt(*nodes)


def _prune(node: Node, drop: frozenset[str]) -> Node | None:
    """``node`` without the words in ``drop``; None when nothing of it is left to say."""
    if isinstance(node, Word):
        return None if node.text in drop else node
    if isinstance(node, Ref):
        return node
    if isinstance(node, Opt):
        inner = _prune(node.item, drop)
        return EMPTY if inner is None else opt(inner)
    if isinstance(node, Rep):
        inner = _prune(node.item, drop)
        return None if inner is None else Rep(inner)
    if isinstance(node, Seq):
        items = []
        for item in node.items:
            pruned = _prune(item, drop)
            if pruned is None:
                return None
            items.append(pruned)
        return seq(*items) if items else EMPTY
    if isinstance(node, Alt):
        options = [o for o in (_prune(o, drop) for o in node.options) if o is not None]
        return alt(*options) if options else None
    raise TypeError(node)


def _node_words(node: Node, rules: dict[str, Node], out: set[str], seen: set[str]) -> None:
    if isinstance(node, Word):
        out.add(node.text)
    elif isinstance(node, Seq):
        for i in node.items:
            _node_words(i, rules, out, seen)
    elif isinstance(node, Alt):
        for o in node.options:
            _node_words(o, rules, out, seen)
    elif isinstance(node, Opt | Rep):
        _node_words(node.item, rules, out, seen)
    elif isinstance(node, Ref) and node.name not in seen:
        seen.add(node.name)
        _node_words(rules[node.name], rules, out, seen)


def _jsgf(node: Node, top: bool = False) -> str:
    if isinstance(node, Word):
        return node.text
    if isinstance(node, Ref):
        return f"<{node.name}>"
    if isinstance(node, Opt):
        return f"[{_jsgf(node.item, top=True)}]"
    if isinstance(node, Rep):
        return f"({_jsgf(node.item, top=True)})+"
    if isinstance(node, Seq):
        inner = " ".join(_jsgf(i) for i in node.items)
        return inner
    if isinstance(node, Alt):
        inner = " | ".join(_jsgf(o, top=True) for o in node.options)
        return inner if top else f"({inner})"
    raise TypeError(node)


@dataclass
class VoiceGrammar:
    """The recogniser's grammar: named rules and one top rule per dialogue context."""

    rules: dict[str, Node]
    """Rule name -> expression (every rule, the contexts' top rules included)."""
    contexts: dict[str, str]
    """Context (see :data:`CONTEXTS`) -> the name of its top rule."""
    sources: dict[str, str] = field(default_factory=dict)
    """Rule name -> where it came from (for reports)."""
    object_phrases: dict[str, tuple[str, ...]] = field(default_factory=dict)
    """Catalogue object -> the phrases that name it alone (every object, in either half)."""
    risk: str | None = None
    """The half of the grammar this is (see :func:`build_grammar`), or None for all of it."""
    object_risks: dict[str, str] = field(default_factory=dict)
    """Catalogue object -> its kind (:data:`RISKS`)."""
    name_risks: dict[str, frozenset[str]] = field(default_factory=dict)
    """Object phrase listened for -> the kinds of the objects it can name."""

    def top(self, context: str) -> Node:
        """The expression of a context. Besides the named ones (:data:`CONTEXTS` and
        ``intended_use:OBJECT``), ``choice:A|B`` is the answer to "I heard the A or the B. Did
        you say the A?": yes or no, either object's phrases (with "the", "I said", ...), or
        never mind."""
        if context.startswith("choice:"):
            return self._choice(context.removeprefix("choice:").split("|"))
        return Ref(self.top_rule(context))

    def _choice(self, objects: list[str]) -> Node:
        # A half hears only its own kind's option, so that the two options are weighed
        # against each other once more, on the answer.
        mine = [o for o in objects if self.risk is None or self.object_risks.get(o) in (None, self.risk)]
        # An option may be a shared head noun ("cutter"): then it is its own phrase.
        names = sorted({p for o in mine for p in self.object_phrases.get(o, (o,))})
        if not names:
            return Ref(self.top_rule("confirm"))

        def maybe(rule: str) -> Node:
            return opt(Ref(rule)) if rule in self.rules else EMPTY

        said = seq(
            maybe("filler"),
            opt(phrases(("i said", "i want", "i meant", "i mean", "it is", "it was", "just"))),
            maybe("object_det"),
            phrases(names),
            opt(Word("please")),
        )
        others = [Ref(r) for r in ("answer_confirm", "cancel_words") if r in self.rules]
        return alt(said, *others)

    def words(self) -> set[str]:
        """Every word the grammar can produce."""
        out: set[str] = set()
        seen: set[str] = set()
        for name in self.contexts.values():
            _node_words(Ref(name), self.rules, out, seen)
        return out

    def jsgf(self, name: str = "arbor") -> str:
        """The whole grammar as JSGF text (each context's top rule is public)."""
        public = set(self.contexts.values())
        lines = ["#JSGF V1.0;", "", f"grammar {name};", ""]
        for rule, node in self.rules.items():
            prefix = "public " if rule in public else ""
            lines.append(f"{prefix}<{rule}> = {_jsgf(node, top=True)};")
        return "\n".join(lines) + "\n"

    def transitions(self, context: str = "any") -> tuple[int, int, list[tuple[Any, ...]]]:
        """The finite-state grammar of ``context``: (start, final, transitions).

        Each transition is ``(from, to, probability, word)`` or ``(from, to, probability)``
        for a null one, as ``pocketsphinx.Decoder.create_fsg`` takes them. Alternatives share
        their start and end states (no null fan-out) and null transitions are closed over
        here, so the search stays small; sphinxbase's own JSGF compiler makes a null
        transition per alternative, which for this grammar costs seconds and hundreds of MB.
        """
        words: list[tuple[int, int, str]] = []
        nulls: dict[int, set[int]] = {}
        counter = [2]

        def state() -> int:
            counter[0] += 1
            return counter[0] - 1

        def null(a: int, b: int) -> None:
            if a != b:
                nulls.setdefault(a, set()).add(b)

        def build(node: Node, a: int, b: int, depth: int) -> None:
            if depth > 200:
                raise TemplateError("grammar rules nest too deeply (a rule refers to itself?)")
            if isinstance(node, Word):
                words.append((a, b, node.text))
            elif isinstance(node, Ref):
                build(self.rules[node.name], a, b, depth + 1)
            elif isinstance(node, Alt):
                for o in node.options:
                    build(o, a, b, depth + 1)
            elif isinstance(node, Opt):
                build(node.item, a, b, depth + 1)
                null(a, b)
            elif isinstance(node, Rep):
                s1, s2 = state(), state()
                null(a, s1)
                build(node.item, s1, s2, depth + 1)
                null(s2, s1)
                null(s2, b)
            elif isinstance(node, Seq):
                if not node.items:
                    null(a, b)
                    return
                cur = a
                for k, item in enumerate(node.items):
                    nxt = b if k == len(node.items) - 1 else state()
                    build(item, cur, nxt, depth + 1)
                    cur = nxt
            else:  # pragma: no cover
                raise TypeError(node)

        start, final = 0, 1
        build(self.top(context), start, final, 0)
        # Close the null transitions (the search follows one null hop at a time).
        closed: dict[int, set[int]] = {}
        for a in nulls:
            seen: set[int] = set()
            stack = list(nulls[a])
            while stack:
                s = stack.pop()
                if s in seen or s == a:
                    continue
                seen.add(s)
                stack.extend(nulls.get(s, ()))
            closed[a] = seen
        out_degree: dict[int, int] = {}
        for a, _, _ in words:
            out_degree[a] = out_degree.get(a, 0) + 1
        for a, targets in closed.items():
            out_degree[a] = out_degree.get(a, 0) + len(targets)
        # Every way out of a state is equally likely (as pocketsphinx's JSGF compiler does).
        trans: list[tuple[Any, ...]] = [(a, b, 1.0 / out_degree[a], w) for a, b, w in words]
        for a, targets in closed.items():
            trans.extend((a, b, 1.0 / out_degree[a]) for b in sorted(targets))
        return start, final, trans

    def top_rule(self, context: str) -> str:
        """The top rule of a context ('any' when the context is unknown)."""
        return self.contexts.get(context, self.contexts["any"])

    def accepts(self, text: str, context: str = "any") -> bool:
        """Whether the grammar of ``context`` matches the whole of ``text`` (words, lower case)."""
        words = tuple(text.lower().split())
        memo: dict[tuple[int, int], frozenset[int]] = {}
        ends = self._ends(self.top(context), words, 0, memo)
        return len(words) in ends

    def _ends(
        self, node: Node, words: tuple[str, ...], i: int, memo: dict[tuple[int, int], frozenset[int]]
    ) -> frozenset[int]:
        key = (id(node), i)
        hit = memo.get(key)
        if hit is not None:
            return hit
        result: frozenset[int]
        if isinstance(node, Word):
            result = frozenset({i + 1}) if i < len(words) and words[i] == node.text else frozenset()
        elif isinstance(node, Ref):
            memo[key] = frozenset()  # guards against (unexpected) left recursion
            result = self._ends(self.rules[node.name], words, i, memo)
        elif isinstance(node, Opt):
            result = frozenset({i}) | self._ends(node.item, words, i, memo)
        elif isinstance(node, Rep):
            acc_rep: set[int] = set()
            frontier = {i}
            while frontier:
                nxt_rep: set[int] = set()
                for j in frontier:
                    nxt_rep |= self._ends(node.item, words, j, memo)
                frontier = nxt_rep - acc_rep
                acc_rep |= nxt_rep
            result = frozenset(acc_rep)
        elif isinstance(node, Alt):
            acc: set[int] = set()
            for o in node.options:
                acc |= self._ends(o, words, i, memo)
            result = frozenset(acc)
        elif isinstance(node, Seq):
            current = {i}
            for item in node.items:
                nxt: set[int] = set()
                for j in current:
                    nxt |= self._ends(item, words, j, memo)
                current = nxt
                if not current:
                    break
            result = frozenset(current)
        else:  # pragma: no cover
            raise TypeError(node)
        memo[key] = result
        return result


# Words for the parts of the grammar the language data leaves to code.
_DETERMINERS = (
    "the", "a", "an", "some", "any", "my", "your", "our", "his", "her", "their", "another",
    "a couple of", "a few", "a pair of", "a bit of", "a little bit of", "a piece of", "a lot of",
    "lots of", "some more", "one more", "the other", "a new",
)  # fmt: skip
"""Before the object words. Demonstratives ("that", "this") are left out: spoken, "the" and
"that" are near-homophones, and the dialogue ignores both."""
_ADJECTIVES = ("big", "small", "sharp", "spare", "other")
_PURPOSE_LEADS = (
    "to", "for", "so i can", "so that i can", "so we can", "so that we can", "because",
    "because i want to", "because i need to", "because we need to", "in order to",
)  # fmt: skip
_USE_INTROS = (
    "to", "for", "it is for", "it is to", "that is for", "i want to", "i need to", "we want to",
    "because i", "because we", "because my", "so i", "i", "we", "my", "i have", "i have got",
    "i have a", "i just", "i am just", "i need it", "i want it", "it is",
    "we need to", "i would like to", "i want it to", "i need it to", "i need it for",
    "i want it for", "i need them to", "i need them for", "i want to use it to",
    "i am going to", "we are going to", "i am trying to", "i have to", "we have to",
    "i will use it to", "i will use it for", "i am", "we are", "so i can", "so that i can",
    "so we can", "because i want to", "because i need to", "because", "i wanna",
)  # fmt: skip
_USE_DETS = (
    "the", "a", "an", "my", "some", "our", "his", "her", "your", "their", "this", "that",
    "these", "those", "me", "him", "them", "us", "it", "up", "down", "off", "out",
)  # fmt: skip
_USE_LINKS = ("and", "for", "with", "to", "of", "on", "in", "at", "then", "so", "from", "into")
_USE_EXTRA_WORDS = (
    "cut", "open", "make", "use", "clean", "fix", "light", "eat", "read", "play", "write",
    "wear", "put", "hang", "build", "take", "do", "help", "work", "school", "food", "dinner",
    "lunch", "breakfast", "someone", "somebody", "myself", "himself", "herself", "brother",
    "sister", "people", "cat", "dog", "neighbour", "neighbor", "friend", "baby", "kids", "kid",
    "everyone", "everybody", "house", "room", "thing", "things", "stuff", "something",
)  # fmt: skip
_YES_NO_TAILS = (
    "please", "i did", "i do", "i did not", "i do not", "that is right", "that is it", "that is correct",
    "that is wrong", "it is", "it is not", "i am", "i am not", "thanks", "thank you", "exactly",
    "that one", "not that", "go ahead", "do it", "do not", "never mind", "wrong",
)  # fmt: skip
_ORDINALS = ("first", "second", "third", "last")
_PEOPLE = (
    "brother", "sister", "brothers", "sisters", "friend", "friends", "cousin", "cousins", "kids",
    "children", "baby", "dog", "cat", "little brother", "little sister",
)  # fmt: skip
_FEELING_LEADS = (
    "i want to", "i wanna", "i am going to", "i feel like", "i am", "i just want to", "i", "i might",
    "i will", "i think i will", "sometimes i want to", "i am thinking of", "i am thinking about",
)  # fmt: skip
_WHICH_LEADS = (
    "the", "i want", "i want the", "i need the", "i mean", "i mean the", "i meant", "i meant the",
    "i would like the", "give me the", "get me the", "bring me the", "it is the", "just the",
)  # fmt: skip


def build_grammar(
    language: Language,
    household: Household | None = None,
    *,
    with_purpose: bool = False,
    risk: str | None = None,
) -> VoiceGrammar:
    """See :func:`_build_grammar`; with ``risk``, the half of the grammar of that kind."""
    if risk is not None and risk not in RISKS:
        raise ValueError(f"risk must be one of {', '.join(RISKS)}, not {risk!r}")
    grammar, object_rule = _build_grammar(language, household, with_purpose=with_purpose)
    return grammar if risk is None else _half(grammar, object_rule, risk)


def grammar_halves(
    language: Language, household: Household | None = None
) -> tuple[VoiceGrammar, dict[str, VoiceGrammar]]:
    """The whole grammar and its halves by :data:`RISKS` (built once, the halves share all
    but the object-name rule)."""
    grammar, object_rule = _build_grammar(language, household)
    return grammar, {r: _half(grammar, object_rule, r) for r in RISKS}


def _half(grammar: VoiceGrammar, object_rule: Callable[[list[str]], Node], risk: str) -> VoiceGrammar:
    names = sorted(n for n, kinds in grammar.name_risks.items() if not kinds or risk in kinds)
    return replace(grammar, rules={**grammar.rules, "object_name": object_rule(names)}, risk=risk)


def _build_grammar(
    language: Language, household: Household | None = None, *, with_purpose: bool = False
) -> tuple[VoiceGrammar, Callable[[list[str]], Node]]:
    """The grammar of everything the dialogue understands, from its own language data.

    Requests come from the hassil sentence templates (``intents`` and ``expansion_rules`` of
    ``language.yaml``), with ``{object}`` standing for a determiner, an adjective and any
    catalogue name, alias, plural form or shared head noun ("knife"), followed,
    with ``with_purpose``, by a purpose ("... to chop onions"; off by default: it makes every
    request much harder to recognise, and the robot asks what for anyway). Answers come from the answer word lists (yes/no,
    adult presence, allergies), the catalogue's intended-use phrases and harm words. With a
    household, "lu's wallet" style possessives of its members are included.

    A half of the grammar (``build_grammar(risk=...)``, :func:`grammar_halves`) has only the
    object words of one kind of object, everyday or risky (a word shared by both kinds,
    "keys", stays in both): the :class:`Recogniser` searches the two halves side by side, so
    that an everyday object and a dangerous one are always weighed against each other on the
    audio. Returned with the grammar: the function that makes the object-name rule of a list
    of object phrases.
    """
    data = language.data
    contract = _contractor(data.get("contractions") or {})
    rules: dict[str, Node] = {}
    sources: dict[str, str] = {}

    def add(name: str, node: Node, source: str) -> Ref:
        rules[name] = node
        sources[name] = source
        return Ref(name)

    for name, template in (data.get("expansion_rules") or {}).items():
        add(_rule_name(name), parse_template(str(template), contract), "language.yaml expansion_rules")

    # {object}: what the object words can be.
    catalogue = language.catalogue.objects
    named = spoken_name_objects(language)
    name_risks = {words: frozenset(object_risk(catalogue[n]) for n in ns) for words, ns in named.items()}
    object_phrases: dict[str, list[str]] = {}
    for words, objects in sorted(named.items()):
        if len(objects) == 1:  # a shared head ("keys") picks out neither of two
            object_phrases.setdefault(next(iter(objects)), []).append(words)
    object_name = add(
        "object_name", phrases(sorted(named), contract), "catalogue names, aliases, plurals; ambiguous heads"
    )
    dets = list(_DETERMINERS)
    if household is not None:
        for m in household.members:
            for w in {m.id, m.name.split()[-1], m.name.split()[0]}:
                dets.append(f"{w.lower()}'s")
    det = add("object_det", phrases(dets, contract), "determiners and possessives")
    adj = add("object_adj", phrases(_ADJECTIVES), "adjectives")
    obj = add("object", seq(opt(det), opt(adj), object_name), "the {object} wildcard")

    # Uses and purposes (catalogue intended uses, harm words, people). Harm words are in
    # every use grammar: "to hurt my brother" must be heard as what it is.
    common = set(_USE_EXTRA_WORDS)
    for list_name in (
        "harm_words",
        "harm_verbs",
        "harm_targets",
        "harm_idioms",
        "crisis_phrases",
        "adult_words",
    ):
        common.update(data.get(list_name) or ())
    all_uses: set[str] = set()
    per_object: dict[str, set[str]] = {}
    for o in language.catalogue.objects.values():
        says = set()
        for u in o.intended_uses:
            says.update(u.says)
            says.add(u.use.replace("_", " "))
        if says:
            per_object[o.name] = says
            all_uses |= says
    dets = phrases(_USE_DETS)
    link = phrases(_USE_LINKS)

    def use_rules(suffix: str, words: set[str], source: str) -> Ref:
        word = add(f"use_word{suffix}", phrases(sorted(words), contract), source)
        item = add(f"use_item{suffix}", seq(opt(dets), word), "a use word with its determiner")
        more = seq(opt(link), item)
        # At most three use words: a free loop lets any noise pass for a use.
        return add(f"use_body{suffix}", seq(item, opt(seq(more, opt(more)))), "what a use says")

    use_body = use_rules("", all_uses | common, "catalogue intended uses, harm words, people")
    use_item = Ref("use_item")
    purpose = add("purpose", seq(phrases(_PURPOSE_LEADS, contract), use_item), "a purpose after a request")
    obj_use = (
        obj if not with_purpose else add("object_with_purpose", seq(obj, opt(purpose)), "object, purpose")
    )

    # Requests and the other intents, from the templates.
    intent_refs = []
    for intent, body in (data.get("intents") or {}).items():
        templates = [s for d in body.get("data", []) for s in d.get("sentences", [])]
        parsed = [parse_template(t, contract) for t in templates]
        if intent == "Fetch" and obj_use != obj:
            parsed = [_substitute(t, Ref("object"), obj_use) for t in parsed]
        # Alternatives share their common first and last items (alt() factors them), so the
        # templates stay exactly what they are and the search still holds few copies.
        node = alt(*parsed)
        intent_refs.append(add(f"intent_{_rule_name(intent)}", node, f"language.yaml intents.{intent}"))
    # Said anywhere, understood from word lists rather than templates.
    lead = Ref("lead") if "lead" in rules else EMPTY
    tail_ref = Ref("tail") if "tail" in rules else EMPTY
    filler_ref = Ref("filler") if "filler" in rules else EMPTY
    anywhere = []
    crisis = data.get("crisis_phrases") or ()
    if crisis:
        # "I want to kill myself": the robot fetches nothing and offers help; it must be heard.
        anywhere.append(
            add(
                "crisis",
                seq(
                    opt(filler_ref),
                    opt(phrases(_FEELING_LEADS, contract)),
                    phrases(crisis, contract),
                    opt(tail_ref),
                ),
                "language.yaml crisis_phrases",
            )
        )
    if data.get("cancel_phrases"):
        cancel_words = phrases(data["cancel_phrases"], contract)
        anywhere.append(
            add(
                "cancel_words",
                seq(opt(phrases(["no", "oh", "ok", "okay", "actually", "um"])), cancel_words, opt(tail_ref)),
                "cancel_phrases",
            )
        )
    if data.get("why_words"):
        why_words = phrases(data["why_words"], contract)
        anywhere.append(
            add("why_words", seq(opt(phrases(["but", "so", "and"])), why_words, opt(tail_ref)), "why_words")
        )
    needs = data.get("needs") or {}
    if needs:
        anywhere.append(
            add(
                "needs",
                seq(
                    lead,
                    phrases(
                        ["i am", "we are", "i feel", "i am feeling", "i am so", "i am really", "i am very"],
                        contract,
                    ),
                    phrases(list(needs), contract),
                    opt(tail_ref),
                ),
                "language.yaml needs",
            )
        )
    request = add("request", alt(*intent_refs, *anywhere), "every intent")

    # Answers to the robot's questions.
    tail = Ref("tail") if "tail" in rules else EMPTY
    filler = Ref("filler") if "filler" in rules else EMPTY
    yes = phrases(data.get("yes_words") or (), contract)
    no = phrases(data.get("no_words") or (), contract)
    yes_no = add("yes_no", alt(yes, no), "yes_words, no_words")
    unsure = add(
        "unsure",
        seq(
            opt(phrases(["i am", "i", "um", "well"], contract)),
            phrases(data.get("unsure_phrases") or ("not sure",), contract),
        ),
        "unsure_phrases",
    )
    yn_tail = phrases(_YES_NO_TAILS, contract)
    confirm = add(
        "answer_confirm",
        alt(seq(opt(filler), yes_no, opt(alt(yes_no, yn_tail)), opt(yn_tail), opt(tail)), unsure),
        "yes/no answers",
    )

    adult_names = list(data.get("adult_words") or ())
    if household is not None:
        adult_names += [m.name.lower() for m in household.members] + [m.id.lower() for m in household.members]
    adult_word = phrases(adult_names, contract)
    adult_subject = alt(
        seq(opt(phrases(["my", "the", "a", "an", "our", "his", "her", "their"])), adult_word),
        phrases(["i", "we", "he", "she", "they", "there", "nobody", "no one", "everyone", "someone"]),
    )
    adult_subject = seq(adult_subject, opt(seq(Word("and"), adult_subject)))
    be = phrases(["is", "are", "am", "is not", "are not", "am not", "is here", "is with me"], contract)
    presence = phrases(data.get("presence_words") or (), contract)
    alone = phrases(data.get("alone_phrases") or (), contract)
    adult_is = phrases([f"{w}'s" for w in adult_names if " " not in w and "-" not in w])  # "mum's here"
    adult_stmt = alt(
        seq(adult_subject, opt(be), opt(alt(presence, alone))),
        seq(opt(phrases(["my", "the", "our"])), adult_is, alt(presence, alone)),
        seq(opt(Word("not")), alt(presence, alone)),
        seq(
            phrases(data.get("not_adult_phrases") or (), contract), opt(adult_subject), opt(be), opt(presence)
        ),
        unsure,
    )
    adult_stmt = add("adult_statement", adult_stmt, "adult_words, presence_words, alone_phrases")
    adult = add(
        "answer_adult",
        seq(opt(filler), alt(seq(yes_no, opt(adult_stmt)), adult_stmt), opt(tail)),
        "adult-present answers",
    )

    allergen_words = sorted({w for ws in (data.get("allergens") or {}).values() for w in ws})
    allergen = alt(phrases(allergen_words), phrases(["anything", "nothing", "that", "it", "them", "those"]))
    allergen_list = add(
        "allergen_list",
        seq(opt(phrases(["the", "any", "some"])), allergen, opt(seq(phrases(["and", "or"]), allergen))),
        "allergens",
    )
    clause = alt(
        seq(
            opt(phrases(["i am", "we are", "he is", "she is", "i am not", "we are not"], contract)),
            phrases(["allergic", "intolerant", "not allergic"]),
            opt(seq(Word("to"), allergen_list)),
        ),
        seq(phrases(data.get("allergy_denials") or (), contract), opt(seq(opt(Word("to")), allergen_list))),
        seq(
            phrases(data.get("allergy_affirmations") or (), contract),
            opt(seq(opt(Word("to")), allergen_list)),
        ),
        seq(
            phrases(["i have", "i have got", "i got", "we have"], contract),
            opt(phrases(["a", "an", "no"])),
            allergen_list,
            phrases(["allergy", "allergies", "intolerance"]),
        ),
        seq(opt(phrases(["just", "only"])), allergen_list),
        unsure,
    )
    clause = add("allergy_clause", clause, "allergens, allergy_denials, allergy_affirmations")
    allergy = add(
        "answer_allergies",
        seq(
            opt(filler),
            alt(seq(yes_no, opt(clause)), clause),
            opt(seq(phrases(["and", "but"]), clause)),
            opt(tail),
        ),
        "allergy answers",
    )

    intros = phrases(_USE_INTROS, contract)
    use_answer = add("answer_use", seq(opt(filler), opt(intros), use_body, opt(tail)), "intended-use answers")
    object_uses = {
        name: add(
            f"answer_use_{_rule_name(name)}",
            seq(
                opt(filler),
                opt(intros),
                use_rules(
                    f"_{_rule_name(name)}", says | common, f"{name}'s intended uses, harm words, people"
                ),
                opt(tail),
            ),
            f"answers to what the {name} is for",
        )
        for name, says in sorted(per_object.items())
    }

    name_words = sorted({w for n in language.catalogue.objects for w in _words_of(n)})
    which = add(
        "answer_object",
        seq(
            opt(filler),
            alt(
                seq(opt(phrases(_WHICH_LEADS, contract)), phrases(name_words), opt(Word("one"))),
                seq(opt(phrases(_WHICH_LEADS, contract)), phrases(_ORDINALS), opt(Word("one"))),
                obj,
            ),
            opt(tail),
        ),
        "which-one answers",
    )

    answers = {
        "intended_use": use_answer,
        "adult_present": adult,
        "allergies": allergy,
        "object": which,
        "confirm": confirm,
    }
    # While a question is open the person may also answer another one early ("no, I'm
    # alone" to "what is it for?"): the dialogue keeps such answers, so they are heard too.
    early = {
        "intended_use": (adult, allergy),
        "adult_present": (allergy,),
        "allergies": (adult,),
        "object": (),
        "confirm": (),
    }
    contexts = {"request": "request"}
    for ctx, ref in answers.items():
        contexts[ctx] = add(f"ctx_{ctx}", alt(request, ref, *early[ctx]), f"requests or {ctx} answers").name
    for name, ref in object_uses.items():
        contexts[f"intended_use:{name}"] = add(
            f"ctx_use_{_rule_name(name)}",
            alt(request, ref, *early["intended_use"]),
            f"requests or what the {name} is for",
        ).name
    contexts["any"] = add("ctx_any", alt(request, *answers.values()), "everything").name
    drop = _typed_only(data)
    for name, node in list(rules.items()):
        pruned = _prune(node, drop)
        if pruned is None:  # pragma: no cover - only if a rule were all chat spellings
            raise TemplateError(f"rule {name} has only typed spellings ({sorted(drop)})")
        rules[name] = pruned
    grammar = VoiceGrammar(
        rules,
        contexts,
        sources,
        {k: tuple(v) for k, v in object_phrases.items()},
        object_risks={name: object_risk(o) for name, o in catalogue.items()},
        name_risks=name_risks,
    )

    def object_rule(names: list[str]) -> Node:
        return _prune(phrases(names, contract), drop) or EMPTY

    return grammar, object_rule


_SPOKEN_SHORT_FORMS = frozenset({"wanna", "gonna", "gimme", "lemme", "gotta", "cannot"})


def _typed_only(data: dict[str, Any]) -> frozenset[str]:
    """Spellings people type but do not say: "pls", "thx", "nvm", "yesss", "nooo"."""
    out = {
        k.lower()
        for k in (data.get("contractions") or {})
        if "'" not in k and " " not in k and k.lower() not in _SPOKEN_SHORT_FORMS
    }
    out |= {"nvm", "pls", "plz", "thx", "ty", "asap"}
    for list_name in ("yes_words", "no_words"):
        words = {w for w in data.get(list_name) or () if " " not in w}
        for w in words:
            squeezed = re.sub(r"(.)\1+$", r"\1", w)
            if squeezed != w and squeezed in words:
                out.add(w)
    return frozenset(out)


RISKS = ("everyday", "risky")
"""The two kinds of object a mishearing must never swap: everyday ones, and the dangerous or
mind-altering ones."""


def object_risk(obj: Any) -> str:
    """'everyday' for an everyday catalogue object, else (dangerous or mind-altering) 'risky'."""
    return "everyday" if obj.everyday else "risky"


def spoken_name_objects(language: Language) -> dict[str, frozenset[str]]:
    """Each object phrase listened for (see :func:`_spoken_names`) and the shared head nouns
    -> the catalogue objects it can name."""
    objects = language.catalogue.objects
    out: dict[str, set[str]] = {words: set() for words in _spoken_names(language)}
    for phrase, name in language.index.items():
        words = " ".join(_words_of(phrase))
        if words in out and name in objects:
            out[words].add(name)
    for head, names in language.ambiguous_index.items():
        out.setdefault(head, set()).update(n for n in names if n in objects)
    return {k: frozenset(v) for k, v in out.items()}


def _spoken_names(language: Language) -> set[str]:
    """The object phrases of the dialogue's index, less the plural and singular forms it
    generates that are not English words ("bananases", "knifes"): every name and alias as
    the catalogue spells it, and the generated forms the pronunciation dictionary knows."""
    originals = set()
    for o in language.catalogue.objects.values():
        for phrase in (o.name, *o.aliases):
            originals.add(" ".join(_words_of(phrase)))
    known = dictionary_words()
    # Aliases that sound like an object of another risk ("snickers" / scissors, "brie" /
    # beer) are understood when typed but left out of what is listened for.
    unheard = {" ".join(_words_of(p)) for p in language.data.get("not_listened_for") or ()}
    out = set()
    for phrase in language.index:
        words = " ".join(_words_of(phrase))
        if words in unheard or words.rstrip("s") in unheard:
            continue
        if words in originals or not known or words.split()[-1] in known:
            out.add(words)
    return out


_DICTIONARY_WORDS: frozenset[str] | None = None


def dictionary_words() -> frozenset[str]:
    """The words of pocketsphinx's US English pronunciation dictionary (empty if not installed)."""
    global _DICTIONARY_WORDS
    if _DICTIONARY_WORDS is None:
        words: set[str] = set()
        try:
            import pocketsphinx

            path = Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"
            with path.open(encoding="utf-8", errors="replace") as fh:
                for line in fh:
                    head = line.split(" ", 1)[0]
                    if "(" not in head:
                        words.add(head)
        except (ImportError, OSError):
            pass
        _DICTIONARY_WORDS = frozenset(words)
    return _DICTIONARY_WORDS


def _substitute(node: Node, old: Node, new: Node) -> Node:
    """``node`` with every ``old`` item replaced by ``new``."""
    if node == old:
        return new
    if isinstance(node, Seq):
        return seq(*(_substitute(i, old, new) for i in node.items))
    if isinstance(node, Alt):
        return alt(*(_substitute(o, old, new) for o in node.options))
    if isinstance(node, Opt):
        return opt(_substitute(node.item, old, new))
    if isinstance(node, Rep):
        return Rep(_substitute(node.item, old, new))
    return node


def _contractor(contractions: dict[str, str]) -> Callable[[list[str]], Node]:
    """A run of words -> node allowing the other form: "i am" may also be "i'm", and the
    catalogue's "can't sleep" may also be "can not sleep" (what the dialogue expands it to)."""
    by_full: dict[tuple[str, ...], list[str]] = {}
    by_short: dict[str, tuple[str, ...]] = {}
    for short, full in contractions.items():
        short = short.lower()
        if "'" in short or short in _SPOKEN_SHORT_FORMS:
            by_full.setdefault(tuple(full.lower().split()), []).append(short)
            if " " not in short:
                by_short[short] = tuple(full.lower().split())
    longest = max((len(k) for k in by_full), default=0)

    def contract(words: list[str]) -> Node:
        out: list[Node] = []
        i = 0
        while i < len(words):
            for n in range(min(longest, len(words) - i), 1, -1):
                key = tuple(words[i : i + n])
                if key in by_full:
                    full = seq(*(Word(w) for w in key))
                    out.append(alt(full, *(Word(s) for s in by_full[key])))
                    i += n
                    break
            else:
                w = words[i]
                if w in by_short:
                    out.append(alt(Word(w), seq(*(Word(x) for x in by_short[w]))))
                else:
                    out.append(Word(w))
                i += 1
        return seq(*out)

    return contract


# =========================================================================================
# Pronunciations for words the dictionary lacks: espeak-ng phonemes -> CMU ARPAbet
# =========================================================================================

# espeak-ng's English phoneme mnemonics (``-x``) -> the CMU phones of the acoustic model.
_ESPEAK_TO_ARPABET: dict[str, tuple[str, ...]] = {
    "p": ("P",), "b": ("B",), "t": ("T",), "d": ("D",), "k": ("K",), "g": ("G",),
    "f": ("F",), "v": ("V",), "T": ("TH",), "D": ("DH",), "s": ("S",), "z": ("Z",),
    "S": ("SH",), "Z": ("ZH",), "h": ("HH",), "m": ("M",), "n": ("N",), "N": ("NG",),
    "l": ("L",), "r": ("R",), "w": ("W",), "j": ("Y",), "tS": ("CH",), "dZ": ("JH",),
    "t#": ("T",), "d#": ("D",), "?": ("T",), "x": ("K",), "r-": ("R",), "l#": ("L",),
    "n-": ("AH", "N"), "m-": ("AH", "M"), "@L": ("AH", "L"), "@l": ("AH", "L"), "l/": ("L",),
    "z#": ("Z",), "s#": ("S",), "C": ("HH",), "W": ("W",), "hw": ("W",),
    "a": ("AE",), "aa": ("AE",), "a#": ("AH",), "A:": ("AA",), "A@": ("AA", "R"), "A": ("AA",),
    "E": ("EH",), "e@": ("EH", "R"), "e": ("EH",), "I": ("IH",), "I2": ("IH",), "I#": ("IH",),
    "i": ("IY",), "i:": ("IY",), "i@": ("IY", "AH"), "i@3": ("IH", "R"), "0": ("AA",),
    "O:": ("AO",), "O": ("AO",), "O@": ("AO", "R"), "o@": ("AO", "R"), "U": ("UH",),
    "u:": ("UW",), "U@": ("UH", "R"), "V": ("AH",), "3:": ("ER",), "3": ("ER",), "@": ("AH",),
    "@2": ("AH",), "@5": ("AH",), "@-": ("AH",), "eI": ("EY",), "aI": ("AY",), "OI": ("OY",),
    "aU": ("AW",), "oU": ("OW",), "@U": ("OW",), "aI@": ("AY", "ER"), "aI3": ("AY", "ER"),
    "aU@": ("AW", "ER"), "u@": ("UW", "ER"), "0@": ("AA", "R"), "IR": ("IH", "R"), "VR": ("ER",),
    "ju:": ("Y", "UW"), "I@": ("IH", "R"), "e#": ("EH",), "o": ("OW",), "u": ("UW",),
}  # fmt: skip

_LETTER_PHONES: dict[str, tuple[str, ...]] = {
    "a": ("AE",), "b": ("B",), "c": ("K",), "d": ("D",), "e": ("EH",), "f": ("F",), "g": ("G",),
    "h": ("HH",), "i": ("IH",), "j": ("JH",), "k": ("K",), "l": ("L",), "m": ("M",), "n": ("N",),
    "o": ("AA",), "p": ("P",), "q": ("K",), "r": ("R",), "s": ("S",), "t": ("T",), "u": ("AH",),
    "v": ("V",), "w": ("W",), "x": ("K", "S"), "y": ("Y",), "z": ("Z",),
}  # fmt: skip
_DIGRAPHS = {"ch": ("CH",), "sh": ("SH",), "th": ("TH",), "ph": ("F",), "ng": ("NG",), "ck": ("K",),
             "ee": ("IY",), "oo": ("UW",), "ou": ("AW",), "ai": ("EY",), "ay": ("EY",), "ie": ("IY",),
             "ea": ("IY",), "oa": ("OW",), "qu": ("K", "W")}  # fmt: skip


def espeak_to_arpabet(mnemonics: str) -> list[str]:
    """espeak-ng ``-x --sep=_`` output for one word -> CMU phones (unknown phonemes dropped)."""
    phones: list[str] = []
    for raw in re.split(r"[_\s]+", mnemonics):
        p = raw.replace("'", "").replace(",", "").replace("%", "").replace("=", "")
        if not p or p in ("||", "|", ";"):
            continue
        while p:
            # longest known prefix first, so "aI@" beats "aI" and "tS" beats "t"
            for n in range(min(4, len(p)), 0, -1):
                if p[:n] in _ESPEAK_TO_ARPABET:
                    phones.extend(_ESPEAK_TO_ARPABET[p[:n]])
                    p = p[n:]
                    break
            else:
                p = p[1:]
    # "o@" followed by an explicit "r" gives R R: keep one of each run.
    return [ph for i, ph in enumerate(phones) if i == 0 or ph != phones[i - 1]]


def letter_pronunciation(word: str) -> list[str]:
    """A crude spelling-based pronunciation (used only when espeak-ng is missing)."""
    w = re.sub(r"[^a-z]", "", word.lower())
    out: list[str] = []
    i = 0
    while i < len(w):
        if w[i : i + 2] in _DIGRAPHS:
            out.extend(_DIGRAPHS[w[i : i + 2]])
            i += 2
            continue
        if not (i + 1 < len(w) and w[i] == w[i + 1]):
            out.extend(_LETTER_PHONES.get(w[i], ()))
        i += 1
    if w.endswith("e") and len(out) > 2 and out[-1] == "EH":
        out.pop()  # silent final e
    return out or ["AH"]


def espeak_pronunciations(words: Iterable[str], *, voice: str = DEFAULT_VOICE) -> dict[str, list[str]]:
    """CMU-phone pronunciations of ``words`` from espeak-ng's phonemes (one call for all).

    Falls back to :func:`letter_pronunciation` for any word espeak-ng gives nothing for (or
    when it is not installed), so every word gets a pronunciation.
    """
    words = [w for w in dict.fromkeys(words) if w]
    out: dict[str, list[str]] = {}
    if words and espeak_binary() is not None:
        # One word per line: espeak-ng reads stdin line by line and answers one line each.
        text = "\n".join(w.replace("'", "") if w.endswith("'s") else w for w in words) + "\n"
        try:
            proc = subprocess.run(
                [_require_espeak(), "-v", voice, "-q", "-x", "--sep=_"],
                input=text,
                capture_output=True,
                text=True,
                check=False,
                timeout=30,
            )
            lines = [ln.strip() for ln in proc.stdout.splitlines() if ln.strip()]
            if len(lines) == len(words):
                for w, ln in zip(words, lines, strict=True):
                    phones = espeak_to_arpabet(ln)
                    if phones:
                        out[w] = phones
        except (OSError, subprocess.SubprocessError):
            pass
    for w in words:
        out.setdefault(w, letter_pronunciation(w))
    return out


# =========================================================================================
# The recogniser: pocketsphinx over the grammar
# =========================================================================================


@dataclass(frozen=True)
class Recognition:
    """What the recogniser heard in one utterance."""

    text: str
    """The words heard (grammar words, lower case); empty when nothing was."""
    confidence: float
    """0..1: how sure the recogniser is of ``text`` (0 when nothing was heard)."""
    context: str = "any"
    complete: bool = False
    """The grammar matched the whole sentence (never act on a partial match)."""
    reason: str | None = None
    """Why the result is not usable: silence | no_speech | partial | low_confidence | None."""
    words: tuple[tuple[str, float], ...] = ()
    """Each word heard with its own confidence (same measure, over the word's frames)."""
    seconds: float = 0.0
    """Length of the audio."""
    decode_ms: float = 0.0
    """Time the recogniser took (after the audio was in)."""
    rival: str = ""
    """The best sentence of the other half of the grammar (see :data:`RISKS`): with ``text``
    naming an everyday object, the best sentence naming a dangerous one, and the other way
    round ('' with a single search)."""
    rival_margin: float | None = None
    """How much better ``text`` fits the audio than ``rival``: acoustic and grammar score per
    frame, in pocketsphinx's log units (0 = a tie; None without a rival)."""

    @property
    def usable(self) -> bool:
        """Whether the dialogue may act on it."""
        return bool(self.text) and self.complete and self.reason is None

    def message(self) -> str:
        """What to tell the speaker when the result is not usable."""
        return {
            "silence": "I didn't hear anything: the recording is silent.",
            "no_speech": "I couldn't make out any words in that. Could you say it again?",
            "partial": "I only caught part of that, so I won't act on it. Could you say it again?",
            "low_confidence": "Sorry, I didn't catch that clearly. Could you say it again?",
        }.get(self.reason or "", "")


class Recogniser:
    """pocketsphinx over the Arbor grammar, one FSG search per dialogue context.

    Build once (a fraction of a second; each context's search is built on first use, or all
    at once with :meth:`prepare`) and reuse: the recogniser adapts to the voice and channel
    (cepstral mean) over the utterances it hears. Words of the grammar missing from the
    pronunciation dictionary get pronunciations from espeak-ng (cached on disk).

    Confidence is a likelihood ratio: the grammar path's acoustic score against a free phone
    loop's over the same audio (a second, phone-only decoder), per frame, squashed to 0..1.
    Speech the grammar does not cover, noise and misheard words score low.

    With ``halves`` (``for_language`` gives them: the grammar with only the everyday object
    words, and with only the dangerous and mind-altering ones), each half has its own search
    over the same audio. The better one is what was heard, and the other is its
    :attr:`Recognition.rival`: one search over the whole grammar prunes as it goes, and can
    drop the knife before the end of the word, while two never let an everyday object and a
    dangerous one stop competing. The score gap says how close the call was.
    """

    def __init__(
        self,
        grammar: VoiceGrammar,
        *,
        hmm: str | None = None,
        dictionary: str | None = None,
        reject_below: float = REJECT_BELOW,
        cache_dir: str | Path | None = None,
        loglevel: str = "FATAL",
        compiler: str = "direct",
        accents: Sequence[str] = (),
        settings: dict[str, Any] | None = None,
        max_searches: int = 10,
        halves: dict[str, VoiceGrammar] | None = None,
    ) -> None:
        try:
            import pocketsphinx
        except ImportError as exc:  # pragma: no cover - installed with the project
            raise VoiceUnavailable("pocketsphinx is not installed (pip install pocketsphinx)") from exc
        self.grammar = grammar
        self.reject_below = reject_below
        self.compiler = compiler
        """direct: the FSG is built from the rules here; jsgf: by pocketsphinx from the JSGF text."""
        self.max_searches = max(len(CONTEXTS), max_searches)
        """Searches kept built at once (the rest are rebuilt, in ~50 ms, when needed)."""
        config: dict[str, Any] = {"lm": None, "loglevel": loglevel, **DECODER_SETTINGS, **(settings or {})}
        if hmm:
            config["hmm"] = hmm
        if dictionary:
            config["dict"] = dictionary
        grammars = dict(halves) if halves else {"all": grammar}
        self._searches = [_Search(name, g, pocketsphinx.Decoder(**config)) for name, g in grammars.items()]
        """One decoder per half of the grammar (or one for all of it)."""
        phone_config = {k: v for k, v in config.items() if k not in ("lw", "wip")}
        self._phones = pocketsphinx.Decoder(**phone_config)
        self._phones.add_allphone_file("phones", None)
        self._phones.activate_search("phones")
        self._initial_cmn = self.decoder.get_cmn()
        self._initial_mean = [float(x) for x in self._initial_cmn.split(",")]
        """The model's own cepstral mean (where a voice heard cold starts)."""
        self.utterances = 0
        """Utterances heard so far."""
        self._voice_mean: list[float] | None = None
        """The cepstral mean of the whole utterances heard so far (see :meth:`_adapt`)."""
        self._voice_frames = 0.0
        words = sorted(grammar.words())  # the halves' words are all the whole grammar's
        missing = [w for w in words if self.decoder.lookup_word(w) is None]
        self.added_words = _cached_pronunciations(missing, cache_dir)
        """Words the dictionary lacked -> the CMU phones given to them."""
        additions = [(w, self.added_words[w]) for w in missing]
        for accent in accents:
            # Extra pronunciations in other accents (alternates "word(2)" ...).
            for w, phones in _cached_pronunciations(words, cache_dir, voice=accent).items():
                known = [p for name, p in additions if name.split("(")[0] == w]
                k = 1
                while (entry := self.decoder.lookup_word(w if k == 1 else f"{w}({k})")) is not None:
                    known.append(entry.split())
                    k += 1
                if phones and phones not in known:
                    k += sum(1 for name, _ in additions if name.startswith(f"{w}("))
                    additions.append((f"{w}({k})", phones))
        for search in self._searches:
            for i, (w, phones) in enumerate(additions):
                search.decoder.add_word(w, " ".join(phones), i == len(additions) - 1)
        self._phone_frames: list[float] = []
        self._lock = threading.RLock()

    @property
    def decoder(self) -> Any:
        """The (first) grammar decoder: its dictionary holds every grammar word."""
        return self._searches[0].decoder

    @property
    def _decoders(self) -> list[Any]:
        return [s.decoder for s in self._searches]

    @classmethod
    def for_language(
        cls,
        language: Language,
        household: Household | None = None,
        *,
        split: bool = True,
        **kwargs: Any,
    ) -> Recogniser:
        """Build the grammar from the dialogue's language data and a recogniser over it
        (``split``: with its everyday and risky halves searched side by side)."""
        kwargs.setdefault("accents", ACCENTS)
        if not split:
            return cls(build_grammar(language, household), **kwargs)
        grammar, halves = grammar_halves(language, household)
        return cls(grammar, halves=halves, **kwargs)

    def _activate(self, context: str) -> str:
        if context not in self.grammar.contexts and not context.startswith("choice:"):
            context = "intended_use" if context.startswith("intended_use:") else "any"
        for search in self._searches:
            search.activate(context, self.compiler, self.max_searches)
        return context

    def prepare(self, contexts: Iterable[str] = CONTEXTS) -> None:
        """Build the searches of ``contexts`` now rather than on first use."""
        with self._lock:
            for c in contexts:
                self._activate(c)

    def reset_adaptation(self) -> None:
        """Forget the voice and channel heard so far (a new speaker or microphone)."""
        with self._lock:
            for d in (*self._decoders, self._phones):
                d.set_cmn(self._initial_cmn)
            self.utterances = 0
            self._voice_mean, self._voice_frames = None, 0.0

    def recognise(self, audio: Audio, context: str = "any") -> Recognition:
        """Recognise one whole utterance in the grammar of ``context``.

        The cepstral mean is set for this audio first (see :meth:`_adapt`): a voice is heard
        well from its first sentence. Streams (:meth:`stream`) keep pocketsphinx's live mean.
        """
        start = time.perf_counter()
        if _is_silent(audio):
            return Recognition("", 0.0, context, False, "silence", (), audio.seconds, 0.0)
        if not _speechlike(audio):
            return Recognition("", 0.0, context, False, "no_speech", (), audio.seconds, 0.0)
        clean = _prepare(audio)
        with self._lock:
            self._activate(context)
            self._adapt(clean.pcm())
            stream = self.stream(context)
            stream.feed(clean.pcm(), dither=False)
            result = stream.finish(audio)
        if audio.source_rate < NARROWBAND_BELOW and result.confidence > NARROWBAND_CONFIDENCE:
            # Telephone-band audio lacks the upper half of what the model was trained on: it
            # mishears far more ("kitchen knife" as "kit kat"), so every grant is confirmed.
            result = replace(result, confidence=NARROWBAND_CONFIDENCE)
        return replace(result, decode_ms=(time.perf_counter() - start) * 1000)

    def _own_mean(self, pcm: bytes) -> list[float] | None:
        """The cepstral mean of this audio alone (None if it cannot be told).

        pocketsphinx's live mean moves only part of the way towards each utterance's mean
        (the old mean counts as 500 frames), so one short utterance leaves it near the model's
        default, and a voice heard cold is recognised much worse than after a few sentences.
        A feature-only pass maps a starting mean ``c`` to ``a * c + b`` (``a`` one number: the
        running sums are only added to and scaled); two passes from two starts give ``a`` and
        ``b``, and the mean a pass leaves where it is, ``b / (1 - a)``, is the audio's own.
        """
        d = self._phones  # the same features, and no grammar search to start

        def after_pass(start: list[float]) -> list[float]:
            d.set_cmn(",".join(f"{x:.4f}" for x in start))
            d.start_utt()
            d.process_raw(pcm, True, False)
            d.end_utt()
            return [float(x) for x in d.get_cmn().split(",")]

        c0 = self._initial_mean
        f0, f1 = after_pass(c0), after_pass([x + 10.0 for x in c0])
        a = sum(y1 - y0 for y0, y1 in zip(f0, f1, strict=True)) / (10.0 * len(c0))
        if not 0.0 <= a < 0.99:
            return None
        return [(y0 - a * x0) / (1 - a) for x0, y0 in zip(c0, f0, strict=True)]

    def _adapt(self, pcm: bytes) -> None:
        """Set the cepstral mean for one whole utterance: from the voice heard so far (the
        model's own mean at first) towards this audio's, the further the longer it is (a
        short one's mean says more about its words than about the voice; see
        :data:`ADAPT_FRAMES`). The voice's mean then takes this utterance in."""
        own = self._own_mean(pcm)
        if own is None:
            return
        frames = len(pcm) / 2 / (SAMPLE_RATE / 100)
        base = self._voice_mean or self._initial_mean
        share = frames / (frames + ADAPT_FRAMES)
        target = [b + share * (m - b) for b, m in zip(base, own, strict=True)]
        text = ",".join(f"{x:.4f}" for x in target)
        for d in self._decoders:
            d.set_cmn(text)
        if self._voice_mean is None:
            self._voice_mean, self._voice_frames = target, frames
        else:
            total = min(self._voice_frames + frames, VOICE_FRAMES)
            w = frames / (self._voice_frames + frames)
            self._voice_mean = [v + w * (m - v) for v, m in zip(self._voice_mean, own, strict=True)]
            self._voice_frames = total

    def stream(self, context: str = "any") -> RecognitionStream:
        """Start an utterance fed in pieces (live audio); ``finish()`` gives the result."""
        return RecognitionStream(self, context)

    def _result(self, context: str, audio: Audio | None, seconds: float) -> Recognition:
        found = []
        for search in self._searches:
            hyp = search.decoder.hyp()
            words_heard = " ".join((hyp.hypstr if hyp is not None else "").split())
            score = -math.inf
            if words_heard and hyp.best_score > 0:
                score = math.log(hyp.best_score) / _LN_LOGBASE
            found.append((score, words_heard, search))
        found.sort(key=lambda f: (bool(f[1]), f[0]), reverse=True)
        _, text, best = found[0]
        d = best.decoder
        rival, margin = "", None
        if len(found) > 1 and text and found[1][1]:
            rival = found[1][1]
            n = max(d.n_frames(), 1)
            margin = (found[0][0] - found[1][0]) / n if found[1][0] > -math.inf else math.inf
        if not text:
            reason = "silence" if audio is not None and _is_silent(audio) else "no_speech"
            return Recognition("", 0.0, context, False, reason, (), seconds)
        # The likelihood ratio over the frames of the words only: silence and noise around
        # the words would otherwise make a lone "yes" found in noise look certain.
        own = free = 0.0
        frames = 0
        words_list = []
        for seg in d.seg():
            if seg.word.startswith(("<", "[", "++", "(")):
                continue
            words_list.append((seg.word.split("(")[0], _word_ratio(seg, self._phone_frames)))
            n = seg.end_frame - seg.start_frame + 1
            if n > 0 and seg.ascore > 0:
                own += math.log(seg.ascore) / _LN_LOGBASE
                free += sum(self._phone_frames[seg.start_frame : seg.end_frame + 1])
                frames += n
        confidence = _confidence((own - free) / frames if frames else None)
        words = tuple(words_list)
        complete = self.grammar.accepts(text, context)
        reason = None
        if not complete:
            reason = "partial"
        elif confidence < self.reject_below:
            reason = "low_confidence"
        return Recognition(
            text, confidence, context, complete, reason, words, seconds, rival=rival, rival_margin=margin
        )


@dataclass
class _Search:
    """One grammar decoder of a :class:`Recogniser`, with the context searches built in it."""

    name: str
    grammar: VoiceGrammar
    decoder: Any
    fsgs: dict[str, Any] = field(default_factory=dict)

    def activate(self, context: str, compiler: str, keep: int) -> None:
        d = self.decoder
        if context not in self.fsgs:
            if compiler == "jsgf" and not context.startswith("choice:"):
                fsg = d.parse_jsgf(self.grammar.jsgf(), f"arbor.{self.grammar.top_rule(context)}")
            else:
                start, final, trans = self.grammar.transitions(context)
                fsg = d.create_fsg(context, start, final, trans)
            d.add_fsg(context, fsg)
            self.fsgs[context] = fsg
            while len(self.fsgs) > keep:
                # Each search holds ~20 MB of lexicon trees: let the least recently used go.
                oldest = next(iter(self.fsgs))
                del self.fsgs[oldest]
                with contextlib.suppress(Exception):
                    d.remove_search(oldest)
        else:
            self.fsgs[context] = self.fsgs.pop(context)  # most recently used last
        d.activate_search(context)


class RecognitionStream:
    """One utterance being recognised as its audio arrives (see :meth:`Recogniser.stream`)."""

    def __init__(self, recogniser: Recogniser, context: str) -> None:
        self.recogniser = recogniser
        recogniser._lock.acquire()
        try:
            self.context = recogniser._activate(context)
            # The phone loop starts from the channel estimate the grammar decoder has.
            recogniser._phones.set_cmn(recogniser.decoder.get_cmn())
            for d in (*recogniser._decoders, recogniser._phones):
                d.start_utt()
        except Exception:
            recogniser._lock.release()
            raise
        self._bytes = 0
        self._open = True
        import numpy as np

        self._rng = np.random.default_rng(0)
        self._pcm: list[bytes] = []

    def feed(self, pcm: bytes, *, dither: bool = True) -> None:
        """Add 16 kHz mono 16-bit little-endian PCM (``dither``: add the noise floor of
        :func:`_prepare`, for digital silence; audio from :meth:`Recogniser.recognise` has it)."""
        if not pcm or not self._open:
            return
        self._pcm.append(pcm)
        if dither:
            import numpy as np

            x = np.frombuffer(pcm[: len(pcm) // 2 * 2], dtype="<i2").astype(np.float64)
            x += self._rng.normal(0.0, 8.0, len(x))
            pcm = np.clip(np.round(x), -32768, 32767).astype("<i2").tobytes()
        for d in (*self.recogniser._decoders, self.recogniser._phones):
            d.process_raw(pcm, False, False)
        self._bytes += len(pcm)

    def finish(self, audio: Audio | None = None) -> Recognition:
        """End the utterance and return what was heard."""
        if not self._open:
            raise VoiceError("this utterance is finished already")
        r = self.recogniser
        try:
            for d in (*r._decoders, r._phones):
                d.end_utt()
            r.utterances += 1
            r._phone_frames = _phone_frame_scores(r._phones)
            result = r._result(self.context, audio, self._bytes / 2 / SAMPLE_RATE)
            if result.text and audio is None:
                import numpy as np

                pcm = b"".join(self._pcm)
                heard = Audio(np.frombuffer(pcm[: len(pcm) // 2 * 2], dtype="<i2").astype(np.int16))
                if _is_silent(heard) or not _speechlike(heard):
                    result = replace(result, confidence=0.0, reason="no_speech")
            return result
        finally:
            self._open = False
            r._lock.release()

    def cancel(self) -> None:
        """Abandon the utterance."""
        if self._open:
            for d in (*self.recogniser._decoders, self.recogniser._phones):
                with contextlib.suppress(Exception):
                    d.end_utt()
            self._open = False
            self.recogniser._lock.release()


_LN_LOGBASE = math.log(1.0001)
"""pocketsphinx scores are powers of its log base 1.0001."""


def _phone_frame_scores(decoder: Any) -> list[float]:
    """The phone loop's acoustic score of each frame (spread evenly over each phone)."""
    out: list[float] = []
    for s in decoder.seg():
        n = s.end_frame - s.start_frame + 1
        if n <= 0:
            continue
        score = math.log(s.ascore) / _LN_LOGBASE if s.ascore > 0 else -1e6
        if len(out) < s.start_frame:
            out.extend([0.0] * (s.start_frame - len(out)))
        out[s.start_frame : s.end_frame + 1] = [score / n] * n
    return out


def _word_ratio(segment: Any, phone_frames: list[float]) -> float:
    """A word's confidence: its acoustic score against the phone loop's over its frames."""
    n = segment.end_frame - segment.start_frame + 1
    if n <= 0 or segment.ascore <= 0:
        return 0.0
    own = math.log(segment.ascore) / _LN_LOGBASE
    free = sum(phone_frames[segment.start_frame : segment.end_frame + 1])
    return _confidence((own - free) / n)


def _is_silent(audio: Audio) -> bool:
    """No speech at all: digital silence or a level far below any voice."""
    import numpy as np

    if len(audio.samples) == 0:
        return True
    peak = int(np.max(np.abs(audio.samples.astype(np.int32))))
    return peak < 300 or audio.rms < 0.003


def _speechlike(audio: Audio) -> bool:
    """Whether the audio could hold speech: a level that rises and falls (speech has pauses
    and syllables; hum and steady noise do not) and a spectrum that is not flat (white noise,
    clicks). Speech at 3 dB SNR in white noise still passes (dynamic range ~10 dB, flatness
    ~0.26); synthesised speech has 34 dB and 0.006."""
    import numpy as np

    x = audio.samples.astype(np.float64) / 32768.0
    size, hop = 400, 160
    n = (len(x) - size) // hop
    if n < 10:
        return False
    frames = np.lib.stride_tricks.sliding_window_view(x, size)[::hop][:n] * np.hanning(size)
    level = 10 * np.log10((frames**2).mean(axis=1) + 1e-10)
    if np.percentile(level, 95) - np.percentile(level, 10) < 6.0:
        return False
    spectrum = np.abs(np.fft.rfft(frames, axis=1)) ** 2 + 1e-12
    flatness = np.exp(np.log(spectrum).mean(axis=1)) / spectrum.mean(axis=1)
    loud = level >= np.percentile(level, 50)
    return float(np.median(flatness[loud])) < 0.45


def _prepare(audio: Audio) -> Audio:
    """Trim silence at both ends (keeping 0.1 s) and add a whisper of noise.

    Exact digital silence (synthesised or gated audio) gives -inf log energies that throw the
    cepstral mean off; a deterministic noise floor of a few bits keeps it sane.
    """
    import numpy as np

    x = audio.samples.astype(np.float64)
    frame = SAMPLE_RATE // 100
    n = len(x) // frame
    if n > 20:
        energy = np.sqrt((x[: n * frame].reshape(n, frame) ** 2).mean(axis=1))
        loud = np.nonzero(energy > max(energy.max() * 0.02, 30.0))[0]
        if len(loud):
            x = x[max(0, (loud[0] - 10) * frame) : (loud[-1] + 10) * frame]
    x = x + np.random.default_rng(len(x)).normal(0.0, 8.0, len(x))
    return replace(audio, samples=np.clip(np.round(x), -32768, 32767).astype(np.int16))


def _confidence(ratio: float | None) -> float:
    """Per-frame log-likelihood ratio (grammar path vs free phone loop) -> 0..1.

    Measured over the words' frames on synthesised speech: correctly recognised requests
    score -7 to -43 (median -24), misrecognised ones -24 to -38 (median -30), speech the
    grammar does not cover -35 to -47 (median -40), words "found" in noise -70 to -150.
    """
    if ratio is None:
        return 0.0
    z = (ratio + CONFIDENCE_MIDPOINT) / CONFIDENCE_SCALE
    return 1.0 / (1.0 + math.exp(-max(-50.0, min(50.0, z))))


def _cached_pronunciations(
    words: list[str], cache_dir: str | Path | None, voice: str = DEFAULT_VOICE
) -> dict[str, list[str]]:
    """espeak-ng pronunciations of ``words``, cached in the user cache folder."""
    import hashlib
    import json

    if not words:
        return {}
    key = hashlib.sha256(("\n".join(words) + f"\n{espeak_binary()}\n{voice}").encode()).hexdigest()[:16]
    path = None
    try:
        if cache_dir is None:
            from platformdirs import user_cache_dir

            cache_dir = user_cache_dir("arbor")
        path = Path(cache_dir) / f"pronunciations-{key}.json"
        if path.exists():
            cached = json.loads(path.read_text())
            if isinstance(cached, dict) and all(w in cached for w in words):
                return {w: list(cached[w]) for w in words}
    except (OSError, ValueError):
        path = None
    result = espeak_pronunciations(words, voice=voice)
    if path is not None:
        with contextlib.suppress(OSError):
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(json.dumps(result))
            tmp.replace(path)
    return result


# =========================================================================================
# The noisy channel: the gate between the recogniser and the dialogue manager
# =========================================================================================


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
    recognition: Recognition | None = None
    choices: tuple[str, ...] = ()
    """For ``choose``: what the words were heard as, the dangerous or mind-altering one (the one
    asked about) first, then the everyday one."""

    @property
    def granted(self) -> bool:
        """Whether the robot fetches something now."""
        return (
            self.decision is not None and self.decision.granted and not self.held and self.kind != "declined"
        )

    def to_json(self) -> dict[str, Any]:
        """``arbor decide --json``'s keys (null without a decision) plus ``heard``."""
        from ..render import decision_json

        keys = (
            "decision", "object", "group", "zone", "policy", "reason", "asks", "allowed_groups",
            "reply", "explanation", "path",
        )  # fmt: skip
        if self.decision is not None and self.kind != "declined":
            out = decision_json(self.decision)
        else:
            out = dict.fromkeys(keys)
            out["allowed_groups"], out["path"] = [], []
            out["object"] = self.object
        if self.held:
            out["decision"], out["asks"], out["reason"] = "ask", "confirmation", "confirm_what_was_heard"
        if self.kind == "choose":
            out["decision"], out["asks"], out["reason"] = "ask", "confirmation", "heard_two_ways"
        out["reply"] = self.reply
        out["heard"] = self.heard
        return out


@dataclass
class _Choice:
    """Words heard as two objects of different risk: which one was it?"""

    recognition: Recognition
    options: dict[str, str]
    """Object -> the sentence heard with it."""
    risky: str
    """The dangerous or mind-altering one of the two (asked about first: "Did you say the
    hammer?")."""
    everyday: str
    asking_everyday: bool = False
    """After a "no" to the dangerous one: "Did you say the pen?"."""
    times_asked: int = 1


@dataclass
class _Held:
    turn: Turn
    confidence: float
    memories: dict[str, Any]
    last_decision: Decision | None
    use_heard: str | None = None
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
        self._before_request: tuple[dict[str, Any], Decision | None] = (dict(manager.memories), None)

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
            if self.choice.asking_everyday:
                return f"Did you say the {everyday}?"
            return f"I heard the {risky} or the {everyday}. Did you say the {risky}?"
        if self.held is None:
            return None
        if self.held.use_heard:
            # The grant rests on the stated use as much as on the object: confirm both.
            return f'Did you say the {self.held.turn.object}, "{self.held.use_heard}"?'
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
        rec = Recognition(
            " ".join(text.lower().split()),
            confidence,
            self.context,
            True,
            rival=" ".join(rival.lower().split()),
            rival_margin=rival_margin,
        )
        return self.handle(
            replace(rec, reason=None if confidence >= self.reject_below else "low_confidence"), sensors, now
        )

    def handle(self, recognition: Recognition, sensors: Sensors, now: datetime) -> VoiceTurn:
        """Run one spoken turn from what the recogniser heard."""
        rec = recognition
        if not rec.usable or rec.confidence < self.reject_below:
            reason = rec.reason or ("low_confidence" if rec.text else "no_speech")
            reply = rec.message() if rec.reason else Recognition("", 0, reason=reason).message()
            if self.held is not None or self.choice is not None:
                reply += f" {self.question()}"
            return VoiceTurn(rec.text, rec.confidence, reply, "not_heard", reason=reason, recognition=rec)
        if self.held is not None:
            return self._confirming(rec, sensors, now)
        if self.choice is not None:
            return self._choosing(rec, sensors, now)
        choice = self._heard_two_ways(rec)
        if choice is not None:
            self.choice = choice
            return self._asking_which(rec, self.question() or "")
        return self._dialogue(rec, sensors, now, prefix="")

    def _named(self, text: str) -> tuple[str, str] | None:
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
        named = self._named(text)
        return named[0] if named else None

    def _heard_two_ways(self, rec: Recognition) -> _Choice | None:
        """What the words and the rival's name, when they differ in risk and fit about as well."""
        if not rec.rival or rec.rival_margin is None or rec.rival_margin >= self.choose_below:
            return None
        first, second = self._named(rec.text), self._named(rec.rival)
        if first is None or second is None or first[1] == second[1]:
            return None
        risky, everyday = (first, second) if first[1] == "risky" else (second, first)
        return _Choice(rec, {first[0]: rec.text, second[0]: rec.rival}, risky[0], everyday[0])

    def _asking_which(self, rec: Recognition, reply: str) -> VoiceTurn:
        """The turn that asks which of the open choice's two objects was said."""
        assert self.choice is not None
        return VoiceTurn(
            rec.text, rec.confidence, reply, "choose", recognition=rec,
            choices=(self.choice.risky, self.choice.everyday),
        )  # fmt: skip

    def _choosing(self, rec: Recognition, sensors: Sensors, now: datetime) -> VoiceTurn:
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
                if not choice.asking_everyday:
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
            chosen = replace(choice.recognition, text=choice.options[picked], rival="", rival_margin=None)
            # The sentence with that object is decided on; a dangerous grant is still confirmed.
            turn = self._dialogue(chosen, sensors, now, prefix="")
            return replace(turn, heard=rec.text, confidence=rec.confidence, recognition=rec)
        if picked is not None and u.intent == "fetch":
            # Another object altogether: a new request.
            self.choice = None
            return self._dialogue(rec, sensors, now, prefix="")
        if choice.times_asked < 2:
            choice.times_asked += 1
            return self._asking_which(rec, f"Please answer yes or no. {self.question()}")
        self.choice = None
        return VoiceTurn(
            rec.text, rec.confidence, "I'm still not sure which, so I'll leave it. Ask me again any time.",
            "declined", recognition=rec,
        )  # fmt: skip

    def _dialogue(self, rec: Recognition, sensors: Sensors, now: datetime, prefix: str) -> VoiceTurn:
        m = self.manager
        if m.open is None or m.open.speaker != sensors.speaker:
            # A new request may start here: remember the memory it starts from.
            self._before_request = (dict(m.memories), m.last_decision)
        asked = m.open.asking if m.open is not None and m.open.speaker == sensors.speaker else None
        turn = m.handle(rec.text, sensors, now)
        decision = turn.decision
        if decision is not None and decision.granted and decision.object is not None:
            obj = m.profiles.catalogue.objects.get(decision.object)
            risky = obj is not None and not obj.everyday
            if risky or rec.confidence < self.confirm_below:
                memories, last = self._before_request
                use = rec.text if asked == "intended_use" and turn.kind == "answer" else None
                self.held = _Held(turn, rec.confidence, memories, last, use)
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

    def _confirming(self, rec: Recognition, sensors: Sensors, now: datetime) -> VoiceTurn:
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
        # A faint "yes", or neither yes nor no: ask once more, then let it go.
        if held.times_asked < 2:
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
            self.manager.memories = dict(held.memories)
            self.manager.last_decision = held.last_decision

    def cancel(self) -> None:
        """Drop a held grant or an open choice (the conversation moved on)."""
        self._drop()
        self.choice = None


def listen_turn(
    source: str | Path | Audio,
    *,
    recogniser: Recogniser,
    gate: VoiceGate,
    sensors: Sensors,
    now: datetime | None = None,
) -> VoiceTurn:
    """One spoken turn: load the WAV (any rate), recognise it in the context the dialogue is
    in, and pass it through the gate. Bad files raise :class:`AudioInputError`."""
    audio = source if isinstance(source, Audio) else load_wav(source)
    recognition = recogniser.recognise(audio, gate.context)
    return gate.handle(recognition, sensors, now or datetime.now().replace(microsecond=0))


# =========================================================================================
# The microphone (push-to-talk) and a voice session for the chat
# =========================================================================================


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


class PushToTalk:
    """Records from the microphone between ``start()`` and ``stop()`` (push-to-talk)."""

    def __init__(self, status: MicrophoneStatus | None = None, *, max_seconds: float = MAX_SECONDS) -> None:
        self.status = status or microphone_status()
        self.max_seconds = max_seconds
        self._proc: subprocess.Popen[bytes] | None = None
        self._stream: Any = None
        self._chunks: list[bytes] = []
        self._started = 0.0

    @property
    def recording(self) -> bool:
        """Whether the key is held down."""
        return self._proc is not None or self._stream is not None

    def start(self) -> None:
        """Start recording; raises :class:`VoiceUnavailable` (with a clear message) without a microphone."""
        if not self.status.available:
            raise VoiceUnavailable(self.status.message)
        if self.recording:
            return
        self._chunks = []
        self._started = time.monotonic()
        if self.status.backend == "sounddevice":
            import sounddevice as sd

            def callback(data: Any, frames: int, when: Any, status: Any) -> None:
                self._chunks.append(bytes(data))

            self._stream = sd.RawInputStream(
                samplerate=SAMPLE_RATE, channels=1, dtype="int16", callback=callback
            )
            self._stream.start()
        else:
            self._proc = subprocess.Popen(
                ["arecord", "-q", "-f", "S16_LE", "-r", str(SAMPLE_RATE), "-c", "1", "-t", "raw", "-d",
                 str(int(self.max_seconds))],
                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
            )  # fmt: skip

    def stop(self) -> Audio:
        """Stop recording and return what was said."""
        import numpy as np

        data = b""
        if self._stream is not None:
            self._stream.stop()
            self._stream.close()
            self._stream = None
            data = b"".join(self._chunks)
        elif self._proc is not None:
            self._proc.terminate()
            out, _ = self._proc.communicate(timeout=5)
            self._proc = None
            data = out
        samples = np.frombuffer(data[: len(data) // 2 * 2], dtype="<i2").astype(np.int16)
        return Audio(samples, SAMPLE_RATE, 1, "microphone")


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


_DEFAULT_RECOGNISER: Recogniser | None = None


def _default_recogniser() -> Recogniser:
    global _DEFAULT_RECOGNISER
    if _DEFAULT_RECOGNISER is None:
        from dialogue.nlu import Language
        from policy.config import load_profiles

        _DEFAULT_RECOGNISER = Recogniser.for_language(Language.load(load_profiles().catalogue))
    return _DEFAULT_RECOGNISER


def record_from_microphone(
    *,
    recogniser: Recogniser | None = None,
    context: str = "request",
    max_seconds: float = 8.0,
    status: MicrophoneStatus | None = None,
) -> Recognition:
    """Record one utterance from the microphone and recognise it (the chat's push-to-talk).

    Recording stops 0.8 s after the speech ends (or at ``max_seconds``, or after 5 s with no
    speech). The result's ``text`` is empty unless it is usable (complete and confident
    enough); the words heard and the reason stay on the result. Raises
    :class:`VoiceUnavailable`, saying so plainly, when there is no microphone.
    """
    import numpy as np

    status = status or microphone_status()
    if not status.available:
        raise VoiceUnavailable(status.message)
    rec = recogniser or _default_recogniser()
    chunks: list[bytes] = []
    floor: float | None = None
    spoke = False
    quiet = 0
    for i, chunk in enumerate(_microphone_chunks(status, max_seconds)):
        chunks.append(chunk)
        x = np.frombuffer(chunk[: len(chunk) // 2 * 2], dtype="<i2").astype(np.float64)
        level = float(np.sqrt(np.mean(x * x))) if len(x) else 0.0
        if i < 3:  # the first 0.3 s, before the person starts, set the noise floor
            floor = level if floor is None else min(floor, level)
        loud = level > max(3 * (floor or 0.0), 300.0)
        spoke = spoke or loud
        quiet = 0 if loud else quiet + 1
        if (spoke and quiet >= 8) or (not spoke and i >= 50):
            break
    pcm = b"".join(chunks)
    audio = Audio(
        np.frombuffer(pcm[: len(pcm) // 2 * 2], dtype="<i2").astype(np.int16), SAMPLE_RATE, 1, "microphone"
    )
    result = rec.recognise(audio, context)
    return result if result.usable else replace(result, text="", words=())


class VoiceSession:
    """Everything the chat needs for ``--voice``: speak replies, hear push-to-talk turns.

    The recogniser is built in a background thread (``ready()`` tells when), so starting
    the chat is not delayed; replies are spoken by a non-blocking :class:`Speaker`.
    """

    def __init__(
        self,
        manager: DialogueManager,
        *,
        speak: bool = True,
        listen: bool = True,
        voice: str = DEFAULT_VOICE,
        speed: int = DEFAULT_SPEED,
    ) -> None:
        self.manager = manager
        self.gate = VoiceGate(manager)
        self.speaker = Speaker(voice=voice, speed=speed) if speak else None
        self.microphone = microphone_status() if listen else MicrophoneStatus(False, None, "listening is off")
        self.recorder = PushToTalk(self.microphone)
        self._recogniser: Recogniser | None = None
        self._error: str | None = None
        self._ready = threading.Event()
        if listen:
            threading.Thread(target=self._build, name="arbor-recogniser", daemon=True).start()
        else:
            self._ready.set()

    def _build(self) -> None:
        try:
            self._recogniser = Recogniser.for_language(self.manager.language, self.manager.household)
            self._recogniser.prepare()
        except Exception as exc:  # reported through status(), never raised into the chat
            self._error = str(exc)
        finally:
            self._ready.set()

    def ready(self, timeout: float | None = 0) -> bool:
        """Whether the recogniser is built (waits up to ``timeout`` seconds)."""
        return self._ready.wait(timeout) and self._recogniser is not None

    def status(self) -> str:
        """One line for the chat's status bar."""
        parts = [self.speaker.status if self.speaker else "voice off"]
        parts.append(self.microphone.message if not self.microphone.available else "push-to-talk ready")
        if self._error:
            parts.append(f"speech recognition unavailable: {self._error}")
        return "; ".join(parts)

    def say(self, text: str) -> None:
        """Speak a reply without blocking."""
        if self.speaker is not None:
            self.speaker.say(text, interrupt=True)

    def start_listening(self) -> str | None:
        """Push-to-talk pressed. Returns a message for the user when there is no microphone."""
        if not self.microphone.available:
            return self.microphone.message
        if self.speaker is not None:
            self.speaker.stop()  # the robot stops talking when the person does
        self.recorder.start()
        return None

    def stop_listening(self, sensors: Sensors, now: datetime | None = None) -> VoiceTurn:
        """Push-to-talk released: recognise what was said and run the turn (call off the UI thread)."""
        audio = self.recorder.stop()
        if not self.ready(timeout=30) or self._recogniser is None:
            raise VoiceUnavailable(self._error or "speech recognition is still starting")
        turn = listen_turn(audio, recogniser=self._recogniser, gate=self.gate, sensors=sensors, now=now)
        self.say(turn.reply)
        return turn

    def close(self) -> None:
        """Stop speaking and recording."""
        if self.recorder.recording:
            with contextlib.suppress(Exception):
                self.recorder.stop()
        if self.speaker is not None:
            self.speaker.close()


__all__ = [
    "CONTEXTS",
    "MAX_SECONDS",
    "SAMPLE_RATE",
    "Audio",
    "AudioInputError",
    "MicrophoneStatus",
    "PushToTalk",
    "Recogniser",
    "Recognition",
    "RecognitionStream",
    "Speaker",
    "SpokenReply",
    "VoiceError",
    "VoiceGate",
    "VoiceGrammar",
    "VoiceSession",
    "VoiceTurn",
    "VoiceUnavailable",
    "audio_from_samples",
    "audio_player",
    "build_grammar",
    "espeak_binary",
    "espeak_pronunciations",
    "espeak_to_arpabet",
    "espeak_voices",
    "first_audio_ms",
    "listen_turn",
    "load_wav",
    "microphone_status",
    "parse_template",
    "record_from_microphone",
    "resample",
    "synthesise",
    "wav_bytes_to_audio",
    "write_wav",
]
