"""``arbor serve``: the dialogue and the policy as a ROS 2 node on rmw_zenoh's wire format.

One node named ``arbor`` (under ``/<robot>`` when a robot name is given) in one Zenoh session:

* subscribes ``/arbor/utterance`` (``arbor_msgs/msg/Utterance``: who said what) and
  ``/arbor/sensors`` (``arbor_msgs/msg/Sensors``: the speaker's emotion, room, adult present);
* for every utterance runs one dialogue turn, **commits it to the SQLite record**, and only
  then publishes ``/arbor/reply`` (an Utterance from ``robot`` with the record's session id and
  turn number, and how the robot read the words it answers), ``/arbor/decision``, ``/arbor/tree`` and, when the turn raised one,
  ``/arbor/alert``;
* answers the service ``/arbor/decide`` (a what-if, :func:`assistant.whatif.what_if`).

Zenoh's callbacks only check and queue; one worker thread runs the turns in arrival order, so
the record is written by one writer. What cannot be used is dropped with a counted warning on
stderr and never reaches the policy: a payload that is not the type's CDR, a key whose type or
hash is not the node's, a speaker who is not in the household, sensor readings out of range,
and whatever arrives while the queue is full (a flood). The counts are in :attr:`Node.dropped`
and printed when the node stops. A turn never uses a reading older than one that was lost or
could not be used: the speaker's state is then not known, and the policy's cautious defaults
(an absent emotion is the yellow zone) apply.
"""

from __future__ import annotations

import contextlib
import gc
import json
import queue
import sqlite3
import sys
import threading
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from typing import Any

import zenoh

from dialogue.manager import DialogueManager
from dialogue.nlu import Language
from dialogue.turn import Sensors, Turn
from policy.config import Profiles
from policy.explain import reviewer_explanation
from policy.household import UNKNOWN, Household

from ..errors import InputError
from ..record import bagtypes as bt
from ..record.bag import decision_fields, tree_nodes, tree_signature, utterance_fields
from ..record.errors import StoreError
from ..record.store import Store
from ..sensors import parse_room
from ..whatif import what_if
from . import wire

NODE_NAME = "arbor"
QUEUE_SIZE = 256
"""Turns waiting for the worker; more than this is a flood, and what does not fit is dropped."""


@dataclass(frozen=True)
class NodeConfig:
    """Where the node lives on the network."""

    robot: str = ""
    """The namespace (``/<robot>``); empty: the root namespace."""
    domain: int = 0
    connect: tuple[str, ...] = ("tcp/127.0.0.1:7447",)
    listen: tuple[str, ...] = ()
    mode: str = "peer"

    @property
    def namespace(self) -> str:
        """``/<robot>`` or ``/``."""
        return f"/{self.robot.strip('/')}" if self.robot.strip("/") else "/"


def zenoh_config(mode: str, connect: tuple[str, ...] = (), listen: tuple[str, ...] = ()) -> zenoh.Config:
    """A Zenoh configuration as rmw_zenoh's session config has it: no multicast scouting (the
    router is the rendezvous), the given endpoints."""
    config = zenoh.Config()
    config.insert_json5("mode", json.dumps(mode))
    config.insert_json5("scouting/multicast/enabled", "false")
    config.insert_json5("connect/endpoints", json.dumps(list(connect)))
    config.insert_json5("listen/endpoints", json.dumps(list(listen)))
    return config


