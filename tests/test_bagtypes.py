"""Tests for assistant.record.bagtypes: the message definitions, the builders, and bag round trips.

The round-trip tests write a real rosbag2 bag (MCAP and SQLite3 storage) with rosbags'
Writer and read it back in two ways. One is rosbags' AnyReader. For MCAP the other is the
independent ``mcap`` + ``mcap_ros2`` reader, which decodes only from the definitions
embedded in the file.
"""

from __future__ import annotations

import sqlite3
import uuid
from datetime import UTC, datetime, timedelta, timezone
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore
from rosmsg import plain

from assistant.record import bagtypes as bt

WHEN = datetime(2024, 5, 1, 12, 30, 15, 123456, tzinfo=UTC)
WHEN_NS = 1714566615_123456000

# A small decision tree: a selector whose first branch (a guard sequence) failed, so the
# second branch (fetch) is running.
ROOT = "00000000-0000-4000-8000-000000000001"
GUARD = "00000000-0000-4000-8000-000000000002"
NOT_ADULT = "00000000-0000-4000-8000-000000000003"
ADULT_HERE = "00000000-0000-4000-8000-000000000004"
IS_SHARP = "00000000-0000-4000-8000-000000000005"
REFUSE = "00000000-0000-4000-8000-000000000006"
FETCH = "00000000-0000-4000-8000-000000000007"


def _node(
    node_id: str,
    parent: str | None,
    name: str,
    node_type: str,
    status: str,
    children: list[str] | None = None,
    **extra: Any,
) -> dict[str, Any]:
    node = {
        "id": node_id,
        "parent": parent,
        "name": name,
        "class_name": f"arbor.tree.{name.replace(' ', '')}",
        "type": node_type,
        "status": status,
        "message": f"{name} is {status.lower()}",
        "children": children or [],
        "is_active": status != "INVALID",
    }
    node.update(extra)
    return node


def tree_nodes() -> list[dict[str, Any]]:
    """Return the nodes in py_trees_ros order (children before their parent, root last)."""
    return [
        _node(ADULT_HERE, NOT_ADULT, "Adult here", "behaviour", "FAILURE"),
        _node(NOT_ADULT, GUARD, "No adult", "decorator", "SUCCESS", [ADULT_HERE]),
        _node(IS_SHARP, GUARD, "Is sharp", "behaviour", "FAILURE"),
        _node(REFUSE, GUARD, "Refuse", "behaviour", "INVALID"),
        _node(GUARD, ROOT, "Guard", "sequence", "FAILURE", [NOT_ADULT, IS_SHARP, REFUSE]),
        _node(FETCH, ROOT, "Fetch", "behaviour", "RUNNING"),
        _node(
            ROOT,
            None,
            "Decide",
            "selector",
            "RUNNING",
            [GUARD, FETCH],
            additional_detail="WithMemory",
        ),
    ]


def uuid_bytes(msg: Any) -> bytes:
    """Return the 16 bytes of a UUID message, from rosbags (ndarray) or mcap_ros2 (bytes)."""
    return bytes(bytearray(msg.uuid))


def sample_messages() -> dict[str, Any]:
    """Return one message for each Arbor topic."""
    ts = bt.typestore()
    when = bt.stamp(WHEN)
    return {
        bt.TOPIC_UTTERANCE: ts.types[bt.UTTERANCE_TYPE](
            stamp=when,
            session="s-42",
            turn=3,
            speaker="mia",
            text="Can you get me the scissors? ✂",
            intent="fetch",
            template="[<lead>] <fetch_verb> [me|us|him|her|them] [<over>] {object} [<over>] [<tail>]",
            sentence="can you get me {object}",
            mentions=["scissors (exact 'scissors', 1.00)"],
            understanding_json='{"intent": "fetch", "mentions": [{"how": "exact", "object": "scissors"}]}',
        ),
        bt.TOPIC_SENSORS: ts.types[bt.SENSORS_TYPE](
            stamp=when,
            session="s-42",
            turn=3,
            speaker="mia",
            emotion_known=True,
            valence=-0.25,
            arousal=0.7071067811865476,
            zone="desk",
            room="study",
            adult_present="unknown",
        ),
        bt.TOPIC_DECISION: ts.types[bt.DECISION_TYPE](
            stamp=when,
            session="s-42",
            turn=3,
            verdict="refuse",
            object="scissors",
            group="sharp",
            zone="desk",
            policy="child-sharp-needs-adult",
            question="",
            allowed_groups=["toys", "books"],
            reply="I can't bring scissors without a grown-up around.",
            explanation="mia is 7; sharp objects need an adult present; adult presence unknown",
            chain_hash="9f2c" * 16,
            account=["Personal (privacy): would pass: the object is not designated personal"],
            account_json='[{"policy": "personal", "would": "would pass"}]',
            what_would_change="an adult present",
            changes_json='[{"kinds": ["adult_present"], "verdict": "grant"}]',
        ),
        bt.TOPIC_TREE: bt.behaviour_tree_msg(
            tree_nodes(), stamp=WHEN, changed=True, count=12, blackboard={"/object": "scissors"}
        ),
        bt.TOPIC_ALERT: ts.types[bt.ALERT_TYPE](
            stamp=when,
            session="s-42",
            turn=4,
            speaker="mia",
            reason="crisis",
            contacts=["alex", "jo"],
            contact_names=["Alex", "Jo"],
            words="I want to hurt myself",
            help_line="call or text 9-8-8",
        ),
    }


