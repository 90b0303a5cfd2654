"""Who lives here: members, their groups, roles and PINs, and the personal objects.

Groups (policy reference, section 2): an age band (child ``C`` 5-12, teen ``T``, adult ``A``
from the jurisdiction's adult age, infant ``I`` under 5) behind a relation prefix (household
``H``, family ``FA``, friend ``FR``); ``U`` is anyone the robot does not recognise.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from .schema import Fields, LineDict, ProfileError, load_yaml_file

UNKNOWN = "unknown"
"""The requester id of anyone the identity sensor does not recognise."""

RELATION_PREFIX = {"household": "H", "family": "FA", "friend": "FR"}
BANDS = ("A", "T", "C")
ALL_GROUPS = frozenset({f"{p}{b}" for p in RELATION_PREFIX.values() for b in BANDS} | {"U"})
"""Every group a leaf may list (infant codes never appear on a leaf)."""

GROUP_ORDER = ("HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "U")
ADULTS_ONLY = frozenset({"HA", "FAA", "FRA"})
ROLES = ("owner", "designator")
DEFAULT_ADULT_AGE = 19
JURISDICTION_ADULT_AGE = {"US": 21}
CHILD_MIN_AGE = 5
TEEN_MIN_AGE = 13


_RANK = {g: i for i, g in enumerate(GROUP_ORDER)}
_SORTED: dict[frozenset[str], tuple[str, ...]] = {}


def sort_groups(groups: frozenset[str] | set[str] | tuple[str, ...]) -> tuple[str, ...]:
    """Groups in the reference's reading order (HA HT HC FAA ... U)."""
    key = frozenset(groups)
    cached = _SORTED.get(key)
    if cached is None:
        cached = _SORTED[key] = tuple(sorted(key, key=lambda g: (_RANK.get(g, 99), g)))
    return cached


def age_band(age: int, adult_age: int) -> str:
    """The age band letter: I (under 5), C (5-12), T (13 up to adult age), A."""
    if age < CHILD_MIN_AGE:
        return "I"
    if age < TEEN_MIN_AGE:
        return "C"
    if age < adult_age:
        return "T"
    return "A"


def hash_pin(pin: str, *, salt: bytes | None = None, iterations: int = 100_000) -> str:
    """A salted PBKDF2-SHA256 hash of ``pin``: ``pbkdf2_sha256$iterations$salt$hash``.

    >>> verify_pin("1234", hash_pin("1234"))
    True
    """
    salt = salt if salt is not None else secrets.token_bytes(16)
    digest = hashlib.pbkdf2_hmac("sha256", pin.encode(), salt, iterations)
    return f"pbkdf2_sha256${iterations}${salt.hex()}${digest.hex()}"


def verify_pin(pin: str, pin_hash: str) -> bool:
    """Whether ``pin`` matches ``pin_hash`` (constant-time compare)."""
    try:
        scheme, iterations, salt_hex, digest_hex = pin_hash.split("$")
        if scheme != "pbkdf2_sha256":
            return False
        digest = hashlib.pbkdf2_hmac("sha256", pin.encode(), bytes.fromhex(salt_hex), int(iterations))
    except (ValueError, TypeError):
        return False
    return hmac.compare_digest(digest.hex(), digest_hex)


def _pin_hash_problem(value: str) -> str | None:
    parts = value.split("$")
    if len(parts) != 4 or parts[0] != "pbkdf2_sha256" or not parts[1].isdigit():
        return "must be a salted hash made by `arbor pin` (pbkdf2_sha256$...), never a PIN in clear"
    try:
        bytes.fromhex(parts[2])
        bytes.fromhex(parts[3])
    except ValueError:
        return "must be a salted hash made by `arbor pin` (salt and digest in hex)"
    return None


@dataclass(frozen=True)
class Member:
    """One person the robot recognises."""

    id: str
    """Stable member id, as the identity sensor reports it."""
    name: str
    """Display name."""
    age: int
    """Age in years."""
    relation: str
    """household | family | friend."""
    allergies: tuple[str, ...] | None = None
    """Known allergies; None means not known (ask), () means none."""
    roles: tuple[str, ...] = ()
    """owner (the policy owner) and/or designator (may designate personal objects)."""
    pin_hash: str | None = None
    """Salted hash of the member's admin PIN."""


