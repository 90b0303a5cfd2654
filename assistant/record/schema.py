"""What a session record is made of: its files, its tables, and the check that a database is one.

A record is ``arbor.db`` (SQLite, WAL mode) with ``arbor.head`` and ``arbor.lock`` beside it.
A new record's tables are made with sqlite-utils (:func:`create_schema`; the only use of it,
as importing it imports numpy); a record made before a table or a column was kept gets it when
a writer opens it (:func:`create_alerts`, :func:`add_later_columns`). Schema 2; a record of
schema 1 is refused with a message (:func:`check_record`).
"""

from __future__ import annotations

import sqlite3
from pathlib import Path
from typing import TYPE_CHECKING

from .chain import GENESIS, LATER_COLUMNS
from .errors import StoreError
from .lock import WriteLock

if TYPE_CHECKING:
    import sqlite_utils

SCHEMA_VERSION = 2
APP_ID = "arbor-session-record"
DB_NAME = "arbor.db"
HEAD_NAME = "arbor.head"
"""The sidecar file that holds the chain head outside the database (next to ``arbor.db``)."""


def check_record(db: sqlite3.Connection, path: Path) -> None:
    """An existing record's table ``arbor_meta``: Arbor's, undamaged (``quick_check``) and of
    :data:`SCHEMA_VERSION`, or :class:`StoreError` saying what it is instead."""
    try:
        meta = dict(db.execute("select key, value from arbor_meta").fetchall())
        check = db.execute("PRAGMA quick_check").fetchone()
    except sqlite3.DatabaseError as exc:
        raise StoreError(f"{path} is damaged ({exc}); Arbor leaves it as it is") from exc
    if meta.get("app") != APP_ID:
        raise StoreError(f"{path} is not an Arbor session record")
    if not check or check[0] != "ok":
        raise StoreError(f"{path} is damaged (quick_check: {check and check[0]}); Arbor leaves it as it is")
    if meta.get("schema_version") != str(SCHEMA_VERSION):
        raise StoreError(
            f"{path} is a record of schema {meta.get('schema_version')}, written before "
            f"the whole record was chained; this Arbor reads schema {SCHEMA_VERSION} only. "
            "Start afresh with `arbor chat --new-record` (the old record is moved aside, not deleted)"
        )


def create_schema(db: sqlite_utils.Database) -> None:
    """A new record's tables, in one transaction (the chain at :data:`GENESIS`)."""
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
        db["chain"].create(
            {"seq": int, "kind": str, "ref": str, "digest": str, "prev_hash": str, "hash": str},
            pk="seq",
            not_null={"kind", "ref", "digest", "prev_hash", "hash"},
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
                "chain_seq": int,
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
                "memory_changed": str,
                "created_at": str,
                "chain_seq": int,
                "understanding": str,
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
                "hash": str,
            },
            pk="id",
            foreign_keys=[("session_id", "sessions", "id"), ("turn_id", "turns", "id")],
        )
        db["events"].create(
            {
                "id": int,
                "kind": str,
                "at": str,
                "household": str,
                "session_id": str,
                "body": str,
                "chain_seq": int,
            },
            pk="id",
        )
        db["events"].create_index(["kind", "household"])
        db["memory"].create(
            {"household": str, "requester": str, "state": str, "updated_at": str},
            pk=("household", "requester"),
        )
        create_alerts(db)


def create_alerts(db: sqlite_utils.Database) -> None:
    """The help alerts (section 8): one chained row per alert, beside the turn that raised it."""
    db["alerts"].create(
        {
            "id": int,
            "session_id": str,
            "turn_id": int,
            "clock": str,
            "speaker": str,
            "reason": str,
            "contacts": str,
            "contact_names": str,
            "words": str,
            "help_line": str,
            "chain_seq": int,
        },
        pk="id",
        foreign_keys=[("session_id", "sessions", "id"), ("turn_id", "turns", "id")],
        not_null={"session_id", "turn_id", "clock", "reason"},
    )
    db["alerts"].create_index(["session_id"])


def add_later_columns(db: sqlite3.Connection, lock: WriteLock) -> None:
    """A schema-2 record made before turns kept their understanding: add the column (its
    old rows stay NULL, and their digests leave it out: :data:`LATER_COLUMNS`)."""
    if "understanding" in column_names(db, "turns"):
        return
    with lock.held():
        if "understanding" not in column_names(db, "turns"):
            with db:
                db.execute("alter table turns add column understanding text")


def column_names(conn: sqlite3.Connection, table: str) -> set[str]:
    """The columns ``table`` has in this record."""
    return {row[1] for row in conn.execute(f"pragma table_info({table})").fetchall()}


def select_list(conn: sqlite3.Connection, table: str, columns: tuple[str, ...]) -> str:
    """The columns to select, NULL for a later column a record made before it does not have."""
    present = column_names(conn, table)
    return ", ".join(c if c in present or c not in LATER_COLUMNS else f"null as {c}" for c in columns)


def table_names(conn: sqlite3.Connection) -> set[str]:
    """The tables this record has."""
    return {r[0] for r in conn.execute("select name from sqlite_master where type = 'table'")}
