"""`arbor chat`, driven headlessly through Textual's Pilot over a real session record.

Each test runs the real app on a real SQLite store in ``tmp_path``; the last one runs the real
command in a pseudo-terminal and kills it with SIGKILL mid-session (policy reference, section
5.1: timers MUST survive a restart; architecture: every turn is committed before its reply).
"""

from __future__ import annotations

import fcntl
import io
import json
import os
import re
import signal
import sqlite3
import struct
import subprocess
import sys
import termios
import threading
import time
from collections.abc import Iterator
from datetime import datetime, timedelta
from pathlib import Path

import pytest
from rich.console import Console
from textual import events
from textual.geometry import Region
from textual.pilot import Pilot
from textual.widgets import Input, RadioButton, Select, Tree

from assistant.chat import COMMANDS, ChatApp, ChatLine, DecisionPanel, HelpScreen, ZoneGrid
from assistant.chat import app as chat_app
from assistant.cli import main
from assistant.record.errors import StoreError
from assistant.record.schema import DB_NAME
from assistant.record.store import Store
from assistant.scenarios.replay import Replayer
from assistant.scenarios.transcript import load_transcript
from assistant.voice.api import Availability, Voice, VoiceUnavailable
from dialogue.confirm import Heard
from dialogue.manager import DialogueManager, Sensors
from dialogue.understanding import MATCH_KINDS, reading_line
from policy.config import Profiles
from policy.explain import GLOSSARY, GLOSSARY_SECTIONS, tree_text

START = datetime(2026, 3, 1, 18, 0)
SIZE = (160, 50)
REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(autouse=True)
def config_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The chat's remembered choices go to a fresh directory, never the tester's real config."""
    path = tmp_path / "config"
    monkeypatch.setenv("ARBOR_CONFIG_DIR", str(path))
    return path


@pytest.fixture
def store(tmp_path: Path) -> Iterator[Store]:
    """A real session record in a fresh data directory."""
    s = Store.open(tmp_path / "data")
    yield s
    s.close()


@pytest.fixture
def app(profiles: Profiles, store: Store) -> ChatApp:
    """The chat app for the demo household, its clock at 18:00."""
    return ChatApp(profiles, profiles.household("demo"), "demo", store, START)


async def type_line(pilot: Pilot, text: str) -> None:
    """Type a line into the input, key by key, and press enter."""
    pilot.app.query_one("#say", Input).focus()
    await pilot.press(*text, "enter")
    await settle(pilot)


async def enter(pilot: Pilot, text: str) -> None:
    """Put a line into the input and press enter (faster than typing it)."""
    box = pilot.app.query_one("#say", Input)
    box.focus()
    box.value = text
    await pilot.press("enter")
    await settle(pilot)


async def settle(pilot: Pilot) -> None:
    """Let the app take every queued line and refresh the screen."""
    await pilot.pause()
    await pilot.app.idle()
    await pilot.pause()


def robot_lines(app: ChatApp) -> list[ChatLine]:
    return app.conversation.lines("robot")


def notes(app: ChatApp) -> list[str]:
    return [line.text for line in app.conversation.lines("note")]


def tree_nodes(app: ChatApp) -> list:
    """Every node of the decision tree widget, in order."""
    out, stack = [], [app.query_one("#tree", Tree).root]
    while stack:
        node = stack.pop()
        out.append(node)
        stack.extend(reversed(node.children))
    return out


async def test_a_typed_request_gets_its_reply_in_the_conversation(app: ChatApp, store: Store) -> None:
    """Typing a request and pressing enter shows the robot's reply, styled by its verdict."""
    async with app.run_test(size=SIZE) as pilot:
        await type_line(pilot, "could you bring me a glass of water?")
        replies = robot_lines(app)
        assert len(replies) == 1
        assert "glass of water" in replies[0].text.lower()
        assert replies[0].has_class("-grant")
        said = app.conversation.lines("said")
        assert said[-1].text.endswith("could you bring me a glass of water?")
    assert [t.text for t in store.session(app.session_id).turns] == ["could you bring me a glass of water?"]


async def test_each_turn_is_committed_before_its_reply_is_shown(app: ChatApp, store: Store) -> None:
    """Architecture: the SQLite record holds every turn before its reply appears."""
    seen_at_commit: list[int] = []
    record = store.record_turn

    def spy(*args, **kwargs):
        seen_at_commit.append(len(robot_lines(app)))
        return record(*args, **kwargs)

    store.record_turn = spy  # type: ignore[method-assign]
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "hello")
        await enter(pilot, "bring me the tv remote")
        assert seen_at_commit == [0, 1]
        assert len(robot_lines(app)) == 2


async def test_a_turn_the_record_cannot_store_shows_no_reply(app: ChatApp, store: Store) -> None:
    """Nothing is shown that the record does not hold: a failed commit withholds the reply."""

    def broken(*args, **kwargs):
        raise StoreError("disk full")

    store.record_turn = broken  # type: ignore[method-assign]
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "bring me the tv remote")
        assert robot_lines(app) == []
        assert any("could not store this turn" in n and "disk full" in n for n in notes(app))


async def test_a_furious_request_for_the_kitchen_knife_is_denied_and_the_tree_shows_why(app: ChatApp) -> None:
    """Policy 2: in the red zone dangerous objects are denied to everyone; the tree follows."""
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "/as alex")
        await enter(pilot, "/feel calm")
        await enter(pilot, "could you bring me a glass of water")
        assert robot_lines(app)[-1].has_class("-grant")
        assert not any(n.data.status == "FAILURE" for n in tree_nodes(app) if n.data)
        assert app.query_one("#verdict").has_class("-grant")

        await enter(pilot, "/feel furious")
        await enter(pilot, "can I have the kitchen knife")
        reply = robot_lines(app)[-1]
        assert reply.has_class("-deny")
        assert "kitchen knife" in reply.text
        failures = [n for n in tree_nodes(app) if n.data and n.data.status == "FAILURE"]
        names = [n.data.name for n in failures]
        assert "Decline: not in this emotion zone" in names
        for node in failures:  # the path taken is expanded down to the deciding leaf
            parent = node.parent
            while parent is not None:
                assert parent.is_expanded
                parent = parent.parent
        assert app.query_one("#verdict").has_class("-deny")
        explanation = app.query_one(DecisionPanel).explanation
        assert "Deciding policy: Emotional" in explanation

        await enter(pilot, "/why")
        assert notes(app)[-1].startswith("The emotional policy decided it.")
        assert "Deciding policy: Emotional" in notes(app)[-1]


