"""rmw_zenoh's wire format (ROS 2 Jazzy and Kilted), written with plain ``eclipse-zenoh``.

What a ROS 2 process with ``RMW_IMPLEMENTATION=rmw_zenoh_cpp`` expects on the wire, as
rmw_zenoh's ``docs/design.md`` and its sources (``liveliness_utils.cpp``,
``attachment_helpers.cpp``, jazzy branch and later) define it:

* **data**: a topic ``/ns/arbor/reply`` of type ``arbor_msgs/msg/Utterance`` is the key
  ``<domain>/ns/arbor/reply/arbor_msgs::msg::dds_::Utterance_/RIHS01_<sha256>``; the payload is
  the message in CDR (little endian, with the 4-byte encapsulation header).
* **attachment** on every sample, request and reply: the zenoh-ext serialisation of
  ``int64 sequence_number``, ``int64 source_timestamp`` (ns) and the 16-byte source GID (a
  sequence: its length as a varint, then the bytes) — 33 bytes.
* **liveliness tokens** for discovery (``ros2 node list``, ``ros2 topic list``):
  ``@ros2_lv/<domain>/<zid>/<nid>/<eid>/<NN|MP|MS|SS|SC>/<enclave>/<namespace>/<node>``
  and, for an endpoint, ``/<topic>/<type>/<hash>/<qos>``, every ``/`` inside a name written
  ``%``. An entity's GID is the XXH3-128 of its token (low 64 bits, then high, little endian).
* **services**: a queryable on the service key (the service type and hash, not the
  request's); a request is a get carrying the request's CDR and the client's attachment; the
  reply carries the response's CDR and an attachment with the request's sequence number and
  the client's GID.

The message types are the bags' (:mod:`assistant.record.bagtypes`, one definition) plus two
the bags do not carry: the service ``arbor_msgs/srv/Decide`` (alerts share the bags' type).
Their type hashes are REP 2011's RIHS01, computed by ``rosbags`` (checked in the tests against
hashes published by rmw_zenoh: std_msgs/msg/String and example_interfaces/srv/AddTwoInts).
"""

from __future__ import annotations

import struct
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

import xxhash
from rosbags.typesys import get_types_from_msg, get_typestore

from ..record import bagtypes as bt

ALERT_TYPE = bt.ALERT_TYPE
DECIDE_TYPE = "arbor_msgs/srv/Decide"
DECIDE_REQUEST = "arbor_msgs/srv/Decide_Request"
DECIDE_RESPONSE = "arbor_msgs/srv/Decide_Response"
SERVICE_EVENT_INFO = "service_msgs/msg/ServiceEventInfo"

TOPIC_REPLY = "/arbor/reply"
TOPIC_ALERT = "/arbor/alert"
SERVICE_DECIDE = "/arbor/decide"

_DECIDE_REQUEST_MSG = """\
# What would the robot do if ...? The facts of one request; an empty string is not known.
string object
string speaker
# A named emotion of the profile's grid.
string emotion
string room
# "true", "false" or "" (not known).
string adult_present
# The words the requester gave for what it is for.
string use
"""

_DECIDE_RESPONSE_MSG = """\
# The decision ("grant", "deny" or "ask"), or an empty verdict and the error.
string verdict
string policy
string question
string explanation
string error
"""

# service_msgs/msg/ServiceEventInfo as rosidl hashes it: its ``char[16] client_gid`` is a
# uint8 array in the type description (rosbags' store reads char as its own type, which
# gives hashes rmw_zenoh does not use).
_SERVICE_EVENT_INFO_MSG = """\
uint8 REQUEST_SENT = 0
uint8 REQUEST_RECEIVED = 1
uint8 RESPONSE_SENT = 2
uint8 RESPONSE_RECEIVED = 3
uint8 event_type
builtin_interfaces/Time stamp
uint8[16] client_gid
int64 sequence_number
"""

EXTRA_DEFINITIONS: Mapping[str, str] = {
    DECIDE_REQUEST: _DECIDE_REQUEST_MSG,
    DECIDE_RESPONSE: _DECIDE_RESPONSE_MSG,
}
"""Type name -> ``.msg`` text of the types the node speaks that the bags do not carry."""

