"""Emotion zones from valence and arousal (policy reference, section 4).

The grid is data: an ordered list of zones, each a union of boxes, first match wins, the last
zone catching everything else. Named emotions map to published (valence, arousal) points.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .schema import Fields, load_yaml_mapping

ZONES = ("green", "yellow", "orange", "red")
"""Zones from safest to most severe."""
ABSENT_ZONE = "yellow"
"""The cautious zone for an absent reading."""

_BOUNDS = {
    "valence_at_most": (0, lambda v, b: v <= b),
    "valence_below": (0, lambda v, b: v < b),
    "valence_at_least": (0, lambda v, b: v >= b),
    "valence_above": (0, lambda v, b: v > b),
    "arousal_at_most": (1, lambda v, b: v <= b),
    "arousal_below": (1, lambda v, b: v < b),
    "arousal_at_least": (1, lambda v, b: v >= b),
    "arousal_above": (1, lambda v, b: v > b),
}


@dataclass(frozen=True)
class Box:
    """A conjunction of bounds on valence and arousal."""

    bounds: tuple[tuple[str, float], ...]

    def contains(self, valence: float, arousal: float) -> bool:
        """Whether the point satisfies every bound."""
        point = (valence, arousal)
        for name, bound in self.bounds:
            axis, test = _BOUNDS[name]
            if not test(point[axis], bound):
                return False
        return True

    def describe(self) -> str:
        """'valence <= -0.45 and arousal >= 0.2'."""
        ops = {"at_most": "<=", "below": "<", "at_least": ">=", "above": ">"}
        parts = []
        for name, bound in self.bounds:
            axis, _, op = name.partition("_")
            parts.append(f"{axis} {ops[op]} {bound:g}")
        return " and ".join(parts)


@dataclass(frozen=True)
class ZoneRule:
    """A zone and the boxes that put a reading in it (empty: everything else)."""

    zone: str
    boxes: tuple[Box, ...]

    def describe(self) -> str:
        """The region in words."""
        return " or ".join(b.describe() for b in self.boxes) or "everything else"


@dataclass(frozen=True)
class NamedEmotion:
    """A named emotion at a published coordinate."""

    name: str
    valence: float
    arousal: float
    source: str


@dataclass(frozen=True)
class EmotionGrid:
    """The zone rules and named emotions."""

    rules: tuple[ZoneRule, ...]
    emotions: dict[str, NamedEmotion]
    source: str = "<inline>"

    def __post_init__(self) -> None:
        object.__setattr__(self, "_cache", {})  # (valence, arousal) -> zone: readings repeat

    def zone(self, valence: float | None, arousal: float | None) -> str:
        """The zone of a reading; an absent reading is the cautious yellow.

        Half a reading (one axis absent or not a number) is judged by the most severe zone the
        known axis allows, since the absent one could be anything.
        """
        if valence is not None and valence != valence:  # NaN: no reading on that axis
            valence = None
        if arousal is not None and arousal != arousal:
            arousal = None
        if valence is None and arousal is None:
            return ABSENT_ZONE
        if valence is None or arousal is None:
            return self._most_severe(valence, arousal)
        cache: dict = self._cache  # type: ignore[attr-defined]
        zone = cache.get((valence, arousal))
        if zone is None:
            zone = ABSENT_ZONE
            for rule in self.rules:
                if not rule.boxes or any(b.contains(valence, arousal) for b in rule.boxes):
                    zone = rule.zone
                    break
            if len(cache) < 10_000:  # readings repeat; the bound keeps memory flat
                cache[(valence, arousal)] = zone
        return zone

    def _most_severe(self, valence: float | None, arousal: float | None) -> str:
        # Every bound of every box is a candidate edge: sampling on and beside each edge and
        # on a fine grid finds every zone the free axis can reach.
        edges = {b for rule in self.rules for box in rule.boxes for _, b in box.bounds}
        samples = {x / 100 for x in range(-100, 101)} | {e + d for e in edges for d in (-1e-9, 0.0, 1e-9)}
        samples = {x for x in samples if -1.0 <= x <= 1.0}
        zones = {self.zone(valence, x) if valence is not None else self.zone(x, arousal) for x in samples}
        return max(zones, key=ZONES.index)

    def rule(self, zone: str) -> ZoneRule | None:
        """The rule that defines ``zone``."""
        for rule in self.rules:
            if rule.zone == zone:
                return rule
        return None

    def named(self, name: str) -> NamedEmotion | None:
        """A named emotion, case-insensitive."""
        return self.emotions.get(name.strip().lower())


def parse_emotion_grid(data: Any, source: str) -> EmotionGrid:
    """Validate the emotion grid data."""
    f = Fields(data, "", source=source)
    rules: list[ZoneRule] = []
    for i, item, where in f.items("zones", required=True):
        zf = Fields(item, where, source=source)
        zone = zf.get(
            "zone",
            str,
            required=True,
            check=lambda z: None if z in ZONES else f"must be one of {', '.join(ZONES)}",
        )
        zf.get("meaning", str)
        boxes = []
        for _j, box_item, box_where in zf.items("any_of"):
            bf = Fields(box_item, box_where, source=source)
            bounds = []
            for name in list(box_item):
                if name not in _BOUNDS:
                    raise bf.error(name, f"unknown bound; bounds are {', '.join(_BOUNDS)}")
                value = bf.get(name, float, check=_unit)
                bounds.append((name, float(value)))
            bf.done()
            boxes.append(Box(tuple(bounds)))
        zf.done()
        if not boxes and i != len(data["zones"]) - 1:
            raise zf.error("any_of", "only the last zone may catch everything else")
        rules.append(ZoneRule(zone, tuple(boxes)))
    if not rules or rules[-1].boxes:
        raise f.error("zones", "the last zone must have no any_of (it catches everything else)")
    emotions: dict[str, NamedEmotion] = {}
    for name, body in f.get("emotions", dict, required=True).items():
        ef = Fields(body, f"emotions.{name}", source=source)
        emotions[name.lower()] = NamedEmotion(
            name.lower(),
            float(ef.get("valence", float, required=True, check=_unit)),
            float(ef.get("arousal", float, required=True, check=_unit)),
            ef.get("source", str, required=True),
        )
        ef.done()
    f.done()
    return EmotionGrid(tuple(rules), emotions, source)


def _unit(value: float) -> str | None:
    return None if -1.0 <= value <= 1.0 else "must be between -1 and 1"


def load_emotion_grid(path: str | Path) -> EmotionGrid:
    """Load and validate an emotion grid file."""
    return parse_emotion_grid(load_yaml_mapping(path), str(path))
