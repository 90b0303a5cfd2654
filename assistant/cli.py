"""The ``arbor`` command line: a thin layer over the library.

Every command does its work through functions that can be called (and are tested) from
Python. Heavy imports (Textual, rosbags) happen inside the commands that need them, so that
``arbor replay`` starts fast. Exit codes: 0 success, 1 a check failed, 2 invalid input.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from collections.abc import Callable
from datetime import datetime
from pathlib import Path
from typing import Any

from policy.schema import ProfileError

EXIT_OK, EXIT_FAILED, EXIT_INVALID = 0, 1, 2

COMMAND_MODULES = ("assistant.session_cli", "assistant.admin", "assistant.voice_cli")
"""Modules that add their own commands with ``register(subparsers)`` (when present)."""


class UsageError(Exception):
    """Bad input from the command line; printed and exits 2."""


def _console(stderr: bool = False):
    from rich.console import Console

    return Console(stderr=stderr, highlight=False, soft_wrap=stderr)


def _profiles(args: argparse.Namespace):
    from policy.config import load_profiles

    return load_profiles(getattr(args, "profiles", None))


def _closest(word: str, choices: list[str], limit: int = 3) -> list[str]:
    from rapidfuzz import fuzz, process

    return [c for c, _, _ in process.extract(word, choices, scorer=fuzz.WRatio, limit=limit)]


# --- arbor check -------------------------------------------------------------------------


def check_file(path: Path, profiles: Any) -> str:
    """Validate one data file of any kind Arbor reads; a one-line summary, or ProfileError."""
    from policy.catalogue import parse_catalogue
    from policy.config import parse_policy_tables
    from policy.emotion import parse_emotion_grid
    from policy.schema import load_yaml_file

    from .transcript import parse_transcript

    data = load_yaml_file(path)
    source = str(path)
    if not isinstance(data, dict):
        raise ProfileError(source, None, "", "is not an Arbor file (expected a mapping at the top)")
    if "turns" in data:
        t = parse_transcript(data, source, profiles)
        users = sum(1 for turn in t.turns if hasattr(turn, "text"))
        return f"{source}: transcript '{t.name}', {len(t.turns)} turns ({users} spoken), household {t.household.name}"
    if "objects" in data or "categories" in data:
        c = parse_catalogue(data, source)
        return f"{source}: catalogue, {len(c.objects)} objects in {len(c.categories)} categories"
    if "zones" in data or "emotions" in data:
        g = parse_emotion_grid(data, source)
        return f"{source}: emotion grid, {len(g.rules)} zones, {len(g.emotions)} named emotions"
    if "cooldowns" in data or "ordering" in data:
        parse_policy_tables(data, source)
        return f"{source}: policy tables (cool-downs, ordering and emotional cells)"
    if "members" in data:
        h = profiles.household_from_mapping(data, source)
        return f"{source}: household '{h.name}', {len(h.members)} members, {len(h.personal)} personal objects"
    raise ProfileError(
        source, None, "", "is not an Arbor file (no turns, objects, zones, cooldowns or members)"
    )


def cmd_check(args: argparse.Namespace) -> int:
    """arbor check PATH...: validate profiles and transcripts."""
    from .transcript import transcript_files

    profiles = _profiles(args)
    out, err = _console(), _console(stderr=True)
    status = EXIT_OK
    files = transcript_files(args.paths)
    if not files:
        err.print("arbor check: no YAML files found", style="red")
        return EXIT_INVALID
    for path in files:
        try:
            out.print(check_file(path, profiles), markup=False)
        except ProfileError as exc:
            err.print(f"error: {exc}", style="red", markup=False)
            status = EXIT_INVALID
    return status


# --- arbor decide ------------------------------------------------------------------------


def _tri(value: str | None) -> bool | None:
    if value is None:
        return None
    v = value.strip().lower()
    if v in ("yes", "y", "true", "1"):
        return True
    if v in ("no", "n", "false", "0"):
        return False
    if v in ("unknown", "?"):
        return None
    raise UsageError(f"--adult-present takes yes, no or unknown, not {value!r}")


def decide_query(args: argparse.Namespace, profiles: Any) -> Any:
    """Build the what-if situation from the command line and decide it."""
    from dialogue.nlu import Answers, Language
    from policy.memory import CooldownState, Timer, parse_duration
    from policy.rules import StatedUse
    from policy.tree import PolicyEngine, Situation

    household = profiles.household(args.household)
    obj = profiles.catalogue.get(args.object)
    if obj is None:
        near = ", ".join(_closest(args.object, list(profiles.catalogue.objects)))
        raise UsageError(f"'{args.object}' is in no catalogue. Closest catalogue names: {near}")
    if args.speaker != "unknown" and household.member(args.speaker) is None:
        near = ", ".join(_closest(args.speaker, [m.id for m in household.members]))
        raise UsageError(
            f"'{args.speaker}' is not a member of {household.name}. Closest: {near} (or unknown)"
        )
    valence = arousal = None
    if args.emotion:
        named = profiles.emotions.named(args.emotion)
        if named is None:
            near = ", ".join(_closest(args.emotion, list(profiles.emotions.emotions)))
            raise UsageError(f"unknown emotion '{args.emotion}'. Closest: {near}")
        valence, arousal = named.valence, named.arousal
    if (args.valence is None) != (args.arousal is None):
        raise UsageError("--valence and --arousal go together")
    if args.valence is not None:
        if args.emotion:
            raise UsageError("give --emotion or --valence/--arousal, not both")
        for name, v in (("--valence", args.valence), ("--arousal", args.arousal)):
            if not -1 <= v <= 1:
                raise UsageError(f"{name} must be between -1 and 1, not {v}")
        valence, arousal = args.valence, args.arousal
    try:
        now = datetime.fromisoformat(args.at) if args.at else datetime.now().replace(second=0, microsecond=0)
    except ValueError as exc:
        raise UsageError(f"--at {args.at!r} is not a time like 2026-03-01T18:00") from exc
    if args.room is not None:
        from policy.catalogue import ROOMS, normalise_room

        if normalise_room(args.room) not in ROOMS:
            near = ", ".join(_closest(args.room, sorted(ROOMS)))
            raise UsageError(f"unknown room '{args.room}'. Closest: {near}")
    durations = profiles.tables.durations
    timers: dict[str, Timer] = {}
    for flag, kind in (("since_dangerous", "danger"), ("since_mind_altering", "mind_altering")):
        value = getattr(args, flag)
        if value:
            try:
                ago = parse_duration(value)
            except ValueError as exc:
                raise UsageError(f"--{flag.replace('_', '-')}: {exc}") from exc
            started = now - ago
            what = "a dangerous object" if kind == "danger" else "a mind-altering object"
            timers[kind] = Timer(started, started + durations[kind], what)
    memory = CooldownState(None, timers.get("danger"), timers.get("mind_altering"))
    language = Language.load(profiles.catalogue)
    answers = Answers(language)
    use = None
    if args.use:
        use = StatedUse(args.use, answers.intended_use(language.normalise(args.use), obj))
    allergies = None
    if args.allergies is not None:
        text = args.allergies.strip().lower()
        allergies = (
            frozenset() if text in ("none", "no", "") else frozenset(a.strip() for a in text.split(","))
        )
    situation = Situation(
        household=household,
        requester=args.speaker,
        now=now,
        object=obj.name,
        valence=valence,
        arousal=arousal,
        room=args.room,
        adult_present=_tri(args.adult_present),
        intended_use=use,
        allergies=allergies,
        memory=memory,
    )
    return PolicyEngine(profiles).decide(situation)


def decision_json(decision: Any) -> dict[str, Any]:
    """The keys `arbor decide --json` prints."""
    from policy.explain import reviewer_explanation, spoken_reply, tree_path

    return {
        "decision": decision.verdict.value,
        "object": decision.object,
        "group": decision.group,
        "zone": decision.zone,
        "policy": decision.policy,
        "reason": decision.reason,
        "asks": decision.asks,
        "allowed_groups": list(decision.allowed_groups),
        "reply": spoken_reply(decision),
        "explanation": reviewer_explanation(decision),
        "path": [{"depth": d, "name": n, "status": s} for d, n, s in tree_path(decision)],
    }


def cmd_decide(args: argparse.Namespace) -> int:
    """arbor decide OBJECT ...: what would the robot do if..."""
    profiles = _profiles(args)
    decision = decide_query(args, profiles)
    if args.json:
        print(json.dumps(decision_json(decision), indent=2))
    else:
        from .render import DecisionView

        _console().print(DecisionView(decision))
    return EXIT_OK


# --- arbor replay ------------------------------------------------------------------------


def cmd_replay(args: argparse.Namespace) -> int:
    """arbor replay PATH... [--json]."""
    from .replay import Replayer
    from .transcript import load_transcript, transcript_files

    profiles = _profiles(args)
    files = transcript_files(args.paths)
    err = _console(stderr=True)
    if not files:
        err.print("arbor replay: no transcript files found", style="red")
        return EXIT_INVALID
    transcripts, invalid = [], False
    for path in files:
        try:
            transcripts.append(load_transcript(path, profiles))
        except ProfileError as exc:
            err.print(f"error: {exc}", style="red", markup=False)
            invalid = True
    replayer = Replayer(profiles)
    results = [replayer.replay(t) for t in transcripts]
    passed = sum(r.passed for r in results)
    failed = len(results) - passed
    if args.json:
        for r in results:
            print(json.dumps(r.to_dict()))
    else:
        from .render import replay_table

        out = _console()
        for r in results:
            if not args.quiet or not r.passed:
                out.print(replay_table(r))
        out.print(f"{passed} passed, {failed} failed", markup=False)
    if invalid:
        return EXIT_INVALID
    return EXIT_OK if failed == 0 else EXIT_FAILED


# --- arbor bench -------------------------------------------------------------------------


def cmd_bench(args: argparse.Namespace) -> int:
    """arbor bench [--json]: decision, text turn, replay and cold-start figures."""
    from .bench import run_benchmarks

    report = run_benchmarks(
        _profiles(args), quick=args.quick, progress=None if args.json else _console(stderr=True)
    )
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        from .bench import report_table

        _console().print(report_table(report))
    return EXIT_OK


# --- arbor pin ---------------------------------------------------------------------------


def cmd_pin(args: argparse.Namespace) -> int:
    """arbor pin: print the salted hash of a PIN, for a household file's pin_hash."""
    import getpass

    from policy.household import hash_pin

    pin = args.pin if args.pin is not None else getpass.getpass("PIN: ")
    if not pin.isdigit() or not 4 <= len(pin) <= 12:
        raise UsageError("a PIN is 4 to 12 digits")
    print(hash_pin(pin))
    return EXIT_OK