async def test_the_speaker_changes_through_the_panel_and_through_as(app: ChatApp) -> None:
    """Identity comes from the identity sensor: the panel's Select and /as set the same reading."""
    async with app.run_test(size=SIZE) as pilot:
        speaker = app.query_one("#speaker", Select)
        assert speaker.value == "unknown"
        await pilot.click("#speaker")
        await settle(pilot)
        await pilot.press("home", "down", "enter")  # the second member: jo
        await settle(pilot)
        assert app.sensors.speaker == "jo"
        assert any(n.startswith("Now speaking: Jo (HA)") for n in notes(app))

        await enter(pilot, "/as sam")
        assert app.sensors.speaker == "sam"
        assert speaker.value == "sam"
        assert "Cool-downs for Sam" in str(app.query_one("#cooldown-title").content)

        await enter(pilot, "/as Grandma Rose")
        assert app.sensors.speaker == "rose"

        await enter(pilot, "/as zed")
        assert app.sensors.speaker == "rose"
        assert any(n.startswith("/as zed: no member 'zed' (members: alex, jo, sam") for n in notes(app))


async def test_the_zone_grid_moves_with_arrow_keys_and_clicks(app: ChatApp) -> None:
    """The emotion sensor as a point on the grid; the zone follows the grid's rules (section 4)."""
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f2")
        grid = app.query_one(ZoneGrid)
        assert app.focused is grid
        await pilot.press("right", "up")
        await settle(pilot)
        assert (app.sensors.valence, app.sensors.arousal) == (0.05, 0.05)
        assert app.zone() == "green"
        assert grid.reading == (0.05, 0.05)

        await pilot.click(ZoneGrid, offset=(1, 1))  # top left: very negative, very aroused
        await settle(pilot)
        assert app.sensors.valence <= -0.9 and app.sensors.arousal >= 0.8
        assert app.sensors.emotion is None
        assert app.zone() == "red"
        assert "red" in str(app.query_one("#reading").content)

        await enter(pilot, "/feel sad")
        assert (app.sensors.valence, app.sensors.arousal, app.sensors.emotion) == (-0.63, -0.27, "sad")
        assert app.query_one("#emotion", Select).value == "sad"
        assert grid.reading == (-0.63, -0.27)

        await enter(pilot, "/feel -0.3 0.3")
        assert app.zone() == "yellow"
        assert app.query_one("#emotion", Select).value is Select.NULL

        await enter(pilot, "/feel none")
        assert app.sensors.valence is None and grid.reading is None


async def test_room_and_adult_presence_follow_the_panel_and_the_commands(app: ChatApp) -> None:
    """The room and presence sensors: widgets and /room, /adult change the same readings."""
    async with app.run_test(size=SIZE) as pilot:
        await pilot.click("#adult-no")
        await settle(pilot)
        assert app.sensors.adult_present is False
        await enter(pilot, "/adult yes")
        assert app.sensors.adult_present is True
        assert app.query_one("#adult-yes", RadioButton).value
        assert not app.query_one("#adult-no", RadioButton).value

        await enter(pilot, "/room dining room")
        assert app.sensors.room == "dining room"
        assert app.query_one("#room", Select).value == "dining room"
        await enter(pilot, "/room none")
        assert app.sensors.room is None


async def test_wait_moves_the_clock_and_the_cool_down_counts_down(app: ChatApp) -> None:
    """Policy 1: a request for a dangerous object starts a 30-minute danger cool-down."""
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "/as alex")
        await enter(pilot, "can I have the kitchen knife")
        cooldowns = app.query_one("#cooldowns")
        assert "danger" in str(cooldowns.content) and "30m left" in str(cooldowns.content)
        await enter(pilot, "/wait 10m")
        assert app.clock == START + timedelta(minutes=10)
        assert "20m left" in str(cooldowns.content)
        await enter(pilot, "/wait 45m")
        assert app.clock == START + timedelta(minutes=55)
        assert "18:55" in str(app.query_one("#clock").content)
        assert "No cool-down is running for Alex" in str(cooldowns.content)
        await pilot.press("f3")
        assert app.clock == START + timedelta(minutes=60)


async def test_save_writes_a_transcript_that_replays_with_every_expectation_passing(
    app: ChatApp, profiles: Profiles, tmp_path: Path
) -> None:
    """/save FILE: the session so far as a transcript that `arbor replay` passes on."""
    out = tmp_path / "session.yaml"
    async with app.run_test(size=SIZE) as pilot:
        for line in (
            "/as alex",
            "/room kitchen",
            "/feel furious",
            "can I have the kitchen knife",
            "/wait 45m",
            "/feel 0.4 -0.2",
            "could I get the kitchen knife",
            "to chop onions",
            "/as lu",
            "/adult no",
            "can I have the scissors",
            "why?",
            f"/save {out}",
        ):
            await enter(pilot, line)
        assert any(n.startswith(f"Saved 5 turns to {out}") for n in notes(app))
        await enter(pilot, f"/save {out}")
        assert any("already exists" in n for n in notes(app))
    transcript = load_transcript(out, profiles)
    result = Replayer(profiles).replay(transcript)
    assert result.passed, result.failures
    decisions = [t.decision for t in result.turns]
    assert decisions == ["deny", "ask", "grant", "deny", "none"]
    assert all(t.checks for t in result.turns)


