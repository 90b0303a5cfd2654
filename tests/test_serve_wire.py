"""rmw_zenoh's wire format as ``assistant.serve.wire`` writes it, against values rmw_zenoh itself
publishes (its design document and tests), without a network."""

from __future__ import annotations

import pytest

pytest.importorskip("zenoh")
from zenoh import ZBytes
from zenoh import ext as zext

from assistant.record import bagtypes as bt
from assistant.serve import wire


def test_type_hashes_are_the_ones_rmw_zenoh_publishes() -> None:
    """RIHS01 of std_msgs/msg/String and of the service example_interfaces/srv/AddTwoInts, as in
    rmw_zenoh's design document (``0/chatter/std_msgs::msg::dds_::String_/RIHS01_df66...`` and
    ``2/add_two_ints/example_interfaces::srv::dds_::AddTwoInts_/RIHS01_e118...``)."""
    assert wire.type_hash("std_msgs/msg/String") == (
        "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
    )
    store = wire.typestore()
    from rosbags.typesys import Stores, get_typestore

    other = get_typestore(Stores.ROS2_HUMBLE)
    types = wire.service_types("example_interfaces/srv/AddTwoInts", "int64 a\nint64 b\n", "int64 sum\n")
    from rosbags.typesys import get_types_from_msg

    types.update(
        get_types_from_msg(
            "uint8 event_type\nbuiltin_interfaces/Time stamp\nuint8[16] client_gid\nint64 sequence_number\n",
            "service_msgs/msg/ServiceEventInfo",
        )
    )
    other.register(types)
    assert other.hash_rihs01("example_interfaces/srv/AddTwoInts") == (
        "RIHS01_e118de6bf5eeb66a2491b5bda11202e7b68f198d6f67922cf30364858239c81a"
    )
    assert store.hash_rihs01(wire.DECIDE_TYPE).startswith("RIHS01_")


def test_keys_and_tokens_follow_the_design_document() -> None:
    """Data keys ``<domain>/<topic>/<type>/<hash>``; tokens
    ``@ros2_lv/<domain>/<zid>/<nid>/<eid>/<kind>/<enclave>/<ns>/<node>[/<topic>/<type>/<hash>/<qos>]``."""
    assert wire.topic_key(2, "/add_two_ints", "std_msgs/msg/String").startswith(
        "2/add_two_ints/std_msgs::msg::dds_::String_/RIHS01_df668c74"
    )
    assert wire.qualified("/", "/arbor/reply") == "/arbor/reply"
    assert wire.qualified("/r1", "/arbor/reply") == "/r1/arbor/reply"
    node = wire.liveliness_key(0, "abc", 0, "/", "arbor", wire.Entity("NN", 0))
    assert node == "@ros2_lv/0/abc/0/0/NN/%/%/arbor"
    pub = wire.liveliness_key(
        0, "abc", 0, "/r1", "arbor", wire.Entity("MP", 3, "/r1/arbor/reply", bt.UTTERANCE_TYPE)
    )
    parts = pub.split("/")
    assert parts[:9] == ["@ros2_lv", "0", "abc", "0", "3", "MP", "%", "%r1", "arbor"]
    assert parts[9:11] == ["%r1%arbor%reply", "arbor_msgs::msg::dds_::Utterance_"]
    assert parts[11] == wire.type_hash(bt.UTTERANCE_TYPE) and parts[12] == wire.QOS
    token = wire.parse_token(pub)
    assert token is not None and (token.namespace, token.node, token.topic) == (
        "/r1",
        "arbor",
        "/r1/arbor/reply",
    )
    assert wire.parse_token("@ros2_lv/x/abc") is None


def test_the_attachment_is_zenoh_ext_serialisation() -> None:
    """int64 sequence number, int64 source timestamp, the 16-byte GID as a sequence: what
    rmw_zenoh's ``AttachmentData::serialize_to_zbytes`` writes with zenoh-cpp's serializer."""
    a = wire.Attachment(42, 1_700_000_000_123_456_789, bytes(range(16)))
    raw = wire.encode_attachment(a)
    assert (
        raw == zext.z_serialize((zext.Int64(42), zext.Int64(a.source_timestamp), bytes(range(16)))).to_bytes()
    )
    assert zext.z_deserialize(tuple[zext.Int64, zext.Int64, bytes], ZBytes(raw)) == (
        42,
        a.source_timestamp,
        a.source_gid,
    )
    assert wire.decode_attachment(raw) == a
    assert wire.decode_attachment(raw[:-1]) is None and wire.decode_attachment(None) is None


def test_gid_is_the_xxh3_of_the_token() -> None:
    """16 bytes, the same for the same token, different for another."""
    one = wire.gid("@ros2_lv/0/abc/0/0/NN/%/%/arbor")
    assert len(one) == 16 and one == wire.gid("@ros2_lv/0/abc/0/0/NN/%/%/arbor")
    assert one != wire.gid("@ros2_lv/0/abc/0/0/NN/%/%r1/arbor")


def test_the_node_uses_the_bags_definitions() -> None:
    """One definition shared with the bags: the node's store holds the bag's .msg text."""
    store = wire.typestore()
    for name in bt.ARBOR_TYPES + bt.PY_TREES_TYPES:
        assert store.hash_rihs01(name) == bt.typestore().hash_rihs01(name)


def test_a_turn_never_uses_a_reading_older_than_a_lost_one(tmp_path) -> None:
    """Fail closed on sensors: after a reading about a speaker was dropped (a flood) or could
    not be used, their turns know nothing of their state until a newer reading comes; an
    older reading still in the queue does not count as the current one."""
    from datetime import datetime

    from assistant.record.store import Store
    from assistant.serve.node import Node, NodeConfig
    from policy.config import load_profiles

    profiles = load_profiles()
    node = Node(profiles, profiles.household("demo"), "demo", lambda: Store.open(tmp_path), NodeConfig())
    ts = wire.typestore()

    def reading(valence: float, room: str = "kitchen") -> object:
        return ts.types[bt.SENSORS_TYPE](
            stamp=bt.stamp(datetime(2026, 3, 1, 12)), session="", turn=0, speaker="alex", emotion_known=True,
            valence=valence, arousal=0.9, zone="", room=room, adult_present="true",
        )  # fmt: skip

    node._on_sensors(reading(-0.9), 0)
    assert node.sensors_of("alex").valence == -0.9
    node._generation["alex"] += 1  # what the subscriber does when it drops a reading about alex
    assert node.sensors_of("alex").valence is None, "the last reading is older than a lost one"
    node._on_sensors(reading(-0.5), 0)  # queued before the loss
    assert node.sensors_of("alex").valence is None
    node._on_sensors(reading(-0.2), 1)  # queued after it
    assert node.sensors_of("alex").valence == -0.2
    node._on_sensors(reading(-0.2, room="moon base"), 1)  # unusable: forgets the last one
    assert node.sensors_of("alex").valence is None and node.dropped["sensors"] == 1
