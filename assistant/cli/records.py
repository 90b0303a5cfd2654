"""Session commands: sessions, show, export, audit, bag, explain.

Each is a thin layer over :mod:`assistant.record.store` and friends; ``register()`` adds them to the
``arbor`` parser. Output files are written whole or not at all (a temporary file renamed into
place), and an existing file is never overwritten without ``--force``. Everything here reads
the record through ``sqlite3`` alone (no numpy, no dialogue, no Textual: ``tests/test_startup.py``).
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import Any

from rich.table import Table
from rich.text import Text

from dialogue.understanding import reading_line
from policy.config import load_profiles

from ..errors import EXIT_FAILED, EXIT_INVALID, EXIT_OK
from ..record.bag import STORAGES, build_bag
from ..record.errors import StoreError
from ..record.export import session_transcript
from ..record.files import write_output
from ..record.report import render_html, render_markdown
from ..record.sessions import SessionRecord
from ..record.store import Store, read_session
from ..scenarios.transcript import dump_transcript
from .parser import add_command, console, json_option, print_error


def _store(args: argparse.Namespace) -> Store:
    """The record, for a read-only command: a missing record is an error, nothing is created."""
    return Store.open(args.data, create=False)


def store_errors(fn: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    """A command whose :class:`StoreError` becomes a clear message and exit code 2."""

    @functools.wraps(fn)
    def run(args: argparse.Namespace) -> int:
        try:
            return fn(args)
        except StoreError as exc:
            print_error(args.command, str(exc))
            return EXIT_INVALID

    return run


@store_errors
def cmd_sessions(args: argparse.Namespace) -> int:
    """arbor sessions [--json]: a table of the stored sessions (whole ids)."""
    store = _store(args)
    rows = store.sessions()
    if getattr(args, "json", False):
        print(json.dumps([asdict(s) for s in rows], indent=2))
        return EXIT_OK
    table = Table(title=f"Sessions in {store.path}", title_justify="left")
    widest = max((len(s.id) for s in rows), default=2)
    table.add_column("id", no_wrap=True, min_width=widest)
    counts = ("turns", "grants", "denials", "asks", "alerts")
    for col in ("household", "start", *counts):
        if col in counts:  # counts keep their whole header; the household and start wrap instead
            table.add_column(col, justify="right", no_wrap=True, min_width=len(col))
        else:
            table.add_column(col)
    for s in rows:
        alerts = f"[bold red]{s.alerts}[/]" if s.alerts else "0"
        table.add_row(
            s.id, s.household, s.started_at, str(s.turns), str(s.grants), str(s.denials), str(s.asks), alerts
        )
    console(soft_wrap=True).print(table if rows else "No sessions yet. Start one with `arbor chat`.")
    return EXIT_OK


def session_json(record: SessionRecord) -> dict[str, Any]:
    """What `arbor show --json` prints: the session, every turn and its decision's whole trace."""
    return {
        "id": record.id,
        "household": record.household,
        "app": record.app,
        "started_at": record.started_at,
        "ended_at": record.ended_at,
        "clock_start": record.clock_start.isoformat(),
        "memory_at_start": {k: v.to_dict() for k, v in record.memory_at_start.items()},
        "record_head": record.record_head,
        "turns": [
            {
                "seq": t.seq,
                "clock": t.clock.isoformat(),
                "speaker": t.speaker,
                "text": t.text,
                "sensors": asdict(t.sensors),
                "reply": t.reply,
                "kind": t.kind,
                "object": t.object,
                "decision": t.decision.to_dict() if t.decision else None,
                "chain_hash": t.chain_hash,
                "alert": t.alert.to_dict() if t.alert else None,
                "understanding": t.understanding.to_dict() if t.understanding else None,
            }
            for t in record.turns
        ],
        "alerts": [{"seq": t.seq, **t.alert.to_dict()} for t in record.alert_turns if t.alert],
    }


@store_errors
def cmd_show(args: argparse.Namespace) -> int:
    """arbor show SESSION [--json]: every turn with how its words were read and its decision."""
    record = _store(args).session(args.session)
    if getattr(args, "json", False):
        print(json.dumps(session_json(record), indent=2, default=str))
        return EXIT_OK
    table = Table(title=f"Session {record.id} · {record.household} · {record.app}", title_justify="left")
    for col in ("#", "clock", "speaker", "said", "reply", "decision"):
        table.add_column(col, overflow="fold")
    for t in record.turns:
        d = t.decision
        verdict = f"{d.verdict.value}" + (f" ({d.policy})" if d and d.policy else "") if d else "-"
        cells = [str(t.seq), t.clock.strftime("%H:%M"), t.speaker, t.text, t.reply, verdict]
        style = ""
        if t.alert is not None:  # section 8: alert turns are marked, never a plain row
            cells[0] = f"{t.seq} ALERT"
            told = f"HELP ALERT ({t.alert.reason}): told {', '.join(t.alert.contact_names) or 'nobody'}"
            cells[-1] = told if d is None else f"{verdict}; {told}"
            style = "bold red"
        row = [Text(c, style=style) for c in cells]
        if t.understanding is not None:  # how the words were read, dim under what was said
            row[3].append("\n" + reading_line(t.understanding), style="dim")
        table.add_row(*row)
    console(soft_wrap=True).print(table)
    if record.alerts:
        console(soft_wrap=True).print(
            Text(f"{len(record.alerts)} help alert(s) in this session: see the ALERT rows.", style="bold red")
        )
    return EXIT_OK


