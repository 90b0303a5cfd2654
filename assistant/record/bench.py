"""The record's hot path, measured: ``python -m assistant.record.bench [--turns N] [--json]``.

Times :meth:`Store.record_turn` (the turn, its decision, their chain entries, the memory cache
and the head file, in one transaction) against a baseline in the same process and on the same
disk: the bare cost of one durable SQLite commit of the same turn row (WAL, ``synchronous=FULL``),
interleaved turn by turn so both see the same machine. Also times ``verify()`` over the record
written (what every chat start runs). Medians and the ratio are printed.
"""

from __future__ import annotations

import argparse
import json
import sqlite3
import statistics
import tempfile
import time
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

from dialogue.manager import DialogueManager, Sensors
from policy.config import load_profiles

from .store import Store


def run(turns: int = 200, directory: str | Path | None = None) -> dict[str, Any]:
    """Medians in milliseconds: record_turn, the bare commit, their ratio, and verify."""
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
        store = Store.open(Path(tmp) / "record")
        bare = sqlite3.connect(Path(tmp) / "bare.db", isolation_level=None)
        bare.execute("PRAGMA journal_mode=WAL")
        bare.execute("PRAGMA synchronous=FULL")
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
        assert report.ok
        rows = report.checked
        store.close()
        bare.close()
    record, baseline = statistics.median(record_ms), statistics.median(bare_ms)
    return {
        "turns": turns,
        "record_turn_ms": round(record, 2),
        "bare_commit_ms": round(baseline, 2),
        "ratio": round(record / baseline, 2),
        "verify_ms": round(statistics.median(verify_ms), 1),
        "verify_rows": rows,
    }


def main(argv: list[str] | None = None) -> int:
    """Print the figures."""
    parser = argparse.ArgumentParser(prog="python -m assistant.record.bench", description=__doc__)
    parser.add_argument("--turns", type=int, default=200, help="turns to record (default 200)")
    parser.add_argument("--dir", metavar="DIR", help="where to write (default: the temp dir)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    figures = run(args.turns, args.dir)
    if args.json:
        print(json.dumps(figures))
    else:
        print(
            f"record_turn median {figures['record_turn_ms']} ms against a bare durable commit of "
            f"{figures['bare_commit_ms']} ms (x{figures['ratio']}); verify of {figures['verify_rows']} "
            f"rows median {figures['verify_ms']} ms"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
