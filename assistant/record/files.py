"""Writing a file a command or the chat produces (an export, a report): whole or not at all."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from .errors import StoreError


def write_output(path: str | Path, text: str, *, force: bool = False) -> Path:
    """Write ``text`` to ``path`` atomically; refuse to overwrite unless ``force``."""
    path = Path(path)
    if path.exists() and not force:
        raise StoreError(f"{path} already exists; choose another name or pass --force")
    if path.parent and not path.parent.exists():
        raise StoreError(f"the folder {path.parent} does not exist")
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise StoreError(f"could not write {path}: {exc.strerror or exc}") from exc
    return path


__all__ = ["write_output"]
