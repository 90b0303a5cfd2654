"""``arbor decide OBJECT ...``: what would the robot do if ...? (over :func:`assistant.whatif.what_if`)."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from typing import Any, TypeVar

from policy.config import load_profiles
from policy.memory import parse_duration

from ..errors import EXIT_OK, UsageError
from ..render import DecisionView, decision_json
from ..sensors import parse_adult, parse_allergies, parse_time
from ..whatif import what_if
from .parser import add_command, console, household_option, json_option, speaker_option

T = TypeVar("T")


def _option(flag: str, parse: Callable[[str], T], value: str | None) -> T | None:
    """``value`` parsed, None when not given; a bad value is a usage error naming the flag."""
    if value is None:
        return None
    try:
        return parse(value)
    except ValueError as exc:  # InputError is a ValueError, as parse_duration raises
        raise UsageError(f"{flag}: {exc}") from exc


def cmd_decide(args: argparse.Namespace) -> int:
    """Parse the facts, decide once, print the decision (or its JSON)."""
    decision = what_if(
        load_profiles(args.profiles),
        args.object,
        household=args.household,
        speaker=args.speaker,
        emotion=args.emotion,
        valence=args.valence,
        arousal=args.arousal,
        room=args.room,
        adult_present=_option("--adult-present", parse_adult, args.adult_present),
        use=args.use,
        allergies=_option("--allergies", parse_allergies, args.allergies),
        since_dangerous=_option("--since-dangerous", parse_duration, args.since_dangerous or None),
        since_mind_altering=_option(
            "--since-mind-altering", parse_duration, args.since_mind_altering or None
        ),
        at=_option("--at", parse_time, args.at or None),
    )
    if args.json:
        print(json.dumps(decision_json(decision), indent=2))
    else:
        console().print(DecisionView(decision))
    return EXIT_OK


def register(sub: Any) -> None:
    """Add ``decide``."""
    p = add_command(sub, "decide")
    p.add_argument("object", metavar="OBJECT", help="catalogue name or alias, e.g. 'kitchen knife'")
    household_option(p)
    speaker_option(p)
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
    json_option(p, "print one JSON object")
    p.set_defaults(func=cmd_decide)
