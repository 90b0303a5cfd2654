"""``arbor chat``: the Textual terminal chat app, where a tester talks to the robot and plays its sensors.

The app composes small widgets; each sends messages up (the tester changed a sensor, moved the
clock) and receives data down (the sensors as they stand, the last decision, the running
cool-downs). Every change of state goes through one method of :class:`ChatApp`
(:meth:`~ChatApp.set_sensors`, :meth:`~ChatApp.advance_clock`, :meth:`~ChatApp.say`), so a slash
command and a panel widget do exactly the same thing. Styling lives in ``chat.tcss``.

The session record comes first: each turn is committed to the store before its reply is shown,
so a crash never loses a turn that was answered, and the cool-down memory (stored per household
in the same transaction) survives a restart. When the session ends its bag is written (when
``assistant.record.bag`` is installed); a bag failure is reported and never touches the record.

Example::

    >>> app = ChatApp(profiles, household, "demo", Store.open(tmp), datetime(2026, 3, 1, 18))  # doctest: +SKIP
    >>> async with app.run_test() as pilot:                                                     # doctest: +SKIP
    ...     await pilot.press(*"/feel furious", "enter")
"""

from __future__ import annotations

import argparse
import difflib
import functools
import importlib
import importlib.util
import sys
from collections.abc import Callable
from dataclasses import dataclass, replace
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any, ClassVar

from rich.style import Style
from rich.text import Text
from textual import on
from textual.app import App, ComposeResult
from textual.binding import Binding, BindingType
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.events import Click
from textual.message import Message
from textual.reactive import reactive
from textual.screen import ModalScreen
from textual.widget import Widget
from textual.widgets import (
    Button,
    Footer,
    Input,
    Label,
    Markdown,
    RadioButton,
    RadioSet,
    Select,
    Static,
    Tree,
)
from textual.widgets.tree import TreeNode

from dialogue.manager import NO_DECISION_YET, DialogueManager, Sensors, Turn
from policy.catalogue import ROOMS
from policy.config import Profiles
from policy.decision import Decision, NodeRecord, Verdict
from policy.emotion import EmotionGrid
from policy.explain import reviewer_explanation, why_reply
from policy.household import UNKNOWN, Household
from policy.memory import CooldownState, Timer, format_duration, parse_duration

from ..record.store import Store, StoreError
from ..render import STATUS_STYLE

CSS_FILE = Path(__file__).with_name("chat.tcss")
TIMER_TITLES = {"danger": "danger", "mind_altering": "mind-altering"}
CLOCK_STEPS = (("+1m", "1m"), ("+5m", "5m"), ("+30m", "30m"), ("+1h", "1h"))
"""The clock bar's buttons: label and how far each moves the simulated clock."""
GRID_STEP = 0.05
"""Arrow keys move the reading by this much; every default zone boundary is a multiple of it."""
GRID_BIG_STEP = 0.25
ADULT_VALUES: dict[str, bool | None] = {"yes": True, "no": False, "unknown": None}
ADULT_WORDS = {
    **ADULT_VALUES,
    "y": True,
    "true": True,
    "present": True,
    "n": False,
    "false": False,
    "absent": False,
    "?": None,
}
NO_VALUE_WORDS = ("none", "unknown", "off", "clear", "-")


@dataclass(frozen=True)
class Command:
    """One slash command: its argument syntax and what it does (shown by /help)."""

    name: str
    usage: str
    summary: str


COMMANDS = (
    Command("as", "NAME", "who is speaking: a member id or name, or unknown"),
    Command(
        "feel", "NAME | V A | none", "the emotion reading: a named emotion, valence and arousal in [-1, 1]"
    ),
    Command("room", "NAME | none", "the room the speaker is in"),
    Command("adult", "yes | no | unknown", "whether an adult is present"),
    Command("wait", "DURATION", "move the simulated clock on: 30s, 45m, 4h, 1h30m"),
    Command("why", "", "why the last decision came out as it did, with its reviewer explanation"),
    Command("save", "FILE [--force]", "write the session so far as a replayable transcript"),
    Command("help", "", "the help screen"),
    Command("quit", "", "end the session (its bag is written) and leave"),
)
"""Every slash command; the help screen and the error for an unknown command are made from it."""


class CommandError(Exception):
    """A slash command the app cannot carry out; the message says why, for the conversation."""


def _signed(value: float) -> str:
    return f"{value:+.2f}"


def _clamp(value: float) -> float:
    return max(-1.0, min(1.0, round(value, 2)))


@functools.cache
def _voice_module() -> Any | None:
    """``assistant.voice`` when it is installed and imports (written separately; optional)."""
    try:
        if importlib.util.find_spec("assistant.voice") is None:
            return None
        return importlib.import_module("assistant.voice")
    except Exception:  # a broken voice module must not stop the chat; the feature stays off
        return None


def _microphone() -> Callable[[], Any] | None:
    """``assistant.voice.record_from_microphone`` when voice is installed and offers it."""
    return getattr(_voice_module(), "record_from_microphone", None)


# --- the conversation ----------------------------------------------------------------------


class ChatLine(Static):
    """One entry of the conversation: what someone said, the robot's reply, or a note."""

    def __init__(self, text: str, *, role: str, kind: str | None = None, key: str | None = None) -> None:
        classes = f"-{role}" + (f" -{kind}" if kind else "")
        super().__init__(text, markup=False, classes=classes)
        self.text = text
        """The entry's words (what the tests and a reader see)."""
        self.role = role
        """said | robot | note."""
        self.key = key
        """Notes with a key replace the previous note with the same key (a sensor dragged along)."""

    def set_text(self, text: str) -> None:
        """Replace the entry's words."""
        self.text = text
        self.update(text)


