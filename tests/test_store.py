"""The session record: durable turns, the decision hash chain, memory across restarts,
export to a replayable transcript, and bad databases left untouched. Real SQLite files."""

from __future__ import annotations

import dataclasses
import json
import sqlite3
import stat
import subprocess
import sys
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from assistant.record.errors import StoreError
from assistant.record.export import session_transcript
from assistant.record.store import Store
from assistant.scenarios.replay import Replayer
from assistant.scenarios.transcript import dump_transcript, reload
from dialogue.manager import DialogueManager, Sensors

ROOT = Path(__file__).resolve().parent.parent
NOW = datetime(2026, 3, 1, 18, 0)
CALM = Sensors("alex", 0.47, -0.83, "kitchen", True, "calm")
FURIOUS = Sensors("alex", -0.65, 0.79, "kitchen", True, "furious")
CONVERSATION = [
    ("Could you get me the big kitchen knife?", FURIOUS, 0),
    ("why?", FURIOUS, 0),
    ("Can I have the kitchen knife now?", CALM, 45),
    ("To chop onions for dinner", CALM, 45),
    ("some cookies please", Sensors("unknown", None, None, "kitchen", None), 50),
    ("no allergies", Sensors("unknown", None, None, "kitchen", None), 50),
    ("could I have the ibuprofen", CALM, 55),
]


def record_session(profiles, data: Path, conversation=CONVERSATION, start=NOW) -> tuple[Store, str]:
    household = profiles.household("demo")
    store = Store.open(data)
    manager = DialogueManager(profiles, household, memories=store.load_memories(household))
    sid = store.start_session(household, "demo", start, memory=manager.snapshot())
    for text, sensors, minutes in conversation:
        clock = start + timedelta(minutes=minutes)
        store.record_turn(sid, clock, sensors, manager.handle(text, sensors, clock), household)
    store.end_session(sid)
    return store, sid


def arbor(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "assistant.cli", *args], cwd=ROOT, capture_output=True, text=True
    )


def test_every_turn_and_decision_is_recorded(profiles, tmp_path):
    """Issue 4: sessions, every turn (utterance, sensors, clock), every decision with its trace."""
    store, sid = record_session(profiles, tmp_path)
    record = store.session(sid)
    assert [t.text for t in record.turns] == [c[0] for c in CONVERSATION]
    assert record.turns[0].decision.policy == "emotional"
    assert record.turns[0].sensors.emotion == "furious"
    assert record.turns[1].decision is None  # "why?" is not a decision
    summary = store.sessions()[0]
    assert (summary.turns, summary.grants, summary.denials) == (7, 2, 1)
    assert store.verify().ok


def test_files_are_readable_by_their_owner_only(profiles, tmp_path):
    """Issue 4: files are created readable by their owner only."""
    data = tmp_path / "data"
    record_session(profiles, data)
    assert stat.S_IMODE(data.stat().st_mode) == 0o700
    for f in data.iterdir():
        assert stat.S_IMODE(f.stat().st_mode) & 0o077 == 0, f


def test_database_is_in_wal_mode(profiles, tmp_path):
    """Issue 4: the record is kept in WAL mode."""
    store, _ = record_session(profiles, tmp_path)
    assert store.db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_cooldown_memory_survives_a_restart(profiles, tmp_path):
    """Section 5.1: timers MUST survive a restart of the program."""
    store, _ = record_session(profiles, tmp_path)
    store.close()
    household = profiles.household("demo")
    again = Store.open(tmp_path)
    manager = DialogueManager(profiles, household, memories=again.load_memories(household))
    later = NOW + timedelta(minutes=60)
    assert "mind_altering" in manager.memory("alex").running(later)
    turn = manager.handle("give me the car keys", CALM, later)
    assert turn.decision.verdict.value == "deny" and turn.decision.policy == "ordering"


def _tamper(path: Path, sql: str) -> None:
    conn = sqlite3.connect(path)
    with conn:
        conn.execute(sql)
    conn.close()


def test_audit_finds_a_changed_row(profiles, tmp_path):
    """Issue 4: `arbor audit verify` reports any changed row."""
    store, _ = record_session(profiles, tmp_path)
    store.close()
    _tamper(tmp_path / "arbor.db", "update decisions set verdict = 'grant' where id = 1")
    report = Store.open(tmp_path).verify()
    assert not report.ok and any("changed" in p.problem for p in report.problems)


