"""The ``arbor`` argument parser: commands by name, shared options, "did you mean ...?".

Every command's ``--help`` ends with the exit codes (one sentence, from
:mod:`assistant.errors`). A mistyped command or option is answered with the closest one:
``arbor shwo`` -> "did you mean 'show'?" (Python 3.11's argparse does not do this).
"""

from __future__ import annotations

import argparse
import difflib
import re
import sys
from collections.abc import Callable, Sequence
from typing import Any, NoReturn, TypeVar

from rich.console import Console

from ..errors import EXIT_CODES_TEXT, EXIT_INVALID, UsageError

T = TypeVar("T")

COMMANDS: dict[str, tuple[str, str]] = {
    "check": ("check", "validate profile and transcript files"),
    "decide": ("decide", "what would the robot do if ...? (one decision, no dialogue)"),
    "understand": ("understand", "how the dialogue reads some words (intent, object), without deciding"),
    "replay": ("replay", "replay transcripts and check their expectations"),
    "bench": ("bench", "measure decisions, text turns, replay throughput and cold start"),
    "chat": ("chat", "chat with the robot in the terminal (Textual app)"),
    "sessions": ("records", "list the stored sessions"),
    "show": ("records", "show one stored session turn by turn"),
    "export": ("records", "write a stored session as a replayable transcript"),
    "audit": ("records", "check the record's hash chain and its published heads"),
    "bag": ("records", "build a ROS 2 bag of a stored session"),
    "explain": ("records", "a report of a session a family can read and a reviewer can check"),
    "admin": ("admin", "admin actions on a household file, confirmed with your PIN"),
    "say": ("voice", "speak text with espeak-ng (to a WAV file with -o)"),
    "listen": ("voice", "one spoken turn from a WAV file: what was heard, and the decision"),
    "serve": ("serve", "run the robot's decision layer as a ROS 2 node over Zenoh (rmw_zenoh's wire format)"),
    "watch": ("serve", "watch a fleet of served robots: who is up, their decisions, alerts first"),
    "pin": (
        "",
        "hash a PIN for a household file (asked without echo, or one line on standard input; salted)",
    ),
}
"""Every command: the ``assistant.cli`` module that adds it (``register(sub)``) and its help.
Only the module of the command being run is imported, so ``arbor sessions`` does not pay for
the dialogue, and ``arbor --help`` for nothing."""

_INVALID_CHOICE = re.compile(r"invalid choice: '(?P<word>[^']*)' \(choose from (?P<choices>.*)\)")


def closest_word(word: str, choices: Sequence[str]) -> str | None:
    """The choice a mistyped word most likely meant, or None when none is near."""
    near = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return near[0] if near else None


class ArborParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors suggest the closest command or option, and whose help
    ends with the exit codes."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("epilog", EXIT_CODES_TEXT)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        """Print usage, the error and "did you mean ...?"; exit 2."""
        found = _INVALID_CHOICE.search(message)
        if found:
            near = closest_word(found["word"], re.findall(r"'([^']*)'", found["choices"]))
            if near:
                message = f"{message}; did you mean '{near}'?"
        self.print_usage(sys.stderr)
        self.exit(EXIT_INVALID, f"{self.prog}: error: {message}\n")

    def parse_args(self, args: Sequence[str] | None = None, namespace: Any = None) -> argparse.Namespace:  # type: ignore[override]
        """Parse; an unknown option is named with the closest option of its command."""
        parsed, extras = self.parse_known_args(args, namespace)
        if extras:
            options = self._options_of(getattr(parsed, "command", None))
            hints = [f"'{near}'" for w in extras if w.startswith("-") if (near := closest_word(w, options))]
            message = f"unrecognized arguments: {' '.join(extras)}"
            if hints:
                message += f"; did you mean {' or '.join(hints)}?"
            self._parser_of(getattr(parsed, "command", None)).error(message)
        return parsed

    def _parser_of(self, command: str | None) -> argparse.ArgumentParser:
        for action in self._actions:
            if isinstance(action, argparse._SubParsersAction) and command in action.choices:
                return action.choices[command]
        return self

    def _options_of(self, command: str | None) -> list[str]:
        parser = self._parser_of(command)
        return [o for a in parser._actions for o in a.option_strings]


def add_command(sub: Any, name: str) -> argparse.ArgumentParser:
    """The sub-parser of one command, with its help from :data:`COMMANDS`."""
    return sub.add_parser(name, help=COMMANDS[name][1], description=COMMANDS[name][1])


def household_option(p: argparse.ArgumentParser) -> None:
    """``--household NAME|PATH`` (default demo)."""
    p.add_argument(
        "--household", default="demo", metavar="NAME|PATH", help="household profile (default: demo)"
    )


def speaker_option(p: argparse.ArgumentParser) -> None:
    """``--speaker ID`` (default unknown)."""
    p.add_argument("--speaker", default="unknown", metavar="ID", help="member id, or unknown (default)")


def json_option(p: argparse.ArgumentParser, help: str = "print JSON instead of tables") -> None:
    """``--json``."""
    p.add_argument("--json", action="store_true", help=help)


def parsed_option(flag: str, parse: Callable[[str], T], value: str | None) -> T | None:
    """``value`` read by ``parse`` (one of :mod:`assistant.sensors`, ``parse_duration``), None when
    not given; a bad value is a usage error naming the flag."""
    if value is None:
        return None
    try:
        return parse(value)
    except ValueError as exc:  # InputError is a ValueError, as parse_duration raises
        raise UsageError(f"{flag}: {exc}") from exc


def console(stderr: bool = False, *, soft_wrap: bool | None = None) -> Console:
    """The terminal: plain text (no highlighting), errors (and ``soft_wrap`` output) wrapped softly."""
    return Console(stderr=stderr, highlight=False, soft_wrap=stderr if soft_wrap is None else soft_wrap)


def print_error(command: str, message: str) -> None:
    """``arbor COMMAND: message`` on stderr, in red."""
    console(stderr=True).print(f"arbor {command}: {message}", style="red", markup=False)


__all__ = [
    "COMMANDS",
    "ArborParser",
    "add_command",
    "closest_word",
    "console",
    "household_option",
    "json_option",
    "parsed_option",
    "print_error",
    "speaker_option",
]