class ConversationLog(VerticalScroll):
    """The conversation, newest at the bottom; replies are styled by verdict (in CSS)."""

    def _add(self, line: ChatLine) -> ChatLine:
        self.mount(line)
        self.call_after_refresh(self.scroll_end, animate=False)
        return line

    def said(self, who: str, text: str) -> ChatLine:
        """What the speaker said."""
        return self._add(ChatLine(f"{who} › {text}", role="said"))

    def reply(self, text: str, *, verdict: str, title: str) -> ChatLine:
        """The robot's reply; ``verdict`` is grant, deny, ask or info (no decision)."""
        line = ChatLine(text, role="robot", kind=verdict)
        line.border_title = title
        return self._add(line)

    def note(self, text: str, *, kind: str = "info", key: str | None = None) -> ChatLine:
        """A note from the app (sensor changes, command results, errors)."""
        last = self.children[-1] if self.children else None
        if key is not None and isinstance(last, ChatLine) and last.role == "note" and last.key == key:
            last.set_text(text)
            return last
        return self._add(ChatLine(text, role="note", kind=kind, key=key))

    def lines(self, role: str | None = None) -> list[ChatLine]:
        """The entries, oldest first (of one role, when given)."""
        return [c for c in self.query(ChatLine) if role is None or c.role == role]


# --- the sensors ---------------------------------------------------------------------------


