"""Hearing an utterance while the microphone waits to be sure it has ended.

Push-to-talk stops recording after 0.8 s of quiet (:data:`~.microphone.END_PIECES`), but the
utterance itself ends 0.3 s after the last loud piece (:data:`~.microphone.PAUSE_PIECES`):
what comes after is only the wait for a person who pauses and goes on. So when 0.3 s of
quiet follow speech, :class:`EarlyHearing` hears the audio so far, on its own thread, with
the same recogniser and context the turn would use (both recognisers, when Whisper is on);
when recording then stops with nothing said since, the utterance is exactly that audio, and
its hearing is already done or nearly so. When the person speaks again, that hearing is
thrown away, the recogniser's adaptation to the voice is put back as it was before it, and
the longer utterance is heard as usual (early again at its next pause, or after recording).

Nothing is decided early: only the recognition runs ahead. The result is used only for the
very audio (sample for sample) and context it was heard in; anything else, or an early
hearing that failed, is heard again, so an error never stands in for what was said.
"""

from __future__ import annotations

import threading
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover - typing only
    from .audio import Audio


class _Early:
    """One early hearing: its audio, its thread, and what it heard (or why not)."""

    def __init__(self, audio: Audio) -> None:
        self.audio = audio
        self.result: Any = None
        self.error: BaseException | None = None
        self.thread: threading.Thread | None = None


class EarlyHearing:
    """Early hearings of one recording (see the module doc).

    ``recogniser`` is anything with ``recognise(audio, context)`` (a
    :class:`~assistant.voice.recogniser.Recogniser` or a :class:`~assistant.voice.hearing.Hearing`);
    with ``adaptation()`` and ``restore_adaptation()`` too, a hearing thrown away leaves no
    trace on it. :meth:`start` is :func:`~assistant.voice.microphone.record_utterance`'s
    ``on_pause``; :meth:`take` gives the result for the recorded utterance, or None.
    """

    def __init__(self, recogniser: Any, context: str) -> None:
        self.recogniser = recogniser
        self.context = context
        self._runs: list[_Early] = []
        self._lock = threading.Lock()  # one hearing at a time, in the order they started
        self._before: tuple[Any, ...] | None = None
        self.started = 0
        """How many early hearings this recording started (the bench reports it)."""

    def start(self, audio: Audio) -> None:
        """Hear ``audio`` on a thread of its own (the recording thread goes on at once)."""
        run = _Early(audio)
        run.thread = threading.Thread(target=self._hear, args=(run,), name="arbor-early-hearing", daemon=True)
        self._runs.append(run)
        self.started += 1
        run.thread.start()

    def _hear(self, run: _Early) -> None:
        with self._lock:
            adaptation = getattr(self.recogniser, "adaptation", None)
            if self._before is None and adaptation is not None:
                self._before = adaptation()
            elif self._before is not None:  # an earlier one was talked past: start where it did
                self.recogniser.restore_adaptation(self._before)
            try:
                run.result = self.recogniser.recognise(run.audio, self.context)
            except BaseException as exc:  # heard again after recording, where it raises as usual
                run.error = exc

    def take(self, audio: Audio, context: str) -> Any:
        """The early hearing of exactly ``audio`` in ``context`` (waiting for it to finish),
        or None: then nothing early counts, and the recogniser is as it was before any."""
        for run in self._runs:
            if run.thread is not None:
                run.thread.join()
        last = self._runs[-1] if self._runs else None
        if last is not None and last.error is None and context == self.context and _same(last.audio, audio):
            return last.result
        if self._before is not None:
            self.recogniser.restore_adaptation(self._before)
            self._before = None
        return None


def _same(a: Audio, b: Audio) -> bool:
    import numpy as np

    return (
        a.source_rate == b.source_rate
        and len(a.samples) == len(b.samples)
        and bool(np.array_equal(a.samples, b.samples))
    )


__all__ = ["EarlyHearing"]