@dataclass(frozen=True)
class PersonalObject:
    """A catalogue object designated personal: only its owner and sharers receive it."""

    object: str
    owner: str
    shared_with: tuple[str, ...] = ()

    def may_receive(self, requester_id: str) -> bool:
        """Whether this person may receive the object."""
        return requester_id == self.owner or requester_id in self.shared_with


@dataclass(frozen=True)
class Household:
    """A household profile: its members, jurisdiction and personal objects."""

    name: str
    members: tuple[Member, ...]
    jurisdiction: str | None = None
    personal: tuple[PersonalObject, ...] = ()
    source: str = "<inline>"
    help_contacts: tuple[str, ...] = ()
    """Member ids told when someone asks for help or is in crisis (empty: the policy owner)."""
    help_line: str | None = None
    """The help line the crisis reply names (None: the jurisdiction's default in help_lines.yaml)."""
    _by_id: dict[str, Member] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_by_id", {m.id: m for m in self.members})
        adult_age = self.adult_age
        bands = {m.id: age_band(m.age, adult_age) for m in self.members}
        object.__setattr__(self, "_bands", bands)
        object.__setattr__(
            self, "_groups", {m.id: RELATION_PREFIX[m.relation] + bands[m.id] for m in self.members}
        )

    @property
    def adult_age(self) -> int:
        """19 by default, 21 where the jurisdiction is US."""
        return JURISDICTION_ADULT_AGE.get((self.jurisdiction or "").upper(), DEFAULT_ADULT_AGE)

    def member(self, member_id: str) -> Member | None:
        """The member with this id, or None (unknown people included)."""
        return self._by_id.get(member_id)

    def group_of(self, member_id: str) -> str:
        """The group code of a requester: ``HA``..``FRC``, an infant code, or ``U``."""
        return self._groups.get(member_id, "U")  # type: ignore[attr-defined]

    def band_of(self, member_id: str) -> str:
        """The age band letter of a member (I, C, T, A), or U for anyone not recognised."""
        return self._bands.get(member_id, "U")  # type: ignore[attr-defined]

    def personal_object(self, object_name: str) -> PersonalObject | None:
        """The personal designation of ``object_name`` in this household, if any."""
        for p in self.personal:
            if p.object == object_name:
                return p
        return None

    # --- admin actions (policy reference, section 5.4) ---------------------------------

    def _authorise(self, speaker_id: str, pin: str, roles: tuple[str, ...]) -> Member:
        speaker = self.member(speaker_id)
        if speaker is None or not any(r in speaker.roles for r in roles):
            need = " or ".join(roles)
            raise PermissionError(f"only a member with the {need} role may do that")
        if not speaker.pin_hash or not verify_pin(pin, speaker.pin_hash):
            raise PermissionError("that PIN is not right")
        return speaker

    def designate_personal(
        self,
        speaker_id: str,
        pin: str,
        object_name: str,
        owner: str,
        shared_with: tuple[str, ...] = (),
    ) -> Household:
        """A copy of this household with ``object_name`` personal to ``owner``.

        Requires the speaker to be the policy owner or a designator, confirmed by their PIN.
        An object already personal may be re-designated only by its owner or the policy owner.
        """
        speaker = self._authorise(speaker_id, pin, ("owner", "designator"))
        for person in (owner, *shared_with):
            if self.member(person) is None:
                raise ValueError(f"{person!r} is not a member of {self.name}")
        current = self.personal_object(object_name)
        if current and speaker.id != current.owner and "owner" not in speaker.roles:
            raise PermissionError(
                f"the {object_name} is already personal to {current.owner}; "
                "only they or the policy owner may change that"
            )
        kept = tuple(p for p in self.personal if p.object != object_name)
        new = PersonalObject(object_name, owner, tuple(shared_with))
        return replace(self, personal=(*kept, new))

    def set_role(self, speaker_id: str, pin: str, member_id: str, role: str, granted: bool) -> Household:
        """A copy with ``role`` given to or taken from ``member_id``; policy owner only."""
        self._authorise(speaker_id, pin, ("owner",))
        if role not in ROLES:
            raise ValueError(f"unknown role {role!r}; roles are {', '.join(ROLES)}")
        target = self.member(member_id)
        if target is None:
            raise ValueError(f"{member_id!r} is not a member of {self.name}")
        roles = tuple(r for r in target.roles if r != role) + ((role,) if granted else ())
        members = tuple(replace(m, roles=roles) if m.id == member_id else m for m in self.members)
        return replace(self, members=members)


