"""The head file ``arbor.head``: the record's chain head kept outside the database.

:class:`~assistant.record.store.Store` writes it twice with every commit (before it: the new
head and the one it replaces; after it: the new head alone), so it must cost next to nothing.
It is therefore a fixed-size file (:data:`HEAD_SIZE` bytes: one JSON object padded with
spaces) rewritten in place with one ``pwrite`` at offset 0 on a descriptor kept open. A write
of one 512-byte block within one page is whole or absent after the process is killed at any
moment (``kill -9``): the kernel copies it into the page cache in one piece, and the file's
size does not change, so there is no moment at which it is empty or half written. Renaming a
temporary file over it each time (the earlier way) cost 0.3 to 8 ms a write on ext4, which
flushes the new file's data on a rename over an existing one.

The first write of a process, and any write after the file was replaced, removed or changed
in size by something else, goes the old way: a temporary file renamed over it, which also
makes it the fixed size. With ``sync`` (``ARBOR_SYNC=full``) a write is also flushed to the
disk (``fdatasync``; after a rename, the folder too), so it survives a power cut; without it,
only the operating system's own write-back puts it on disk (see the README: an OS crash or a
power cut can lose the last turns, and the head file may then name a head the record lost).

Example::

    >>> head = HeadFile(Path("arbor.head"))          # doctest: +SKIP
    >>> head.write({"length": 3, "head": "ab..."})   # doctest: +SKIP
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

HEAD_SIZE = 512
"""Bytes in the head file: one disk sector, well within one page."""


def write_replacing(path: Path, data: bytes, *, sync: bool) -> None:
    """Write ``data`` to ``path`` whole: a temporary file, renamed over it; with ``sync``, the
    file and then its folder are flushed to the disk."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        try:
            if os.write(fd, data) != len(data):
                raise OSError(f"short write to {tmp}")
            if sync:
                os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    if sync:
        dfd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)


class HeadFile:
    """The head file of one store, rewritten in place (see the module's notes)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fd: int | None = None

    def write(self, data: dict[str, Any], *, sync: bool = False) -> None:
        """Replace the file's content with ``data`` (JSON) in one write; raises OSError."""
        text = json.dumps(data)
        blob = (text.ljust(HEAD_SIZE - 1) + "\n").encode()
        if len(blob) != HEAD_SIZE:  # never with Arbor's own heads; written whole all the same
            self.close()
            write_replacing(self.path, (text + "\n").encode(), sync=sync)
            return
        if self._fd is None or not self._ours():
            self.close()
            write_replacing(self.path, blob, sync=sync)
            self._fd = os.open(self.path, os.O_RDWR)
            return
        if os.pwrite(self._fd, blob, 0) != HEAD_SIZE:
            raise OSError(f"short write to {self.path}")
        if sync:
            os.fdatasync(self._fd)

    def _ours(self) -> bool:
        """Is the open descriptor still the file at ``path``, of the fixed size?"""
        try:
            mine = os.fstat(self._fd)
            there = os.stat(self.path)
        except OSError:
            return False
        return mine.st_ino == there.st_ino and mine.st_dev == there.st_dev and mine.st_size == HEAD_SIZE

    def close(self) -> None:
        """Close the descriptor (the file stays as last written)."""
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


__all__ = ["HEAD_SIZE", "HeadFile", "write_replacing"]
