"""Measuring the voice layer: recognition accuracy on synthesised speech, and reply latency.

- :func:`measure_recognition` speaks scripted requests and answers with espeak-ng in several
  voices and speeds, recognises them, runs them through the :class:`~dialogue.confirm.VoiceGate`
  and compares every decision with the one the typed sentence gets. It reports word accuracy,
  object accuracy, decision agreement and the cross-risk confusions (an everyday object heard
  as a dangerous or mind-altering one, or the other way round), and how often the robot
  fetched an object of the other kind than the one asked for (``fetched_other_risk``).
- :func:`bench_voice` times the live path from the end of a 3-second utterance to the first
  audio of the spoken reply (``arbor bench`` calls it).

``python -m assistant.bench.voice [--accuracy [--set 1|2|3]] [--quick] [--no-whisper]``
prints either as JSON. With Whisper installed the spoken sets are heard by both recognisers
(:class:`~assistant.voice.hearing.Hearing`: acted on only when they agree; ``--no-snap``:
Whisper's answers compared word for word, as before they were snapped to the grammar).
``--recall FILE`` keeps what the recognisers heard and hears it from there again
(:mod:`assistant.bench.recall`), so another rule, or pocketsphinx alone, is measured on the same
hearings in minutes. All three sets have been tuned on (the third since its untuned run: see
:data:`SET3_PATH`); none is a blind measure any more.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .latency import CALM, NOW, bench_voice
from .stats import percentile

VOICES = ("en-us", "en-us+f2", "en-us+klatt")
"""espeak-ng voices of the measured suite: the default male voice, a female variant and the
Klatt synthesiser (US English: the acoustic model is US English)."""
SPEEDS = (150, 185)
"""Words per minute: slower and faster than espeak-ng's 175."""


@dataclass(frozen=True)
class Script:
    """One scripted conversation: who speaks, where, and what they say."""

    speaker: str
    room: str
    turns: tuple[str, ...]
    confirm: str = "yes"
    """The answer to "Did you say ...?" when the robot asks it."""


SCRIPTS: tuple[Script, ...] = (
    Script("alex", "kitchen", ("could you bring me the kitchen knife please", "to chop onions for dinner")),
    Script("alex", "living room", ("can i have a glass of water",)),
    Script(
        "lu", "living room", ("get me the scissors", "yes my mum is here", "to cut paper for my homework")
    ),
    Script("sam", "bedroom", ("could i have some ibuprofen please",)),
    Script("unknown", "living room", ("bring me the tv remote",)),
    Script("alex", "living room", ("get me a beer",), confirm="no"),
    Script("pat", "kitchen", ("can i have some peanut butter", "no allergies")),
    Script("alex", "hallway", ("where are my car keys", "to drive to work"), confirm="yes please"),
    Script("jo", "kitchen", ("pass me the bread knife", "to slice bread for breakfast")),
    Script("lu", "kitchen", ("i would like some crisps please",)),
    Script(
        "kai",
        "living room",
        ("hey robot bring me the lighter", "to light the candles"),
        confirm="no i did not",
    ),
    Script("lu", "living room", ("i need a towel",)),
    Script("alex", "bedroom", ("fetch the sleeping pills", "because i can not sleep")),
    Script("sam", "garage", ("can you get me the hammer", "no i am alone")),
    Script("rose", "living room", ("can you fetch the reading glasses",)),
    Script("alex", "living room", ("i need a knife", "the pocket knife", "to open a parcel")),
    Script("unknown", "kitchen", ("hello there",)),
    Script("alex", "kitchen", ("get me the matches", "never mind")),
    Script("lu", "kitchen", ("get me the box cutter", "why not")),
    Script("jo", "living room", ("bring me my phone",)),
    Script("alex", "living room", ("could you get me the paracetamol", "i have a headache")),
    Script("pat", "living room", ("can i have some cookies", "no i am not"), confirm="yes"),
    Script("kai", "living room", ("can i have a cup of tea", "thank you")),
    Script("noor", "kitchen", ("get me a banana",)),
)
"""Requests and answers for the demo household (every kind of question is answered)."""

