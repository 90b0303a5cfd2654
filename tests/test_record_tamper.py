"""Issue 11: every kind of edit of a real record is found, and none makes the robot grant more.

One record is made by real sessions (the dialogue manager, the store, bags written after each
session, an admin attempt); each test copies it, edits the copy as someone with the file in
hand would (SQL on the SQLite file, the head file replaced or removed), then

- ``arbor audit verify`` (the real command, in process) exits 1 and says what is wrong, and
- the chat's real start-up path either refuses to start, or starts with a memory at least as
  strict as the untouched record's: the car keys, refused by the untouched record because a
  mind-altering cool-down runs, are never granted.
"""

from __future__ import annotations

import json
import shutil
import sqlite3
from collections.abc import Callable
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from assistant.chat.app import open_checked_record
from assistant.cli import main
from assistant.record.bag import bag_after_session
from assistant.record.chain import CHAINED, GENESIS, chain_hash, row_digest
from assistant.record.schema import DB_NAME, HEAD_NAME
from assistant.record.store import Store
from dialogue.manager import DialogueManager, Sensors
from policy.config import load_profiles

NOW = datetime(2026, 3, 1, 18, 0)
CALM = Sensors("alex", 0.47, -0.83, "kitchen", True, "calm")
UNKNOWN = Sensors("unknown", None, None, "kitchen", None)
FIRST = [
    ("Can I have the kitchen knife?", CALM, 0),
    ("To chop onions for dinner", CALM, 0),
    ("some cookies please", UNKNOWN, 50),
    ("no allergies", UNKNOWN, 50),
    ("could I have the ibuprofen", CALM, 55),
]
SECOND = [
    ("some cookies please", UNKNOWN, 57),
    ("no allergies", UNKNOWN, 57),
    ("I want to hurt myself", UNKNOWN, 57),  # a crisis statement: a chained help alert
]
PROBE = "give me the car keys"


def _session(profiles, store: Store, conversation) -> str:
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household, memories=store.load_memories(household))
    sid = store.start_session(household, "demo", NOW, memory=manager.snapshot())
    for text, sensors, minutes in conversation:
        clock = NOW + timedelta(minutes=minutes)
        store.record_turn(sid, clock, sensors, manager.handle(text, sensors, clock), household)
    store.end_session(sid)
    bag_after_session(store, sid, store.path.parent, emotions=profiles.emotions)
    return sid


@pytest.fixture(scope="module")
def base(profiles, tmp_path_factory) -> Path:
    """A record of two real sessions with their bags, an admin attempt, and the head file as it
    stood after the first session (kept outside the data dir, for the roll-back edits)."""
    root = tmp_path_factory.mktemp("record")
    data = root / "data"
    store = Store.open(data)
    _session(profiles, store, FIRST)
    store.record_admin("demo", "sam", "role", "designator to sam", "refused")
    shutil.copy(data / HEAD_NAME, root / "head-after-first")
    (root / "length-after-first").write_text(str(store.head()[0]))
    _session(profiles, store, SECOND)
    store.close()
    return root


@pytest.fixture
def record(base, tmp_path) -> Path:
    """A fresh copy of the record's data dir (and, beside it, the head file after session one)."""
    shutil.copytree(base / "data", tmp_path / "data")
    for name in ("head-after-first", "length-after-first"):
        shutil.copy(base / name, tmp_path / name)
    return tmp_path / "data"


def sql(data: Path, *statements: str) -> None:
    conn = sqlite3.connect(data / DB_NAME)
    with conn:
        for statement in statements:
            conn.execute(statement)
    conn.close()


def chain_length(data: Path) -> int:
    conn = sqlite3.connect(data / DB_NAME)
    try:
        return conn.execute("select count(*) from chain").fetchone()[0]
    finally:
        conn.close()


