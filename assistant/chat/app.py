"""``arbor chat``: the Textual terminal chat app, where a tester talks to the robot and plays its sensors.

The app composes the widgets of :mod:`.widgets`; each sends messages up (the tester changed a
sensor, moved the clock, typed a line) and receives data down. Every change of state goes
through one method of :class:`ChatApp` (:meth:`~ChatApp.set_sensors`,
:meth:`~ChatApp.advance_clock`, :meth:`~ChatApp.say`), so a slash command, a palette entry and a
panel widget do exactly the same thing; and everything the tester does goes through one queue,
so a line typed while the robot is still answering waits its turn, in order, never merged or lost.

The session record comes first: each turn is committed to the store before its reply is shown,
so a crash never loses a turn that was answered, and the cool-down memory (stored per household
in the same transaction) survives a restart. When the session ends its bag is written; a bag
failure is reported and never touches the record.

Example::

    >>> app = ChatApp(profiles, household, "demo", Store.open(tmp), datetime(2026, 3, 1, 18))  # doctest: +SKIP
    >>> async with app.run_test(size=(80, 24)) as pilot:                                         # doctest: +SKIP
    ...     await pilot.press(*"/feel furious", "enter")
"""

from __future__ import annotations

import asyncio
import functools
import sys
from collections.abc import Callable, Iterable
from dataclasses import replace
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any, ClassVar

from textual import events, on
from textual.app import App, ComposeResult, SystemCommand
from textual.binding import Binding, BindingType
from textual.containers import Horizontal
from textual.screen import Screen
from textual.widgets import Footer, Input, Tab, Tabs

from dialogue.manager import DialogueManager, Sensors, Turn
from dialogue.understanding import reading_line
from policy.config import Profiles
from policy.household import Household
from policy.memory import CooldownState, format_duration, parse_duration

from ..errors import EXIT_FAILED, EXIT_INVALID
from ..record.aside import move_aside, salvage
from ..record.bag import bag_after_session, clean_stale_temps
from ..record.errors import StoreError
from ..record.schema import DB_NAME
from ..record.store import Store, default_data_dir
from ..voice.api import Voice, VoiceUnavailable
from .banner import AlertBanner
from .commands import HelpScreen, SlashCommands, palette_commands
from .history import History
from .settings import VIEWS, ChatSettings, load_settings, save_settings
from .widgets import (
    ADULT_WORD,
    TIMER_TITLES,
    ClockBar,
    ConversationLog,
    DecisionPanel,
    SayInput,
    SensorPanel,
    ZoneGrid,
    describe_readings,
    signed,
)

CSS_FILE = Path(__file__).with_name("chat.tcss")
NARROW = 120
"""Under this many columns the conversation takes the screen and the panels become tabs."""
VIEW_TITLES = {"talk": "Conversation", "sensors": "Sensors", "decision": "Decision"}
EXTRA_KEYS = (
    ("ctrl+p", "the command palette: every command, save, why, history, theme"),
    ("arrows (on the grid)", "move the emotion reading by 0.05; shift+arrows by 0.25"),
    ("0 / delete (on the grid)", "neutral reading / no reading"),
    ("tab / shift+tab", "the next / previous control"),
    ("page up / page down", "scroll the focused panel (the help: also arrows, home, end)"),
)
"""Keys the help lists besides the app's bindings."""


