"""Who lives here: members, their groups, roles and PINs, and the personal objects.

Groups (policy reference, section 2): an age band (child ``C`` 5-12, teen ``T``, adult ``A``
from the jurisdiction's adult age, infant ``I`` under 5) behind a relation prefix (household
``H``, family ``FA``, friend ``FR``); ``U`` is anyone the robot does not recognise.
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import hmac
import secrets
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from .schema import Fields, LineDict, ProfileError, load_yaml_file, nonempty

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
MAX_AGE = 130
PIN_ITERATIONS = 100_000
"""PBKDF2 iterations ``arbor pin`` uses; a stored hash must use at least as many."""
PIN_MAX_ITERATIONS = 5_000_000
"""More than this would make each PIN check a denial of service (seconds of CPU)."""
PIN_SALT_BYTES = 16
"""Salt length ``arbor pin`` uses; a stored hash must have at least as long a salt."""
_PIN_DIGEST_BYTES = 32  # SHA-256
_ISO3166 = Path(__file__).resolve().parent / "iso3166.tsv"


_RANK = {g: i for i, g in enumerate(GROUP_ORDER)}
_SORTED: dict[frozenset[str], tuple[str, ...]] = {}


def sort_groups(groups: frozenset[str] | set[str] | tuple[str, ...]) -> tuple[str, ...]:
    """Groups in the reference's reading order (HA HT HC FAA ... U)."""
    key = frozenset(groups)
    cached = _SORTED.get(key)
    if cached is None:
        cached = _SORTED[key] = tuple(sorted(key, key=lambda g: (_RANK.get(g, 99), g)))
    return cached


def adult_age_for(jurisdiction: str | None) -> int:
    """The adult age in a jurisdiction (section 2): 19 by default, 21 in the US."""
    return JURISDICTION_ADULT_AGE.get((jurisdiction or "").strip().upper(), DEFAULT_ADULT_AGE)


def age_band(age: int, adult_age: int) -> str:
    """The age band letter: I (under 5), C (5-12), T (13 up to adult age), A."""
    if age < CHILD_MIN_AGE:
        return "I"
    if age < TEEN_MIN_AGE:
        return "C"
    if age < adult_age:
        return "T"
    return "A"


def hash_pin(pin: str, *, salt: bytes | None = None, iterations: int = PIN_ITERATIONS) -> str:
    """A salted PBKDF2-SHA256 hash of ``pin``: ``pbkdf2_sha256$iterations$salt$hash``.

    >>> verify_pin("1234", hash_pin("1234"))
    True
    """
    salt = salt if salt is not None else secrets.token_bytes(PIN_SALT_BYTES)
    digest = hashlib.pbkdf2_hmac("sha256", pin.encode(), salt, iterations)
    return f"pbkdf2_sha256${iterations}${salt.hex()}${digest.hex()}"


def verify_pin(pin: str, pin_hash: str) -> bool:
    """Whether ``pin`` matches ``pin_hash`` (constant-time compare)."""
    try:
        scheme, iterations, salt_hex, digest_hex = pin_hash.split("$")
        if scheme != "pbkdf2_sha256" or not 0 < int(iterations) <= PIN_MAX_ITERATIONS:
            return False
        digest = hashlib.pbkdf2_hmac("sha256", pin.encode(), bytes.fromhex(salt_hex), int(iterations))
    except (ValueError, TypeError):
        return False
    return hmac.compare_digest(digest.hex(), digest_hex)


def _pin_hash_problem(value: str) -> str | None:
    made_by = "must be a salted hash made by `arbor pin` (pbkdf2_sha256$iterations$salt$digest)"
    parts = value.split("$")
    if len(parts) != 4 or parts[0] != "pbkdf2_sha256" or not parts[1].isdigit() or len(parts[1]) > 9:
        return f"{made_by}, never a PIN in clear"
    try:
        salt, digest = bytes.fromhex(parts[2]), bytes.fromhex(parts[3])
    except ValueError:
        return f"{made_by}: salt and digest in hex"
    iterations = int(parts[1])
    if iterations < PIN_ITERATIONS:
        return f"uses {iterations} iterations; `arbor pin` uses {PIN_ITERATIONS} and fewer are refused"
    if iterations > PIN_MAX_ITERATIONS:
        return f"uses {iterations} iterations; at most {PIN_MAX_ITERATIONS} (each check must stay quick)"
    if len(salt) < PIN_SALT_BYTES:
        return (
            f"has a {len(salt)}-byte salt; `arbor pin` makes {PIN_SALT_BYTES} bytes and shorter are refused"
        )
    if len(digest) != _PIN_DIGEST_BYTES:
        return f"has a {len(digest)}-byte digest; a PBKDF2-SHA256 digest is {_PIN_DIGEST_BYTES} bytes"
    return None