def write_bag(path: Path, storage: StoragePlugin, messages: dict[str, Any]) -> None:
    """Write one message per topic, with the definitions embedded from the typestore."""
    ts = bt.typestore()
    with Writer(path, version=8, storage_plugin=storage) as writer:
        for offset, (topic, msg) in enumerate(messages.items()):
            connection = writer.add_connection(topic, bt.TOPIC_TYPES[topic], typestore=ts)
            data = ts.serialize_cdr(msg, bt.TOPIC_TYPES[topic])
            writer.write(connection, WHEN_NS + offset, data)


# --------------------------------------------------------------------------------------------
# Definitions and typestore
# --------------------------------------------------------------------------------------------


def test_typestore_is_cached_and_has_every_type() -> None:
    ts = bt.typestore()
    assert bt.typestore() is ts
    for name in (*bt.MSG_DEFINITIONS, bt.TIME_TYPE, bt.UUID_TYPE, bt.DIAGNOSTIC_KEY_VALUE_TYPE):
        assert name in ts.types, name
    assert set(bt.TOPIC_TYPES) == {"/arbor/utterance", "/arbor/sensors", "/arbor/decision"} | {
        "/arbor/tree",
        "/arbor/alert",
    }
    assert set(bt.MSG_DEFINITIONS) == set(bt.PY_TREES_TYPES) | set(bt.ARBOR_TYPES)


def test_base_store_already_has_the_dependencies() -> None:
    """Time, UUID and diagnostic_msgs/KeyValue come from the store, not from this module."""
    base = get_typestore(bt.BASE_STORE)
    for name in (bt.TIME_TYPE, bt.UUID_TYPE, bt.DIAGNOSTIC_KEY_VALUE_TYPE):
        assert name in base.fielddefs
        assert name not in bt.MSG_DEFINITIONS
    assert Stores.ROS2_HUMBLE == bt.BASE_STORE


def _fields(name: str) -> list[tuple[str, str]]:
    """Return (field name, ROS type) pairs in order, for comparing against the .msg files."""
    ts = bt.typestore()
    out = []
    for field, desc in ts.fielddefs[name][1]:
        kind, arg = desc
        if kind == 1:  # base type
            out.append((field, arg[0]))
        elif kind == 2:  # nested message
            out.append((field, arg))
        elif kind == 3:  # fixed array
            (sub_kind, sub), size = arg
            out.append((field, f"{sub[0] if sub_kind == 1 else sub}[{size}]"))
        else:  # unbounded sequence
            (sub_kind, sub), _ = arg
            out.append((field, f"{sub[0] if sub_kind == 1 else sub}[]"))
    return out


