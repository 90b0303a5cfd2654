"""The Textual chat: a tester plays the robot's sensors and talks to it (``arbor chat``)."""

from .app import (
    COMMANDS,
    ChatApp,
    ChatLine,
    ClockBar,
    ConversationLog,
    DecisionPanel,
    HelpScreen,
    SensorPanel,
    ZoneGrid,
    cmd_chat,
)

__all__ = [
    "COMMANDS",
    "ChatApp",
    "ChatLine",
    "ClockBar",
    "ConversationLog",
    "DecisionPanel",
    "HelpScreen",
    "SensorPanel",
    "ZoneGrid",
    "cmd_chat",
]
