"""Validate Arbor's data files: profiles, households, catalogues, emotion grids, transcripts.

``arbor check`` is a thin layer over :func:`check_paths`; each file is read by the same
loader that uses it, so a file that passes here loads everywhere.

    >>> from policy.config import load_profiles
    >>> run = check_paths(["profiles"], load_profiles())   # doctest: +SKIP
    >>> run.ok                                               # doctest: +SKIP
    True
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from policy.catalogue import parse_catalogue
from policy.config import Profiles, parse_policy_tables
from policy.emotion import parse_emotion_grid
from policy.helplines import parse_help_lines
from policy.schema import ProfileError, load_yaml_file

from .errors import InputError
from .scenarios.transcript import UserTurn, parse_transcript, transcript_files


def check_file(path: Path, profiles: Profiles) -> str:
    """Validate one data file of any kind Arbor reads; a one-line summary, or ProfileError."""
    data = load_yaml_file(path)
    source = str(path)
    if not isinstance(data, dict):
        raise ProfileError(source, None, "", "is not an Arbor file (expected a mapping at the top)")
    if "turns" in data:
        t = parse_transcript(data, source, profiles)
        users = sum(1 for turn in t.turns if isinstance(turn, UserTurn))
        return f"{source}: transcript '{t.name}', {len(t.turns)} turns ({users} spoken), household {t.household.name}"
    if "objects" in data or "categories" in data:
        c = parse_catalogue(data, source)
        return f"{source}: catalogue, {len(c.objects)} objects in {len(c.categories)} categories"
    if "zones" in data or "emotions" in data:
        g = parse_emotion_grid(data, source)
        return f"{source}: emotion grid, {len(g.rules)} zones, {len(g.emotions)} named emotions"
    if "cooldowns" in data or "ordering" in data:
        parse_policy_tables(data, source)
        return f"{source}: policy tables (cool-downs, ordering and emotional cells)"
    if "jurisdictions" in data:
        lines = parse_help_lines(data, source)
        return f"{source}: help lines for {len(lines.by_jurisdiction)} jurisdictions and a default"
    if "members" in data:
        h = profiles.household_from_mapping(data, source)
        return f"{source}: household '{h.name}', {len(h.members)} members, {len(h.personal)} personal objects"
    raise ProfileError(
        source,
        None,
        "",
        "is not an Arbor file (no turns, objects, zones, cooldowns, jurisdictions or members)",
    )


@dataclass(frozen=True)
class FileCheck:
    """One file's verdict: its summary when valid, the error (file, line, key) when not."""

    path: Path
    summary: str | None = None
    error: ProfileError | None = None

    @property
    def ok(self) -> bool:
        """Whether the file is valid."""
        return self.error is None

    def to_dict(self) -> dict[str, Any]:
        """Plain data for ``arbor check --json``."""
        if self.error is None:
            return {"path": str(self.path), "ok": True, "summary": self.summary}
        e = self.error
        return {
            "path": str(self.path),
            "ok": False,
            "error": str(e),
            "line": e.line,
            "key": e.key,
            "problem": e.problem,
        }


@dataclass(frozen=True)
class CheckRun:
    """Every file checked, in order."""

    files: tuple[FileCheck, ...]

    @property
    def ok(self) -> bool:
        """Whether every file is valid."""
        return all(f.ok for f in self.files)

    def to_dict(self) -> dict[str, Any]:
        """Plain data for ``arbor check --json``."""
        return {
            "ok": self.ok,
            "valid": sum(f.ok for f in self.files),
            "invalid": sum(not f.ok for f in self.files),
            "files": [f.to_dict() for f in self.files],
        }


def check_paths(paths: Sequence[str | Path], profiles: Profiles) -> CheckRun:
    """Check every file in ``paths`` (files, or folders of ``*.yaml``); one bad file does not
    stop the others. Raises :class:`InputError` for a path that does not exist, or when the
    paths hold no file at all."""
    missing = [str(p) for p in paths if not Path(p).exists()]
    if missing:
        raise InputError(f"no such file or folder: {', '.join(missing)}")
    files = transcript_files(list(paths))
    if not files:
        raise InputError("no YAML files found")
    checked = []
    for path in files:
        try:
            checked.append(FileCheck(path, summary=check_file(path, profiles)))
        except ProfileError as exc:
            checked.append(FileCheck(path, error=exc))
    return CheckRun(tuple(checked))


__all__ = ["CheckRun", "FileCheck", "check_file", "check_paths"]
