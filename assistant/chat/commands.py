"""The chat's commands: the slash commands, the same commands in the command palette, and help.

Every slash command is one row of :data:`COMMANDS` and one ``command_NAME`` method of
:class:`SlashCommands` (mixed into the app); the help screen, the error for an unknown command
and the palette's entries are all made from that table, so a new command shows up everywhere.
"""

from __future__ import annotations

import difflib
import functools
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from datetime import timedelta
from pathlib import Path
from typing import Any, ClassVar, TypeVar

from rich.console import Group, RenderableType
from rich.table import Table
from rich.text import Text
from textual import on
from textual.app import ComposeResult, SystemCommand
from textual.binding import Binding, BindingType
from textual.containers import Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Button, Static

from dialogue.manager import NO_DECISION_YET
from dialogue.understanding import MATCH_KINDS
from policy.catalogue import ROOMS
from policy.explain import GLOSSARY, GLOSSARY_SECTIONS, reviewer_explanation, why_reply
from policy.memory import parse_duration

from ..errors import InputError
from ..record.errors import StoreError
from ..record.export import session_transcript
from ..record.files import write_output
from ..scenarios.transcript import dump_transcript
from ..sensors import parse_adult, parse_feeling, parse_room, parse_speaker
from .widgets import ADULT_VALUES


@dataclass(frozen=True)
class Command:
    """One slash command: its argument syntax and what it does (shown by /help)."""

    name: str
    usage: str
    summary: str

    @property
    def line(self) -> str:
        """How it is typed: /feel NAME | V A | none."""
        return f"/{self.name} {self.usage}".strip()


COMMANDS = (
    Command("as", "NAME", "who is speaking: a member id or name, or unknown"),
    Command(
        "feel", "NAME | V A | none", "the emotion reading: a named emotion, or valence and arousal in [-1, 1]"
    ),
    Command("room", "NAME | none", "the room the speaker is in"),
    Command("adult", "yes | no | unknown", "whether an adult is present"),
    Command("wait", "DURATION", "move the simulated clock on: 30s, 45m, 4h, 1h30m"),
    Command("why", "", "why the last decision came out as it did, with its reviewer explanation"),
    Command("save", "FILE [--force]", "write the session so far as a replayable transcript"),
    Command("help", "", "the help screen"),
    Command("quit", "", "end the session (its bag is written) and leave"),
)
"""Every slash command; the help screen, the palette and the error for an unknown command are made from it."""

PHRASES = (
    ("why? · why not? · how come?", "why the robot decided as it did, in its own words"),
    ("never mind · forget it · cancel that", "drop the request the robot is still asking about"),
    ("yes · no · not sure", "answer the robot's question (is an adult with you? an allergy?)"),
    ("to chop onions · for a cake", "say what an object is for, when the robot asks"),
    ("hello · thanks · what can you do?", "a greeting, thanks, and the robot's own help"),
)
"""Things to say besides requests (the tests say all but yes/no and check the dialogue's answer)."""


class CommandError(Exception):
    """A slash command the app cannot carry out; the message says why, for the conversation."""


T = TypeVar("T")


def _read(parse: Callable[..., T], *args: Any) -> T:
    """A sensor word read by :mod:`assistant.sensors` (their one home); its error, for the conversation."""
    try:
        return parse(*args)
    except InputError as exc:
        raise CommandError(str(exc)) from exc


