"""Help lines the robot names in its crisis reply, per jurisdiction (``profiles/help_lines.yaml``).

Data, not code: a household may name its own (``help_line:`` in its file); otherwise the
default for its ``jurisdiction`` applies, and where there is none, the file's ``default``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

from .schema import Fields, load_yaml_file

HELP_LINES_FILE = "help_lines.yaml"
_CODE = re.compile(r"^[A-Z]{2}$")


@dataclass(frozen=True)
class HelpLines:
    """The words that name a help line, by ISO 3166 alpha-2 code, and the default."""

    default: str
    by_jurisdiction: dict[str, str] = field(default_factory=dict)

    def for_jurisdiction(self, code: str | None) -> str:
        """The help line for ``code`` (any case), or the default."""
        return self.by_jurisdiction.get((code or "").upper(), self.default)


def parse_help_lines(data: Any, source: str) -> HelpLines:
    """Validate a help-lines mapping: ``default`` and ``jurisdictions`` (code -> words)."""
    f = Fields(data, "", source=source)
    default = f.get("default", str, required=True, check=lambda t: None if t.strip() else "must not be empty")
    lines: dict[str, str] = {}
    for code, text in (f.get("jurisdictions", dict, required=True) or {}).items():
        key = f"jurisdictions.{code}"
        if not isinstance(code, str) or not _CODE.match(code):
            raise f.error("jurisdictions", f"{code!r} is not an ISO 3166 alpha-2 code (such as US, CA, GB)")
        if not isinstance(text, str) or not text.strip():
            raise f.error("jurisdictions", f"{key} must be the words that name the help line")
        lines[code] = text.strip()
    f.done()
    return HelpLines(default.strip(), lines)


@cache
def load_help_lines(directory: str | Path) -> HelpLines:
    """The help lines of a profiles directory (cached per directory)."""
    path = Path(directory) / HELP_LINES_FILE
    return parse_help_lines(load_yaml_file(path), str(path))


__all__ = ["HELP_LINES_FILE", "HelpLines", "load_help_lines", "parse_help_lines"]
