"""The record's commit path: its durability setting, the head file rewritten in place, and
WAL checkpoints from a thread of their own. Real SQLite files, real turns.

The kill -9 tests are elsewhere (``test_serve.py``: a serving node killed mid-burst;
``test_chat.py``: the chat); these check the parts those rely on, one by one."""

from __future__ import annotations

import json
import os
import time
from datetime import datetime, timedelta

import pytest

from assistant.record.errors import StoreError
from assistant.record.headfile import HEAD_SIZE
from assistant.record.schema import HEAD_NAME
from assistant.record.store import Store
from dialogue.manager import DialogueManager, Sensors

NOW = datetime(2026, 3, 1, 18, 0)
CALM = Sensors("alex", 0.47, -0.83, "kitchen", True, "calm")
TEXTS = ["Can I have the kitchen knife?", "To chop onions", "a beer please", "some cookies please"]


def record(profiles, store: Store, turns: int) -> str:
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household, memories=store.load_memories(household))
    sid = store.start_session(household, "demo", NOW, memory=manager.snapshot())
    for i in range(turns):
        clock = NOW + timedelta(minutes=i)
        store.record_turn(sid, clock, CALM, manager.handle(TEXTS[i % len(TEXTS)], CALM, clock))
    return sid


@pytest.mark.parametrize(("mode", "level"), [("normal", 1), ("full", 2)])
def test_arbor_sync_chooses_what_a_commit_survives(tmp_path, monkeypatch, mode, level):
    monkeypatch.setenv("ARBOR_SYNC", mode)
    store = Store.open(tmp_path)
    assert store.sync == mode
    assert store.conn.execute("PRAGMA synchronous").fetchone()[0] == level
    assert store.conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    store.close()


def test_an_unknown_arbor_sync_is_refused_with_its_choices(tmp_path, monkeypatch):
    monkeypatch.setenv("ARBOR_SYNC", "off")
    with pytest.raises(StoreError, match="ARBOR_SYNC is one of normal, full, not 'off'"):
        Store.open(tmp_path)
    assert not (tmp_path / "arbor.db").exists()


def test_the_head_file_is_rewritten_in_place_whole_and_follows_every_commit(profiles, tmp_path):
    store = Store.open(tmp_path)
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    sid = store.start_session(household, "demo", NOW, memory={})
    head = tmp_path / HEAD_NAME
    inode = head.stat().st_ino
    for i, text in enumerate(TEXTS):
        clock = NOW + timedelta(minutes=i)
        store.record_turn(sid, clock, CALM, manager.handle(text, CALM, clock))
        assert head.stat().st_ino == inode and head.stat().st_size == HEAD_SIZE
        data = json.loads(head.read_text())
        assert (data["length"], data["head"]) == store.head() and "pending_from" not in data
    assert not list(tmp_path.glob(".arbor.head.*"))  # no temporary file left behind

    # Replaced from outside (shorter, by another inode): the next commit writes it whole again.
    head.unlink()
    head.write_text(json.dumps({"length": 1, "head": "0" * 64}))
    store.record_turn(sid, NOW + timedelta(hours=1), CALM, manager.handle("why?", CALM, NOW))
    data = json.loads(head.read_text())
    assert (data["length"], data["head"]) == store.head() and head.stat().st_size == HEAD_SIZE
    assert store.verify().ok
    store.close()


def test_checkpoints_run_in_their_own_thread_and_the_record_stays_whole(profiles, tmp_path):
    store = Store.open(tmp_path)
    store.checkpoint_in_background()
    assert store.conn.execute("PRAGMA wal_autocheckpoint").fetchone()[0] > 1000  # only a backstop
    checkpointer = store._checkpointer
    record(profiles, store, 60)  # more commits than one checkpoint's worth
    deadline = time.monotonic() + 60
    while checkpointer.checkpoints == 0 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert checkpointer.checkpoints >= 1
    store.close()  # stops the thread first
    assert not checkpointer._thread.is_alive()
    again = Store.open(tmp_path, create=False)
    try:
        assert again.verify().ok
    finally:
        again.close()


def test_reading_the_head_file_creates_no_lock_file(profiles, tmp_path):
    """``audit verify`` reads the head file under the writers' lock only if it exists."""
    store = Store.open(tmp_path)
    record(profiles, store, 2)
    store.close()
    (tmp_path / "arbor.lock").unlink()
    before = sorted(os.listdir(tmp_path))
    reader = Store.open(tmp_path, create=False)
    try:
        assert reader.verify().ok
    finally:
        reader.close()
    assert sorted(os.listdir(tmp_path)) == before
