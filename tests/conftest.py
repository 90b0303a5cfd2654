"""Shared, generic fixtures: the shipped profiles, the dialogue's language over them (each built
once for the whole run), an engine, a clock, and small builders for inline households, timers
and decisions."""

from __future__ import annotations

from collections.abc import Callable
from datetime import datetime, timedelta
from typing import Any

import pytest

from dialogue.nlu import Language
from policy.config import Profiles, load_profiles
from policy.decision import Decision
from policy.household import Household
from policy.memory import CooldownState, Timer
from policy.tree import PolicyEngine, Situation

NOW = datetime(2026, 3, 1, 18, 10)
"""The clock most tests decide at."""

GREEN = {"valence": 0.5, "arousal": 0.0}
YELLOW = {"valence": -0.3, "arousal": 0.0}
ORANGE = {"valence": -0.7, "arousal": 0.0}
RED = {"valence": -0.7, "arousal": 0.6}
ZONE_READINGS = {"green": GREEN, "yellow": YELLOW, "orange": ORANGE, "red": RED}
"""A reading well inside each default zone."""


@pytest.fixture(scope="session")
def profiles() -> Profiles:
    """The shipped profiles (catalogue, emotion grid, policy tables)."""
    return load_profiles()


@pytest.fixture(scope="session")
def language(profiles: Profiles) -> Language:
    """The dialogue's language over the shipped catalogue (its word tables load in seconds)."""
    return Language.load(profiles.catalogue)


@pytest.fixture(scope="session")
def engine(profiles: Profiles) -> PolicyEngine:
    """One engine over the shipped profiles."""
    return PolicyEngine(profiles)


@pytest.fixture
def now() -> datetime:
    """The clock of the request."""
    return NOW


def member(member_id: str, age: int, relation: str = "household", **extra: Any) -> dict[str, Any]:
    """An inline household member mapping (allergies default to 'none known to be had')."""
    out: dict[str, Any] = {"id": member_id, "name": member_id.title(), "age": age, "relation": relation}
    out["allergies"] = extra.pop("allergies", [])
    out.update(extra)
    return out


@pytest.fixture
def make_household(profiles: Profiles) -> Callable[..., Household]:
    """Build an inline household: make_household(members, personal=None, jurisdiction=None)."""

    def build(
        members: list[dict[str, Any]],
        personal: list[dict[str, Any]] | None = None,
        jurisdiction: str | None = None,
    ) -> Household:
        data: dict[str, Any] = {"name": "Test home", "members": members}
        if personal is not None:
            data["personal"] = personal
        if jurisdiction is not None:
            data["jurisdiction"] = jurisdiction
        return profiles.household_from_mapping(data, "test")

    return build


def timer(kind_object: str, started: datetime, minutes: float) -> Timer:
    """A timer started by ``kind_object`` at ``started`` lasting ``minutes``."""
    return Timer(started, started + timedelta(minutes=minutes), kind_object)


def running_memory(now: datetime, danger: bool = False, mind_altering: bool = False) -> CooldownState:
    """A memory whose danger and/or mind-altering timer runs at ``now``."""
    return CooldownState(
        last_object="kitchen knife" if danger else ("ibuprofen" if mind_altering else None),
        danger=timer("kitchen knife", now - timedelta(minutes=10), 30) if danger else None,
        mind_altering=timer("ibuprofen", now - timedelta(minutes=10), 240) if mind_altering else None,
    )


@pytest.fixture
def decide(engine: PolicyEngine, now: datetime) -> Callable[..., Decision]:
    """decide(household, requester, object, zone="green", **situation fields) -> Decision."""

    def run(
        household: Household, requester: str, obj: str | None, zone: str | None = "green", **kw: Any
    ) -> Decision:
        if zone is not None:
            for key, value in ZONE_READINGS[zone].items():
                kw.setdefault(key, value)
        kw.setdefault("now", now)
        return engine.decide(Situation(household=household, requester=requester, object=obj, **kw))

    return run
