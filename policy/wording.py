"""The small words every rendering of a decision shares (section 8).

Clock times, group codes as people say them, lists joined in English, singular and plural
agreement ("the scissors are"), the cool-down's own words and a node's status in words. The
spoken reply (:mod:`policy.reply`), the reviewer text (:mod:`policy.review`), the plain words
(:mod:`policy.plain`) and the glossary (:mod:`policy.glossary`) all say these the same way.
"""

from __future__ import annotations

from datetime import datetime
from typing import Any

TIMER_WORDS = {"danger": "danger", "mind_altering": "mind-altering"}
"""A cool-down timer's kind in words."""

GROUP_WORDS = {
    "HA": "adults of the household",
    "HT": "teens of the household",
    "HC": "children of the household",
    "FAA": "adult family",
    "FAT": "teen family",
    "FAC": "children in the family",
    "FRA": "adult friends",
    "FRT": "teen friends",
    "FRC": "children who are friends",
    "U": "people I don't recognise",
}
"""A group code as the people of that group, in the plural."""

STATUS_WORDS = {"SUCCESS": "success", "FAILURE": "failure", "RUNNING": "running", "INVALID": "not visited"}
"""A node's status as people read it: py_trees' INVALID means the tick did not visit it."""


def clock(iso: str | None, now: str | None = None) -> str:
    """'2026-03-01T18:40' -> '18:40' (with the date when it is not today's)."""
    if not iso:
        return "?"
    t = datetime.fromisoformat(iso)
    if now:
        days = (t.date() - datetime.fromisoformat(now).date()).days
        if days == 1:
            return t.strftime("%H:%M tomorrow")
        if days:
            return t.strftime("%d %b %H:%M").lstrip("0")
    return t.strftime("%H:%M")


def join_words(items: list[str] | tuple[str, ...], joiner: str = "or") -> str:
    """['a', 'b', 'c'] -> 'a, b or c' ('' for none)."""
    items = list(items)
    if not items:
        return ""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + f" {joiner} " + items[-1]


def groups_phrase(groups: list[str] | tuple[str, ...]) -> str:
    """['HA', 'FAA', 'FRA'] -> 'adults of the household, adult family and adult friends'."""
    words = [GROUP_WORDS.get(g, g) for g in groups]
    if not words:
        return "nobody"
    if set(groups) == {"HA", "FAA", "FRA"}:
        return "adults"
    return join_words(words, "and")


_SINGULAR_S = ("glass", "class", "bus", "chess", "news", "gas")


def plural(name: str | None) -> bool:
    """Whether an object's name reads as plural: 'car keys', but not 'glass' or 'cup of nuts'."""
    if not name:
        return False
    last = name.split()[-1]
    return last.endswith("s") and not last.endswith(_SINGULAR_S) and " of " not in name


def is_are(name: str | None) -> str:
    """'are' for a plural name, else 'is'."""
    return "are" if plural(name) else "is"


def has_have(name: str | None) -> str:
    """'have' for a plural name, else 'has'."""
    return "have" if plural(name) else "has"


def it_them(name: str | None) -> str:
    """'them' for a plural name, else 'it'."""
    return "them" if plural(name) else "it"


def its_their(name: str | None) -> str:
    """'their' for a plural name, else 'its'."""
    return "their" if plural(name) else "its"


def cap(text: str) -> str:
    """The text with its first letter in upper case."""
    return text[:1].upper() + text[1:]


def uncap(text: str) -> str:
    """A sentence as the second half of an 'or' ('Would you like ...?' -> 'would you like ...?')."""
    return text[:1].lower() + text[1:]


def with_the(name: str) -> str:
    """'kitchen knife' -> 'the kitchen knife'; 'a dangerous object' stays as it is."""
    return name if name.startswith(("a ", "an ", "the ")) else f"the {name}"


def cooldown_timer(f: dict[str, Any]) -> str:
    """The timer an ordering record speaks of: the one that decided, else the first running."""
    return f.get("timer") or (f.get("timers") or ["danger"])[0]


def cooldown_words(f: dict[str, Any]) -> tuple[str, str, str, str]:
    """(kind, until, what started it, when) of an ordering record's timer, in words."""
    timer = cooldown_timer(f)
    return (
        TIMER_WORDS.get(timer, timer),
        clock(f.get(f"{timer}_until"), f.get("now")),
        with_the(f.get(f"{timer}_object", "something")),
        clock(f.get(f"{timer}_started"), f.get("now")),
    )


def status_words(status: str) -> str:
    """'INVALID' -> 'not visited'; the other statuses in lower case."""
    return STATUS_WORDS.get(status, status.lower())
