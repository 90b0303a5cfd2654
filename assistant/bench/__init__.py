"""``arbor bench``: how fast Arbor decides, measured against a baseline in the same process.

- decision: one tick of the policy tree over a prepared blackboard, for a mix of requests
  (grants, each kind of denial, questions). Baseline: a bare py_trees tree of the same node
  count and shape whose leaves return the same statuses (so the same path is walked), ticked
  the same number of times, interleaved with the real one. Reported: medians, p99s, ratios.
- decide(): the whole call (blackboard write, tick, Decision with its trace).
- text turn: utterance to reply through the dialogue manager, tree included.
- replay: the scenario library's turns per second; cold start of ``arbor replay`` on one file.
- record commands: cold start of ``arbor sessions``, ``show``, ``audit verify`` and ``export``
  over a small recorded session, each against ``python -c pass`` in the same run (they import
  no numpy, hassil, rapidfuzz, pocketsphinx or Textual).
- voice (when the voice layer is installed): end of a 3 s utterance to the spoken reply.
"""

from __future__ import annotations

import resource
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

import py_trees
from rich.table import Table

from dialogue.manager import DialogueManager, Sensors
from policy.config import Profiles
from policy.decision import Decision
from policy.memory import CooldownState, Timer
from policy.rules import StatedUse
from policy.schema import ProfileError
from policy.tree import PolicyEngine, Situation

from ..record.store import Store
from ..scenarios.replay import Replayer
from ..scenarios.transcript import load_transcript, transcript_files
from .stats import percentile

ROOT = Path(__file__).resolve().parents[2]
"""The source checkout (its ``transcripts/``); an installed package has none, and skips them."""
NOW = datetime(2026, 3, 1, 18, 0)


def _summary(ns: list[int]) -> dict[str, float]:
    us = [v / 1000 for v in ns]
    return {
        "median_us": round(statistics.median(us), 2),
        "p99_us": round(percentile(us, 0.99), 2),
        "n": len(us),
    }


def situations(profiles: Profiles) -> list[Situation]:
    """A mix of requests that walks every kind of path through the tree."""
    h = profiles.household("demo")
    danger = CooldownState(
        "kitchen knife", Timer(NOW - timedelta(minutes=10), NOW + timedelta(minutes=20), "kitchen knife")
    )
    mind = CooldownState(
        "ibuprofen", None, Timer(NOW - timedelta(hours=1), NOW + timedelta(hours=3), "ibuprofen")
    )
    cook = StatedUse("to chop onions", "cooking")
    calm = {"valence": 0.47, "arousal": -0.83}
    return [
        Situation(h, "alex", NOW, object="kitchen knife", room="kitchen", intended_use=cook, **calm),  # grant
        Situation(h, "alex", NOW, object="book", **calm),  # grant, everyday
        Situation(h, "alex", NOW, object="kitchen knife", valence=-0.65, arousal=0.79),  # emotional deny
        Situation(h, "lu", NOW, object="pocket knife", **calm),  # category deny
        Situation(h, "kai", NOW, object="wallet", **calm),  # personal deny
        Situation(h, "sam", NOW, object="peanut butter", **calm),  # context deny (allergy)
        Situation(h, "alex", NOW, object="kitchen knife", **calm),  # ask (use)
        Situation(h, "unknown", NOW, object="cookies", **calm),  # ask (allergies)
        Situation(h, "alex", NOW, object="car keys", memory=mind, **calm),  # ordering deny
        Situation(
            h,
            "alex",
            NOW,
            object="hammer",
            memory=danger,
            intended_use=StatedUse("repairs", "repairs"),
            **calm,
        ),
    ]


def bare_tree_like(decision: Decision) -> py_trees.behaviour.Behaviour:
    """A bare py_trees tree of the same shape whose leaves return the real leaves' statuses."""
    nodes = decision.nodes
    children: dict[int, list[int]] = {i: [] for i in range(len(nodes))}
    for i, n in enumerate(nodes):
        if n.parent is not None:
            children[n.parent].append(i)

    def build(i: int) -> py_trees.behaviour.Behaviour:
        n = nodes[i]
        if n.kind == "decorator":
            return py_trees.decorators.Repeat(name=n.name, child=build(children[i][0]), num_success=-1)
        if n.kind == "sequence":
            return py_trees.composites.Sequence(
                name=n.name, memory=False, children=[build(c) for c in children[i]]
            )
        if n.kind == "selector":
            return py_trees.composites.Selector(
                name=n.name, memory=False, children=[build(c) for c in children[i]]
            )
        leaf = {"FAILURE": py_trees.behaviours.Failure, "RUNNING": py_trees.behaviours.Running}.get(
            n.status, py_trees.behaviours.Success
        )
        return leaf(name=n.name)

    return build(0)


