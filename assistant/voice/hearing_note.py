"""Whether Whisper hears beside pocketsphinx, and the one line that says so (kept apart so the
chat's start imports nothing heavy)."""

from __future__ import annotations

import os

BOTH_NOTE = "voice hears with pocketsphinx and Whisper base, and acts only when they agree"
"""What ``arbor listen`` and the chat say when Whisper hears beside pocketsphinx."""
OFF_NOTE = "Whisper is off (ARBOR_WHISPER=0): voice uses pocketsphinx alone."
"""What they say when it was switched off."""


def whisper_wanted() -> bool:
    """Whether Whisper should hear beside pocketsphinx when it is installed: yes, unless
    ``ARBOR_WHISPER=0`` (with it, decisions equal the typed ones more often on all three
    spoken sets, with nothing fetched across risk: see the README's voice section)."""
    return os.environ.get("ARBOR_WHISPER", "").strip() != "0"


__all__ = ["BOTH_NOTE", "OFF_NOTE", "whisper_wanted"]