TOPIC_TYPES: Mapping[str, str] = {
    bt.TOPIC_UTTERANCE: bt.UTTERANCE_TYPE,
    bt.TOPIC_SENSORS: bt.SENSORS_TYPE,
    TOPIC_REPLY: bt.UTTERANCE_TYPE,
    bt.TOPIC_DECISION: bt.DECISION_TYPE,
    bt.TOPIC_TREE: bt.BEHAVIOUR_TREE_TYPE,
    TOPIC_ALERT: ALERT_TYPE,
}
"""Every topic of the node (relative to its namespace) and its type."""

SUBSCRIBED = (bt.TOPIC_UTTERANCE, bt.TOPIC_SENSORS)
PUBLISHED = (TOPIC_REPLY, bt.TOPIC_DECISION, bt.TOPIC_TREE, TOPIC_ALERT)

QOS = "::,10:,:,:,,"
"""The liveliness QoS field: reliable, volatile, keep last 10 (rmw_zenoh writes the fields that
differ from its defaults; the depth is written, as ROS 2 nodes write it)."""


def _srv_name(obj: Any) -> Any:
    """rosbags files ``pkg/srv/X`` as ``pkg/srv/msg/X``; put it back where rosidl has it."""
    if isinstance(obj, str):
        return obj.replace("/srv/msg/", "/srv/")
    if isinstance(obj, tuple | list):
        return type(obj)(_srv_name(o) for o in obj)
    return obj


def service_types(name: str, request: str, response: str) -> dict[str, Any]:
    """rosbags type definitions for the service ``pkg/srv/Name``: its Request, Response, Event
    and the service type itself (``request_message``, ``response_message``,
    ``event_message``), which is what REP 2011 hashes for a service."""
    short = name.rsplit("/", 1)[1]
    texts = {
        f"{name}_Request": request,
        f"{name}_Response": response,
        f"{name}_Event": (
            f"service_msgs/ServiceEventInfo info\n{short}_Request[<=1] request\n{short}_Response[<=1] response\n"
        ),
        name: (
            f"{short}_Request request_message\n{short}_Response response_message\n{short}_Event event_message\n"
        ),
    }
    types: dict[str, Any] = {}
    for type_name, text in texts.items():
        for key, value in get_types_from_msg(text, type_name).items():
            types[_srv_name(key)] = _srv_name(value)
    return types


@cache
def typestore() -> Any:
    """The node's typestore: the bags' definitions (the same text) and the node's own."""
    store = get_typestore(bt.BASE_STORE)
    types: dict[str, Any] = {}
    for name, text in bt.MSG_DEFINITIONS.items():
        types.update(get_types_from_msg(text, name))
    types.update(get_types_from_msg(_SERVICE_EVENT_INFO_MSG, SERVICE_EVENT_INFO))
    types.update(service_types(DECIDE_TYPE, _DECIDE_REQUEST_MSG, _DECIDE_RESPONSE_MSG))
    store.register(types)
    return store


@cache
def type_hash(type_name: str) -> str:
    """``RIHS01_<sha256>`` of a message or service type."""
    return typestore().hash_rihs01(type_name)


def dds_type(type_name: str) -> str:
    """``pkg/msg/Name`` -> ``pkg::msg::dds_::Name_`` (the name rmw_zenoh puts in keys)."""
    package, kind, name = type_name.split("/")
    return f"{package}::{kind}::dds_::{name}_"


def qualified(namespace: str, name: str) -> str:
    """``/robot1`` + ``/arbor/reply`` -> ``/robot1/arbor/reply`` (``/`` is the root)."""
    ns = namespace.rstrip("/")
    return f"{ns}{name}" if name.startswith("/") else f"{ns}/{name}"


def topic_key(domain: int, fq_name: str, type_name: str) -> str:
    """The data key of a topic or service: ``<domain>/<name>/<dds type>/<hash>``."""
    return f"{domain}/{fq_name.strip('/')}/{dds_type(type_name)}/{type_hash(type_name)}"


def mangle(name: str) -> str:
    """A name inside a liveliness token: every ``/`` as ``%`` (``/`` alone is ``%``)."""
    return name.replace("/", "%")


def unmangle(part: str) -> str:
    """The name a token's part stands for."""
    return part.replace("%", "/")


@dataclass(frozen=True)
class Entity:
    """One thing a node announces: the node itself, or a publisher, subscription or service."""

    kind: str
    """``NN``, ``MP``, ``MS``, ``SS`` or ``SC``."""
    eid: int
    topic: str = ""
    """The fully qualified topic or service name (empty for the node)."""
    type_name: str = ""