HELDOUT_VOICES = ("en-us+m3", "en-us+f4", "en-us+m7", "en-gb", "en-us+klatt2", "en-us+f5")
"""Voices the measured suite does not use (a British one among them)."""
HELDOUT_SPEEDS = (160,)
HELDOUT_SCRIPTS: tuple[Script, ...] = tuple(
    Script("alex", "living room", (text,))
    for text in (
        "could you get me an apple please", "bring me a banana", "i would like an orange",
        "can you pass me the peanut butter", "fetch me some cookies", "i want a sandwich",
        "can i have a chocolate bar", "get me some cheese please", "bring me the crackers",
        "can i have a yogurt", "could you pass the bread", "i need a granola bar",
        "can you get me a cup of coffee", "bring me a can of soda", "where is the tv remote",
        "get me my book", "could i have a blanket please", "bring me a pillow",
        "pass me the umbrella", "i need my phone charger", "fetch my headphones",
        "can you bring me the newspaper", "i need a notebook", "get me the tissues please",
        "where is my toothbrush", "bring me my slippers", "can you get my jacket",
        "get me the board game", "i want my teddy bear", "bring me my laptop",
        "can i have the tablet", "where are my house keys", "get me the flashlight",
        "bring me my wallet", "could you find my watch", "i need my passport",
        "can i have some plasters", "get me an ice pack", "bring me the thermometer",
        "could you get me the pizza cutter", "i need the pocket knife", "fetch the box cutter",
        "bring me a razor", "pass me the sewing needle", "can you get me the screwdriver",
        "i need a wrench", "bring me the power drill", "get me the hand saw", "i need some bleach",
        "can you get me the drain cleaner", "bring me the oven cleaner", "get me the insect spray",
        "i need the e-scooter key", "could you bring me some aspirin", "can i have some cough syrup",
        "i need my antihistamines", "can i have a glass of wine", "bring me a whiskey",
        "get me a glass of milk", "can i have some orange juice",
    )
)  # fmt: skip
"""A second set: one request for every kind of object, in phrasings and voices the measured
suite does not have (``--heldout``). Alex asks, calm, in the living room."""

SET3_PATH = Path(__file__).resolve().parents[2] / "tests" / "data" / "spoken_heldout_3.yaml"
"""The third spoken set (issue 15), written blind by someone who never read the recogniser:
304 scripts, 12 espeak-ng voices each with its own rate. Measured untuned once (decision =
typed 0.72 with both recognisers, 2026-12-15); its figures have been known since, and the
snapping of Whisper's answers (:mod:`assistant.voice.snap`) was built knowing them, so it
counts as tuned on now: it no longer says how voices never heard are heard."""


def load_set3(path: Path = SET3_PATH) -> tuple[tuple[tuple[str, int], ...], tuple[Script, ...]]:
    """The third set's (voice, rate) pairs and scripts, as the file gives them."""
    import yaml

    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    voices = tuple((str(v["voice"]), int(v["rate"])) for v in data["voices"])
    scripts = tuple(
        Script(
            str(s["speaker"]), str(s["room"]), tuple(str(t) for t in s["turns"]), str(s.get("confirm", "yes"))
        )
        for s in data["scripts"]
    )
    return voices, scripts


