"""The chat's widgets: the conversation, the input line, the sensor panel, the decision panel and the clock.

Each widget sends messages up (the tester changed a sensor, moved the clock, typed a line) and
receives data down (the sensors as they stand, the decision to show, the running cool-downs);
none of them changes the session's state itself. Styling lives in ``chat.tcss``.
"""

from __future__ import annotations

from datetime import datetime, timedelta
from typing import Any, ClassVar

from rich.console import Group, RenderableType
from rich.style import Style
from rich.table import Table
from rich.text import Text
from textual import events, on
from textual.app import ComposeResult
from textual.binding import Binding, BindingType
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.events import Click
from textual.message import Message
from textual.reactive import reactive
from textual.widget import Widget
from textual.widgets import Button, Input, Label, RadioButton, RadioSet, Select, Static, Tree
from textual.widgets.tree import TreeNode

from dialogue.manager import Sensors
from dialogue.understanding import reading_line, reading_lines
from policy.catalogue import ROOMS
from policy.config import Profiles
from policy.decision import Decision, NodeRecord, Verdict
from policy.emotion import EmotionGrid
from policy.explain import reviewer_explanation, status_words
from policy.household import UNKNOWN, Household
from policy.memory import Timer, format_duration, parse_duration

from ..render import STATUS_STYLE
from ..sensors import ADULT_WORDS
from .history import Step

TIMER_TITLES = {"danger": "danger", "mind_altering": "mind-altering"}
CLOCK_STEPS = (("+1m", "1m"), ("+5m", "5m"), ("+30m", "30m"), ("+1h", "1h"))
"""The clock bar's buttons: label and how far each moves the simulated clock."""
GRID_STEP = 0.05
"""Arrow keys move the reading by this much; every default zone boundary is a multiple of it."""
GRID_BIG_STEP = 0.25
ADULT_VALUES: dict[str, bool | None] = {w: ADULT_WORDS[w] for w in ("yes", "no", "unknown")}
"""The adult-present choices the panel shows (the words :mod:`assistant.sensors` reads)."""
ADULT_WORD = {value: word for word, value in ADULT_VALUES.items()}
STATUS_MARK = {"SUCCESS": "✔", "FAILURE": "✘", "RUNNING": "…", "INVALID": "○"}
"""The tree's mark for each node status (the colour says it too; the mark keeps labels short).
A node the tick did not visit also says so in words: "not visited"."""


def signed(value: float) -> str:
    """A reading as the panels show it: +0.40."""
    return f"{value:+.2f}"


def _clamp(value: float) -> float:
    return max(-1.0, min(1.0, round(value, 2)))


def describe_readings(sensors: Sensors, zone: str, emotions: EmotionGrid | None = None) -> str:
    """The readings in one line: emotion and zone, room, adult presence."""
    if sensors.valence is None or sensors.arousal is None:
        emotion = f"no emotion reading ({zone})"
    else:
        name = f"{sensors.emotion} " if sensors.emotion else ""
        emotion = f"{name}({signed(sensors.valence)}, {signed(sensors.arousal)}) {zone}"
    return f"{emotion} · room {sensors.room or 'not sensed'} · adult {ADULT_WORD[sensors.adult_present]}"


# --- the conversation ----------------------------------------------------------------------


class ChatLine(Static):
    """One entry of the conversation: what someone said, the robot's reply, or a note."""

    def __init__(self, text: str, *, role: str, kind: str | None = None, key: str | None = None) -> None:
        classes = f"-{role}" + (f" -{kind}" if kind else "")
        super().__init__(text, markup=False, classes=classes)
        self.text = text
        """The entry's words (what the tests and a reader see)."""
        self.role = role
        """said | reading (how the words were read, dim under them) | robot | note."""
        self.key = key
        """Notes with a key replace the previous note with the same key (a sensor dragged along)."""

    def set_text(self, text: str) -> None:
        """Replace the entry's words."""
        self.text = text
        self.update(text)


