"""The durable session record: one SQLite file (WAL mode), read and written with ``sqlite3``.

Every user turn is stored with its clock, sensor readings, reply, cool-down changes and
decision (full trace) in one transaction that commits before the reply is shown (plain
prepared statements, about ten a turn; ``synchronous=FULL`` unless ``ARBOR_SYNC=normal``:
see :meth:`Store.__init__` for what each survives). Everything a
decision depends on is in one hash chain (table ``chain``): session starts, turns, decisions,
session ends, admin attempts and memory rows; each entry holds the hash of its row's content
and of the entry before, so ``verify()`` finds any changed, removed, added or re-ordered row.
The chain head is kept in ``arbor_meta`` and, outside the database, in the head file
``arbor.head`` (written with every commit) and in every bag, export and report, so a record
cut short is found too.

The cool-down memory is derived from the chain (the turns' changes, then memory rows); the
``memory`` table is a cache of it, checked at every chat start (:meth:`Store.check_memory`):
where the two disagree the stricter holds and a chained memory row records it. Files are
readable by their owner only. Schema 2; a record of schema 1 is refused with a message.

Everything goes through the standard ``sqlite3`` connection :attr:`Store.conn`;
:attr:`Store.db`, the sqlite-utils view of the same connection, is made only to create a new
record's schema, because sqlite-utils imports numpy whenever numpy is installed, and neither a
command that only reads nor the commit path should pay for it.

This module is the record's door and its commit path: :class:`Store` opens a record (made,
checked and brought up to date by :mod:`~assistant.record.schema`) and writes every row and
its chain entry (:mod:`~assistant.record.chain`) under the writer's lock
(:mod:`~assistant.record.lock`). Its reads are those of :mod:`~assistant.record.sessions`
(sessions and turns), :mod:`~assistant.record.memory` (the cool-down memory),
:mod:`~assistant.record.admin` (the admin lock) and :mod:`~assistant.record.audit`
(``verify()``); a record set aside is :mod:`~assistant.record.aside`'s, and the errors all
raise are :mod:`~assistant.record.errors`'.

Example::

    >>> store = Store.open(tmp_dir)                                   # doctest: +SKIP
    >>> sid = store.start_session("demo", household, clock, app="chat")  # doctest: +SKIP
    >>> store.record_turn(sid, clock, sensors, turn)                  # doctest: +SKIP
"""

from __future__ import annotations

import contextlib
import json
import os
import sqlite3
import time
import uuid
from dataclasses import asdict
from datetime import datetime
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dialogue.help import HelpAlert
from dialogue.turn import Sensors, Turn
from policy.decision import Decision
from policy.explain import reviewer_explanation
from policy.household import Household
from policy.memory import CooldownState

from .admin import admin_lock_end
from .audit import AuditReport, verify_file, verify_record
from .chain import CHAINED, canonical, chain_hash, format_head, read_head, row_digest
from .checkpoint import BACKSTOP_PAGES, Checkpointer
from .errors import RecordMissing, StoreError, db_message
from .headfile import HeadFile
from .lock import WriteLock
from .memory import MemoryCheck, compare_memories, derive_memories, read_cached_memories, reconcile
from .schema import (
    APP_ID,
    DB_NAME,
    HEAD_NAME,
    add_later_columns,
    check_record,
    create_alerts,
    create_schema,
    table_names,
)
from .sessions import (
    SessionRecord,
    SessionSummary,
    latest_clock,
    list_sessions,
    load_session,
    resolve_session,
)

if TYPE_CHECKING:
    import sqlite_utils

SYNC_MODES = ("normal", "full")
"""``ARBOR_SYNC``: ``full`` (the default: the record is durable, as the architecture asks)
survives an OS crash or a power cut too, flushing to the disk with every commit; ``normal``
survives the process being killed at any moment, and is faster (see :meth:`Store.__init__`)."""