class SlashCommands:
    """The slash commands, mixed into :class:`~assistant.chat.app.ChatApp` (their one home)."""

    # The app's state and views, as the commands use them.
    profiles: Any
    household: Any
    manager: Any
    sensors: Any
    store: Any
    session_id: str
    conversation: Any
    set_sensors: Callable[..., None]
    set_emotion: Callable[..., None]
    advance_clock: Callable[[timedelta], None]
    action_help: Callable[[], None]
    action_quit: Callable[[], Any]
    call_later: Callable[..., Any]

    def run_command(self, line: str) -> None:
        """Run a slash command; an unknown command or a bad argument gets a clear note."""
        name, _, rest = line[1:].strip().partition(" ")
        name, rest = name.lower(), rest.strip()
        known = {c.name for c in COMMANDS}
        handler: Callable[[str], str | None] | None = (
            getattr(self, f"command_{name}") if name in known else None
        )
        log = self.conversation
        if handler is None:
            names = [c.name for c in COMMANDS]
            near = difflib.get_close_matches(name, names, n=1)
            hint = f" Did you mean /{near[0]}?" if near else ""
            log.note(
                f"/{name}: no such command.{hint} Commands: {', '.join('/' + n for n in names)}", kind="error"
            )
            return
        try:
            result = handler(rest)
        except CommandError as exc:
            log.note(f"/{name}{' ' + rest if rest else ''}: {exc}", kind="error")
            return
        if result:
            log.note(result)

    def command_as(self, arg: str) -> None:
        """/as NAME: who is speaking."""
        self.set_sensors(speaker=_read(parse_speaker, self.household, arg))

    def command_feel(self, arg: str) -> None:
        """/feel NAME | V A | none: the emotion reading."""
        self.set_emotion(*_read(parse_feeling, self.profiles.emotions, arg))

    def command_room(self, arg: str) -> None:
        """/room NAME | none: the room the speaker is in."""
        self.set_sensors(room=_read(parse_room, arg))

    def command_adult(self, arg: str) -> None:
        """/adult yes|no|unknown: whether an adult is present."""
        self.set_sensors(adult_present=_read(parse_adult, arg))

    def command_wait(self, arg: str) -> None:
        """/wait DURATION: move the simulated clock on."""
        try:
            delta = parse_duration(arg)
        except ValueError as exc:
            raise CommandError(str(exc)) from exc
        if delta <= timedelta(0):
            raise CommandError("the clock only moves on")
        self.advance_clock(delta)

    def command_why(self, arg: str) -> str:
        """/why: the current speaker's own last decision, in words and in full."""
        decision = self.manager.last_decision_of(self.sensors.speaker)
        if decision is None:
            return NO_DECISION_YET
        return f"{why_reply(decision)}\n\n{reviewer_explanation(decision)}"

    def command_save(self, arg: str) -> str:
        """/save FILE [--force]: the session so far as a replayable transcript."""
        words = arg.split()
        force = "--force" in words
        path = " ".join(w for w in words if w != "--force")
        if not path:
            raise CommandError("say which file to write, e.g. /save session.yaml")
        try:
            record = self.store.session(self.session_id)
            transcript = session_transcript(record, self.profiles)
            written = write_output(Path(path).expanduser(), dump_transcript(transcript), force=force)
        except StoreError as exc:
            raise CommandError(str(exc)) from exc
        return f"Saved {len(record.turns)} turns to {written}; check it with `arbor replay {written}`."

    def command_help(self, arg: str) -> None:
        """/help: the help screen."""
        self.action_help()

    def command_quit(self, arg: str) -> None:
        """/quit: end the session and leave."""
        self.call_later(self.action_quit)


# --- the command palette -------------------------------------------------------------------


def palette_commands(app: Any) -> Iterator[SystemCommand]:
    # ``app`` is the ChatApp (typed loosely: app.py imports this module, not the other way).
    """The app's own entries for the command palette (ctrl+p), after Textual's (theme, quit, keys).

    Every slash command is there: one that takes no argument runs; one that does puts its
    start in the input line to finish, and its usual arguments (each member, emotion, room)
    are entries of their own, so typing "feel" or "kitchen" in the palette finds them.
    """

    def run(line: str) -> Callable[[], None]:
        return functools.partial(app.enqueue, line)

    for c in COMMANDS:
        if c.usage:
            yield SystemCommand(
                c.line,
                f"{c.summary} (type the rest in the input line)",
                functools.partial(app.prefill, f"/{c.name} "),
            )
        elif c.name not in ("help", "quit"):
            yield SystemCommand(c.line, c.summary, run(c.line))
    yield SystemCommand("Why? (f5)", "why the last decision came out as it did: /why", run("/why"))
    yield SystemCommand(
        "Save transcript (ctrl+s)", "write the session so far next to where the chat started", app.action_save
    )
    yield SystemCommand("Help (f1)", "every command, phrase and key: /help", app.action_help)
    yield SystemCommand(
        "History: earlier decision (f7)",
        "step back through this session's decisions",
        app.action_history_back,
    )
    yield SystemCommand(
        "History: later decision (f8)",
        "step forward through this session's decisions",
        app.action_history_forward,
    )
    yield SystemCommand(
        "History: latest decision",
        "the decision panel follows the conversation again",
        app.action_history_latest,
    )
    yield SystemCommand(
        "Panels (f6)", "show the next panel (narrow terminal) or hide/show the side panels", app.action_panels
    )
    for m in app.household.members:
        yield SystemCommand(
            f"/as {m.id}: {m.name} speaks",
            f"the identity sensor reports {m.name} ({app.household.group_of(m.id)})",
            run(f"/as {m.id}"),
        )
    yield SystemCommand(
        "/as unknown: an unknown person speaks", "the identity sensor recognises nobody", run("/as unknown")
    )
    grid = app.profiles.emotions
    for name, e in sorted(grid.emotions.items()):
        yield SystemCommand(
            f"/feel {name}",
            f"emotion reading {name}: {grid.zone(e.valence, e.arousal)} zone",
            run(f"/feel {name}"),
        )
    yield SystemCommand("/feel none", "no emotion reading (treated as the cautious zone)", run("/feel none"))
    for room in sorted(ROOMS):
        yield SystemCommand(f"/room {room}", f"the speaker is in the {room}", run(f"/room {room}"))
    yield SystemCommand("/room none", "the room is not sensed", run("/room none"))
    for word in ADULT_VALUES:
        yield SystemCommand(f"/adult {word}", f"adult present: {word}", run(f"/adult {word}"))
    for step in ("5m", "30m", "1h"):
        yield SystemCommand(f"/wait {step}", f"move the simulated clock on by {step}", run(f"/wait {step}"))


