"""Session commands: chat, sessions, show, export, audit, bag, explain.

Each is a thin layer over :mod:`assistant.record.store` and friends; ``register()`` adds them to the
``arbor`` parser. Output files are written whole or not at all (a temporary file renamed into
place), and an existing file is never overwritten without ``--force``.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
from dataclasses import asdict
from typing import Any

from ..errors import EXIT_FAILED, EXIT_INVALID, EXIT_OK
from ..record.files import write_output


def _store(args: argparse.Namespace):
    """The record, for a read-only command: a missing record is an error, nothing is created."""
    from ..record.store import Store

    return Store.open(args.data, create=False)


def _console(stderr: bool = False):
    from rich.console import Console

    return Console(stderr=stderr, highlight=False, soft_wrap=True)


def _guard(fn):
    """Turn StoreError into a clear message and exit code 2."""

    def run(args: argparse.Namespace) -> int:
        from ..record.store import StoreError

        try:
            return fn(args)
        except StoreError as exc:
            _console(stderr=True).print(f"arbor {args.command}: {exc}", style="red", markup=False)
            return EXIT_INVALID

    run.__doc__ = fn.__doc__
    return run


@_guard
def cmd_sessions(args: argparse.Namespace) -> int:
    """arbor sessions [--json]: a table of the stored sessions (whole ids)."""
    from rich.table import Table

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
    _console().print(table if rows else "No sessions yet. Start one with `arbor chat`.")
    return EXIT_OK


def session_json(record: Any) -> dict[str, Any]:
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
            }
            for t in record.turns
        ],
        "alerts": [{"seq": t.seq, **t.alert.to_dict()} for t in record.alert_turns if t.alert],
    }


@_guard
def cmd_show(args: argparse.Namespace) -> int:
    """arbor show SESSION [--json]: every turn with its decision."""
    from rich.table import Table
    from rich.text import Text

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
        if t.alert is not None:  # section 8: alert turns are marked, never a plain row
            cells[0] = f"{t.seq} ALERT"
            told = f"HELP ALERT ({t.alert.reason}): told {', '.join(t.alert.contact_names) or 'nobody'}"
            cells[-1] = told if d is None else f"{verdict}; {told}"
            table.add_row(*(Text(c, style="bold red") for c in cells))
        else:
            table.add_row(*(Text(c) for c in cells))
    _console().print(table)
    if record.alerts:
        _console().print(
            Text(f"{len(record.alerts)} help alert(s) in this session: see the ALERT rows.", style="bold red")
        )
    return EXIT_OK


@_guard
def cmd_export(args: argparse.Namespace) -> int:
    """arbor export SESSION -o FILE: the session as a replayable transcript."""
    from policy.config import load_profiles

    from ..record.export import session_transcript
    from ..scenarios.transcript import dump_transcript

    record = _store(args).session(args.session)
    transcript = session_transcript(record, load_profiles(args.profiles))
    path = write_output(args.output, dump_transcript(transcript), force=args.force)
    _console().print(
        f"wrote {path} ({len(record.turns)} turns); check it with `arbor replay {path}`", markup=False
    )
    return EXIT_OK


@_guard
def cmd_audit(args: argparse.Namespace) -> int:
    """arbor audit verify [--against FILE] [--json]: check the whole record, or a file against it."""
    store = _store(args)
    against = getattr(args, "against", None)
    report = store.verify_against(against) if against else store.verify()
    if getattr(args, "json", False):
        print(json.dumps({**report.to_dict(), "against": against}, indent=2))
        return EXIT_OK if report.ok else EXIT_FAILED
    out = _console()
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
    err = _console(stderr=True)
    for p in report.problems:
        err.print(f"{p.where}: {p.problem}", style="red", markup=False)
    err.print(
        f"{len(report.problems)} problems in {report.checked} rows of {store.path}", style="red", markup=False
    )
    return EXIT_FAILED


def _has(module: str) -> bool:
    return importlib.util.find_spec(module) is not None


def _lazy(module: str, name: str):
    """A command that imports its module only when it runs (Textual is slow to import)."""

    def run(args: argparse.Namespace) -> int:
        return importlib.import_module(module).__dict__[name](args)

    return run


def register(sub: Any) -> None:
    """Add the session commands to the ``arbor`` parser."""

    def data_arg(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--data", metavar="DIR", help="data directory (default: the user data dir; env ARBOR_DATA)"
        )

    if _has("assistant.chat"):
        p = sub.add_parser("chat", help="chat with the robot in the terminal (Textual app)")
        p.add_argument(
            "--household", default="demo", metavar="NAME|PATH", help="household profile (default: demo)"
        )
        data_arg(p)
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
        p.set_defaults(func=_guard(_lazy("assistant.chat", "cmd_chat")))

    p = sub.add_parser("sessions", help="list the stored sessions")
    p.add_argument("--json", action="store_true", help="print a JSON list")
    data_arg(p)
    p.set_defaults(func=cmd_sessions)

    p = sub.add_parser("show", help="show one stored session turn by turn")
    p.add_argument("session", metavar="SESSION", help="session id, a unique prefix, or 'last'")
    p.add_argument("--json", action="store_true", help="print the session as JSON, traces included")
    data_arg(p)
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("export", help="write a stored session as a replayable transcript")
    p.add_argument("session", metavar="SESSION", help="session id, a unique prefix, or 'last'")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="transcript file to write")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    data_arg(p)
    p.set_defaults(func=cmd_export)

    p = sub.add_parser("audit", help="check the record's hash chain and its published heads")
    p.add_argument(
        "action", choices=["verify"], help="verify: report changed, removed, re-ordered or cut-off rows"
    )
    p.add_argument("--against", metavar="FILE", help="check a bag, export or report against the record")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    data_arg(p)
    p.set_defaults(func=cmd_audit)

    if _has("assistant.record.bag"):
        p = sub.add_parser("bag", help="build a ROS 2 bag of a stored session")
        p.add_argument("session", metavar="SESSION", help="session id, a unique prefix, or 'last'")
        p.add_argument(
            "-o", "--output", required=True, metavar="DIR", help="bag directory to create (must not exist)"
        )
        p.add_argument(
            "--storage", choices=["mcap", "sqlite3"], default="mcap", help="storage plugin (default mcap)"
        )
        data_arg(p)
        p.set_defaults(func=_guard(_lazy("assistant.record.bag", "cmd_bag")))

    if _has("assistant.record.report"):
        p = sub.add_parser("explain", help="a report of a session a family can read and a reviewer can check")
        p.add_argument("session", metavar="SESSION", help="session id, a unique prefix, or 'last'")
        p.add_argument("--format", choices=["md", "html"], default="md", help="markdown (default) or html")
        p.add_argument("-o", "--output", metavar="FILE", help="file to write (default: print)")
        p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
        data_arg(p)
        p.set_defaults(func=_guard(_lazy("assistant.record.report", "cmd_explain")))
