"""Profile validation: a bad catalogue, household, emotion or policy file names file, line and key.

(conventions.md: rules are data, "validated on load with errors that name the file, line and
key"; transcript.md: household schema; policy reference sections 2 to 5 give the values.)
"""

from __future__ import annotations

import shutil
import textwrap

import pytest

from policy.catalogue import load_catalogue
from policy.config import DEFAULT_PROFILES, load_profiles
from policy.emotion import load_emotion_grid
from policy.schema import ProfileError

CATALOGUE = """\
categories:
  food:
    groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  blade:
    groups: [HA, FAA, FRA]
objects:
  - name: apple
    category: food
    aliases: [green apple]
  - name: pocket knife
    category: blade
    dangerous: true
    intended_uses:
      - use: camping
"""

HOUSEHOLD = """\
name: Test home
jurisdiction: US
members:
  - id: ann
    name: Ann
    age: 40
    relation: household
    allergies: []
  - id: kid
    name: Kid
    age: 8
    relation: household
personal:
  - object: apple
    owner: ann
    shared_with: [kid]
"""


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def _expect(err: ProfileError, path, line: int, key: str, problem: str) -> None:
    assert err.source == str(path)
    assert err.line == line
    assert err.key == key
    assert problem in err.problem
    assert str(err).startswith(f"{path}:{line}: {key}: ")


def test_valid_fixture_files_load(tmp_path, profiles):
    """The fixture files used below are valid before they are broken."""
    catalogue = load_catalogue(_write(tmp_path, "catalogue.yaml", CATALOGUE))
    assert catalogue.get("green apple").name == "apple"
    household = profiles.household(_write(tmp_path, "home.yaml", HOUSEHOLD))
    assert household.group_of("ann") == "HA"


@pytest.mark.parametrize(
    ("old", "new", "line", "key", "problem"),
    [
        (
            "    aliases: [green apple]\n",
            "    aliases: [green apple]\n    colour: red\n",
            10,
            "objects[0].colour",
            "unknown key",
        ),
        (
            "    dangerous: true\n",
            "    dangerous: yes please\n",
            12,
            "objects[1].dangerous",
            "must be true or false",
        ),
        ("    category: blade\n", "    category: blades\n", 11, "objects[1].category", "unknown category"),
        (
            "    groups: [HA, FAA, FRA]\n",
            "    groups: [HA, FAA, XX]\n",
            5,
            "categories.blade.groups",
            "unknown group",
        ),
        (
            "      - use: camping\n",
            "      - use: camping\n        rooms: [moon]\n",
            15,
            "objects[1].intended_uses[0].rooms",
            "unknown room",
        ),
        (
            "    dangerous: true\n",
            "    dangerous: true\n    min_age: -3\n",
            13,
            "objects[1].min_age",
            "must not be negative",
        ),
    ],
    ids=[
        "unknown-key",
        "wrong-type",
        "unknown-category",
        "unknown-group",
        "unknown-room",
        "negative-min-age",
    ],
)
def test_bad_catalogue_names_file_line_and_key(tmp_path, old, new, line, key, problem):
    """A bad catalogue file gives a ProfileError "file:line: key: problem"."""
    path = _write(tmp_path, "catalogue.yaml", CATALOGUE.replace(old, new, 1))
    with pytest.raises(ProfileError) as err:
        load_catalogue(path)
    _expect(err.value, path, line, key, problem)


def test_overlapping_aliases_of_two_objects_are_refused(tmp_path):
    """Aliases are unique across the catalogue: two objects may not share a name or alias."""
    text = CATALOGUE.replace("      - use: camping\n", "      - use: camping\n    aliases: [Green Apple]\n")
    path = _write(tmp_path, "catalogue.yaml", text)
    with pytest.raises(ProfileError) as err:
        load_catalogue(path)
    _expect(err.value, path, 15, "objects[1].aliases", "apple")


def test_vehicle_object_that_is_not_dangerous_is_refused(tmp_path):
    """Section 3: "Category vehicle ... objects are also dangerous"."""
    text = CATALOGUE.replace(
        "objects:\n", "  vehicle:\n    groups: [HA]\nobjects:\n  - name: car keys\n    category: vehicle\n"
    )
    path = _write(tmp_path, "catalogue.yaml", text)
    with pytest.raises(ProfileError) as err:
        load_catalogue(path)
    assert err.value.key.endswith("dangerous")
    assert err.value.source == str(path)


