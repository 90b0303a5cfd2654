"""The durable session record: one SQLite file (sqlite-utils, WAL mode).

Every user turn is stored with its clock, sensor readings, reply and decision (full trace) in
one transaction that commits before the reply is shown. Decisions form a hash chain: each row
holds the hash of its content and of the previous row, and the chain head is kept in
``arbor_meta``, so ``verify()`` finds any changed, removed or re-ordered row. The cool-down
memory is stored per household and survives restarts. Files are readable by their owner only.

Example::

    >>> store = Store.open(tmp_dir)                                   # doctest: +SKIP
    >>> sid = store.start_session("demo", household, clock, app="chat")  # doctest: +SKIP
    >>> store.record_turn(sid, clock, sensors, turn)                  # doctest: +SKIP
"""

from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import uuid
from dataclasses import asdict, dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

import sqlite_utils

from dialogue.turn import Sensors, Turn
from policy.decision import Decision
from policy.explain import reviewer_explanation
from policy.household import Household
from policy.memory import CooldownState

SCHEMA_VERSION = 1
APP_ID = "arbor-session-record"
DB_NAME = "arbor.db"
GENESIS = "0" * 64


class StoreError(Exception):
    """The session record cannot be used as asked; the message says why (CLI exit 2)."""


def default_data_dir() -> Path:
    """platformdirs' user data dir for Arbor (``ARBOR_DATA`` overrides it)."""
    env = os.environ.get("ARBOR_DATA")
    if env:
        return Path(env)
    from platformdirs import user_data_dir

    return Path(user_data_dir("arbor", appauthor=False))


def _canonical(data: Any) -> str:
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def chain_hash(prev_hash: str, content: dict[str, Any]) -> str:
    """sha256 over the previous hash and the row's canonical content."""
    return hashlib.sha256((prev_hash + _canonical(content)).encode()).hexdigest()


@dataclass(frozen=True)
class SessionSummary:
    """One row of ``arbor sessions``."""

    id: str
    household: str
    started_at: str
    clock_start: str
    turns: int
    grants: int
    denials: int
    asks: int
    ended_at: str | None
    app: str


@dataclass(frozen=True)
class TurnRecord:
    """A stored user turn with its decision (if any)."""

    id: int
    seq: int
    clock: datetime
    speaker: str
    text: str
    sensors: Sensors
    reply: str
    kind: str
    object: str | None
    decision: Decision | None
    chain_hash: str | None


@dataclass(frozen=True)
class SessionRecord:
    """A whole stored session."""

    id: str
    household: str
    household_ref: Any
    app: str
    started_at: str
    ended_at: str | None
    clock_start: datetime
    memory_at_start: dict[str, CooldownState]
    turns: tuple[TurnRecord, ...] = field(default_factory=tuple)


@dataclass(frozen=True)
class AuditProblem:
    """One problem the chain check found."""

    decision_id: int | None
    problem: str


@dataclass(frozen=True)
class AuditReport:
    """The result of ``verify()``."""

    checked: int
    problems: tuple[AuditProblem, ...]

    @property
    def ok(self) -> bool:
        """No problem found."""
        return not self.problems


def _sensors_dict(s: Sensors) -> dict[str, Any]:
    return asdict(s)


def _sensors_from(data: dict[str, Any]) -> Sensors:
    return Sensors(**{k: data.get(k) for k in Sensors.__dataclass_fields__ if k in data})


