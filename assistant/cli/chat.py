"""``arbor chat``: the Textual chat over a record checked first (over :mod:`assistant.chat`).

Its own command module, so the other record commands never import Textual.
"""

from __future__ import annotations

import argparse
from datetime import datetime
from pathlib import Path
from typing import Any

from policy.config import load_profiles

from ..chat import ChatApp, open_checked_record
from ..errors import EXIT_OK, UsageError
from ..sensors import parse_time
from .parser import add_command, household_option, parsed_option
from .records import data_option, store_errors


@store_errors
def cmd_chat(args: argparse.Namespace) -> int:
    """arbor chat [--household NAME|PATH] [--data DIR] [--voice] [--start TIME] [--new-record]."""
    profiles = load_profiles(args.profiles)
    ref: Any = args.household
    household = profiles.household(ref)
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") or path.exists():
        ref = str(path.resolve())  # so a saved transcript finds the household from anywhere
    start = parsed_option("--start", parse_time, args.start)
    if start is None:
        start = datetime.now().replace(second=0, microsecond=0)
    elif start.tzinfo is not None:
        raise UsageError(f"--start takes a local time without a time zone, not {args.start!r}")
    opened = open_checked_record(args.data, household, start, new_record=args.new_record)
    if isinstance(opened, int):
        return opened
    store, memories, start, notes = opened
    app = ChatApp(profiles, household, ref, store, start, voice=args.voice, memories=memories, notes=notes)
    app.run()
    app.finish_session()
    for note in app.exit_notes:
        print(note)
    store.close()
    return EXIT_OK


def register(sub: Any) -> None:
    """Add ``chat``."""
    p = add_command(sub, "chat")
    household_option(p)
    data_option(p)
    p.add_argument("--voice", action="store_true", help="speak every reply (espeak-ng)")
    p.add_argument(
        "--start",
        metavar="TIME",
        help="the simulated clock's start (ISO time; default now; never before the record's last clock)",
    )
    p.add_argument(
        "--new-record",
        action="store_true",
        help="start a new record when the old one is broken: the old one is moved aside (never "
        "deleted), and the cool-downs and clock it still shows carry over",
    )
    p.set_defaults(func=cmd_chat)


__all__ = ["cmd_chat", "register"]