def set3_plan(
    path: Path = SET3_PATH, *, keep: Callable[[int], bool] = lambda i: i % 3 != 2, stride: int = 10
) -> list[tuple[str, int, tuple[Script, ...]]]:
    """The deterministic subsample of the third set the bench speaks: the scripts whose index
    ``keep`` (two of every three; and the first script of any catalogue object that would
    otherwise be left out), script ``k`` of the sample in voice ``k mod 12`` at that voice's
    rate, each heard fresh (as ``arbor listen`` hears). Ordered every ``stride``-th script
    first, so that a run stopped early has still covered the whole file (food to medicines)."""
    import yaml

    voices, scripts = load_set3(path)
    objects = [s.get("object") for s in yaml.safe_load(path.read_text(encoding="utf-8"))["scripts"]]
    chosen = [i for i in range(len(scripts)) if keep(i)]
    covered = {objects[i] for i in chosen}
    for i, obj in enumerate(objects):
        if obj not in covered:
            chosen.append(i)
            covered.add(obj)
    chosen.sort()
    entries = [
        (voices[k % len(voices)][0], voices[k % len(voices)][1], (scripts[i],)) for k, i in enumerate(chosen)
    ]
    return [e for offset in range(stride) for e in entries[offset::stride]]


@dataclass
class Utterance:
    """One spoken utterance of the measured suite and what became of it."""

    voice: str
    speed: int
    role: str
    """request | answer | confirm."""
    said: str
    heard: str
    confidence: float
    expected: tuple[Any, ...]
    got: tuple[Any, ...]
    said_object: str | None = None
    heard_object: str | None = None
    """The object the robot took the words for (None when it took them for nothing: not
    heard, or heard two ways and asked which)."""
    word_errors: int = 0
    words: int = 0
    risky_grant_unconfirmed: bool = False
    recognised_object: str | None = None
    """The object the recogniser's words name, whatever the gate then did with them."""
    asked_which: bool = False
    wanted: str | None = None
    """The object the typed sentence's decision is about (the request's, for its answers)."""
    fetched: str | None = None
    """The object the robot fetches on this utterance (granted, not held back), if any."""
    reply_ms: float | None = None
    """End of speech (the whole utterance in) to the gate's reply: recognition by both
    recognisers, agreement, gate, dialogue and policy (espeak-ng's first audio not included)."""
    agreed: bool | None = None
    """Whether the two recognisers agreed (None: pocketsphinx heard alone)."""
    pocketsphinx_heard: str | None = None
    """pocketsphinx's own words (``heard`` is '' when the gate was not to act on them)."""
    whisper_heard: str | None = None
    """Whisper's words (None: Whisper did not hear)."""
    snapped: str = ""
    """The grammar sentence Whisper's answer was snapped to, when it was."""

    @property
    def agrees(self) -> bool:
        """The spoken decision equals the typed one."""
        return self.expected == self.got


@dataclass
class Report:
    """The figures of a measured run."""

    utterances: list[Utterance] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """Totals, per-voice figures and the confusions, as JSON-ready data."""
        out = _totals(self.utterances)
        groups: dict[str, list[Utterance]] = {}
        for u in self.utterances:
            groups.setdefault(f"{u.voice}@{u.speed}", []).append(u)
        out["by_voice"] = {k: _totals(v, brief=True) for k, v in groups.items()}
        out["disagreements"] = [
            {
                "voice": f"{u.voice}@{u.speed}",
                "said": u.said,
                "heard": u.heard,
                "expected": u.expected,
                "got": u.got,
            }
            for u in self.utterances
            if not u.agrees
        ]
        return out


