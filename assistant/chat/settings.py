"""The chat's remembered choices (theme, which panel shows), kept in the user's config directory.

The file is ``chat.json`` in ``platformdirs.user_config_dir("arbor")``; ``ARBOR_CONFIG_DIR``
points it elsewhere (the tests set it, so they never touch the tester's real settings). A file
that cannot be read gives the defaults and a message naming the file and the key; the chat goes
on either way, since a lost preference must never stop a session.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import platformdirs

CONFIG_ENV = "ARBOR_CONFIG_DIR"
"""Environment variable that overrides the config directory."""
SETTINGS_FILE = "chat.json"
VIEWS = ("talk", "sensors", "decision")
"""What a narrow terminal shows: the conversation, the sensors or the decision."""


@dataclass(frozen=True)
class ChatSettings:
    """What the tester chose last time."""

    theme: str | None = None
    """A Textual theme name; None: Textual's default."""
    view: str = "talk"
    """Which panel a narrow terminal shows (one of :data:`VIEWS`)."""
    side_panels: bool = True
    """Whether a wide terminal shows the sensor and decision panels beside the conversation."""


def settings_path() -> Path:
    """Where the settings live (``ARBOR_CONFIG_DIR`` first, else the platform's config dir)."""
    override = os.environ.get(CONFIG_ENV)
    base = Path(override).expanduser() if override else Path(platformdirs.user_config_dir("arbor"))
    return base / SETTINGS_FILE


def load_settings(path: Path | None = None) -> tuple[ChatSettings, str | None]:
    """The saved settings and, when the file is unusable, a message saying why (then defaults)."""
    path = path or settings_path()
    if not path.exists():
        return ChatSettings(), None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        return ChatSettings(), f"{path}: not readable settings ({exc}); using the defaults"
    if not isinstance(data, dict):
        return ChatSettings(), f"{path}: expected a mapping of settings; using the defaults"
    defaults = ChatSettings()
    values: dict[str, object] = {}
    problems: list[str] = []
    for f in fields(ChatSettings):
        if f.name not in data:
            continue
        value, default = data[f.name], getattr(defaults, f.name)
        ok = {
            "theme": value is None or isinstance(value, str),
            "view": value in VIEWS,
            "side_panels": isinstance(value, bool),
        }[f.name]
        if ok:
            values[f.name] = value
        else:
            problems.append(f"key '{f.name}': {value!r} is not valid (kept {default!r})")
    settings = ChatSettings(**values)  # type: ignore[arg-type]
    return settings, (f"{path}: " + "; ".join(problems)) if problems else None


def save_settings(settings: ChatSettings, path: Path | None = None) -> str | None:
    """Write the settings (atomically); returns a message when they could not be written."""
    path = path or settings_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(asdict(settings), indent=2) + "\n", encoding="utf-8")
        tmp.replace(path)
    except OSError as exc:
        return f"The chat's settings could not be saved to {path}: {exc}"
    return None
