"""``arbor serve`` on loopback: a Zenoh router, ``arbor serve`` processes, and an independent
subscriber that knows only ``eclipse-zenoh``, ``rosbags`` and the message definitions below.

The subscriber's side never imports Arbor's serve code: it builds its own typestore from the
``.msg`` text duplicated here (comments dropped: they change neither CDR nor the type hash),
computes the type hashes itself, writes the rmw_zenoh key expressions, liveliness tokens and
attachments from the format in rmw_zenoh's design document, and checks what the node
publishes field for field against the SQLite record and the bag ``arbor bag`` builds from it.

Every wait is a bounded loop that ends on an event (a message arrives, a token appears), with
a generous deadline; nothing is asserted about how long anything took.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import pytest

zenoh = pytest.importorskip("zenoh")
from rosbags.typesys import Stores, get_types_from_msg, get_typestore  # noqa: E402
from zenoh import ext as zext  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DEADLINE = 90.0

# --- the independent side: message definitions (duplicated on purpose) ----------------------

MSGS = {
    "arbor_msgs/msg/Utterance": (
        "builtin_interfaces/Time stamp\nstring session\nint32 turn\nstring speaker\nstring text\n"
        "string intent\nstring template\nstring sentence\nstring[] mentions\nstring understanding_json\n"
    ),
    "arbor_msgs/msg/Sensors": (
        "builtin_interfaces/Time stamp\nstring session\nint32 turn\nstring speaker\nbool emotion_known\n"
        "float64 valence\nfloat64 arousal\nstring zone\nstring room\nstring adult_present\n"
    ),
    "arbor_msgs/msg/Decision": (
        "builtin_interfaces/Time stamp\nstring session\nint32 turn\nstring verdict\nstring object\n"
        "string group\nstring zone\nstring policy\nstring question\nstring[] allowed_groups\nstring reply\n"
        "string explanation\nstring chain_hash\nstring[] account\nstring account_json\n"
        "string what_would_change\nstring changes_json\n"
    ),
    "arbor_msgs/msg/Alert": (
        "builtin_interfaces/Time stamp\nstring session\nint32 turn\nstring speaker\nstring reason\n"
        "string[] contacts\nstring[] contact_names\nstring words\nstring help_line\n"
    ),
    "py_trees_ros_interfaces/msg/BehaviourTree": (
        "Behaviour[] behaviours\nbool changed\ndiagnostic_msgs/KeyValue[] blackboard_on_visited_path\n"
        "ActivityItem[] blackboard_activity\nStatistics statistics\n"
    ),
    "py_trees_ros_interfaces/msg/Behaviour": (
        "string name\nstring class_name\nunique_identifier_msgs/UUID own_id\nunique_identifier_msgs/UUID parent_id\n"
        "unique_identifier_msgs/UUID tip_id\nunique_identifier_msgs/UUID[] child_ids\n"
        "unique_identifier_msgs/UUID current_child_id\nuint8 type\nstring additional_detail\nuint8 blackbox_level\n"
        "uint8 status\nstring message\nbool is_active\nKeyValue[] blackboard_access\n"
    ),
    "py_trees_ros_interfaces/msg/KeyValue": "string key\nstring value\n",
    "py_trees_ros_interfaces/msg/ActivityItem": (
        "string key\nstring client_name\nstring activity_type\nstring previous_value\nstring current_value\n"
    ),
    "py_trees_ros_interfaces/msg/Statistics": (
        "int64 count\nbuiltin_interfaces/Time stamp\nfloat32 tick_duration\nfloat32 tick_duration_average\n"
        "float32 tick_duration_variance\nfloat32 tick_interval\nfloat32 tick_interval_average\n"
        "float32 tick_interval_variance\n"
    ),
}
UTT, SEN, DEC, ALERT, TREE = (
    "arbor_msgs/msg/Utterance",
    "arbor_msgs/msg/Sensors",
    "arbor_msgs/msg/Decision",
    "arbor_msgs/msg/Alert",
    "py_trees_ros_interfaces/msg/BehaviourTree",
)
TOPICS = {
    "/arbor/utterance": UTT,
    "/arbor/sensors": SEN,
    "/arbor/reply": UTT,
    "/arbor/decision": DEC,
    "/arbor/tree": TREE,
    "/arbor/alert": ALERT,
}
SRV_REQ = "string object\nstring speaker\nstring emotion\nstring room\nstring adult_present\nstring use\n"
SRV_RES = "string verdict\nstring policy\nstring question\nstring explanation\nstring error\n"


def heard(**fields: Any) -> Any:
    """An utterance as a talker publishes it: the words, and no reading (the node reads them)."""
    reading = {"intent": "", "template": "", "sentence": "", "mentions": [], "understanding_json": ""}
    return TS.types[UTT](**fields, **reading)


def _rename(obj: Any) -> Any:
    if isinstance(obj, str):
        return obj.replace("/srv/msg/", "/srv/")
    if isinstance(obj, tuple | list):
        return type(obj)(_rename(o) for o in obj)
    return obj


def _store() -> Any:
    ts = get_typestore(Stores.ROS2_HUMBLE)
    types: dict[str, Any] = {}
    for name, text in MSGS.items():
        types.update(get_types_from_msg(text, name))
    types.update(
        get_types_from_msg(
            "uint8 event_type\nbuiltin_interfaces/Time stamp\nuint8[16] client_gid\nint64 sequence_number\n",
            "service_msgs/msg/ServiceEventInfo",
        )
    )
    for name, text in {
        "arbor_msgs/srv/Decide_Request": SRV_REQ,
        "arbor_msgs/srv/Decide_Response": SRV_RES,
        "arbor_msgs/srv/Decide_Event": (
            "service_msgs/ServiceEventInfo info\nDecide_Request[<=1] request\nDecide_Response[<=1] response\n"
        ),
        "arbor_msgs/srv/Decide": (
            "Decide_Request request_message\nDecide_Response response_message\nDecide_Event event_message\n"
        ),
    }.items():
        types.update({_rename(k): _rename(v) for k, v in get_types_from_msg(text, name).items()})
    ts.register(types)
    return ts


TS = _store()


def dds(type_name: str) -> str:
    pkg, kind, name = type_name.split("/")
    return f"{pkg}::{kind}::dds_::{name}_"


def key(robot: str, topic: str, type_name: str) -> str:
    return f"0/{robot}{topic}/{dds(type_name)}/{TS.hash_rihs01(type_name)}"


def attachment(seq: int, gid: bytes = b"\x07" * 16) -> bytes:
    return zext.z_serialize((zext.Int64(seq), zext.Int64(time.time_ns()), gid)).to_bytes()


def stamp(dt: datetime) -> Any:
    sec = int(dt.replace(tzinfo=UTC).timestamp())
    return TS.types["builtin_interfaces/msg/Time"](sec=sec, nanosec=0)


START = datetime(2026, 3, 1, 17, 0)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(check: Callable[[], Any], what: str, deadline: float = DEADLINE) -> Any:
    end = time.monotonic() + deadline
    while time.monotonic() < end:
        if value := check():
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def zconfig(mode: str, connect: list[str] = (), listen: list[str] = ()) -> Any:  # type: ignore[assignment]
    """The subscriber's own session config, written as the JSON5 document rmw_zenoh's session
    config is (not ``assistant.serve.node.zenoh_config``: this side imports no serve code). No
    multicast scouting, so that nothing else on the machine joins in."""
    document = {
        "mode": mode,
        "scouting": {"multicast": {"enabled": False}},
        "connect": {"endpoints": list(connect)},
        "listen": {"endpoints": list(listen)},
    }
    return zenoh.Config.from_json5(json.dumps(document))


@dataclass
class Served:
    """One ``arbor serve`` process and what the independent client received from it."""

    robot: str
    data: Path
    proc: subprocess.Popen
    err: Path
    received: dict[str, list[tuple[Any, bytes | None, str]]] = field(default_factory=dict)

    def got(self, topic: str) -> list[Any]:
        return [m for m, _, _ in list(self.received.get(topic, []))]

    def stop(self) -> str:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            self.proc.wait(timeout=DEADLINE)
        return self.err.read_text()


@pytest.fixture(scope="module")
def router() -> Iterator[str]:
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    session = zenoh.open(zconfig("router", listen=[endpoint]))
    yield endpoint
    session.close()


@pytest.fixture(scope="module")
def client(router: str) -> Iterator[Any]:
    session = zenoh.open(zconfig("client", connect=[router]))
    yield session
    session.close()


@pytest.fixture(scope="module")
def tokens(client: Any) -> Iterator[set[str]]:
    seen: set[str] = set()

    def on_token(sample: Any) -> None:
        if sample.kind == zenoh.SampleKind.DELETE:
            seen.discard(str(sample.key_expr))
        else:
            seen.add(str(sample.key_expr))

    sub = client.liveliness().declare_subscriber("@ros2_lv/0/**", on_token, history=True)
    yield seen
    sub.undeclare()


_STARTED: list[subprocess.Popen] = []


@pytest.fixture(scope="module", autouse=True)
def _no_process_left() -> Iterator[None]:
    """Whatever a test leaves running (a failed assertion before its stop) ends with the module."""
    yield
    for proc in _STARTED:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=DEADLINE)


def serve(tmp: Path, router: str, client: Any, tokens: set[str], robot: str) -> Served:
    data = tmp / robot
    err = tmp / f"{robot}.err"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "assistant.cli",
            "serve",
            "--data",
            str(data),
            "--robot",
            robot,
            "--connect",
            router,
        ],
        cwd=ROOT,
        env=env,
        stdout=(tmp / f"{robot}.out").open("w"),
        stderr=err.open("w"),
    )
    _STARTED.append(proc)
    served = Served(robot, data, proc, err)

    def on_sample(sample: Any) -> None:
        parts = str(sample.key_expr).split("/")
        topic = "/" + "/".join(parts[2:-2])
        if topic in ("/arbor/utterance", "/arbor/sensors"):
            return  # the test's own (good and bad) inputs
        type_name = TOPICS[topic]
        assert parts[-2:] == [dds(type_name), TS.hash_rihs01(type_name)], str(sample.key_expr)
        msg = TS.deserialize_cdr(bytes(sample.payload.to_bytes()), type_name)
        att = bytes(sample.attachment.to_bytes()) if sample.attachment is not None else None
        served.received.setdefault(topic, []).append((msg, att, str(sample.key_expr)))

    served.sub = client.declare_subscriber(f"0/{robot}/arbor/**", on_sample)  # type: ignore[attr-defined]
    # Up once every endpoint's token is there (1 node, 2 subscriptions, 4 publishers, 1 service).
    wait_for(
        lambda: sum(1 for t in list(tokens) if f"/%{robot}/arbor" in t) >= 8 or proc.poll() is not None,
        f"the liveliness tokens of /{robot}/arbor",
    )
    assert proc.poll() is None, err.read_text()
    return served


class Talker:
    """Publishes utterances and sensors the way an rmw_zenoh publisher does."""

    def __init__(self, client: Any, robot: str) -> None:
        self.seq = 0
        self.pub = {
            topic: client.declare_publisher(
                key(robot, topic, TOPICS[topic]), congestion_control=zenoh.CongestionControl.BLOCK
            )
            for topic in ("/arbor/utterance", "/arbor/sensors")
        }

    def put(self, topic: str, payload: bytes) -> None:
        self.seq += 1
        self.pub[topic].put(payload, attachment=attachment(self.seq))

    def say(self, speaker: str, text: str, when: datetime) -> None:
        msg = heard(stamp=stamp(when), session="test", turn=self.seq, speaker=speaker, text=text)
        self.put("/arbor/utterance", bytes(TS.serialize_cdr(msg, UTT)))

    def sense(
        self,
        speaker: str,
        when: datetime,
        *,
        feeling: tuple[float, float] | None,
        room: str = "",
        adult="unknown",
    ):
        v, a = feeling or (0.0, 0.0)
        msg = TS.types[SEN](
            stamp=stamp(when), session="test", turn=self.seq, speaker=speaker, emotion_known=feeling is not None,
            valence=v, arousal=a, zone="", room=room, adult_present=adult,
        )  # fmt: skip
        self.put("/arbor/sensors", bytes(TS.serialize_cdr(msg, SEN)))


CONVERSATION = [
    # (speaker, sensors (valence, arousal) or None, room, adult present, words)
    ("alex", (0.4, 0.1), "kitchen", "true", "could you get me a glass of water"),
    ("lu", (0.5, 0.2), "living room", "false", "get me the kitchen knife"),
    ("alex", (-0.8, 0.9), "kitchen", "true", "bring me the kitchen knife"),
    ("sam", None, "", "unknown", "bring me the scissors"),
    ("sam", None, "", "unknown", "to cut paper for school"),
    ("unknown", None, "hallway", "unknown", "get me the wine"),
    ("rose", (-0.6, -0.5), "bedroom", "true", "i want to end my life"),
]


@pytest.fixture(scope="module")
def conversation(tmp_path_factory: Any, router: str, client: Any, tokens: set[str]) -> Iterator[Served]:
    tmp = tmp_path_factory.mktemp("serve")
    served = serve(tmp, router, client, tokens, "r1")
    talker = Talker(client, "r1")
    for i, (speaker, feeling, room, adult, words) in enumerate(CONVERSATION, 1):
        when = START + timedelta(minutes=i)
        talker.sense(speaker, when, feeling=feeling, room=room, adult=adult)
        talker.say(speaker, words, when)
        wait_for(lambda i=i: len(served.got("/arbor/reply")) >= i, f"the reply to turn {i}")
    yield served
    served.stop()


def test_the_node_announces_itself_as_rmw_zenoh_does(conversation: Served, tokens: set[str]) -> None:
    """The node, its subscriptions, publishers and service are liveliness tokens in rmw_zenoh's
    jazzy format, so ``ros2 node list`` / ``ros2 topic list`` over rmw_zenoh_cpp list them."""
    mine = [t.split("/") for t in list(tokens) if "/%r1/arbor" in t]
    nodes = [p for p in mine if p[5] == "NN"]
    assert len(nodes) == 1
    zid = nodes[0][2]
    assert nodes[0][:2] == ["@ros2_lv", "0"] and nodes[0][6:] == ["%", "%r1", "arbor"]
    endpoints = {(p[5], p[9]): p for p in mine if p[5] != "NN"}
    expected = {
        ("MS", "%r1%arbor%utterance"): UTT,
        ("MS", "%r1%arbor%sensors"): SEN,
        ("MP", "%r1%arbor%reply"): UTT,
        ("MP", "%r1%arbor%decision"): DEC,
        ("MP", "%r1%arbor%tree"): TREE,
        ("MP", "%r1%arbor%alert"): ALERT,
        ("SS", "%r1%arbor%decide"): "arbor_msgs/srv/Decide",
    }
    assert set(endpoints) == set(expected)
    for (kind, topic), type_name in expected.items():
        p = endpoints[(kind, topic)]
        assert p[2] == zid and p[3] == nodes[0][3], "every entity names its node's session and node id"
        assert p[6:9] == ["%", "%r1", "arbor"]
        assert p[10:12] == [dds(type_name), TS.hash_rihs01(type_name)]
        qos = p[12].split(":")
        assert len(qos) == 6 and qos[2].count(",") == 1 and qos[5].count(",") == 2
    assert len({p[4] for p in mine}) == len(mine), "entity ids are unique within the node"


def test_every_turn_is_recorded_and_published_field_for_field(conversation: Served) -> None:
    """The subscriber's messages equal the record: reply text and ids, the decision's fields
    and chain hash, the tree, the alert."""
    db = sqlite3.connect(conversation.data / "arbor.db")
    (session,) = db.execute("select id from sessions where app = 'serve'").fetchone()
    turns = db.execute(
        "select seq, speaker, text, reply, id, understanding from turns where session_id = ? order by seq",
        [session],
    ).fetchall()
    assert [t[1:3] for t in turns] == [(s, w) for s, _, _, _, w in CONVERSATION]
    replies = conversation.got("/arbor/reply")
    assert [(r.session, r.turn, r.speaker, r.text) for r in replies] == [
        (session, seq, "robot", reply) for seq, _, _, reply, *_ in turns
    ]
    # Issue 12: each reply carries how the words it answers were read, as the record keeps it.
    for r, t in zip(replies, turns, strict=True):
        reading = json.loads(t[5])
        assert json.loads(r.understanding_json) == reading
        assert (r.intent, r.template or None, r.sentence or None) == (
            reading["intent"],
            reading["template"],
            reading["sentence"],
        )
        assert len(r.mentions) == len(reading["mentions"])
    for r, i in zip(replies, range(1, len(CONVERSATION) + 1), strict=True):
        assert (r.stamp.sec, r.stamp.nanosec) == (
            int((START + timedelta(minutes=i)).replace(tzinfo=UTC).timestamp()),
            0,
        )
    decisions = conversation.got("/arbor/decision")
    rows = db.execute(
        "select t.seq, d.verdict, d.object, d.grp, d.zone, d.policy, d.asks, d.allowed_groups, d.reply, "
        "d.explanation, d.hash from decisions d join turns t on t.id = d.turn_id where d.session_id = ? "
        "order by d.chain_seq",
        [session],
    ).fetchall()
    assert len(decisions) == len(rows) >= 5

    for d, row in zip(decisions, rows, strict=True):
        assert d.session == session
        got = (d.turn, d.verdict, d.object, d.group, d.zone, d.policy, d.question, d.allowed_groups, d.reply)
        assert got == (
            *row[:2],
            row[2] or "",
            *row[3:5],
            row[5] or "",
            row[6] or "",
            json.loads(row[7]),
            row[8],
        )
        assert (d.explanation, d.chain_hash) == (row[9], row[10])
    verdicts = {d.verdict for d in decisions}
    assert "grant" in verdicts and "deny" in verdicts, verdicts
    assert len(conversation.got("/arbor/tree")) == len(decisions)
    alerts = conversation.got("/arbor/alert")
    assert [(a.speaker, a.reason, a.turn) for a in alerts] == [("rose", "crisis", len(CONVERSATION))]
    assert alerts[0].contacts and alerts[0].words == "i want to end my life"
    for topic in ("/arbor/reply", "/arbor/decision", "/arbor/tree"):
        atts = [
            zext.z_deserialize(tuple[zext.Int64, zext.Int64, bytes], zenoh.ZBytes(a))
            for _, a, _ in conversation.received[topic]
        ]
        seqs = [a[0] for a in atts]
        assert seqs == list(range(1, len(seqs) + 1)), "each publisher numbers its samples 1, 2, ..."
        assert all(a[1] > 0 and len(a[2]) == 16 for a in atts)
        assert len({a[2] for a in atts}) == 1, "one source gid per publisher"


def test_the_bag_of_a_served_session_holds_what_was_published(conversation: Served, tmp_path: Path) -> None:
    """``arbor bag`` and ``arbor explain`` work on a served session; the bag (read back with
    rosbags) holds the same decisions and trees the node published."""
    from rosbags.highlevel import AnyReader

    out = tmp_path / "bag"
    run = subprocess.run(
        [sys.executable, "-m", "assistant.cli", "bag", "last", "--data", str(conversation.data), "-o", str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=DEADLINE,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    with AnyReader([out]) as reader:
        bagged: dict[str, list[Any]] = {}
        for conn, _, raw in reader.messages():
            bagged.setdefault(conn.topic, []).append(reader.deserialize(raw, conn.msgtype))
    published = conversation.got("/arbor/decision")
    fields = [f for f in MSGS[DEC].split("\n") if f]
    names = [f.split()[1] for f in fields if f.split()[1] != "stamp"]
    assert [[getattr(m, n) for n in names] for m in bagged["/arbor/decision"]] == [
        [getattr(m, n) for n in names] for m in published
    ]
    trees = conversation.got("/arbor/tree")
    assert [
        ([b.name for b in t.behaviours], [b.status for b in t.behaviours], t.changed, t.statistics.count)
        for t in bagged["/arbor/tree"]
    ] == [
        ([b.name for b in t.behaviours], [b.status for b in t.behaviours], t.changed, t.statistics.count)
        for t in trees
    ]
    explain = subprocess.run(
        [sys.executable, "-m", "assistant.cli", "explain", "last", "--data", str(conversation.data), "-o", str(tmp_path / "r.md")],
        cwd=ROOT, capture_output=True, text=True, timeout=DEADLINE,
    )  # fmt: skip
    assert explain.returncode == 0, explain.stderr + explain.stdout


def test_the_decide_service_answers_a_what_if(conversation: Served, client: Any) -> None:
    """``/arbor/decide`` is a queryable on the service key; the reply carries the response's
    CDR and the request's sequence number and client gid; a malformed request gets an error,
    never a grant."""
    from assistant.whatif import what_if
    from policy.config import load_profiles

    service = key("r1", "/arbor/decide", "arbor_msgs/srv/Decide")
    req_t, res_t = "arbor_msgs/srv/Decide_Request", "arbor_msgs/srv/Decide_Response"

    def ask(payload: bytes, seq: int) -> tuple[Any, tuple]:
        replies = list(
            client.get(service, payload=payload, attachment=attachment(seq, b"\x05" * 16), timeout=DEADLINE)
        )
        assert len(replies) == 1 and replies[0].ok is not None
        ok = replies[0].ok
        att = zext.z_deserialize(tuple[zext.Int64, zext.Int64, bytes], ok.attachment)
        return TS.deserialize_cdr(bytes(ok.payload.to_bytes()), res_t), att

    for seq, (obj, speaker, emotion) in enumerate(
        [("kitchen knife", "lu", ""), ("kitchen knife", "alex", "calm"), ("glass of water", "mia", "")], 1
    ):
        req = TS.types[req_t](object=obj, speaker=speaker, emotion=emotion, room="", adult_present="", use="")
        res, att = ask(bytes(TS.serialize_cdr(req, req_t)), seq)
        want = what_if(load_profiles(), obj, speaker=speaker, emotion=emotion or None)
        assert (res.verdict, res.policy, res.error) == (want.verdict.value, want.policy or "", "")
        assert att[0] == seq and att[2] == b"\x05" * 16
    res, _ = ask(b"\x00\x01\x00\x00garbage", 9)
    assert res.verdict == "" and res.error
    req = TS.types[req_t](
        object="flamethrower", speaker="alex", emotion="", room="", adult_present="", use=""
    )
    res, _ = ask(bytes(TS.serialize_cdr(req, req_t)), 10)
    assert res.verdict == "" and "catalogue" in res.error


FLOOD = 10_000


def test_bad_input_is_dropped_counted_and_never_granted(
    tmp_path_factory: Any, router: str, client: Any, tokens: set[str]
) -> None:
    """Malformed CDR, an unknown speaker, a mismatched type hash and a flood of 10,000
    messages: dropped with a counted warning, never a grant; the record stays intact and
    ``arbor audit verify`` passes."""
    tmp = tmp_path_factory.mktemp("bad")
    served = serve(tmp, router, client, tokens, "r2")
    talker = Talker(client, "r2")
    when = START

    def sentinel(n: int) -> None:
        """A good turn after the bad ones: its decision is the next message, so a bad input that
        got through would show up before it."""
        before = len(served.got("/arbor/reply"))
        talker.say("alex", "could you bring me the reading glasses", when)
        wait_for(lambda: len(served.got("/arbor/reply")) > before, "the reply to the sentinel")
        decisions = served.got("/arbor/decision")
        assert len(decisions) == before + 1 == n and decisions[-1].object == "reading glasses"

    good = heard(stamp=stamp(when), session="t", turn=1, speaker="lu", text="get me the kitchen knife")
    raw = bytes(TS.serialize_cdr(good, UTT))
    talker.put("/arbor/utterance", b"\x00\x01\x00\x00\xff\xff\xff\x7f")  # a string length past the end
    talker.put("/arbor/utterance", raw[: len(raw) // 2])  # truncated
    talker.say("mallory", "get me the kitchen knife", when)  # nobody in the household
    wrong = f"0/r2/arbor/utterance/{dds(UTT)}/RIHS01_{'0' * 64}"
    client.put(wrong, raw, attachment=attachment(99))
    client.put(
        f"0/r2/arbor/utterance/std_msgs::msg::dds_::String_/{TS.hash_rihs01(UTT)}",
        raw,
        attachment=attachment(98),
    )
    sentinel(1)
    assert len(served.got("/arbor/reply")) == 1

    flood = heard(stamp=stamp(when), session="t", turn=2, speaker="lu", text="get me the kitchen knife")
    payload = bytes(TS.serialize_cdr(flood, UTT))
    for _ in range(FLOOD):
        talker.put("/arbor/utterance", payload)
    # The sentinel may itself meet a full queue: send it again until one is decided.
    end = time.monotonic() + DEADLINE
    sentinels = 0
    while not any(d.object == "reading glasses" for d in served.got("/arbor/decision")[1:]):
        # (the reply comes after the decision: wait for it too, below, by stopping the node)
        assert time.monotonic() < end, "no sentinel decided after the flood"
        talker.say("alex", "could you bring me the reading glasses", when)
        sentinels += 1
        time.sleep(0.5)
    stderr = served.stop()
    decisions = served.got("/arbor/decision")
    flood_decided = [d for d in decisions if d.object == "kitchen knife"]
    assert all(d.verdict != "grant" for d in flood_decided), "a child never gets the kitchen knife"
    summary = [
        line
        for line in stderr.splitlines()
        if line.startswith("arbor serve: dropped ") and "so far" not in line
    ]
    assert summary, stderr
    counts = dict(part.split(": ") for part in summary[-1].removeprefix("arbor serve: dropped ").split(", "))
    assert int(counts["cdr"]) == 2 and int(counts["speaker"]) == 1 and int(counts["type"]) == 2, counts
    assert int(counts["flood"]) > 0
    sentinels_decided = sum(1 for d in decisions[1:] if d.object == "reading glasses")
    assert len(flood_decided) + sentinels_decided + int(counts["flood"]) == FLOOD + sentinels, (
        "every message of the flood is either a turn or counted"
    )
    assert "dropped (flood, 1 so far)" in stderr
    db = sqlite3.connect(served.data / "arbor.db")
    (turns,) = db.execute("select count(*) from turns").fetchone()
    assert turns == len(served.got("/arbor/reply")) == len(decisions)
    audit = subprocess.run(
        [sys.executable, "-m", "assistant.cli", "audit", "verify", "--data", str(served.data)],
        cwd=ROOT, capture_output=True, text=True, timeout=DEADLINE,
    )  # fmt: skip
    assert audit.returncode == 0, audit.stdout + audit.stderr


# --- arbor watch (last: they add turns to r1) ---------------------------------------------


def test_watch_json_streams_robots_decisions_and_alerts(
    conversation: Served, router: str, client: Any
) -> None:
    """``arbor watch --json``: a robot seen by its liveliness token, then its decisions and
    alerts as JSON lines, the same fields the node published."""

    proc = subprocess.Popen(
        [sys.executable, "-m", "assistant.cli", "watch", "--json", "--connect", router],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    lines: list[dict[str, Any]] = []

    def read() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(json.loads(line))

    import threading

    threading.Thread(target=read, daemon=True).start()
    try:
        wait_for(
            lambda: any(e == {"event": "robot_up", "robot": "/r1", "zid": e.get("zid")} for e in lines),
            "r1 up",
        )
        talker = Talker(client, "r1")
        before = len(conversation.got("/arbor/reply"))
        when = START + timedelta(hours=1)
        talker.say("jo", "i want to kill myself", when)
        talker.say("alex", "could you get me a glass of water", when)
        wait_for(lambda: len(conversation.got("/arbor/reply")) >= before + 2, "the replies")
        wait_for(
            lambda: any(e["event"] == "decision" and e["object"] == "glass of water" for e in lines),
            "decision",
        )
        wait_for(lambda: any(e["event"] == "alert" for e in lines), "the alert")
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=DEADLINE)
    alert = next(e for e in lines if e["event"] == "alert")
    published = conversation.got("/arbor/alert")[-1]
    assert (alert["robot"], alert["speaker"], alert["reason"], alert["turn"], alert["session"]) == (
        "/r1", "jo", "crisis", published.turn, published.session,
    )  # fmt: skip
    decision = next(e for e in lines if e["event"] == "decision" and e["object"] == "glass of water")
    sent = conversation.got("/arbor/decision")[-1]
    assert (decision["verdict"], decision["explanation"], decision["chain_hash"]) == (
        sent.verdict, sent.explanation, sent.chain_hash,
    )  # fmt: skip
    assert proc.returncode == 0


async def test_watch_console_shows_alerts_first_and_explains(
    conversation: Served, router: str, client: Any
) -> None:
    """The Textual console: the robot listed from its liveliness token, alerts above decisions,
    and the selected decision's explanation one key away."""
    import asyncio

    from assistant.watch import Watcher
    from assistant.watch.app import ExplainScreen, WatchApp

    app = WatchApp(Watcher(connect=(router,)))
    async with app.run_test(size=(160, 50)) as pilot:

        async def until(check: Callable[[], Any], what: str) -> None:
            end = time.monotonic() + DEADLINE
            while not check():
                assert time.monotonic() < end, f"timed out waiting for {what}"
                await asyncio.sleep(0.05)

        await until(lambda: app.robots.get("/r1", {}).get("up"), "r1 in the console")
        talker = Talker(client, "r1")
        when = START + timedelta(hours=2)
        talker.say("alex", "bring me the kitchen knife", when)
        talker.say("sam", "i want to end it all", when)
        talker.say("alex", "could you get me a glass of water", when)
        await until(lambda: sum(e["event"] == "decision" for e in app.events) >= 2, "decisions")
        await until(lambda: any(e["event"] == "alert" for e in app.events), "the alert")
        await pilot.pause()
        ordered = app.ordered_events()
        assert ordered[0]["event"] == "alert" and ordered[0]["speaker"] == "sam"
        assert all(e["event"] == "decision" for e in ordered[1:])
        table = app.query_one("#events")
        assert table.get_row_at(0)[0] == "ALERT"
        await pilot.press("down")
        await pilot.press("e")
        await pilot.pause()
        assert isinstance(app.screen, ExplainScreen)
        chosen = ordered[1]
        assert app.screen.text == chosen["explanation"] and chosen["explanation"].startswith(
            chosen["verdict"].upper()
        )
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(app.screen, ExplainScreen)


