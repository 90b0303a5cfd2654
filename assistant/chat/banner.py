"""The help-alert banner: shown across the chat when a turn raises a help alert (section 8).

A crisis statement, or a yes to the robot's offer to get someone, raises a help alert; the
banner names who is being told and stays until the tester dismisses it (its Dismiss button:
a click, or tab to it and enter), so it cannot scroll away like a line of the conversation.
A later alert replaces it; the record keeps every one.
"""

from __future__ import annotations

from textual.app import ComposeResult
from textual.containers import Horizontal
from textual.widgets import Button, Static

from dialogue.help import AlertReason, HelpAlert, names_phrase


def banner_text(alert: HelpAlert, speaker_name: str) -> str:
    """The banner's words: why the alert was raised and who is being told (never a guess)."""
    if alert.reason is AlertReason.CRISIS:
        cause = f"{speaker_name} said something that shows they may be in danger"
    else:
        cause = f"{speaker_name} said yes to the offer to get someone"
    cause = cause[:1].upper() + cause[1:]
    told = names_phrase(alert.contact_names)
    tell = f"Telling {told} now." if told else "There is nobody in the household the robot can tell."
    line = (
        f" Help line named: {alert.help_line}."
        if alert.reason is AlertReason.CRISIS and alert.help_line
        else ""
    )
    return f"HELP ALERT: {cause}. {tell}{line}"


class AlertBanner(Horizontal):
    """A dismissible banner for the latest help alert of the session (hidden until one is raised)."""

    DEFAULT_CSS = """
    AlertBanner {
        display: none;
        height: auto;
        background: $error;
        color: $text;
        padding: 0 1;
    }
    AlertBanner.-shown { display: block; }
    AlertBanner #alert-text { width: 1fr; height: auto; text-style: bold; padding: 1 0; }
    AlertBanner #alert-dismiss { width: auto; min-width: 12; margin: 0 0 0 1; }
    """

    def __init__(self, *, id: str | None = "alert-banner") -> None:
        super().__init__(id=id)
        self.alert: HelpAlert | None = None
        """The alert shown (None once dismissed)."""
        self.text = ""
        """The words shown, for tests and screen readers."""

    def compose(self) -> ComposeResult:
        yield Static("", id="alert-text")
        yield Button("Dismiss", id="alert-dismiss", variant="default")

    def show(self, alert: HelpAlert, speaker_name: str) -> None:
        """Show ``alert`` (replacing any shown), naming who is being told."""
        self.alert = alert
        self.text = banner_text(alert, speaker_name)
        self.query_one("#alert-text", Static).update(self.text)
        self.add_class("-shown")

    def action_dismiss(self) -> None:
        """Hide the banner; the alert stays in the record and the report."""
        self.alert = None
        self.remove_class("-shown")

    def on_button_pressed(self, event: Button.Pressed) -> None:
        if event.button.id == "alert-dismiss":
            event.stop()
            self.action_dismiss()

    @property
    def shown(self) -> bool:
        """Whether the banner is on screen."""
        return self.has_class("-shown")


__all__ = ["AlertBanner", "banner_text"]
