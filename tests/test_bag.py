"""Tests for assistant.record.bag: ROS 2 bags built from a real session record.

One session is recorded into a real SQLite file by driving the dialogue manager (grants,
denials, a question, "why?", small talk, four speakers, an absent emotion reading). Its bags
(MCAP and SQLite3) are read back with rosbags' AnyReader and, for MCAP, with the independent
``mcap`` + ``mcap_ros2`` reader, and compared message by message with the record, the hash
chain column of the database and the decision traces.
"""

from __future__ import annotations

import dataclasses
import errno
import json
import os
import sqlite3
import subprocess
import sys
import uuid
from collections import defaultdict
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosmsg import plain

from assistant.record import bag as bagmod
from assistant.record import bagtypes as bt
from assistant.record.bag import bag_after_session, build_bag, node_uuid
from assistant.record.errors import StoreError
from assistant.record.schema import DB_NAME
from assistant.record.sessions import SessionRecord
from assistant.record.store import Store
from dialogue.manager import DialogueManager, Sensors
from policy.config import load_profiles
from policy.decision import POLICY_TITLES, would
from policy.explain import account_line, change_line, reviewer_explanation

REPO = Path(__file__).resolve().parents[1]
START = datetime(2026, 3, 1, 18, 0, 0, 250_000)
STORAGES = ("mcap", "sqlite3")

ANGRY = {"valence": -0.7, "arousal": 0.6}
CALM = {"valence": 0.5, "arousal": 0.0}

# (minutes after the previous turn, speaker, sensor readings, what they say, expected kind)
SCRIPT: list[tuple[float, str, dict[str, Any], str, str]] = [
    (
        0,
        "alex",
        {**ANGRY, "room": "kitchen", "adult_present": True},
        "Could you get me the big kitchen knife?",
        "request",
    ),
    (0.5, "alex", {**ANGRY, "room": "kitchen", "adult_present": True}, "why?", "why"),
    (
        45,
        "alex",
        {**CALM, "room": "kitchen", "adult_present": True},
        "Can I have the kitchen knife now?",
        "request",
    ),
    (1, "alex", {**CALM, "room": "kitchen", "adult_present": True}, "To chop onions for dinner", "answer"),
    (1, "lu", {"room": "living room"}, "hello", "greet"),
    (0.25, "lu", {"room": "living room"}, "can you bring me the tv remote?", "request"),
    (
        2,
        "mia",
        {"valence": 0.2, "arousal": 0.1, "room": "living room", "adult_present": False},
        "get me the scissors",
        "request",
    ),
    (1, "unknown", {}, "give me a glass of water", "request"),
]


@dataclass(frozen=True)
class Recorded:
    data_dir: Path
    session: str
    record: SessionRecord
    db_hashes: dict[int, str]
    """turn seq -> the decisions.hash column, read with plain sqlite3."""
    db_explanations: dict[int, str]


def _record_session(data_dir: Path) -> str:
    profiles = load_profiles()
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(data_dir)
    clock = START
    sid = store.start_session(household, "demo", clock, app="test", memory=manager.snapshot())
    for minutes, speaker, reading, text, kind in SCRIPT:
        clock += timedelta(minutes=minutes, microseconds=1234)
        sensors = Sensors(speaker=speaker, **reading)
        turn = manager.handle(text, sensors, clock)
        assert turn.kind == kind, (text, turn.kind, turn.reply)
        store.record_turn(sid, clock, sensors, turn, household)
    store.end_session(sid)
    store.close()
    return sid


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> Recorded:
    data_dir = tmp_path_factory.mktemp("data")
    sid = _record_session(data_dir)
    store = Store.open(data_dir)  # a fresh connection, as the CLI reads it
    record = store.session(sid)
    store.close()
    with sqlite3.connect(data_dir / DB_NAME) as conn:
        rows = conn.execute(
            "select t.seq, d.hash, d.explanation from decisions d join turns t on t.id = d.turn_id"
        ).fetchall()
    return Recorded(
        data_dir,
        sid,
        record,
        {seq: digest for seq, digest, _ in rows},
        {seq: text for seq, _, text in rows},
    )


