"""The one line that says both recognisers hear (kept apart so the chat's start imports nothing heavy)."""

BOTH_NOTE = "voice hears with pocketsphinx and Whisper base, and acts only when they agree"
"""What ``arbor listen`` and the chat say when Whisper hears beside pocketsphinx."""
