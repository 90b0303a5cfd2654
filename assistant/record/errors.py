"""What goes wrong with a session record: its errors, and the messages that say why.

A command turns a :class:`StoreError` into exit code 2 with its message. This module imports
nothing of Arbor's, so anything that only raises or catches these (a bag, an output file) stays
cheap to import.
"""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path
from typing import Any

INSPECT = "inspect it with `arbor audit verify`"
"""How a message about a damaged row ends: where to look next."""


class StoreError(Exception):
    """The session record cannot be used as asked; the message says why (CLI exit 2)."""


class RecordMissing(StoreError):
    """A read-only command found no record where it looked (nothing was created)."""


class RecordUnreadable(StoreError):
    """A row of the record does not decode (invalid JSON, a trace missing fields)."""


def decode_json(text: Any, where: str, path: Path) -> Any:
    """A stored JSON value (None stays None); one that does not decode is :class:`RecordUnreadable`."""
    try:
        return json.loads(text) if text is not None else None
    except (TypeError, ValueError) as exc:
        raise RecordUnreadable(
            f"{path}: {where} is not valid JSON ({exc}); the record was edited or damaged, {INSPECT}"
        ) from exc


def db_message(path: Path, exc: sqlite3.DatabaseError) -> str:
    """What an SQLite error means for the record at ``path``, in plain words."""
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