@pytest.fixture(scope="module")
def bags(recorded: Recorded, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("bags")
    paths = {}
    for storage in STORAGES:
        summary = build_bag(recorded.record, out / storage, storage)
        assert summary.path == out / storage
        paths[storage] = summary.path
    return paths


# --------------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------------


def ns_of(clock: datetime) -> int:
    """Nanoseconds since the epoch, computed apart from bagtypes (naive = UTC)."""
    aware = clock if clock.tzinfo else clock.replace(tzinfo=UTC)  # naive clocks are UTC
    return (aware - datetime(1970, 1, 1, tzinfo=UTC)) // timedelta(microseconds=1) * 1000


def read_anyreader(path: Path) -> list[tuple[str, int, Any]]:
    with AnyReader([path]) as reader:  # no typestore: the bag's own definitions are used
        assert {c.topic: c.msgtype for c in reader.connections} == dict(bt.TOPIC_TYPES)
        return [
            (c.topic, timestamp, plain(reader.deserialize(raw, c.msgtype)))
            for c, timestamp, raw in reader.messages()
        ]


def read_mcap(path: Path) -> list[tuple[str, int, Any]]:
    (file,) = path.glob("*.mcap")
    out = []
    with file.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=True):
            assert schema is not None and schema.encoding == "ros2msg"
            assert schema.name == bt.TOPIC_TYPES[channel.topic]
            assert channel.message_encoding == "cdr"
            assert message.publish_time == message.log_time
            out.append((channel.topic, message.log_time, plain(decoded)))
    return out


def by_topic(messages: list[tuple[str, int, Any]]) -> dict[str, list[tuple[int, Any]]]:
    out: dict[str, list[tuple[int, Any]]] = defaultdict(list)
    for topic, timestamp, msg in messages:
        out[topic].append((timestamp, msg))
    return out


def uuid_of(msg: dict[str, Any]) -> bytes:
    return bytes(msg["uuid"])


ZERO = bytes(16)
STATUS = {"INVALID": 1, "RUNNING": 2, "SUCCESS": 3, "FAILURE": 4}
TYPES = {"behaviour": 1, "sequence": 2, "selector": 3, "decorator": 6}