# --- help ----------------------------------------------------------------------------------

HELP_INTRO = (
    "Talk to the robot in the input line; play its sensors in the Sensors panel or with slash "
    "commands; the Decision panel shows a decision's tree, the readings it read, how the words "
    "were read, its reviewer explanation and the running cool-downs. Each turn is stored before "
    "its reply is shown. Under what you say, a dim line says how the robot read your words "
    "(the object, how it matched and a score, the sentence template). In the tree: ✔ success, "
    "✘ failure, … running, ○ not visited. The glossary below explains the codes and words of "
    "the reviewer explanation."
)


def help_sections(keys: list[tuple[str, str]]) -> list[tuple[str, list[tuple[str, str]]]]:
    """The help's tables: commands, things to say, keys (the keys given by the app), then the
    glossary the report has (group codes, zones, the explanation's words, node statuses) and
    how words are read (the match kinds of the dim line under each utterance)."""
    glossary = [
        (f"Glossary: {title}", [(e.term, e.meaning) for e in GLOSSARY if e.section == section])
        for section, title in GLOSSARY_SECTIONS.items()
    ]
    return [
        ("Commands", [(c.line, c.summary) for c in COMMANDS]),
        ("Things to say besides requests", list(PHRASES)),
        ("Keys", keys),
        *glossary,
        ("Glossary: How words are read", list(MATCH_KINDS.items())),
    ]


def help_text(keys: list[tuple[str, str]]) -> str:
    """The help as plain text (what a reader, and the tests, see)."""
    lines = ["Arbor chat", "", HELP_INTRO]
    for title, rows in help_sections(keys):
        lines += ["", title]
        lines += [f"  {left}  {right}" for left, right in rows]
    return "\n".join(lines)


def help_renderable(keys: list[tuple[str, str]]) -> RenderableType:
    """The help as shown: each table's left column never wraps, the right one wraps under itself."""
    parts: list[RenderableType] = [Text("Arbor chat", style="bold"), Text(""), Text(HELP_INTRO), Text("")]
    for title, rows in help_sections(keys):
        parts.append(Text(title, style="bold underline"))
        table = Table.grid(padding=(0, 2), expand=True)
        table.add_column(no_wrap=True, style="bold")
        table.add_column(ratio=1)
        for left, right in rows:
            table.add_row(left, right)
        parts += [table, Text("")]
    return Group(*parts)


class HelpScreen(ModalScreen[None]):
    """Commands, phrases and keys; arrows, page up/down, home and end scroll; escape, f1 or q close."""

    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("escape,f1,q", "close", "Close help"),
    ]

    def __init__(self, keys: list[tuple[str, str]]) -> None:
        super().__init__()
        self.keys = keys
        self.text = help_text(keys)
        """The help as plain text."""

    def compose(self) -> ComposeResult:
        with Vertical(id="help-box"):
            with VerticalScroll(id="help-scroll", can_focus=True):
                yield Static(help_renderable(self.keys), id="help-text")
            yield Static("↑ ↓ page up/down home end scroll · escape closes", id="help-keys")
            yield Button("Close", id="help-close", variant="primary", compact=True)

    def on_mount(self) -> None:
        self.query_one("#help-scroll").focus()

    def action_close(self) -> None:
        """Close the help screen."""
        self.dismiss()

    @on(Button.Pressed, "#help-close")
    def _close_pressed(self) -> None:
        self.dismiss()