@functools.cache
def _countries() -> tuple[frozenset[str], dict[str, str], dict[str, str]]:
    """ISO 3166-1 alpha-2 codes, alpha-3 -> alpha-2, and lower-case name -> alpha-2."""
    alpha2: set[str] = set()
    alpha3: dict[str, str] = {}
    names: dict[str, str] = {}
    for line in _ISO3166.read_text(encoding="utf-8").splitlines():
        if line and not line.startswith("#"):
            code2, code3, name = line.split("\t")
            alpha2.add(code2)
            alpha3[code3] = code2
            names[name.lower()] = code2
    return frozenset(alpha2), alpha3, names


def jurisdiction_problem(value: str) -> str | None:
    """Why ``value`` is not an ISO 3166-1 alpha-2 code (with the code meant, if clear), or None."""
    alpha2, alpha3, names = _countries()
    code = value.strip().upper()
    if code in alpha2:
        return None
    guess = alpha3.get(code) or names.get(value.strip().lower())
    if guess is None and code[:2] in alpha2 and code[2:3] in ("-", "_"):  # US-CA: a subdivision
        guess = code[:2]
    if guess is None:
        close = difflib.get_close_matches(value.strip().lower(), list(names), n=1, cutoff=0.75)
        guess = names[close[0]] if close else None
    hint = f"; did you mean {guess}?" if guess else ""
    return f"{value!r} is not an ISO 3166-1 alpha-2 country code (such as US, CA, GB){hint}"


def allergen_problem(value: str, vocabulary: frozenset[str]) -> str | None:
    """Why ``value`` names no allergen of the catalogue's list (with the nearest), or None."""
    if value in vocabulary:
        return None
    close = difflib.get_close_matches(value, sorted(vocabulary), n=1, cutoff=0.6)
    hint = f"; did you mean {close[0]}?" if close else ""
    known = ", ".join(sorted(vocabulary)) or "none"
    return f"{value!r} is not an allergen the catalogue knows{hint} (known: {known})"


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
        return adult_age_for(self.jurisdiction)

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


def parse_household(
    data: Any,
    source: str,
    known_objects: frozenset[str] | None = None,
    allergens: frozenset[str] | None = None,
) -> Household:
    """Validate a household mapping (file contents or an inline transcript mapping).

    ``known_objects`` and ``allergens`` are the catalogue's names and allergen list: personal
    objects and members' allergies must come from them (a typo such as ``peanut`` would
    otherwise silently match nothing, and the peanut butter would be granted).
    """
    f = Fields(data, "", source=source)
    name = f.get("name", str, required=True, check=nonempty)
    if isinstance(data.get("jurisdiction"), bool):
        f.has("jurisdiction")
        raise f.error(
            "jurisdiction",
            "must be a country code in quotes ('NO' for Norway): YAML reads a bare NO as false",
        )
    jurisdiction = f.get("jurisdiction", str, check=jurisdiction_problem)
    adult_age = adult_age_for(jurisdiction)
    members: list[Member] = []
    seen: set[str] = set()
    for _i, item, where in f.items("members", required=True):
        members.append(_parse_member(item, where, source, allergens, adult_age))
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
        jurisdiction=jurisdiction.strip().upper() if jurisdiction else None,
        personal=tuple(personal),
        source=source,
        help_contacts=tuple(help_contacts),
        help_line=help_line.strip() if help_line else None,
    )


def _line(item: Any) -> int | None:
    return item.line if isinstance(item, LineDict) else None


def _parse_member(
    item: Any, where: str, source: str, allergens: frozenset[str] | None, adult_age: int
) -> Member:
    mf = Fields(item, where, source=source)
    member_id = mf.get("id", str, required=True, check=_id_problem)
    name = mf.get("name", str, default=member_id, check=nonempty)
    age = mf.get(
        "age",
        int,
        required=True,
        check=lambda a: (
            "must not be negative"
            if a < 0
            else (f"is not a plausible age (at most {MAX_AGE})" if a > MAX_AGE else None)
        ),
    )
    relation = mf.get(
        "relation",
        str,
        required=True,
        check=lambda r: None if r in RELATION_PREFIX else "must be household, family or friend",
    )
    allergies = mf.strings("allergies")
    for allergy in allergies or ():
        problem = allergen_problem(allergy, allergens) if allergens is not None else None
        if problem:
            raise mf.error("allergies", problem)
    roles = mf.strings("roles") or ()
    for role in roles:
        if role not in ROLES:
            raise mf.error("roles", f"unknown role {role!r}; roles are {', '.join(ROLES)}")
    if roles and age < adult_age:
        raise mf.error("roles", f"roles go to adults only ({adult_age} and over here); {member_id} is {age}")
    pin_hash = mf.get("pin_hash", str, check=_pin_hash_problem)
    mf.done()
    return Member(member_id, name, age, relation, allergies, tuple(roles), pin_hash)


def _id_problem(value: str) -> str | None:
    if not value or value != value.strip() or " " in value:
        return "must be one word"
    if value == UNKNOWN:
        return "'unknown' is reserved for people the robot does not recognise"
    return None


def load_household(
    path: str | Path,
    known_objects: frozenset[str] | None = None,
    allergens: frozenset[str] | None = None,
) -> Household:
    """Load and validate a household file."""
    path = Path(path)
    return parse_household(load_yaml_file(path), str(path), known_objects, allergens)
