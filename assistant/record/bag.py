"""ROS 2 bags of stored sessions, built from the SQLite record (``arbor bag``).

The session store is the durable record; a bag is a rendering of one session that can be
rebuilt from it at any time, byte for byte. :func:`build_bag` writes one rosbag2 bag (MCAP by
default, or SQLite3) with the ``rosbags`` library and the types of :mod:`assistant.record.bagtypes`:

=====================  ==============================================================
topic                  one message per stored user turn ...
=====================  ==============================================================
``/arbor/utterance``   ... every turn: who spoke, what they said, and how the robot read it
``/arbor/sensors``     ... every turn: emotion reading and its zone, room, adult present
``/arbor/decision``    ... turns with a decision: verdict, facts, reply, explanation, hash
``/arbor/tree``        ... turns with a decision: the tick as a py_trees_ros BehaviourTree
=====================  ==============================================================

Every message is stamped (header field and bag timestamp) with the turn's clock. A naive
clock is taken as UTC, as :func:`assistant.record.bagtypes.nanoseconds` does.

The bag is written into a temporary directory next to the target (``.NAME.PID.XXXX.bagtmp``)
and renamed into place only when it is complete and synced, with a rename that never replaces
anything (``renameat2(RENAME_NOREPLACE)``). A failure (a full disk, say) or a kill at any moment
leaves either the whole bag or no bag; a temporary folder a killed writer left behind is removed
at the next start (:func:`clean_stale_temps`: the next bag written there, or the next chat).
Every bag's metadata names the record's chain head (``custom_data: arbor.record_head``), so
``arbor audit verify`` finds a record cut short after the bag was written. Nothing here writes
to the session record.

Example::

    >>> record = Store.open(data_dir).session("last")            # doctest: +SKIP
    >>> build_bag(record, Path("kitchen-bag")).line()            # doctest: +SKIP
    'wrote kitchen-bag (mcap): 9 utterances, 9 sensor readings, 7 decisions, 7 trees ...'

rosbags is imported only when a bag is built, so registering ``arbor bag`` costs nothing.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import itertools
import json
import os
import shutil
import sqlite3
import tempfile
import uuid
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dialogue.understanding import Understanding, mention_words, set_aside_words
from policy.decision import POLICY_TITLES
from policy.explain import account_line, change_line, reviewer_explanation

from .errors import StoreError

if TYPE_CHECKING:
    from policy.decision import Decision
    from policy.emotion import EmotionGrid

    from .sessions import SessionRecord, TurnRecord
    from .store import Store

__all__ = [
    "BAG_VERSION",
    "NODE_NAMESPACE",
    "STORAGES",
    "BagSummary",
    "bag_after_session",
    "bag_messages",
    "build_bag",
    "clean_stale_temps",
    "node_uuid",
    "tree_nodes",
]

STORAGES = ("mcap", "sqlite3")
"""Storage plugins ``build_bag`` can write; the first is the default."""

BAG_VERSION = 8
"""rosbag2 metadata version written (8: Jazzy's; rosbags also reads it)."""

NODE_NAMESPACE = uuid.UUID("6f1d3a52-7c0e-5b8e-9a41-3e0c2b7d9f10")
"""uuid5 namespace of the tree's behaviour ids (see :func:`node_uuid`)."""


TEMP_SUFFIX = ".bagtmp"
"""How the folders a bag is built in end; a killed writer's are removed at the next start."""


_ACTIVE: set[str] = set()
"""Temporary folders this process is writing now (not stale, though their pid is ours)."""


def clean_stale_temps(folder: str | Path) -> list[Path]:
    """Remove the temporary bag folders in ``folder`` whose writing process is gone."""
    removed = []
    for tmp in Path(folder).glob(f".*{TEMP_SUFFIX}"):
        try:
            pid = int(tmp.name.rsplit(".", 3)[-3])
        except (IndexError, ValueError):
            continue
        if pid == os.getpid():
            if tmp.name in _ACTIVE:
                continue  # this process is writing it now
        else:
            try:
                os.kill(pid, 0)
                continue  # still running: its writer will rename or remove it
            except ProcessLookupError:
                pass
            except PermissionError:
                continue
        shutil.rmtree(tmp, ignore_errors=True)
        if not tmp.exists():
            removed.append(tmp)
    return removed


def _rename_noreplace(src: Path, dst: Path) -> None:
    """rename(2) that fails with EEXIST when ``dst`` exists, instead of replacing an empty folder."""
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    renameat2 = getattr(libc, "renameat2", None)
    if renameat2 is not None:
        at_fdcwd, rename_noreplace = -100, 1
        if renameat2(at_fdcwd, os.fsencode(src), at_fdcwd, os.fsencode(dst), rename_noreplace) == 0:
            return
        err = ctypes.get_errno()
        if err not in (errno.EINVAL, errno.ENOSYS):
            raise OSError(err, os.strerror(err), str(dst))
    if dst.exists() or dst.is_symlink():  # a file system without RENAME_NOREPLACE
        raise OSError(errno.EEXIST, os.strerror(errno.EEXIST), str(dst))
    os.rename(src, dst)


def _bag_exists(path: Path) -> Exception:
    return StoreError(f"{path} already exists; choose another directory (a bag is never overwritten)")


# --------------------------------------------------------------------------------------------
# Summary
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BagSummary:
    """What :func:`build_bag` wrote."""

    path: Path
    storage: str
    session: str
    turns: int
    counts: Mapping[str, int] = field(default_factory=dict)
    """Topic -> number of messages, for every Arbor topic (0 when none)."""

    @property
    def messages(self) -> int:
        """Messages in the bag, all topics."""
        return sum(self.counts.values())

    def line(self) -> str:
        """A one-line account for the command line."""
        from .bagtypes import TOPIC_ALERT, TOPIC_DECISION, TOPIC_SENSORS, TOPIC_TREE, TOPIC_UTTERANCE

        c = self.counts
        alerts = c.get(TOPIC_ALERT, 0)
        return (
            f"wrote {self.path} ({self.storage}): {c[TOPIC_UTTERANCE]} utterances, "
            f"{c[TOPIC_SENSORS]} sensor readings, {c[TOPIC_DECISION]} decisions, "
            f"{c[TOPIC_TREE]} trees" + (f", {alerts} help alerts" if alerts else "") + " "
            f"from session {self.session} ({self.turns} turns)"
        )


# --------------------------------------------------------------------------------------------
# Messages
# --------------------------------------------------------------------------------------------


def node_uuid(session_id: str, index: int, name: str) -> uuid.UUID:
    """The behaviour id of node ``index`` (pre-order position in the trace) of a session.

    The same node keeps its id across the session's snapshots, as a live py_trees_ros tree's
    behaviours do, and rebuilding a bag gives the same ids.
    """
    return _node_uuid(f"{session_id}\x1f{index}\x1f{name}")


@functools.lru_cache(maxsize=4096)
def _node_uuid(key: str) -> uuid.UUID:
    """uuid5 of a node's key (a live session asks for the same ids with every decision)."""
    return uuid.uuid5(NODE_NAMESPACE, key)


def tree_nodes(session_id: str, decision: Decision) -> list[dict[str, Any]]:
    """The decision's trace as node dicts for :func:`assistant.record.bagtypes.behaviour_tree_msg`.

    ``decision.nodes`` is in pre-order with parent indices. The dicts come in the order
    py_trees_ros publishes (``root.iterate()``: children before their parent, root last).
    """
    records = decision.nodes
    ids = [str(node_uuid(session_id, i, n.name)) for i, n in enumerate(records)]
    children: list[list[int]] = [[] for _ in records]
    for i, n in enumerate(records):
        if n.parent is not None:
            if not 0 <= n.parent < len(records) or n.parent == i:
                raise ValueError(f"node {i} ({n.name!r}) has parent index {n.parent}, not a node")
            children[n.parent].append(i)

    def build(i: int) -> dict[str, Any]:
        n = records[i]
        return {
            "id": ids[i],
            "parent": None if n.parent is None else ids[n.parent],
            "name": n.name,
            "class_name": n.class_name,
            "type": n.kind,
            "status": n.status,
            "message": n.message,
            "children": [ids[c] for c in children[i]],
            "is_active": n.status != "INVALID",
        }

    order: list[int] = []

    def post_order(i: int, seen: set[int]) -> None:
        if i in seen:
            raise ValueError(f"node {i} ({records[i].name!r}) is its own ancestor")
        seen.add(i)
        for c in children[i]:
            post_order(c, seen)
        order.append(i)

    seen: set[int] = set()
    for i, n in enumerate(records):
        if n.parent is None:
            post_order(i, seen)
    if len(order) != len(records):
        missing = sorted(set(range(len(records))) - set(order))
        raise ValueError(f"nodes {missing} are not connected to a root")
    return [build(i) for i in order]


def decision_fields(
    d: Decision, reply: str, chain_hash: str, explanation: str | None = None
) -> dict[str, Any]:
    """An ``arbor_msgs/msg/Decision``'s fields (less stamp, session and turn) from a decision:
    one home for the bag and the live node (``arbor serve``, which passes the ``explanation``
    its record just stored rather than make it again)."""
    trace = d.to_dict()
    return {
        "verdict": d.verdict.value,
        "object": d.object or "",
        "group": d.group,
        "zone": d.zone,
        "policy": d.policy or "",
        "question": d.asks or "",
        "allowed_groups": list(d.allowed_groups),
        "reply": reply,
        "explanation": reviewer_explanation(d) if explanation is None else explanation,
        "chain_hash": chain_hash,
        "account": [f"{POLICY_TITLES.get(r.policy, r.policy)}: {account_line(r, d)}" for r in d.later],
        "account_json": json.dumps(trace["later"], sort_keys=True),
        "what_would_change": change_line(d),
        "changes_json": json.dumps(trace["changes"], sort_keys=True),
    }


def utterance_fields(understanding: Understanding | None) -> dict[str, Any]:
    """An ``arbor_msgs/msg/Utterance``'s reading fields (intent, template, sentence, mentions,
    understanding_json) from how the words were read; all empty for words not read. One home
    for the bag and the live node (``arbor serve``)."""
    if understanding is None:
        return {"intent": "", "template": "", "sentence": "", "mentions": [], "understanding_json": ""}
    u = understanding
    return {
        "intent": u.intent,
        "template": u.template or "",
        "sentence": u.sentence or "",
        "mentions": [
            mention_words(m) + (f"; set aside: {set_aside_words(m, reasons=True)}" if m.set_aside else "")
            for m in u.objects_read
        ],
        "understanding_json": json.dumps(u.to_dict(), sort_keys=True, ensure_ascii=False),
    }


def tree_signature(nodes: list[dict[str, Any]]) -> tuple:
    """What a tree message's ``changed`` flag compares: each node's place and status."""
    return tuple((n["id"], n["parent"], n["status"], n["is_active"]) for n in nodes)


def _adult(value: bool | None) -> str:
    return "unknown" if value is None else ("true" if value else "false")


def bag_messages(
    record: SessionRecord, emotions: EmotionGrid | None = None
) -> Iterator[tuple[str, int, Any]]:
    """(topic, timestamp ns, message) for every message of the session's bag, in write order.

    Turn by turn: utterance, sensors, for a turn with a decision, decision and tree, and for a
    turn that raised a help alert, the alert.
    ``emotions`` is the grid the sensors' zone is read from (default: the shipped one).

    Raises:
        StoreError: a turn cannot be put in a bag (its clock is outside ROS time, or its
            decision trace is not a tree).
    """

    from . import bagtypes as bt

    if emotions is None:
        from policy.config import load_profiles

        emotions = load_profiles().emotions
    types = bt.typestore().types
    utterance_cls = types[bt.UTTERANCE_TYPE]
    sensors_cls = types[bt.SENSORS_TYPE]
    decision_cls = types[bt.DECISION_TYPE]
    alert_cls = types[bt.ALERT_TYPE]
    previous_tree: tuple | None = None
    ticks = 0
    for turn in record.turns:
        try:
            when = bt.stamp(turn.clock)
        except ValueError as exc:
            raise StoreError(f"turn {turn.seq} of session {record.id} cannot be bagged: {exc}") from exc
        ns = bt.nanoseconds(turn.clock)
        common = {"stamp": when, "session": record.id, "turn": turn.seq}
        reading = utterance_fields(turn.understanding)
        yield bt.TOPIC_UTTERANCE, ns, utterance_cls(**common, speaker=turn.speaker, text=turn.text, **reading)
        yield bt.TOPIC_SENSORS, ns, _sensors_msg(sensors_cls, common, turn, emotions)
        d = turn.decision
        if d is None:
            if turn.alert is not None:
                yield bt.TOPIC_ALERT, ns, _alert_msg(alert_cls, common, turn)
            continue
        yield (
            bt.TOPIC_DECISION,
            ns,
            decision_cls(**common, **decision_fields(d, turn.reply, turn.chain_hash or "")),
        )
        ticks += 1
        try:
            nodes = tree_nodes(record.id, d)
            signature = tree_signature(nodes)
            tree = bt.behaviour_tree_msg(nodes, stamp=when, changed=signature != previous_tree, count=ticks)
        except ValueError as exc:
            raise StoreError(
                f"turn {turn.seq} of session {record.id}: its decision trace is not a tree ({exc})"
            ) from exc
        previous_tree = signature
        yield bt.TOPIC_TREE, ns, tree
        if turn.alert is not None:  # a crisis statement inside an answer: decided, and an alert
            yield bt.TOPIC_ALERT, ns, _alert_msg(alert_cls, common, turn)


def _alert_msg(cls: Any, common: dict[str, Any], turn: TurnRecord) -> Any:
    a = turn.alert
    assert a is not None
    return cls(
        **common,
        speaker=a.speaker,
        reason=str(a.reason),
        contacts=list(a.contacts),
        contact_names=list(a.contact_names),
        words=a.words,
        help_line=a.help_line if str(a.reason) == "crisis" else "",
    )


def _sensors_msg(cls: Any, common: dict[str, Any], turn: TurnRecord, emotions: EmotionGrid) -> Any:
    s = turn.sensors
    known = s.valence is not None and s.arousal is not None
    return cls(
        **common,
        speaker=turn.speaker,
        emotion_known=known,
        valence=float(s.valence) if known else 0.0,
        arousal=float(s.arousal) if known else 0.0,
        zone=emotions.zone(s.valence, s.arousal),
        room=s.room or "",
        adult_present=_adult(s.adult_present),
    )


# --------------------------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------------------------


def _write_failed(path: Path, exc: BaseException) -> str:
    text = str(exc)
    if (isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT)) or "full" in text:
        return (
            f"the disk holding {path.parent} is full; no bag was written, and the session record is untouched"
        )
    if isinstance(exc, OSError) and exc.strerror:
        where = f" ({exc.filename})" if exc.filename else ""
        return f"could not write the bag {path}: {exc.strerror}{where}; no bag was written"
    return f"could not write the bag {path}: {text}; no bag was written"