class ConversationLog(VerticalScroll):
    """The conversation, newest at the bottom; replies are styled by verdict (in CSS).

    The log is anchored to its end, so the newest entry (a reply, or push-to-talk's message)
    is on screen without scrolling, until the tester scrolls back to read.
    """

    def on_mount(self) -> None:
        self.anchor()

    def _add(self, line: ChatLine) -> ChatLine:
        self.mount(line)
        self.call_after_refresh(self.scroll_end, animate=False, immediate=True)
        return line

    def said(self, who: str, text: str) -> ChatLine:
        """What the speaker said."""
        return self._add(ChatLine(f"{who} › {text}", role="said"))

    def reading(self, text: str) -> ChatLine:
        """How the speaker's words were read (dim, under what they said)."""
        return self._add(ChatLine(text, role="reading"))

    def reply(self, text: str, *, verdict: str, title: str) -> ChatLine:
        """The robot's reply; ``verdict`` is grant, deny, ask or info (no decision)."""
        line = ChatLine(text, role="robot", kind=verdict)
        line.border_title = title
        return self._add(line)

    def note(self, text: str, *, kind: str = "info", key: str | None = None) -> ChatLine:
        """A note from the app (sensor changes, command results, errors).

        While another panel covers the conversation (a narrow terminal), a note that is not a
        running sensor reading also shows as a toast, so a command's answer is never unseen.
        """
        if key is None and not self.display:
            self.app.notify(text, severity="error" if kind == "error" else "information", timeout=6)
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

    def show(self, sensors: Sensors, zone: str, who: str) -> None:
        """Show ``who``'s readings (the panel's controls follow the app's state, never lead it)."""
        self.border_title = f"Sensors · {who}"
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
            word = ADULT_WORD[sensors.adult_present]
            button = self.query_one(f"#adult-{word}", RadioButton)
            if not button.value:
                button.value = True
        grid = self.query_one(ZoneGrid)
        has_reading = sensors.valence is not None and sensors.arousal is not None
        grid.reading = (sensors.valence, sensors.arousal) if has_reading else None
        reading = self.query_one("#reading", Static)
        if has_reading:
            name = f" ({sensors.emotion})" if sensors.emotion else ""
            reading.update(f"v {signed(sensors.valence)}  a {signed(sensors.arousal)}  {zone}{name}")
        else:
            reading.update(f"no reading: treated as {zone}")
        reading.set_classes(f"-{zone}")


# --- the decision --------------------------------------------------------------------------


def _node_label(node: NodeRecord) -> Text:
    """A node's mark and name in its status colour; a behaviour's message dim after it, and
    "not visited" after a node the tick did not reach."""
    style = STATUS_STYLE.get(node.status, "")
    label = Text.assemble((STATUS_MARK.get(node.status, "?"), style), " ", (node.name, style))
    if node.status == "INVALID":
        label.append("  ")
        label.append(status_words(node.status), "dim italic")
    elif node.message and node.kind == "behaviour":  # a composite's message only repeats its status
        label.append("  ")
        label.append(node.message, "dim italic")
    return label


def _indented(text: str) -> RenderableType:
    """Text whose wrapped lines keep their line's indent (a list item's words wrap under its words)."""
    rows: list[RenderableType] = []
    for line in text.splitlines() or [""]:
        body = line.lstrip(" ")
        lead = line[: len(line) - len(body)]
        head, dot, rest = body.partition(". ")
        if dot and head.isdigit():  # "1. Object ordering: ..." wraps under "Object"
            lead, body = f"{lead}{head}. ", rest
        row = Table.grid(padding=0, expand=True)
        row.add_column(no_wrap=True, width=len(lead))
        row.add_column(ratio=1, overflow="fold")
        row.add_row(lead, Text(body))
        rows.append(row)
    return Group(*rows)


