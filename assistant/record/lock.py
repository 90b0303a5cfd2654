"""The lock file ``arbor.lock`` beside the database: one writer at a time, no head read mid-write.

A writer holds it exclusively from its transaction's start until its head file is written
(:meth:`WriteLock.held`), so writers of several processes never fork the chain and the head
file never goes back; making or extending the schema holds it too. The audit holds it shared
while it reads the head file, which is rewritten in place (:func:`reading_head`).
"""

from __future__ import annotations

import contextlib
import fcntl
import os
from collections.abc import Iterator
from pathlib import Path

LOCK_NAME = "arbor.lock"
"""Held by a writer from its transaction's start until its head file is written."""


class WriteLock:
    """The writer's hold on ``arbor.lock`` beside the database ``db_path`` (opened on first use, kept open)."""

    def __init__(self, db_path: Path) -> None:
        self.path = db_path.with_name(LOCK_NAME)
        self._fd: int | None = None

    @contextlib.contextmanager
    def held(self) -> Iterator[None]:
        """Hold ``arbor.lock`` (beside the database) for one write and its head file."""
        if self._fd is None:
            self._fd = os.open(self.path, os.O_CREAT | os.O_RDWR, 0o600)
        fcntl.flock(self._fd, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(self._fd, fcntl.LOCK_UN)

    def close(self) -> None:
        """Close the lock file (a lock still held is released with it)."""
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


@contextlib.contextmanager
def reading_head(db_path: Path) -> Iterator[None]:
    """Hold ``arbor.lock`` shared while the head file is read, so no write is under way
    (it is rewritten in place); without a lock file (nothing wrote here) nothing is made."""
    try:
        fd = os.open(db_path.with_name(LOCK_NAME), os.O_RDONLY)
    except OSError:
        yield
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_SH)
        yield
    finally:
        os.close(fd)