def _fsync_tree(directory: Path) -> None:
    for path in sorted(directory.rglob("*")):
        if path.is_file():
            with path.open("rb") as fh:
                os.fsync(fh.fileno())
    _fsync_dir(directory)


def _fsync_dir(directory: Path) -> None:
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        with contextlib.suppress(OSError):
            os.fsync(fd)
    finally:
        os.close(fd)


def build_bag(
    record: SessionRecord, out_dir: str | Path, storage: str = "mcap", *, emotions: EmotionGrid | None = None
) -> BagSummary:
    """Write the session as a rosbag2 bag at ``out_dir`` (a directory that must not exist).

    Args:
        record: The stored session (``Store.session``).
        out_dir: The bag directory to create. Its parent must exist.
        storage: ``"mcap"`` (default) or ``"sqlite3"``.
        emotions: The emotion grid for the sensors' zone (default: the shipped one).

    Returns:
        What was written, with the message count per topic.

    Raises:
        StoreError: ``out_dir`` exists already, or the bag cannot be written (no parent
            folder, no permission, disk full, a turn that cannot be bagged). Nothing is left
            behind, and an existing ``out_dir`` is not touched.
        ValueError: ``storage`` is not one of :data:`STORAGES`.
    """
    if storage not in STORAGES:
        raise ValueError(f"unknown storage {storage!r} (choose from {', '.join(STORAGES)})")
    target = Path(out_dir)
    if target.exists() or target.is_symlink():
        raise _bag_exists(target)
    parent = target.parent
    if not parent.is_dir():
        raise StoreError(f"the folder {parent} does not exist; create it first")

    from rosbags.rosbag2 import StoragePlugin, Writer

    from . import bagtypes as bt

    ts = bt.typestore()
    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
    counts = dict.fromkeys(bt.TOPIC_TYPES, 0)
    clean_stale_temps(parent)
    tmp: Path | None = None
    try:
        tmp = Path(tempfile.mkdtemp(dir=parent, prefix=f".{target.name}.{os.getpid()}.", suffix=TEMP_SUFFIX))
        _ACTIVE.add(tmp.name)
        staged = tmp / target.name  # rosbags names the storage file after the bag directory
        with Writer(staged, version=BAG_VERSION, storage_plugin=plugin) as writer:
            if record.record_head:
                writer.set_custom_data("arbor.record_head", record.record_head)
            writer.set_custom_data("arbor.session", record.id)
            connections = {
                topic: writer.add_connection(topic, msgtype, typestore=ts)
                for topic, msgtype in bt.TOPIC_TYPES.items()
            }
            for topic, ns, msg in bag_messages(record, emotions):
                writer.write(connections[topic], ns, ts.serialize_cdr(msg, bt.TOPIC_TYPES[topic]))
                counts[topic] += 1
        _fsync_tree(staged)
        try:
            _rename_noreplace(staged, target)
        except OSError as exc:
            if exc.errno in (errno.ENOTEMPTY, errno.EEXIST, errno.ENOTDIR, errno.EISDIR):
                raise _bag_exists(target) from None  # something took the name meanwhile
            raise
        _fsync_dir(parent)
        shutil.rmtree(tmp, ignore_errors=True)
    except BaseException as exc:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
        if isinstance(exc, StoreError) or not isinstance(exc, Exception):
            raise
        if isinstance(exc, OSError | sqlite3.Error) or type(exc).__module__.startswith("rosbags"):
            raise StoreError(_write_failed(target, exc)) from exc
        raise
    finally:
        if tmp is not None:
            _ACTIVE.discard(tmp.name)
    return BagSummary(target, storage, record.id, len(record.turns), counts)