def default_data_dir() -> Path:
    """platformdirs' user data dir for Arbor (``ARBOR_DATA`` overrides it)."""
    env = os.environ.get("ARBOR_DATA")
    if env:
        return Path(env)
    from platformdirs import user_data_dir

    return Path(user_data_dir("arbor", appauthor=False))


def _sensors_dict(s: Sensors) -> dict[str, Any]:
    return asdict(s)


_WAL_TRIES = 100
"""How often switching a new record into WAL is tried while another process reads it (each
wait 20 ms: two seconds in all)."""


def _into_wal(db: sqlite3.Connection) -> None:
    """``PRAGMA journal_mode=WAL`` on a new record, tried again while another connection's read
    holds the file (the switch takes no notice of the busy timeout)."""
    for attempt in range(_WAL_TRIES):
        try:
            db.execute("PRAGMA journal_mode=WAL")
            return
        except sqlite3.OperationalError as exc:
            if "locked" not in str(exc) or attempt == _WAL_TRIES - 1:
                raise
            time.sleep(0.02)


class Store:
    """The session record in one SQLite file, its chain head also in ``arbor.head`` beside it."""

    def __init__(self, path: str | Path, *, create: bool = True, sync: str | None = None) -> None:
        """``sync``: ``normal`` or ``full`` (default: ``ARBOR_SYNC``, else ``full``).

        ``normal``: SQLite's ``synchronous=NORMAL`` in WAL mode, and the head file is not
        flushed: every commit is in the operating system's hands before the reply goes out,
        so killing the process at any moment loses nothing; an OS crash or a power cut can
        lose the last commits (those since the last WAL checkpoint). ``full``: every commit
        and the head file written before it are flushed to the disk (``synchronous=FULL``,
        ``fdatasync``) and survive a power cut too."""
        self.path = Path(path)
        self.head_path = self.path.with_name(HEAD_NAME)
        self.sync = sync or os.environ.get("ARBOR_SYNC") or "full"
        if self.sync not in SYNC_MODES:
            raise StoreError(f"ARBOR_SYNC is one of {', '.join(SYNC_MODES)}, not {self.sync!r}")
        self._households: dict[str, str] = {}
        self._head: tuple[int, str] | None = None
        """The chain head inside a write's transaction (read once at its start)."""
        self._head_file = HeadFile(self.head_path)
        self.last_decision: dict[str, Any] | None = None
        """The decision row the last :meth:`record_turn` stored, with its chain ``hash`` (None:
        the turn had no decision), so a caller need not read it back or compute it again."""
        self._lock = WriteLock(self.path)
        self._checkpointer: Checkpointer | None = None
        self.conn = self._connect(create)
        """The connection every read goes through (standard ``sqlite3``)."""

    @cached_property
    def db(self) -> sqlite_utils.Database:
        """The sqlite-utils view of :attr:`conn`, for writing and the schema (made on first use:
        importing sqlite-utils imports numpy, which no reading command needs)."""
        import sqlite_utils

        return sqlite_utils.Database(self.conn)

    @classmethod
    def open(cls, data_dir: str | Path | None = None, *, create: bool = True) -> Store:
        """The store in ``data_dir``; created owner-only if missing, unless ``create`` is False
        (read-only commands: then a missing record is :class:`RecordMissing` and nothing is made)."""
        directory = Path(data_dir) if data_dir else default_data_dir()
        if directory.exists() and not directory.is_dir():
            raise StoreError(f"{directory} is not a directory")
        if not create:
            if not (directory / DB_NAME).is_file():
                raise RecordMissing(
                    f"there is no session record in {directory} (no {DB_NAME}); nothing was created"
                )
            return cls(directory / DB_NAME, create=False)
        try:
            directory.mkdir(parents=True, exist_ok=True, mode=0o700)
        except OSError as exc:
            raise StoreError(f"cannot create the data directory {directory}: {exc.strerror}") from exc
        return cls(directory / DB_NAME)

    def _connect(self, create: bool) -> sqlite3.Connection:
        # Private household data: everything this process creates is owner-only.
        os.umask(os.umask(0) | 0o077)
        existed = self.path.exists()
        if existed and self.path.is_dir():
            raise StoreError(f"{self.path} is a directory, not an Arbor database")
        if not existed:
            if not create:
                raise RecordMissing(f"there is no session record {self.path}; nothing was created")
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600)
                os.close(fd)
            except FileExistsError:
                pass  # another process created it a moment ago; its schema is made under the lock
            except OSError as exc:
                raise StoreError(f"cannot create {self.path}: {exc.strerror}") from exc
        try:
            # Statements are prepared once and kept (the write path runs a dozen a turn).
            db = self.conn = sqlite3.connect(str(self.path), timeout=10, cached_statements=256)
            tables = table_names(db)
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"{self.path} is not an Arbor database (damaged or not SQLite: {exc})") from exc
        if existed and tables and "arbor_meta" not in tables:
            raise StoreError(f"{self.path} is an SQLite database of another program; Arbor leaves it alone")
        if not tables and not create:
            raise RecordMissing(f"{self.path} is empty: it is not an Arbor session record")
        if "arbor_meta" in tables:
            check_record(db, self.path)
        try:
            if "arbor_meta" in tables:
                db.execute("PRAGMA journal_mode=WAL")  # a record is WAL already: a read
            db.execute(f"PRAGMA synchronous={self.sync.upper()}")
            db.execute("PRAGMA foreign_keys=ON")
            if "arbor_meta" not in tables:
                with self._lock.held():  # two processes starting on a new record make it once
                    # Into WAL under the lock: switching needs the file to itself, and SQLite
                    # does not wait for that ("database is locked" while the other process
                    # reads the new file's tables).
                    _into_wal(db)
                    if "arbor_meta" not in table_names(db):
                        create_schema(self.db)
            elif "alerts" not in tables and create:
                with self._lock.held():  # a schema-2 record made before alerts were kept: add the table
                    if "alerts" not in table_names(db):
                        with self.db.atomic():
                            create_alerts(self.db)
            if "turns" in tables and create:
                add_later_columns(db, self._lock)
        except sqlite3.DatabaseError as exc:
            raise StoreError(db_message(self.path, exc)) from exc
        return db

    def checkpoint_in_background(self) -> None:
        """Checkpoint the WAL from a thread from now on, not in the commit that fills it
        (:mod:`assistant.record.checkpoint`; ``arbor serve`` does this)."""
        if self._checkpointer is None:
            self.conn.execute(f"PRAGMA wal_autocheckpoint = {BACKSTOP_PAGES}")
            self._checkpointer = Checkpointer(self.path, self.sync).start()

    def close(self) -> None:
        """Close the connection (checkpoints the WAL) and the head file."""
        if self._checkpointer is not None:
            self._checkpointer.stop()
            self._checkpointer = None
        self.conn.close()
        self._head_file.close()
        self._lock.close()

    # --- the chain ---------------------------------------------------------------------

    def head(self) -> tuple[int, str]:
        """The chain's length and head hash as the database holds them."""
        return read_head(self.conn)

    def head_token(self) -> str:
        """The head as published in bags, exports and reports: ``L:hash``."""
        return format_head(self.head())

    def _chain(self, kind: str, content: dict[str, Any]) -> str:
        """Append the chain entry of a row just written (inside the write's transaction, which
        read the head once: :attr:`_head` follows the entries appended since)."""
        length, head = self._head
        seq = length + 1
        _, columns = CHAINED[kind]
        ref = str(content["id"])
        entry = {
            "seq": seq,
            "kind": kind,
            "ref": ref,
            "digest": row_digest({c: content.get(c) for c in columns}),
        }
        digest = chain_hash(head, entry)
        self.conn.execute(
            "insert into chain (seq, kind, ref, digest, prev_hash, hash) values (?, ?, ?, ?, ?, ?)",
            [seq, kind, ref, entry["digest"], head, digest],
        )
        self._head = (seq, digest)
        return digest

    def _write_head(self, head: tuple[int, str], pending_from: tuple[int, str] | None = None) -> None:
        """The head file: the head, and while a commit is under way the head it replaces.

        With ``sync`` full, the file written before the commit is flushed (it must be on disk
        before the commit is); the one after it is not: should a power cut lose it, the
        flushed one still names this head, as the pending one."""
        data: dict[str, Any] = {"app": APP_ID, "length": head[0], "head": head[1]}
        if pending_from is not None:
            data["pending_from"] = {"length": pending_from[0], "head": pending_from[1]}
        self._head_file.write(data, sync=pending_from is not None and self.sync == "full")

    def _write(self, fn):
        """Run ``fn`` in one transaction; chained writes publish the head file around the commit.

        Before the commit the file names the new head and the one it replaces (a crash then
        leaves either, both are whole records); after it, the new head alone. Writers of other
        processes wait (``BEGIN IMMEDIATE``, and a lock file held until the head file is
        written), so the chain never forks and the head file never goes back."""
        conn = self.conn
        try:
            with self._lock.held():
                conn.execute("BEGIN IMMEDIATE")
                try:
                    before = self._head = self.head()
                    result = fn()
                    after = self._head
                    if after != before:
                        conn.execute(
                            "update arbor_meta set value = case key when 'chain_head' then ? else ? end "
                            "where key in ('chain_head', 'chain_length')",
                            [after[1], str(after[0])],
                        )
                        self._write_head(after, pending_from=before)
                    conn.execute("COMMIT")
                except BaseException:
                    if conn.in_transaction:
                        conn.execute("ROLLBACK")
                    raise
                finally:
                    self._head = None
                if after != before:
                    with contextlib.suppress(OSError):  # the file still names this head (as the pending one)
                        self._write_head(after)
                if self._checkpointer is not None:
                    self._checkpointer.committed()
        except sqlite3.DatabaseError as exc:
            raise StoreError(db_message(self.path, exc)) from exc
        except OSError as exc:
            raise StoreError(
                f"could not write the head file {self.head_path}: {exc.strerror or exc}; nothing was recorded"
            ) from exc
        return result

    def _insert(self, kind: str, row: dict[str, Any]) -> dict[str, Any]:
        """Insert a chained row (its values as stored: text, numbers, None) and chain it."""
        table, _ = CHAINED[kind]
        names = [*row, "chain_seq"]
        cursor = self.conn.execute(
            f"insert into {table} ({', '.join(names)}) values ({', '.join('?' * len(names))})",
            [*row.values(), self._head[0] + 1],
        )
        content = {**row, "id": row.get("id", cursor.lastrowid)}
        content["hash"] = self._chain(kind, content)
        return content

    # --- writing -----------------------------------------------------------------------

    def start_session(
        self,
        household: Household,
        household_ref: Any,
        clock: datetime,
        *,
        app: str = "chat",
        memory: dict[str, CooldownState] | None = None,
    ) -> str:
        """A new session (a chained row); returns its id. ``memory`` is the memory as it starts."""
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
        self._write(lambda: self._insert("session", row))
        self._households[sid] = household.name
        return sid

    def _event(self, kind: str, household: str | None, body: dict[str, Any], session_id: str | None = None):
        row = {
            "kind": kind,
            "at": datetime.now().isoformat(timespec="milliseconds"),
            "household": household,
            "session_id": session_id,
            "body": canonical(body),
        }
        return self._insert("event", row)

    def end_session(self, session_id: str) -> None:
        """Mark a session ended (wall clock; a chained event)."""
        ended = datetime.now().isoformat(timespec="seconds")

        def write() -> None:
            self.conn.execute("update sessions set ended_at = ? where id = ?", [ended, session_id])
            self._event("session_end", self._household_of(session_id), {"ended_at": ended}, session_id)

        self._write(write)

    def _household_of(self, session_id: str) -> str:
        name = self._households.get(session_id)
        if name is None:
            row = self.conn.execute("select household from sessions where id = ?", [session_id]).fetchone()
            if row is None:
                raise StoreError(f"no session '{session_id}' in {self.path}")
            name = self._households[session_id] = row[0]
        return name

    def _cache(self, household: str, states: dict[str, CooldownState], clock: str) -> None:
        for requester, state in states.items():
            self.conn.execute(
                "insert into memory (household, requester, state, updated_at) values (?, ?, ?, ?) "
                "on conflict (household, requester) do update set state = excluded.state, "
                "updated_at = excluded.updated_at",
                [household, requester, json.dumps(state.to_dict()), clock],
            )

    def record_turn(
        self,
        session_id: str,
        clock: datetime,
        sensors: Sensors,
        turn: Turn,
        household: Household | None = None,
    ) -> int:
        """Store one user turn, its decision and memory changes (all chained), in one transaction.

        ``household`` is accepted for callers of the first schema; the session names it."""

        def write() -> int:
            name = self._household_of(session_id)
            seq = self.conn.execute(
                "select coalesce(max(seq), 0) + 1 from turns where session_id = ?", [session_id]
            ).fetchone()[0]
            changed = {k: v.to_dict() for k, v in turn.memory_changed.items()}
            row = self._insert(
                "turn",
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
                    "memory_changed": canonical(changed) if changed else None,
                    "created_at": datetime.now().isoformat(timespec="milliseconds"),
                    "understanding": canonical(u.to_dict()) if (u := turn.understanding) else None,
                },
            )
            d = turn.decision if turn.kind in ("request", "answer") else None
            self.last_decision = None
            if d is not None:
                self.last_decision = self._append_decision(session_id, row["id"], d, turn.reply)
            if turn.alert is not None:
                self._append_alert(session_id, int(row["id"]), clock, turn.alert)
            self._cache(name, turn.memory_changed, clock.isoformat())
            return int(row["id"])

        return self._write(write)

    def _append_decision(self, session_id: str, turn_id: int, d: Decision, reply: str) -> dict[str, Any]:
        content = {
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
            "trace": canonical(d.to_dict()),
        }
        row = self._insert("decision", content)
        self.conn.execute("update decisions set hash = ? where id = ?", [row["hash"], row["id"]])
        return row

    def _append_alert(self, session_id: str, turn_id: int, clock: datetime, alert: HelpAlert) -> None:
        """The alert's chained row, in its turn's transaction (so neither is kept without the other)."""
        self._insert(
            "alert",
            {
                "session_id": session_id,
                "turn_id": turn_id,
                "clock": clock.isoformat(),
                "speaker": alert.speaker,
                "reason": str(alert.reason),
                "contacts": json.dumps(list(alert.contacts)),
                "contact_names": json.dumps(list(alert.contact_names)),
                "words": alert.words,
                "help_line": alert.help_line,
            },
        )

    def record_memory(
        self, household: str, states: dict[str, CooldownState], reason: str, **details: Any
    ) -> None:
        """A chained memory row: ``states`` hold from here on (a repaired cache, a carried-over memory)."""
        body = {
            "household": household,
            "states": {k: v.to_dict() for k, v in states.items()},
            "reason": reason,
            **details,
        }

        def write() -> None:
            self._event("memory", household, body)
            self._cache(household, states, datetime.now().isoformat(timespec="seconds"))

        self._write(write)

    def record_admin(
        self, household: str, speaker: str, action: str, target: str, outcome: str, detail: str = ""
    ) -> None:
        """A chained row for one admin attempt, allowed or refused (never the PIN).

        ``outcome`` is ``allowed``, ``refused`` (role or PIN wrong: counts towards the lock),
        ``locked`` (tried while locked) or ``invalid`` (confirmed, but the change itself was refused)."""
        body = {"speaker": speaker, "action": action, "target": target, "outcome": outcome, "detail": detail}
        self._write(lambda: self._event("admin", household, body))

    # --- reading -----------------------------------------------------------------------

    def admin_locked_until(
        self, household: str, speaker: str, now: datetime | None = None
    ) -> datetime | None:
        """When the lock on ``speaker``'s admin actions ends, if it holds at ``now`` (wall clock)."""
        return admin_lock_end(self.conn, self.path, household, speaker, now)

    def cached_memories(self, household: str) -> dict[str, CooldownState]:
        """The memory table's copy for the household (a cache of :meth:`derived_memories`)."""
        return read_cached_memories(self.conn, self.path, household)

    def derived_memories(self, household: str) -> dict[str, CooldownState]:
        """The household's cool-down memory as the chained turns and memory rows make it."""
        return derive_memories(self.conn, self.path, household)

    def check_memory(self, household: Household | str) -> MemoryCheck:
        """The memory a chat starts from: derived from the chain and checked against the cache.

        Where the two disagree the stricter holds, a chained memory row records it (so the
        record derives the stricter memory from then on), and the notes say so in plain words."""
        name = household if isinstance(household, str) else household.name
        derived, cached, differing = compare_memories(self.conn, self.path, name)
        if not differing:
            return MemoryCheck(derived)
        check, changed = reconcile(derived, cached, differing)
        self.record_memory(
            name,
            changed,
            "the stored copy disagreed with the record; the stricter holds",
            cached={k: (cached[k].to_dict() if k in cached else None) for k in differing},
        )
        return check

    def load_memories(self, household: Household) -> dict[str, CooldownState]:
        """The household's cool-down memory, checked (:meth:`check_memory`)."""
        return self.check_memory(household).memories

    def clock_floor(self, household: Household | str) -> datetime | None:
        """The latest simulated clock the record holds for the household (a chat never starts before it)."""
        return latest_clock(self.conn, self.path, household if isinstance(household, str) else household.name)

    def sessions(self) -> list[SessionSummary]:
        """Every session, oldest first, with counts."""
        return list_sessions(self.conn)

    def resolve(self, ref: str) -> str:
        """A session id from an id, a unique id prefix, or 'last'."""
        return resolve_session(self.conn, ref)

    def session(self, ref: str) -> SessionRecord:
        """A whole session with its turns and decisions; an undecodable row is RecordUnreadable."""
        return load_session(self.conn, self.path, ref)

    def _tables(self) -> set[str]:
        return table_names(self.conn)

    # --- audit -------------------------------------------------------------------------

    def verify(self) -> AuditReport:
        """Check the whole record: the chain, every chained row, the head file, the heads the
        record published in its bags, and the memory cache against the memory the chain derives."""
        return verify_record(self.conn, self.path, self.head_path)

    def verify_against(self, path: str | Path) -> AuditReport:
        """Check a bag, an export or a report against the record: does the record reach its head?"""
        return verify_file(self.conn, path)


def read_session(data_dir: str | Path | None, ref: str) -> SessionRecord:
    """One session of an existing record, for a read-only command: nothing is created or changed
    (no record: :class:`RecordMissing`; a damaged one or an undecodable row: :class:`StoreError`).

    >>> record = read_session(None, "last")   # doctest: +SKIP
    """
    directory = Path(data_dir) if data_dir else default_data_dir()
    db = directory / DB_NAME
    if directory.exists() and not directory.is_dir():
        raise StoreError(f"{directory} is not a directory")
    if db.is_file() and db.stat().st_size == 0 and not Path(f"{db}-wal").exists():
        raise StoreError(f"{db} is empty: it is not an Arbor session record")
    store = Store.open(directory, create=False)  # a missing record: RecordMissing, nothing created
    try:
        return store.session(ref)
    except sqlite3.DatabaseError as exc:
        raise StoreError(f"{db} is damaged or not an Arbor database ({exc})") from exc
    except (KeyError, ValueError, TypeError) as exc:
        raise StoreError(f"session '{ref}' in {db} cannot be read: {exc!r}") from exc
    finally:
        store.close()
