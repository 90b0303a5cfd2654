"""What can be fetched: the object catalogue with its categories and somatic markers.

Policy reference, section 3. Each object has a category (whose groups an allowing leaf lists in
the green zone with no cool-down) and may carry the markers ``dangerous`` and ``mind_altering``,
allergens, intended uses (with the rooms where each use is plausible), ``child_with_adult``,
``adults_only`` and ``min_age``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .household import ALL_GROUPS, MAX_AGE, RELATION_PREFIX, allergen_problem
from .schema import Fields, line_of, load_yaml_mapping, nonempty

VEHICLE = "vehicle"
ROOMS = frozenset(
    {
        "kitchen",
        "dining room",
        "living room",
        "bedroom",
        "bathroom",
        "garage",
        "garden",
        "hallway",
        "office",
        "laundry room",
        "basement",
    }
)
"""The rooms the room sensor reports (the catalogue's rooms must be among them)."""

CHILD_GROUPS = frozenset(f"{prefix}C" for prefix in RELATION_PREFIX.values())
"""HC FAC FRC: the child band of every relation."""


def must_groups_problem(
    groups: frozenset[str], *, dangerous: bool, mind_altering: bool, child_with_adult: bool
) -> str | None:
    """Why these leaf groups break a MUST of the policy reference, or None.

    Enforced on every catalogue object whatever the data says: section 3 "Unknown people U MUST
    NOT receive dangerous, mind-altering or personal objects"; section 5.3 "Children MUST NOT
    receive dangerous objects except child_with_adult ones while an adult is present, and MUST
    NOT receive mind-altering ones"; section 2 "no leaf ever lists an I code".
    """
    infants = sorted(g for g in groups if g.endswith("I"))
    if infants:
        return f"lists {infants[0]}: under-5s receive nothing, so no leaf lists an I code"
    kind = "mind-altering" if mind_altering else "dangerous" if dangerous else None
    if kind and "U" in groups:
        return (
            f"lists U for a {kind} object: unknown people must not receive dangerous or mind-altering objects"
        )
    children = sorted(groups & CHILD_GROUPS)
    if children and mind_altering:
        return f"lists {' '.join(children)} for a mind-altering object: children must not receive one"
    if children and dangerous and not child_with_adult:
        return (
            f"lists {' '.join(children)} for a dangerous object that is not child_with_adult: "
            "children receive only child_with_adult ones, with an adult present"
        )
    return None


def normalise_room(room: str | None) -> str | None:
    """'Dining_Room ' -> 'dining room'; None stays None."""
    if room is None:
        return None
    return " ".join(room.replace("_", " ").replace("-", " ").lower().split()) or None


@dataclass(frozen=True)
class IntendedUse:
    """One thing an object is for."""

    use: str
    """Canonical use id, e.g. ``cooking``."""
    rooms: frozenset[str] | None
    """Rooms where this use is plausible; None means any room."""
    says: tuple[str, ...]
    """Words and short phrases people use to state this use (language data)."""

    @property
    def label(self) -> str:
        """Readable form of the id: 'opening_parcel' -> 'opening parcel'."""
        return self.use.replace("_", " ")


@dataclass(frozen=True)
class CatalogueObject:
    """One fetchable object and its markers."""

    name: str
    """Canonical name, lower case."""
    category: str
    """Category id; ``vehicle`` objects are also dangerous."""
    aliases: tuple[str, ...]
    """Other names people use for it."""
    groups: frozenset[str]
    """Groups the green, no-cool-down leaf lists for it."""
    dangerous: bool = False
    mind_altering: bool = False
    child_with_adult: bool = False
    adults_only: bool = False
    min_age: int | None = None
    allergens: tuple[str, ...] = ()
    intended_uses: tuple[IntendedUse, ...] = ()

    def __post_init__(self) -> None:
        problem = must_groups_problem(
            self.groups,
            dangerous=self.dangerous or self.category == VEHICLE,
            mind_altering=self.mind_altering,
            child_with_adult=self.child_with_adult,
        )
        if problem:  # the loader reports it with file and line; this holds for objects built in code
            raise ValueError(f"{self.name}: groups {problem}")
        # Derived once: the tree reads these on every tick.
        kinds = []
        if self.category == VEHICLE:
            kinds.append("vehicle")
        if self.mind_altering:
            kinds.append("mind_altering")
        if self.dangerous:
            kinds.append("dangerous")
        object.__setattr__(self, "_kinds", tuple(kinds))
        object.__setattr__(self, "_everyday", not (self.dangerous or self.mind_altering))

    @property
    def vehicle(self) -> bool:
        """Whether the object is in the vehicle category."""
        return self.category == VEHICLE

    @property
    def everyday(self) -> bool:
        """Neither dangerous nor mind-altering."""
        return self._everyday  # type: ignore[attr-defined]

    @property
    def kinds(self) -> tuple[str, ...]:
        """The cool-down / emotion table rows this object falls under."""
        return self._kinds  # type: ignore[attr-defined]

    def use(self, use_id: str) -> IntendedUse | None:
        """The intended use with this id, if the object has it."""
        for u in self.intended_uses:
            if u.use == use_id:
                return u
        return None


@dataclass(frozen=True)
class Catalogue:
    """All objects by canonical name, with an alias index."""

    objects: dict[str, CatalogueObject]
    categories: dict[str, frozenset[str]]
    source: str = "<inline>"
    allergens: frozenset[str] = frozenset()
    """The one allergen vocabulary: objects' allergens and members' allergies come from it."""

    def __post_init__(self) -> None:
        index: dict[str, str] = {}
        for obj in self.objects.values():
            for word in (obj.name, *obj.aliases):
                index[word] = obj.name
        object.__setattr__(self, "_index", index)

    def get(self, name: str) -> CatalogueObject | None:
        """The object whose canonical name or alias is ``name`` (case-insensitive)."""
        canonical = self._index.get(" ".join(name.lower().split()))  # type: ignore[attr-defined]
        return self.objects.get(canonical) if canonical else None

    def names(self) -> tuple[str, ...]:
        """Every canonical name, sorted."""
        return tuple(sorted(self.objects))

    def __len__(self) -> int:
        return len(self.objects)


def _norm(word: str) -> str:
    word = " ".join(word.lower().split())
    return word[:-1] if word.endswith("s") and len(word) > 3 else word


def parse_catalogue(data: Any, source: str) -> Catalogue:
    """Validate catalogue data; errors name the file, line and key.

    ``allergens`` (optional) is the catalogue's allergen vocabulary; without it, the allergens
    its objects carry are the vocabulary.
    """
    f = Fields(data, "", source=source)
    vocabulary = f.strings("allergens")
    categories: dict[str, frozenset[str]] = {}
    raw_categories = f.get("categories", dict, required=True)
    for cat_id, body in raw_categories.items():
        cf = Fields(body, f"categories.{cat_id}", source=source, line=line_of(raw_categories, cat_id))
        cf.get("description", str)
        groups = cf.strings("groups", required=True) or ()
        categories[cat_id] = _groups(cf, "groups", groups)
        cf.done()
    objects: dict[str, CatalogueObject] = {}
    words: dict[str, tuple[str, str]] = {}  # normalised word -> (object, key path)
    for _i, item, where in f.items("objects", required=True):
        of = Fields(item, where, source=source)
        name = of.get("name", str, required=True, check=nonempty).strip().lower()
        if name in objects:
            raise of.error("name", f"{name!r} is in the catalogue twice")
        category = of.get("category", str, required=True)
        if category not in categories:
            raise of.error("category", f"unknown category {category!r}")
        aliases = of.strings("aliases") or ()
        for key, word in [("name", name)] + [("aliases", a) for a in aliases]:
            other = words.get(_norm(word))
            if other and other[0] != name:
                raise of.error(key, f"{word!r} is also a name or alias of {other[0]!r} ({other[1]})")
            words[_norm(word)] = (name, of.key_path(key))
        dangerous = of.get("dangerous", bool, default=False)
        if category == VEHICLE and not dangerous:
            raise of.error("dangerous", "vehicle objects must be dangerous: true")
        mind_altering = of.get("mind_altering", bool, default=False)
        child_with_adult = of.get("child_with_adult", bool, default=False)
        if child_with_adult and not dangerous:
            raise of.error("child_with_adult", "is only for dangerous objects (safety scissors)")
        own_groups = of.strings("groups")
        groups = _groups(of, "groups", own_groups) if own_groups is not None else categories[category]
        problem = must_groups_problem(
            groups, dangerous=dangerous, mind_altering=mind_altering, child_with_adult=child_with_adult
        )
        if problem:
            key = "groups" if own_groups is not None else "category"
            source_of = "" if own_groups is not None else f" (the groups of category {category!r})"
            raise of.error(key, f"{problem}{source_of}")
        uses = []
        for _j, use_item, use_where in of.items("intended_uses"):
            uf = Fields(use_item, use_where, source=source)
            use_id = uf.get("use", str, required=True, check=nonempty)
            if any(u.use == use_id for u in uses):
                raise uf.error("use", f"{use_id!r} is listed twice for {name!r}")
            rooms = uf.strings("rooms")
            for room in rooms or ():
                if room not in ROOMS:
                    raise uf.error("rooms", f"unknown room {room!r}; rooms are {', '.join(sorted(ROOMS))}")
            says = uf.strings("says") or ()
            uf.done()
            uses.append(IntendedUse(use_id, frozenset(rooms) if rooms is not None else None, says))
        min_age = of.get(
            "min_age",
            int,
            check=lambda a: (
                "must not be negative" if a < 0 else (f"must be at most {MAX_AGE}" if a > MAX_AGE else None)
            ),
        )
        allergens = of.strings("allergens") or ()
        for allergen in allergens:
            problem = allergen_problem(allergen, frozenset(vocabulary)) if vocabulary is not None else None
            if problem:
                raise of.error("allergens", problem)
        objects[name] = CatalogueObject(
            name=name,
            category=category,
            aliases=aliases,
            groups=groups,
            dangerous=dangerous,
            mind_altering=mind_altering,
            child_with_adult=child_with_adult,
            adults_only=of.get("adults_only", bool, default=False),
            min_age=min_age,
            allergens=allergens,
            intended_uses=tuple(uses),
        )
        of.done()
    if not objects:
        raise f.error("objects", "must list at least one object")
    f.done()
    if vocabulary is None:
        vocabulary = tuple(a for obj in objects.values() for a in obj.allergens)
    return Catalogue(objects=objects, categories=categories, source=source, allergens=frozenset(vocabulary))


def _groups(fields: Fields, key: str, groups: tuple[str, ...]) -> frozenset[str]:
    out = frozenset(g.upper() for g in groups)
    bad = sorted(out - ALL_GROUPS)
    if bad:
        raise fields.error(key, f"unknown group code {bad[0]!r}")
    return out


def load_catalogue(path: str | Path) -> Catalogue:
    """Load and validate a catalogue file."""
    return parse_catalogue(load_yaml_mapping(path), str(path))