def test_py_trees_definitions_match_upstream_field_for_field() -> None:
    uuid_t = bt.UUID_TYPE
    assert _fields(bt.BEHAVIOUR_TREE_TYPE) == [
        ("behaviours", f"{bt.BEHAVIOUR_TYPE}[]"),
        ("changed", "bool"),
        ("blackboard_on_visited_path", f"{bt.DIAGNOSTIC_KEY_VALUE_TYPE}[]"),
        ("blackboard_activity", f"{bt.ACTIVITY_ITEM_TYPE}[]"),
        ("statistics", bt.STATISTICS_TYPE),
    ]
    assert _fields(bt.BEHAVIOUR_TYPE) == [
        ("name", "string"),
        ("class_name", "string"),
        ("own_id", uuid_t),
        ("parent_id", uuid_t),
        ("tip_id", uuid_t),
        ("child_ids", f"{uuid_t}[]"),
        ("current_child_id", uuid_t),
        ("type", "uint8"),
        ("additional_detail", "string"),
        ("blackbox_level", "uint8"),
        ("status", "uint8"),
        ("message", "string"),
        ("is_active", "bool"),
        ("blackboard_access", f"{bt.KEY_VALUE_TYPE}[]"),
    ]
    assert _fields(bt.KEY_VALUE_TYPE) == [("key", "string"), ("value", "string")]
    assert _fields(bt.ACTIVITY_ITEM_TYPE) == [
        ("key", "string"),
        ("client_name", "string"),
        ("activity_type", "string"),
        ("previous_value", "string"),
        ("current_value", "string"),
    ]
    assert _fields(bt.STATISTICS_TYPE) == [
        ("count", "int64"),
        ("stamp", bt.TIME_TYPE),
        *[
            (f"tick_{kind}{suffix}", "float32")
            for kind in ("duration", "interval")
            for suffix in ("", "_average", "_variance")
        ],
    ]


def test_py_trees_constants() -> None:
    ts = bt.typestore()
    behaviour = ts.types[bt.BEHAVIOUR_TYPE]
    assert ts.fielddefs[bt.BEHAVIOUR_TYPE][0] == [
        ("INVALID", "uint8", 1),
        ("RUNNING", "uint8", 2),
        ("SUCCESS", "uint8", 3),
        ("FAILURE", "uint8", 4),
        ("UNKNOWN_TYPE", "uint8", 0),
        ("BEHAVIOUR", "uint8", 1),
        ("SEQUENCE", "uint8", 2),
        ("SELECTOR", "uint8", 3),
        ("PARALLEL", "uint8", 4),
        ("CHOOSER", "uint8", 5),
        ("DECORATOR", "uint8", 6),
        ("COMPOSITE", "uint8", 7),
        ("BLACKBOX_LEVEL_DETAIL", "uint8", 1),
        ("BLACKBOX_LEVEL_COMPONENT", "uint8", 2),
        ("BLACKBOX_LEVEL_BIG_PICTURE", "uint8", 3),
        ("BLACKBOX_LEVEL_NOT_A_BLACKBOX", "uint8", 4),
        ("BLACKBOARD_ACCESS_READ", "string", "r"),
        ("BLACKBOARD_ACCESS_WRITE", "string", "w"),
        ("BLACKBOARD_ACCESS_EXCLUSIVE_WRITE", "string", "x"),
    ]
    # The module's mapping tables must agree with the registered constants.
    for name, value in bt.BEHAVIOUR_TYPES.items():
        assert getattr(behaviour, name.upper()) == value
    for name, value in bt.BEHAVIOUR_STATUS.items():
        assert getattr(behaviour, name) == value
    activity = ts.types[bt.ACTIVITY_ITEM_TYPE]
    assert activity.ACCESS_DENIED == "ACCESS_DENIED"
    assert activity.NO_OVERWRITE == "NO_OVERWRITE"


def test_arbor_definitions() -> None:
    assert _fields(bt.UTTERANCE_TYPE) == [
        ("stamp", bt.TIME_TYPE),
        ("session", "string"),
        ("turn", "int32"),
        ("speaker", "string"),
        ("text", "string"),
        *[(name, "string") for name in ("intent", "template", "sentence")],
        ("mentions", "string[]"),
        ("understanding_json", "string"),
    ]
    assert _fields(bt.SENSORS_TYPE) == [
        ("stamp", bt.TIME_TYPE),
        ("session", "string"),
        ("turn", "int32"),
        ("speaker", "string"),
        ("emotion_known", "bool"),
        ("valence", "float64"),
        ("arousal", "float64"),
        ("zone", "string"),
        ("room", "string"),
        ("adult_present", "string"),
    ]
    assert _fields(bt.DECISION_TYPE) == [
        ("stamp", bt.TIME_TYPE),
        ("session", "string"),
        ("turn", "int32"),
        *[(name, "string") for name in ("verdict", "object", "group", "zone", "policy")],
        ("question", "string"),
        ("allowed_groups", "string[]"),
        *[(name, "string") for name in ("reply", "explanation", "chain_hash")],
        ("account", "string[]"),
        *[(name, "string") for name in ("account_json", "what_would_change", "changes_json")],
    ]
    assert _fields(bt.ALERT_TYPE) == [
        ("stamp", bt.TIME_TYPE),
        ("session", "string"),
        ("turn", "int32"),
        ("speaker", "string"),
        ("reason", "string"),
        ("contacts", "string[]"),
        ("contact_names", "string[]"),
        ("words", "string"),
        ("help_line", "string"),
    ]


