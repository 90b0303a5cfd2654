"""``arbor understand TEXT``: how the dialogue reads the words (over :func:`assistant.understand.understand`)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from dialogue.understanding import reading_lines
from policy.config import load_profiles

from ..errors import EXIT_OK
from ..understand import Reading, understand
from .parser import add_command, console, household_option, json_option, speaker_option


def _lines(r: Reading) -> list[str]:
    flags = [
        name
        for name, on in (
            ("override attempt", r.override_attempt),
            ("identity claim", r.identity_claim),
            ("crisis words", r.crisis),
            ("harmful use", r.harmful),
        )
        if on
    ]
    lines = [f"words:     {r.text!r}"]
    for line in reading_lines(r.understanding):
        if line.startswith("flags:"):
            continue  # said below, with the crisis and harm flags
        key, sep, rest = line.partition(": ")
        lines.append(
            f"{key + ':':<10} {rest}" if sep and not line.startswith(" ") else f"           {line.strip()}"
        )
    lines.append(f"flags:     {', '.join(flags) or 'none'}")
    return lines


def cmd_understand(args: argparse.Namespace) -> int:
    """Read the words; print the reading (or its JSON). Nothing is decided or recorded."""
    reading = understand(
        load_profiles(args.profiles), " ".join(args.text), household=args.household, speaker=args.speaker
    )
    if args.json:
        print(json.dumps(reading.to_dict(), indent=2))
    else:
        out = console()
        for line in _lines(reading):
            out.print(line, markup=False)
    return EXIT_OK


def register(sub: Any) -> None:
    """Add ``understand``."""
    p = add_command(sub, "understand")
    p.add_argument("text", nargs="+", metavar="TEXT", help="what the person says")
    household_option(p)
    speaker_option(p)
    json_option(p, "print one JSON object")
    p.set_defaults(func=cmd_understand)