async def test_the_help_screen_opens_and_closes(app: ChatApp) -> None:
    """F1 and /help open the help screen; escape closes it."""
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f1")
        await settle(pilot)
        assert isinstance(app.screen, HelpScreen)
        assert "/feel NAME" in app.screen.text
        await pilot.press("escape")
        await settle(pilot)
        assert not isinstance(app.screen, HelpScreen)
        await enter(pilot, "/help")
        assert isinstance(app.screen, HelpScreen)
        await pilot.click("#help-close")
        await settle(pilot)
        assert not isinstance(app.screen, HelpScreen)


async def test_unknown_commands_and_bad_arguments_say_what_is_wrong(app: ChatApp) -> None:
    """A command the app cannot carry out changes nothing and says why."""
    async with app.run_test(size=SIZE) as pilot:
        before = app.sensors
        for line in (
            "/fel calm",
            "/feel glad",
            "/feel 2 0",
            "/room attic",
            "/adult maybe",
            "/wait soon",
            "/as",
        ):
            await enter(pilot, line)
        said = notes(app)[-7:]
        assert said[0].startswith("/fel: no such command. Did you mean /feel?")
        assert said[1].startswith("/feel glad: no named emotion 'glad' (named emotions: angry, anxious")
        assert said[2] == "/feel 2 0: valence and arousal must be between -1 and 1"
        assert said[3].startswith("/room attic: no room 'attic' (rooms: basement, bathroom")
        assert said[4] == "/adult maybe: say yes, no or unknown"
        assert said[5].startswith("/wait soon: 'soon' is not a duration")
        assert said[6].startswith("/as: say who is speaking")
        assert app.sensors == before
        assert all(line.has_class("-error") for line in app.conversation.lines("note")[-7:])