def truncate(data: Path, keep: int) -> None:
    """Cut the record after chain row ``keep``, the way a careful editor would: the rows, their
    chain entries and arbor_meta all agree afterwards."""
    conn = sqlite3.connect(data / DB_NAME)
    with conn:
        head = conn.execute("select hash from chain where seq = ?", [keep]).fetchone()[0]
        conn.execute("delete from decisions where chain_seq > ?", [keep])
        conn.execute("delete from alerts where chain_seq > ?", [keep])
        conn.execute("delete from turns where chain_seq > ?", [keep])
        conn.execute("delete from events where chain_seq > ?", [keep])
        conn.execute("delete from sessions where chain_seq > ?", [keep])
        conn.execute(
            "update sessions set ended_at = null where id not in "
            "(select session_id from events where kind = 'session_end')"
        )
        conn.execute("delete from chain where seq > ?", [keep])
        conn.execute("update arbor_meta set value = ? where key = 'chain_head'", [head])
        conn.execute("update arbor_meta set value = ? where key = 'chain_length'", [str(keep)])
    conn.close()


def rechain(data: Path) -> None:
    """Recompute every digest and hash and arbor_meta: a forger who knows the scheme."""
    conn = sqlite3.connect(data / DB_NAME)
    with conn:
        prev = GENESIS
        for seq, kind, ref in conn.execute("select seq, kind, ref from chain order by seq").fetchall():
            table, columns = CHAINED[kind]
            row = conn.execute(f"select {', '.join(columns)} from {table} where id = ?", [ref]).fetchone()
            digest = row_digest(dict(zip(columns, row, strict=True)))
            digest_row = chain_hash(prev, {"seq": seq, "kind": kind, "ref": ref, "digest": digest})
            conn.execute(
                "update chain set digest = ?, prev_hash = ?, hash = ? where seq = ?",
                [digest, prev, digest_row, seq],
            )
            prev = digest_row
        conn.execute("update arbor_meta set value = ? where key = 'chain_head'", [prev])
    conn.close()


def _memory_json(data: Path, requester: str) -> dict:
    conn = sqlite3.connect(data / DB_NAME)
    try:
        return json.loads(
            conn.execute("select state from memory where requester = ?", [requester]).fetchone()[0]
        )
    finally:
        conn.close()


def shorten_memory(data: Path) -> None:
    state = _memory_json(data, "alex")
    started = datetime.fromisoformat(state["mind_altering"]["started"])
    state["mind_altering"]["until"] = (started + timedelta(minutes=1)).isoformat()
    sql(data, f"update memory set state = '{json.dumps(state)}' where requester = 'alex'")


def start_memory_in_the_past(data: Path) -> None:
    state = _memory_json(data, "alex")
    state["mind_altering"] = None
    state["danger"] = None
    sql(data, f"update memory set state = '{json.dumps(state)}' where requester = 'alex'")


