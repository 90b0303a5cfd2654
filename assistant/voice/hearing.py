"""Hearing one utterance with both recognisers: agreement before action (issue 15).

:class:`Hearing` is the one place a spoken utterance is turned into what the confirmation gate
gets (``Voice.hear``, ``listen_turn`` and the spoken bench all call
:meth:`Hearing.recognise`). pocketsphinx decodes as before; when Whisper is available it
transcribes the same utterance on a second thread at the same time, and the two are
combined by :func:`combine` (plain data, no audio: tested with fixed words):

- a **request** (context ``request``, Whisper prompted with the catalogue's objects) is passed
  on as pocketsphinx heard it only when both name the same object (or the same several: the
  dialogue asks which one), or both none. Otherwise the gate gets every object either named as
  :attr:`~dialogue.confirm.Heard.candidates`, Whisper's first (it misreads unseen voices less
  often), and asks "I heard the X or the Y. Did you say the X?"; a no moves to the other. When
  pocketsphinx heard nothing usable but Whisper named one object, the gate asks about that one
  ("Did you say the X?"). Whisper's words that name no object are snapped to the grammar's
  nearest request by sound, and its object asked about first (never agreement). When
  pocketsphinx named several objects ("i need a knife") and Whisper's words none of them, the
  dialogue gets pocketsphinx's words below ``CONFIRM_BELOW`` (it asks which one). When
  pocketsphinx heard a sentence naming no object and prompted Whisper an object (the prompt
  lures "hello there" into "pillow,"), :meth:`Hearing.hear` has Whisper hear it again without
  the prompt (:func:`lured`), and those words are combined when they name no object either.
- an **answer** (every other context: yes/no, uses, allergies, which one; Whisper without a
  prompt) is passed on only when both hear the same yes or no (or neither) and name the same
  objects; a yes or no only one of them heard, an object only one of them named, or two
  different objects, is not heard at all (reason ``disagreed``: the gate says so and asks its
  question again). When Whisper's words
  hold no yes or no but pocketsphinx heard one, they are snapped to the context's grammar
  (:mod:`assistant.voice.snap`: the nearest sentence by sound, "U.S." to "yes"); the snapped
  sentence counts as Whisper's answer when it is near, no answer of the other polarity is
  nearly as near, and it is pocketsphinx's yes or no: a yes both heard, never one only one did.
  An answer with no yes or no in it (a use: "to break down boxes") is read by the dialogue word
  for word, so its words must be ones both heard: pocketsphinx's sentence when it is near
  Whisper's words by sound (:data:`NEAR_RATIO`), in Whisper's spelling when the grammar has it
  as it is, or else the sentence nearest it (Whisper misreads unseen voices less often) when
  that lies :func:`between` the two or keeps more of Whisper's words (:func:`kept_words`) than
  pocketsphinx's sentence; when the two are far apart but Whisper's words are a sentence of the
  context (or one but for a spelling: :data:`SPELLING`), Whisper's, below
  the gate's ``CONFIRM_BELOW`` (any grant is confirmed first: "Did you say the box cutter, 'to
  break down boxes'?"); otherwise not heard. To the questions answered in words
  (:data:`WORDED_CONTEXTS`: what it is for, who is here, which allergies), Whisper's words far
  from pocketsphinx's, or heard where pocketsphinx heard nothing usable, or holding a yes or no
  pocketsphinx did not hear, are Whisper's alone (:func:`alone`): read back with any grant they
  lead to, never asked again. To "what do you need it for?" a yes or no is no answer (and "I
  can't sleep" holds one), so there the words alone decide. The same words both heard are
  agreement even when pocketsphinx heard them below its confidence floor.

A decoder loop ("Never mind. Never mind. ...") is read as the phrase it repeats
(:func:`whisper_words`). Dangerous and mind-altering grants are still confirmed by the gate,
whatever was agreed.
Without Whisper (the ``whisper`` extra not installed, the model refused, or ``ARBOR_WHISPER=0``),
pocketsphinx is heard alone and :attr:`Hearing.note` says so in one line.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

from dialogue.confirm import CONFIRM_BELOW

from .agreement import named_objects
from .hearing_note import BOTH_NOTE, OFF_NOTE, whisper_wanted
from .recogniser import Recognition
from .snap import Snapper, phone_distance
from .whisper import loop_unit, looped

if TYPE_CHECKING:  # pragma: no cover - typing only
    from dialogue.answers import Answers
    from dialogue.nlu import Language

    from .audio import Audio
    from .recogniser import Recogniser
    from .whisper import WhisperRecogniser

NEAR_RATIO = 0.5
"""Two hearings of one answer are of the same sentence when their phones are at most this far
apart, a share of Whisper's (on the third spoken set, Whisper's words were a median 0.17 from
what was said, and 95% of pairs of different answers 0.64 or more apart)."""
SPELLING = 1.0
"""Whisper's words this few phones from a sentence of the context, and keeping most of its
words, are that sentence spelt otherwise ("cannot" for "can't"): heard by Whisper alone, they
are taken as its words are when the grammar has them as they are (confirmed before any grant).
Garbage one recogniser heard is farther from any sentence ("Forshamein" is 2 phones from "for
the man") or keeps few of its words ("I'm a snake." and "i'm us neck")."""
WHISPER_START_WAIT_S = 2.0
"""The longest pocketsphinx waits for Whisper's thread to be inside CTranslate2 (a few ms)."""
ONE_HEARING_CONFIDENCE = 0.45
"""The confidence an answer gets when it is Whisper's words alone (pocketsphinx heard a
sentence far from them): below the gate's ``CONFIRM_BELOW``, so any grant it leads to is
confirmed ("Did you say the box cutter, 'to break down boxes'?"), and above ``REJECT_BELOW``."""
WORDED_CONTEXTS = ("intended_use", "adult_present", "allergies")
"""The questions answered in words the dialogue reads ("to fix my teddy", "grandma is here",
"no allergies"): heard by Whisper alone, their words are read back before any grant rather than
asked again (never a "Did you say ...?" confirmation or a choice: there a yes must be both's)."""
REQUEST_CONTEXT = "request"
"""The one context Whisper is prompted with the catalogue (issue 15: the prompt lures object
names into answers and hurts yes/no)."""


@dataclass(frozen=True)
class HeardTwice(Recognition):
    """What pocketsphinx heard, as the gate is to take it, and what Whisper heard beside it."""

    whisper_text: str | None = None
    """Whisper's words (None: Whisper did not run)."""
    agreed: bool | None = None
    """Whether the two agreed (None: Whisper did not run, pocketsphinx was heard alone)."""
    pocketsphinx_text: str = ""
    """pocketsphinx's own words (``text`` is '' when the gate is not to act on them)."""
    whisper_ms: float = 0.0
    """Whisper's own time on this utterance (on its thread, overlapping pocketsphinx)."""
    whisper_snapped: str = ""
    """Whisper's answer as a sentence of the context's grammar, when one was looked for: for a
    yes or no pocketsphinx heard that Whisper's words lack, the sentence nearest them by sound;
    for an answer with no yes or no in it, Whisper's own words when the grammar has them ('' when
    there was none)."""


def combine(
    ps: Recognition,
    whisper_text: str | None,
    language: Language,
    answers: Answers,
    *,
    context: str,
    whisper_ms: float = 0.0,
    snapper: Snapper | None = None,
) -> HeardTwice:
    """What the gate gets from pocketsphinx's result and Whisper's words (None: no Whisper).

    ``snapper`` (the hearing's, over pocketsphinx's grammar) snaps an answer's words that hold
    no yes or no to the nearest sentence of the context (see :mod:`assistant.voice.snap`);
    without it, answers are compared word for word."""
    base = HeardTwice(**{f: getattr(ps, f) for f in ps.__dataclass_fields__}, pocketsphinx_text=ps.text)
    if whisper_text is None:
        return base
    base = replace(base, whisper_text=whisper_text, whisper_ms=whisper_ms)
    whisper_words = " ".join(language.normalise(whisper_text).split())
    if (
        ps.reason == "low_confidence"
        and ps.text
        and ps.complete
        and language.normalise(ps.text).split() == whisper_words.split()
    ):
        # Both heard the same words, pocketsphinx faintly ("but why not"): two independent
        # hearings of one sentence outweigh pocketsphinx's doubt about its own. At the gate's
        # CONFIRM_BELOW, not under it: acted on as agreement (risky grants still confirmed).
        ps = replace(ps, reason=None, confidence=max(ps.confidence, CONFIRM_BELOW))
        base = replace(base, reason=None, confidence=ps.confidence)
    ours = named_objects(ps.text, language) if ps.usable else ()
    theirs = named_objects(whisper_words, language)
    if context == REQUEST_CONTEXT:
        if ps.usable and ours == theirs and (len(theirs) <= 1 or snapper is not None):
            # Two recognisers name one object, the same several ("i need a knife": the
            # dialogue asks which one; the word-for-word rule before asked as a choice) or
            # none: act on it; pocketsphinx's rival sentence is outweighed by a second,
            # independent hearing.
            keep_rival = not theirs
            return replace(
                base,
                agreed=True,
                rival=ps.rival if keep_rival else "",
                rival_margin=ps.rival_margin if keep_rival else None,
            )
        asked_about, named = whisper_words, theirs
        if not theirs and whisper_words and snapper is not None:
            # Whisper's words name no object ("can you get me a yacht?"): the request of the
            # grammar nearest them by sound may ("... a yogurt"). Only ever asked about, never
            # acted on as agreement: two hearings that err alike must not make a grant.
            snap = snapper.snap(whisper_text, context, seed=ps.text if ps.usable else "")
            if snap.found:
                theirs, asked_about = named_objects(snap.sentence, language), snap.sentence
                base = replace(base, whisper_snapped=snap.sentence)
        if ps.usable and len(ours) > 1 and not named and not set(theirs) & set(ours):
            # pocketsphinx heard several objects ("i need a knife": the dialogue asks which
            # one), Whisper's words no object ("I need an ice.", snapped to none of them): the
            # dialogue asks its question, whose answer both hear again; heard by one, below the
            # gate's CONFIRM_BELOW, so that a grant it could lead to is confirmed first.
            # pocketsphinx's rival sentence stands: one of the other kind nearly as good
            # is still asked about ("I heard the X or the Y").
            return replace(base, confidence=min(ps.confidence, ONE_HEARING_CONFIDENCE), agreed=False)
        if ps.usable and len(ours) == 1 and ours[0] in theirs:
            # Whisper's words fit several objects, pocketsphinx's one of them: ask about that one.
            pairs = [(ours[0], ps.text)]
        else:
            pairs = [(obj, asked_about) for obj in theirs[:1]]
            if ps.usable:
                pairs += [(obj, ps.text) for obj in ours if obj not in theirs[:1]][:1]
        if not pairs:
            # Neither names one object the other does not: nothing to ask about.
            return replace(base, agreed=False)
        text = pairs[0][1]
        confidence = ps.confidence if ps.usable else CONFIRM_BELOW
        return replace(
            base,
            text=text,
            confidence=max(confidence, ps.confidence),
            complete=True,
            reason=None,
            rival="",
            rival_margin=None,
            candidates=tuple(pairs),
            agreed=False,
        )
    worded = context.startswith(WORDED_CONTEXTS) and len(whisper_words.split()) >= 2
    if not ps.usable:
        if worded:
            # pocketsphinx heard nothing usable ("My shoulder hurts." against silence): Whisper's
            # words alone, read back before any grant they lead to.
            return alone(base, whisper_words)
        return replace(base, agreed=False)
    yes_ours = answers.yes_no(language.normalise(ps.text))
    yes_theirs = answers.yes_no(whisper_words) if whisper_words else None
    disagreed = replace(base, text="", confidence=0.0, reason="disagreed", agreed=False)
    if snapper is None:
        # Word for word (the rule before snapping; recognisers without a grammar): a yes or a
        # no only one recogniser heard, or two different objects, is not heard.
        if yes_ours != yes_theirs or (ours and theirs and ours != theirs):
            return disagreed
        return replace(base, agreed=True)
    if yes_theirs is None and yes_ours is not None and whisper_words:
        # Whisper's words hold no yes or no ("U.S." for a lone "yes"): the sentence of this
        # context nearest them by sound may. It counts only when it is near, no answer of the
        # other polarity is nearly as near, and it is pocketsphinx's polarity: both heard it.
        snap = snapper.snap(whisper_text, context, seed=ps.text)
        base = replace(base, whisper_snapped=snap.sentence)
        disagreed = replace(disagreed, whisper_snapped=snap.sentence)
        if snap.found and snap.clear and snap.polarity is yes_ours:
            yes_theirs = snap.polarity
            theirs = theirs or named_objects(snap.sentence, language)
    heard, ps_phones = snapper.phones(whisper_text), snapper.phones(ps.text)
    apart = phone_distance(heard, ps_phones) if heard else float("inf")
    near = bool(heard) and apart <= NEAR_RATIO * len(heard)
    if yes_ours != yes_theirs and not context.startswith("intended_use"):
        # A yes (or a no: "no allergies" grants too) only one recogniser heard is never taken
        # as heard. To a question answered in words ("No, I don't have any allergies." against
        # "nor wheat or it and any almond"), Whisper's words alone, read back before any grant;
        # to a "Did you say ...?" or a choice, not heard, and the question is asked again. (To
        # "what do you need it for?" a yes or a no is no answer, and "I can't sleep" or "I am a
        # ..." hold one: there the words decide.)
        if worded and (yes_theirs is not None or not near):
            return alone(base, whisper_words)
        return disagreed
    if ours != theirs and not (ours and not theirs and near):
        # Two different objects, or an object only one of them heard ("to cut out pictures"
        # heard as "pick up the ice bag"; pocketsphinx's object stands when Whisper's sounds
        # are near its sentence: "The pocket noise." for "the pocket knife"): not heard; to a
        # question answered in words, Whisper's far from pocketsphinx's, Whisper's alone (read
        # back before any grant, and a request in them is a faint one the gate confirms).
        return alone(base, whisper_words) if worded and not near else disagreed
    if yes_ours is not None and yes_ours == yes_theirs and not context.startswith("intended_use"):
        return replace(base, agreed=True)
    # An answer with no yes or no in it (who is here, what they are allergic to), or one to
    # "what is it for?": its words are what the dialogue reads, so they must be words both heard.
    said = snapper.accepts(whisper_text, context) if ours == theirs else ""
    if not said and ours == theirs and near:
        # Not a sentence of the context as they are ("To cut paper for my own work."), but
        # near pocketsphinx's: the sentence nearest Whisper's words by sound (no farther
        # from them than pocketsphinx's). Far from pocketsphinx's, no snap: one hearing of
        # garbage ("Forshamein") would snap to a sentence nobody said ("for the man").
        snap = snapper.snap(whisper_text, context, seed=ps.text)
        if snap.found and named_objects(snap.sentence, language) == theirs:
            to_ps = phone_distance(snapper.phones(snap.sentence), ps_phones)
            if between(snap.distance, to_ps, apart) or kept_words(snap.sentence, whisper_words) > kept_words(
                language.normalise(ps.text), whisper_words
            ):
                said = snap.sentence
    elif not said and ours == theirs:
        # Far from pocketsphinx's, but a sentence of the context but for a spelling ("Because
        # I cannot sleep." for "because i can't sleep", "my own work" for "me on work"): that
        # sentence, Whisper's alone (confirmed before any grant, as below). A spelling keeps
        # most of Whisper's words: "I'm a snake." is one phone from "i'm us neck", no spelling.
        snap = snapper.snap(whisper_text, context)
        if (
            snap.found
            and snap.distance <= SPELLING
            and 2 * kept_words(snap.sentence, whisper_words) > len(set(whisper_words.split()))
            and named_objects(snap.sentence, language) == theirs
        ):
            said = snap.sentence
    if said and answers.yes_no(language.normalise(said)) == yes_theirs:
        # Whisper's words as a sentence of the context: Whisper's spelling of what both
        # heard (it misreads unseen voices less often); when pocketsphinx heard a sentence
        # far from it, Whisper's alone, and below the gate's CONFIRM_BELOW, so that any grant
        # it leads to is confirmed first.
        return replace(
            base,
            text=said,
            confidence=ps.confidence if near else ONE_HEARING_CONFIDENCE,
            words=(),
            rival="",
            rival_margin=None,
            whisper_snapped=said,
            agreed=near,
        )
    if not near and worded:
        # To a question answered in words, pocketsphinx heard a sentence far from Whisper's
        # words and Whisper's are no sentence of the grammar ("My head is pounding.", "To fix
        # my teddy." against "hey these eat so eat eat", "so the baby"): the gate asks about
        # Whisper's reading rather than asking again, as it asks about one candidate object.
        return alone(base, whisper_words)
    if not near:
        return disagreed  # far apart, and Whisper's words are no sentence of the context
    return replace(base, agreed=True)


def alone(base: HeardTwice, whisper_words: str) -> HeardTwice:
    """Whisper's words as the answer, heard by Whisper alone: below the gate's CONFIRM_BELOW
    (``ONE_HEARING_CONFIDENCE``), so that a grant they lead to is read back with them ('Did
    you say the sewing needle, "to fix my teddy"?') and held until a yes both recognisers hear."""
    return replace(
        base,
        text=whisper_words,
        confidence=ONE_HEARING_CONFIDENCE,
        complete=True,
        reason=None,
        words=(),
        rival="",
        rival_margin=None,
        agreed=False,
    )


def lured(ps: Recognition, whisper_text: str, language: Language) -> bool:
    """Whether a request looks lured by Whisper's catalogue prompt: pocketsphinx heard a whole
    sentence that names no object, and Whisper's words (prompted, loops already read by
    :func:`whisper_words`) name one or more."""
    return ps.usable and not named_objects(ps.text, language) and bool(named_objects(whisper_text, language))


def between(to_whisper: float, to_pocketsphinx: float, apart: float) -> bool:
    """Whether a sentence this far from Whisper's words and from pocketsphinx's sentence lies
    between the two hearings (``apart``): as near both together as pocketsphinx's own sentence
    is (its distance to itself is 0)."""
    return to_whisper + to_pocketsphinx <= apart + 1e-9


def kept_words(sentence: str, whisper_words: str) -> int:
    """How many of Whisper's (normalised) words a sentence keeps, each counted once."""
    return len(set(sentence.split()) & set(whisper_words.split()))


class Hearing:
    """pocketsphinx, and Whisper beside it when it is available: one utterance, one answer.

    Duck-compatible with :class:`~assistant.voice.recogniser.Recogniser` where callers need it
    (``recognise``, ``prepare``, ``reset_adaptation``, ``stream``), so the bench and
    ``listen_turn`` take either. ``whisper=False`` never loads Whisper (pocketsphinx alone).
    """

    def __init__(
        self,
        recogniser: Recogniser,
        language: Language,
        *,
        whisper: WhisperRecogniser | bool | None = None,
        catalogue_names: list[str] | None = None,
        snap: bool = True,
    ) -> None:
        from dialogue.answers import Answers

        self.snap = snap
        """Whether Whisper's answers are snapped to the grammar (False: compared word for
        word, the rule before snapping; the spoken bench's ``--no-snap``)."""
        self.recogniser = recogniser
        self.language = language
        self.answers = Answers(language)
        self._whisper: WhisperRecogniser | None = None
        self._loaded = threading.Event()
        self._loaded.set()
        self.note = ""
        """One line saying which recognisers hear (and, without Whisper, why not)."""
        if whisper is None:
            # On when installed, unless ARBOR_WHISPER=0 (see hearing_note.whisper_wanted).
            whisper = whisper_wanted()
            if not whisper:
                self.note = OFF_NOTE
        if whisper is True:
            from .whisper import available

            ok, why = available()
            self.note = BOTH_NOTE if ok else why
            if ok:  # loaded (and its files' hashes checked) beside pocketsphinx's start-up
                self._loaded.clear()
                threading.Thread(target=self._load, name="arbor-whisper-load", daemon=True).start()
        elif whisper is False:
            self.note = self.note or "Whisper is off (not asked for): voice uses pocketsphinx alone."
        else:
            self._whisper = whisper
            self.note = BOTH_NOTE
        names = catalogue_names if catalogue_names is not None else sorted(language.catalogue.names())
        from .whisper import request_prompt

        self.prompt = request_prompt(names)
        self._whisper_lock = threading.Lock()
        self._snapper: Snapper | None = None
        self._snapper_lock = threading.Lock()

    @classmethod
    def for_language(cls, language: Language, household: Any = None, **kwargs: Any) -> Hearing:
        """pocketsphinx over the dialogue's grammar (and Whisper, when it is available)."""
        from .recogniser import Recogniser

        return cls(Recogniser.for_language(language, household), language, **kwargs)

    def _load(self) -> None:
        try:
            self._whisper, note = load_whisper()
            self.note = note
            if self._whisper is not None:
                self.snapper  # noqa: B018 - built now, beside the start-up, not on the first answer
        finally:
            self._loaded.set()

    @property
    def snapper(self) -> Snapper | None:
        """Whisper's answers snapped to pocketsphinx's grammar (None for a recogniser without
        a grammar and dictionary, such as the tests' fixed-word ones)."""
        with self._snapper_lock:
            if self._snapper is None:
                grammar = getattr(self.recogniser, "grammar", None)
                pronounce = getattr(self.recogniser, "pronunciations", None)
                if grammar is None or pronounce is None:
                    return None
                self._snapper = Snapper(grammar, pronounce, self.answers)
                self._snapper.prepare()
            return self._snapper

    @property
    def whisper(self) -> WhisperRecogniser | None:
        """Whisper, once loaded (waits for the load started at construction); None without it."""
        self._loaded.wait()
        return self._whisper

    @whisper.setter
    def whisper(self, value: WhisperRecogniser | None) -> None:
        self._loaded.wait()
        self._whisper = value

    @property
    def both(self) -> bool:
        """Whether Whisper hears too (or is still loading to)."""
        return not self._loaded.is_set() or self._whisper is not None

    def prepare(self, *args: Any, **kwargs: Any) -> None:
        """Build pocketsphinx's searches now (see :meth:`Recogniser.prepare`)."""
        self.recogniser.prepare(*args, **kwargs)

    def reset_adaptation(self) -> None:
        """Forget the voice heard so far (a new speaker)."""
        self.recogniser.reset_adaptation()

    def adaptation(self) -> tuple[Any, ...]:
        """pocketsphinx's adaptation to the voice (Whisper keeps none)."""
        return self.recogniser.adaptation()

    def restore_adaptation(self, state: tuple[Any, ...]) -> None:
        """Put back what :meth:`adaptation` gave."""
        self.recogniser.restore_adaptation(state)

    def stream(self, context: str = "any") -> HearingStream:
        """One utterance fed in pieces as it is spoken: pocketsphinx decodes each piece as it
        comes; Whisper, which hears whole utterances only, starts when it ends (``finish``)."""
        return HearingStream(self, context)

    def recognise(self, audio: Audio, context: str = "any") -> HeardTwice:
        """Hear one utterance with both recognisers at once, and combine (see module doc)."""
        return self.hear(audio, context, lambda: self.pocketsphinx(audio, context))

    def hear(self, audio: Audio, context: str, pocketsphinx: Callable[[], Recognition]) -> HeardTwice:
        """Whisper on its own thread over ``audio`` while ``pocketsphinx()`` hears it on this
        one (pocketsphinx holds the GIL; CTranslate2 lets go of it while it encodes and
        decodes, so the two overlap), then the two combined."""
        from .audio import is_silent

        start = time.perf_counter()
        whisper = None if is_silent(audio) else self.whisper  # silence never waits for Whisper
        if whisper is None:
            return combine(pocketsphinx(), None, self.language, self.answers, context=context)
        box: dict[str, Any] = {}
        prompt = self.prompt if context == REQUEST_CONTEXT else None
        computing = threading.Event()

        def run() -> None:
            try:
                box["text"], box["ms"] = self.transcribe(whisper, audio, prompt, computing)
            except Exception as exc:  # a failing Whisper is a missing one: never a grant
                box["error"] = exc
            finally:
                computing.set()

        thread = threading.Thread(target=run, name="arbor-whisper", daemon=True)
        thread.start()
        # pocketsphinx holds the GIL through its decode: start it once Whisper is inside
        # CTranslate2 (which does not need it), or the two run one after the other (0.98 s
        # together against 0.49 s and 0.47 s alone). Only the order waits on this, never
        # what is heard; the bound is for a Whisper that never gets there.
        computing.wait(timeout=WHISPER_START_WAIT_S)
        ps = pocketsphinx()
        thread.join()
        text = whisper_words(box.get("text", ""))
        ms = box.get("ms", 0.0)
        if "error" in box:
            # Whisper failed on this utterance: pocketsphinx alone would act on one hearing,
            # so a request or answer it cannot check is not acted on.
            text = ""
        elif prompt is not None and lured(ps, text, self.language):
            # pocketsphinx heard a sentence naming no object, Whisper (prompted with the
            # catalogue) an object: the prompt lures a greeting into an object ("hello there"
            # heard as "pillow,"). Whisper hears it again without the prompt; when it then
            # names no object either ("Hello there"), that is what is combined.
            try:
                plain, more = self.transcribe(whisper, audio, None)
            except Exception:  # as a failing first pass: the prompted words stand
                plain, more = "", 0.0
            plain, ms = whisper_words(plain), ms + more
            if plain and not named_objects(plain, self.language):
                text = plain
        result = combine(
            ps,
            text,
            self.language,
            self.answers,
            context=context,
            whisper_ms=ms,
            snapper=self.snapper if self.snap else None,
        )
        return replace(result, decode_ms=(time.perf_counter() - start) * 1000)

    def pocketsphinx(self, audio: Audio, context: str) -> Recognition:
        """pocketsphinx's hearing of one utterance (on the calling thread: it holds the GIL)."""
        return self.recogniser.recognise(audio, context)

    def transcribe(
        self,
        whisper: WhisperRecogniser,
        audio: Audio,
        prompt: str | None,
        computing: threading.Event | None = None,
    ) -> tuple[str, float]:
        """Whisper's words for one utterance, as it wrote them (a loop too: see
        :func:`whisper_words`), and its time in ms (on Whisper's thread: CTranslate2 lets go
        of the GIL while it encodes and decodes; ``computing`` is set once it has started to)."""
        with self._whisper_lock:
            heard = whisper.transcribe(audio, prompt=prompt, computing=computing)
        return heard.text, heard.elapsed_ms


def whisper_words(text: str) -> str:
    """Whisper's transcript as it is combined: a decoder loop is the phrase it repeats ("Never
    mind. Never mind. ..." -> "never mind"), or nothing when it is no one phrase repeated."""
    return loop_unit(text) if looped(text) else text


class HearingStream:
    """One utterance being heard as its audio arrives (see :meth:`Hearing.stream`)."""

    def __init__(self, hearing: Hearing, context: str) -> None:
        self.hearing = hearing
        self.context = context
        self._pocketsphinx = hearing.recogniser.stream(context)
        self._pcm: list[bytes] = []

    def feed(self, pcm: bytes, *, dither: bool = True) -> None:
        """Add 16 kHz mono 16-bit PCM: pocketsphinx decodes it now, Whisper keeps it."""
        self._pcm.append(pcm)
        self._pocketsphinx.feed(pcm, dither=dither)

    def finish(self, audio: Audio | None = None) -> HeardTwice:
        """The utterance has ended: Whisper hears it (``audio``, or what was fed) while
        pocketsphinx finishes, and the two are combined."""
        if audio is None:
            import numpy as np

            from .audio import Audio

            pcm = b"".join(self._pcm)
            audio = Audio(np.frombuffer(pcm[: len(pcm) // 2 * 2], dtype="<i2").astype(np.int16))
        whole = audio
        return self.hearing.hear(whole, self.context, lambda: self._pocketsphinx.finish(whole))

    def cancel(self) -> None:
        """Abandon the utterance."""
        self._pocketsphinx.cancel()


def load_whisper() -> tuple[WhisperRecogniser | None, str]:
    """Whisper, loaded and verified, and the one-line note; (None, why) when it cannot be."""
    from .whisper import WhisperError, WhisperRecogniser, available

    ok, why = available()
    if not ok:
        return None, why
    try:
        return WhisperRecogniser(), BOTH_NOTE
    except (WhisperError, OSError, RuntimeError, ValueError) as exc:
        return None, f"Whisper is off: {exc}. Voice uses pocketsphinx alone."


__all__ = [
    "REQUEST_CONTEXT",
    "HeardTwice",
    "Hearing",
    "HearingStream",
    "between",
    "combine",
    "kept_words",
    "load_whisper",
    "lured",
    "whisper_words",
]