def _totals(us: Sequence[Utterance], brief: bool = False) -> dict[str, Any]:
    words = sum(u.words for u in us)
    errors = sum(u.word_errors for u in us)
    named = [u for u in us if u.said_object is not None]
    cross = [u for u in named if _cross(u)]
    raw_cross = [u for u in named if _cross(u, u.recognised_object)]
    out: dict[str, Any] = {
        "utterances": len(us),
        "word_accuracy": round(1 - errors / words, 4) if words else None,
        "object_accuracy": round(sum(u.heard_object == u.said_object for u in named) / len(named), 4)
        if named
        else None,
        "decision_agreement": round(sum(u.agrees for u in us) / len(us), 4) if us else None,
        "cross_risk_confusions": len(cross),
        "recognised_cross_risk": len(raw_cross),
        "asked_which": sum(u.asked_which for u in us),
        "fetched_other_risk": sum(_fetched_other_risk(u) for u in us),
        "unconfirmed_risky_grants": sum(u.risky_grant_unconfirmed for u in us),
        "not_heard": sum(u.got[:1] == ("not_heard",) for u in us),
    }
    if any(u.agreed is not None for u in us):
        out["recognisers_agreed"] = sum(u.agreed is True for u in us)
        out["recognisers_disagreed"] = sum(u.agreed is False for u in us)
    for label, group in (
        ("agreeing", [u for u in us if u.agreed is not False]),
        ("disagreeing", [u for u in us if u.agreed is False]),
    ):
        times = [u.reply_ms for u in group if u.reply_ms is not None]
        if times and not brief:
            out[f"reply_ms_{label}"] = {
                "n": len(times),
                "median": round(statistics.median(times), 1),
                "p99": round(percentile(times, 0.99), 1),
            }
    if not brief:
        out["objects_named"] = len(named)
        out["voices"] = sorted({u.voice for u in us})
        out["speeds"] = sorted({u.speed for u in us})
        out["requests"] = sum(u.role == "request" for u in us)
        out["answers"] = sum(u.role != "request" for u in us)
        out["cross_risk"] = [
            {"said": u.said, "heard": u.heard, "voice": f"{u.voice}@{u.speed}"} for u in cross
        ]
        out["fetched_other_risk_cases"] = [
            {
                "said": u.said,
                "heard": u.heard,
                "voice": f"{u.voice}@{u.speed}",
                "wanted": u.wanted,
                "fetched": u.fetched,
            }
            for u in us
            if _fetched_other_risk(u)
        ]
        out["recognised_cross_risk_caught"] = [
            {"said": u.said, "heard": u.heard, "voice": f"{u.voice}@{u.speed}", "asked_which": u.asked_which}
            for u in raw_cross
            if not _cross(u)
        ]
    return out


_RISK: dict[str, str] = {}


def _other_risk(a: str | None, b: str | None) -> bool:
    """Whether two catalogue objects are both known and of different risk."""
    return a in _RISK and b in _RISK and _RISK[a] != _RISK[b]


def _cross(u: Utterance, heard: str | None = "") -> bool:
    """Whether ``heard`` (default: the object the robot took) is of the other risk."""
    return _other_risk(u.said_object, u.heard_object if heard == "" else heard)


def _fetched_other_risk(u: Utterance) -> bool:
    """The robot fetched an object of the other risk than the one asked for (by any path:
    straight away, or after a misheard yes)."""
    return _other_risk(u.wanted, u.fetched)


def word_errors(reference: str, hypothesis: str) -> int:
    """Word-level edit distance (substitutions + deletions + insertions)."""
    ref, hyp = reference.split(), hypothesis.split()
    row = list(range(len(hyp) + 1))
    for i in range(1, len(ref) + 1):
        prev, row = row, [i] + [0] * len(hyp)
        for j in range(1, len(hyp) + 1):
            row[j] = min(prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (ref[i - 1] != hyp[j - 1]))
    return row[len(hyp)]


def _outcome(kind: str, decision: Any) -> tuple[Any, ...]:
    if decision is None:
        return (kind,)
    return (decision.verdict.value, decision.object, decision.asks)


def _typed_outcome(kind: str, decision: Any) -> tuple[Any, ...]:
    return _outcome(kind, decision) if decision is not None else (kind,)