class ChatApp(SlashCommands, App[None]):
    """One chat session with the robot over a real session record."""

    CSS_PATH = CSS_FILE
    TITLE = "Arbor chat"
    AUTO_FOCUS = "#say"
    HORIZONTAL_BREAKPOINTS: ClassVar[list[tuple[int, str]]] = [
        (0, "-narrow"),
        (NARROW, "-medium"),
        (160, "-wide"),
    ]
    """Under 120 columns one panel at a time (tabs); from 120 three columns sharing the width."""
    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("f1", "help", "Help"),
        Binding("f2", "focus_grid", "Grid", tooltip="the emotion grid (arrow keys move the reading)"),
        Binding("f3", "advance('5m')", "+5m", tooltip="the simulated clock on by 5 minutes"),
        Binding("f4", "advance('30m')", "Clock +30m", show=False),
        Binding("f5", "why", "Why?"),
        Binding("f6", "panels", "Panels", tooltip="the next panel, or the side panels hidden/shown"),
        Binding("f7", "history_back", "Earlier decision", show=False),
        Binding("f8", "history_forward", "Later decision", show=False),
        Binding("ctrl+s", "save", "Save", tooltip="save the session as a transcript"),
        Binding("ctrl+t", "talk", "Talk", tooltip="push-to-talk"),
        Binding("escape", "focus_input", "Back to the input line", show=False),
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
        voice_layer: Callable[..., Any] = Voice,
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
        """The current speaker's sensors as the tester set them; every turn reads them as they stand."""
        self._readings: dict[str, Sensors] = {}
        """Each person's last readings in this session (switching speaker brings theirs back)."""
        if memories is None:
            memories = store.load_memories(household)
        self.manager = DialogueManager(profiles, household, memories=memories)
        self.session_id = store.start_session(
            household, household_ref, start_clock, app="chat", memory=self.manager.snapshot()
        )
        self.history = History()
        """This session's decisions, for the decision panel to step through."""
        self.voice = voice
        self.exit_notes: list[str] = []
        """What the end of the session reported (bag written or failed), printed after the app."""
        self.settings, self._settings_problem = load_settings()
        self.view = self.settings.view
        """Which panel a narrow terminal shows."""
        self._queue: asyncio.Queue[Callable[[], Any]] = asyncio.Queue()
        self._draining = False
        self._make_voice = voice_layer
        """Builds the voice layer (``assistant.voice.api.Voice``) for this conversation; tests
        pass their own with the same interface."""
        self._voice: Any | None = None
        self._finished = False
        self._choices_live = False

    # --- composition -------------------------------------------------------------------

    def compose(self) -> ComposeResult:
        yield ClockBar(f"Arbor · {self.household.name}", id="clock-bar")
        tabs = (Tab(title, id=f"view-{view}") for view, title in VIEW_TITLES.items())
        yield Tabs(*tabs, active=f"view-{self.view}", id="views")
        yield AlertBanner()
        with Horizontal(id="body"):
            yield SensorPanel(self.profiles, self.household, id="sensors")
            yield ConversationLog(id="conversation")
            yield DecisionPanel(id="decision")
        yield SayInput(placeholder="Say something to the robot, or /help", id="say")
        yield Footer()

    def on_mount(self) -> None:
        self.conversation.border_title = "Conversation"
        if self.settings.theme and self.settings.theme in self.available_themes:
            self.theme = self.settings.theme
        self._show_view()
        self._refresh_views()
        log = self.conversation
        log.note(
            f"Session {self.session_id} with {self.household.name}. Every turn is stored before its "
            "reply is shown. Type /help for commands, ctrl+p for the command palette."
        )
        if self._settings_problem:
            log.note(self._settings_problem, kind="error")
        log.note(self._speaking_note(), key="speaker")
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
        self._choices_live = True

    def _voice_layer(self) -> Any:
        """The voice layer in front of this conversation's dialogue (built on first use; it
        speaks only with ``--voice``)."""
        if self._voice is None:
            self._voice = self._make_voice(self.manager, speak=self.voice)
        return self._voice

    def _start_voice(self) -> None:
        try:
            voice = self._voice_layer()
        except Exception as exc:  # a voice failure must never stop the chat
            self._tell(f"Voice could not start: {exc}", error=True)
            return
        out = voice.speech
        if out.available:
            self._tell(f"Voice: {out.message}")
        else:
            self._tell(f"Voice: replies cannot be heard here: {out.message}", error=True)
        mic = voice.microphone
        if not mic.available:
            self._tell(f"Push-to-talk: {mic.message}", error=True)
        else:
            self._tell(f"Hearing: {voice.hearing.message}")

    def _tell(self, message: str, *, error: bool = False, key: str | None = None) -> None:
        """A note in the conversation that is also shown on screen at once (a toast)."""
        self.conversation.note(message, kind="error" if error else "info", key=key)
        self.notify(message, severity="error" if error else "information", timeout=8)

    @property
    def conversation(self) -> ConversationLog:
        """The conversation log."""
        return self.query_one("#conversation", ConversationLog)

    # --- layout: the panels at any width ---------------------------------------------------

    def on_resize(self, event: events.Resize) -> None:
        self.query_one(Footer).compact = event.size.width < NARROW

    def _show_view(self) -> None:
        body = self.query_one("#body")
        for view in VIEWS:
            body.set_class(view == self.view, f"-view-{view}")
        body.set_class(not self.settings.side_panels, "-panels-hidden")
        tabs = self.query_one("#views", Tabs)
        if tabs.active != f"view-{self.view}":
            with tabs.prevent(Tabs.TabActivated):  # the app moved the tab: not the tester's choice
                tabs.active = f"view-{self.view}"

    def set_view(self, view: str, *, keep: bool = True) -> None:
        """Show one panel in a narrow terminal; ``keep``: remember it for the next start."""
        if view not in VIEWS:
            return
        self.view = view
        self._show_view()
        if keep and view != self.settings.view:
            self._keep(replace(self.settings, view=view))

    @on(Tabs.TabActivated, "#views")
    def _tab_chosen(self, event: Tabs.TabActivated) -> None:
        view = (event.tab.id or "").removeprefix("view-")
        if view != self.view:
            self.set_view(view)

    def action_panels(self) -> None:
        """Narrow: the next panel. Wider: hide or show the side panels."""
        if self.size.width < NARROW:
            self.set_view(VIEWS[(VIEWS.index(self.view) + 1) % len(VIEWS)])
        else:
            self._keep(replace(self.settings, side_panels=not self.settings.side_panels))
            self._show_view()

    def watch_theme(self, theme: str) -> None:
        if getattr(self, "_choices_live", False) and theme != self.settings.theme:  # the tester chose it
            self._keep(replace(self.settings, theme=theme))

    def _keep(self, settings: ChatSettings) -> None:
        """Remember the tester's choices in the user config dir (a failure is said, not fatal)."""
        self.settings = settings
        problem = save_settings(settings)
        if problem:
            self.conversation.note(problem, kind="error", key="settings")

    # --- the one place state changes ------------------------------------------------------

    def zone(self) -> str:
        """The emotion zone of the current reading (no reading: the cautious zone)."""
        return self.profiles.emotions.zone(self.sensors.valence, self.sensors.arousal)

    def speaker_name(self, speaker: str | None = None) -> str:
        """A speaker's display name ('unknown person' for unrecognised ones)."""
        member = self.household.member(speaker or self.sensors.speaker)
        return member.name if member is not None else "unknown person"

    def _speaking_note(self) -> str:
        who, group = self.speaker_name(), self.household.group_of(self.sensors.speaker)
        if self.sensors == Sensors(speaker=self.sensors.speaker):
            return f"Now speaking: {who} ({group}); no readings for {who} yet in this session"
        return f"Now speaking: {who} ({group}); {who}'s last readings: {describe_readings(self.sensors, self.zone())}"

    def set_sensors(self, **changes: Any) -> None:
        """Change sensor readings (keys of :class:`Sensors`); the panels and a note follow.

        The readings belong to the person: a new speaker brings back their own last readings
        in this session (or none), never the previous speaker's.
        """
        old = self.sensors
        speaker = changes.pop("speaker", old.speaker)
        base = old if speaker == old.speaker else self._readings.get(speaker, Sensors(speaker=speaker))
        new = replace(base, **changes)
        if new == old:
            return
        self.sensors = new
        self._readings[old.speaker] = old
        self._readings[speaker] = new
        log = self.conversation
        if new.speaker != old.speaker:
            open_ = self.manager.open
            if open_ is not None and open_.speaker == old.speaker:
                log.note(
                    f"The open question for {self.speaker_name(old.speaker)} is dropped: the new speaker did not ask."
                )
            self.manager.observe(new)  # the new speaker did not ask: the open request is dropped
            log.note(self._speaking_note(), key="speaker")
            self._refresh_views()
            return
        if (new.valence, new.arousal, new.emotion) != (old.valence, old.arousal, old.emotion):
            if new.valence is None or new.arousal is None:
                log.note(f"Emotion: no reading (treated as {self.zone()})", key="emotion")
            else:
                name = f"{new.emotion} " if new.emotion else ""
                log.note(
                    f"Emotion: {name}({signed(new.valence)}, {signed(new.arousal)}), {self.zone()} zone",
                    key="emotion",
                )
        if new.room != old.room:
            log.note(f"Room: {new.room or 'not sensed'}", key="room")
        if new.adult_present != old.adult_present:
            log.note(f"Adult present: {ADULT_WORD[new.adult_present]}", key="adult")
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
        if self.view != "talk":
            self.set_view("talk", keep=False)  # a narrow terminal shows the reply
        sensors, now = self.sensors, self.clock
        voice = self._voice
        asking = voice is not None and (voice.gate.held is not None or voice.gate.choice is not None)
        if spoken is not None or asking:
            # Heard words, or typed words while the gate asks "Did you say ...?", go through the gate.
            if spoken is not None:
                heard = voice.respond(spoken, sensors, now)
            else:
                heard = voice.respond_text(text, sensors, now)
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
        if turn.understanding is not None:  # how the words were read, dim under them (as recorded)
            log.reading(reading_line(turn.understanding))
        decision = turn.decision if turn.kind in ("request", "answer") else None
        if decision is not None:
            title = f"Robot · {decision.verdict.value}" + (f" ({decision.policy})" if decision.policy else "")
            log.reply(turn.reply, verdict=decision.verdict.value, title=title)
            zone = self.profiles.emotions.zone(sensors.valence, sensors.arousal)
            name = self.speaker_name(sensors.speaker)
            self.history.add(now, name, text, sensors, zone, decision, turn.understanding)
        else:
            log.reply(turn.reply, verdict="info", title="Robot")
        if turn.alert is not None:  # section 8: a help alert is shown at once, naming who is told
            self.query_one(AlertBanner).show(turn.alert, self.speaker_name(sensors.speaker))
        self._refresh_views()
        if self.voice and voice is not None:
            voice.speak(turn.reply)  # never raises, never blocks; the record and the screen hold it
        return turn

    def _refresh_views(self) -> None:
        """Send the state down to the widgets that show it; every panel names the same person."""
        self.query_one(SensorPanel).show(self.sensors, self.zone(), self.speaker_name())
        self.query_one(ClockBar).show(self.clock)
        self._show_decision()

    def _show_decision(self) -> None:
        """The decision panel: the chosen step (or the speaker's latest) and that person's cool-downs."""
        step = self.history.shown(self.sensors.speaker)
        panel = self.query_one(DecisionPanel)
        panel.show(self.history.steps, step, live=self.history.live, who=self.speaker_name())
        person = step.speaker if step is not None else self.sensors.speaker
        who = step.speaker_name if step is not None else self.speaker_name()
        panel.show_cooldowns(who, self.manager.memory(person).running(self.clock), self.clock)

    # --- history ------------------------------------------------------------------------

    def action_history_back(self) -> None:
        """The decision panel one decision earlier in this session."""
        self.history.back(self.sensors.speaker)
        self._reveal_decision()

    def action_history_forward(self) -> None:
        """The decision panel one decision later (past the last: the live view again)."""
        self.history.forward(self.sensors.speaker)
        self._reveal_decision()

    def action_history_latest(self) -> None:
        """The decision panel follows the conversation again."""
        self.history.choose(None)
        self._reveal_decision()

    def on_decision_panel_chosen(self, message: DecisionPanel.Chosen) -> None:
        self.history.choose(message.number)
        self._show_decision()

    def _reveal_decision(self) -> None:
        if self.size.width < NARROW and self.view != "decision":
            self.set_view("decision", keep=False)
        self._show_decision()

    # --- input: one queue for everything the tester does -----------------------------------

    def enqueue(self, line: str, *, spoken: Any = None) -> None:
        """Take a line (typed, from the palette or heard) in its turn, after everything before it."""
        self._put(functools.partial(self.submit, line, spoken=spoken))

    def _put(self, job: Callable[[], Any]) -> None:
        self._queue.put_nowait(job)
        if not self._draining:
            self._draining = True
            self.run_worker(self._drain(), group="input", exit_on_error=False)

    async def _drain(self) -> None:
        """Run the queued jobs one at a time, in order; keys typed meanwhile wait in the queue."""
        try:
            while not self._queue.empty():
                job = self._queue.get_nowait()
                try:
                    job()
                except Exception as exc:  # one bad job must not stop the ones behind it
                    self.conversation.note(
                        f"That could not be done ({type(exc).__name__}: {exc}).", kind="error"
                    )
                finally:
                    self._queue.task_done()
                await asyncio.sleep(0)  # let the screen and the keys have their turn
        finally:
            self._draining = False

    async def idle(self) -> None:
        """Wait until everything queued has been done (the tests use this)."""
        await self._queue.join()

    def on_say_input_line(self, event: SayInput.Line) -> None:
        self.enqueue(event.text)

    def on_sensor_panel_changed(self, message: SensorPanel.Changed) -> None:
        self._put(functools.partial(self.set_sensors, **message.changes))

    def on_clock_bar_advance(self, message: ClockBar.Advance) -> None:
        self._put(functools.partial(self.advance_clock, message.delta))

    def submit(self, text: str, *, spoken: Any = None) -> None:
        """What the tester typed: a slash command, or words to the robot."""
        text = text.strip()
        if not text:
            return
        if text.startswith("/") and spoken is None:
            self.run_command(text)
        else:
            self.say(text, spoken=spoken)

    def prefill(self, start: str) -> None:
        """Put the start of a command in the input line for the tester to finish."""
        box = self.query_one("#say", Input)
        box.value = start
        box.cursor_position = len(start)
        box.focus()

    # --- the command palette and key bindings ----------------------------------------------

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        yield from super().get_system_commands(screen)
        yield from palette_commands(self)

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        return True

    def help_keys(self) -> list[tuple[str, str]]:
        """Every key the help lists: the app's bindings (shown or not) and the others."""
        keys = [
            (b.key_display or b.key, b.tooltip or b.description)
            for b in self.BINDINGS
            if isinstance(b, Binding) and self.check_action(b.action.split("(")[0], ())
        ]
        return keys + list(EXTRA_KEYS)

    def action_help(self) -> None:
        """Open the help screen."""
        if isinstance(self.screen, HelpScreen):
            return
        self.push_screen(HelpScreen(self.help_keys()))

    def action_focus_grid(self) -> None:
        """Give the emotion grid the focus (then arrow keys move the reading)."""
        if self.size.width < NARROW:
            self.set_view("sensors", keep=False)
        self.query_one(ZoneGrid).focus()

    def action_focus_input(self) -> None:
        """Back to the input line."""
        self.query_one("#say", Input).focus()

    def action_advance(self, step: str) -> None:
        """Move the clock on by a step such as '5m'."""
        self._put(functools.partial(self.advance_clock, parse_duration(step)))

    def action_why(self) -> None:
        """The same as /why."""
        self.enqueue("/why")

    def action_save(self) -> None:
        """Save the session so far next to where the app was started."""
        self.enqueue(f"/save arbor-session-{self.session_id}.yaml")

    def action_talk(self) -> None:
        """Push-to-talk: record one utterance from the microphone and say it (when voice is installed)."""
        try:
            voice = self._voice_layer()
        except Exception as exc:  # a voice failure must never stop the chat
            self._tell(f"Push-to-talk: voice could not start: {exc}", error=True, key="talk")
            return
        self.conversation.note("Listening…", key="talk")
        self.run_worker(lambda: self._listen(voice), thread=True, exclusive=True, group="talk")

    def _listen(self, voice: Any) -> None:
        """Record one utterance and hear it in the gate's current context (a worker thread)."""
        try:
            result = voice.hear(voice.record())
        except VoiceUnavailable as exc:  # the voice layer's own words: no microphone, no recogniser
            self.call_from_thread(self._heard, None, str(exc))
            return
        except Exception as exc:  # no audio stack: say so in the conversation
            self.call_from_thread(self._heard, None, f"No microphone could be used: {exc}")
            return
        text = getattr(result, "text", result)
        self.call_from_thread(self._heard, str(text).strip() if text else None, None, result)

    def _heard(self, text: str | None, problem: str | None, result: Any = None) -> None:
        if problem:
            self._tell(f"Push-to-talk: {problem}", error=True, key="talk")
        elif not text:
            self._tell("Push-to-talk: nothing was heard (is there a microphone?).", error=True, key="talk")
        else:
            self.conversation.note("Push-to-talk: heard you.", key="talk")
            self.enqueue(text, spoken=result)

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
        try:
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
        if self._voice is not None:
            try:
                self._voice.close()
            except Exception as exc:  # leaving must not fail for the voice's sake
                notes.append(f"Voice output did not close cleanly: {exc}")
            self._voice = None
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
    if bags.is_dir():
        clean_stale_temps(bags)  # a bag a killed chat was writing: never half a bag left behind
    return store, check.memories, start, notes


__all__ = ["ChatApp", "open_checked_record"]