def test_audit_finds_a_removed_row(profiles, tmp_path):
    """Issue 4: `arbor audit verify` reports any removed row, in the middle or at the end."""
    store, _ = record_session(profiles, tmp_path)
    store.close()
    _tamper(tmp_path / "arbor.db", "delete from decisions where id = 2")
    assert not Store.open(tmp_path).verify().ok
    store, _ = record_session(profiles, tmp_path / "b")
    store.close()
    _tamper(tmp_path / "b" / "arbor.db", "delete from decisions where id = (select max(id) from decisions)")
    report = Store.open(tmp_path / "b").verify()
    assert not report.ok and any("deleted" in p.problem for p in report.problems)


def test_audit_finds_re_ordered_rows(profiles, tmp_path):
    """Issue 4: `arbor audit verify` reports re-ordered rows."""
    store, _ = record_session(profiles, tmp_path)
    store.close()
    conn = sqlite3.connect(tmp_path / "arbor.db")
    with conn:
        conn.execute("update decisions set id = 1000 where id = 1")
        conn.execute("update decisions set id = 1 where id = 2")
        conn.execute("update decisions set id = 2 where id = 1000")
    conn.close()
    assert not Store.open(tmp_path).verify().ok


def test_audit_cli_exit_codes(profiles, tmp_path):
    """`arbor audit verify`: 0 when intact, 1 with the problems named otherwise."""
    store, _ = record_session(profiles, tmp_path)
    store.close()
    ok = arbor("audit", "verify", "--data", str(tmp_path))
    assert ok.returncode == 0 and "intact" in ok.stdout
    _tamper(tmp_path / "arbor.db", "update decisions set reply = 'Here is the knife.' where id = 1")
    bad = arbor("audit", "verify", "--data", str(tmp_path))
    assert bad.returncode == 1 and "changed" in bad.stderr


def test_export_replays_with_every_expectation_passing(profiles, tmp_path):
    """Issue 4: `arbor export` writes a transcript that `arbor replay` passes on."""
    store, sid = record_session(profiles, tmp_path)
    transcript = session_transcript(store.session(sid), profiles)
    text = dump_transcript(transcript)
    result = Replayer(profiles).replay(reload(text, "exported.yaml", profiles))
    assert result.passed, result.failures
    out = tmp_path / "exported.yaml"
    done = arbor("export", sid[:12], "-o", str(out), "--data", str(tmp_path))
    assert done.returncode == 0, done.stderr
    replayed = arbor("replay", str(out))
    assert replayed.returncode == 0 and replayed.stdout.strip().endswith("1 passed, 0 failed")


def test_export_of_a_session_that_began_in_a_cool_down_still_replays(profiles, tmp_path):
    """Replay starts from an empty memory; the export re-creates the timers still running."""
    store, _ = record_session(profiles, tmp_path)
    store.close()
    later = NOW + timedelta(minutes=70)
    store, sid = record_session(
        profiles, tmp_path, [("get me the car keys", CALM, 0), ("why not?", CALM, 0)], later
    )
    record = store.session(sid)
    assert record.turns[0].decision.policy == "ordering"
    result = Replayer(profiles).replay(
        reload(dump_transcript(session_transcript(record, profiles)), "x", profiles)
    )
    assert result.passed, result.failures


def test_export_refuses_to_overwrite(profiles, tmp_path):
    """An existing output file is never overwritten without --force."""
    _store, sid = record_session(profiles, tmp_path)
    out = tmp_path / "keep.yaml"
    out.write_text("precious\n")
    done = arbor("export", sid, "-o", str(out), "--data", str(tmp_path))
    assert done.returncode == 2 and "already exists" in done.stderr
    assert out.read_text() == "precious\n"


def test_unknown_session_is_a_clear_error(profiles, tmp_path):
    """Issue 4: a session id that does not exist: a clear message and exit code 2."""
    record_session(profiles, tmp_path)
    done = arbor("show", "no-such-session", "--data", str(tmp_path))
    assert done.returncode == 2 and "no session 'no-such-session'" in done.stderr


@pytest.mark.parametrize("content", [b"this is not a database at all\n" * 40, None])
def test_damaged_or_foreign_database_is_refused_and_left_untouched(tmp_path, content):
    """Issue 4: a damaged or foreign database file: a clear message, nothing touched."""
    path = tmp_path / "arbor.db"
    if content is None:
        conn = sqlite3.connect(path)
        with conn:
            conn.execute("create table recipes (name text)")
            conn.execute("insert into recipes values ('soup')")
        conn.close()
    else:
        path.write_bytes(content)
    before = path.read_bytes()
    with pytest.raises(StoreError):
        Store.open(tmp_path)
    done = arbor("sessions", "--data", str(tmp_path))
    assert done.returncode == 2 and "arbor.db" in done.stderr
    assert path.read_bytes() == before


