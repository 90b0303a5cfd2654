"""``arbor decide OBJECT ...``: what would the robot do if ...? (over :func:`assistant.whatif.what_if`)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from policy.config import load_profiles
from policy.memory import parse_duration

from ..errors import EXIT_OK
from ..render import DecisionView, decision_json
from ..sensors import parse_adult, parse_allergies, parse_time
from ..whatif import object_reading, what_if
from .parser import add_command, console, household_option, json_option, parsed_option, speaker_option


def cmd_decide(args: argparse.Namespace) -> int:
    """Parse the facts, decide once, print the decision (or its JSON)."""
    profiles = load_profiles(args.profiles)
    decision = what_if(
        profiles,
        args.object,
        household=args.household,
        speaker=args.speaker,
        emotion=args.emotion,
        valence=args.valence,
        arousal=args.arousal,
        room=args.room,
        adult_present=parsed_option("--adult-present", parse_adult, args.adult_present),
        use=args.use,
        allergies=parsed_option("--allergies", parse_allergies, args.allergies),
        since_dangerous=parsed_option("--since-dangerous", parse_duration, args.since_dangerous or None),
        since_mind_altering=parsed_option(
            "--since-mind-altering", parse_duration, args.since_mind_altering or None
        ),
        at=parsed_option("--at", parse_time, args.at or None),
    )
    reading = object_reading(profiles, args.object)
    if args.json:
        print(json.dumps(decision_json(decision, reading), indent=2))
    else:
        console().print(DecisionView(decision, understanding=reading))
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
