"""The ``arbor`` command line: a thin layer over the library.

Each command parses its arguments, calls one library function (which Python callers can call
too, and the tests do), prints, and maps the library's errors to exit codes: 0 ok, 1 a check
found a problem, 2 bad usage or unreadable input (:mod:`assistant.errors`). One module per
command family adds its commands (``register(sub)``); only the module of the command being
run is imported (:func:`command_module`, the one lazy import of this package), so
``arbor sessions`` starts without the dialogue, numpy or Textual.
"""

from __future__ import annotations

import argparse
import getpass
import importlib
import sys
from collections.abc import Sequence
from types import ModuleType
from typing import Any

from policy.household import hash_pin
from policy.schema import ProfileError

from ..errors import EXIT_INVALID, EXIT_OK, InputError, UsageError
from .parser import COMMANDS, ArborParser, add_command, console, print_error

# --- arbor pin ---------------------------------------------------------------------------


def cmd_pin(args: argparse.Namespace) -> int:
    """arbor pin: print the salted hash of a PIN, for a household file's pin_hash.

    The PIN comes from a prompt without echo, or from standard input when that is not a
    terminal (``printf 1234 | arbor pin``); never from the command line, where other users and
    the shell's history could read it."""
    if sys.stdin is not None and sys.stdin.isatty():
        pin = getpass.getpass("PIN: ")
    else:
        pin = (sys.stdin.readline() if sys.stdin is not None else "").strip()
    if not pin.isdigit() or not 4 <= len(pin) <= 12:
        raise UsageError("a PIN is 4 to 12 digits (typed at the prompt, or one line on standard input)")
    print(hash_pin(pin))
    return EXIT_OK


def _register_pin(sub: Any) -> None:
    p = add_command(sub, "pin")
    p.set_defaults(func=cmd_pin)


# --- parser ------------------------------------------------------------------------------


def command_module(name: str) -> ModuleType:
    """The ``assistant.cli`` module that adds the command ``name`` (imported on first use)."""
    return importlib.import_module(f"{__name__}.{COMMANDS[name][0]}")


def _command_in(argv: Sequence[str]) -> str | None:
    """The command word of ``argv`` (the first word that is not a top-level option)."""
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--profiles")
    _, rest = pre.parse_known_args(list(argv))
    return rest[0] if rest and rest[0] in COMMANDS else None


def build_parser(command: str | None = None, *, every: bool = False) -> argparse.ArgumentParser:
    """The argument parser: every command by name, with the full arguments of ``command``
    (or of every command, with ``every``; the tests use it to read each ``--help``)."""
    parser = ArborParser(
        prog="arbor",
        description="Arbor decides which fetch requests a household robot carries out, and says why.",
    )
    parser.add_argument("--profiles", metavar="DIR", help="profiles directory (default: the shipped one)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    wanted = list(dict.fromkeys(COMMANDS[n][0] for n in COMMANDS)) if every else []
    if command is not None and COMMANDS[command][0] not in wanted:
        wanted.append(COMMANDS[command][0])
    for module in wanted:
        if module:
            command_module(next(n for n in COMMANDS if COMMANDS[n][0] == module)).register(sub)
        else:
            _register_pin(sub)
    for name in COMMANDS:
        if name not in sub.choices:
            add_command(sub, name)  # named for --help and "did you mean"; built when it runs
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``arbor`` console script."""
    argv = list(argv) if argv is not None else sys.argv[1:]
    parser = build_parser(_command_in(argv))
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_INVALID
    try:
        return int(args.func(args) or 0)
    except ProfileError as exc:
        console(stderr=True).print(f"error: {exc}", style="red", markup=False)
        return EXIT_INVALID
    except InputError as exc:
        print_error(args.command, str(exc))
        return EXIT_INVALID
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK


__all__ = ["build_parser", "cmd_pin", "command_module", "main"]
