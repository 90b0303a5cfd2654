"""``arbor say`` and ``arbor listen``: the voice commands (registered by ``assistant.cli``).

Only ``say`` and ``listen`` import this module (``assistant.cli.parser.COMMANDS``), so the
voice library (numpy, soundfile, pocketsphinx) loads for them alone. Sensor words are read by
:mod:`assistant.sensors`, as everywhere.

Exit codes: 0 the command did its work; 1 ``listen`` heard nothing it could act on (silence,
noise, a sentence only partly understood, too unsure); 2 bad input (a file that is not a
WAV, one that is too long, an unknown household or speaker, espeak-ng missing for ``say``).
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from datetime import datetime
from pathlib import Path
from typing import Any

from dialogue.confirm import VoiceGate
from dialogue.manager import DialogueManager, Sensors
from dialogue.nlu import Language
from policy.config import load_profiles

from ..errors import EXIT_FAILED, EXIT_INVALID, EXIT_OK
from ..render import DecisionView, voice_turn_json
from ..sensors import parse_emotion, parse_room, parse_speaker, parse_time
from ..voice.api import listen_turn
from ..voice.audio import load_wav
from ..voice.errors import AudioInputError, VoiceError
from ..voice.speech import Speaker, espeak_binary, write_wav
from .parser import (
    add_command,
    console,
    household_option,
    json_option,
    parsed_option,
    print_error,
    speaker_option,
)

EXIT_NOTHING_HEARD = EXIT_FAILED
"""``listen`` heard nothing it could act on."""


def _err(command: str, message: str) -> int:
    print_error(command, message)
    return EXIT_INVALID


def cmd_say(args: argparse.Namespace) -> int:
    """arbor say TEXT [-o FILE.wav]: speak TEXT (into a WAV file, or aloud)."""
    text = " ".join(args.text).strip()
    if not text:
        return _err("say", "nothing to say (give the text to speak)")
    if espeak_binary() is None:
        return _err("say", "espeak-ng is not installed (Debian: apt-get install espeak-ng)")
    try:
        if args.output:
            path = write_wav(text, args.output, voice=args.voice, speed=args.speed)
            print(f"wrote {path}")
            return EXIT_OK
        with Speaker(voice=args.voice, speed=args.speed) as speaker:
            if speaker.player is None:
                print(f"arbor say: {speaker.status}; use -o FILE.wav to keep the speech", file=sys.stderr)
            reply = speaker.say(text)
            speaker.wait(timeout=120)
        if reply.error:
            return _err("say", reply.error)
        if speaker.player is not None and not reply.played:
            print(
                f"arbor say: {Path(speaker.player[0]).name} could not play the speech (no sound device?); "
                "use -o FILE.wav to keep it",
                file=sys.stderr,
            )
        return EXIT_OK
    except (VoiceError, OSError) as exc:
        return _err("say", str(exc))


def cmd_listen(args: argparse.Namespace) -> int:
    """arbor listen FILE.wav: one spoken turn from a WAV file; what was heard and the decision."""
    at = parsed_option("--at", parse_time, args.at)  # bad words fail before the slower start-up
    room = parsed_option("--room", parse_room, args.room)
    try:
        audio = load_wav(args.file)  # so does a bad file
    except AudioInputError as exc:
        return _err("listen", str(exc))
    profiles = load_profiles(args.profiles)
    household = profiles.household(args.household)
    speaker = parsed_option("--speaker", functools.partial(parse_speaker, household), args.speaker)
    named = parsed_option("--emotion", functools.partial(parse_emotion, profiles.emotions), args.emotion)
    valence, arousal = (named.valence, named.arousal) if named is not None else (None, None)
    language = Language.load(profiles.catalogue)
    manager = DialogueManager(profiles, household, language=language)
    try:
        from ..voice.hearing import Hearing  # pocketsphinx and Whisper load for listen alone

        recogniser = Hearing.for_language(language, household)
    except VoiceError as exc:
        return _err("listen", str(exc))
    sensors = Sensors(speaker=speaker or "unknown", valence=valence, arousal=arousal, room=room)
    now = at if at is not None else datetime.now().replace(second=0, microsecond=0)
    turn = listen_turn(audio, recogniser=recogniser, gate=VoiceGate(manager), sensors=sensors, now=now)
    if not recogniser.both:
        print(f"arbor listen: {recogniser.note}", file=sys.stderr)  # pocketsphinx alone, and why
    if args.json:
        print(json.dumps(voice_turn_json(turn), indent=2))
    else:
        _show(turn)
    return EXIT_NOTHING_HEARD if turn.kind == "not_heard" else EXIT_OK


def _show(turn: Any) -> None:
    out = console()
    if turn.heard:
        out.print(f"heard: “{turn.heard}” (confidence {turn.confidence:.2f})", markup=False)
    else:
        out.print("heard: nothing", markup=False)
    out.print(f"robot: {turn.reply}", markup=False)
    if turn.decision is not None and turn.kind != "declined":
        if turn.held:
            out.print("(held back until the speaker confirms)", markup=False)
        out.print(DecisionView(turn.decision))
    elif turn.kind == "choose":
        heard_as = " or the ".join(turn.choices)
        out.print(
            f"(heard as the {heard_as}, not for sure: nothing is decided until the speaker answers)",
            markup=False,
        )
    else:
        out.print("no decision", markup=False)


def register(subparsers: Any) -> None:
    """Add ``say`` and ``listen`` to the ``arbor`` command line."""
    p = add_command(subparsers, "say")
    p.add_argument("text", nargs="+", metavar="TEXT", help="what to say")
    p.add_argument("-o", "--output", metavar="FILE.wav", help="write the speech to this WAV file")
    p.add_argument("--voice", default="en-us", metavar="VOICE", help="espeak-ng voice (default en-us)")
    p.add_argument("--speed", type=int, default=175, metavar="WPM", help="words per minute (default 175)")
    p.set_defaults(func=cmd_say)

    p = add_command(subparsers, "listen")
    p.add_argument("file", metavar="FILE.wav", help="a WAV file of one request or answer (any rate)")
    household_option(p)
    speaker_option(p)
    p.add_argument("--emotion", metavar="NAME", help="a named emotion for the emotion sensor")
    p.add_argument("--room", metavar="ROOM", help="room the speaker is in")
    p.add_argument("--at", metavar="TIME", help="the clock of the turn (ISO time; default now)")
    json_option(p, "print one JSON object (arbor decide's keys + heard)")
    p.set_defaults(func=cmd_listen)


__all__ = ["cmd_listen", "cmd_say", "register"]
