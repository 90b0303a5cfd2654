"""The two kinds of object a mishearing must never swap: everyday ones, and the dangerous or
mind-altering ones.

One home for "is this a risky object?": the voice grammar splits its object words by it, the
confirmation gate holds back every risky grant and asks "which was it?" when words fit an
object of either kind, and the voice benchmark counts what was taken across it.
"""

from __future__ import annotations

from enum import StrEnum

from .catalogue import CatalogueObject


class Risk(StrEnum):
    """The kind of a catalogue object (a ``str``: ``Risk.RISKY == "risky"``)."""

    EVERYDAY = "everyday"
    """Neither dangerous nor mind-altering."""
    RISKY = "risky"
    """Dangerous or mind-altering (or both)."""


RISKS: tuple[Risk, ...] = tuple(Risk)
"""Both kinds, everyday first."""


def object_risk(obj: CatalogueObject) -> Risk:
    """The kind of a catalogue object (from the catalogue's own ``everyday`` flag)."""
    return Risk.EVERYDAY if obj.everyday else Risk.RISKY


__all__ = ["RISKS", "Risk", "object_risk"]
