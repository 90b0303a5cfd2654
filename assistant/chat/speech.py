"""What the chat asks of the voice layer: whether it is there, a speaker, a microphone, and
whether audio can really be played or recorded here.

The voice layer is optional (``assistant.voice``, written separately). When it offers the small
interface module ``assistant.voice.api`` the chat asks that; otherwise it uses the calls it has
always used (``Speaker``, ``record_from_microphone``, ``microphone_status``). Any failure to import
leaves voice off with a clear message; it never stops the chat.
"""

from __future__ import annotations

import functools
import importlib
import importlib.util
from collections.abc import Callable
from typing import Any


@functools.cache
def voice_module() -> Any | None:
    """``assistant.voice`` when it is installed and imports."""
    try:
        if importlib.util.find_spec("assistant.voice") is None:
            return None
        return importlib.import_module("assistant.voice")
    except Exception:  # a broken voice module must not stop the chat; the feature stays off
        return None


@functools.cache
def voice_api() -> Any | None:
    """``assistant.voice.api`` (the voice layer's interface for callers) when it exists."""
    if voice_module() is None:
        return None
    try:
        if importlib.util.find_spec("assistant.voice.api") is None:
            return None
        return importlib.import_module("assistant.voice.api")
    except Exception:  # not a package (a stand-in module) or broken: use the plain calls
        return None


def clear_caches() -> None:
    """Forget the voice modules found (tests put stand-ins in their place)."""
    voice_module.cache_clear()
    voice_api.cache_clear()


def _offer(name: str) -> Any | None:
    """A name the voice layer offers: from the package (which re-exports its interface module's
    names), else from the interface module ``assistant.voice.api`` itself."""
    for module in (voice_module(), voice_api()):
        if module is not None and hasattr(module, name):
            return getattr(module, name)
    return None


def microphone() -> Callable[[], Any] | None:
    """Record one utterance and recognise it, when the voice layer offers it."""
    return _offer("record_from_microphone")


def has_gate() -> bool:
    """Whether the voice layer has the confirmation gate a heard utterance must pass."""
    return _offer("VoiceGate") is not None


def make_gate(manager: Any) -> Any:
    """The voice layer's confirmation gate in front of a dialogue manager."""
    return _offer("VoiceGate")(manager)


def microphone_problem() -> str | None:
    """Why nothing can be recorded here (the voice layer says), or None when it can (or cannot tell)."""
    status_of = _offer("microphone_availability") or _offer("microphone_status")
    if status_of is None:
        return None
    try:
        status = status_of()
    except Exception as exc:  # asking must not fail the chat
        return f"the microphone could not be checked: {exc}"
    if getattr(status, "available", True):
        return None
    return str(getattr(status, "message", "no microphone was found"))


def start_speaker() -> tuple[Any | None, str]:
    """A speaker for the replies and one line saying plainly whether replies will be heard.

    The voice layer is asked (``speech_availability(speaker)`` of its interface module, or an
    ``output_status()``); when it cannot tell, the speaker's own status line is shown.
    """
    make = _offer("Speaker")
    if make is None:
        return None, "Voice output is not available (assistant.voice is not installed)."
    try:
        speaker = make()
    except Exception as exc:  # a voice failure must never stop the chat
        return None, f"Voice output could not start: {exc}"
    availability = _offer("speech_availability")
    output_status = _offer("output_status")
    try:
        if availability is not None:
            status = availability(speaker)
        elif output_status is not None:
            status = output_status()
        else:
            status = None
    except Exception as exc:  # asking must not fail the chat
        return speaker, f"Voice: audio output could not be checked: {exc}"
    if status is not None and not getattr(status, "available", True):
        return (
            speaker,
            f"Voice: replies cannot be heard here: {getattr(status, 'message', 'no audio output')}",
        )
    line = getattr(status, "message", None) or getattr(speaker, "status", None)
    return speaker, f"Voice: {line}" if line else "Voice: replies are spoken."