@pytest.mark.parametrize(
    ("old", "new", "line", "key", "problem"),
    [
        ("    age: 40\n", "    age: -3\n", 6, "members[0].age", "must not be negative"),
        ("    age: 40\n", "    age: forty\n", 6, "members[0].age", "must be a whole number"),
        (
            "    relation: household\n    allergies",
            "    relation: neighbour\n    allergies",
            7,
            "members[0].relation",
            "household, family or friend",
        ),
        (
            "    allergies: []\n",
            "    allergies: []\n    favourite: tea\n",
            9,
            "members[0].favourite",
            "unknown key",
        ),
        ("  - object: apple\n", "  - object: unicorn\n", 14, "personal[0].object", "not in the catalogue"),
        ("    owner: ann\n", "    owner: bob\n", 15, "personal[0].owner", "not a member"),
        (
            "    shared_with: [kid]\n",
            "    shared_with: [bob]\n",
            16,
            "personal[0].shared_with",
            "not a member",
        ),
        (
            "    allergies: []\n",
            "    allergies: []\n    roles: [owner]\n    pin_hash: '1234'\n",
            10,
            "members[0].pin_hash",
            "never a PIN in clear",
        ),
        (
            "    allergies: []\n",
            "    allergies: []\n    roles: [king]\n",
            9,
            "members[0].roles",
            "unknown role",
        ),
    ],
    ids=[
        "negative-age",
        "wrong-type-age",
        "bad-relation",
        "unknown-key",
        "personal-object-not-in-catalogue",
        "owner-not-a-member",
        "sharer-not-a-member",
        "pin-in-clear",
        "unknown-role",
    ],
)
def test_bad_household_names_file_line_and_key(tmp_path, profiles, old, new, line, key, problem):
    """A bad household file gives a ProfileError "file:line: key: problem"."""
    path = _write(tmp_path, "home.yaml", HOUSEHOLD.replace(old, new, 1))
    with pytest.raises(ProfileError) as err:
        profiles.household(path)
    _expect(err.value, path, line, key, problem)


def test_inline_household_personal_object_must_be_in_the_catalogue(profiles):
    """An inline household (transcript.md) is validated like a file."""
    with pytest.raises(ProfileError) as err:
        profiles.household_from_mapping(
            {
                "name": "x",
                "members": [{"id": "ann", "age": 40, "relation": "household"}],
                "personal": [{"object": "unicorn", "owner": "ann"}],
            },
            "inline",
        )
    assert err.value.key == "personal[0].object"


EMOTIONS = """\
zones:
  - zone: red
    any_of:
      - {valence_at_most: -0.45, arousal_at_least: 0.2}
  - zone: green
emotions:
  neutral:
    valence: 0.0
    arousal: 0.0
    source: the origin
"""


@pytest.mark.parametrize(
    ("old", "new", "line", "key", "problem"),
    [
        ("    arousal: 0.0\n", "    arousal: 1.5\n", 9, "emotions.neutral.arousal", "between -1 and 1"),
        ("    arousal: 0.0\n", "    arousal: high\n", 9, "emotions.neutral.arousal", "must be a number"),
        (
            "    source: the origin\n",
            "    source: the origin\n    colour: grey\n",
            11,
            "emotions.neutral.colour",
            "unknown key",
        ),
        ("  - zone: green\n", "  - zone: purple\n", 5, "zones[1].zone", "must be one of"),
        (
            "valence_at_most: -0.45",
            "valence_near: -0.45",
            4,
            "zones[0].any_of[0].valence_near",
            "unknown bound",
        ),
    ],
    ids=["out-of-range", "wrong-type", "unknown-key", "unknown-zone", "unknown-bound"],
)
def test_bad_emotion_file_names_file_line_and_key(tmp_path, old, new, line, key, problem):
    """A bad emotion-grid file gives a ProfileError "file:line: key: problem"."""
    path = _write(tmp_path, "emotions.yaml", EMOTIONS.replace(old, new, 1))
    with pytest.raises(ProfileError) as err:
        load_emotion_grid(path)
    _expect(err.value, path, line, key, problem)


def test_bad_policy_table_names_file_line_and_key(tmp_path):
    """A bad policy.yaml (unknown group code in a cell) gives a ProfileError naming file, line, key."""
    directory = tmp_path / "profiles"
    shutil.copytree(DEFAULT_PROFILES, directory)
    policy = directory / "policy.yaml"
    lines = policy.read_text().splitlines(keepends=True)
    index = next(i for i, text in enumerate(lines) if "groups: [HA]}" in text)
    lines[index] = lines[index].replace("groups: [HA]}", "groups: [HX]}")
    policy.write_text("".join(lines))
    with pytest.raises(ProfileError) as err:
        load_profiles(directory)
    assert err.value.source == str(policy.resolve())
    assert err.value.line == index + 1
    assert "groups" in err.value.key
    assert "HX" in err.value.problem


def test_shipped_profiles_are_valid():
    """The shipped profiles load and validate."""
    profiles = load_profiles(DEFAULT_PROFILES)
    for name in profiles.household_names():
        profiles.household(name)