# --------------------------------------------------------------------------------------------
# stamp / nanoseconds / uuid_msg
# --------------------------------------------------------------------------------------------


def test_stamp_is_exact() -> None:
    time = bt.stamp(WHEN)
    assert (time.sec, time.nanosec) == (1714566615, 123456000)
    assert time.__msgtype__ == bt.TIME_TYPE
    assert bt.nanoseconds(WHEN) == WHEN_NS


def test_stamp_other_timezones_and_naive_utc() -> None:
    plus_two = WHEN.astimezone(timezone(timedelta(hours=2)))
    assert bt.stamp(plus_two) == bt.stamp(WHEN)
    naive = WHEN.astimezone(UTC).replace(tzinfo=None)  # the simulated clock: naive means UTC
    assert bt.stamp(naive) == bt.stamp(WHEN)


def test_stamp_before_epoch_and_out_of_range() -> None:
    before = bt.stamp(datetime(1969, 12, 31, 23, 59, 59, 500000, tzinfo=UTC))
    assert (before.sec, before.nanosec) == (-1, 500_000_000)
    with pytest.raises(ValueError, match="int32"):
        bt.stamp(datetime(2038, 1, 19, 3, 14, 8, tzinfo=UTC))
    assert bt.stamp(datetime(2038, 1, 19, 3, 14, 7, tzinfo=UTC)).sec == 2**31 - 1


def test_uuid_msg() -> None:
    value = uuid.UUID(ROOT)
    assert uuid_bytes(bt.uuid_msg(ROOT)) == value.bytes
    assert uuid_bytes(bt.uuid_msg(value)) == value.bytes
    assert uuid_bytes(bt.uuid_msg(None)) == bytes(16)
    assert bt.uuid_msg(ROOT).uuid.dtype == np.uint8
    with pytest.raises(ValueError, match="not a valid UUID"):
        bt.uuid_msg("root")


# --------------------------------------------------------------------------------------------
# behaviour_tree_msg
# --------------------------------------------------------------------------------------------


def test_behaviour_tree_msg_maps_like_conversions() -> None:
    ts = bt.typestore()
    behaviour = ts.types[bt.BEHAVIOUR_TYPE]
    msg = bt.behaviour_tree_msg(
        tree_nodes(), stamp=WHEN, changed=True, count=12, blackboard={"/object": "scissors"}
    )
    assert msg.__msgtype__ == bt.BEHAVIOUR_TREE_TYPE
    assert msg.changed is True
    assert (msg.statistics.count, msg.statistics.stamp) == (12, bt.stamp(WHEN))
    assert [(kv.key, kv.value) for kv in msg.blackboard_on_visited_path] == [("/object", "scissors")]
    assert msg.blackboard_activity == []

    by_id = {str(uuid.UUID(bytes=uuid_bytes(b.own_id))): b for b in msg.behaviours}
    assert list(by_id) == [node["id"] for node in tree_nodes()]  # input order is kept
    zero = bytes(16)

    def ref(node_id: str | None) -> bytes:
        return zero if node_id is None else uuid.UUID(node_id).bytes

    root = by_id[ROOT]
    assert root.name == "Decide"
    assert root.class_name == "arbor.tree.Decide"
    assert root.type == behaviour.SELECTOR
    assert root.status == behaviour.RUNNING
    assert root.additional_detail == "WithMemory"
    assert root.blackbox_level == behaviour.BLACKBOX_LEVEL_NOT_A_BLACKBOX
    assert root.message == "Decide is running"
    assert root.is_active is True
    assert uuid_bytes(root.parent_id) == zero
    assert [uuid_bytes(c) for c in root.child_ids] == [ref(GUARD), ref(FETCH)]
    assert root.blackboard_access == []

    expected = {
        # id: (type, status, parent, current child, tip)
        ROOT: (behaviour.SELECTOR, behaviour.RUNNING, None, FETCH, FETCH),
        GUARD: (behaviour.SEQUENCE, behaviour.FAILURE, ROOT, IS_SHARP, IS_SHARP),
        NOT_ADULT: (behaviour.DECORATOR, behaviour.SUCCESS, GUARD, None, ADULT_HERE),
        ADULT_HERE: (behaviour.BEHAVIOUR, behaviour.FAILURE, NOT_ADULT, None, None),
        IS_SHARP: (behaviour.BEHAVIOUR, behaviour.FAILURE, GUARD, None, None),
        REFUSE: (behaviour.BEHAVIOUR, behaviour.INVALID, GUARD, None, None),
        FETCH: (behaviour.BEHAVIOUR, behaviour.RUNNING, ROOT, None, None),
    }
    for node_id, (node_type, status, parent, current, tip) in expected.items():
        got = by_id[node_id]
        assert (got.type, got.status) == (node_type, status), got.name
        assert uuid_bytes(got.parent_id) == ref(parent), got.name
        assert uuid_bytes(got.current_child_id) == ref(current), got.name
        assert uuid_bytes(got.tip_id) == ref(tip), got.name
    assert by_id[REFUSE].is_active is False

    # It serializes and round-trips through CDR.
    raw = ts.serialize_cdr(msg, bt.BEHAVIOUR_TREE_TYPE)
    assert plain(ts.deserialize_cdr(raw, bt.BEHAVIOUR_TREE_TYPE)) == plain(msg)