def liveliness_key(domain: int, zid: str, nid: int, namespace: str, node: str, entity: Entity) -> str:
    """The liveliness token of an entity (rmw_zenoh's, jazzy and later; enclave ``/``)."""
    parts = [
        "@ros2_lv",
        str(domain),
        zid,
        str(nid),
        str(entity.eid),
        entity.kind,
        mangle("/"),
        mangle(namespace or "/"),
        mangle(node),
    ]
    if entity.kind != "NN":
        parts += [
            mangle(entity.topic),
            dds_type(entity.type_name),
            type_hash(entity.type_name),
            QOS,
        ]
    return "/".join(parts)


@dataclass(frozen=True)
class Token:
    """A parsed liveliness token."""

    domain: int
    zid: str
    nid: str
    eid: str
    kind: str
    namespace: str
    node: str
    topic: str = ""
    dds_type: str = ""
    type_hash: str = ""


def parse_token(key: str) -> Token | None:
    """A token's parts, or None for a key that is not an rmw_zenoh token."""
    parts = str(key).split("/")
    if len(parts) < 9 or parts[0] != "@ros2_lv" or parts[5] not in ("NN", "MP", "MS", "SS", "SC"):
        return None
    try:
        domain = int(parts[1])
    except ValueError:
        return None
    extra = parts[9:12] if len(parts) >= 12 else ["", "", ""]
    return Token(
        domain,
        parts[2],
        parts[3],
        parts[4],
        parts[5],
        unmangle(parts[7]),
        unmangle(parts[8]),
        unmangle(extra[0]),
        extra[1],
        extra[2],
    )


def gid(token_key: str) -> bytes:
    """An entity's 16-byte GID: XXH3-128 of its liveliness token, low half first."""
    value = xxhash.xxh3_128_intdigest(token_key.encode())
    return (value & (2**64 - 1)).to_bytes(8, "little") + (value >> 64).to_bytes(8, "little")


@dataclass(frozen=True)
class Attachment:
    """rmw_zenoh's attachment on a sample, a request or a reply."""

    sequence_number: int
    source_timestamp: int
    source_gid: bytes


_GID_SIZE = 16
_ATTACHMENT = struct.Struct("<qqB16s")


def encode_attachment(a: Attachment) -> bytes:
    """zenoh-ext serialisation: int64, int64, then the GID as a sequence (varint 16, 16 bytes)."""
    return _ATTACHMENT.pack(a.sequence_number, a.source_timestamp, _GID_SIZE, a.source_gid)


def decode_attachment(raw: bytes | None) -> Attachment | None:
    """The attachment, or None when it is missing or malformed."""
    if raw is None or len(raw) != _ATTACHMENT.size:
        return None
    seq, ts, size, source = _ATTACHMENT.unpack(raw)
    if size != _GID_SIZE:
        return None
    return Attachment(seq, ts, source)


@dataclass(frozen=True)
class DataKey:
    """A parsed data key: the topic (with namespace), its DDS type and hash."""

    domain: int
    topic: str
    dds_type: str
    type_hash: str


def parse_data_key(key: str) -> DataKey | None:
    """``<domain>/<topic...>/<type>/<hash>`` split, or None."""
    parts = str(key).split("/")
    if len(parts) < 4:
        return None
    try:
        domain = int(parts[0])
    except ValueError:
        return None
    return DataKey(domain, "/" + "/".join(parts[1:-2]), parts[-2], parts[-1])


__all__ = [
    "ALERT_TYPE",
    "DECIDE_REQUEST",
    "DECIDE_RESPONSE",
    "DECIDE_TYPE",
    "EXTRA_DEFINITIONS",
    "PUBLISHED",
    "QOS",
    "SERVICE_DECIDE",
    "SUBSCRIBED",
    "TOPIC_ALERT",
    "TOPIC_REPLY",
    "TOPIC_TYPES",
    "Attachment",
    "DataKey",
    "Entity",
    "Token",
    "dds_type",
    "decode_attachment",
    "encode_attachment",
    "gid",
    "liveliness_key",
    "mangle",
    "parse_data_key",
    "parse_token",
    "qualified",
    "service_types",
    "topic_key",
    "type_hash",
    "typestore",
    "unmangle",
]
