"""``arbor check PATH... [--json]``: validate data files (over :func:`assistant.check.check_paths`)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from policy.config import load_profiles

from ..check import check_paths
from ..errors import EXIT_INVALID, EXIT_OK
from .parser import add_command, console, json_option


def cmd_check(args: argparse.Namespace) -> int:
    """Validate every file; exit 2 when one is invalid (an invalid file is unreadable input) (each error names file, line and key)."""
    run = check_paths(args.paths, load_profiles(args.profiles))
    if args.json:
        print(json.dumps(run.to_dict(), indent=2))
    else:
        out, err = console(), console(stderr=True)
        for f in run.files:
            if f.ok:
                out.print(f.summary, markup=False)
            else:
                err.print(f"error: {f.error}", style="red", markup=False)
    return EXIT_OK if run.ok else EXIT_INVALID


def register(sub: Any) -> None:
    """Add ``check``."""
    p = add_command(sub, "check")
    p.add_argument("paths", nargs="+", metavar="PATH", help="files or folders of *.yaml")
    json_option(p, "one JSON object: every file, valid or not, with its error")
    p.set_defaults(func=cmd_check)