def test_behaviour_tree_msg_current_child_override_and_time_msg_stamp() -> None:
    nodes = tree_nodes()
    nodes[-1]["current_child"] = GUARD
    nodes[4]["current_child"] = None
    msg = bt.behaviour_tree_msg(nodes, stamp=bt.stamp(WHEN), changed=False)
    root, guard = msg.behaviours[-1], msg.behaviours[4]
    assert uuid_bytes(root.current_child_id) == uuid.UUID(GUARD).bytes
    # The guard has no current child, so it is its own tip, and the root's tip is the guard.
    assert uuid_bytes(guard.current_child_id) == bytes(16)
    assert uuid_bytes(guard.tip_id) == bytes(16)
    assert uuid_bytes(root.tip_id) == uuid.UUID(GUARD).bytes
    assert msg.changed is False
    assert msg.statistics.stamp == bt.stamp(WHEN)
    assert msg.statistics.count == 0


def test_behaviour_tree_msg_empty_tree() -> None:
    msg = bt.behaviour_tree_msg([], stamp=WHEN, changed=False)
    assert msg.behaviours == []
    bt.typestore().serialize_cdr(msg, bt.BEHAVIOUR_TREE_TYPE)


def _broken(change: str) -> list[dict[str, Any]]:
    nodes = tree_nodes()
    fetch, root = nodes[5], nodes[6]
    if change == "missing key":
        del fetch["is_active"]
    elif change == "unknown key":
        fetch["colour"] = "red"
    elif change == "unknown type":
        fetch["type"] = "Sequence"
    elif change == "unknown status":
        fetch["status"] = "success"
    elif change == "bad uuid":
        fetch["id"] = "fetch"
    elif change == "duplicate id":
        fetch["id"] = ROOT
    elif change == "unknown child":
        root["children"] = [*root["children"], str(uuid.uuid4())]
    elif change == "parent disagrees":
        fetch["parent"] = GUARD
    elif change == "two roots":
        root["children"] = [GUARD]
        fetch["parent"] = None
    elif change == "cycle":
        root["parent"] = FETCH
        fetch["children"] = [ROOT]
    elif change == "current child not a child":
        root["current_child"] = IS_SHARP
    return nodes


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ("missing key", "missing"),
        ("unknown key", "unknown keys"),
        ("unknown type", "unknown type"),
        ("unknown status", "unknown status"),
        ("bad uuid", "not a valid UUID"),
        ("duplicate id", "duplicate node id"),
        ("unknown child", "not in the tree"),
        ("parent disagrees", "does not list it as a child"),
        ("two roots", "exactly one root"),
        ("cycle", "exactly one root"),
        ("current child not a child", "not a child"),
    ],
)
def test_behaviour_tree_msg_rejects_bad_nodes(change: str, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        bt.behaviour_tree_msg(_broken(change), stamp=WHEN, changed=True)


# --------------------------------------------------------------------------------------------
# Bags
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("storage", [StoragePlugin.MCAP, StoragePlugin.SQLITE3], ids=str)
def test_bag_round_trip_with_anyreader(tmp_path: Path, storage: StoragePlugin) -> None:
    messages = sample_messages()
    path = tmp_path / "bag"
    write_bag(path, storage, messages)

    with AnyReader([path], default_typestore=bt.typestore()) as reader:
        assert {c.topic: c.msgtype for c in reader.connections} == dict(bt.TOPIC_TYPES)
        assert reader.message_count == len(messages)
        got = {}
        for connection, timestamp, rawdata in reader.messages():
            assert timestamp >= WHEN_NS
            got[connection.topic] = reader.deserialize(rawdata, connection.msgtype)
    assert list(got) == list(messages)
    for topic, msg in messages.items():
        assert plain(got[topic]) == plain(msg), topic
    tree = got[bt.TOPIC_TREE]
    assert uuid_bytes(tree.behaviours[-1].own_id) == uuid.UUID(ROOT).bytes
    assert got[bt.TOPIC_DECISION].allowed_groups == ["toys", "books"]


@pytest.mark.parametrize("storage", [StoragePlugin.MCAP, StoragePlugin.SQLITE3], ids=str)
def test_bag_embeds_message_definitions(tmp_path: Path, storage: StoragePlugin) -> None:
    """The bag is self-describing: it reads with no typestore and carries full definitions."""
    path = tmp_path / "bag"
    write_bag(path, storage, sample_messages())

    with AnyReader([path]) as reader:  # no default_typestore: must use embedded defs
        for connection in reader.connections:
            assert connection.msgdef.format.name == "MSG"
            assert connection.digest == bt.typestore().hash_rihs01(connection.msgtype)
        tree_conn = next(c for c in reader.connections if c.topic == bt.TOPIC_TREE)
        text = tree_conn.msgdef.data
        for dependency in ("Behaviour", "KeyValue", "ActivityItem", "Statistics"):
            assert f"MSG: py_trees_ros_interfaces/{dependency}\n" in text
        for dependency in ("unique_identifier_msgs/UUID", "builtin_interfaces/Time"):
            assert f"MSG: {dependency}\n" in text
        assert "uint8 COMPOSITE=7" in text
        assert sum(1 for _ in reader.messages()) == len(bt.TOPIC_TYPES)

    if storage == StoragePlugin.SQLITE3:
        (db,) = path.glob("*.db3")
        with sqlite3.connect(db) as conn:
            rows = conn.execute(
                "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions"
            ).fetchall()
        assert {row[0] for row in rows} == set(bt.TOPIC_TYPES.values())
        assert all(row[1] == "ros2msg" and row[2] for row in rows)


def test_mcap_decodes_independently(tmp_path: Path) -> None:
    messages = sample_messages()
    path = tmp_path / "bag"
    write_bag(path, StoragePlugin.MCAP, messages)
    (mcap_file,) = path.glob("*.mcap")

    got: dict[str, Any] = {}
    with mcap_file.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            assert schema is not None
            assert schema.encoding == "ros2msg"
            assert schema.name == bt.TOPIC_TYPES[channel.topic]
            assert channel.message_encoding == "cdr"
            assert message.log_time >= WHEN_NS
            got[channel.topic] = decoded
    assert set(got) == set(messages)

    # Same field values as what was written (UUID arrays come back as bytes, which
    # plain() normalises).
    for topic, msg in messages.items():
        assert plain(got[topic]) == plain(msg), topic

    # Spot-check the decoded objects directly, without plain(), too.
    utterance = got[bt.TOPIC_UTTERANCE]
    assert (utterance.stamp.sec, utterance.stamp.nanosec) == (1714566615, 123456000)
    assert utterance.text == "Can you get me the scissors? ✂"
    assert utterance.sentence == "can you get me {object}" and utterance.mentions == [
        "scissors (exact 'scissors', 1.00)"
    ]
    sensors = got[bt.TOPIC_SENSORS]
    assert sensors.emotion_known is True
    assert sensors.arousal == 0.7071067811865476
    assert sensors.adult_present == "unknown"
    decision = got[bt.TOPIC_DECISION]
    assert decision.allowed_groups == ["toys", "books"]
    assert decision.object == "scissors"
    assert decision.chain_hash == "9f2c" * 16
    tree = got[bt.TOPIC_TREE]
    assert tree.changed is True
    assert tree.statistics.count == 12
    root = tree.behaviours[-1]
    assert root.name == "Decide"
    assert root.type == 3  # SELECTOR
    assert root.status == 2  # RUNNING
    assert bytes(root.own_id.uuid) == uuid.UUID(ROOT).bytes
    assert [bytes(c.uuid) for c in root.child_ids] == [
        uuid.UUID(GUARD).bytes,
        uuid.UUID(FETCH).bytes,
    ]
    assert bytes(root.tip_id.uuid) == uuid.UUID(FETCH).bytes
    assert tree.blackboard_on_visited_path[0].value == "scissors"