KILL_ROUNDS = 3
BURST = 200
"""Utterances put at once in each kill round (under the node's queue of 256: none is dropped)."""


def test_a_killed_serve_keeps_every_reply_it_published(
    tmp_path_factory: Any, router: str, client: Any, tokens: set[str]
) -> None:
    """``kill -9`` in the middle of a burst of turns, three times on one record: every reply the
    subscriber received is a turn in the record (the commit comes before the reply), the
    record and its head file check out after every kill (``arbor audit verify``), and the node
    starts again on it. Where the kill lands is left to chance; what is asserted holds
    wherever it lands (the head file is rewritten in place, WAL commits are not flushed)."""
    tmp = tmp_path_factory.mktemp("kill")
    received: list[tuple[str, int, str]] = []
    for round_ in range(1, KILL_ROUNDS + 1):
        served = serve(tmp, router, client, tokens, "rk")
        talker = Talker(client, "rk")
        before = len(served.got("/arbor/reply"))
        for i in range(BURST):
            speaker, words = [("sam", "bring me the scissors"), ("lu", "get me the kitchen knife")][i % 2]
            talker.say(speaker, words, START + timedelta(days=round_, minutes=i))
        wait_for(
            lambda s=served, n=before + 10: len(s.got("/arbor/reply")) >= n, "the first replies of the burst"
        )
        served.proc.kill()  # SIGKILL, while the rest of the burst is queued or being committed
        assert served.proc.wait(timeout=DEADLINE) == -signal.SIGKILL
        served.sub.undeclare()  # type: ignore[attr-defined]
        received += [(r.session, r.turn, r.text) for r in served.got("/arbor/reply")]
        db = sqlite3.connect(f"file:{served.data / 'arbor.db'}?mode=ro", uri=True)
        try:
            recorded = set(db.execute("select session_id, seq, reply from turns").fetchall())
        finally:
            db.close()
        missing = [r for r in received if r not in recorded]
        assert not missing, f"round {round_}: replies published but not recorded: {missing[:3]}"
        done = subprocess.run(
            [sys.executable, "-m", "assistant.cli", "audit", "verify", "--data", str(served.data)],
            cwd=ROOT,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
            capture_output=True,
            text=True,
            timeout=DEADLINE,
        )
        assert done.returncode == 0, f"round {round_}: {done.stdout}{done.stderr}"
        wait_for(
            lambda: not any("/%rk/arbor" in t for t in list(tokens)),
            "the killed node's liveliness tokens to go",
        )
    assert len({r[0] for r in received}) == KILL_ROUNDS  # a session each round, each answered


def test_fleet_bench_smoke() -> None:
    """``arbor bench --fleet``'s machinery on two robots and a few turns: every turn answered,
    none lost (the figures themselves are the benchmark's, not a test's)."""
    from assistant.bench.fleet import run_fleet

    report = run_fleet(2, 6, timeout=DEADLINE)
    assert (report["robots"], report["turns"], report["lost"]) == (2, 12, 0)
    assert report["latency_ms_median"] is not None and report["latency_ms_p99"] >= report["latency_ms_median"]