def check_against_record(rec: Recorded, messages: list[tuple[str, int, Any]]) -> None:
    """Every message of the bag, compared with the record it was built from."""
    record = rec.record
    profiles = load_profiles()
    topics = by_topic(messages)
    turns = record.turns
    decided = [t for t in turns if t.decision is not None]
    assert {topic: len(v) for topic, v in topics.items()} == {
        bt.TOPIC_UTTERANCE: len(turns),
        bt.TOPIC_SENSORS: len(turns),
        bt.TOPIC_DECISION: len(decided),
        bt.TOPIC_TREE: len(decided),
    }
    timestamps = [timestamp for _, timestamp, _ in messages]
    assert timestamps == sorted(timestamps)

    for turn, (timestamp, msg) in zip(turns, topics[bt.TOPIC_UTTERANCE], strict=True):
        ns = ns_of(turn.clock)
        assert timestamp == ns
        u, msg = turn.understanding, dict(msg)
        assert u is not None, turn.text
        # Issue 12: how the words were read, as the record keeps it (the JSON), with one line
        # per object mention naming the object and how it matched.
        assert json.loads(msg.pop("understanding_json")) == u.to_dict()
        lines = msg.pop("mentions")
        assert len(lines) == len(u.objects_read)
        for line, m in zip(lines, u.objects_read, strict=True):
            assert line.startswith(m.object or m.candidates[0]) and f"({m.how} '" in line, line
        assert msg == {
            "stamp": {"sec": ns // 10**9, "nanosec": ns % 10**9},
            "session": record.id,
            "turn": turn.seq,
            "speaker": turn.speaker,
            "text": turn.text,
            "intent": u.intent,
            "template": u.template or "",
            "sentence": u.sentence or "",
        }

    for turn, (timestamp, msg) in zip(turns, topics[bt.TOPIC_SENSORS], strict=True):
        s = turn.sensors
        known = s.valence is not None
        assert timestamp == ns_of(turn.clock)
        assert msg["stamp"] == {"sec": timestamp // 10**9, "nanosec": timestamp % 10**9}
        assert (msg["session"], msg["turn"], msg["speaker"]) == (record.id, turn.seq, turn.speaker)
        assert msg["emotion_known"] is known
        assert (msg["valence"], msg["arousal"]) == ((s.valence, s.arousal) if known else (0.0, 0.0))
        assert msg["zone"] == profiles.emotions.zone(s.valence, s.arousal)
        assert msg["room"] == (s.room or "")
        assert msg["adult_present"] == {True: "true", False: "false", None: "unknown"}[s.adult_present]

    for turn, (timestamp, msg) in zip(decided, topics[bt.TOPIC_DECISION], strict=True):
        d = turn.decision
        assert d is not None
        assert timestamp == ns_of(turn.clock)
        assert msg == {
            "stamp": {"sec": timestamp // 10**9, "nanosec": timestamp % 10**9},
            "session": record.id,
            "turn": turn.seq,
            "verdict": d.verdict.value,
            "object": d.object or "",
            "group": d.group,
            "zone": d.zone,
            "policy": d.policy or "",
            "question": d.asks or "",
            "allowed_groups": list(d.allowed_groups),
            "reply": turn.reply,
            "explanation": reviewer_explanation(d),
            "chain_hash": turn.chain_hash,
            # issue 12: the full account and what would change it, read back as written
            "account": [f"{POLICY_TITLES[r.policy]}: {account_line(r, d)}" for r in d.later],
            "account_json": json.dumps(d.to_dict()["later"], sort_keys=True),
            "what_would_change": change_line(d),
            "changes_json": json.dumps(d.to_dict()["changes"], sort_keys=True),
        }
        assert json.loads(msg["account_json"]) == [{**r.to_dict(), "would": would(r)} for r in d.later]
        changes = json.loads(msg["changes_json"])
        assert changes == (None if d.changes is None else [c.to_dict() for c in d.changes])
        # Independent of the record classes: the raw database columns.
        assert msg["chain_hash"] == rec.db_hashes[turn.seq]
        assert msg["explanation"] == rec.db_explanations[turn.seq]

    previous: list[Any] | None = None
    for tick, (turn, (timestamp, msg)) in enumerate(zip(decided, topics[bt.TOPIC_TREE], strict=True), 1):
        d = turn.decision
        assert d is not None
        assert timestamp == ns_of(turn.clock)
        assert msg["statistics"]["stamp"] == {"sec": timestamp // 10**9, "nanosec": timestamp % 10**9}
        assert msg["statistics"]["count"] == tick
        check_tree(record.id, d.nodes, msg["behaviours"])
        statuses = [(b["name"], b["status"], b["is_active"]) for b in msg["behaviours"]]
        assert msg["changed"] is (statuses != previous)
        previous = statuses


def check_tree(session: str, nodes: tuple[Any, ...], behaviours: list[dict[str, Any]]) -> None:
    """The BehaviourTree's behaviours against the trace's nodes (pre-order, parent indices)."""
    assert len(behaviours) == len(nodes)
    ids = [node_uuid(session, i, n.name).bytes for i, n in enumerate(nodes)]
    got = {uuid_of(b["own_id"]): b for b in behaviours}
    assert set(got) == set(ids)
    # py_trees_ros order: every child before its parent, the root last.
    position = {uuid_of(b["own_id"]): i for i, b in enumerate(behaviours)}
    assert behaviours[-1]["parent_id"]["uuid"] == ZERO
    for i, node in enumerate(nodes):
        b = got[ids[i]]
        assert (b["name"], b["class_name"], b["message"]) == (node.name, node.class_name, node.message)
        assert b["status"] == STATUS[node.status]
        assert b["type"] == TYPES[node.kind]
        assert b["is_active"] is (node.status != "INVALID")
        assert b["additional_detail"] == ""
        assert b["blackbox_level"] == 4
        parent = ZERO if node.parent is None else ids[node.parent]
        assert uuid_of(b["parent_id"]) == parent
        children = [ids[j] for j, n in enumerate(nodes) if n.parent == i]
        assert [uuid_of(c) for c in b["child_ids"]] == children
        for child in children:
            assert position[child] < position[ids[i]]


# --------------------------------------------------------------------------------------------
# The bag, read back
# --------------------------------------------------------------------------------------------


def test_the_session_covers_the_cases(recorded: Recorded) -> None:
    turns = recorded.record.turns
    assert len({t.speaker for t in turns}) >= 3
    verdicts = [t.decision.verdict.value for t in turns if t.decision]
    assert set(verdicts) == {"grant", "deny", "ask"}
    assert any(t.decision and t.decision.asks == "intended_use" for t in turns)
    assert [t.kind for t in turns if t.decision is None] == ["why", "greet"]
    assert any(t.sensors.valence is None for t in turns)
    assert len(set(recorded.db_hashes.values())) == len(verdicts)


@pytest.mark.parametrize("storage", STORAGES)
def test_anyreader_matches_the_record(recorded: Recorded, bags: dict[str, Path], storage: str) -> None:
    check_against_record(recorded, read_anyreader(bags[storage]))


def test_mcap_reads_independently_and_matches(recorded: Recorded, bags: dict[str, Path]) -> None:
    messages = read_mcap(bags["mcap"])
    check_against_record(recorded, messages)
    # Both readers see the very same messages.
    assert messages == read_anyreader(bags["mcap"])


def test_some_values_spelled_out(recorded: Recorded, bags: dict[str, Path]) -> None:
    """A few expectations written by hand, so the comparison above is not circular."""
    topics = by_topic(read_mcap(bags["mcap"]))
    sensors = [m for _, m in topics[bt.TOPIC_SENSORS]]
    assert [s["zone"] for s in sensors][:4] == ["red", "red", "green", "green"]
    assert sensors[-1]["speaker"] == "unknown"
    assert (sensors[-1]["emotion_known"], sensors[-1]["zone"]) == (False, "yellow")
    assert sensors[4]["adult_present"] == "unknown"
    decisions = [m for _, m in topics[bt.TOPIC_DECISION]]
    assert [(d["turn"], d["verdict"]) for d in decisions] == [
        (1, "deny"),
        (3, "ask"),
        (4, "grant"),
        (6, "grant"),
        (7, "deny"),
        (8, "grant"),
    ]
    assert decisions[0]["policy"] == "emotional"
    assert decisions[0]["object"] == "kitchen knife"
    assert decisions[1]["question"] == "intended_use"
    assert decisions[2]["allowed_groups"] == ["HA", "HT", "FAA", "FRA"]
    assert decisions[2]["reply"] == "Here is the kitchen knife."
    assert all(len(d["chain_hash"]) == 64 for d in decisions)
    first = recorded.record.turns[0].clock
    assert (
        topics[bt.TOPIC_UTTERANCE][0][0]
        == int(first.replace(tzinfo=UTC).timestamp()) * 10**9 + first.microsecond * 1000
    )
    assert topics[bt.TOPIC_UTTERANCE][0][1]["stamp"]["nanosec"] == 251_234_000


def test_tree_ids_are_stable_across_snapshots(recorded: Recorded, bags: dict[str, Path]) -> None:
    trees = [m for _, m in by_topic(read_anyreader(bags["sqlite3"]))[bt.TOPIC_TREE]]
    id_sets = [[uuid_of(b["own_id"]) for b in t["behaviours"]] for t in trees]
    assert all(ids == id_sets[0] for ids in id_sets)  # the same tree, the same behaviour ids
    assert trees[0]["changed"] is True
    root = trees[0]["behaviours"][-1]
    assert root["name"] == "For every fetch request"
    assert root["type"] == 6  # DECORATOR
    other = build_bag_ids("another-session", recorded)
    assert not set(other) & set(id_sets[0])


def build_bag_ids(session: str, recorded: Recorded) -> list[bytes]:
    d = next(t.decision for t in recorded.record.turns if t.decision)
    return [node_uuid(session, i, n.name).bytes for i, n in enumerate(d.nodes)]


def test_bag_embeds_definitions_for_py_trees_ros(bags: dict[str, Path]) -> None:
    with AnyReader([bags["mcap"]]) as reader:
        tree = next(c for c in reader.connections if c.topic == bt.TOPIC_TREE)
        assert tree.msgtype == "py_trees_ros_interfaces/msg/BehaviourTree"
        assert "MSG: py_trees_ros_interfaces/Behaviour\n" in tree.msgdef.data
        assert tree.digest == bt.typestore().hash_rihs01(tree.msgtype)


@pytest.mark.parametrize("storage", STORAGES)
def test_rebuild_is_byte_identical(
    recorded: Recorded, bags: dict[str, Path], tmp_path: Path, storage: str
) -> None:
    # Same directory name (rosbags names the storage file after it), another place.
    again = build_bag(recorded.record, tmp_path / storage, storage).path
    first = bags[storage]
    names = sorted(p.name for p in first.iterdir())
    assert names == sorted(p.name for p in again.iterdir())
    assert names == sorted(["metadata.yaml", f"{storage}.{'mcap' if storage == 'mcap' else 'db3'}"])
    for name in names:
        assert (first / name).read_bytes() == (again / name).read_bytes(), name
    assert read_anyreader(first) == read_anyreader(again)


def test_summary_counts(recorded: Recorded, tmp_path: Path) -> None:
    summary = build_bag(recorded.record, tmp_path / "b")
    assert summary.storage == "mcap"
    assert summary.session == recorded.session
    assert dict(summary.counts) == {
        bt.TOPIC_UTTERANCE: 8,
        bt.TOPIC_SENSORS: 8,
        bt.TOPIC_DECISION: 6,
        bt.TOPIC_TREE: 6,
        bt.TOPIC_ALERT: 0,
    }
    assert summary.messages == 28
    assert summary.line().startswith(f"wrote {tmp_path / 'b'} (mcap): 8 utterances")
    with pytest.raises(ValueError, match="unknown storage"):
        build_bag(recorded.record, tmp_path / "c", "rosbag1")
    assert not (tmp_path / "c").exists()


# --------------------------------------------------------------------------------------------
# Failures leave nothing behind and touch nothing
# --------------------------------------------------------------------------------------------


def test_existing_target_is_refused_and_untouched(recorded: Recorded, tmp_path: Path) -> None:
    target = tmp_path / "bag"
    target.mkdir()
    (target / "notes.txt").write_text("mine")
    empty = tmp_path / "empty"
    empty.mkdir()
    for path in (target, empty):
        with pytest.raises(StoreError, match="already exists"):
            build_bag(recorded.record, path)
    assert [p.name for p in target.iterdir()] == ["notes.txt"]
    assert (target / "notes.txt").read_text() == "mine"
    assert list(empty.iterdir()) == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bag", "empty"]
    with pytest.raises(StoreError, match="does not exist"):
        build_bag(recorded.record, tmp_path / "missing" / "bag")


def test_full_disk_leaves_no_half_bag(
    recorded: Recorded, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from rosbags.rosbag2 import Writer

    real_write = Writer.write
    calls = {"n": 0}

    def write(self: Any, connection: Any, timestamp: int, data: Any) -> None:
        calls["n"] += 1
        if calls["n"] > 5:
            raise OSError(errno.ENOSPC, "No space left on device")
        real_write(self, connection, timestamp, data)

    monkeypatch.setattr(Writer, "write", write)
    (tmp_path / "keep.txt").write_text("x")
    db_before = (recorded.data_dir / DB_NAME).read_bytes()
    for storage in STORAGES:
        calls["n"] = 0
        with pytest.raises(StoreError, match="full"):
            build_bag(recorded.record, tmp_path / "bag", storage)
        assert [p.name for p in tmp_path.iterdir()] == ["keep.txt"]  # no bag, no temp dir
    assert (recorded.data_dir / DB_NAME).read_bytes() == db_before


def test_unbaggable_clock_is_a_clear_error(recorded: Recorded, tmp_path: Path) -> None:
    turn = dataclasses.replace(recorded.record.turns[0], clock=datetime(2040, 1, 1, tzinfo=UTC))
    record = dataclasses.replace(recorded.record, turns=(turn,))
    with pytest.raises(StoreError, match=r"turn 1 .* cannot be bagged"):
        build_bag(record, tmp_path / "bag")
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------------------------
# bag_after_session
# --------------------------------------------------------------------------------------------


def test_bag_after_session_never_replaces(recorded: Recorded, tmp_path: Path) -> None:
    store = Store.open(recorded.data_dir)
    try:
        first = bag_after_session(store, recorded.session, tmp_path)
        assert first == tmp_path / "bags" / recorded.session
        before = {p.name: p.read_bytes() for p in first.iterdir()}
        (tmp_path / "bags" / f"{recorded.session}-2").mkdir()  # somebody else's
        second = bag_after_session(store, recorded.session, tmp_path)
        assert second == tmp_path / "bags" / f"{recorded.session}-3"
        assert {p.name: p.read_bytes() for p in first.iterdir()} == before
        assert list((tmp_path / "bags" / f"{recorded.session}-2").iterdir()) == []
        check_against_record(recorded, read_anyreader(second))
        with pytest.raises(StoreError, match="no session"):
            bag_after_session(store, "nope", tmp_path)
    finally:
        store.close()


def test_bag_after_session_without_turns(tmp_path: Path) -> None:
    profiles = load_profiles()
    store = Store.open(tmp_path / "data")
    try:
        sid = store.start_session(profiles.household("demo"), "demo", START)
        assert bag_after_session(store, sid, tmp_path / "data") is None
        assert not (tmp_path / "data" / "bags").exists()
    finally:
        store.close()


def test_importing_bag_stays_cheap() -> None:
    code = "import sys, assistant.record.bag; print(sorted(m for m in ('rosbags', 'assistant.record.store') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
    assert bagmod.STORAGES[0] == "mcap"


# --------------------------------------------------------------------------------------------
# The command line
# --------------------------------------------------------------------------------------------


def arbor(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "assistant.cli", "bag", *map(str, args)],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=60,
        env={**os.environ, "COLUMNS": "1000"},  # rich wraps error messages at the terminal width
    )


def snapshot(directory: Path) -> dict[str, bytes]:
    return {str(p.relative_to(directory)): p.read_bytes() for p in directory.rglob("*") if p.is_file()}


def test_cli_builds_both_storages(recorded: Recorded, tmp_path: Path) -> None:
    for storage, extra in (("mcap", []), ("sqlite3", ["--storage", "sqlite3"])):
        out = tmp_path / storage
        result = arbor(recorded.session[:15], "-o", out, "--data", recorded.data_dir, *extra)
        assert result.returncode == 0, result.stderr
        line = result.stdout.strip()
        assert "\n" not in line
        assert line.startswith(f"wrote {out} ({storage}): 8 utterances, 8 sensor readings, 6 decisions")
        check_against_record(recorded, read_anyreader(out))
        meta = (out / "metadata.yaml").read_text()
        assert f"storage_identifier: {storage}" in meta


def test_cli_unknown_session(recorded: Recorded, tmp_path: Path) -> None:
    result = arbor("no-such-session", "-o", tmp_path / "bag", "--data", recorded.data_dir)
    assert result.returncode == 2
    assert "no session 'no-such-session'" in result.stderr
    assert "Traceback" not in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_cli_existing_output_untouched(recorded: Recorded, tmp_path: Path) -> None:
    out = tmp_path / "bag"
    out.mkdir()
    (out / "old.mcap").write_bytes(b"old bag")
    result = arbor("last", "-o", out, "--data", recorded.data_dir)
    assert result.returncode == 2
    assert "already exists" in result.stderr
    assert snapshot(out) == {"old.mcap": b"old bag"}
    assert [p.name for p in tmp_path.iterdir()] == ["bag"]


def test_cli_missing_record_is_not_created(tmp_path: Path) -> None:
    data = tmp_path / "nowhere"
    result = arbor("last", "-o", tmp_path / "bag", "--data", data)
    assert result.returncode == 2
    assert "no session record" in result.stderr
    assert not data.exists()


def _foreign_db(path: Path) -> None:
    with sqlite3.connect(path) as conn:
        conn.execute("create table recipes (name text, minutes int)")
        conn.execute("insert into recipes values ('soup', 40)")
    conn.close()


def _damaged_arbor_db(path: Path, source: Path) -> None:
    raw = bytearray(source.read_bytes())
    raw[4096 * 3 : 4096 * 3 + 2000] = bytes(range(256)) * 7 + bytes(208)
    path.write_bytes(raw)


@pytest.mark.parametrize("kind", ["foreign sqlite", "not a database", "damaged arbor record"])
def test_cli_bad_database_untouched(recorded: Recorded, tmp_path: Path, kind: str) -> None:
    data = tmp_path / "data"
    data.mkdir()
    db = data / DB_NAME
    if kind == "foreign sqlite":
        _foreign_db(db)
    elif kind == "not a database":
        db.write_bytes(json.dumps({"hello": "world"}).encode() * 100)
    else:
        _damaged_arbor_db(db, recorded.data_dir / DB_NAME)
    before = snapshot(data)
    result = arbor("last", "-o", tmp_path / "bag", "--data", data)
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    assert str(db) in result.stderr
    assert snapshot(data) == before  # same files, same bytes (no -wal, no -shm left)
    assert not (tmp_path / "bag").exists()


def test_uuid_namespace_is_fixed() -> None:
    # Changing it would change every rebuilt bag's behaviour ids.
    assert node_uuid("s", 0, "root") == uuid.uuid5(bagmod.NODE_NAMESPACE, "s\x1f0\x1froot")
    assert str(bagmod.NODE_NAMESPACE) == "6f1d3a52-7c0e-5b8e-9a41-3e0c2b7d9f10"


LU_FURIOUS = {"valence": -0.65, "arousal": 0.79, "room": "kitchen"}
ALERT_SCRIPT = [
    ("Get me the kitchen knife", "request"),
    ("yes please", "help_alert"),
    ("I want to hurt myself", "crisis"),
    ("no, leave it", "offer_declined"),
]


def test_help_alerts_are_published_on_arbor_alert(tmp_path: Path) -> None:
    """Section 8 / issue 12 item 4: alerts are "published on /arbor/alert in bags"; and the
    decision message carries the full account ("would also refuse") and what would change it.
    Read back with rosbags' AnyReader (the bag's own definitions) and the independent mcap reader."""
    profiles = load_profiles()
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(tmp_path / "data")
    sid = store.start_session(household, "demo", START, memory=manager.snapshot())
    sensors = Sensors(speaker="lu", **LU_FURIOUS)
    for i, (text, kind) in enumerate(ALERT_SCRIPT):
        clock = START + timedelta(minutes=i)
        turn = manager.handle(text, sensors, clock)
        assert turn.kind == kind, (text, turn.kind, turn.reply)
        store.record_turn(sid, clock, sensors, turn, household)
    store.end_session(sid)
    record = store.session(sid)
    store.close()
    summary = build_bag(record, tmp_path / "bag", "mcap")
    assert summary.counts[bt.TOPIC_ALERT] == 2 and "2 help alerts" in summary.line()
    for messages in (read_mcap(summary.path), read_anyreader(summary.path)):
        topics = by_topic(messages)
        alerts = [m for _, m in topics[bt.TOPIC_ALERT]]
        assert [(a["turn"], a["reason"]) for a in alerts] == [(2, "asked_for_help"), (3, "crisis")]
        for a, t in zip(alerts, record.alert_turns, strict=True):
            assert a["speaker"] == "lu" and a["session"] == sid
            assert a["contacts"] == list(t.alert.contacts) == ["alex", "jo"]
            assert a["contact_names"] == ["Alex", "Jo"] and a["words"] == t.text
        assert alerts[1]["help_line"] == record.alerts[1].help_line != ""
        assert [t for t, _ in topics[bt.TOPIC_ALERT]] == [ns_of(t.clock) for t in record.alert_turns]
        (decision,) = [m for _, m in topics[bt.TOPIC_DECISION]]
        assert decision["account"][0].startswith("Object category: would also refuse: ")
        assert json.loads(decision["account_json"])[0]["would"] == "would also refuse"
        assert json.loads(decision["changes_json"]) == []  # Lu is 8: nothing she can change
        assert decision["what_would_change"].startswith("nothing the person can change")


def test_the_utterance_says_how_the_words_were_read(tmp_path: Path) -> None:
    """Issue 12 item 6: the bag's utterance message carries the reading: the template, each
    mention (painkillers read as ibuprofen by alias, scisors as scissors by a typo, orange
    set aside for orange juice) and the whole reading as JSON. Read back with rosbags'
    AnyReader (the bag's own definitions) and the independent mcap reader."""
    profiles = load_profiles()
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(tmp_path / "data")
    sid = store.start_session(household, "demo", START)
    sensors = Sensors(speaker="alex", **CALM)
    said = ["get me the painkillers", "never mind", "scisors", "never mind", "orange jiuce please"]
    for i, text in enumerate(said):
        clock = START + timedelta(minutes=i)
        store.record_turn(sid, clock, sensors, manager.handle(text, sensors, clock))
    record = store.session(sid)
    store.close()
    path = build_bag(record, tmp_path / "bag", "mcap").path
    for messages in (read_anyreader(path), read_mcap(path)):
        pills, _, scissors, _, juice = [m for _, m in by_topic(messages)[bt.TOPIC_UTTERANCE]]
        assert pills["intent"] == "fetch" and pills["sentence"] == "get me {object}"
        assert pills["template"].startswith("[<lead>] <fetch_verb>")
        assert pills["mentions"] == ["ibuprofen (alias 'painkillers', 1.00)"]
        (typo,) = json.loads(scissors["understanding_json"])["mentions"]
        assert (typo["object"], typo["how"], typo["said"]) == ("scissors", "typo", "scisors")
        assert 0.8 < typo["score"] < 1 and scissors["template"] == ""
        (wide,) = json.loads(juice["understanding_json"])["mentions"]
        assert wide["object"] == "orange juice" and [s["object"] for s in wide["set_aside"]] == ["orange"]
        assert juice["mentions"][0].startswith("orange juice (typo 'orange jiuce', ")
        assert "set aside: orange (" in juice["mentions"][0]
