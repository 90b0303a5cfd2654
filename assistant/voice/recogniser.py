"""Speech in: pocketsphinx searching the Arbor grammar.

:class:`Recogniser` wraps ``pocketsphinx.Decoder`` with one finite-state search per dialogue
context, built from the grammar's rules (pocketsphinx's own JSGF compiler takes seconds and
hundreds of MB on this grammar). The grammar is searched in two halves side by side (everyday
object words, and dangerous or mind-altering ones), so a result carries the other half's best
sentence as its rival and how close it came. Confidence is a likelihood ratio against a free
phone loop over the same audio. The result is a :class:`Recognition`, which the confirmation
gate (:class:`dialogue.confirm.VoiceGate`) takes as it is.
"""

from __future__ import annotations

import contextlib
import math
import re
import threading
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dialogue.confirm import REJECT_BELOW, Heard

from .audio import SAMPLE_RATE, Audio, is_silent, prepared, speechlike
from .builder import build_grammar, grammar_halves
from .errors import VoiceError, VoiceUnavailable
from .grammar import CONTEXTS, VoiceGrammar
from .pronunciation import cached_pronunciations, espeak_pronunciations

if TYPE_CHECKING:  # pragma: no cover - typing only
    from dialogue.nlu import Language
    from policy.household import Household

ACCENTS = ("en-gb",)
"""espeak-ng voices whose pronunciations are added as alternates to every grammar word (by
:meth:`Recogniser.for_language`): British English speakers are heard better, and US ones no
worse (on the spoken sets of :mod:`assistant.bench.voice`)."""
NARROWBAND_BELOW = 11025
"""Audio recorded at a lower rate than this (8 kHz telephone audio) is band-limited."""
NARROWBAND_CONFIDENCE = 0.45
"""The highest confidence band-limited audio is given: below the gate's ``CONFIRM_BELOW``, so
that any grant heard in it is confirmed first (and above ``REJECT_BELOW``: it is still heard)."""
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


@dataclass(frozen=True)
class Recognition(Heard):
    """What pocketsphinx heard in one utterance: :class:`dialogue.confirm.Heard` (the words,
    confidence, completeness, rival) and how it was heard."""

    complete: bool = False
    """The grammar matched the whole sentence (never act on a partial match)."""
    context: str = "any"
    """The grammar context it was heard in."""
    words: tuple[tuple[str, float], ...] = ()
    """Each word heard with its own confidence (same measure, over the word's frames)."""
    seconds: float = 0.0
    """Length of the audio."""
    decode_ms: float = 0.0
    """Time the recogniser took (after the audio was in)."""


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
        # A one-word search for the feature-only passes of _own_mean: with no search run, the
        # phone loop's decoder still costs ~8x a trivial search's per pass; the features, and
        # so the cepstral mean, are the same whichever search is active.
        self._phones.add_fsg("features", self._phones.create_fsg("features", 0, 1, [(0, 1, 1.0, "a")]))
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
        self.added_words = cached_pronunciations(missing, cache_dir)
        """Words the dictionary lacked -> the CMU phones given to them."""
        additions = [(w, self.added_words[w]) for w in missing]
        for accent in accents:
            # Extra pronunciations in other accents (alternates "word(2)" ...).
            for w, phones in cached_pronunciations(words, cache_dir, voice=accent).items():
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
        self._pronounced: dict[str, tuple[tuple[str, ...], ...]] = {}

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

    def pronunciations(self, word: str) -> tuple[tuple[str, ...], ...]:
        """A word's pronunciations as CMU phones: every one the dictionary pocketsphinx decodes
        with has ("word", "word(2)", ...: the grammar's words and their accents included), or
        espeak-ng's for a word it lacks (kept for the next time)."""
        word = word.lower()
        known = self._pronounced.get(word)
        if known is not None:
            return known
        found: list[tuple[str, ...]] = []
        with self._lock:
            k = 1
            while (entry := self.decoder.lookup_word(word if k == 1 else f"{word}({k})")) is not None:
                found.append(tuple(entry.split()))
                k += 1
        if not found and re.fullmatch(r"[a-z0-9][a-z0-9']*", word):
            found = [tuple(espeak_pronunciations([word])[word])]
        result = tuple(dict.fromkeys(found))
        self._pronounced[word] = result
        return result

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

    def adaptation(self) -> tuple[Any, ...]:
        """What the recogniser has learnt of the voice and channel so far (the decoders'
        cepstral means, the voice's mean, the utterances heard), to put back with
        :meth:`restore_adaptation` when a hearing is thrown away (an early hearing the
        speaker talked past)."""
        with self._lock:
            voice = list(self._voice_mean) if self._voice_mean is not None else None
            means = tuple(d.get_cmn() for d in (*self._decoders, self._phones))
            return (means, voice, self._voice_frames, self.utterances)

    def restore_adaptation(self, state: tuple[Any, ...]) -> None:
        """Put back what :meth:`adaptation` gave."""
        means, voice, frames, utterances = state
        with self._lock:
            for d, mean in zip((*self._decoders, self._phones), means, strict=True):
                d.set_cmn(mean)
            self._voice_mean = list(voice) if voice is not None else None
            self._voice_frames, self.utterances = frames, utterances

    def recognise(self, audio: Audio, context: str = "any") -> Recognition:
        """Recognise one whole utterance in the grammar of ``context``.

        The cepstral mean is set for this audio first (see :meth:`_adapt`): a voice is heard
        well from its first sentence. Streams (:meth:`stream`) keep pocketsphinx's live mean.
        """
        start = time.perf_counter()
        if is_silent(audio):
            return Recognition("", 0.0, False, "silence", context=context, seconds=audio.seconds)
        if not speechlike(audio):
            return Recognition("", 0.0, False, "no_speech", context=context, seconds=audio.seconds)
        clean = prepared(audio)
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
        d.activate_search("features")
        try:
            f0, f1 = after_pass(c0), after_pass([x + 10.0 for x in c0])
        finally:
            d.activate_search("phones")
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
            reason = "silence" if audio is not None and is_silent(audio) else "no_speech"
            return Recognition("", 0.0, False, reason, context=context, seconds=seconds)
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
            text, confidence, complete, reason, rival, margin, context=context, words=words, seconds=seconds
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
        :func:`~assistant.voice.audio.prepared`, for digital silence; audio from :meth:`Recogniser.recognise` has it)."""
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
                if is_silent(heard) or not speechlike(heard):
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


__all__ = [
    "ACCENTS",
    "DECODER_SETTINGS",
    "Recogniser",
    "Recognition",
    "RecognitionStream",
]