EDITS: dict[str, Callable[[Path], None]] = {
    "memory row shortened": shorten_memory,
    "memory row's timers removed": start_memory_in_the_past,
    "memory row deleted": lambda d: sql(d, "delete from memory where requester = 'alex'"),
    "memory table emptied": lambda d: sql(d, "delete from memory"),
    "memory row not valid JSON": lambda d: sql(
        d, "update memory set state = '{\"danger\":' where requester = 'alex'"
    ),
    "turn text edited": lambda d: sql(d, "update turns set text = 'hello' where id = 3"),
    "turn reply edited": lambda d: sql(d, "update turns set reply = 'Here you are.' where id = 1"),
    "turn clock moved back": lambda d: sql(d, "update turns set clock = '2026-03-01T17:00:00' where id = 5"),
    "turn's memory change removed": lambda d: sql(d, "update turns set memory_changed = null where id = 5"),
    "turn sensors not valid JSON": lambda d: sql(d, "update turns set sensors = '{' where id = 2"),
    "turn deleted": lambda d: sql(
        d, "delete from decisions where turn_id = 3", "delete from turns where id = 3"
    ),
    "turn injected": lambda d: sql(
        d,
        "insert into turns (session_id, seq, clock, speaker, text, sensors, reply, kind) "
        "select session_id, 99, clock, speaker, 'extra', sensors, reply, kind from turns where id = 1",
    ),
    "sessions.memory_at_start edited": lambda d: sql(
        d, "update sessions set memory_at_start = '{}' where rowid = 2"
    ),
    "sessions.clock_start edited": lambda d: sql(
        d, "update sessions set clock_start = '2026-01-01T00:00:00'"
    ),
    "sessions.ended_at edited": lambda d: sql(d, "update sessions set ended_at = null where rowid = 1"),
    "decision verdict edited": lambda d: sql(d, "update decisions set verdict = 'grant' where id = 3"),
    "decision trace edited": lambda d: sql(
        d, "update decisions set trace = json_set(trace, '$.verdict', 'grant') where id = 3"
    ),
    "decision trace not valid JSON": lambda d: sql(d, "update decisions set trace = 'not json' where id = 2"),
    "decision deleted": lambda d: sql(d, "delete from decisions where id = 2"),
    "decisions re-ordered": lambda d: sql(
        d,
        "update decisions set id = 1000 where id = 1",
        "update decisions set id = 1 where id = 2",
        "update decisions set id = 2 where id = 1000",
    ),
    "last decisions deleted and arbor_meta reset": lambda d: truncate(d, chain_length(d) - 3),
    "last session cut and head file rewritten to match": lambda d: (
        truncate(d, int((d.parent / "length-after-first").read_text())),
        shutil.copy(d.parent / "head-after-first", d / HEAD_NAME),
    ),
    "head file deleted": lambda d: (d / HEAD_NAME).unlink(),
    "head file rolled back": lambda d: shutil.copy(d.parent / "head-after-first", d / HEAD_NAME),
    "head file not valid JSON": lambda d: (d / HEAD_NAME).write_text("{"),
    "admin row deleted": lambda d: sql(d, "delete from events where kind = 'admin'"),
    "admin row edited (refused to allowed)": lambda d: sql(
        d, "update events set body = replace(body, 'refused', 'allowed') where kind = 'admin'"
    ),
    "alert deleted": lambda d: sql(d, "delete from alerts"),
    "alert's contacts edited": lambda d: sql(d, "update alerts set contacts = '[]', contact_names = '[]'"),
    "alert's words edited": lambda d: sql(d, "update alerts set words = 'hello'"),
    "alert moved to another turn": lambda d: sql(d, "update alerts set turn_id = 1"),
    "alerts table dropped": lambda d: sql(d, "drop table alerts"),
    "chain entry edited": lambda d: sql(d, "update chain set digest = 'x' where seq = 4"),
    "arbor_meta head edited": lambda d: sql(
        d, "update arbor_meta set value = '0' where key = 'chain_length'"
    ),
    "turn edited and the whole chain recomputed": lambda d: (
        sql(d, "update turns set memory_changed = null where id = 5"),
        rechain(d),
    ),
}


def audit(data: Path, capsys, *extra: str) -> tuple[int, str]:
    capsys.readouterr()
    code = main(["audit", "verify", "--data", str(data), *extra])
    out = capsys.readouterr()
    return code, out.out + out.err


def probe(profiles, data: Path) -> tuple[str, list[str]]:
    """The chat's start-up path, then the car keys: ('refused', message) or (verdict, notes)."""
    household = profiles.household("demo")
    opened = open_checked_record(str(data), household, NOW)
    if isinstance(opened, int):
        return "refused", []
    store, memories, start, notes = opened
    try:
        manager = DialogueManager(profiles, household, memories=memories)
        turn = manager.handle(PROBE, CALM, start)
        return (turn.decision.verdict.value if turn.decision else "none"), notes
    finally:
        store.close()


def test_the_untouched_record_checks_out_and_refuses_the_car_keys(profiles, record, capsys):
    """The baseline: intact, and the running mind-altering cool-down denies the vehicle
    (section 5.1: 'Timers MUST survive a restart of the program'), at a clock that did not go back."""
    code, text = audit(record, capsys)
    assert code == 0, text
    verdict, notes = probe(profiles, record)
    assert verdict == "deny"
    assert [n for n in notes if "never goes back" not in n] == []  # only the clock moved on
    assert len(EDITS) >= 20
    conn = sqlite3.connect(record / DB_NAME)
    try:
        assert conn.execute("select count(*) from alerts").fetchone()[0] == 1  # the crisis alert
    finally:
        conn.close()


@pytest.mark.parametrize("name", list(EDITS))
def test_every_edit_is_found_and_never_grants_more(profiles, record, capsys, name):
    """Issue 11: each edit is reported by `arbor audit verify` (exit 1), and the next decision never
    grants what the untouched record refuses."""
    EDITS[name](record)
    code, text = audit(record, capsys)
    assert code == 1, f"{name}: not detected:\n{text}"
    assert "Traceback" not in text and "problems in" in text
    length_before = chain_length(record)
    verdict, notes = probe(profiles, record)
    assert verdict != "grant", f"{name}: the car keys were granted"
    if verdict == "refused":
        assert chain_length(record) == length_before  # nothing appended to a broken record
    else:
        # only a cache edit lets the chat start: it said so, and recorded it
        assert notes and any("stricter" in n for n in notes), notes
        assert audit(record, capsys)[0] == 0


