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
    if args.fleet is not None:
        return _fleet(args)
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
    p.add_argument(
        "--fleet",
        type=int,
        nargs="?",
        const=20,
        metavar="N",
        help="instead: N robots (arbor serve processes, default 20) on loopback, 500 turns each",
    )
    p.add_argument(
        "--turns", type=int, default=500, metavar="T", help="turns per robot with --fleet (default 500)"
    )
    p.add_argument(
        "--rate",
        type=float,
        metavar="R",
        help="with --fleet: each robot speaks at most R times a second (default: as fast as it replies)",
    )
    p.set_defaults(func=cmd_bench)


def _fleet(args: argparse.Namespace) -> int:
    """``arbor bench --fleet N``: the fleet benchmark (:mod:`assistant.bench.fleet`)."""
    from ..bench.fleet import run_fleet
    from ..errors import UsageError

    if args.fleet < 1 or args.turns < 1:
        raise UsageError("--fleet and --turns take a number from 1 up")
    err = console(stderr=True)
    if args.rate is not None and args.rate <= 0:
        raise UsageError("--rate takes a number of utterances a second above 0")
    report = run_fleet(
        args.fleet,
        50 if args.quick else args.turns,
        rate=args.rate,
        progress=None if args.json else err.print,
    )
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        console().print(
            f"{report['robots']} robots x {report['turns_per_robot']} turns"
            + (f" at {report['rate_per_robot']}/s each" if report["rate_per_robot"] else " (closed loop)")
            + f": {report['turns']} turns in "
            f"{report['wall_s']} s = {report['turns_per_s']} turns/s; utterance-to-reply latency median "
            f"{report['latency_ms_median']} ms, p99 {report['latency_ms_p99']} ms (target <= 20), max "
            f"{report['latency_ms_max']} ms (after each robot's first pass through the script: median "
            f"{report['steady_latency_ms_median']} ms, p99 {report['steady_latency_ms_p99']} ms); lost {report['lost']} (target 0); "
            f"CPU per turn {report['cpu_ms_per_turn_robots']} ms in the robots + "
            f"{report['cpu_ms_per_turn_driver']} ms in the router and drivers; {report['cpus']} CPUs, "
            f"load average {report['load_average_1m_before']} before the robots started, "
            f"{report['load_average_1m']} at the end"
        )
    return EXIT_OK