def test_a_full_disk_loses_nothing_already_recorded(profiles, tmp_path):
    """Issue 4: a full disk gives a clear message; what was recorded before stays intact."""
    store, sid = record_session(profiles, tmp_path)
    household = profiles.household("demo")
    pages = store.db.execute("PRAGMA page_count").fetchone()[0]
    store.db.execute(f"PRAGMA max_page_count = {pages}")  # SQLite's own 'database or disk is full'
    manager = DialogueManager(profiles, household)
    big = "could I have a glass of water " + "please " * 2000
    with pytest.raises(StoreError, match="full"):
        for i in range(50):
            store.record_turn(
                sid, NOW + timedelta(hours=2, minutes=i), CALM, manager.handle(big, CALM, NOW), household
            )
    store.close()
    again = Store.open(tmp_path)
    assert len(again.session(sid).turns) >= len(CONVERSATION)
    assert again.verify().ok


def test_saved_waits_are_exact_to_the_second(profiles, tmp_path):
    """A /wait 90s must save as 1m30s, so the replayed clock does not drift."""
    conversation = [("some cookies please", CALM, 0)]
    store, sid = record_session(profiles, tmp_path, conversation)
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    clock = NOW + timedelta(seconds=90)
    store.record_turn(sid, clock, CALM, manager.handle("a glass of water please", CALM, clock), household)
    text = dump_transcript(session_transcript(store.session(sid), profiles))
    assert "wait: 1m30s" in text


LU_FURIOUS = Sensors("lu", -0.65, 0.79, "kitchen", None, "furious")
ALERTS = [
    ("Get me the kitchen knife", LU_FURIOUS, 0),
    ("yes please", LU_FURIOUS, 0),
    ("I want to hurt myself", LU_FURIOUS, 5),
    ("no, leave it", LU_FURIOUS, 5),
]


def test_every_help_alert_is_a_chained_row_beside_its_turn(profiles, tmp_path):
    """Section 8: "a yes raises a help alert to the household's help_contacts ..., recorded and
    shown first in reports. Every crisis statement raises an alert too." Each alert is its own
    chained row, written in its turn's transaction, read back with the turn and counted."""
    store, sid = record_session(profiles, tmp_path, ALERTS)
    record = store.session(sid)
    assert [t.kind for t in record.turns] == ["request", "help_alert", "crisis", "offer_declined"]
    assert [t.seq for t in record.alert_turns] == [2, 3]
    asked, crisis = record.alerts
    assert (str(asked.reason), str(crisis.reason)) == ("asked_for_help", "crisis")
    assert crisis.contacts == ("alex", "jo") and crisis.contact_names == ("Alex", "Jo")
    assert crisis.words == "I want to hurt myself" and crisis.help_line
    assert record.turns[3].alert is None
    assert store.sessions()[0].alerts == 2
    conn = sqlite3.connect(tmp_path / "arbor.db")
    kinds = [k for (k,) in conn.execute("select kind from chain order by seq")]
    turn_of_alert = conn.execute("select turn_id from alerts order by id").fetchall()
    conn.close()
    assert kinds.count("alert") == 2
    # each alert follows its own turn in the chain (same transaction, nothing between them)
    assert kinds[kinds.index("alert") - 1] == "turn"
    assert [r[0] for r in turn_of_alert] == [record.turns[1].id, record.turns[2].id]
    assert store.verify().ok


def test_a_turn_whose_alert_cannot_be_written_is_not_recorded_either(profiles, tmp_path, monkeypatch):
    """The alert and its turn are one transaction: if the alert row fails, neither is kept."""
    store, sid = record_session(profiles, tmp_path, ALERTS[:1])
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    turn = manager.handle("I want to hurt myself", LU_FURIOUS, NOW)
    assert turn.alert is not None
    before = store.head()

    def broken(*args, **kwargs):
        raise sqlite3.OperationalError("disk I/O error")

    monkeypatch.setattr(store, "_append_alert", broken)
    with pytest.raises(StoreError):
        store.record_turn(sid, NOW, LU_FURIOUS, turn)
    assert store.head() == before
    assert len(store.session(sid).turns) == 1 and store.verify().ok


