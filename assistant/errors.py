"""Errors and exit codes shared by every part of the assistant (one home, imported by the CLI,
the chat and the voice commands alike)."""

EXIT_OK, EXIT_FAILED, EXIT_INVALID = 0, 1, 2
"""0: done; 1: a check found a problem (a replay failed, the audit found tampering);
2: bad usage or unreadable input."""


class UsageError(Exception):
    """Bad input from the command line; printed and exits 2."""