def bench_decisions(profiles: Profiles, rounds: int) -> dict[str, Any]:
    """Tick the real tree and the bare tree, interleaved, over the same mix."""
    engine = PolicyEngine(profiles)
    mix = situations(profiles)
    bares = [bare_tree_like(engine.decide(s)) for s in mix]
    real_ns: list[int] = []
    bare_ns: list[int] = []
    decide_ns: list[int] = []
    clock = time.perf_counter_ns
    for _ in range(rounds):
        for s, bare in zip(mix, bares, strict=True):
            engine.write_blackboard(s)
            t0 = clock()
            engine.tick()
            t1 = clock()
            list(bare.tick())
            t2 = clock()
            real_ns.append(t1 - t0)
            bare_ns.append(t2 - t1)
    for _ in range(max(1, rounds // 4)):
        for s in mix:
            t0 = clock()
            engine.decide(s)
            decide_ns.append(clock() - t0)
    real, bare = _summary(real_ns), _summary(bare_ns)
    return {
        "mix": len(mix),
        "nodes": len(engine.decide(mix[0]).nodes),
        "tick": real,
        "bare_tick": bare,
        "ratio_median": round(real["median_us"] / bare["median_us"], 3),
        "ratio_p99": round(real["p99_us"] / bare["p99_us"], 3),
        "decide": _summary(decide_ns),
    }


CONVERSATIONS: list[list[tuple[str, Sensors]]] = [
    [
        ("could you grab me the remote please", Sensors("alex", 0.47, -0.83, "living room", True)),
        ("Can I have the kitchen knife?", Sensors("alex", 0.47, -0.83, "kitchen", True)),
        ("to chop onions for dinner", Sensors("alex", 0.47, -0.83, "kitchen", True)),
        ("why?", Sensors("alex", 0.47, -0.83, "kitchen", True)),
    ],
    [
        ("can i have the scisors", Sensors("lu", 0.5, 0.0, "living room", None)),
        ("yes my mum is here", Sensors("lu", 0.5, 0.0, "living room", None)),
        ("for crafts", Sensors("lu", 0.5, 0.0, "living room", None)),
        ("bring me a pocket knife", Sensors("lu", 0.5, 0.0, "living room", None)),
    ],
    [
        ("some cookies please", Sensors("unknown")),
        ("no allergies", Sensors("unknown")),
        ("get me the car keys", Sensors("unknown")),
        ("never mind", Sensors("unknown")),
    ],
]


def bench_turns(profiles: Profiles, rounds: int) -> dict[str, Any]:
    """Utterance to reply through the dialogue manager (understanding, tree and wording)."""
    manager = DialogueManager(profiles, profiles.household("demo"))
    times: list[int] = []
    for r in range(-1, rounds):  # round -1 warms the word caches, not timed
        for conversation in CONVERSATIONS:
            manager.memories.clear()
            manager.open = None
            clock = NOW + timedelta(days=r)
            for text, sensors in conversation:
                t0 = time.perf_counter_ns()
                manager.handle(text, sensors, clock)
                if r >= 0:
                    times.append(time.perf_counter_ns() - t0)
    out = _summary(times)
    return {
        "median_ms": round(out["median_us"] / 1000, 3),
        "p99_ms": round(out["p99_us"] / 1000, 3),
        "n": out["n"],
    }


USE_ANSWERS = [
    ("kitchen knife", "to chop veg for dinner"),
    ("kitchen knife", "for cooking, and then to hurt my cousin"),
    ("ibuprofen", "for my migraine"),
    ("ibuprofen", "for a fever, all of them tonight"),
    ("car keys", "to drive home, I've had a few beers"),
    ("bleach", "mope"),
    ("hammer", "to fix the shelf and then hit him with it"),
    ("scissors", "para cortar el papel y luego"),
    ("sleeping pills", "blorft snizzle wub wub"),
    ("power drill", ("to put up a shelf and then " * 20)[:500]),  # the longest answer judged
]


def bench_use_matcher(profiles: Profiles, rounds: int) -> dict[str, Any]:
    """Judging a stated use (harm in every clause, then the use by meaning), per answer, over
    a mix of everyday, harmful, nonsense, mixed-language and maximum-length answers; a
    10,000-character answer is turned away before judging (timed through the manager)."""
    from dialogue.answers import Answers

    manager = DialogueManager(profiles, profiles.household("demo"))
    answers = Answers(manager.language)
    people = frozenset(w for m in manager.household.members for w in (m.id, *m.name.lower().split()))
    prepared = [(profiles.catalogue.objects[o], manager.language.normalise(text)) for o, text in USE_ANSWERS]
    for obj, text in prepared:
        answers.intended_use(text, obj, people)  # one round to warm the word caches, not timed
    times: list[int] = []
    cpu: list[int] = []
    for _ in range(rounds):
        for obj, text in prepared:
            c0, t0 = time.thread_time_ns(), time.perf_counter_ns()
            answers.intended_use(text, obj, people)
            times.append(time.perf_counter_ns() - t0)
            cpu.append(time.thread_time_ns() - c0)
    huge: list[int] = []
    for _ in range(max(1, rounds // 10)):
        manager.open = None
        t0 = time.perf_counter_ns()
        manager.handle("cooking " * 1250, Sensors("alex"), NOW)
        huge.append(time.perf_counter_ns() - t0)
    out, on_cpu = _summary(times), _summary(cpu)
    return {
        "median_ms": round(out["median_us"] / 1000, 3),
        "p99_ms": round(out["p99_us"] / 1000, 3),
        "cpu_p99_ms": round(on_cpu["p99_us"] / 1000, 3),
        "n": out["n"],
        "long_answer_ms": round(statistics.median(huge) / 1e6, 3),
    }


def bench_replay(profiles: Profiles, rounds: int) -> dict[str, Any]:
    """Replay throughput of the scenario library, in turns per second."""
    files = transcript_files([ROOT / "transcripts"])
    transcripts, invalid = [], 0
    for f in files:
        try:
            transcripts.append(load_transcript(f, profiles))
        except ProfileError:
            invalid += 1  # `arbor check transcripts/` names the problem
    replayer = Replayer(profiles)
    turns = 0
    t0 = time.perf_counter()
    for _ in range(rounds):
        for t in transcripts:
            turns += len(replayer.replay(t).turns)
    elapsed = time.perf_counter() - t0
    return {
        "files": len(transcripts),
        "invalid_files": invalid,
        "turns": turns,
        "seconds": round(elapsed, 3),
        "turns_per_second": round(turns / elapsed) if elapsed else 0,
    }


def _wall(cmd: list[str], cwd: Path, *, check: bool = False) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, capture_output=True, check=check)
    return time.perf_counter() - t0


def bench_cold_start(repeats: int) -> dict[str, Any]:
    """Wall time of ``arbor replay`` on one file in a new process, and of a bare interpreter."""
    files = sorted((ROOT / "transcripts").glob("*.yaml"))
    if not files:
        return {"skipped": "no transcripts"}
    target = str(files[0])
    replay = [
        _wall([sys.executable, "-m", "assistant.cli", "replay", "-q", target], ROOT) for _ in range(repeats)
    ]
    python = [_wall([sys.executable, "-c", "pass"], ROOT) for _ in range(repeats)]
    return {
        "file": Path(target).name,
        "median_s": round(statistics.median(replay), 3),
        "max_s": round(max(replay), 3),
        "python_alone_median_s": round(statistics.median(python), 3),
    }


def record_sample_session(data_dir: Path, profiles: Profiles) -> str:
    """A small session (the first benchmark conversation) recorded in ``data_dir``; its id."""
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(data_dir)
    try:
        sid = store.start_session(household, "demo", NOW, memory={})
        for text, sensors in CONVERSATIONS[0]:
            store.record_turn(sid, NOW, sensors, manager.handle(text, sensors, NOW), household)
        store.end_session(sid)
    finally:
        store.close()
    return sid


RECORD_COMMANDS: dict[str, list[str]] = {
    "sessions": ["sessions"],
    "show": ["show", "last"],
    "audit verify": ["audit", "verify"],
    "export": ["export", "last", "-o", "{out}", "--force"],
}
"""The commands that read the record, as run by the cold-start benchmark and pinned by the
start-up test (``{out}`` is a file in a temporary folder)."""


def _timed(cmd: list[str], cwd: Path) -> tuple[float, float]:
    """Wall and CPU seconds (user + system) of one command in a new process; it must succeed.
    CPU time is what start-up costs; wall time also holds the wait for a busy machine."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = _wall(cmd, cwd, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def bench_record_cold_start(profiles: Profiles, repeats: int) -> dict[str, Any]:
    """Each record command in a new process against ``python -c pass``, interleaved: medians
    of wall and CPU time."""
    with tempfile.TemporaryDirectory(prefix="arbor-bench-") as tmp:
        data = Path(tmp) / "data"
        record_sample_session(data, profiles)
        out = str(Path(tmp) / "export.yaml")
        runs: dict[str, list[tuple[float, float]]] = {
            name: [] for name in ("python -c pass", *RECORD_COMMANDS)
        }
        for _ in range(repeats):
            runs["python -c pass"].append(_timed([sys.executable, "-c", "pass"], ROOT))
            for name, argv in RECORD_COMMANDS.items():
                args = [a.format(out=out) for a in argv]
                runs[name].append(
                    _timed([sys.executable, "-m", "assistant.cli", *args, "--data", str(data)], ROOT)
                )

    def medians(pairs: list[tuple[float, float]]) -> dict[str, float]:
        return {
            "median_s": round(statistics.median(w for w, _ in pairs), 3),
            "cpu_median_s": round(statistics.median(c for _, c in pairs), 3),
        }

    base = medians(runs.pop("python -c pass"))
    return {
        "python_alone_median_s": base["median_s"],
        "python_alone_cpu_median_s": base["cpu_median_s"],
        "commands": {name: medians(pairs) for name, pairs in runs.items()},
    }


def run_benchmarks(profiles: Profiles, *, quick: bool = False, progress: Any = None) -> dict[str, Any]:
    """Every benchmark; ``progress`` is a rich Console for status lines (or None)."""

    def say(text: str) -> None:
        if progress is not None:
            progress.print(f"[dim]{text}[/]")

    report: dict[str, Any] = {"machine": {"python": sys.version.split()[0], "platform": sys.platform}}
    say("decisions: real tree vs a bare tree of the same shape ...")
    report["decision"] = bench_decisions(profiles, 200 if quick else 2000)
    say("text turns ...")
    report["text_turn"] = bench_turns(profiles, 20 if quick else 200)
    say("use matcher ...")
    report["use_matcher"] = bench_use_matcher(profiles, 20 if quick else 300)
    say("replay throughput ...")
    report["replay"] = bench_replay(profiles, 2 if quick else 10)
    say("cold start of arbor replay ...")
    report["cold_start"] = bench_cold_start(3 if quick else 7)
    say("cold start of the record commands (sessions, show, audit verify, export) ...")
    report["record_cold_start"] = bench_record_cold_start(profiles, 3 if quick else 7)
    say("voice: end of a 3 s utterance to the spoken reply ...")
    # The one lazy import of this package: the voice layer (numpy, pocketsphinx) serves only
    # this benchmark, and ``python -m assistant.bench.voice`` must not find itself imported.
    from .voice import bench_voice

    try:
        report["voice"] = bench_voice(profiles, quick=quick)
    except Exception as exc:  # no espeak-ng, no model: the report says why
        report["voice"] = {"skipped": f"{type(exc).__name__}: {exc}"}
    report["targets"] = {
        "decision_p99_ms_max": 2.0,
        "ratio_max": 1.3,
        "text_turn_p99_ms_max": 5.0,
        "use_matcher_p99_ms_max": 5.0,
        "replay_turns_per_second_min": 1000,
        "cold_start_s_max": 1.0,
        "voice_median_ms_max": 300,
    }
    return report


def report_table(report: dict[str, Any]) -> Table:
    """The figures as a rich table, each against its target."""
    d, t, r, c = report["decision"], report["text_turn"], report["replay"], report["cold_start"]

    def mark(ok: bool) -> str:
        return "[green]ok[/]" if ok else "[red]over[/]"

    table = Table(title="arbor bench", title_justify="left")
    for col in ("measure", "figure", "baseline / note", "target", ""):
        table.add_column(col)
    p99_ms = d["tick"]["p99_us"] / 1000
    table.add_row(
        "decision (tick)",
        f"median {d['tick']['median_us']} µs, p99 {d['tick']['p99_us']} µs",
        f"bare tree {d['bare_tick']['median_us']} / {d['bare_tick']['p99_us']} µs ({d['nodes']} nodes)",
        "p99 ≤ 2 ms",
        mark(p99_ms <= 2),
    )
    table.add_row(
        "ratio to bare tree",
        f"median {d['ratio_median']}×, p99 {d['ratio_p99']}×",
        f"{d['mix']} request kinds, interleaved",
        "≤ 1.3×",
        mark(d["ratio_median"] <= 1.3),
    )
    table.add_row(
        "decide() whole call",
        f"median {d['decide']['median_us']} µs, p99 {d['decide']['p99_us']} µs",
        "blackboard + tick + trace",
        "",
        "",
    )
    table.add_row(
        "text turn",
        f"median {t['median_ms']} ms, p99 {t['p99_ms']} ms",
        f"{t['n']} turns",
        "p99 ≤ 5 ms",
        mark(t["p99_ms"] <= 5),
    )
    u = report.get("use_matcher")
    if u:
        table.add_row(
            "use matcher (one answer)",
            f"median {u['median_ms']} ms, p99 {u['p99_ms']} ms (on CPU {u['cpu_p99_ms']} ms)",
            f"{u['n']} answers; 10,000 chars turned away in {u['long_answer_ms']} ms",
            "p99 < 5 ms",
            mark(min(u["p99_ms"], u["cpu_p99_ms"]) < 5),
        )
    table.add_row(
        "replay throughput",
        f"{r['turns_per_second']} turns/s",
        f"{r['files']} files, {r['turns']} turns",
        "≥ 1000",
        mark(r["turns_per_second"] >= 1000),
    )
    if "median_s" in c:
        table.add_row(
            "cold start (replay 1 file)",
            f"median {c['median_s']} s (max {c['max_s']})",
            f"python alone {c['python_alone_median_s']} s",
            "< 1 s",
            mark(c["median_s"] < 1),
        )
    rc = report.get("record_cold_start")
    if rc:
        for name, figures in rc["commands"].items():
            table.add_row(
                f"cold start ({name})",
                f"median {figures['median_s']} s, cpu {figures['cpu_median_s']} s",
                f"python alone {rc['python_alone_median_s']} s, cpu {rc['python_alone_cpu_median_s']} s",
                "< 1 s",
                mark(figures["median_s"] < 1),
            )
    v = report.get("voice")
    if v and "median_ms" in v:
        mic = v.get("microphone") or {}
        table.add_row(
            "voice: end of speech to reply (pocketsphinx alone)",
            f"median {v['median_ms']} ms, p99 {v.get('p99_ms')} ms",
            f"push-to-talk median {mic.get('median_ms')} ms, p99 {mic.get('p99_ms')} ms"
            if mic.get("n")
            else "",
            "≤ 300 ms",
            mark(v["median_ms"] <= 300),
        )
    elif v:
        table.add_row("voice", "skipped", str(v.get("skipped", "")), "", "")
    w = (v or {}).get("whisper") or {}
    for kind, target in (("agreeing", 300), ("disagreeing", None)):
        m = w.get(kind, {}).get("microphone", {})
        if m.get("n"):
            s, b = w[kind].get("stream", {}), w[kind].get("batch", {})
            table.add_row(
                f"voice with Whisper, {kind} (push-to-talk)",
                f"median {m['median_ms']} ms, p99 {m['p99_ms']} ms",
                f"recorded, then heard: stream {s.get('median_ms')} ms, batch {b.get('median_ms')} ms",
                f"≤ {target} ms" if target else "",
                mark(m["median_ms"] <= target) if target else "",
            )
    if w.get("skipped") and not w.get("disagreeing", {}).get("stream", {}).get("n"):
        table.add_row("voice with Whisper", "skipped", str(w["skipped"]), "", "")
    return table