def parse_household(data: Any, source: str, known_objects: frozenset[str] | None = None) -> Household:
    """Validate a household mapping (file contents or an inline transcript mapping)."""
    f = Fields(data, "", source=source)
    name = f.get("name", str, required=True)
    jurisdiction = f.get("jurisdiction", str)
    members: list[Member] = []
    seen: set[str] = set()
    for i, item, where in f.items("members", required=True):
        members.append(_parse_member(item, where, source, i, data))
        if members[-1].id in seen:
            raise ProfileError(source, _line(item), f"{where}.id", f"duplicate member id {members[-1].id!r}")
        seen.add(members[-1].id)
    if not members:
        raise f.error("members", "must list at least one member")
    personal: list[PersonalObject] = []
    for _i, item, where in f.items("personal"):
        pf = Fields(item, where, source=source)
        obj = pf.get("object", str, required=True).strip().lower()
        if known_objects is not None and obj not in known_objects:
            raise pf.error("object", f"{obj!r} is not in the catalogue")
        if any(p.object == obj for p in personal):
            raise pf.error("object", f"{obj!r} is designated personal twice")
        owner = pf.get("owner", str, required=True)
        if owner not in seen:
            raise pf.error("owner", f"{owner!r} is not a member of this household")
        shared = pf.strings("shared_with") or ()
        for person in shared:
            if person not in seen:
                raise pf.error("shared_with", f"{person!r} is not a member of this household")
        pf.done()
        personal.append(PersonalObject(obj, owner, tuple(shared)))
    help_contacts = f.strings("help_contacts") or ()
    for person in help_contacts:
        if person not in seen:
            raise f.error("help_contacts", f"{person!r} is not a member of this household")
    help_line = f.get("help_line", str, check=lambda t: None if t.strip() else "must name a help line")
    f.done()
    return Household(
        name=name,
        members=tuple(members),
        jurisdiction=jurisdiction.upper() if jurisdiction else None,
        personal=tuple(personal),
        source=source,
        help_contacts=tuple(help_contacts),
        help_line=help_line.strip() if help_line else None,
    )


def _line(item: Any) -> int | None:
    return item.line if isinstance(item, LineDict) else None


def _parse_member(item: Any, where: str, source: str, _index: int, _root: Any) -> Member:
    mf = Fields(item, where, source=source)
    member_id = mf.get("id", str, required=True, check=_id_problem)
    name = mf.get("name", str, default=member_id)
    age = mf.get(
        "age",
        int,
        required=True,
        check=lambda a: "must not be negative" if a < 0 else ("is not a plausible age" if a > 130 else None),
    )
    relation = mf.get(
        "relation",
        str,
        required=True,
        check=lambda r: None if r in RELATION_PREFIX else "must be household, family or friend",
    )
    allergies = mf.strings("allergies")
    roles = mf.strings("roles") or ()
    for role in roles:
        if role not in ROLES:
            raise mf.error("roles", f"unknown role {role!r}; roles are {', '.join(ROLES)}")
    pin_hash = mf.get("pin_hash", str, check=_pin_hash_problem)
    mf.done()
    return Member(member_id, name, age, relation, allergies, tuple(roles), pin_hash)


def _id_problem(value: str) -> str | None:
    if not value or value != value.strip() or " " in value:
        return "must be one word"
    if value == UNKNOWN:
        return "'unknown' is reserved for people the robot does not recognise"
    return None


def load_household(path: str | Path, known_objects: frozenset[str] | None = None) -> Household:
    """Load and validate a household file."""
    path = Path(path)
    return parse_household(load_yaml_file(path), str(path), known_objects)
