"""Issue 11, item 8: a bag is written whole or not at all.

A real subprocess writes bags of a real session back to back (MCAP and SQLite3 in turn) and is
killed with SIGKILL at several moments. Every bag folder it left is complete (rosbags reads
every message of it); what it was writing when killed is only a temporary folder, never a
half bag under the target's name; and the next start (the next bag written there, or the next
chat over that data dir) removes the temporary folder.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from datetime import datetime, timedelta
from pathlib import Path

import pytest
from rosbags.rosbag2 import Reader

from assistant.chat.app import open_checked_record
from assistant.record.bag import TEMP_SUFFIX, build_bag, clean_stale_temps
from assistant.record.store import Store
from dialogue.manager import DialogueManager, Sensors
from policy.config import load_profiles

REPO = Path(__file__).resolve().parents[1]
NOW = datetime(2026, 3, 1, 18, 0)
CALM = Sensors("alex", 0.47, -0.83, "kitchen", True, "calm")
WRITER = """
import sys
from pathlib import Path
from assistant.record.bag import build_bag
from assistant.record.store import Store
store = Store.open(sys.argv[1], create=False)
record = store.session("last")
store.close()
out = Path(sys.argv[2])
print("ready", flush=True)
for i in range(100000):
    build_bag(record, out / f"bag{i}", ("mcap", "sqlite3")[i % 2])
"""


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    profiles = load_profiles()
    household = profiles.household("demo")
    directory = tmp_path_factory.mktemp("data")
    store = Store.open(directory)
    manager = DialogueManager(profiles, household)
    sid = store.start_session(household, "demo", NOW, memory=manager.snapshot())
    for i, text in enumerate(
        ["Can I have the kitchen knife?", "To chop onions", "a beer please", "why?"] * 3
    ):
        clock = NOW + timedelta(minutes=i)
        store.record_turn(sid, clock, CALM, manager.handle(text, CALM, clock), household)
    store.end_session(sid)
    store.close()
    return directory


@pytest.fixture(scope="module")
def want(data, tmp_path_factory) -> int:
    """The messages of a whole bag of the session."""
    store = Store.open(data, create=False)
    try:
        summary = build_bag(store.session("last"), tmp_path_factory.mktemp("ref") / "reference")
    finally:
        store.close()
    return sum(summary.counts.values())


@pytest.mark.parametrize("delay", [0.0, 0.3, 0.9])
def test_a_killed_bag_writer_leaves_whole_bags_or_nothing(data, want, tmp_path, delay):
    """SIGKILL while bags are written: each bag there is complete; the temporary folder of the
    one being written is removed at the next start."""
    out = data / "bags" if delay == 0.9 else tmp_path / "out"
    out.mkdir(exist_ok=True)
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    proc = subprocess.Popen(
        [sys.executable, "-c", WRITER, str(data), str(out)],
        cwd=REPO,
        env=env,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert proc.stdout.readline().strip() == "ready"
        deadline = time.monotonic() + 60
        while not any(out.iterdir()) and time.monotonic() < deadline:  # writing has begun
            time.sleep(0.005)
        time.sleep(delay)
        proc.send_signal(signal.SIGKILL)
        assert proc.wait(timeout=30) == -signal.SIGKILL
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
    names = sorted(p.name for p in out.iterdir())
    temps = [n for n in names if n.endswith(TEMP_SUFFIX)]
    bags = [n for n in names if not n.startswith(".")]
    assert len(temps) <= 1 and len(temps) + len(bags) == len(names), names
    for name in bags:
        with Reader(out / name) as reader:
            assert reader.message_count == want, name
            assert sum(1 for _ in reader.messages()) == want, name
    if delay == 0.9:  # the data dir's own bag folder: the next chat start cleans it
        profiles = load_profiles()
        opened = open_checked_record(str(data), profiles.household("demo"), NOW)
        assert not isinstance(opened, int)
        opened[0].close()
    else:  # the next bag written next to it cleans it
        build_bag_next = out / "next"
        store = Store.open(data, create=False)
        try:
            build_bag(store.session("last"), build_bag_next)
        finally:
            store.close()
    assert not [p for p in out.iterdir() if p.name.startswith(".")]


def test_a_live_writers_temporary_folder_is_left_alone(tmp_path):
    """Only the folders of writers that are gone are removed (a running one renames its own)."""
    mine = tmp_path / f".bag.{os.getppid()}.abcd{TEMP_SUFFIX}"
    gone = tmp_path / f".bag.{2**22 + 12345}.abcd{TEMP_SUFFIX}"
    mine.mkdir()
    gone.mkdir()
    assert clean_stale_temps(tmp_path) == [gone]
    assert mine.exists() and not gone.exists()
