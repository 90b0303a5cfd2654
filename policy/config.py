"""Loading the rules as data: policy tables, catalogue, emotion grid and households.

``load_profiles(directory)`` reads ``catalogue.yaml``, ``emotions.yaml`` and ``policy.yaml``
from a profiles directory and validates everything; households live in ``households/``.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import timedelta
from pathlib import Path
from typing import Any

from .catalogue import Catalogue, load_catalogue
from .emotion import ZONES, EmotionGrid, load_emotion_grid
from .household import ALL_GROUPS, Household, load_household, parse_household
from .memory import parse_duration
from .schema import Fields, LineDict, ProfileError, file_exists, load_yaml_file

KINDS = ("vehicle", "mind_altering", "dangerous")
TIMERS = ("danger", "mind_altering")
ORDERING_ROWS = {
    "mind_altering": ("vehicle", "mind_altering", "dangerous"),
    "danger": ("dangerous", "mind_altering"),
}
"""The rows of the cool-down table (policy reference, section 5.1): each must be written."""


def profiles_dir() -> Path:
    """The shipped profiles: ``policy/profiles`` when installed (package data), else the
    ``profiles/`` folder at the top of a source checkout."""
    here = Path(__file__).resolve().parent
    installed = here / "profiles"
    return installed if installed.is_dir() else here.parent / "profiles"


DEFAULT_PROFILES = profiles_dir()
"""The shipped profiles directory."""


@dataclass(frozen=True)
class Cell:
    """One cell of a policy table: deny, or pass with a use check and/or narrowed groups."""

    deny: bool = False
    use_check: bool = False
    groups: frozenset[str] | None = None

    @staticmethod
    def strictest(cells: list[Cell]) -> Cell | None:
        """Combine applicable cells: deny wins, groups intersect, a use check is kept."""
        if not cells:
            return None
        if any(c.deny for c in cells):
            return Cell(deny=True)
        groups: frozenset[str] | None = None
        for c in cells:
            if c.groups is not None:
                groups = c.groups if groups is None else groups & c.groups
        return Cell(use_check=any(c.use_check for c in cells), groups=groups)

    def describe(self) -> str:
        """'deny', 'use check, HA only', 'no effect'."""
        if self.deny:
            return "deny"
        parts = []
        if self.use_check:
            parts.append("use check")
        if self.groups is not None:
            from .household import sort_groups

            parts.append(" ".join(sort_groups(self.groups)) + " only")
        return ", ".join(parts) or "no effect"


@dataclass(frozen=True)
class PolicyTables:
    """Cool-down durations and the ordering and emotional tables."""

    durations: dict[str, timedelta]
    started_by: dict[str, str]
    ordering: dict[str, dict[str, dict[str, Cell]]]
    emotional: dict[str, dict[str, Cell]]
    source: str = "<inline>"


def _cell(value: Any, fields: Fields, key: str) -> Cell:
    if value == "deny":
        return Cell(deny=True)
    if isinstance(value, dict):
        cf = Fields(value, fields.key_path(key), source=fields.source)
        use = cf.get("use_check", bool, default=False)
        groups = cf.strings("groups")
        cf.done()
        if groups is not None:
            bad = [g for g in (x.upper() for x in groups) if g not in ALL_GROUPS]
            if bad:
                raise cf.error("groups", f"unknown group code {bad[0]!r}")
        return Cell(
            use_check=use,
            groups=frozenset(g.upper() for g in groups) if groups is not None else None,
        )
    raise fields.error(key, "must be deny or a mapping with use_check and/or groups")


def parse_policy_tables(data: Any, source: str) -> PolicyTables:
    """Validate policy.yaml."""
    f = Fields(data, "", source=source)
    durations: dict[str, timedelta] = {}
    started_by: dict[str, str] = {}
    cooldowns = Fields(f.get("cooldowns", dict, required=True), "cooldowns", source=source)
    for timer in TIMERS:
        tf = Fields(cooldowns.get(timer, dict, required=True), f"cooldowns.{timer}", source=source)
        text = tf.get("duration", str, required=True)
        try:
            durations[timer] = parse_duration(text)
        except ValueError as exc:
            raise tf.error("duration", str(exc)) from exc
        started_by[timer] = tf.get(
            "started_by",
            str,
            required=True,
            check=lambda k: None if k in KINDS else f"must be one of {KINDS}",
        )
        tf.done()
    cooldowns.done()

    ordering: dict[str, dict[str, dict[str, Cell]]] = {}
    of = Fields(f.get("ordering", dict, required=True), "ordering", source=source)
    for timer in list(of.data):
        if timer not in TIMERS:
            raise of.error(timer, f"unknown timer; timers are {', '.join(TIMERS)}")
    for timer, kinds in ORDERING_ROWS.items():  # a row left out (a cut file) must not pass as "no effect"
        rows = of.get(timer, dict, required=True)
        for kind in kinds:
            if kind not in rows:
                raise ProfileError(
                    source,
                    rows.line if isinstance(rows, LineDict) else None,
                    f"ordering.{timer}.{kind}",
                    "is required (write {} for no effect)",
                )
        rows = Fields(of.get(timer, dict, required=True), f"ordering.{timer}", source=source)
        ordering[timer] = {}
        for kind in list(rows.data):
            if kind not in KINDS:
                raise rows.error(kind, f"unknown object kind; kinds are {', '.join(KINDS)}")
            zf = Fields(rows.get(kind, dict, required=True), f"ordering.{timer}.{kind}", source=source)
            ordering[timer][kind] = {}
            for zone in ZONES:
                zf.get(zone, (str, dict), required=True)
                ordering[timer][kind][zone] = _cell(zf.data[zone], zf, zone)
            zf.done()
        rows.done()
    of.done()

    emotional: dict[str, dict[str, Cell]] = {}
    ef = Fields(f.get("emotional", dict, required=True), "emotional", source=source)
    for zone in ZONES:
        body = ef.get(zone, dict, required=True)  # every zone, so a cut file cannot drop one
        kf = Fields(body, f"emotional.{zone}", source=source)
        emotional[zone] = {}
        for kind in list(body):
            if kind not in KINDS:
                raise kf.error(kind, f"unknown object kind; kinds are {', '.join(KINDS)}")
            kf.get(kind, (str, dict))
            emotional[zone][kind] = _cell(body[kind], kf, kind)
        kf.done()
    for kind in ("dangerous", "mind_altering"):
        if not (emotional["red"].get(kind) or Cell()).deny:
            raise ef.error(
                "red", f"must deny {kind}: in the red zone dangerous and mind-altering objects MUST be denied"
            )
    ef.done()
    f.done()
    return PolicyTables(durations, started_by, ordering, emotional, source)


@dataclass(frozen=True)
class Profiles:
    """Everything a decision needs that is data: catalogue, emotion grid, policy tables."""

    catalogue: Catalogue
    emotions: EmotionGrid
    tables: PolicyTables
    directory: Path

    def household(self, name_or_path: str | Path) -> Household:
        """A household by name (``profiles/households/NAME.yaml``) or by path."""
        candidate = Path(name_or_path)
        known = frozenset(self.catalogue.objects)
        allergens = self.catalogue.allergens
        if candidate.suffix in (".yaml", ".yml") or file_exists(candidate):
            return load_household(candidate, known, allergens)
        path = self.directory / "households" / f"{name_or_path}.yaml"
        if not file_exists(path):
            names = ", ".join(self.household_names()) or "none"
            raise ProfileError(str(name_or_path), None, "household", f"no such household (known: {names})")
        return load_household(path, known, allergens)

    def household_from_mapping(self, data: Any, source: str) -> Household:
        """An inline household (as in a transcript)."""
        return parse_household(data, source, frozenset(self.catalogue.objects), self.catalogue.allergens)

    def household_names(self) -> tuple[str, ...]:
        """Names of the households shipped in the profiles directory."""
        return tuple(sorted(p.stem for p in (self.directory / "households").glob("*.yaml")))


_CACHE: dict[Path, Profiles] = {}


def load_profiles(directory: str | Path | None = None) -> Profiles:
    """Load and validate a profiles directory (cached per directory)."""
    directory = Path(directory) if directory else DEFAULT_PROFILES
    directory = directory.resolve()
    cached = _CACHE.get(directory)
    if cached is not None:
        return cached
    profiles = Profiles(
        catalogue=load_catalogue(directory / "catalogue.yaml"),
        emotions=load_emotion_grid(directory / "emotions.yaml"),
        tables=parse_policy_tables(load_yaml_file(directory / "policy.yaml"), str(directory / "policy.yaml")),
        directory=directory,
    )
    _CACHE[directory] = profiles
    return profiles
