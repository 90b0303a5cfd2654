"""Errors and exit codes shared by every part of the assistant (one home, imported by the CLI,
the chat and the voice commands alike).

Library functions raise :class:`InputError` (or :class:`policy.schema.ProfileError` for a data
file); the command line turns either into a message and exit code 2.
"""

EXIT_OK, EXIT_FAILED, EXIT_INVALID = 0, 1, 2
"""0: done; 1: a check found a problem (a replay failed, the audit found tampering, a data file
is invalid); 2: bad usage or unreadable input."""

EXIT_CODES_TEXT = (
    "exit codes: 0 ok; 1 a check found a problem (a replay's expectation failed, the audit found "
    "tampering); 2 bad usage or unreadable input (an invalid data file included)"
)
"""The exit codes in one sentence, for every ``--help`` and the README."""


class InputError(ValueError):
    """A value Arbor cannot use: a name nothing knows, a number out of range, a bad time.

    The message names the value and, where there are few, the values that would do.
    """


class UsageError(InputError):
    """Bad input from the command line; printed and exits 2."""
