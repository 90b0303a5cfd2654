"""Make the chat screenshots in this folder (the README shows them): the real app, scripted.

Run from the repository root: ``.venv/bin/python docs/chat/screenshots.py``. The session goes
to a temporary data directory and the chat's settings to a temporary config directory.
"""

from __future__ import annotations

import asyncio
import os
import sys
import tempfile
from datetime import datetime
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))

SCRIPT = (
    "/as alex",
    "/room kitchen",
    "/feel furious",
    "can I have the kitchen knife",
    "/feel calm",
    "/wait 45m",
    "could I get the kitchen knife",
    "to chop onions",
)


async def shoot(width: int, height: int, data: Path) -> Path:
    """One screenshot of the scripted session at ``width`` x ``height``."""
    from assistant.chat import ChatApp
    from assistant.record.store import Store
    from policy.config import load_profiles

    profiles = load_profiles(None)
    store = Store.open(data / f"{width}x{height}")
    app = ChatApp(profiles, profiles.household("demo"), "demo", store, datetime(2026, 3, 1, 18, 0))
    async with app.run_test(size=(width, height)) as pilot:
        for line in SCRIPT:
            app.enqueue(line)
            await app.idle()
            await pilot.pause()
        await pilot.pause(0.5)
        path = Path(app.save_screenshot(f"chat-{width}x{height}.svg", path=str(HERE)))
    store.close()
    return path


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["ARBOR_CONFIG_DIR"] = str(Path(tmp) / "config")
        for width, height in ((80, 24), (160, 48)):
            print(asyncio.run(shoot(width, height, Path(tmp))))


if __name__ == "__main__":
    main()
