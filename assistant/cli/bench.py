"""``arbor bench [--json] [--quick]``: the project's benchmark (over :func:`assistant.bench.run_benchmarks`)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from policy.config import load_profiles

from ..bench import report_table, run_benchmarks
from ..errors import EXIT_OK
from .parser import add_command, console, json_option


def cmd_bench(args: argparse.Namespace) -> int:
    """Run every benchmark; print the figures against their targets (or the JSON report)."""
    report = run_benchmarks(
        load_profiles(args.profiles), quick=args.quick, progress=None if args.json else console(stderr=True)
    )
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        console().print(report_table(report))
    return EXIT_OK


def register(sub: Any) -> None:
    """Add ``bench``."""
    p = add_command(sub, "bench")
    json_option(p, "machine-readable figures")
    p.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run)")
    p.set_defaults(func=cmd_bench)