class DecisionPanel(VerticalScroll):
    """One decision of this session (the current speaker's latest, or a step the tester chose):
    its tree (statuses coloured, the path taken expanded), the readings it read and its reviewer
    explanation; and the running cool-downs of the person it is about.

    The list at the top and the app's keys step through the session's decisions; choosing from
    the list posts :class:`Chosen` and the app sends the step down.
    """

    class Chosen(Message):
        """The tester picked a decision from the list (None: follow the conversation)."""

        def __init__(self, number: int | None) -> None:
            super().__init__()
            self.number = number

    def compose(self) -> ComposeResult:
        yield Static("", id="history-bar", markup=False)
        yield Select[int]([], id="history", prompt="latest (follows the conversation)", compact=True)
        yield Static("No decision yet: ask the robot to fetch something.", id="verdict", markup=False)
        yield Static("", id="read", markup=False)
        tree: Tree[NodeRecord] = Tree("(no decision yet)", id="tree")
        tree.auto_expand = False
        tree.guide_depth = 2
        yield tree
        yield Label("Reviewer explanation", classes="section")
        with VerticalScroll(id="explanation-box"):
            yield Static("", id="explanation")
        yield Label("How the words were read", classes="section")
        yield Static("", id="words", markup=False)
        yield Label("Cool-downs", id="cooldown-title", classes="section")
        yield Static("", id="cooldowns", markup=False)

    _listed = 0
    """How many decisions the list holds."""
    _step: Step | None = None
    """The decision shown."""
    explanation = ""
    """The reviewer explanation shown, as text."""

    def on_mount(self) -> None:
        self.border_title = "Decision"

    @on(Select.Changed, "#history")
    def _picked(self, event: Select.Changed) -> None:
        event.stop()
        self.post_message(self.Chosen(None if event.value is Select.NULL else int(event.value)))

    def show(self, steps: tuple[Step, ...], step: Step | None, *, live: bool, who: str) -> None:
        """Show ``step`` (None: ``who`` has no decision yet) and where it stands in the session."""
        picker: Select[int] = self.query_one("#history", Select)
        with self.prevent(Select.Changed):
            if self._listed != len(steps):
                picker.set_options([(s.label(), s.number) for s in steps])
                self._listed = len(steps)
            wanted = Select.NULL if live or step is None else step.number
            if picker.value != wanted:
                picker.value = wanted
        bar = self.query_one("#history-bar", Static)
        place = f"Decision {step.number} of {len(steps)}" if step else f"{len(steps)} decisions so far"
        bar.update(f"{place} · {'live' if live else 'history'} · f7 ◀ ▶ f8")
        if step is self._step and step is not None:
            return  # the same decision: keep the tree as the tester left it
        self._step = step
        if step is None:
            self.border_title = f"Decision · {who}"
            verdict = self.query_one("#verdict", Static)
            verdict.update(f"No decision for {who} yet this session: ask the robot to fetch something.")
            verdict.set_classes("")
            self.query_one("#read", Static).update("")
            self.query_one("#words", Static).update("")
            self.query_one("#tree", Tree).reset("(no decision yet)")
            self.explanation = ""
            self.query_one("#explanation", Static).update("")
            return
        self.border_title = f"Decision · {step.speaker_name}"
        self._show_decision(step.decision)
        said = step.text if len(step.text) <= 60 else step.text[:59] + "…"
        u = step.understanding
        words = f"\nwords {reading_line(u)}" if u is not None else ""
        self.query_one("#read", Static).update(
            f"{step.at:%H:%M:%S} · {step.speaker_name} said '{said}'{words}\n"
            f"read: {describe_readings(step.sensors, step.zone)}"
        )
        how = "\n".join(reading_lines(u)) if u is not None else "(no words were read for this turn)"
        self.query_one("#words", Static).update(how)

    def _show_decision(self, decision: Decision) -> None:
        """Verdict line, tree (path expanded, deciding node under the cursor), explanation."""
        verdict = self.query_one("#verdict", Static)
        who = decision.facts.get("requester_name") or decision.requester
        head = (
            f"{decision.verdict.value.upper()} · {decision.object or 'object not known yet'} · "
            f"{who} ({decision.group}) · zone {decision.zone}"
        )
        if decision.verdict is Verdict.DENY:
            head += f" · decided by {decision.policy or 'a fault in the checks'}"
        elif decision.verdict is Verdict.ASK:
            head += f" · asks {(decision.asks or '').replace('_', ' ')}"
        verdict.update(head)
        verdict.set_classes(f"-{decision.verdict.value}")
        self._show_tree(decision)
        self.explanation = reviewer_explanation(decision)
        self.query_one("#explanation", Static).update(_indented(self.explanation))

    def _show_tree(self, decision: Decision) -> None:
        """The tree with the path to the deciding node expanded and every other branch folded,
        so the root and the deciding node are in view together (Enter unfolds a branch)."""
        tree = self.query_one("#tree", Tree)
        tree.clear()
        nodes = decision.nodes
        if not nodes:
            tree.reset(Text("(no tree: the checks could not run)", style="red"))
            return
        parents = {n.parent for n in nodes}
        leaves = [i for i, n in enumerate(nodes) if i not in parents and n.status != "INVALID"]
        # The last behaviour the tick reached is where the path ended.
        deciding = leaves[-1] if leaves else 0
        path: set[int] = set()
        at: int | None = deciding
        while at is not None and at not in path:
            path.add(at)
            at = nodes[at].parent
        tree.reset(_node_label(nodes[0]), nodes[0])
        made: dict[int, TreeNode[NodeRecord]] = {0: tree.root}
        for i, node in enumerate(nodes[1:], 1):
            parent = made.get(node.parent if node.parent is not None else 0, tree.root)
            if i in parents:
                made[i] = parent.add(_node_label(node), node, expand=i in path)
            else:
                made[i] = parent.add_leaf(_node_label(node), node)
        tree.root.expand()
        tree.call_after_refresh(self._place_cursor, tree, made.get(deciding, tree.root))

    @staticmethod
    def _place_cursor(tree: Tree[NodeRecord], node: TreeNode[NodeRecord]) -> None:
        """The cursor on the deciding node, the root kept in view."""
        tree.move_cursor(node, animate=False)
        tree.scroll_to(0, 0, animate=False, immediate=True)

    def show_cooldowns(self, who: str, running: dict[str, Timer], now: datetime) -> None:
        """The person's running cool-downs with the time left at ``now``."""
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
        """Show the simulated clock, time first (a narrow bar crops the date, never the time)."""
        self.query_one("#clock", Static).update(f"Clock {now:%H:%M:%S} · {now:%a %d %b %Y} (simulated)")


