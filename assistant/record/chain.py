"""The hash chain: how every chained row is encoded, digested and linked to the one before.

Each entry of table ``chain`` holds the digest of its row's content (:func:`row_digest`) and
the hash of the entry before (:func:`chain_hash`), from :data:`GENESIS` on; :data:`CHAINED`
names the chained kinds of row and the columns each entry covers. The head (length and last
hash) is kept in ``arbor_meta`` and published in the head file, every bag, export and report
(:data:`HEAD_PATTERN`), so :mod:`assistant.record.audit` finds any row changed, removed, added
or re-ordered, and a record cut short.
"""

from __future__ import annotations

import hashlib
import json
import re
import sqlite3
from pathlib import Path
from typing import Any

from .errors import StoreError

GENESIS = "0" * 64
"""The hash the first entry of the chain follows."""
HEAD_PATTERN = re.compile(r"record[._ -]?head[\s:=\"'`]{0,40}(?:<code>)?(\d+):([0-9a-f]{64})", re.IGNORECASE)
"""How a published head reads in a bag's metadata, an export and a report: ``record_head 12:<sha256>``."""


def canonical(data: Any) -> str:
    """JSON with keys sorted, no spaces and no escapes: one text for one value (what the chain hashes)."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def chain_hash(prev_hash: str, content: dict[str, Any]) -> str:
    """sha256 over the previous hash and the row's canonical content."""
    return hashlib.sha256((prev_hash + canonical(content)).encode()).hexdigest()


LATER_COLUMNS = frozenset({"understanding"})
"""Chained columns added after records were first written with their table (a turn's
understanding): a NULL one is left out of the row's digest, so a row written before the
column existed still checks out; a value put in or taken out later changes the digest."""


def row_digest(content: dict[str, Any]) -> str:
    """sha256 over a row's columns, sorted by name, each value typed and length-prefixed (as
    unambiguous as canonical JSON, without escaping long traces: the audit reads every row)."""
    h = hashlib.sha256()
    for key in sorted(content):
        value = content[key]
        if value is None and key in LATER_COLUMNS:
            continue
        if value is None:
            encoded = b"n"
        elif isinstance(value, bool | int | float):
            encoded = b"v" + repr(value).encode()
        else:
            encoded = b"s" + str(value).encode("utf-8", "surrogatepass")
        name = key.encode()
        h.update(b"%d:%s%d:%s" % (len(name), name, len(encoded), encoded))
    return h.hexdigest()


CHAINED: dict[str, tuple[str, tuple[str, ...]]] = {
    "session": (
        "sessions",
        ("id", "household", "household_ref", "app", "started_at", "clock_start", "memory_at_start"),
    ),
    "turn": (
        "turns",
        (
            "id",
            "session_id",
            "seq",
            "clock",
            "speaker",
            "text",
            "sensors",
            "reply",
            "kind",
            "object",
            "memory_changed",
            "created_at",
            "understanding",
        ),
    ),
    "decision": (
        "decisions",
        (
            "id",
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
        ),
    ),
    "event": ("events", ("id", "kind", "at", "household", "session_id", "body")),
    "alert": (
        "alerts",
        (
            "id",
            "session_id",
            "turn_id",
            "clock",
            "speaker",
            "reason",
            "contacts",
            "contact_names",
            "words",
            "help_line",
        ),
    ),
}
"""Every chained kind of row: its table and the columns its chain entry covers (all but the
chain position itself, a decision's copy of its hash and a session's end, itself an event)."""


JSON_COLUMNS = {
    "session": ("household_ref", "memory_at_start"),
    "turn": ("sensors", "memory_changed", "understanding"),
    "decision": ("allowed_groups", "trace"),
    "event": ("body",),
    "alert": ("contacts", "contact_names"),
}
"""The chained columns that hold JSON (a row whose JSON no longer decodes is reported as such)."""


def read_head(conn: sqlite3.Connection) -> tuple[int, str]:
    """The chain's length and head hash as the database holds them."""
    meta = dict(
        conn.execute(
            "select key, value from arbor_meta where key in ('chain_head', 'chain_length')"
        ).fetchall()
    )
    return int(meta.get("chain_length", 0)), meta.get("chain_head", GENESIS)


def format_head(head: tuple[int, str]) -> str:
    """A head as published in bags, exports and reports: ``L:hash``."""
    length, digest = head
    return f"{length}:{digest}"


def published_heads(path: str | Path) -> list[tuple[int, str]]:
    """The record heads a bag (its ``metadata.yaml``), an export or a report names."""
    path = Path(path)
    if path.is_dir():
        path = path / "metadata.yaml"
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise StoreError(f"cannot read {path}: {exc.strerror or exc}") from exc
    return [(int(n), h) for n, h in HEAD_PATTERN.findall(text)]