@store_errors
def cmd_export(args: argparse.Namespace) -> int:
    """arbor export SESSION -o FILE: the session as a replayable transcript."""
    record = _store(args).session(args.session)
    transcript = session_transcript(record, load_profiles(args.profiles))
    path = write_output(args.output, dump_transcript(transcript), force=args.force)
    console(soft_wrap=True).print(
        f"wrote {path} ({len(record.turns)} turns); check it with `arbor replay {path}`", markup=False
    )
    return EXIT_OK


@store_errors
def cmd_audit(args: argparse.Namespace) -> int:
    """arbor audit verify [--against FILE] [--json]: check the whole record, or a file against it."""
    store = _store(args)
    against = getattr(args, "against", None)
    report = store.verify_against(against) if against else store.verify()
    if getattr(args, "json", False):
        print(json.dumps({**report.to_dict(), "against": against}, indent=2))
        return EXIT_OK if report.ok else EXIT_FAILED
    out = console(soft_wrap=True)
    if report.ok:
        if against:
            out.print(
                f"ok: the record reaches every head {against} names (head now {report.head})", markup=False
            )
        else:
            out.print(
                f"ok: {report.checked} rows ({report.decisions} decisions), the chain is intact and "
                f"reaches every published head; head {report.head}",
                markup=False,
            )
        return EXIT_OK
    err = console(stderr=True)
    for p in report.problems:
        err.print(f"{p.where}: {p.problem}", style="red", markup=False)
    err.print(
        f"{len(report.problems)} problems in {report.checked} rows of {store.path}", style="red", markup=False
    )
    return EXIT_FAILED


def data_option(p: argparse.ArgumentParser) -> None:
    """``--data DIR``: where the record is."""
    p.add_argument(
        "--data", metavar="DIR", help="data directory (default: the user data dir; env ARBOR_DATA)"
    )


def _session_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument("session", metavar="SESSION", help="session id, a unique prefix, or 'last'")


def cmd_bag(args: argparse.Namespace) -> int:
    """arbor bag SESSION -o DIR [--storage mcap|sqlite3]: build a ROS 2 bag of a stored session
    (whole or not at all; never over an existing folder)."""
    record = read_session(args.data, args.session)
    summary = build_bag(record, Path(args.output), getattr(args, "storage", None) or STORAGES[0])
    console(soft_wrap=True).print(summary.line(), markup=False)
    return EXIT_OK


def cmd_explain(args: argparse.Namespace) -> int:
    """arbor explain SESSION [--format md|html] [-o FILE]: the session report."""
    output = Path(args.output) if getattr(args, "output", None) else None
    if output is not None and output.is_dir():
        raise StoreError(f"{output} is a folder; give the name of a report file to write")
    record = read_session(args.data, args.session)
    profiles = load_profiles(getattr(args, "profiles", None))
    fmt = getattr(args, "format", None) or "md"
    text = render_html(record, profiles) if fmt == "html" else render_markdown(record, profiles)
    if output is None:
        try:
            sys.stdout.write(text)
            sys.stdout.flush()
        except BrokenPipeError:
            raise
        except OSError as exc:
            raise StoreError(f"could not print the report: {exc.strerror or exc}") from exc
        return EXIT_OK
    path = write_output(output, text, force=bool(getattr(args, "force", False)))
    count = sum(1 for t in record.turns if t.decision is not None)
    print(f"wrote {path} ({fmt}, {len(record.turns)} turns, {count} decisions)")
    return EXIT_OK


def register(sub: Any) -> None:
    """Add the session commands to the ``arbor`` parser."""
    p = add_command(sub, "sessions")
    json_option(p, "print a JSON list")
    data_option(p)
    p.set_defaults(func=cmd_sessions)

    p = add_command(sub, "show")
    _session_argument(p)
    json_option(p, "print the session as JSON, traces included")
    data_option(p)
    p.set_defaults(func=cmd_show)

    p = add_command(sub, "export")
    _session_argument(p)
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="transcript file to write")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    data_option(p)
    p.set_defaults(func=cmd_export)

    p = add_command(sub, "audit")
    p.add_argument(
        "action", choices=["verify"], help="verify: report changed, removed, re-ordered or cut-off rows"
    )
    p.add_argument("--against", metavar="FILE", help="check a bag, export or report against the record")
    json_option(p, "print one JSON object")
    data_option(p)
    p.set_defaults(func=cmd_audit)

    p = add_command(sub, "bag")
    _session_argument(p)
    p.add_argument(
        "-o", "--output", required=True, metavar="DIR", help="bag directory to create (must not exist)"
    )
    p.add_argument(
        "--storage", choices=["mcap", "sqlite3"], default="mcap", help="storage plugin (default mcap)"
    )
    data_option(p)
    p.set_defaults(func=store_errors(cmd_bag))

    p = add_command(sub, "explain")
    _session_argument(p)
    p.add_argument("--format", choices=["md", "html"], default="md", help="markdown (default) or html")
    p.add_argument("-o", "--output", metavar="FILE", help="file to write (default: print)")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    data_option(p)
    p.set_defaults(func=store_errors(cmd_explain))


__all__ = [
    "cmd_audit",
    "cmd_export",
    "cmd_sessions",
    "cmd_show",
    "data_option",
    "register",
    "session_json",
    "store_errors",
]
