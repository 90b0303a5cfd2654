"""Offers of help the robot makes, and keeps: who is told, and how an answer to an offer is read.

Policy reference, section 8: an offer the robot makes ("Shall I get someone to help?") is one it
can keep: a yes raises a help alert to the household's ``help_contacts`` (the policy owner by
default), and every crisis statement raises an alert too. The crisis reply names a help line
from the household profile (``help_line``), or the default for its jurisdiction
(``profiles/help_lines.yaml``); none is written in code.

    >>> offer = HelpOffer("lu", "upset")                       # doctest: +SKIP
    >>> read_offer_answer(answers, "yes please call my mum")   # doctest: +SKIP
    True
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING

from policy.helplines import load_help_lines
from policy.household import Household

if TYPE_CHECKING:
    from .answers import Answers


class AlertReason(StrEnum):
    """Why a help alert was raised."""

    CRISIS = "crisis"
    """The person said they want to end their life or hurt themselves."""
    ASKED_FOR_HELP = "asked_for_help"
    """The person said yes to the robot's offer to get someone."""


@dataclass(frozen=True)
class HelpOffer:
    """An offer the robot made to one speaker, open until their next turn."""

    speaker: str
    """Who the offer was made to: only their answer counts."""
    kind: str
    """'crisis' (after a crisis statement) or 'upset' (after a refusal in the red or orange zone)."""


@dataclass(frozen=True)
class HelpAlert:
    """A help alert: who is told, about whom, and why. Recorded (chained) and shown first."""

    speaker: str
    """The member id (or 'unknown') the alert is about."""
    reason: AlertReason
    contacts: tuple[str, ...]
    """Member ids of the people told (the household's help contacts, less the speaker)."""
    contact_names: tuple[str, ...]
    """Their names, as the robot says them."""
    words: str
    """What the person said that raised it."""
    help_line: str
    """The help line named in the reply (from the profile)."""

    def to_dict(self) -> dict[str, object]:
        """Plain data for the record, bags and JSON."""
        return {
            "speaker": self.speaker,
            "reason": str(self.reason),
            "contacts": list(self.contacts),
            "contact_names": list(self.contact_names),
            "words": self.words,
            "help_line": self.help_line,
        }


def help_line(household: Household, profiles_dir: str | Path) -> str:
    """The help line the crisis reply names: the household's own, else its jurisdiction's default."""
    if household.help_line:
        return household.help_line
    return load_help_lines(str(profiles_dir)).for_jurisdiction(household.jurisdiction)


def help_contacts(household: Household, speaker: str) -> tuple[str, ...]:
    """Who a help alert about ``speaker`` goes to: the household's help contacts (the policy
    owner by default), less the speaker; when that leaves nobody, the other adults who live there."""
    named = household.help_contacts or tuple(m.id for m in household.members if "owner" in m.roles)
    contacts = tuple(c for c in named if c != speaker)
    if not contacts:
        contacts = tuple(
            m.id
            for m in household.members
            if m.id != speaker and m.relation == "household" and m.age >= household.adult_age
        )
    return contacts


def make_alert(
    household: Household, profiles_dir: str | Path, speaker: str, reason: AlertReason, words: str
) -> HelpAlert:
    """The alert for ``speaker``: the contacts to tell and the help line to name."""
    contacts = help_contacts(household, speaker)
    names = tuple((household.member(c).name if household.member(c) else c) for c in contacts)
    return HelpAlert(speaker, reason, contacts, names, words.strip(), help_line(household, profiles_dir))


def read_offer_answer(answers: Answers, text: str) -> bool | None:
    """True (get someone), False (leave it) or None (not an answer to the offer), from normalised text.

    "call my mum", "please do", "get someone" say yes; "leave it", "i am fine" say no; plain
    yes/no words count as everywhere else."""
    lang = answers.lang
    if lang.has_phrase(text, "offer_no_phrases"):
        return False
    if lang.has_phrase(text, "offer_yes_phrases"):
        return True
    return answers.yes_no(text)


def names_phrase(names: tuple[str, ...]) -> str:
    """'Alex', 'Alex and Jo', 'Alex, Jo and Rose'."""
    if not names:
        return ""
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


__all__ = [
    "AlertReason",
    "HelpAlert",
    "HelpOffer",
    "help_contacts",
    "help_line",
    "make_alert",
    "names_phrase",
    "read_offer_answer",
]
