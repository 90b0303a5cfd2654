"""WAL checkpoints off the write path: a thread with its own SQLite connection.

In WAL mode SQLite copies the log back into the database file (a checkpoint) once the log
holds ``wal_autocheckpoint`` pages, in whichever commit crosses that size; with
``synchronous=NORMAL`` that commit then also flushes the log and the database to the disk.
Measured on this machine, one commit in about 110 turns took 20 to 30 ms instead of 1 ms,
which is the fleet's p99. :class:`Checkpointer` runs the checkpoint in a thread of its own
(``PRAGMA wal_checkpoint(PASSIVE)``: it never waits for the writer, nor the writer for it;
SQLite releases the GIL while it copies and flushes), started by the writer right after a
commit (:meth:`Checkpointer.committed`) every ``commits`` commits (a turn writes about 9
pages to the log), so it has the time until the next commit to finish: SQLite starts the log
afresh only when a checkpoint has copied all of it. The writer keeps an automatic checkpoint
at :data:`BACKSTOP_PAGES` as a backstop, so the log stays bounded should the thread fall behind.

Nothing of the record's guarantees depends on when a checkpoint runs: a commit is in the
log, whole, before its reply is published, and a checkpoint only moves it.
"""

from __future__ import annotations

import contextlib
import sqlite3
import threading
from pathlib import Path

CHECKPOINT_COMMITS = 25
"""Commits after which the thread checkpoints."""
BACKSTOP_PAGES = 2500
"""The writer's own ``wal_autocheckpoint`` meanwhile (4 KiB pages: about 280 turns)."""


class Checkpointer:
    """Checkpoints the WAL of the database at ``path`` from a daemon thread until :meth:`stop`."""

    def __init__(self, path: Path, sync: str, *, commits: int = CHECKPOINT_COMMITS) -> None:
        self.path = path
        self.sync = sync
        self.commits = commits
        self.checkpoints = 0
        """Checkpoints run so far."""
        self._since = 0
        self._due = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="arbor-checkpoint", daemon=True)

    def start(self) -> Checkpointer:
        """Start the thread; returns self."""
        self._thread.start()
        return self

    def committed(self) -> None:
        """Called by the writer after each commit: start a checkpoint every ``commits``."""
        self._since += 1
        if self._since >= self.commits:
            self._since = 0
            self._due.set()

    def _run(self) -> None:
        try:
            conn = sqlite3.connect(str(self.path), timeout=0)
        except sqlite3.Error:
            return  # the writer's own automatic checkpoint still runs
        try:
            conn.execute(f"PRAGMA synchronous={self.sync.upper()}")
            while True:
                self._due.wait()
                if self._stop.is_set():
                    return
                self._due.clear()
                with contextlib.suppress(sqlite3.Error):  # busy or locked: next time
                    conn.execute("PRAGMA wal_checkpoint(PASSIVE)").fetchall()  # all: no read left open
                    self.checkpoints += 1
        finally:
            conn.close()

    def stop(self) -> None:
        """Stop the thread and wait for it (a checkpoint under way finishes first)."""
        self._stop.set()
        self._due.set()
        if self._thread.is_alive():
            self._thread.join()


__all__ = ["BACKSTOP_PAGES", "CHECKPOINT_COMMITS", "Checkpointer"]