async def test_quit_ends_the_session_and_a_bag_failure_keeps_the_record(
    app: ChatApp, store: Store, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A chat session writes its bag when it ends; a bag failure is reported, the record stays whole."""
    calls: list[str] = []

    def bag_after_session(s, session_id, data_dir, **options):
        calls.append(session_id)
        raise RuntimeError("no space for the bag")

    monkeypatch.setattr(chat_app, "bag_after_session", bag_after_session)  # a disk that fills up
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "bring me the tv remote")
        await enter(pilot, "/quit")
        await settle(pilot)
    assert not app.is_running
    assert calls == [app.session_id]
    assert any("bag could not be written" in n and "no space for the bag" in n for n in app.exit_notes)
    record = store.session(app.session_id)
    assert record.ended_at is not None
    assert [t.text for t in record.turns] == ["bring me the tv remote"]


async def test_ending_the_session_writes_its_bag(app: ChatApp, store: Store) -> None:
    """A chat session writes its bag (built from the record) when it ends."""
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "bring me the tv remote")
        await pilot.press("ctrl+q")
        await settle(pilot)
    bag_dir = store.path.parent / "bags" / app.session_id
    assert app.exit_notes == [f"Bag written: {bag_dir}"]
    assert bag_dir.is_dir() and any(bag_dir.iterdir())


class QuietVoice(Voice):
    """The real voice layer (gate, availability, speaking) with no recogniser built, no audio
    played, and a scripted microphone: ``said`` collects the replies, ``utterances`` are heard."""

    def __init__(self, manager, *, speak=True, utterances=(), no_microphone=None, **kw):
        super().__init__(manager, speak=speak, listen=False, play=False, **kw)
        self.said: list[str] = []
        self.utterances = list(utterances)
        self.no_microphone = no_microphone

    def speak(self, text: str) -> None:
        self.said.append(text)
        super().speak(text)

    def record(self, **kw):
        if self.no_microphone:
            raise VoiceUnavailable(self.no_microphone)
        return self.utterances.pop(0)

    def hear(self, audio):
        return Heard(audio, confidence=0.95)


async def test_voice_speaks_replies_and_push_to_talk_says_when_there_is_no_microphone(
    profiles: Profiles, store: Store
) -> None:
    """--voice speaks every reply through the voice layer; push-to-talk without a microphone says so."""
    layers: list[QuietVoice] = []

    def layer(manager, **kw):
        layers.append(QuietVoice(manager, no_microphone="no default input device", **kw))
        return layers[-1]

    app = ChatApp(profiles, profiles.household("demo"), "demo", store, START, voice=True, voice_layer=layer)
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "bring me the tv remote")
        assert layers[0].said == [robot_lines(app)[-1].text]
        await pilot.press("ctrl+t")
        await app.workers.wait_for_complete()
        await settle(pilot)
        assert notes(app)[-1] == "Push-to-talk: no default input device"


# --- the screen as the terminal shows it -------------------------------------------------

BOX = re.compile(r"[│╭╮╰╯─▊▎▔▁▏]+")


def screen_rows(app: ChatApp) -> list[str]:
    """The screen's rendered text, one string per row, from the compositor (what a terminal shows)."""
    console = Console(
        width=app.size.width,
        height=app.size.height,
        file=io.StringIO(),
        force_terminal=True,
        color_system="truecolor",
        record=True,
        legacy_windows=False,
    )
    console.print(app.screen._compositor.render_update(full=True))
    return console.export_text().split("\n")[: app.size.height]


def crop(rows: list[str], region: Region) -> list[str]:
    """The rows of a screen region."""
    return [row[region.x : region.right] for row in rows[region.y : region.bottom]]


def words(text: str) -> str:
    """Text without box drawing and with its whitespace collapsed (wrapped lines joined)."""
    return " ".join(BOX.sub(" ", text).split())


def footer_keys(app: ChatApp) -> list[str]:
    """'key description' for every binding the footer shows."""
    return [
        f"{app.get_key_display(binding)} {binding.description}"
        for _node, binding, _enabled, _tooltip in app.screen.active_bindings.values()
        if binding.show
    ]


@pytest.mark.parametrize("size", [(80, 24), (120, 40), (200, 60)])
async def test_at_each_size_the_reply_the_clock_every_key_and_the_tree_are_on_screen(
    app: ChatApp, size: tuple[int, int]
) -> None:
    """Issue 14: the latest reply (two sentences) whole in its bubble, the clock's time, every
    footer binding, and the tree from its root with node names whole, read off the rendered screen."""
    async with app.run_test(size=size) as pilot:
        for line in ("/as alex", "/feel furious", "/wait 7m", "can I have the kitchen knife"):
            await enter(pilot, line)
        await pilot.pause(0.1)
        rows = screen_rows(app)
        reply = robot_lines(app)[-1]
        assert re.search(r"[.?!] \S.*[.?!]$", reply.text), reply.text  # two sentences
        assert words(reply.text) in words(" ".join(crop(rows, reply.region)))
        assert "18:07:00" in rows[0]
        keys = footer_keys(app)
        assert {"f1 Help", "f5 Why?", "^s Save", "^t Talk", "f6 Panels", "^q Quit"} <= set(keys)
        for key in [*keys, "^p palette"]:
            assert key in rows[-1], (key, rows[-1])

        if size[0] < 120:  # one panel at a time: f6 moves on to the sensors, then the decision
            assert not app.query_one(DecisionPanel).display
            await pilot.press("f6", "f6")
            await settle(pilot)
        rows = screen_rows(app)
        tree = app.query_one("#tree", Tree)
        panel = app.query_one(DecisionPanel)
        assert tree.region and tree.scroll_offset.y == 0
        shown = crop(rows, tree.region)[: tree.scrollable_content_region.height]
        shown = shown[: max(0, panel.content_region.bottom - tree.region.y)]
        assert tree.root.data.name in shown[0]  # the root in view
        for i, row in enumerate(shown):
            node = tree.get_node_at_line(i)
            if node is not None:
                assert node.data.name in row, (node.data.name, row)
        if size[0] >= 120:  # the deciding leaf is in view beside its root
            assert any("Decline: not in this emotion zone" in row for row in shown)
        assert any("Decision · Alex" in row for row in rows)


def send_keys(app: ChatApp, text: str) -> None:
    """Keys as a fast typist sends them: straight to the app, nothing waits for the one before."""
    names = {
        "\r": "enter",
        " ": "space",
        "/": "slash",
        "?": "question_mark",
        ",": "comma",
        ".": "full_stop",
        "'": "apostrophe",
    }
    for ch in text:
        app._driver.send_message(events.Key(names.get(ch, ch), ch))


async def test_lines_typed_ahead_are_each_one_turn_in_order_with_their_speaker(
    app: ChatApp, store: Store
) -> None:
    """Issue 14: five lines typed without waiting (an /as in the middle) become five inputs, in
    order: none merged, none lost, each turn under the speaker current when it was typed."""
    lines = [
        "/as alex",
        "can I have the kitchen knife",
        "/as lu",
        "bring me the tv remote",
        "could I have a glass of water",
    ]
    async with app.run_test(size=SIZE) as pilot:
        app.query_one("#say", Input).focus()
        await pilot.pause()
        send_keys(app, "".join(f"{line}\r" for line in lines))
        for _ in range(200):  # until the app has taken every key and every line
            await settle(pilot)
            if len(store.session(app.session_id).turns) >= 3 and not app.query_one("#say", Input).value:
                break
        await settle(pilot)
        said = [line.text for line in app.conversation.lines("said")]
        assert app.query_one("#say", Input).value == ""
    turns = store.session(app.session_id).turns
    assert [(t.sensors.speaker, t.text) for t in turns] == [
        ("alex", "can I have the kitchen knife"),
        ("lu", "bring me the tv remote"),
        ("lu", "could I have a glass of water"),
    ]
    assert said == [
        "Alex › can I have the kitchen knife",
        "Lu › bring me the tv remote",
        "Lu › could I have a glass of water",
    ]
    assert app.sensors.speaker == "lu"


async def test_each_person_keeps_their_own_readings_and_every_panel_names_them(app: ChatApp) -> None:
    """Issue 14: switching speaker shows that person's last readings in this session, or none;
    the sensor panel, the decision panel and the cool-downs all name the same person."""
    async with app.run_test(size=SIZE) as pilot:
        for line in (
            "/as alex",
            "/feel furious",
            "/room kitchen",
            "/adult no",
            "can I have the kitchen knife",
        ):
            await enter(pilot, line)
        alex = app.sensors
        await enter(pilot, "/as jo")
        assert app.sensors == Sensors(speaker="jo")
        assert notes(app)[-1] == "Now speaking: Jo (HA); no readings for Jo yet in this session"
        assert app.query_one(ZoneGrid).reading is None
        assert app.query_one("#room", Select).value is Select.NULL
        assert app.query_one("#adult-unknown", RadioButton).value
        await pilot.pause(0.1)
        top = " ".join(row for row in screen_rows(app)[:3])
        assert "Sensors · Jo" in top and "Decision · Jo" in top and "Alex" not in top
        assert "No decision for Jo yet" in str(app.query_one("#verdict").content)
        assert "Cool-downs for Jo" in str(app.query_one("#cooldown-title").content)

        await enter(pilot, "/feel calm")
        await enter(pilot, "/as alex")
        assert app.sensors == alex
        assert notes(app)[-1].startswith("Now speaking: Alex (HA); Alex's last readings: furious")
        assert app.query_one("#room", Select).value == "kitchen"
        assert app.query_one("#adult-no", RadioButton).value
        await pilot.pause(0.1)
        top = " ".join(row for row in screen_rows(app)[:3])
        assert "Sensors · Alex" in top and "Decision · Alex" in top and "Jo" not in top
        assert "Cool-downs for Alex" in str(app.query_one("#cooldown-title").content)
        await enter(pilot, "/as jo")
        assert app.sensors.emotion == "calm"


async def test_the_decision_panel_steps_through_the_sessions_decisions(app: ChatApp) -> None:
    """Issue 14: f7 and f8 (and the list) step back and forth through this session's decisions,
    each with its own tree, explanation and the readings it read."""
    async with app.run_test(size=SIZE) as pilot:
        for line in (
            "/as alex",
            "/feel furious",
            "can I have the kitchen knife",
            "/feel calm",
            "could you bring me a glass of water",
            "/as sam",
            "bring me the tv remote",
        ):
            await enter(pilot, line)
        panel = app.query_one(DecisionPanel)
        tree = app.query_one("#tree", Tree)
        read = app.query_one("#read")
        picker = app.query_one("#history", Select)
        assert [s.decision.verdict.value for s in app.history.steps] == ["deny", "grant", "grant"]
        assert "Sam" in panel.border_title and "tv remote" in str(app.query_one("#verdict").content)

        await pilot.press("f7")
        await settle(pilot)
        assert "glass of water" in str(app.query_one("#verdict").content)
        assert "read: calm" in str(read.content) and "Alex" in panel.border_title
        assert "GRANT" in panel.explanation and picker.value == 2
        assert "Cool-downs for Alex" in str(app.query_one("#cooldown-title").content)
        await pilot.press("f7", "f7")  # the first, and no further
        await settle(pilot)
        assert "read: furious (-0.65, +0.79) red" in str(read.content)
        assert "Deciding policy: Emotional" in panel.explanation
        assert any(
            n.data and n.data.name == "Decline: not in this emotion zone" and n.data.status == "FAILURE"
            for n in tree_nodes(app)
        )
        assert "Decision 1 of 3 · history" in str(app.query_one("#history-bar").content)

        await pilot.press("f8", "f8", "f8")  # past the last: live again, the speaker's latest
        await settle(pilot)
        assert app.history.live and "tv remote" in str(app.query_one("#verdict").content)
        assert picker.value is Select.NULL

        picker.value = 2  # the list
        await settle(pilot)
        assert "glass of water" in str(app.query_one("#verdict").content)
        assert tree.root.data is app.history.steps[1].decision.nodes[0]


async def test_the_command_palette_offers_every_command_and_runs_them(app: ChatApp) -> None:
    """Issue 14: ctrl+p finds every slash command, save, why, the history steps and theme."""
    async with app.run_test(size=SIZE) as pilot:
        titles = [c.title for c in app.get_system_commands(app.screen)]
        for command in COMMANDS:
            assert any(t.startswith(f"/{command.name}") for t in titles) or command.name in ("help", "quit")
        for wanted in (
            "Save transcript",
            "Why?",
            "History: earlier",
            "History: later",
            "Theme",
            "Help",
            "Quit",
        ):
            assert any(t.startswith(wanted) for t in titles), wanted
        assert "/feel calm" in titles and "/as lu: Lu speaks" in titles

        await pilot.press("ctrl+p")
        await settle(pilot)
        await pilot.press(*"feel calm")
        await app.workers.wait_for_complete()  # the palette searches in a worker
        await pilot.pause()
        options = app.screen.query_one("CommandList")
        assert "/feel calm" in str(options.get_option_at_index(options.highlighted or 0).prompt)
        await pilot.press("enter")
        await settle(pilot)
        assert app.sensors.emotion == "calm"


async def test_the_theme_and_the_panel_are_remembered_in_the_config_dir(
    profiles: Profiles, store: Store, config_dir: Path
) -> None:
    """Issue 14: a chosen theme and panel come back at the next start (platformdirs; the tests'
    ARBOR_CONFIG_DIR keeps them out of the real config); a broken file names itself and its key.
    While a panel covers the conversation, a command's answer shows as a toast."""
    first = ChatApp(profiles, profiles.household("demo"), "demo", store, START)
    async with first.run_test(size=(80, 24)) as pilot:
        first.theme = "nord"
        await pilot.press("f6")
        await settle(pilot)
    saved = json.loads((config_dir / "chat.json").read_text())
    assert saved["theme"] == "nord" and saved["view"] == "sensors"

    again = ChatApp(profiles, profiles.household("demo"), "demo", store, START)
    async with again.run_test(size=(80, 24), notifications=True) as pilot:
        await settle(pilot)
        assert again.theme == "nord" and again.view == "sensors"
        assert "Sensors" in screen_rows(again)[3]
        await enter(pilot, "/feel glad")  # the conversation is covered: the answer is a toast
        await pilot.pause(0.2)
        assert again.view == "sensors"
        assert "no named emotion 'glad'" in words(" ".join(screen_rows(again)))

    (config_dir / "chat.json").write_text('{"theme": "nord", "view": "upside-down"}')
    broken = ChatApp(profiles, profiles.household("demo"), "demo", store, START)
    async with broken.run_test(size=SIZE) as pilot:
        await settle(pilot)
        assert broken.view == "talk" and broken.theme == "nord"
        assert any(str(config_dir / "chat.json") in n and "key 'view'" in n for n in notes(broken))


async def test_help_lists_every_command_phrase_and_key_and_scrolls_by_keys(app: ChatApp) -> None:
    """Issue 14: /help lists every command, the phrases ("never mind", "why not?") and every key
    (ctrl+p too), scrolls with the keyboard, and a command's usage never wraps."""
    async with app.run_test(size=(80, 24)) as pilot:
        await pilot.press("f1")
        await settle(pilot)
        help_screen = app.screen
        assert isinstance(help_screen, HelpScreen)
        for command in COMMANDS:
            assert command.line in help_screen.text
        for phrase in ("never mind", "why not?", "ctrl+p", "f7", "f8", "f4", "escape"):
            assert phrase in help_screen.text
        for binding in app.BINDINGS:
            assert binding.key in help_screen.text  # type: ignore[union-attr]
        assert any("/feel NAME | V A | none" in row for row in screen_rows(app))
        scroll = help_screen.query_one("#help-scroll")
        assert scroll.max_scroll_y > 0 and scroll.scroll_y == 0
        await pilot.press("end")
        await settle(pilot)
        assert scroll.scroll_y == scroll.max_scroll_y
        await pilot.press("pageup")
        await settle(pilot)
        assert scroll.scroll_y < scroll.max_scroll_y


async def test_the_phrases_help_lists_are_understood(app: ChatApp, store: Store) -> None:
    """The help's phrases are real: "never mind" drops an open question, "why not?" explains a
    refusal, "to chop onions" answers "what for?", and hello, thanks and "what can you do?" are heard."""
    async with app.run_test(size=SIZE) as pilot:
        for line in ("/as alex", "hello", "can I have the kitchen knife", "never mind", "/feel furious",
                     "can I have the scissors", "why not?", "thanks", "what can you do?", "/feel calm",
                     "/wait 1h", "can I have the kitchen knife", "to chop onions"):  # fmt: skip
            await enter(pilot, line)
    kinds = [t.kind for t in store.session(app.session_id).turns]
    assert kinds == ["greet", "request", "cancel", "request", "why", "thanks", "help", "request", "answer"]


async def test_voice_says_plainly_when_replies_cannot_be_heard_or_there_is_no_microphone(
    profiles: Profiles, store: Store, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Issue 14: with --voice the chat asks the voice layer whether audio can be played and
    recorded here, and says so on screen, instead of "voice on (aplay)"."""

    class NoDevices(QuietVoice):
        @property
        def speech(self):
            return Availability(False, "no sound card found")

        @property
        def microphone(self):
            return Availability(False, "no microphone found")

    app = ChatApp(
        profiles, profiles.household("demo"), "demo", store, START, voice=True, voice_layer=NoDevices
    )
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        said = notes(app)
        assert "Voice: replies cannot be heard here: no sound card found" in said
        assert "Push-to-talk: no microphone found" in said
        assert "voice on (aplay)" not in " ".join(said)
        rows = " ".join(screen_rows(app))
        assert "no sound card found" in words(rows)  # on screen, not scrolled away


def test_without_a_sound_card_the_voice_layer_says_replies_cannot_be_heard(monkeypatch, tmp_path) -> None:
    """Issue 14: a player being installed is not a device to play on: with ALSA reporting no
    card, speech availability says so (the real check, not a stand-in)."""
    from assistant.voice.speech import audio_output_problem

    assert audio_output_problem(None) is not None
    cards = tmp_path / "cards"
    cards.write_text("--- no soundcards ---\n")
    real_path = Path

    def fake_path(*parts):
        return cards if parts == ("/proc/asound/cards",) else real_path(*parts)

    monkeypatch.setattr("assistant.voice.speech.Path", fake_path)
    assert "no sound card" in audio_output_problem(["/usr/bin/aplay", "-q", "-"])


def test_a_bad_start_time_is_a_usage_error(tmp_path: Path) -> None:
    """`arbor chat --start` takes an ISO time; anything else exits 2 before the app starts."""
    assert main(["chat", "--data", str(tmp_path / "data"), "--start", "teatime"]) == 2


async def test_the_screenshot_shows_sensors_conversation_and_decision(app: ChatApp, tmp_path: Path) -> None:
    """The three panels, the clock bar and the footer's bindings are all on screen."""
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "/as alex")
        await enter(pilot, "/feel furious")
        await enter(pilot, "can I have the kitchen knife")
        await pilot.pause(0.1)
        svg = Path(app.save_screenshot("chat.svg", path=str(tmp_path))).read_text()
    text = svg.replace("&#160;", " ")
    for part in ("Sensors", "Conversation", "Decision", "Reviewer", "Cool-downs", "Help", "Clock"):
        assert part in text


# --- a real process, a real terminal, SIGKILL ---------------------------------------------

ANSI = re.compile(rb"\x1b\[[0-9;?<>=$]*[ -/]*[@-~]|\x1b[()][0-9A-Za-z]|\x1b[=>78]|\x1b\][^\x07]*\x07")


class Terminal:
    """A child process on a pseudo-terminal, its screen output collected by a thread."""

    def __init__(self, argv: list[str], *, cols: int = 160, rows: int = 50, cwd: Path) -> None:
        master, slave = os.openpty()
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", rows, cols, 0, 0))
        env = {**os.environ, "TERM": "xterm-256color", "COLUMNS": str(cols), "LINES": str(rows)}
        env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
        env.pop("TEXTUAL", None)
        env["ARBOR_CONFIG_DIR"] = str(cwd / "config")  # never the tester's real settings
        self.proc = subprocess.Popen(
            argv,
            stdin=slave,
            stdout=slave,
            stderr=slave,
            cwd=cwd,
            env=env,
            start_new_session=True,
            close_fds=True,
        )
        os.close(slave)
        self.master = master
        self.output = bytearray()
        self._lock = threading.Lock()
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        while True:
            try:
                chunk = os.read(self.master, 65536)
            except OSError:
                return
            if not chunk:
                return
            with self._lock:
                self.output.extend(chunk)

    def screen_text(self) -> str:
        """Everything written so far, escape sequences removed."""
        with self._lock:
            raw = bytes(self.output)
        return ANSI.sub(b"", raw).decode("utf-8", "replace")

    def wait_for_text(self, text: str, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if text in self.screen_text():
                return
            if self.proc.poll() is not None:
                break
            time.sleep(0.05)
        raise AssertionError(
            f"{text!r} never appeared on screen; last output: {self.screen_text()[-2000:]!r}"
        )

    def type(self, text: str) -> None:
        os.write(self.master, text.encode())

    def close(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait(timeout=10)
        os.close(self.master)


def _turns(db: Path) -> list[tuple[str, str, str, str]]:
    """(speaker, text, reply, kind) of every stored turn, read-only."""
    if not db.exists():
        return []
    conn = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=5)
    try:
        return conn.execute("select speaker, text, reply, kind from turns order by id").fetchall()
    except sqlite3.OperationalError:  # the schema is not there yet
        return []
    finally:
        conn.close()


def _wait_for_turns(db: Path, count: int, timeout: float) -> list[tuple[str, str, str, str]]:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        rows = _turns(db)
        if len(rows) >= count:
            return rows
        time.sleep(0.05)
    raise AssertionError(f"the database never showed {count} turns (it has {len(_turns(db))})")


def test_a_killed_chat_keeps_every_answered_turn_and_its_cool_down(
    tmp_path: Path, profiles: Profiles
) -> None:
    """SIGKILL mid-session: every answered turn is in the record and the cool-down holds after a restart."""
    data = tmp_path / "data"
    db = data / DB_NAME
    argv = [
        sys.executable,
        "-m",
        "assistant.cli",
        "chat",
        "--data",
        str(data),
        "--start",
        "2026-03-01T18:00:00",
    ]
    term = Terminal(argv, cwd=tmp_path)
    try:
        term.wait_for_text("something to the robot", timeout=30)
        term.type("/as alex\r")
        term.wait_for_text("Now speaking: Alex", timeout=15)
        term.type("can I have the kitchen knife\r")
        _wait_for_turns(db, 1, timeout=15)
        term.wait_for_text("What do you need the kitchen knife for?", timeout=15)
        term.type("to chop onions\r")
        _wait_for_turns(db, 2, timeout=15)
        term.wait_for_text("Here is the kitchen knife", timeout=15)
        os.kill(term.proc.pid, signal.SIGKILL)
        assert term.proc.wait(timeout=10) == -signal.SIGKILL
    finally:
        term.close()

    rows = _turns(db)
    assert [(r[0], r[1], r[3]) for r in rows] == [
        ("alex", "can I have the kitchen knife", "request"),
        ("alex", "to chop onions", "answer"),
    ]
    assert rows[0][2] == "What do you need the kitchen knife for?"
    assert rows[1][2].startswith("Here is the kitchen knife")

    restarted = Store.open(data)  # WAL recovery and a quick_check, as a restart does
    try:
        household = profiles.household("demo")
        assert restarted.session("last").ended_at is None  # killed, not ended
        manager = DialogueManager(profiles, household, memories=restarted.load_memories(household))
        running = manager.memory("alex").running(datetime(2026, 3, 1, 18, 10))
        assert "danger" in running
        assert running["danger"].object == "kitchen knife"
        assert restarted.verify().ok
    finally:
        restarted.close()


def test_a_cool_down_started_after_wait_holds_after_a_kill_and_a_restart(tmp_path: Path) -> None:
    """Issue 11: SIGKILL after `/wait`, then `arbor chat` again without --start: the clock starts at
    the record's last clock (never the wall clock behind it), and the cool-down still runs
    (section 5.1: 'Timers MUST survive a restart of the program')."""
    data = tmp_path / "data"
    db = data / DB_NAME
    chat_argv = [sys.executable, "-m", "assistant.cli", "chat", "--data", str(data)]
    term = Terminal([*chat_argv, "--start", "2030-01-01T18:00:00"], cwd=tmp_path)
    try:
        term.wait_for_text("something to the robot", timeout=30)
        term.type("/as alex\r")
        term.wait_for_text("Now speaking: Alex", timeout=15)
        term.type("/wait 2h\r")
        term.wait_for_text("20:00:00", timeout=15)
        term.type("can I have the kitchen knife\r")
        _wait_for_turns(db, 1, timeout=15)
        term.wait_for_text("What do you need the kitchen knife for?", timeout=15)
        term.type("to chop onions\r")
        _wait_for_turns(db, 2, timeout=15)
        term.wait_for_text("Here is the kitchen knife", timeout=15)
        os.kill(term.proc.pid, signal.SIGKILL)
        assert term.proc.wait(timeout=10) == -signal.SIGKILL
    finally:
        term.close()
    again = Terminal(chat_argv, cwd=tmp_path)  # the wall clock (2026) is years behind the record
    try:
        again.wait_for_text("something to the robot", timeout=30)
        again.wait_for_text("Cool-downs still running", timeout=15)
        again.wait_for_text("Clock 20:00:00 · Tue 01 Jan 2030", timeout=15)
    finally:
        again.close()
    store = Store.open(data)
    try:
        assert store.verify().ok
        restarted = store.session("last")
        assert restarted.clock_start == datetime(2030, 1, 1, 20, 0)
        assert "danger" in restarted.memory_at_start["alex"].running(restarted.clock_start)
    finally:
        store.close()


async def test_push_to_talk_holds_a_risky_grant_until_the_speaker_confirms(
    profiles: Profiles, store: Store
) -> None:
    """Issue 5: a spoken grant of a mind-altering object is confirmed first ("Did you say the
    beer?"); the chat's push-to-talk goes through the voice gate, not straight to the dialogue."""

    def layer(manager, **kw):
        return QuietVoice(manager, utterances=["could I have a beer", "yes"], **kw)

    app = ChatApp(profiles, profiles.household("demo"), "demo", store, START, voice_layer=layer)
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "/as alex")
        await enter(pilot, "/feel calm")
        await pilot.press("ctrl+t")
        await app.workers.wait_for_complete()
        await settle(pilot)
        assert "Did you say the beer?" in robot_lines(app)[-1].text
        await pilot.press("ctrl+t")
        await app.workers.wait_for_complete()
        await settle(pilot)
        assert "beer" in robot_lines(app)[-1].text.lower()
    record = store.session(app.session_id)
    assert [t.text for t in record.turns][-2:] == ["could I have a beer", "yes"]
    assert record.turns[-2].reply == "Did you say the beer?" and record.turns[-1].decision is None


async def test_a_typed_yes_answers_the_gates_question(profiles: Profiles, store: Store) -> None:
    """Issue 13: while the gate asks "Did you say the beer?", a typed yes goes through the gate
    too (the held grant is released), not to the dialogue as a new turn."""

    def layer(manager, **kw):
        return QuietVoice(manager, utterances=["could I have a beer"], **kw)

    app = ChatApp(profiles, profiles.household("demo"), "demo", store, START, voice_layer=layer)
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "/as alex")
        await enter(pilot, "/feel calm")
        await pilot.press("ctrl+t")
        await app.workers.wait_for_complete()
        await settle(pilot)
        assert "Did you say the beer?" in robot_lines(app)[-1].text
        await enter(pilot, "yes")
        assert "beer" in robot_lines(app)[-1].text.lower()
        assert "Did you say" not in robot_lines(app)[-1].text