class Store:
    """The session record in one SQLite file."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.db = self._connect()

    @classmethod
    def open(cls, data_dir: str | Path | None = None) -> Store:
        """The store in ``data_dir`` (created owner-only if missing)."""
        directory = Path(data_dir) if data_dir else default_data_dir()
        if directory.exists() and not directory.is_dir():
            raise StoreError(f"{directory} is not a directory")
        try:
            directory.mkdir(parents=True, exist_ok=True, mode=0o700)
        except OSError as exc:
            raise StoreError(f"cannot create the data directory {directory}: {exc.strerror}") from exc
        return cls(directory / DB_NAME)

    def _connect(self) -> sqlite_utils.Database:
        # Private household data: everything this process creates is owner-only.
        os.umask(os.umask(0) | 0o077)
        existed = self.path.exists()
        if existed and self.path.is_dir():
            raise StoreError(f"{self.path} is a directory, not an Arbor database")
        if not existed:
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600)
                os.close(fd)
            except OSError as exc:
                raise StoreError(f"cannot create {self.path}: {exc.strerror}") from exc
        try:
            conn = sqlite3.connect(str(self.path), timeout=10)
            db = sqlite_utils.Database(conn)
            tables = set(db.table_names())
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"{self.path} is not an Arbor database (damaged or not SQLite: {exc})") from exc
        if existed and tables and "arbor_meta" not in tables:
            raise StoreError(f"{self.path} is an SQLite database of another program; Arbor leaves it alone")
        if "arbor_meta" in tables:
            try:
                row = db.execute("select value from arbor_meta where key = 'app'").fetchone()
                check = db.execute("PRAGMA quick_check").fetchone()
            except sqlite3.DatabaseError as exc:
                raise StoreError(f"{self.path} is damaged ({exc}); Arbor leaves it as it is") from exc
            if not row or row[0] != APP_ID:
                raise StoreError(f"{self.path} is not an Arbor session record")
            if not check or check[0] != "ok":
                raise StoreError(
                    f"{self.path} is damaged (quick_check: {check and check[0]}); Arbor leaves it as it is"
                )
        try:
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=FULL")
            db.execute("PRAGMA foreign_keys=ON")
            if "arbor_meta" not in tables:
                self._create_schema(db)
        except sqlite3.DatabaseError as exc:
            raise StoreError(_db_message(self.path, exc)) from exc
        return db

    def _create_schema(self, db: sqlite_utils.Database) -> None:
        with db.atomic():
            db["arbor_meta"].create({"key": str, "value": str}, pk="key")
            db["arbor_meta"].insert_all(
                [
                    {"key": "app", "value": APP_ID},
                    {"key": "schema_version", "value": str(SCHEMA_VERSION)},
                    {"key": "chain_head", "value": GENESIS},
                    {"key": "chain_length", "value": "0"},
                ]
            )
            db["sessions"].create(
                {
                    "id": str,
                    "household": str,
                    "household_ref": str,
                    "app": str,
                    "started_at": str,
                    "ended_at": str,
                    "clock_start": str,
                    "memory_at_start": str,
                },
                pk="id",
            )
            db["turns"].create(
                {
                    "id": int,
                    "session_id": str,
                    "seq": int,
                    "clock": str,
                    "speaker": str,
                    "text": str,
                    "sensors": str,
                    "reply": str,
                    "kind": str,
                    "object": str,
                    "created_at": str,
                },
                pk="id",
                foreign_keys=[("session_id", "sessions", "id")],
                not_null={"session_id", "seq", "clock", "text", "reply", "kind"},
            )
            db["turns"].create_index(["session_id", "seq"], unique=True)
            db["decisions"].create(
                {
                    "id": int,
                    "chain_seq": int,
                    "session_id": str,
                    "turn_id": int,
                    "verdict": str,
                    "object": str,
                    "requester": str,
                    "grp": str,
                    "zone": str,
                    "policy": str,
                    "asks": str,
                    "allowed_groups": str,
                    "reply": str,
                    "explanation": str,
                    "trace": str,
                    "prev_hash": str,
                    "hash": str,
                },
                pk="id",
                foreign_keys=[("session_id", "sessions", "id"), ("turn_id", "turns", "id")],
            )
            db["decisions"].create_index(["chain_seq"], unique=True)
            db["memory"].create(
                {"household": str, "requester": str, "state": str, "updated_at": str},
                pk=("household", "requester"),
            )

    def close(self) -> None:
        """Close the connection (checkpoints the WAL)."""
        self.db.close()

    # --- writing -----------------------------------------------------------------------

    def _write(self, fn):
        try:
            with self.db.atomic():
                return fn()
        except sqlite3.DatabaseError as exc:
            raise StoreError(_db_message(self.path, exc)) from exc

    def start_session(
        self,
        household: Household,
        household_ref: Any,
        clock: datetime,
        *,
        app: str = "chat",
        memory: dict[str, CooldownState] | None = None,
    ) -> str:
        """A new session; returns its id. ``memory`` is the memory as the session starts."""
        sid = datetime.now().strftime("%Y%m%d-%H%M%S-") + uuid.uuid4().hex[:6]
        row = {
            "id": sid,
            "household": household.name,
            "household_ref": json.dumps(household_ref),
            "app": app,
            "started_at": datetime.now().isoformat(timespec="seconds"),
            "ended_at": None,
            "clock_start": clock.isoformat(),
            "memory_at_start": json.dumps({k: v.to_dict() for k, v in (memory or {}).items()}),
        }
        self._write(lambda: self.db["sessions"].insert(row))
        return sid

    def end_session(self, session_id: str) -> None:
        """Mark a session ended (wall clock)."""
        self._write(
            lambda: self.db["sessions"].update(
                session_id, {"ended_at": datetime.now().isoformat(timespec="seconds")}
            )
        )

    def record_turn(
        self,
        session_id: str,
        clock: datetime,
        sensors: Sensors,
        turn: Turn,
        household: Household | None = None,
    ) -> int:
        """Store one user turn, its decision (chained) and memory changes, atomically."""

        def write() -> int:
            db = self.db
            seq = db.execute(
                "select coalesce(max(seq), 0) + 1 from turns where session_id = ?", [session_id]
            ).fetchone()[0]
            turn_id = (
                db["turns"]
                .insert(
                    {
                        "session_id": session_id,
                        "seq": seq,
                        "clock": clock.isoformat(),
                        "speaker": sensors.speaker,
                        "text": turn.text,
                        "sensors": json.dumps(_sensors_dict(sensors)),
                        "reply": turn.reply,
                        "kind": turn.kind,
                        "object": turn.object,
                        "created_at": datetime.now().isoformat(timespec="milliseconds"),
                    }
                )
                .last_pk
            )
            d = turn.decision if turn.kind in ("request", "answer") else None
            if d is not None:
                self._append_decision(session_id, turn_id, d, turn.reply)
            if household is not None:
                for requester, state in turn.memory_changed.items():
                    db["memory"].upsert(
                        {
                            "household": household.name,
                            "requester": requester,
                            "state": json.dumps(state.to_dict()),
                            "updated_at": clock.isoformat(),
                        },
                        pk=("household", "requester"),
                    )
            return int(turn_id)

        return self._write(write)

    def _append_decision(self, session_id: str, turn_id: int, d: Decision, reply: str) -> None:
        db = self.db
        head = db.execute("select value from arbor_meta where key = 'chain_head'").fetchone()[0]
        length = int(db.execute("select value from arbor_meta where key = 'chain_length'").fetchone()[0])
        content = {
            "chain_seq": length + 1,
            "session_id": session_id,
            "turn_id": turn_id,
            "verdict": d.verdict.value,
            "object": d.object,
            "requester": d.requester,
            "grp": d.group,
            "zone": d.zone,
            "policy": d.policy,
            "asks": d.asks,
            "allowed_groups": json.dumps(list(d.allowed_groups)),
            "reply": reply,
            "explanation": reviewer_explanation(d),
            "trace": _canonical(d.to_dict()),
        }
        digest = chain_hash(head, content)
        db["decisions"].insert({**content, "prev_hash": head, "hash": digest})
        db.execute("update arbor_meta set value = ? where key = 'chain_head'", [digest])
        db.execute("update arbor_meta set value = ? where key = 'chain_length'", [str(length + 1)])

    # --- reading -----------------------------------------------------------------------

    def load_memories(self, household: Household) -> dict[str, CooldownState]:
        """The household's stored cool-down memory, by requester."""
        rows = self.db.execute(
            "select requester, state from memory where household = ?", [household.name]
        ).fetchall()
        return {r: CooldownState.from_dict(json.loads(s)) for r, s in rows}

    def sessions(self) -> list[SessionSummary]:
        """Every session, oldest first, with counts."""
        rows = self.db.execute(
            """
            select s.id, s.household, s.started_at, s.clock_start, s.ended_at, s.app,
              (select count(*) from turns t where t.session_id = s.id),
              (select count(*) from decisions d where d.session_id = s.id and d.verdict = 'grant'),
              (select count(*) from decisions d where d.session_id = s.id and d.verdict = 'deny'),
              (select count(*) from decisions d where d.session_id = s.id and d.verdict = 'ask')
            from sessions s order by s.rowid
            """
        ).fetchall()
        return [SessionSummary(r[0], r[1], r[2], r[3], r[6], r[7], r[8], r[9], r[4], r[5]) for r in rows]

    def resolve(self, ref: str) -> str:
        """A session id from an id, a unique id prefix, or 'last'."""
        if ref == "last":
            row = self.db.execute("select id from sessions order by rowid desc limit 1").fetchone()
            if row is None:
                raise StoreError("there are no sessions yet")
            return row[0]
        rows = self.db.execute("select id from sessions where id like ? || '%'", [ref]).fetchall()
        if len(rows) == 1:
            return rows[0][0]
        if not rows:
            raise StoreError(f"no session '{ref}' (see `arbor sessions`)")
        raise StoreError(f"'{ref}' matches {len(rows)} sessions; give more of the id")

    def session(self, ref: str) -> SessionRecord:
        """A whole session with its turns and decisions."""
        sid = self.resolve(ref)
        s = self.db["sessions"].get(sid)
        turns = []
        for row in self.db.execute(
            """
            select t.id, t.seq, t.clock, t.speaker, t.text, t.sensors, t.reply, t.kind, t.object,
                   d.trace, d.hash
            from turns t left join decisions d on d.turn_id = t.id
            where t.session_id = ? order by t.seq
            """,
            [sid],
        ).fetchall():
            decision = Decision.from_dict(json.loads(row[9])) if row[9] else None
            turns.append(
                TurnRecord(
                    id=row[0],
                    seq=row[1],
                    clock=datetime.fromisoformat(row[2]),
                    speaker=row[3],
                    text=row[4],
                    sensors=_sensors_from(json.loads(row[5])),
                    reply=row[6],
                    kind=row[7],
                    object=row[8],
                    decision=decision,
                    chain_hash=row[10],
                )
            )
        memory = {k: CooldownState.from_dict(v) for k, v in json.loads(s["memory_at_start"] or "{}").items()}
        return SessionRecord(
            id=sid,
            household=s["household"],
            household_ref=json.loads(s["household_ref"]),
            app=s["app"],
            started_at=s["started_at"],
            ended_at=s["ended_at"],
            clock_start=datetime.fromisoformat(s["clock_start"]),
            memory_at_start=memory,
            turns=tuple(turns),
        )

    # --- audit -------------------------------------------------------------------------

    def verify(self) -> AuditReport:
        """Walk the decision chain; report changed, removed or re-ordered rows."""
        problems: list[AuditProblem] = []
        prev = GENESIS
        expected_seq = 1
        count = 0
        columns = [
            "chain_seq",
            "session_id",
            "turn_id",
            "verdict",
            "object",
            "requester",
            "grp",
            "zone",
            "policy",
            "asks",
            "allowed_groups",
            "reply",
            "explanation",
            "trace",
        ]
        for row in self.db.execute(
            f"select id, {', '.join(columns)}, prev_hash, hash from decisions order by id"
        ).fetchall():
            count += 1
            row_id = row[0]
            content = dict(zip(columns, row[1:-2], strict=True))
            prev_hash, digest = row[-2], row[-1]
            if content["chain_seq"] != expected_seq:
                kind = (
                    "removed before it" if content["chain_seq"] > expected_seq else "re-ordered or duplicated"
                )
                problems.append(
                    AuditProblem(
                        row_id, f"chain position {content['chain_seq']} where {expected_seq} was due ({kind})"
                    )
                )
            if prev_hash != prev:
                problems.append(
                    AuditProblem(
                        row_id, "does not follow the row before it (a row was removed or re-ordered)"
                    )
                )
            if chain_hash(prev_hash, content) != digest:
                problems.append(AuditProblem(row_id, "its content was changed after it was recorded"))
            prev = digest
            expected_seq = (content["chain_seq"] or expected_seq) + 1
        head = self.db.execute("select value from arbor_meta where key = 'chain_head'").fetchone()
        length = self.db.execute("select value from arbor_meta where key = 'chain_length'").fetchone()
        if head is None or head[0] != prev:
            problems.append(
                AuditProblem(None, "the last decisions of the chain are missing (the chain head differs)")
            )
        if length is None or int(length[0]) != count:
            problems.append(
                AuditProblem(
                    None, f"the record holds {count} decisions but the chain counted {length and length[0]}"
                )
            )
        return AuditReport(count, tuple(problems))


def _db_message(path: Path, exc: sqlite3.DatabaseError) -> str:
    text = str(exc)
    if "full" in text:
        return f"the disk holding {path} is full; nothing was written, and what was recorded before is intact"
    if "readonly" in text or "read-only" in text:
        return f"{path} is read-only; nothing was written"
    if "locked" in text:
        return f"{path} is locked by another Arbor process; try again"
    if "not a database" in text or "malformed" in text:
        return f"{path} is damaged or not an Arbor database ({text})"
    return f"{path}: {text}"