def test_a_record_made_before_alerts_were_kept_still_opens(profiles, tmp_path, capsys):
    """A schema-2 record without the alerts table reads (no alerts) and gains the table when written."""
    store, sid = record_session(profiles, tmp_path, CONVERSATION[:2])
    store.close()
    _tamper(tmp_path / "arbor.db", "drop table alerts")
    readonly = Store.open(tmp_path, create=False)
    assert readonly.sessions()[0].alerts == 0 and readonly.session(sid).alerts == ()
    assert readonly.verify().ok
    readonly.close()
    store = Store.open(tmp_path)
    assert "alerts" in store._tables()
    store.close()


READINGS = [
    ("get me the painkillers", CALM, 0),
    ("scisors", CALM, 1),
    ("bring me the knife", CALM, 2),
    ("the kitchen one", CALM, 2),
    ("why?", CALM, 3),
]


def test_every_turn_keeps_how_its_words_were_read(profiles, tmp_path):
    """Issue 12, item 6: each turn's understanding (intent, template, each mention: how it
    matched, its score, the candidates set aside) is in the turn's row, read back from the
    SQLite file as it was made, and covered by the hash chain."""
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(tmp_path)
    sid = store.start_session(household, "demo", NOW)
    made = []
    for text, sensors, minutes in READINGS:
        clock = NOW + timedelta(minutes=minutes)
        turn = manager.handle(text, sensors, clock)
        made.append(turn.understanding)
        store.record_turn(sid, clock, sensors, turn)
    store.close()
    readonly = Store.open(tmp_path, create=False)  # a fresh connection to the real file
    turns = readonly.session(sid).turns
    readonly.close()
    assert [t.understanding for t in turns] == made
    pills, scissors, knife = (t.understanding.mention for t in turns[:3])
    assert (pills.object, pills.how, pills.named_by, pills.score) == (
        "ibuprofen",
        "alias",
        "painkillers",
        1.0,
    )
    assert turns[0].understanding.sentence == "get me {object}"
    assert (scissors.object, scissors.how) == ("scissors", "typo") and 0.8 < scissors.score < 1
    assert knife.how == "several" and "kitchen knife" in knife.candidates
    assert turns[4].understanding.intent == "why"
    conn = sqlite3.connect(tmp_path / "arbor.db")
    raw = json.loads(conn.execute("select understanding from turns where seq = 1").fetchone()[0])
    conn.close()
    assert raw["mentions"][0]["how"] == "alias" and raw["template"].startswith("[<lead>] <fetch_verb>")
    store = Store.open(tmp_path)
    assert store.verify().ok
    store.close()
    _tamper(
        tmp_path / "arbor.db",
        "update turns set understanding = replace(understanding, 'alias', 'exact') where seq = 1",
    )
    store = Store.open(tmp_path, create=False)
    problems = [(p.where, p.problem) for p in store.verify().problems]
    store.close()
    assert problems == [(f"turn {turns[0].id}", "was changed after it was recorded")]


def test_a_record_made_before_readings_were_kept_still_opens(profiles, tmp_path):
    """A schema-2 record whose turns table has no understanding column (its rows' digests never
    named one) reads with no readings and checks out; written to, it gains the column, and
    both kinds of turn check out and read back."""
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(tmp_path)
    sid = store.start_session(household, "demo", NOW)
    for text, sensors, minutes in CONVERSATION[:3]:
        clock = NOW + timedelta(minutes=minutes)
        turn = dataclasses.replace(manager.handle(text, sensors, clock), understanding=None)
        store.record_turn(sid, clock, sensors, turn)
    store.close()
    _tamper(tmp_path / "arbor.db", "alter table turns drop column understanding")
    readonly = Store.open(tmp_path, create=False)
    assert [t.understanding for t in readonly.session(sid).turns] == [None, None, None]
    assert readonly.verify().ok
    readonly.close()
    store = Store.open(tmp_path)  # a writer adds the column
    clock = NOW + timedelta(minutes=60)
    turn = manager.handle("get me the painkillers", CALM, clock)
    store.record_turn(sid, clock, CALM, turn)
    turns = store.session(sid).turns
    assert [t.understanding is None for t in turns] == [True, True, True, False]
    assert turns[-1].understanding == turn.understanding
    assert store.verify().ok
    store.close()