# --- the input line ------------------------------------------------------------------------


class SayInput(Input):
    """The input line. Enter hands the line over and empties the box in the input's own turn,
    in order with the keys before and after it, so keys typed while the robot is still
    answering start a fresh line: nothing typed ahead is merged into the line before or lost.
    (Textual's own submit runs as a binding, in the app's turn, after later keys were typed.)
    A pasted block of lines becomes one line each."""

    class Line(Message):
        """One submitted line, in the order it was typed."""

        def __init__(self, text: str) -> None:
            super().__init__()
            self.text = text

    async def _on_key(self, event: events.Key) -> None:
        if event.key == "enter":
            event.stop()
            event.prevent_default()
            self._hand_over()
            return
        await super()._on_key(event)

    def _on_paste(self, event: events.Paste) -> None:
        lines = event.text.splitlines()
        if len(lines) <= 1 and not event.text.endswith(("\n", "\r")):
            super()._on_paste(event)
            return
        event.stop()
        rest = "" if event.text.endswith(("\n", "\r")) else lines.pop()
        for line in lines:
            self.insert_text_at_cursor(line)
            self._hand_over()
        self.insert_text_at_cursor(rest)

    async def action_submit(self) -> None:
        self._hand_over()

    def _hand_over(self) -> None:
        text, self.value = self.value, ""
        if text.strip():
            self.post_message(self.Line(text))