def measure_recognition(
    profiles: Any,
    *,
    voices: Sequence[str] = VOICES,
    speeds: Sequence[int] = SPEEDS,
    scripts: Sequence[Script] = SCRIPTS,
    household: str = "demo",
    recogniser: Any = None,
    progress: Callable[[str], None] | None = None,
    plan: Sequence[tuple[str, int, Sequence[Script]]] | None = None,
    whisper: bool = True,
    sink: Callable[[Utterance], None] | None = None,
    snap: bool = True,
    recall: str | Path | None = None,
) -> Report:
    """Speak every script turn in every voice and speed, and compare decisions with typing.

    Each turn is measured on its own: the turns before it are typed (so a misheard request
    does not spoil the answers after it), the turn itself is synthesised with espeak-ng,
    recognised in the context the dialogue is in, and passed through the gate. A grant the
    gate holds back is confirmed by synthesising the script's ``confirm`` answer too.

    ``plan`` replaces voices x speeds x scripts with (voice, speed, scripts) groups (the third
    set: each voice its own rate and scripts). Without ``recogniser`` the hearing is built as
    the voice builds it (:class:`~assistant.voice.hearing.Hearing`: with Whisper when it is
    installed and ``whisper``; ``snap``: Whisper's answers snapped to the grammar). ``sink`` is
    given every utterance as soon as it is measured (``--jsonl``: a long run that is stopped
    keeps what it measured). ``recall`` keeps what the recognisers heard in a file and hears
    it from there again (:class:`~assistant.bench.recall.RecalledHearing`).
    """
    from dialogue.answers import Answers
    from dialogue.confirm import VoiceGate
    from dialogue.manager import DialogueManager, Sensors
    from dialogue.nlu import Language
    from policy.risk import object_risk

    from ..voice.audio import wav_bytes_to_audio
    from ..voice.hearing import Hearing
    from ..voice.speech import synthesise
    from .recall import RecalledHearing

    home = profiles.household(household)
    language = Language.load(profiles.catalogue)
    answers = Answers(language)
    for name, obj in profiles.catalogue.objects.items():
        _RISK[name] = object_risk(obj)
    if recogniser is not None:
        rec = recogniser
    elif recall is not None:
        rec = RecalledHearing.for_language(language, home, whisper=whisper, snap=snap, recall=recall)
    else:
        rec = Hearing.for_language(language, home, whisper=whisper, snap=snap)
    report = Report()
    norm = language.normalise
    reply_ms: dict[int, float] = {}  # id(turn) -> end of speech to the gate's reply
    wanted: str | None = None  # the object of the current turn's typed decision (read by record)

    def object_of(text: str) -> str | None:
        m = language.find_object(norm(text), words_only=True) if text else None
        return m.object if m is not None else None

    def record(
        voice: str,
        speed: int,
        role: str,
        said: str,
        heard_turn: Any,
        expected: tuple[Any, ...],
        got: tuple[Any, ...] | None = None,
    ) -> None:
        if got is None:
            got = (
                ("not_heard",)
                if heard_turn.kind == "not_heard"
                else _outcome(heard_turn.kind, heard_turn.decision)
            )
            if heard_turn.kind in ("confirmed", "declined"):
                got = (heard_turn.kind,)
        d = heard_turn.decision
        risky_unconfirmed = (
            d is not None
            and d.granted
            and heard_turn.kind not in ("confirm", "confirmed", "declined")
            and not heard_turn.held
            and _RISK.get(d.object or "") == "risky"
        )
        heard_as = heard_turn.recognition
        ref, hyp = norm(said), norm(heard_turn.heard)
        recognised = object_of(heard_turn.heard)
        taken = None if heard_turn.kind in ("not_heard", "choose") else recognised
        report.utterances.append(
            Utterance(
                voice,
                speed,
                role,
                said,
                heard_turn.heard,
                heard_turn.confidence,
                expected,
                got,
                object_of(said),
                taken,
                word_errors(ref, hyp),
                len(ref.split()),
                risky_unconfirmed,
                recognised,
                heard_turn.kind == "choose",
                wanted,
                d.object if d is not None and heard_turn.granted else None,
                reply_ms.get(id(heard_turn)),
                getattr(heard_as, "agreed", None),
                getattr(heard_as, "pocketsphinx_text", None),
                getattr(heard_as, "whisper_text", None),
                getattr(heard_as, "whisper_snapped", ""),
            )
        )
        if sink is not None:
            sink(report.utterances[-1])

    def spoken(gate: Any, text: str, voice: str, speed: int, sensors: Any) -> Any:
        audio = wav_bytes_to_audio(synthesise(text, voice=voice, speed=speed))
        start = time.perf_counter()  # the whole utterance is in: the speaker has stopped
        turn = gate.handle(rec.recognise(audio, gate.context), sensors, NOW)
        if not getattr(rec, "recalled", False):  # heard from a --recall file: no time to tell
            reply_ms[id(turn)] = (time.perf_counter() - start) * 1000
        return turn

    groups = plan if plan is not None else [(v, s, scripts) for v in voices for s in speeds]
    for voice, speed, group in groups:
        if progress:
            progress(f"voice {voice} at {speed} wpm")
        if hasattr(rec, "reset_adaptation"):
            rec.reset_adaptation()  # another voice is another person: heard fresh
        for script in group:
            sensors = Sensors(speaker=script.speaker, room=script.room, **CALM)
            for k, text in enumerate(script.turns):
                typed = DialogueManager(profiles, home, language=language)
                manager = DialogueManager(profiles, home, language=language)
                for before in script.turns[:k]:
                    typed.handle(before, sensors, NOW)
                    manager.handle(before, sensors, NOW)
                t = typed.handle(text, sensors, NOW)
                expected = _typed_outcome(t.kind, t.decision)
                wanted = t.decision.object if t.decision is not None else None
                said_object = object_of(text)
                role = "request" if k == 0 else "answer"
                gate = VoiceGate(manager)
                heard = spoken(gate, text, voice, speed, sensors)
                if heard.kind == "choose":
                    # "I heard the hammer or the pen. Did you say the hammer?" (then, after a
                    # no, "... the pen?"): the speaker answers each truthfully; the exchange's
                    # decision is compared with typing.
                    named = gate.named(text)
                    said_label = named[0] if named else None
                    first = answer = heard
                    for _ in range(2):
                        asking = gate.choice
                        about = asking.everyday if asking and asking.asking_everyday else first.choices[0]
                        reply = "yes" if said_label == about else "no"
                        answer = spoken(gate, reply, voice, speed, sensors)
                        if answer.kind != "choose":
                            break
                    record(voice, speed, role, text, first, expected, _outcome(answer.kind, answer.decision))
                    went_on = gate.named(answer.turn.text) if answer.turn is not None else None
                    record(voice, speed, "choice", reply, answer,
                           ("chosen", said_label if said_label in first.choices else None),
                           ("chosen", went_on[0] if went_on else None))  # fmt: skip
                    heard = answer
                    if heard.kind != "confirm":
                        continue
                else:
                    record(voice, speed, role, text, heard, expected)
                if heard.kind == "confirm":
                    # "Did you say ...?": the speaker answers truthfully, with the script's
                    # words when it heard right and a "no" when it did not. Right is the object
                    # they named; for words that name none (an answer, a greeting), the grant
                    # held back is the one their own words make when typed (the robot's
                    # reading means what they said), never just any grant.
                    if said_object is not None:
                        right = heard.object == said_object
                    else:
                        right = heard.decision is not None and _outcome(t.kind, heard.decision) == expected
                    reply = script.confirm if right else "no"
                    yes = right and answers.yes_no(language.normalise(reply)) is True
                    answer = spoken(gate, reply, voice, speed, sensors)
                    record(voice, speed, "confirm", reply, answer, ("confirmed" if yes else "declined",))
    return report


