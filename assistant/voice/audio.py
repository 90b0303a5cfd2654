"""Audio in: WAV files at any rate and channel count, resampled to 16 kHz mono, and the
signal checks the recogniser makes before it listens (silence, speech-like, trimmed).

numpy and soundfile are imported inside the functions that need them, so that importing the
voice package stays cheap.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .errors import AudioInputError

if TYPE_CHECKING:  # pragma: no cover - typing only
    import numpy as np

SAMPLE_RATE = 16000
"""The rate the recogniser works at (the acoustic model's)."""
MAX_SECONDS = 60.0
"""Longer recordings are refused: one turn is one sentence or two."""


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


def is_silent(audio: Audio) -> bool:
    """No speech at all: digital silence or a level far below any voice."""
    import numpy as np

    if len(audio.samples) == 0:
        return True
    peak = int(np.max(np.abs(audio.samples.astype(np.int32))))
    return peak < 300 or audio.rms < 0.003


def speechlike(audio: Audio) -> bool:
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


def prepared(audio: Audio) -> Audio:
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


__all__ = [
    "MAX_SECONDS",
    "SAMPLE_RATE",
    "Audio",
    "audio_from_samples",
    "is_silent",
    "load_wav",
    "prepared",
    "resample",
    "speechlike",
    "wav_bytes_to_audio",
]