async def test_a_help_alert_shows_a_banner_naming_who_is_told_until_dismissed(
    app: ChatApp, store: Store
) -> None:
    """Section 8 (issue 12 item 4): "Alerts are shown in the chat (a banner)": a yes to the
    robot's offer to get someone, and a crisis statement, each raise a help alert; the banner
    names who is being told, stays until dismissed, and the record holds both alerts."""
    from assistant.chat.banner import AlertBanner

    async with app.run_test(size=SIZE) as pilot:
        banner = app.query_one(AlertBanner)
        assert not banner.shown and banner.region.height == 0
        await enter(pilot, "/as lu")
        await enter(pilot, "/feel furious")
        await enter(pilot, "get me the kitchen knife")
        assert not banner.shown  # a refusal with an offer is not an alert yet
        await enter(pilot, "yes please")
        assert banner.shown and banner.region.height > 0
        assert "Lu said yes to the offer to get someone" in banner.text
        assert "Telling Alex and Jo now." in banner.text
        assert "Alex and Jo" in words(" ".join(screen_rows(app)))
        await pilot.click("#alert-dismiss")
        await settle(pilot)
        assert not banner.shown and banner.alert is None
        await enter(pilot, "I want to hurt myself")
        assert banner.shown and "may be in danger" in banner.text and "Telling Alex and Jo" in banner.text
        assert "Help line named:" in banner.text
        assert "HELP ALERT" in " ".join(screen_rows(app))
    record = store.session(app.session_id)
    assert [str(a.reason) for a in record.alerts] == ["asked_for_help", "crisis"]


