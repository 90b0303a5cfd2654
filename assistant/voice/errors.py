"""The voice layer's errors (one base, so a caller can catch them all)."""

from __future__ import annotations


class VoiceError(Exception):
    """Base of the voice layer's errors."""


class AudioInputError(VoiceError):
    """Audio that cannot be used as a spoken turn (not a WAV, unreadable, empty, too long)."""


class VoiceUnavailable(VoiceError):
    """A voice component (espeak-ng, pocketsphinx, a player or microphone) is missing."""


__all__ = ["AudioInputError", "VoiceError", "VoiceUnavailable"]
