"""The Textual chat: a tester plays the robot's sensors and talks to it (``arbor chat``).

Modules by concern: :mod:`.app` (the app, and the record checked before it talks), :mod:`.widgets` (the panels),
:mod:`.commands` (slash commands, the command palette, help), :mod:`.history` (the session's
decisions), :mod:`.settings` (remembered choices); the voice is reached through
:mod:`assistant.voice.api` alone.
"""

from .app import ChatApp, open_checked_record
from .commands import COMMANDS, HelpScreen
from .history import History, Step
from .widgets import ChatLine, ClockBar, ConversationLog, DecisionPanel, SayInput, SensorPanel, ZoneGrid

__all__ = [
    "COMMANDS",
    "ChatApp",
    "ChatLine",
    "ClockBar",
    "ConversationLog",
    "DecisionPanel",
    "HelpScreen",
    "History",
    "SayInput",
    "SensorPanel",
    "Step",
    "ZoneGrid",
    "open_checked_record",
]
