"""``arbor replay PATH... [--json]``: replay transcripts (over :func:`assistant.scenarios.replay.replay_paths`)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from policy.config import load_profiles

from ..errors import EXIT_FAILED, EXIT_INVALID, EXIT_OK
from ..render import replay_table
from ..scenarios.replay import replay_paths
from .parser import add_command, console, json_option


def cmd_replay(args: argparse.Namespace) -> int:
    """Replay; exit 1 when an expectation fails, 2 when a file is invalid."""
    run = replay_paths(args.paths, load_profiles(args.profiles))
    err = console(stderr=True)
    for exc in run.invalid:
        err.print(f"error: {exc}", style="red", markup=False)
    if args.json:
        for r in run.results:
            print(json.dumps(r.to_dict()))
    else:
        out = console()
        for r in run.results:
            if not args.quiet or not r.passed:
                out.print(replay_table(r))
        out.print(f"{run.passed} passed, {run.failed} failed", markup=False)
    if run.invalid:
        return EXIT_INVALID
    return EXIT_OK if run.failed == 0 else EXIT_FAILED


def register(sub: Any) -> None:
    """Add ``replay``."""
    p = add_command(sub, "replay")
    p.add_argument("paths", nargs="+", metavar="PATH", help="transcript files or folders")
    json_option(p, "one JSON object per transcript")
    p.add_argument("-q", "--quiet", action="store_true", help="show tables only for failing transcripts")
    p.set_defaults(func=cmd_replay)
