"""A record set aside (``arbor chat --new-record``): moved out of the way, never deleted.

:func:`move_aside` renames the database, its WAL files, head file and bags under a dated
name; :func:`salvage` reads what such a record still shows running (its cool-downs and its
last clock), best-effort with plain SQL, so the chat can carry them over to the new record.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import os
import sqlite3
from datetime import datetime
from pathlib import Path

from policy.memory import CooldownState

from .memory import stricter
from .schema import DB_NAME, HEAD_NAME


def move_aside(data_dir: str | Path) -> Path | None:
    """Move a record (database, its WAL files, head file and bags) aside under a dated name,
    never deleting it; returns the new database path, or None when there was no record."""
    directory = Path(data_dir)
    db = directory / DB_NAME
    if not db.exists():
        return None
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    for n in itertools.count(1):
        base = f"arbor-set-aside-{stamp}" + (f"-{n}" if n > 1 else "")
        if not any(directory.glob(base + ".*")):
            break
    target = directory / f"{base}.db"
    for suffix in ("-wal", "-shm"):
        side = directory / f"{DB_NAME}{suffix}"
        if side.exists():
            os.rename(side, directory / f"{base}.db{suffix}")
    os.rename(db, target)
    head = directory / HEAD_NAME
    if head.exists():
        os.rename(head, directory / f"{base}.head")
    bags = directory / "bags"
    if bags.is_dir():  # its bags publish its heads, not the new record's
        os.rename(bags, directory / f"{base}.bags")
    return target


def salvage(db_path: Path, household: str) -> tuple[dict[str, CooldownState], datetime | None]:
    """What a record set aside still shows running, read best-effort with plain SQL (any schema):
    the stricter of its memory table and its turns' memory changes, and its last clock."""
    memories: dict[str, CooldownState] = {}
    floor: datetime | None = None
    try:
        conn = sqlite3.connect(f"file:{db_path}?mode=ro", uri=True, timeout=5)
    except sqlite3.Error:
        return memories, floor
    queries = [
        ("select requester, state from memory where household = ?", False),
        (
            "select null, t.memory_changed from turns t join sessions s on s.id = t.session_id "
            "where s.household = ? and t.memory_changed is not null order by t.chain_seq",
            True,
        ),
    ]
    try:
        for sql, many in queries:
            try:
                rows = conn.execute(sql, [household]).fetchall()
            except sqlite3.Error:
                continue
            for requester, text in rows:
                try:
                    data = json.loads(text)
                    states = data if many else {requester: data}
                    for r, st in states.items():
                        memories[r] = stricter(memories.get(r), CooldownState.from_dict(st))
                except (AttributeError, KeyError, TypeError, ValueError):
                    continue
        try:
            for (clock,) in conn.execute(
                "select t.clock from turns t join sessions s on s.id = t.session_id where s.household = ?",
                [household],
            ).fetchall():
                with contextlib.suppress(TypeError, ValueError):
                    when = datetime.fromisoformat(clock)
                    floor = when if floor is None or when > floor else floor
        except sqlite3.Error:
            pass
    finally:
        conn.close()
    return memories, floor