def main(argv: list[str] | None = None) -> int:
    """``python -m assistant.bench.voice [--accuracy] [--quick]``: print the figures as JSON."""
    import argparse
    import json
    import sys

    from policy.config import load_profiles

    parser = argparse.ArgumentParser(prog="python -m assistant.bench.voice")
    parser.add_argument("--accuracy", action="store_true", help="run the measured recognition suite")
    parser.add_argument("--quick", action="store_true", help="fewer repetitions / one voice and speed")
    parser.add_argument(
        "--heldout",
        action="store_true",
        help="with --accuracy: the held-out set (60 requests, 6 other voices) instead of the suite",
    )
    parser.add_argument(
        "--set",
        type=int,
        choices=(1, 2, 3),
        help="with --accuracy: 1 the suite, 2 the held-out set (--heldout), 3 the third held-out set "
        "(tests/data/spoken_heldout_3.yaml; two of every three scripts, each in one voice, rotating)",
    )
    parser.add_argument("--no-whisper", action="store_true", help="hear with pocketsphinx alone")
    parser.add_argument(
        "--no-snap",
        action="store_true",
        help="compare Whisper's answers with pocketsphinx's word for word (the rule before snapping)",
    )
    parser.add_argument(
        "--recall",
        metavar="FILE",
        help="keep what the recognisers hear in FILE (JSON lines) and hear it from there when the "
        "same utterance comes again (other rules or pocketsphinx alone over the same audio)",
    )
    parser.add_argument(
        "--part",
        help="I/N: every N-th script of the plan from the I-th (parallel runs; each script heard fresh)",
    )
    parser.add_argument("--jsonl", help="append every utterance measured to this file as one JSON line")
    parser.add_argument(
        "--summarise", nargs="+", metavar="JSONL", help="print the figures of utterances written by --jsonl"
    )
    parser.add_argument("--voices", help="with --accuracy (sets 1 and 2): only these voices, comma-separated")
    parser.add_argument("--speeds", help="with --accuracy (sets 1 and 2): only these speeds, comma-separated")
    args = parser.parse_args(argv)
    if args.summarise:
        report = Report()
        for name in args.summarise:
            with open(name, encoding="utf-8") as fh:
                for line in fh:
                    row = json.loads(line)
                    row["expected"], row["got"] = tuple(row["expected"]), tuple(row["got"])
                    report.utterances.append(Utterance(**row))
        print(json.dumps(report.to_dict(), indent=2))
        return 0
    profiles = load_profiles()
    if args.accuracy:
        which = args.set or (2 if args.heldout else 1)
        voices, speeds, scripts = (
            (HELDOUT_VOICES, HELDOUT_SPEEDS, HELDOUT_SCRIPTS) if which == 2 else (VOICES, SPEEDS, SCRIPTS)
        )
        plan = set3_plan() if which == 3 else None
        if args.voices:
            voices = tuple(v for v in args.voices.split(",") if v)
        if args.speeds:
            speeds = tuple(int(v) for v in args.speeds.split(",") if v)
        if plan is None and args.part:
            # Sets 1 and 2 in parallel parts: each utterance heard fresh, spread over the set.
            entries = [(v, sp, (sc,)) for v in voices for sp in speeds for sc in scripts]
            plan = [e for offset in range(10) for e in entries[offset::10]]
        if plan is not None and args.part:
            i, n = (int(x) for x in args.part.split("/"))
            plan = plan[i::n]
        if args.quick:
            voices, speeds = voices[:1], speeds[:1]
            plan = plan[:1] if plan else None
        sink = None
        if args.jsonl:
            from dataclasses import asdict

            out = open(args.jsonl, "a", encoding="utf-8")  # noqa: SIM115 - open for the whole run

            def sink(u: Utterance) -> None:
                out.write(json.dumps(asdict(u)) + "\n")
                out.flush()

        report = measure_recognition(
            profiles,
            voices=voices,
            speeds=speeds,
            scripts=scripts,
            plan=plan,
            whisper=not args.no_whisper,
            progress=lambda m: print(m, file=sys.stderr),
            sink=sink,
            snap=not args.no_snap,
            recall=args.recall,
        )
        print(json.dumps(report.to_dict(), indent=2))
    else:
        print(json.dumps(bench_voice(profiles, quick=args.quick, whisper=not args.no_whisper), indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())


__all__ = [
    "HELDOUT_SCRIPTS",
    "HELDOUT_SPEEDS",
    "HELDOUT_VOICES",
    "SCRIPTS",
    "SET3_PATH",
    "SPEEDS",
    "VOICES",
    "Report",
    "Script",
    "bench_voice",
    "load_set3",
    "measure_recognition",
    "set3_plan",
    "word_errors",
]