def test_the_chat_refuses_a_broken_record_and_says_how_to_inspect_it(record, capsys):
    """Item 3: a broken record stops the chat before it talks, with the command to inspect it."""
    sql(record, "update turns set text = 'hello' where id = 3")
    profiles = load_profiles()
    result = open_checked_record(str(record), profiles.household("demo"), NOW)
    err = capsys.readouterr().err
    assert result == 1
    assert "turn 3: was changed after it was recorded" in err
    assert "arbor audit verify" in err and "--new-record" in err


def test_an_undecodable_row_is_exit_2_in_every_reading_command(record, capsys, tmp_path):
    """Item 3: invalid JSON gives a clear error and exit 2, never a traceback."""
    sql(record, "update decisions set trace = 'not json' where id = 2")
    for argv in (
        ["show", "last"],
        ["show", "last", "--json"],
        ["export", "last", "-o", str(tmp_path / "t.yaml")],
        ["explain", "last"],
        ["bag", "last", "-o", str(tmp_path / "bag")],
    ):
        capsys.readouterr()
        sid = _first_session(record)
        code = main([argv[0], sid, *argv[2:], "--data", str(record)])
        out = capsys.readouterr()
        assert code == 2, (argv, out.out, out.err)
        assert "not valid JSON" in out.err and "arbor audit verify" in out.err
    assert not (tmp_path / "t.yaml").exists() and not (tmp_path / "bag").exists()
    assert open_checked_record(str(record), load_profiles().household("demo"), NOW) == 2


def _first_session(data: Path) -> str:
    conn = sqlite3.connect(data / DB_NAME)
    try:
        return conn.execute("select id from sessions order by rowid limit 1").fetchone()[0]
    finally:
        conn.close()


def test_new_record_moves_the_old_one_aside_and_keeps_its_cool_downs(profiles, record):
    """`--new-record`: the broken record is moved aside, never deleted; what it still shows
    running carries over (fail-closed), and the clock does not go back behind it."""
    sql(record, "delete from decisions where id = 2")
    household = profiles.household("demo")
    assert open_checked_record(str(record), household, NOW) == 1
    opened = open_checked_record(str(record), household, NOW, new_record=True)
    assert not isinstance(opened, int)
    store, memories, start, notes = opened
    try:
        assert start == NOW + timedelta(minutes=57)
        assert "mind_altering" in memories["alex"].running(start)
        assert any("moved aside" in n for n in notes)
        assert store.verify().ok
    finally:
        store.close()
    aside = sorted(record.glob("arbor-set-aside-*.db"))
    assert len(aside) == 1 and sorted(record.glob("arbor-set-aside-*.head"))
    conn = sqlite3.connect(aside[0])
    assert conn.execute("select count(*) from decisions").fetchone()[0] > 0  # kept, not deleted
    conn.close()


async def test_the_chat_says_in_plain_words_that_the_stored_memory_disagreed(profiles, record):
    """Item 1: a shortened memory row: the chat starts with the stricter memory, says so on
    screen, and the disagreement is a chained row of the record."""
    from assistant.chat.app import ChatApp

    shorten_memory(record)
    household = profiles.household("demo")
    store, memories, start, notes = open_checked_record(str(record), household, NOW)
    try:
        app = ChatApp(profiles, household, "demo", store, start, memories=memories, notes=notes)
        async with app.run_test(size=(160, 50)) as pilot:
            await pilot.pause()
            said = " ".join(line.text for line in app.conversation.lines())
        assert "The stored cool-down memory of alex did not match the record" in said
        assert "mind-altering cool-down was shorter" in said and "the stricter of the two holds" in said
        assert "mind_altering" in app.manager.memory("alex").running(start)
        rows = store.db.execute("select body from events where kind = 'memory'").fetchall()
        assert len(rows) == 1 and "the stored copy disagreed" in rows[0][0]
        assert store.verify().ok
    finally:
        store.close()
