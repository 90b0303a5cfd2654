"""The record's hot path, measured: ``python -m assistant.record.bench [--turns N] [--sync MODE] [--json]``.

Times :meth:`Store.record_turn` (the turn, its decision, their chain entries, the memory cache
and the head file written before and after the commit, in one transaction) against a baseline
in the same process and on the same disk: the bare cost of one SQLite commit of the same turn
row (WAL, the same ``synchronous`` setting as the store: ``NORMAL`` for ``--sync normal``, the
default, ``FULL`` for ``--sync full``), interleaved turn by turn so both see the same machine.
Also times ``verify()`` over the record written (what every chat start runs). Medians, p99s
and the ratio of the medians are printed, with the machine's load average (it is shared).
"""

from __future__ import annotations

import argparse
import json
import os
import sqlite3
import statistics
import tempfile
import time
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

from dialogue.manager import DialogueManager, Sensors
from policy.config import load_profiles

from .store import SYNC_MODES, Store


def _p99(values: list[float]) -> float:
    return statistics.quantiles(values, n=100, method="inclusive")[98]


def run(turns: int = 200, directory: str | Path | None = None, sync: str = "normal") -> dict[str, Any]:
    """Figures in milliseconds: record_turn, the bare commit, their ratio, and verify."""
    profiles = load_profiles()
    household = profiles.household("demo")
    sensors = Sensors("alex", 0.47, -0.83, "kitchen", True, "calm")
    texts = [
        "Can I have the kitchen knife?",
        "To chop onions",
        "a beer please",
        "why?",
        "some cookies please",
    ]
    with tempfile.TemporaryDirectory(dir=directory) as tmp:
        store = Store(Path(tmp) / "record.db", sync=sync)
        bare = sqlite3.connect(Path(tmp) / "bare.db", isolation_level=None)
        bare.execute("PRAGMA journal_mode=WAL")
        bare.execute(f"PRAGMA synchronous={sync.upper()}")
        bare.execute(
            "create table turns (id integer primary key, clock text, text text, reply text, trace text)"
        )
        manager = DialogueManager(profiles, household)
        start = datetime(2026, 3, 1, 18)
        sid = store.start_session(household, "demo", start, memory={})
        record_ms, bare_ms = [], []
        for i in range(turns):
            clock = start + timedelta(minutes=i)
            turn = manager.handle(texts[i % len(texts)], sensors, clock)
            trace = json.dumps(turn.decision.to_dict()) if turn.decision else None
            t0 = time.perf_counter()
            bare.execute("BEGIN IMMEDIATE")
            bare.execute(
                "insert into turns (clock, text, reply, trace) values (?, ?, ?, ?)",
                [clock.isoformat(), turn.text, turn.reply, trace],
            )
            bare.execute("COMMIT")
            t1 = time.perf_counter()
            store.record_turn(sid, clock, sensors, turn, household)
            t2 = time.perf_counter()
            bare_ms.append((t1 - t0) * 1e3)
            record_ms.append((t2 - t1) * 1e3)
        verify_ms = []
        for _ in range(5):
            t0 = time.perf_counter()
            report = store.verify()
            verify_ms.append((time.perf_counter() - t0) * 1e3)
        assert report.ok, report.problems
        rows = report.checked
        store.close()
        bare.close()
    record, baseline = statistics.median(record_ms), statistics.median(bare_ms)
    return {
        "sync": sync,
        "turns": turns,
        "record_turn_ms": round(record, 3),
        "record_turn_ms_p99": round(_p99(record_ms), 3),
        "bare_commit_ms": round(baseline, 3),
        "bare_commit_ms_p99": round(_p99(bare_ms), 3),
        "ratio": round(record / baseline, 2),
        "verify_ms": round(statistics.median(verify_ms), 1),
        "verify_rows": rows,
        "load_average_1m": round(os.getloadavg()[0], 2),
    }


def main(argv: list[str] | None = None) -> int:
    """Print the figures."""
    parser = argparse.ArgumentParser(prog="python -m assistant.record.bench", description=__doc__)
    parser.add_argument("--turns", type=int, default=200, help="turns to record (default 200)")
    parser.add_argument("--dir", metavar="DIR", help="where to write (default: the temp dir)")
    parser.add_argument(
        "--sync", choices=(*SYNC_MODES, "both"), default="both", help="the store's ARBOR_SYNC (default: both)"
    )
    parser.add_argument("--json", action="store_true", help="print JSON lines, one per mode")
    args = parser.parse_args(argv)
    for mode in SYNC_MODES if args.sync == "both" else (args.sync,):
        figures = run(args.turns, args.dir, mode)
        if args.json:
            print(json.dumps(figures), flush=True)
        else:
            print(
                f"sync={mode}: record_turn median {figures['record_turn_ms']} ms "
                f"(p99 {figures['record_turn_ms_p99']}) against a bare commit of "
                f"{figures['bare_commit_ms']} ms (p99 {figures['bare_commit_ms_p99']}): "
                f"x{figures['ratio']}; verify of {figures['verify_rows']} rows median "
                f"{figures['verify_ms']} ms; load average {figures['load_average_1m']}",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