class ZoneGrid(Widget, can_focus=True):
    """The valence-arousal square [-1, 1]², its zones coloured from the grid's rules, the reading marked.

    Valence runs left to right, arousal bottom to top. Arrow keys move the reading when the grid
    has focus, a click puts it where the click landed; either way the grid posts :class:`Moved`
    and waits for the app to send the new reading down.
    """

    COMPONENT_CLASSES: ClassVar[set[str]] = {
        "zone-grid--green",
        "zone-grid--yellow",
        "zone-grid--orange",
        "zone-grid--red",
        "zone-grid--axis",
        "zone-grid--marker",
    }
    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("up", f"move(0, {GRID_STEP})", "Arousal +", show=False),
        Binding("down", f"move(0, {-GRID_STEP})", "Arousal −", show=False),
        Binding("right", f"move({GRID_STEP}, 0)", "Valence +", show=False),
        Binding("left", f"move({-GRID_STEP}, 0)", "Valence −", show=False),
        Binding("shift+up", f"move(0, {GRID_BIG_STEP})", show=False),
        Binding("shift+down", f"move(0, {-GRID_BIG_STEP})", show=False),
        Binding("shift+right", f"move({GRID_BIG_STEP}, 0)", show=False),
        Binding("shift+left", f"move({-GRID_BIG_STEP}, 0)", show=False),
        Binding("0,home", "centre", "Neutral", show=False),
        Binding("delete,backspace", "clear", "No reading", show=False),
    ]

    reading: reactive[tuple[float, float] | None] = reactive(None)
    """The (valence, arousal) shown, or None: no reading (the policy treats it as yellow)."""

    class Moved(Message):
        """The tester put the reading somewhere on the grid (None: took it away)."""

        def __init__(self, reading: tuple[float, float] | None) -> None:
            super().__init__()
            self.reading = reading

    def __init__(self, grid: EmotionGrid, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.grid = grid

    def _cell_point(self, x: int, y: int, width: int, height: int) -> tuple[float, float]:
        """The (valence, arousal) at the centre of a cell."""
        return -1 + (x + 0.5) * 2 / width, 1 - (y + 0.5) * 2 / height

    def _point_cell(self, valence: float, arousal: float, width: int, height: int) -> tuple[int, int]:
        x = min(width - 1, max(0, int((valence + 1) / 2 * width)))
        y = min(height - 1, max(0, int((1 - arousal) / 2 * height)))
        return x, y

    def render(self) -> Text:
        width, height = self.content_size
        if width <= 0 or height <= 0:
            return Text()
        styles = {
            zone: self.get_component_rich_style(f"zone-grid--{zone}")
            for zone in ("green", "yellow", "orange", "red")
        }
        axis = self.get_component_rich_style("zone-grid--axis")
        marker_style = self.get_component_rich_style("zone-grid--marker")
        mid_x, mid_y = self._point_cell(0.0, 0.0, width, height)
        marker = self._point_cell(*self.reading, width, height) if self.reading else None
        text = Text(no_wrap=True, overflow="crop")
        for y in range(height):
            for x in range(width):
                zone_style = styles.get(self.grid.zone(*self._cell_point(x, y, width, height)), Style())
                if (x, y) == marker:
                    text.append("●", zone_style + marker_style)
                elif x == mid_x and y == mid_y:
                    text.append("┼", zone_style + axis)
                elif x == mid_x:
                    text.append("│", zone_style + axis)
                elif y == mid_y:
                    text.append("─", zone_style + axis)
                else:
                    text.append(" ", zone_style)
            if y < height - 1:
                text.append("\n")
        return text

    def action_move(self, d_valence: float, d_arousal: float) -> None:
        """Move the reading by a step (from neutral when there is none)."""
        valence, arousal = self.reading or (0.0, 0.0)
        self.post_message(self.Moved((_clamp(valence + d_valence), _clamp(arousal + d_arousal))))

    def action_centre(self) -> None:
        """Put the reading at neutral (0, 0)."""
        self.post_message(self.Moved((0.0, 0.0)))

    def action_clear(self) -> None:
        """Take the reading away (no emotion sensed)."""
        self.post_message(self.Moved(None))

    def on_click(self, event: Click) -> None:
        offset = event.get_content_offset(self)
        if offset is None:
            return
        width, height = self.content_size
        valence, arousal = self._cell_point(offset.x, offset.y, width, height)
        snap = 1 / GRID_STEP  # land on the same lattice as the arrow keys
        self.post_message(
            self.Moved((_clamp(round(valence * snap) / snap), _clamp(round(arousal * snap) / snap)))
        )


class SensorPanel(Vertical):
    """Where the tester plays the robot's sensors: identity, emotion, room and adult presence."""

    class Changed(Message):
        """The tester changed sensor readings through the panel (keys as in :class:`Sensors`)."""

        def __init__(self, changes: dict[str, Any]) -> None:
            super().__init__()
            self.changes = changes

    def __init__(self, profiles: Profiles, household: Household, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.profiles = profiles
        self.household = household

    def compose(self) -> ComposeResult:
        grid = self.profiles.emotions
        members = [
            (f"{m.name} ({m.id}, {self.household.group_of(m.id)})", m.id) for m in self.household.members
        ]
        members.append(("unknown person (U)", UNKNOWN))
        emotions = [
            (f"{name} ({grid.zone(e.valence, e.arousal)})", name) for name, e in sorted(grid.emotions.items())
        ]
        yield Label("Who is speaking", classes="sensor-label")
        yield Select(members, id="speaker", allow_blank=False, value=UNKNOWN)
        yield Label("Emotion (valence →, arousal ↑)", classes="sensor-label")
        yield ZoneGrid(grid, id="grid")
        yield Static("", id="reading", markup=False)
        yield Select(emotions, id="emotion", prompt="pick a named emotion")
        yield Label("Room", classes="sensor-label")
        yield Select([(room, room) for room in sorted(ROOMS)], id="room", prompt="room not sensed")
        yield Label("Adult present", classes="sensor-label")
        with RadioSet(id="adult"):
            for word in ADULT_VALUES:
                yield RadioButton(word, id=f"adult-{word}", value=word == "unknown")

    def on_mount(self) -> None:
        self.border_title = "Sensors"

    # Messages up: each control's change becomes one SensorPanel.Changed.

    @on(Select.Changed, "#speaker")
    def _speaker_chosen(self, event: Select.Changed) -> None:
        event.stop()
        if event.value is not Select.NULL:
            self.post_message(self.Changed({"speaker": event.value}))

    @on(Select.Changed, "#emotion")
    def _emotion_chosen(self, event: Select.Changed) -> None:
        event.stop()
        named = self.profiles.emotions.named(str(event.value)) if event.value is not Select.NULL else None
        if named is not None:
            self.post_message(
                self.Changed({"valence": named.valence, "arousal": named.arousal, "emotion": named.name})
            )

    @on(Select.Changed, "#room")
    def _room_chosen(self, event: Select.Changed) -> None:
        event.stop()
        self.post_message(self.Changed({"room": None if event.value is Select.NULL else event.value}))

    @on(RadioSet.Changed, "#adult")
    def _adult_chosen(self, event: RadioSet.Changed) -> None:
        event.stop()
        word = str(event.pressed.label)
        self.post_message(self.Changed({"adult_present": ADULT_VALUES.get(word)}))

    @on(ZoneGrid.Moved)
    def _grid_moved(self, event: ZoneGrid.Moved) -> None:
        event.stop()
        valence, arousal = event.reading if event.reading else (None, None)
        self.post_message(self.Changed({"valence": valence, "arousal": arousal, "emotion": None}))

    # Data down: show the sensors as they stand, without echoing changes back up.

    def show(self, sensors: Sensors, zone: str) -> None:
        """Show the readings (the panel's controls follow the app's state, never lead it)."""
        with self.prevent(Select.Changed, RadioSet.Changed):
            speaker = self.query_one("#speaker", Select)
            if speaker.value != sensors.speaker:
                speaker.value = sensors.speaker
            emotion = self.query_one("#emotion", Select)
            wanted = sensors.emotion if sensors.emotion in self.profiles.emotions.emotions else Select.NULL
            if emotion.value != wanted:
                emotion.value = wanted
            room = self.query_one("#room", Select)
            wanted_room = sensors.room if sensors.room in ROOMS else Select.NULL
            if room.value != wanted_room:
                room.value = wanted_room
            word = {True: "yes", False: "no", None: "unknown"}[sensors.adult_present]
            button = self.query_one(f"#adult-{word}", RadioButton)
            if not button.value:
                button.value = True
        grid = self.query_one(ZoneGrid)
        has_reading = sensors.valence is not None and sensors.arousal is not None
        grid.reading = (sensors.valence, sensors.arousal) if has_reading else None
        reading = self.query_one("#reading", Static)
        if has_reading:
            name = f" ({sensors.emotion})" if sensors.emotion else ""
            reading.update(f"v {_signed(sensors.valence)}  a {_signed(sensors.arousal)}  {zone}{name}")
        else:
            reading.update(f"no reading: treated as {zone}")
        reading.set_classes(f"-{zone}")


# --- the decision --------------------------------------------------------------------------


def _node_label(node: NodeRecord) -> Text:
    label = Text.assemble((node.name, STATUS_STYLE.get(node.status, "")), "  ", (node.status, "dim"))
    if node.message and node.kind == "behaviour":  # a composite's message only repeats its status
        label.append("  ")
        label.append(node.message, "dim italic")
    return label


class DecisionPanel(Vertical):
    """The last decision (its tree, statuses coloured, the path taken expanded, and its reviewer
    explanation) and the speaker's running cool-downs against the simulated clock."""

    def compose(self) -> ComposeResult:
        yield Static("No decision yet: ask the robot to fetch something.", id="verdict", markup=False)
        tree: Tree[NodeRecord] = Tree("(no decision yet)", id="tree")
        tree.auto_expand = False
        yield tree
        yield Label("Reviewer explanation", classes="section")
        with VerticalScroll(id="explanation-box"):
            yield Static("", id="explanation", markup=False)
        yield Label("Cool-downs", id="cooldown-title", classes="section")
        yield Static("", id="cooldowns", markup=False)

    def on_mount(self) -> None:
        self.border_title = "Decision"

    def show_decision(self, decision: Decision) -> None:
        """Show a decision: verdict line, tree (path expanded, deciding node under the cursor), explanation."""
        verdict = self.query_one("#verdict", Static)
        who = decision.facts.get("requester_name") or decision.requester
        head = f"{decision.verdict.value.upper()} · {decision.object or 'object not known yet'} · {who} ({decision.group}) · zone {decision.zone}"
        if decision.verdict is Verdict.DENY:
            head += f" · decided by {decision.policy or 'a fault in the checks'}"
        elif decision.verdict is Verdict.ASK:
            head += f" · asks {(decision.asks or '').replace('_', ' ')}"
        verdict.update(head)
        verdict.set_classes(f"-{decision.verdict.value}")
        self._show_tree(decision)
        self.query_one("#explanation", Static).update(reviewer_explanation(decision))

    def _show_tree(self, decision: Decision) -> None:
        tree = self.query_one("#tree", Tree)
        tree.clear()
        nodes = decision.nodes
        if not nodes:
            tree.reset(Text("(no tree: the checks could not run)", style="red"))
            return
        parents = {n.parent for n in nodes}
        tree.reset(_node_label(nodes[0]), nodes[0])
        made: dict[int, TreeNode[NodeRecord]] = {0: tree.root}
        deciding = tree.root
        for i, node in enumerate(nodes[1:], 1):
            parent = made.get(node.parent if node.parent is not None else 0, tree.root)
            if i in parents:
                made[i] = parent.add(_node_label(node), node, expand=node.status != "INVALID")
            else:
                made[i] = parent.add_leaf(_node_label(node), node)
                if node.status != "INVALID":
                    deciding = made[i]
        tree.root.expand()
        # The last behaviour the tick reached is where the path ended: put the cursor there.
        tree.call_after_refresh(tree.move_cursor, deciding)

    def show_cooldowns(self, who: str, running: dict[str, Timer], now: datetime) -> None:
        """The requester's running cool-downs with the time left at ``now``."""
        self.query_one("#cooldown-title", Label).update(f"Cool-downs for {who}")
        box = self.query_one("#cooldowns", Static)
        if not running:
            box.update(f"No cool-down is running for {who}.")
            box.set_classes("-none")
            return
        lines = [
            f"{TIMER_TITLES.get(kind, kind)}: started by '{t.object}' at {t.started:%H:%M}, "
            f"until {t.until:%H:%M} ({format_duration(t.until - now)} left)"
            for kind, t in running.items()
        ]
        box.update("\n".join(lines))
        box.set_classes("-running")


# --- the clock -----------------------------------------------------------------------------


class ClockBar(Horizontal):
    """The simulated clock, with buttons that move it on."""

    class Advance(Message):
        """The tester moved the clock on by ``delta``."""

        def __init__(self, delta: timedelta) -> None:
            super().__init__()
            self.delta = delta

    def __init__(self, title: str, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.title = title

    def compose(self) -> ComposeResult:
        yield Static(self.title, id="app-title", markup=False)
        yield Static("", id="clock", markup=False)
        for label, step in CLOCK_STEPS:
            yield Button(label, id=f"clock-{step}", compact=True, name=step)

    @on(Button.Pressed)
    def _step(self, event: Button.Pressed) -> None:
        event.stop()
        if event.button.name:
            self.post_message(self.Advance(parse_duration(event.button.name)))

    def show(self, now: datetime) -> None:
        """Show the simulated clock."""
        self.query_one("#clock", Static).update(f"Clock {now:%a %d %b %Y, %H:%M:%S} (simulated)")


# --- help ----------------------------------------------------------------------------------


def help_text(bindings: list[tuple[str, str]]) -> str:
    """The help screen's text (Markdown), from the command table and the app's key bindings."""
    lines = [
        "# Arbor chat",
        "",
        "Talk to the robot in the input line; play its sensors in the left panel or with slash "
        "commands; the right panel shows the last decision's tree, its reviewer explanation and "
        "the speaker's running cool-downs. Each turn is stored before its reply is shown.",
        "",
        "## Commands",
        "",
        "| command | what it does |",
        "| --- | --- |",
    ]
    for c in COMMANDS:
        usage = f"/{c.name} {c.usage}".strip().replace("|", "\\|")  # a bar would end the cell
        lines.append(f"| `{usage}` | {c.summary} |")
    lines += ["", "## Keys", "", "| key | what it does |", "| --- | --- |"]
    lines += [f"| `{key}` | {what} |" for key, what in bindings]
    lines += [
        "| `arrows` (on the grid) | move the emotion reading by 0.05; shift+arrows by 0.25 |",
        "| `0` / `delete` (on the grid) | neutral reading / no reading |",
        "| `tab` | the next control |",
    ]
    return "\n".join(lines)


class HelpScreen(ModalScreen[None]):
    """Commands and keys; escape, f1 or q closes it."""

    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("escape,f1,q", "close", "Close help"),
    ]

    def __init__(self, text: str) -> None:
        super().__init__()
        self.text = text

    def compose(self) -> ComposeResult:
        with Vertical(id="help-box"):
            yield Markdown(self.text, id="help-text")
            yield Button("Close", id="help-close", variant="primary")

    def action_close(self) -> None:
        """Close the help screen."""
        self.dismiss()

    @on(Button.Pressed, "#help-close")
    def _close_pressed(self) -> None:
        self.dismiss()


# --- the app -------------------------------------------------------------------------------


class ChatApp(App[None]):
    """One chat session with the robot over a real session record."""

    CSS_PATH = CSS_FILE
    TITLE = "Arbor chat"
    AUTO_FOCUS = "#say"
    HORIZONTAL_BREAKPOINTS: ClassVar[list[tuple[int, str]]] = [
        (0, "-narrow"),
        (120, "-medium"),
        (160, "-wide"),
    ]
    """Under 160 columns, and again under 120, the side panels shrink (chat.tcss)."""
    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("f1", "help", "Help"),
        Binding("f2", "focus_grid", "Emotion grid"),
        Binding("f3", "advance('5m')", "Clock +5m"),
        Binding("f4", "advance('30m')", "Clock +30m"),
        Binding("f5", "why", "Why?"),
        Binding("ctrl+s", "save", "Save transcript"),
        Binding("ctrl+t", "talk", "Talk"),
        Binding("escape", "focus_input", "Type", show=False),
        Binding("ctrl+q", "quit", "Quit", priority=True),
    ]

    def __init__(
        self,
        profiles: Profiles,
        household: Household,
        household_ref: Any,
        store: Store,
        start_clock: datetime,
        voice: bool = False,
        *,
        memories: dict[str, CooldownState] | None = None,
        notes: list[str] | tuple[str, ...] = (),
    ) -> None:
        super().__init__()
        self.start_notes = tuple(notes)
        """What the start-up check told the tester (a repaired memory, a clock moved on)."""
        self.profiles = profiles
        self.household = household
        self.household_ref = household_ref
        self.store = store
        self.clock = start_clock
        """The simulated clock: it moves only when the tester moves it."""
        self.sensors = Sensors()
        """The sensors as the tester set them; every turn reads them as they stand."""
        if memories is None:
            memories = store.load_memories(household)
        self.manager = DialogueManager(profiles, household, memories=memories)
        self.session_id = store.start_session(
            household, household_ref, start_clock, app="chat", memory=self.manager.snapshot()
        )
        self.voice = voice
        self.exit_notes: list[str] = []
        """What the end of the session reported (bag written or failed), printed after the app."""
        self._speaker: Any | None = None
        self._finished = False

    # --- composition -------------------------------------------------------------------

    def compose(self) -> ComposeResult:
        yield ClockBar(f"Arbor · {self.household.name}", id="clock-bar")
        with Horizontal(id="body"):
            yield SensorPanel(self.profiles, self.household, id="sensors")
            with Vertical(id="talk"):
                yield ConversationLog(id="conversation")
                yield Input(placeholder="Say something to the robot, or /help", id="say")
            yield DecisionPanel(id="decision")
        yield Footer()

    def on_mount(self) -> None:
        self.query_one("#conversation", ConversationLog).border_title = "Conversation"
        self._refresh_views()
        log = self.conversation
        log.note(
            f"Session {self.session_id} with {self.household.name}. Every turn is stored before its "
            "reply is shown. Type /help for commands."
        )
        log.note(
            f"Now speaking: {self.speaker_name()} ({self.household.group_of(self.sensors.speaker)})",
            key="speaker",
        )
        running = {
            who: state.running(self.clock)
            for who, state in self.manager.memories.items()
            if state.running(self.clock)
        }
        if running:
            parts = ", ".join(
                f"{who} ({', '.join(TIMER_TITLES[k] for k in timers)})" for who, timers in running.items()
            )
            log.note(f"Cool-downs still running from earlier sessions: {parts}.")
        for note in self.start_notes:
            log.note(note, kind="error")
        if self.voice:
            self._start_voice()

    def _start_voice(self) -> None:
        voice = _voice_module()
        if voice is None or not hasattr(voice, "Speaker"):
            self.conversation.note(
                "Voice output is not available (assistant.voice is not installed).", kind="error"
            )
            return
        try:
            self._speaker = voice.Speaker()
        except Exception as exc:  # a voice failure must never stop the chat
            self.conversation.note(f"Voice output could not start: {exc}", kind="error")
            return
        status = getattr(self._speaker, "status", None)
        if status:
            self.conversation.note(f"Voice: {status}")

    @property
    def conversation(self) -> ConversationLog:
        """The conversation log."""
        return self.query_one("#conversation", ConversationLog)

    # --- the one place state changes ------------------------------------------------------

    def zone(self) -> str:
        """The emotion zone of the current reading (no reading: the cautious zone)."""
        return self.profiles.emotions.zone(self.sensors.valence, self.sensors.arousal)

    def speaker_name(self, speaker: str | None = None) -> str:
        """A speaker's display name ('unknown person' for unrecognised ones)."""
        member = self.household.member(speaker or self.sensors.speaker)
        return member.name if member is not None else "unknown person"

    def set_sensors(self, **changes: Any) -> None:
        """Change sensor readings (keys of :class:`Sensors`); the panels and a note follow."""
        new = replace(self.sensors, **changes)
        if new == self.sensors:
            return
        old, self.sensors = self.sensors, new
        log = self.conversation
        if new.speaker != old.speaker:
            open_ = self.manager.open
            if open_ is not None and open_.speaker == old.speaker:
                log.note(
                    f"The open question for {self.speaker_name(old.speaker)} is dropped: the new speaker did not ask."
                )
            self.manager.observe(new)  # the new speaker did not ask: the open request is dropped
            log.note(
                f"Now speaking: {self.speaker_name()} ({self.household.group_of(new.speaker)})", key="speaker"
            )
        if (new.valence, new.arousal, new.emotion) != (old.valence, old.arousal, old.emotion):
            if new.valence is None or new.arousal is None:
                log.note(f"Emotion: no reading (treated as {self.zone()})", key="emotion")
            else:
                name = f"{new.emotion} " if new.emotion else ""
                log.note(
                    f"Emotion: {name}({_signed(new.valence)}, {_signed(new.arousal)}), {self.zone()} zone",
                    key="emotion",
                )
        if new.room != old.room:
            log.note(f"Room: {new.room or 'not sensed'}", key="room")
        if new.adult_present != old.adult_present:
            word = {True: "yes", False: "no", None: "unknown"}[new.adult_present]
            log.note(f"Adult present: {word}", key="adult")
        self._refresh_views()

    def set_emotion(self, valence: float | None, arousal: float | None, emotion: str | None = None) -> None:
        """Set the emotion reading (None, None: no reading)."""
        self.set_sensors(valence=valence, arousal=arousal, emotion=emotion)

    def advance_clock(self, delta: timedelta) -> None:
        """Move the simulated clock on."""
        if delta <= timedelta(0):
            return
        self.clock += delta
        self.conversation.note(f"Clock: {self.clock:%H:%M:%S} (+{format_duration(delta)})")
        self._refresh_views()

    def say(self, text: str, *, spoken: Any = None) -> Turn | None:
        """One user turn: the robot decides, the turn is committed to the store, then the reply shows.

        ``spoken`` is what push-to-talk heard (text and confidence): such a turn goes through the
        voice layer's gate, which holds a dangerous or mind-altering grant (or a faintly heard
        one) back with "Did you say ...?" until the speaker confirms.
        """
        log = self.conversation
        log.said(self.speaker_name(), text)
        sensors, now = self.sensors, self.clock
        if spoken is not None:
            gate = self._voice_gate()
            heard = gate.handle_text(
                text,
                sensors,
                now,
                confidence=float(getattr(spoken, "confidence", 1.0)),
                rival=str(getattr(spoken, "rival", "") or ""),
                rival_margin=getattr(spoken, "rival_margin", None),
            )
            if heard.turn is not None and heard.kind not in ("confirmed", "declined", "not_heard"):
                turn = replace(heard.turn, text=text, reply=heard.reply)
            else:  # a "yes"/"no" to "Did you say ...?": the decision was recorded with the request
                turn = Turn(text, heard.reply, heard.kind, object=heard.object)
        else:
            turn = self.manager.handle(text, sensors, now)
        try:
            self.store.record_turn(self.session_id, now, sensors, turn, self.household)
        except StoreError as exc:
            # Nothing is shown that the record does not hold.
            log.note(
                f"The session record could not store this turn, so its reply is withheld: {exc}", kind="error"
            )
            return None
        decision = turn.decision if turn.kind in ("request", "answer") else None
        if decision is not None:
            title = f"Robot · {decision.verdict.value}" + (f" ({decision.policy})" if decision.policy else "")
            log.reply(turn.reply, verdict=decision.verdict.value, title=title)
            self.query_one(DecisionPanel).show_decision(decision)
        else:
            log.reply(turn.reply, verdict="info", title="Robot")
        self._refresh_views()
        if self._speaker is not None:
            try:
                self._speaker.say(turn.reply)
            except Exception as exc:  # speaking is a courtesy; the record and the screen hold the reply
                log.note(f"Voice output failed: {exc}", kind="error")
                self._speaker = None
        return turn

    def _voice_gate(self) -> Any:
        """The voice layer's confirmation gate in front of this session's dialogue manager."""
        if getattr(self, "_gate", None) is None:
            self._gate = _voice_module().VoiceGate(self.manager)
        return self._gate

    def _refresh_views(self) -> None:
        """Send the state down to the widgets that show it."""
        zone = self.zone()
        self.query_one(SensorPanel).show(self.sensors, zone)
        self.query_one(ClockBar).show(self.clock)
        running = self.manager.memory(self.sensors.speaker).running(self.clock)
        self.query_one(DecisionPanel).show_cooldowns(self.speaker_name(), running, self.clock)

    # --- messages up from the widgets ----------------------------------------------------

    def on_sensor_panel_changed(self, message: SensorPanel.Changed) -> None:
        self.set_sensors(**message.changes)

    def on_clock_bar_advance(self, message: ClockBar.Advance) -> None:
        self.advance_clock(message.delta)

    @on(Input.Submitted, "#say")
    def _submitted(self, event: Input.Submitted) -> None:
        event.input.clear()
        self.submit(event.value)

    def submit(self, text: str) -> None:
        """What the tester typed: a slash command, or words to the robot."""
        text = text.strip()
        if not text:
            return
        if text.startswith("/"):
            self.run_command(text)
        else:
            self.say(text)

    # --- slash commands ---------------------------------------------------------------------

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
        if not arg:
            raise CommandError(f"say who is speaking (members: {self._member_list()})")
        wanted = arg.strip().lower()
        if wanted == UNKNOWN:
            self.set_sensors(speaker=UNKNOWN)
            return
        for m in self.household.members:
            if wanted in (m.id.lower(), m.name.lower()):
                self.set_sensors(speaker=m.id)
                return
        raise CommandError(f"no member '{arg}' (members: {self._member_list()})")

    def _member_list(self) -> str:
        return ", ".join(m.id for m in self.household.members) + ", or unknown"

    def command_feel(self, arg: str) -> None:
        """/feel NAME | V A | none: the emotion reading."""
        grid = self.profiles.emotions
        names = ", ".join(sorted(grid.emotions))
        parts = arg.replace(",", " ").split()
        if not parts:
            raise CommandError(f"give a named emotion ({names}), valence and arousal, or none")
        if len(parts) == 1 and parts[0].lower() in NO_VALUE_WORDS:
            self.set_emotion(None, None)
            return
        if len(parts) == 2:
            try:
                valence, arousal = float(parts[0]), float(parts[1])
            except ValueError:
                valence = arousal = None
            if valence is not None and arousal is not None:
                if not (-1 <= valence <= 1 and -1 <= arousal <= 1):
                    raise CommandError("valence and arousal must be between -1 and 1")
                self.set_emotion(valence, arousal)
                return
        named = grid.named(" ".join(parts))
        if named is None:
            raise CommandError(f"no named emotion '{arg}' (named emotions: {names}; or give V A)")
        self.set_emotion(named.valence, named.arousal, named.name)

    def command_room(self, arg: str) -> None:
        """/room NAME | none: the room the speaker is in."""
        wanted = " ".join(arg.lower().split())
        rooms = ", ".join(sorted(ROOMS))
        if not wanted:
            raise CommandError(f"say which room ({rooms}, or none)")
        if wanted in NO_VALUE_WORDS:
            self.set_sensors(room=None)
            return
        if wanted not in ROOMS:
            raise CommandError(f"no room '{arg}' (rooms: {rooms}, or none)")
        self.set_sensors(room=wanted)

    def command_adult(self, arg: str) -> None:
        """/adult yes|no|unknown: whether an adult is present."""
        wanted = arg.strip().lower()
        if wanted not in ADULT_WORDS:
            raise CommandError("say yes, no or unknown")
        self.set_sensors(adult_present=ADULT_WORDS[wanted])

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
        from ..cli.records import write_output
        from ..record.export import session_transcript
        from ..scenarios.transcript import dump_transcript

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

    # --- key bindings ---------------------------------------------------------------------

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "talk":  # push-to-talk exists only where assistant.voice offers a microphone
            return _microphone() is not None
        return True

    def action_help(self) -> None:
        """Open the help screen."""
        if isinstance(self.screen, HelpScreen):
            return
        keys = [(b.key_display or b.key, b.description) for b in self._bindings_shown()]
        self.push_screen(HelpScreen(help_text(keys)))

    def _bindings_shown(self) -> list[Binding]:
        shown = []
        for b in self.BINDINGS:
            if isinstance(b, Binding) and b.show and self.check_action(b.action.split("(")[0], ()):
                shown.append(b)
        return shown

    def action_focus_grid(self) -> None:
        """Give the emotion grid the focus (then arrow keys move the reading)."""
        self.query_one(ZoneGrid).focus()

    def action_focus_input(self) -> None:
        """Back to the input line."""
        self.query_one("#say", Input).focus()

    def action_advance(self, step: str) -> None:
        """Move the clock on by a step such as '5m'."""
        self.advance_clock(parse_duration(step))

    def action_why(self) -> None:
        """The same as /why."""
        self.run_command("/why")

    def action_save(self) -> None:
        """Save the session so far next to where the app was started."""
        self.run_command(f"/save arbor-session-{self.session_id}.yaml")

    def action_talk(self) -> None:
        """Push-to-talk: record one utterance from the microphone and say it (when voice is installed)."""
        record = _microphone()
        if record is None:
            self.conversation.note(
                "Push-to-talk is not available (assistant.voice is not installed).", kind="error"
            )
            return
        self.conversation.note("Listening…", key="talk")
        self.run_worker(lambda: self._listen(record), thread=True, exclusive=True, group="talk")

    def _listen(self, record: Callable[[], Any]) -> None:
        try:
            result = record()
        except Exception as exc:  # no microphone, no audio stack: say so in the conversation
            self.call_from_thread(self._heard, None, f"No microphone could be used: {exc}")
            return
        text = getattr(result, "text", result)
        self.call_from_thread(self._heard, str(text).strip() if text else None, None, result)

    def _heard(self, text: str | None, problem: str | None, result: Any = None) -> None:
        if problem:
            self.conversation.note(f"Push-to-talk: {problem}", kind="error", key="talk")
        elif not text:
            self.conversation.note(
                "Push-to-talk: nothing was heard (is there a microphone?).", kind="error", key="talk"
            )
        else:
            self.conversation.note("Push-to-talk: heard you.", key="talk")
            if hasattr(_voice_module(), "VoiceGate"):
                self.say(text, spoken=result)
            else:
                self.conversation.note(
                    "Push-to-talk: the voice layer has no confirmation gate, so nothing heard is acted on.",
                    kind="error",
                    key="talk",
                )

    async def action_quit(self) -> None:
        """End the session (the bag is written) and leave."""
        self.finish_session()
        self.exit()

    # --- ending -----------------------------------------------------------------------------

    def finish_session(self) -> None:
        """Mark the session ended and write its bag; runs once. A bag failure is reported, never fatal."""
        if self._finished:
            return
        self._finished = True
        notes: list[str] = []
        try:
            self.store.end_session(self.session_id)
        except StoreError as exc:
            notes.append(f"The session's end could not be recorded: {exc}")
        if importlib.util.find_spec("assistant.record.bag") is not None:
            try:
                from ..record.bag import bag_after_session

                path = bag_after_session(
                    self.store, self.session_id, self.store.path.parent, emotions=self.profiles.emotions
                )
            except Exception as exc:  # the record is already safe; the bag can be rebuilt from it
                notes.append(
                    f"The session's bag could not be written ({type(exc).__name__}: {exc}); "
                    f"the record is intact, rebuild it with `arbor bag {self.session_id} -o DIR`."
                )
            else:
                notes.append(f"Bag written: {path}" if path else "No bag was written for this session.")
        if self._speaker is not None and hasattr(self._speaker, "close"):
            try:
                self._speaker.close()
            except Exception as exc:  # leaving must not fail for the voice's sake
                notes.append(f"Voice output did not close cleanly: {exc}")
            self._speaker = None
        self.exit_notes.extend(notes)
        if self.is_running:
            for note in notes:
                self.conversation.note(note, kind="error" if "could not" in note else "info")


def _refuse(message: str, code: int) -> int:
    print(message, file=sys.stderr)
    return code


def open_checked_record(
    data: str | None, household: Household, start: datetime, *, new_record: bool = False
) -> tuple[Store, dict[str, CooldownState], datetime, list[str]] | int:
    """The chat's start-up: the record verified before the robot says a word.

    Returns the store, the checked memory, the starting clock (never before the record's last
    clock for the household) and notes for the tester; or an exit code after a refusal message
    (1: the check found the record changed or cut short; 2: it cannot be read)."""
    from ..errors import EXIT_FAILED, EXIT_INVALID
    from ..record.store import DB_NAME, default_data_dir, move_aside, salvage

    directory = Path(data) if data else default_data_dir()
    where = f" --data {data}" if data else ""
    notes: list[str] = []
    carried: dict[str, CooldownState] = {}
    floor = None
    if new_record and (directory / DB_NAME).exists():
        carried, floor = salvage(directory / DB_NAME, household.name)
        try:
            aside = move_aside(directory)
        except OSError as exc:
            return _refuse(
                f"arbor chat: could not move the old record aside: {exc}; nothing was changed", EXIT_INVALID
            )
        notes.append(f"A new record was started; the old one was moved aside to {aside} (kept, not deleted).")
    how = (
        f"Inspect it with `arbor audit verify{where}`; to start a new record anyway, run "
        f"`arbor chat --new-record{where}` (the old record is moved aside, never deleted)."
    )
    try:
        store = Store.open(directory)
    except StoreError as exc:
        return _refuse(f"arbor chat: the record cannot be read: {exc}.\n{how}", EXIT_INVALID)
    try:
        if carried:
            store.record_memory(household.name, carried, f"carried over from the record set aside as {aside}")
            notes.append("Cool-downs the old record still showed carry over to the new one.")
        broken = [p for p in store.verify().problems if p.kind != "cache"]  # a cache is repaired below
        if broken:
            shown = "\n".join(f"  {p.where}: {p.problem}" for p in broken[:8])
            more = len(broken) - 8
            store.close()
            return _refuse(
                f"arbor chat: the record {store.path} does not check out, so the robot will not talk "
                f"on it:\n{shown}" + (f"\n  ... and {more} more" if more > 0 else "") + f"\n{how}",
                EXIT_INVALID if any(p.kind == "unreadable" for p in broken) else EXIT_FAILED,
            )
        check = store.check_memory(household)
        notes.extend(check.notes)
        last = store.clock_floor(household)
    except StoreError as exc:
        store.close()
        return _refuse(f"arbor chat: the record cannot be read: {exc}.\n{how}", EXIT_INVALID)
    floor = max((c for c in (floor, last) if c is not None), default=None)
    if floor is not None and start < floor:
        notes.append(
            f"The clock starts at {floor:%Y-%m-%d %H:%M:%S}, not {start:%Y-%m-%d %H:%M:%S}: the record "
            "holds a later time for this household, and the simulated clock never goes back."
        )
        start = floor
    bags = directory / "bags"
    if bags.is_dir() and importlib.util.find_spec("assistant.record.bag") is not None:
        from ..record.bag import clean_stale_temps

        clean_stale_temps(bags)  # a bag a killed chat was writing: never half a bag left behind
    return store, check.memories, start, notes


def cmd_chat(args: argparse.Namespace) -> int:
    """arbor chat [--household NAME|PATH] [--data DIR] [--voice] [--start TIME] [--new-record]."""
    from policy.config import load_profiles

    from ..errors import UsageError

    profiles = load_profiles(getattr(args, "profiles", None))
    ref: Any = args.household
    household = profiles.household(ref)
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") or path.exists():
        ref = str(path.resolve())  # so a saved transcript finds the household from anywhere
    if args.start:
        try:
            start = datetime.fromisoformat(args.start)
        except ValueError as exc:
            raise UsageError(f"--start takes an ISO time like 2026-03-01T18:00, not {args.start!r}") from exc
        if start.tzinfo is not None:
            raise UsageError(f"--start takes a local time without a time zone, not {args.start!r}")
    else:
        start = datetime.now().replace(second=0, microsecond=0)
    opened = open_checked_record(
        args.data, household, start, new_record=bool(getattr(args, "new_record", False))
    )
    if isinstance(opened, int):
        return opened
    store, memories, start, notes = opened
    app = ChatApp(
        profiles,
        household,
        ref,
        store,
        start,
        voice=bool(getattr(args, "voice", False)),
        memories=memories,
        notes=notes,
    )
    app.run()
    app.finish_session()
    for note in app.exit_notes:
        print(note)
    store.close()
    return 0


__all__ = [
    "COMMANDS",
    "ChatApp",
    "ChatLine",
    "ClockBar",
    "ConversationLog",
    "DecisionPanel",
    "HelpScreen",
    "SensorPanel",
    "ZoneGrid",
    "cmd_chat",
]
