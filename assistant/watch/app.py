"""The fleet console of ``arbor watch``: every robot seen, its last decision, alerts first.

Two tables: the robots (up or down by their liveliness token, their last decision, how many
alerts) and the events (every alert above every decision, newest first within each). ``e`` (or
Enter) on an event opens its explanation, the reviewer's account the node published with the
decision (built from the decision's trace, never canned text).
"""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any, ClassVar

from textual.app import App, ComposeResult
from textual.binding import Binding, BindingType
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import DataTable, Footer, Header, Static

from . import Event, Watcher


class ExplainScreen(ModalScreen[None]):
    """One event's explanation; Escape closes it."""

    BINDINGS: ClassVar[list[BindingType]] = [Binding("escape,q,e", "close", "Close")]

    def __init__(self, title: str, text: str) -> None:
        super().__init__()
        self.title_text = title
        self.text = text

    def compose(self) -> ComposeResult:
        with VerticalScroll(id="explain"):
            yield Static(self.title_text, id="explain-title")
            yield Static(self.text, id="explain-text", markup=False)

    def action_close(self) -> None:
        self.dismiss(None)


def _when(event: Event) -> str:
    stamp = event.get("stamp")
    if not isinstance(stamp, int | float):
        return ""
    return datetime.fromtimestamp(stamp, UTC).strftime("%Y-%m-%d %H:%M")


class WatchApp(App[None]):
    """``arbor watch``: the fleet, live."""

    TITLE = "Arbor · fleet"
    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("e,enter", "explain", "Explain"),
        Binding("q", "quit", "Quit"),
    ]
    CSS = """
    #robots { height: 40%; }
    #events { height: 1fr; }
    ExplainScreen { align: center middle; }
    #explain { width: 90%; height: 80%; border: round $accent; background: $panel; padding: 1 2; }
    #explain-title { text-style: bold; margin-bottom: 1; }
    """

    def __init__(self, watcher: Watcher, *, seconds: float | None = None) -> None:
        super().__init__()
        self.watcher = watcher
        self.seconds = seconds
        self.robots: dict[str, dict[str, Any]] = {}
        """Robot -> its state: up, last verdict and object, alerts."""
        self.events: list[Event] = []
        """Decisions and alerts in arrival order."""

    def compose(self) -> ComposeResult:
        yield Header()
        yield DataTable(id="robots", cursor_type="row")
        yield DataTable(id="events", cursor_type="row")
        yield Footer()

    def on_mount(self) -> None:
        self.query_one("#robots", DataTable).add_columns("robot", "state", "last decision", "alerts")
        self.query_one("#events", DataTable).add_columns(
            "", "robot", "when", "who", "what", "verdict / reason"
        )
        self.query_one("#events", DataTable).focus()
        self.watcher.start(lambda event: self.call_from_thread(self.add_event, event))
        if self.seconds is not None:
            self.set_timer(self.seconds, self.exit)

    def on_unmount(self) -> None:
        self.watcher.stop()

    def add_event(self, event: Event) -> None:
        """Take one event from the watcher (on the app's thread) and redraw."""
        kind, robot = event.get("event"), str(event.get("robot", "?"))
        state = self.robots.setdefault(robot, {"up": False, "last": "", "alerts": 0})
        if kind == "robot_up":
            state["up"] = True
        elif kind == "robot_down":
            state["up"] = False
        elif kind == "decision":
            state["up"] = True
            state["last"] = f"{event.get('verdict', '')} {event.get('object', '')}".strip()
            self.events.append(event)
        elif kind == "alert":
            state["up"] = True
            state["alerts"] += 1
            self.events.append(event)
        else:
            return
        self._redraw()

    def ordered_events(self) -> list[Event]:
        """Alerts first, then decisions; newest first within each."""
        alerts = [e for e in self.events if e["event"] == "alert"]
        decisions = [e for e in self.events if e["event"] == "decision"]
        return alerts[::-1] + decisions[::-1]

    def _redraw(self) -> None:
        robots = self.query_one("#robots", DataTable)
        robots.clear()
        for name in sorted(self.robots):
            s = self.robots[name]
            robots.add_row(name, "up" if s["up"] else "down", s["last"], str(s["alerts"]))
        events = self.query_one("#events", DataTable)
        row = events.cursor_row
        events.clear()
        for e in self.ordered_events():
            if e["event"] == "alert":
                events.add_row(
                    "ALERT",
                    e["robot"],
                    _when(e),
                    e.get("speaker", ""),
                    e.get("words", ""),
                    e.get("reason", ""),
                )
            else:
                events.add_row(
                    "", e["robot"], _when(e), e.get("group", ""), e.get("object", ""), e.get("verdict", "")
                )
        if events.row_count:
            events.move_cursor(row=min(row, events.row_count - 1))

    def action_explain(self) -> None:
        """Open the selected event's explanation."""
        events = self.ordered_events()
        table = self.query_one("#events", DataTable)
        if not events or not 0 <= table.cursor_row < len(events):
            self.notify("No event selected yet.")
            return
        e = events[table.cursor_row]
        if e["event"] == "alert":
            text = (
                f"{e.get('speaker', '')} said: {e.get('words', '')}\n\nTold: {', '.join(e.get('contact_names', []))}"
                f"\nHelp line named: {e.get('help_line', '')}"
            )
            title = f"Alert ({e.get('reason', '')}) from {e['robot']}, session {e.get('session', '')} turn {e.get('turn', '')}"
        else:
            text = str(e.get("explanation", ""))
            title = f"{e['robot']}: {e.get('verdict', '')} {e.get('object', '')} (session {e.get('session', '')} turn {e.get('turn', '')})"
        self.push_screen(ExplainScreen(title, text))


__all__ = ["ExplainScreen", "WatchApp"]
