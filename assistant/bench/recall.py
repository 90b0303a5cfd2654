"""What the two recognisers heard on a spoken set, kept in a file and heard again from it.

A spoken set takes the better part of an hour to hear with both recognisers on two shared
cores, and comparing two ways of combining them (snapping Whisper's answers to the grammar or
not), or pocketsphinx alone, hears the same audio again. :class:`RecalledHearing` is a
:class:`~assistant.voice.hearing.Hearing` that keeps every pocketsphinx result and every
Whisper transcript in a JSON-lines file (``python -m assistant.bench.voice --accuracy --recall
FILE``) and takes them from there when the same utterance comes again; everything after the
recognisers (the combining, the gate, the dialogue, the policy) runs for real each time.

What a recogniser hears depends on more than the audio: pocketsphinx adapts to the voice over
the utterances it has heard since it last forgot it (:meth:`reset_adaptation`). So a
pocketsphinx result is keyed by the context, the audio and every utterance heard before it
since the voice was forgotten; a Whisper transcript (no state) by the audio and the prompt.
When a run asks for an utterance the file lacks (the dialogue went another way), the
recogniser first hears again, unrecorded, the utterances it was spared, so that it is in the
state a run without the file would have it in.
"""

from __future__ import annotations

import hashlib
import json
import math
import threading
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..voice.hearing import Hearing
from ..voice.recogniser import Recognition
from ..voice.whisper import LEAD_SECONDS, MAX_NEW_TOKENS, WINDOW_FRAMES

if TYPE_CHECKING:  # pragma: no cover - typing only
    from ..voice.audio import Audio
    from ..voice.whisper import WhisperRecogniser


RAW = "raw"
"""Marks a kept transcript as Whisper wrote it, a loop included (see
:func:`~assistant.voice.hearing.whisper_words`)."""


def _digest(*parts: bytes | str) -> str:
    h = hashlib.sha256()
    for part in parts:
        data = part.encode("utf-8") if isinstance(part, str) else part
        h.update(len(data).to_bytes(8, "little"))
        h.update(data)
    return h.hexdigest()


def _recognition_json(r: Recognition) -> dict[str, Any]:
    out = {f: getattr(r, f) for f in Recognition.__dataclass_fields__}
    margin = out["rival_margin"]
    out["rival_margin"] = None if margin is None else (repr(margin) if math.isinf(margin) else margin)
    return out


def _recognition(data: dict[str, Any]) -> Recognition:
    data = dict(data)
    margin = data.get("rival_margin")
    data["rival_margin"] = float(margin) if isinstance(margin, str) else margin
    data["words"] = tuple((str(w), float(c)) for w, c in data.get("words", ()))
    data["candidates"] = tuple((str(o), str(t)) for o, t in data.get("candidates", ()))
    return Recognition(**data)


class RecalledHearing(Hearing):
    """A :class:`Hearing` whose recognisers' results are kept in ``recall`` and heard from it
    again (see the module doc). ``recalled`` says whether the last utterance came from the file."""

    def __init__(self, *args: Any, recall: str | Path, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.path = Path(recall)
        self._kept: dict[str, Any] = {}
        if self.path.exists():
            with self.path.open(encoding="utf-8") as fh:
                for line in fh:
                    if line.strip():
                        row = json.loads(line)
                        self._kept[row["key"]] = row["value"]
        self._file_lock = threading.Lock()
        self._history: list[tuple[str, Audio, str]] = []
        """Every utterance since the voice was forgotten: (its key, the audio, the context)."""
        self._heard = 0
        """How many of them the recogniser itself has heard (the rest came from the file)."""
        self.recalled = False

    def _keep(self, key: str, value: Any) -> None:
        with self._file_lock:
            self._kept[key] = value
            with self.path.open("a", encoding="utf-8") as fh:
                fh.write(json.dumps({"key": key, "value": value}) + "\n")

    def reset_adaptation(self) -> None:
        super().reset_adaptation()
        self._history, self._heard = [], 0

    def recognise(self, audio: Audio, context: str = "any") -> Any:
        self._used_file = True
        result = super().recognise(audio, context)
        self.recalled = self._used_file
        return result

    def pocketsphinx(self, audio: Audio, context: str) -> Recognition:
        before = self._history[-1][0] if self._history else ""
        key = "ps:" + _digest(before, context, audio.pcm())
        self._history.append((key, audio, context))
        kept = self._kept.get(key)
        if kept is not None:
            return _recognition(kept)
        self._used_file = False
        if self._heard < len(self._history) - 1:
            # The utterances before this one came from the file: hear them again, so that
            # the recogniser has adapted to the voice as it would have.
            super().reset_adaptation()
            for _, earlier, earlier_context in self._history[:-1]:
                super().pocketsphinx(earlier, earlier_context)
        result = super().pocketsphinx(audio, context)
        self._heard = len(self._history)
        self._keep(key, _recognition_json(result))
        return result

    def transcribe(
        self,
        whisper: WhisperRecogniser,
        audio: Audio,
        prompt: str | None,
        computing: threading.Event | None = None,
    ) -> tuple[str, float]:
        key = "whisper:" + _digest(prompt or "", audio.pcm())
        settings = f"{WINDOW_FRAMES} {LEAD_SECONDS} {whisper.beam_size} {MAX_NEW_TOKENS}"
        kept = self._kept.get(key)
        # A transcript kept with other decoder settings is no use (rows without settings
        # were kept before they were written down, with 1000 frames, 0.2 s, beam 1, 96 tokens).
        # Rows without RAW were kept when a decoder loop was written as '' (what it looped on
        # unknown): an empty one of those is heard again.
        if (
            kept is not None
            and (kept[2] if len(kept) > 2 else "1000 0.2 1 96") == settings
            and (kept[0] or (len(kept) > 3 and kept[3] == RAW))
        ):
            if computing is not None:
                computing.set()
            return str(kept[0]), float(kept[1])
        self._used_file = False
        text, ms = super().transcribe(whisper, audio, prompt, computing)
        self._keep(key, [text, ms, settings, RAW])
        return text, ms


__all__ = ["RecalledHearing"]