def _clock_of(stamp: Any, floor: datetime | None) -> datetime:
    """The turn's clock: the utterance's stamp (naive, read as the bags read it), never before
    the previous turn's; a zero stamp is now."""
    if stamp.sec == 0 and stamp.nanosec == 0:
        when = datetime.now(UTC).replace(tzinfo=None)
    else:
        when = datetime(1970, 1, 1) + timedelta(seconds=stamp.sec, microseconds=stamp.nanosec // 1000)
    return max(when, floor) if floor is not None else when


_ADULT = {"true": True, "false": False, "unknown": None, "": None}


class Node:
    """The ``arbor`` node: one Zenoh session, one household, one record session."""

    def __init__(
        self,
        profiles: Profiles,
        household: Household,
        household_ref: Any,
        open_store: Callable[[], Store],
        config: NodeConfig,
        *,
        warn: Callable[[str], None] | None = None,
    ) -> None:
        """``open_store`` opens the record; it is called in the worker thread, which alone
        writes it (SQLite connections stay in the thread that made them)."""
        self.profiles = profiles
        self.household = household
        self.household_ref = household_ref
        self.open_store = open_store
        self.config = config
        self.warn = warn or (lambda line: print(f"arbor serve: {line}", file=sys.stderr, flush=True))
        self.store: Store | None = None
        self.manager: DialogueManager | None = None
        self.language: Language | None = None
        self.session_id = ""
        self.dropped: Counter[str] = Counter()
        """Why inputs were dropped -> how many."""
        self.turns = 0
        self._clock: datetime | None = None
        self._sensors: dict[str, tuple[int, Sensors]] = {}
        """Speaker -> (generation, the last reading about them)."""
        self._generation: Counter[str] = Counter()
        """Speaker -> how many readings about them were lost (dropped unread for a flood): a
        reading queued before a lost one is older than what the sensors last said."""
        self._queue: queue.Queue[tuple[str, Any] | None] = queue.Queue(QUEUE_SIZE)
        self._ticks = 0
        self._previous_tree: tuple | None = None
        self._session: zenoh.Session | None = None
        self._publishers: dict[str, tuple[Any, bytes]] = {}
        self._keep: list[Any] = []
        """Liveliness tokens."""
        self._intake: list[Any] = []
        """Subscribers and the queryable."""
        self._sequence: Counter[str] = Counter()
        """Publisher -> its last sequence number (each publisher counts its own, as rmw_zenoh)."""
        self._worker: threading.Thread | None = None
        self._ready = threading.Event()
        self._failed: BaseException | None = None
        self._lock = threading.Lock()

    # --- network -----------------------------------------------------------------------

    def start(self) -> None:
        """Open the record and a session in it, then the Zenoh session; declare every endpoint
        and its liveliness token. Raises what opening the record raised (StoreError)."""
        self._worker = threading.Thread(target=self._work, name="arbor-serve", daemon=True)
        self._worker.start()
        self._ready.wait()
        if self._failed is not None:
            raise self._failed
        c = self.config
        self._session = session = zenoh.open(zenoh_config(c.mode, c.connect, c.listen))
        zid = str(session.zid())
        ns = c.namespace
        token = session.liveliness().declare_token
        self._keep.append(token(wire.liveliness_key(c.domain, zid, 0, ns, NODE_NAME, wire.Entity("NN", 0))))
        eid = 0
        for name in wire.SUBSCRIBED:
            eid += 1
            fq = wire.qualified(ns, name)
            type_name = wire.TOPIC_TYPES[name]
            entity = wire.Entity("MS", eid, fq, type_name)
            wanted = wire.topic_key(c.domain, fq, type_name)
            # Subscribe to the topic under any type, so a wrong type or hash is seen and counted.
            every = f"{c.domain}/{fq.strip('/')}/*/*"
            self._intake.append(session.declare_subscriber(every, self._on_sample(name, type_name, wanted)))
            # The token once the entity exists: whoever sees it can use it.
            self._keep.append(token(wire.liveliness_key(c.domain, zid, 0, ns, NODE_NAME, entity)))
        for name in wire.PUBLISHED:
            eid += 1
            fq = wire.qualified(ns, name)
            type_name = wire.TOPIC_TYPES[name]
            key = wire.liveliness_key(c.domain, zid, 0, ns, NODE_NAME, wire.Entity("MP", eid, fq, type_name))
            publisher = session.declare_publisher(
                wire.topic_key(c.domain, fq, type_name), congestion_control=zenoh.CongestionControl.BLOCK
            )
            self._publishers[name] = (publisher, wire.gid(key))
            self._keep.append(token(key))
        eid += 1
        fq = wire.qualified(ns, wire.SERVICE_DECIDE)
        key = wire.liveliness_key(
            c.domain, zid, 0, ns, NODE_NAME, wire.Entity("SS", eid, fq, wire.DECIDE_TYPE)
        )
        self._intake.append(
            session.declare_queryable(
                wire.topic_key(c.domain, fq, wire.DECIDE_TYPE), self._on_query, complete=True
            )
        )
        self._keep.append(token(key))

    def stop(self) -> None:
        """Stop taking input, answer what is queued, withdraw the tokens, close the session and
        end the record session."""
        for item in self._intake:
            with contextlib.suppress(Exception):
                item.undeclare()
        if self._worker is not None:
            self._queue.put(None)
            self._worker.join(timeout=60)
        for item in reversed(self._keep):
            with contextlib.suppress(Exception):
                item.undeclare()
        for publisher, _ in self._publishers.values():
            with contextlib.suppress(Exception):
                publisher.undeclare()
        if self._session is not None:
            self._session.close()
        if self.dropped:
            self.warn("dropped " + ", ".join(f"{why}: {n}" for why, n in sorted(self.dropped.items())))

    def _drop(self, why: str, detail: str) -> None:
        with self._lock:
            self.dropped[why] += 1
            n = self.dropped[why]
        if n == 1 or n % 1000 == 0:  # counted, not one line per message of a flood
            self.warn(f"dropped ({why}, {n} so far): {detail}")

    def _on_sample(self, name: str, type_name: str, wanted: str) -> Callable[[zenoh.Sample], None]:
        ts = wire.typestore()

        def on_sample(sample: zenoh.Sample) -> None:
            key = str(sample.key_expr)
            if key != wanted:
                self._drop("type", f"{key} is not {wanted}")
                return
            try:
                msg = ts.deserialize_cdr(bytes(sample.payload.to_bytes()), type_name)
            except Exception as exc:  # any failure to read is the sender's, never a turn
                self._drop("cdr", f"{name}: not a {type_name} in CDR ({type(exc).__name__})")
                return
            speaker = str(getattr(msg, "speaker", ""))
            try:
                self._queue.put_nowait((name, (msg, self._generation[speaker])))
            except queue.Full:
                if name == bt.TOPIC_SENSORS:
                    with self._lock:
                        self._generation[speaker] += 1
                self._drop("flood", f"{name}: {QUEUE_SIZE} messages are waiting already")

        return on_sample

    def _publish(self, name: str, msg: Any) -> None:
        publisher, source = self._publishers[name]
        self._sequence[name] += 1
        attachment = wire.encode_attachment(wire.Attachment(self._sequence[name], time.time_ns(), source))
        payload = bytes(wire.typestore().serialize_cdr(msg, wire.TOPIC_TYPES[name]))
        publisher.put(payload, attachment=attachment)

    # --- the worker --------------------------------------------------------------------

    def _warm_up(self) -> None:
        """Throwaway exchanges, not recorded, one down each main path of the dialogue (a grant,
        a question and its answer, a refusal with what would change it, "why?", a stranger),
        so that what the dialogue and the tree load or compute on first use is ready before the
        first person speaks, not during their turn (a first refusal cost ~150 ms, and twenty
        robots starting at once made it a second)."""
        members = sorted(self.household.members, key=lambda m: -(m.age or 0))
        oldest = Sensors(speaker=members[0].id) if members else Sensors()
        youngest = Sensors(speaker=members[-1].id) if members else Sensors()
        now = datetime(2026, 1, 1, 12)
        ts = wire.typestore()
        exchanges = (
            (oldest, ("bring me the scissors", "to cut paper", "thank you", "a glass of water")),
            (youngest, ("get me the kitchen knife", "no", "a beer please", "why?", "never mind")),
            (Sensors(), ("bring me the wine", "why?")),
        )
        for who, texts in exchanges:
            manager = DialogueManager(self.profiles, self.household, language=self.language, memories={})
            for text in texts:
                with contextlib.suppress(Exception):
                    turn = manager.handle(text, who, now)
                    for name, msg in self.turn_messages(0, now, turn, lambda: ""):
                        ts.serialize_cdr(msg, wire.TOPIC_TYPES[name])  # rosbags compiles on first use
        self._ticks, self._previous_tree = 0, None

    def _open(self) -> None:
        # One language for the warm-up and the session: what the warm-up computes on first use
        # is then the session's own (and it is built once, not once a warm-up conversation).
        self.language = Language.load(self.profiles.catalogue)
        self._warm_up()
        # What is loaded by now (the language's word tables, the catalogue, the tree: some
        # 110,000 objects) lives as long as the node; frozen, a full collection no longer
        # walks it (it took ~90 ms, a stall in the middle of someone's turn).
        gc.collect()
        gc.freeze()
        store = self.store = self.open_store()
        store.checkpoint_in_background()  # a checkpoint's flushes never hold up a turn
        self.manager = DialogueManager(
            self.profiles,
            self.household,
            language=self.language,
            memories=store.load_memories(self.household),
        )
        self.session_id = store.start_session(
            self.household,
            self.household_ref,
            datetime.now().replace(microsecond=0),
            app="serve",
            memory=self.manager.snapshot(),
        )

    def _work(self) -> None:
        try:
            self._open()
        except BaseException as exc:
            self._failed = exc
            return
        finally:
            self._ready.set()
        try:
            self._serve()
        finally:
            with contextlib.suppress(StoreError):
                self.store.end_session(self.session_id)
            self.store.close()

    def _serve(self) -> None:
        while (item := self._queue.get()) is not None:
            name, (msg, generation) = item
            try:
                if name == bt.TOPIC_SENSORS:
                    self._on_sensors(msg, generation)
                else:
                    self._on_utterance(msg, generation)
            except Exception as exc:  # fail closed: no reply is better than a wrong one
                self._drop("error", f"{name}: {type(exc).__name__}: {exc}")

    def _speaker(self, word: str) -> str | None:
        if word == UNKNOWN:
            return UNKNOWN
        return word if self.household.member(word) is not None else None

    def _on_sensors(self, msg: Any, generation: int) -> None:
        """Keep the reading for the speaker's next turns; a reading that cannot be used forgets
        the last one (the speaker's state is then not known, not what it was)."""
        speaker = self._speaker(msg.speaker)
        if speaker is None:
            self._drop("speaker", f"sensors about {msg.speaker!r}, who is not in {self.household.name}")
            return
        self._sensors.pop(speaker, None)
        if msg.emotion_known and not (-1 <= msg.valence <= 1 and -1 <= msg.arousal <= 1):
            self._drop("sensors", f"valence and arousal must be in [-1, 1], not {msg.valence}, {msg.arousal}")
            return
        try:
            room = parse_room(msg.room) if msg.room else None
        except InputError as exc:
            self._drop("sensors", str(exc))
            return
        if msg.adult_present not in _ADULT:
            self._drop("sensors", f"adult_present is true, false or unknown, not {msg.adult_present!r}")
            return
        known = bool(msg.emotion_known)
        reading = Sensors(
            speaker=speaker,
            valence=float(msg.valence) if known else None,
            arousal=float(msg.arousal) if known else None,
            room=room,
            adult_present=_ADULT[msg.adult_present],
        )
        self._sensors[speaker] = (generation, reading)

    def sensors_of(self, speaker: str) -> Sensors:
        """The reading a turn of ``speaker`` uses: the last one, unless a later one was lost
        (then nothing is known: the policy's cautious defaults apply)."""
        kept = self._sensors.get(speaker)
        with self._lock:
            current = self._generation[speaker]
        if kept is None or kept[0] != current:
            return Sensors(speaker=speaker)
        return kept[1]

    def _on_utterance(self, msg: Any, generation: int = 0) -> None:
        speaker = self._speaker(msg.speaker)
        if speaker is None:
            self._drop("speaker", f"{msg.speaker!r} is not in {self.household.name} (nor 'unknown')")
            return
        sensors = self.sensors_of(speaker)
        now = _clock_of(msg.stamp, self._clock)
        turn = self.manager.handle(str(msg.text), sensors, now)
        try:
            self.store.record_turn(self.session_id, now, sensors, turn, self.household)
        except StoreError as exc:
            # Nothing is said that the record does not hold.
            self._drop("record", f"the record could not store the turn, so no reply: {exc}")
            return
        self._clock = now
        self.turns += 1
        self._publish_turn(self.turns, now, turn)

    def _chain_hash(self, decision_turn: int) -> str:
        """The record's hash of this turn's decision (the decision message carries it): the
        one the commit just made, else read back from the record."""
        stored = self.store.last_decision
        if decision_turn == self.turns and stored is not None:
            return str(stored["hash"])
        try:
            row = self.store.conn.execute(
                "select d.hash from decisions d join turns t on t.id = d.turn_id "
                "where t.session_id = ? and t.seq = ?",
                [self.session_id, decision_turn],
            ).fetchone()
            if row is not None:
                return str(row[0])
        except (sqlite3.Error, AttributeError):
            pass
        record = self.store.session(self.session_id)
        return next((t.chain_hash or "" for t in record.turns if t.seq == decision_turn), "")

    def _explanation(self, seq: int) -> str | None:
        """The explanation the record just stored for turn ``seq``'s decision (None: make it)."""
        stored = self.store.last_decision if self.store is not None and seq == self.turns else None
        return str(stored["explanation"]) if stored is not None else None

    def _publish_turn(self, seq: int, now: datetime, turn: Turn) -> None:
        """Alert first, then decision and tree, and the reply last: a reply ends its turn."""
        for name, msg in self.turn_messages(seq, now, turn, lambda: self._chain_hash(seq)):
            self._publish(name, msg)

    def turn_messages(
        self, seq: int, now: datetime, turn: Turn, chain_hash: Callable[[], str]
    ) -> list[tuple[str, Any]]:
        """(topic, message) for a recorded turn, in publishing order; the decision and tree
        as the bag writes them (the tree's count is the session's ticks so far)."""
        types = wire.typestore().types
        stamp = bt.stamp(now)
        common = {"stamp": stamp, "session": self.session_id, "turn": seq}
        out: list[tuple[str, Any]] = []
        if turn.alert is not None:
            a = turn.alert
            alert = types[wire.ALERT_TYPE](
                **common,
                speaker=a.speaker,
                reason=str(a.reason),
                contacts=list(a.contacts),
                contact_names=list(a.contact_names),
                words=a.words,
                help_line=a.help_line,
            )
            out.append((wire.TOPIC_ALERT, alert))
        d = turn.decision if turn.kind in ("request", "answer") else None
        if d is not None:
            decision = types[bt.DECISION_TYPE](
                **common, **decision_fields(d, turn.reply, chain_hash(), self._explanation(seq))
            )
            out.append((bt.TOPIC_DECISION, decision))
            nodes = tree_nodes(self.session_id, d)
            signature = tree_signature(nodes)
            self._ticks += 1
            tree = bt.behaviour_tree_msg(
                nodes, stamp=stamp, changed=signature != self._previous_tree, count=self._ticks
            )
            self._previous_tree = signature
            out.append((bt.TOPIC_TREE, tree))
        reading = utterance_fields(turn.understanding)  # how the words it answers were read
        out.append(
            (
                wire.TOPIC_REPLY,
                types[bt.UTTERANCE_TYPE](**common, speaker="robot", text=turn.reply, **reading),
            )
        )
        return out

    # --- the service -------------------------------------------------------------------

    def _on_query(self, query: zenoh.Query) -> None:
        ts = wire.typestore()
        request_att = wire.decode_attachment(
            bytes(query.attachment.to_bytes()) if query.attachment is not None else None
        )
        response = self.decide(query.payload.to_bytes() if query.payload is not None else b"")
        att = wire.Attachment(
            request_att.sequence_number if request_att else 0,
            time.time_ns(),
            request_att.source_gid if request_att else bytes(16),
        )
        query.reply(
            query.key_expr,
            bytes(ts.serialize_cdr(response, wire.DECIDE_RESPONSE)),
            attachment=wire.encode_attachment(att),
        )

    def decide(self, payload: bytes) -> Any:
        """A what-if for a ``Decide_Request`` in CDR: the response, an error never a grant."""
        ts = wire.typestore()
        response = ts.types[wire.DECIDE_RESPONSE]
        try:
            req = ts.deserialize_cdr(bytes(payload), wire.DECIDE_REQUEST)
        except Exception as exc:
            self._drop("cdr", f"/arbor/decide: not a Decide request in CDR ({type(exc).__name__})")
            return response(verdict="", policy="", question="", explanation="", error="not a Decide request")
        try:
            d = what_if(
                self.profiles,
                req.object,
                household=self.household_ref,
                speaker=req.speaker or UNKNOWN,
                emotion=req.emotion or None,
                room=req.room or None,
                adult_present=_ADULT.get(req.adult_present),
                use=req.use or None,
            )
        except Exception as exc:  # an unknown object or speaker is an answer, not a grant
            return response(verdict="", policy="", question="", explanation="", error=str(exc))
        return response(
            verdict=d.verdict.value,
            policy=d.policy or "",
            question=d.asks or "",
            explanation=reviewer_explanation(d),
            error="",
        )


__all__ = ["NODE_NAME", "QUEUE_SIZE", "Node", "NodeConfig", "zenoh_config"]