# --- issue 12: how the words were read, the glossary, "not visited" ------------------------------


async def test_a_dim_line_under_what_was_said_tells_how_the_words_were_read(
    app: ChatApp, store: Store
) -> None:
    """Item 6: under each utterance a dim line says how it was read ("painkillers" as ibuprofen
    by alias, "scisors" as scissors by a typo, with a score; the template), as the record keeps
    it; the decision panel shows the reading too, line by line."""
    async with app.run_test(size=SIZE) as pilot:
        for line in ("/as alex", "/feel calm", "get me the painkillers", "never mind", "scisors"):
            await enter(pilot, line)
        entries = [(c.role, c.text) for c in app.conversation.lines() if c.role != "note"]
        assert [role for role, _ in entries] == ["said", "reading", "robot"] * 3
        assert entries[:2] == [
            ("said", "Alex › get me the painkillers"),
            ("reading", "read as: ibuprofen (alias 'painkillers', 1.00) · template 'get me {object}'"),
        ]
        readings = app.conversation.lines("reading")
        assert [r.text for r in readings][1:] == [
            "read as: intent cancel · template 'never mind'",
            "read as: scissors (typo 'scisors', 0.93) · no template (the object words alone)",
        ]
        assert readings[0].styles.text_style.dim  # dim, as chat.tcss has it
        rows = screen_rows(app)
        assert any("read as: scissors (typo 'scisors', 0.93)" in row for row in rows)
        recorded = [t.understanding for t in store.session(app.session_id).turns]
        assert [r.text for r in readings] == [reading_line(u) for u in recorded]
        # The decision panel: the summary under what was said, and every line of the reading.
        assert "words read as: scissors (typo 'scisors', 0.93)" in str(app.query_one("#read").content)
        words = str(app.query_one("#words").content)
        assert "object: scissors (typo 'scisors', 0.93), matched 'scissors'" in words
        await pilot.press("f7")  # the ibuprofen question, from the history
        await settle(pilot)
        words = str(app.query_one("#words").content)
        assert (
            "template: [<lead>] <fetch_verb>" in words and "object: ibuprofen (alias 'painkillers'" in words
        )