# --- parser ------------------------------------------------------------------------------


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every command."""
    parser = argparse.ArgumentParser(
        prog="arbor",
        description="Arbor decides which fetch requests a household robot carries out, and says why.",
    )
    parser.add_argument("--profiles", metavar="DIR", help="profiles directory (default: the shipped one)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("check", help="validate profile and transcript files")
    p.add_argument("paths", nargs="+", metavar="PATH", help="files or folders of *.yaml")
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("decide", help="what would the robot do if ...? (one decision, no dialogue)")
    p.add_argument("object", metavar="OBJECT", help="catalogue name or alias, e.g. 'kitchen knife'")
    p.add_argument(
        "--household", default="demo", metavar="NAME|PATH", help="household profile (default: demo)"
    )
    p.add_argument("--speaker", default="unknown", metavar="ID", help="member id, or unknown (default)")
    p.add_argument("--emotion", metavar="NAME", help="a named emotion (angry, calm, sad, ...)")
    p.add_argument("--valence", type=float, metavar="V", help="valence in [-1, 1] (with --arousal)")
    p.add_argument("--arousal", type=float, metavar="A", help="arousal in [-1, 1] (with --valence)")
    p.add_argument("--room", metavar="ROOM", help="room the requester is in")
    p.add_argument("--adult-present", metavar="yes|no", help="whether an adult is present")
    p.add_argument("--use", metavar="TEXT", help="what the requester says the object is for")
    p.add_argument("--allergies", metavar="none|LIST", help="the requester's answer: none, or peanuts,milk")
    p.add_argument(
        "--since-dangerous", metavar="DURATION", help="how long ago a dangerous object was asked for"
    )
    p.add_argument("--since-mind-altering", metavar="DURATION", help="how long ago a mind-altering one was")
    p.add_argument("--at", metavar="TIME", help="the clock of the request (ISO time; default now)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=cmd_decide)

    p = sub.add_parser("replay", help="replay transcripts and check their expectations")
    p.add_argument("paths", nargs="+", metavar="PATH", help="transcript files or folders")
    p.add_argument("--json", action="store_true", help="one JSON object per transcript")
    p.add_argument("-q", "--quiet", action="store_true", help="show tables only for failing transcripts")
    p.set_defaults(func=cmd_replay)

    p = sub.add_parser("bench", help="measure decisions, text turns, replay throughput and cold start")
    p.add_argument("--json", action="store_true", help="machine-readable figures")
    p.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run)")
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("pin", help="hash a PIN for a household file (salted; the PIN is never stored)")
    p.add_argument("--pin", help="the PIN (default: ask without echo)")
    p.set_defaults(func=cmd_pin)

    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            continue
        register: Callable[[Any], None] = module.register
        register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``arbor`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_INVALID
    try:
        return int(args.func(args) or 0)
    except ProfileError as exc:
        _console(stderr=True).print(f"error: {exc}", style="red", markup=False)
        return EXIT_INVALID
    except UsageError as exc:
        _console(stderr=True).print(f"arbor {args.command}: {exc}", style="red", markup=False)
        return EXIT_INVALID
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())


__all__ = ["build_parser", "check_file", "decide_query", "decision_json", "main"]
