"""The lock on a member's admin actions, read from the chained admin rows.

Every admin attempt is a chained row (:meth:`assistant.record.store.Store.record_admin`);
:data:`ADMIN_TRIES` refused ones in a row (a wrong role or PIN) lock that member's admin
actions for :data:`ADMIN_LOCK`, and an allowed one starts the count afresh.
"""

from __future__ import annotations

import sqlite3
from datetime import datetime, timedelta
from pathlib import Path

from .errors import INSPECT, RecordUnreadable, decode_json

ADMIN_TRIES = 5
"""Wrong PINs in a row after which a member's admin actions are locked."""
ADMIN_LOCK = timedelta(minutes=15)
"""How long the lock holds (wall clock)."""


def admin_lock_end(
    conn: sqlite3.Connection, path: Path, household: str, speaker: str, now: datetime | None = None
) -> datetime | None:
    """When the lock on ``speaker``'s admin actions ends, if it holds at ``now`` (wall clock)."""
    now = now or datetime.now()
    failures, until = 0, None
    for at, body in conn.execute(
        "select at, body from events where kind = 'admin' and household = ? order by chain_seq",
        [household],
    ).fetchall():
        data = decode_json(body, "an admin row", path)
        if not isinstance(data, dict) or data.get("speaker") != speaker:
            continue
        outcome = data.get("outcome")
        if outcome == "allowed":
            failures = 0
        elif outcome == "refused":
            failures += 1
            if failures >= ADMIN_TRIES:
                try:
                    until, failures = datetime.fromisoformat(at) + ADMIN_LOCK, 0
                except (TypeError, ValueError) as exc:
                    raise RecordUnreadable(
                        f"{path}: an admin row's time {at!r} is not a time; {INSPECT}"
                    ) from exc
    return until if until is not None and now < until else None