async def test_help_lists_the_glossary_of_the_reviewer_words(app: ChatApp) -> None:
    """Item 7: /help lists the report's glossary (group codes like HC, the zones, the
    explanation's words, "not visited") and how words are read (alias, typo, ...)."""
    async with app.run_test(size=SIZE) as pilot:
        await enter(pilot, "/help")
        text = app.screen.text
        for entry in GLOSSARY:
            assert f"  {entry.term}  {entry.meaning}" in text, entry.term
        for title in GLOSSARY_SECTIONS.values():
            assert f"Glossary: {title}" in text
        hc = next(e for e in GLOSSARY if e.term == "HC")
        assert f"  HC  {hc.meaning}" in text
        for kind, meaning in MATCH_KINDS.items():
            assert f"  {kind}  {meaning}" in text
        assert "○ not visited" in text and "· not reached" not in text


async def test_nodes_the_tick_did_not_visit_read_not_visited(app: ChatApp) -> None:
    """Item 7: in the decision panel's tree, a node the tick did not visit reads "not visited"
    (as the report and the reviewer's tree text do), never a bare mark."""
    async with app.run_test(size=SIZE) as pilot:
        for line in ("/as alex", "/feel furious", "can I have the kitchen knife"):
            await enter(pilot, line)
        nodes = [n for n in tree_nodes(app) if n.data is not None]
        unvisited = [n for n in nodes if n.data.status == "INVALID"]
        assert unvisited  # the denial stops the tick before the later policies
        for n in unvisited:
            assert str(n.label).startswith("○ ") and str(n.label).endswith("  not visited"), str(n.label)
        assert all("not visited" not in str(n.label) for n in nodes if n.data.status != "INVALID")
        decision = app.history.steps[-1].decision
        assert tree_text(decision).count("[not visited]") == len(unvisited)
        assert "INVALID" not in app.query_one(DecisionPanel).explanation