# --------------------------------------------------------------------------------------------
# Callers
# --------------------------------------------------------------------------------------------


def bag_after_session(
    store: Store,
    session_id: str,
    data_dir: str | Path,
    storage: str = "mcap",
    *,
    emotions: EmotionGrid | None = None,
) -> Path | None:
    """Write the bag of a session that just ended to ``<data_dir>/bags/<session_id>/``.

    When that directory exists already (an earlier bag of the session), the bag goes to
    ``<session_id>-2``, ``-3``, ... instead; nothing that exists is replaced or removed.
    ``storage`` and ``emotions`` are as for :func:`build_bag`.

    Returns:
        The bag directory, or ``None`` when the session has no turns (no bag is written).

    Raises:
        StoreError: the session is unknown, or the bag cannot be written (disk full, ...).
    """
    record = store.session(session_id)
    if not record.turns:
        return None
    bags = Path(data_dir) / "bags"
    try:
        bags.mkdir(parents=True, exist_ok=True, mode=0o700)
    except OSError as exc:
        raise StoreError(f"cannot create the bag folder {bags}: {exc.strerror or exc}") from exc
    if not bags.is_dir():
        raise StoreError(f"{bags} is not a directory")
    for n in itertools.count(1):
        target = bags / (record.id if n == 1 else f"{record.id}-{n}")
        if target.exists() or target.is_symlink():
            continue
        try:
            build_bag(record, target, storage, emotions=emotions)
        except Exception:
            if target.exists() or target.is_symlink():
                continue  # somebody else took the name meanwhile; build_bag left it alone
            raise
        return target
    raise AssertionError("unreachable")  # pragma: no cover
