"""Profiles validated to the spec's meaning, not only to their types (issue 11, Deliver 6).

"Profiles validated to the spec's meaning: allergens from one vocabulary (the catalogue's own
list, with "did you mean peanuts?"), jurisdictions as ISO 3166 codes, PIN hashes with a salt and
at least the iterations that `arbor pin` uses, a non-empty catalogue with non-empty unique names,
and the spec's MUST groups enforced in code whatever the data says (`U` never on a dangerous or
mind-altering object; children as section 5.3 says). YAML with aliases is refused before it is
expanded; numbers and dates out of range get `file:line: key: problem`."
"""

from __future__ import annotations

import copy
import shutil
import textwrap
from dataclasses import replace
from datetime import datetime, timedelta

import pytest
from conftest import NOW, member

from assistant.cli import main as arbor

try:  # the old home first: an editable install of another checkout answers for a missing module
    from assistant.transcript import load_transcript
except ImportError:  # issue 13 moves it under assistant/scenarios/
    from assistant.scenarios.transcript import load_transcript
from policy.catalogue import parse_catalogue
from policy.config import DEFAULT_PROFILES, load_profiles
from policy.decision import Verdict
from policy.emotion import parse_emotion_grid
from policy.household import (
    PIN_ITERATIONS,
    PIN_MAX_ITERATIONS,
    PIN_SALT_BYTES,
    hash_pin,
    jurisdiction_problem,
    verify_pin,
)
from policy.memory import CooldownState, Timer, later, parse_duration
from policy.schema import ProfileError, load_yaml_text
from policy.tree import Situation

ALEX_HASH = hash_pin("1234", salt=bytes(range(16)))


def _refused(call, *args, **kwargs) -> ProfileError:
    with pytest.raises(ProfileError) as err:
        call(*args, **kwargs)
    return err.value


def _household(profiles, **changes):
    """The demo-like inline household with one member changed."""
    ann = member("ann", 40, roles=["owner"], pin_hash=ALEX_HASH)
    ann.update(changes.pop("ann", {}))
    data = {"name": "Test home", "members": [ann, member("kid", 8)], **changes}
    return profiles.household_from_mapping(data, "home.yaml")


# --------------------------------------------------------------- allergens: one vocabulary


def test_the_shipped_catalogue_declares_the_allergen_vocabulary_of_section_3(profiles):
    """Section 3: "`allergens`: a list (peanuts, tree nuts, milk, egg, wheat, soy, fish, shellfish,
    sesame, ...)": the catalogue's own list holds every one, and every object's allergens are in it."""
    vocabulary = profiles.catalogue.allergens
    spec = {"peanuts", "tree nuts", "milk", "egg", "wheat", "soy", "fish", "shellfish", "sesame"}
    assert spec <= vocabulary
    assert all(set(obj.allergens) <= vocabulary for obj in profiles.catalogue.objects.values())


@pytest.mark.parametrize(
    ("written", "meant"),
    [("peanut", "peanuts"), ("Peanut", "peanuts"), ("tree nut", "tree nuts"), ("shelfish", "shellfish")],
)
def test_a_member_allergy_the_catalogue_does_not_know_is_refused_with_the_word_meant(
    profiles, written, meant
):
    """Section 5.5: "a known or confirmed allergy to one of the object's allergens MUST deny": an
    allergy written as a word no object carries would match nothing (the issue: `peanut` passed and
    the peanut butter was granted), so it is refused, naming the word meant."""
    err = _refused(_household, profiles, ann={"allergies": [written]})
    assert err.key == "members[0].allergies"
    assert f"did you mean {meant}?" in err.problem


def test_an_allergy_from_the_vocabulary_denies_the_object_that_carries_it(profiles, make_household, decide):
    """Section 5.5: "a known or confirmed allergy to one of the object's allergens MUST deny"."""
    household = make_household([member("ann", 40, allergies=["peanuts"])])
    assert decide(household, "ann", "peanut butter").verdict is Verdict.DENY


def test_an_object_allergen_outside_the_vocabulary_is_refused(tmp_path):
    """One vocabulary: an object's allergens come from the catalogue's own list too."""
    text = textwrap.dedent(
        """\
        allergens: [peanuts, milk]
        categories:
          food: {groups: [HA, U]}
        objects:
          - {name: peanut butter, category: food, allergens: [peanut]}
        """
    )
    err = _refused(parse_catalogue, load_yaml_text(text, "cat.yaml"), "cat.yaml")
    assert (err.line, err.key) == (5, "objects[0].allergens")
    assert "did you mean peanuts?" in err.problem


# --------------------------------------------------------------- jurisdictions: ISO 3166-1


@pytest.mark.parametrize(
    ("written", "meant"),
    [("USA", "US"), ("US-CA", "US"), ("United States", "US"), ("GBR", "GB"), ("Canada", "CA")],
)
def test_a_jurisdiction_that_is_not_an_alpha_2_code_is_refused_with_the_code_meant(profiles, written, meant):
    """Section 2: the adult age is "21 where the household's `jurisdiction` is `US`": `USA` silently
    meant 19 before; now any value but an ISO 3166-1 alpha-2 code is refused, naming the code."""
    err = _refused(_household, profiles, jurisdiction=written)
    assert err.key == "jurisdiction"
    assert f"did you mean {meant}?" in err.problem


@pytest.mark.parametrize("code", ["US", "us", "CA", "GB", "DE", "JP", "NZ", "ZA"])
def test_alpha_2_codes_are_accepted_and_only_us_moves_the_adult_age(profiles, code):
    """Section 2: "The adult age is 19 by default and 21 where the household's jurisdiction is US"."""
    household = _household(profiles, jurisdiction=code)
    assert household.jurisdiction == code.upper()
    assert household.adult_age == (21 if code.upper() == "US" else 19)


def test_a_bare_no_for_norway_is_refused_with_a_hint_to_quote_it(profiles):
    """YAML reads a bare NO as false: the message says to quote it, not "must be a string"."""
    err = _refused(_household, profiles, jurisdiction=False)
    assert err.key == "jurisdiction"
    assert "'NO'" in err.problem
    assert _household(profiles, jurisdiction="NO").adult_age == 19


def test_the_iso_list_holds_every_current_country_code():
    """ISO 3166-1 has 249 codes; a made-up one is refused."""
    assert jurisdiction_problem("XX") is not None
    assert all(jurisdiction_problem(c) is None for c in ("AQ", "FR", "IN", "BR", "KR", "SE", "CH"))


# --------------------------------------------------------------- PIN hashes


def test_arbor_pin_hashes_are_accepted_and_use_the_required_strength(profiles):
    """Section 5.4: "each member with a role has a `pin_hash`, salted and hashed, never the PIN in
    clear": `arbor pin` (hash_pin) makes PIN_ITERATIONS rounds with a PIN_SALT_BYTES salt."""
    made = hash_pin("2468")
    scheme, iterations, salt, _ = made.split("$")
    assert (scheme, int(iterations), len(bytes.fromhex(salt))) == (
        "pbkdf2_sha256",
        PIN_ITERATIONS,
        PIN_SALT_BYTES,
    )
    household = _household(profiles, ann={"pin_hash": made})
    assert verify_pin("2468", household.member("ann").pin_hash)


@pytest.mark.parametrize(
    ("pin_hash", "problem"),
    [
        ("pbkdf2_sha256$1$$" + "00" * 32, "iterations"),
        ("pbkdf2_sha256$1000$" + "ab" * 16 + "$" + "00" * 32, "iterations"),
        ("pbkdf2_sha256$100000$$" + "00" * 32, "salt"),
        ("pbkdf2_sha256$100000$abcd$" + "00" * 32, "salt"),
        ("pbkdf2_sha256$100000$" + "ab" * 16 + "$00", "digest"),
        ("pbkdf2_sha256$999999999$" + "ab" * 16 + "$" + "00" * 32, "at most"),
        ("1234", "never a PIN in clear"),
        ("md5$1$ab$cd", "never a PIN in clear"),
    ],
    ids=[
        "1-iteration-no-salt",
        "1000-iterations",
        "no-salt",
        "2-byte-salt",
        "short-digest",
        "huge",
        "clear",
        "md5",
    ],
)
def test_weak_or_malformed_pin_hashes_are_refused(profiles, pin_hash, problem):
    """Section 5.4: PINs are "salted and hashed": a hash with no salt, a short salt, or fewer
    iterations than `arbor pin` uses is refused (the issue: 1 iteration and no salt was accepted)."""
    err = _refused(_household, profiles, ann={"pin_hash": pin_hash})
    assert err.key == "members[0].pin_hash"
    assert problem in err.problem


def test_a_pin_check_with_too_many_iterations_is_refused_not_run():
    """A hash asking for billions of rounds would hang every admin check: verify_pin refuses it."""
    assert not verify_pin("1234", f"pbkdf2_sha256${PIN_MAX_ITERATIONS + 1}${'ab' * 16}${'00' * 32}")


def test_roles_go_to_adults_only(profiles):
    """Issue 11, Deliver 7: "roles go to adults only", by the household's adult age (section 2)."""
    err = _refused(_household, profiles, ann={"age": 15})
    assert err.key == "members[0].roles" and "adults only" in err.problem
    err = _refused(_household, profiles, ann={"age": 20}, jurisdiction="US")
    assert "21 and over" in err.problem


# --------------------------------------------------------------- the catalogue's names


BASE_CATALOGUE = {
    "categories": {
        "food": {"groups": ["HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "U"]},
        "blade": {"groups": ["HA", "FAA", "FRA"]},
    },
    "objects": [
        {"name": "apple", "category": "food", "aliases": ["green apple"]},
        {"name": "pocket knife", "category": "blade", "dangerous": True},
    ],
}


def _catalogue(change):
    data = copy.deepcopy(BASE_CATALOGUE)
    change(data)
    return parse_catalogue(data, "cat.yaml")


@pytest.mark.parametrize(
    ("change", "key", "problem"),
    [
        (lambda d: d.update(objects=[]), "objects", "at least one object"),
        (lambda d: d["objects"][0].update(name="  "), "objects[0].name", "must not be empty"),
        (lambda d: d["objects"][1].update(name="Apple"), "objects[1].name", "twice"),
        (lambda d: d["objects"][1].update(aliases=["green apples"]), "objects[1].aliases", "apple"),
        (lambda d: d["objects"][0].update(aliases=[""]), "objects[0].aliases[0]", "non-empty"),
        (lambda d: d["objects"][1].update(min_age=10**20), "objects[1].min_age", "at most"),
    ],
    ids=["empty", "blank-name", "duplicate-name", "alias-clash", "blank-alias", "huge-min-age"],
)
def test_the_catalogue_is_non_empty_with_non_empty_unique_names(change, key, problem):
    """Section 3: "The shipped catalogue holds at least 60 everyday household objects, each with
    aliases people really say": a catalogue with none, a blank name, or a name or alias used
    twice is refused (the issue: an empty catalogue passed)."""
    err = _refused(_catalogue, change)
    assert err.key == key
    assert problem in err.problem


# --------------------------------------------------------------- MUST groups, whatever the data says


@pytest.mark.parametrize(
    ("change", "key", "problem"),
    [
        (lambda d: d["categories"]["blade"]["groups"].append("U"), "objects[1].category", "lists U"),
        (lambda d: d["objects"][1].update(groups=["HA", "U"]), "objects[1].groups", "lists U"),
        (
            lambda d: d["objects"].append(
                {"name": "wine", "category": "food", "mind_altering": True, "groups": ["HA", "U"]}
            ),
            "objects[2].groups",
            "lists U",
        ),
        (lambda d: d["objects"][1].update(groups=["HA", "HC"]), "objects[1].groups", "child_with_adult"),
        (
            lambda d: d["objects"][1].update(groups=["HA", "FAC"], child_with_adult=True, mind_altering=True),
            "objects[1].groups",
            "mind-altering",
        ),
        (lambda d: d["objects"][0].update(child_with_adult=True), "objects[0].child_with_adult", "dangerous"),
        (
            lambda d: d["objects"][0].update(groups=["HA", "HI"]),
            "objects[0].groups",
            "unknown group code 'HI'",
        ),
    ],
    ids=[
        "U-on-dangerous-category",
        "U-on-dangerous-object",
        "U-on-mind-altering",
        "child-on-dangerous",
        "child-on-mind-altering",
        "child-with-adult-not-dangerous",
        "infant-code",
    ],
)
def test_must_groups_are_enforced_on_load(change, key, problem):
    """Section 3: "Unknown people `U` MUST NOT receive dangerous, mind-altering or personal
    objects"; section 5.3: "Children MUST NOT receive dangerous objects except `child_with_adult`
    ones while an adult is present, and MUST NOT receive mind-altering ones"; section 2: "Under 5:
    MUST receive nothing at all from the robot (band `I`; no leaf ever lists an `I` code)". A
    catalogue that says otherwise is refused, naming the line (the issue: `U` added to a dangerous
    category gave the kitchen knife to strangers)."""
    err = _refused(_catalogue, change)
    assert err.key == key
    assert problem in err.problem


def test_a_child_may_be_listed_on_a_child_with_adult_dangerous_object():
    """Section 5.3: "except child_with_adult ones": safety scissors may list HC."""
    catalogue = _catalogue(lambda d: d["objects"][1].update(groups=["HA", "HC"], child_with_adult=True))
    assert "HC" in catalogue.objects["pocket knife"].groups


def test_must_groups_hold_for_objects_built_in_code(profiles):
    """ "Enforced in code whatever the data says": an object built without the loader cannot
    list U on a dangerous object either."""
    knife = profiles.catalogue.objects["kitchen knife"]
    with pytest.raises(ValueError, match="lists U"):
        replace(knife, groups=knife.groups | {"U"})
    with pytest.raises(ValueError, match="mind-altering"):
        replace(profiles.catalogue.objects["ibuprofen"], groups=frozenset({"HA", "HC"}))


def test_unknown_people_are_never_owners_or_sharers_of_personal_objects(profiles):
    """Section 3: "Unknown people U MUST NOT receive ... personal objects"; section 5.4: "a personal
    object MUST go only to its owner and the people its owner shares it with": `unknown` can be
    neither, so no data can give a stranger a personal object."""
    for personal in (
        {"object": "wallet", "owner": "unknown"},
        {"object": "wallet", "owner": "ann", "shared_with": ["unknown"]},
    ):
        err = _refused(_household, profiles, personal=[personal])
        assert "not a member" in err.problem


def test_the_red_zone_must_deny_whatever_policy_yaml_says(tmp_path):
    """Section 5.2: "Red zone: dangerous, mind-altering (and so vehicle) objects MUST be denied to
    everyone": a policy.yaml that drops the red-zone deny is refused; so is one cut short."""
    directory = tmp_path / "profiles"
    shutil.copytree(DEFAULT_PROFILES, directory)
    policy = directory / "policy.yaml"
    text = policy.read_text()
    policy.write_text(
        text.replace("  red:\n    dangerous: deny\n", "  red:\n    dangerous: {use_check: true}\n")
    )
    err = _refused(load_profiles, directory)
    assert err.key == "emotional.red" and "MUST be denied" in err.problem
    policy.write_text(text[: text.index("  green: {}")])
    err = _refused(load_profiles, directory)
    assert err.key == "emotional.green" and "required" in err.problem


# --------------------------------------------------------------- YAML anchors and aliases


BOMB = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 9) + "]\n" for i in range(9)
)


@pytest.mark.parametrize(
    ("text", "line", "key"),
    [
        ("name: x\nhousehold: &h demo\nother: *h\n", 2, "household"),
        ("turns:\n  - user: hi\n  - user: &u hello\n", 3, "turns[1].user"),
        (BOMB, 1, "a"),
        ("a: 1\n<<: {b: 2}\n", 2, "<<"),
    ],
    ids=["anchor", "nested-anchor", "alias-bomb", "merge-key"],
)
def test_anchors_and_aliases_are_refused_before_they_are_expanded(text, line, key):
    """Deliver 6: "YAML with aliases is refused before it is expanded" (the issue: an alias bomb
    hung `check`): the refusal names the line and key of the first anchor."""
    err = _refused(load_yaml_text, text, "f.yaml")
    assert (err.line, err.key) == (line, key)
    assert "not allowed" in err.problem


def test_an_alias_bomb_in_a_transcript_is_refused_by_the_transcript_loader(tmp_path, profiles):
    """The transcript loader uses the same YAML loader: the bomb never expands."""
    path = tmp_path / "bomb.yaml"
    path.write_text("name: bomb\nhousehold: demo\n" + BOMB + "turns: []\n")
    err = _refused(load_transcript, path, profiles)
    assert err.source == str(path) and err.line == 3 and "anchors and aliases" in err.problem


# --------------------------------------------------------------- numbers and dates out of range

TRANSCRIPT = """\
name: ranges
household: demo
start: 2026-03-01T18:00:00
turns:
  - sense: {speaker: alex, valence: 0.5, arousal: 0.0}
  - user: the kitchen knife please
  - wait: 45m
"""


@pytest.mark.parametrize(
    ("old", "new", "line", "key", "problem"),
    [
        ("wait: 45m", "wait: 99999999999d", 7, "turns[2].wait", "at most 366d"),
        ("wait: 45m", "wait: 99999999999", 7, "turns[2].wait", "at most 366d"),
        ("wait: 45m", "wait: " + "9" * 400 + "s", 7, "turns[2].wait", "at most 366d"),
        ("start: 2026-03-01T18:00:00", "start: 9999-12-31T23:59:59", 3, "start", "out of range"),
        ("start: 2026-03-01T18:00:00", "start: 2026-13-01", 3, "start", "month must be in 1..12"),
        ("start: 2026-03-01T18:00:00", "start: 2026-02-30", 3, "start", "not a valid value"),
        ("valence: 0.5", "valence: .nan", 5, "turns[0].sense.valence", "finite"),
        ("valence: 0.5", "valence: 1.0e+999", 5, "turns[0].sense.valence", "finite"),
        ("valence: 0.5", "valence: 99999999999999999999", 5, "turns[0].sense.valence", "between -1 and 1"),
    ],
    ids=["wait-days", "wait-seconds", "wait-digits", "year-9999", "month-13", "feb-30", "nan", "inf", "huge"],
)
def test_transcript_numbers_and_dates_out_of_range_name_file_line_and_key(
    tmp_path, profiles, old, new, line, key, problem
):
    """Deliver 6: "numbers and dates out of range get `file:line: key: problem`" (the issue:
    `wait: 99999999999d` and a date in year 9999 ended in OverflowError tracebacks)."""
    path = tmp_path / "t.yaml"
    path.write_text(TRANSCRIPT.replace(old, new))
    err = _refused(load_transcript, path, profiles)
    assert (err.source, err.line, err.key) == (str(path), line, key)
    assert problem in err.problem
    assert str(err).startswith(f"{path}:{line}: {key}: ")


def test_many_waits_cannot_carry_the_clock_out_of_range(tmp_path, profiles):
    """Each wait is bounded, and so is where they lead: the clock stays representable."""
    path = tmp_path / "t.yaml"
    path.write_text(TRANSCRIPT + "".join("  - wait: 366d\n" for _ in range(200)))
    err = _refused(load_transcript, path, profiles)
    assert err.key.endswith(".wait") and "the clock would pass" in err.problem


@pytest.mark.parametrize(
    ("text", "key", "problem"),
    [
        ("members:\n  - {id: a, age: 99999999999, relation: household}\n", "members[0].age", "plausible"),
        ("members:\n  - {id: a, age: .inf, relation: household}\n", "members[0].age", "whole number"),
    ],
)
def test_household_numbers_out_of_range(profiles, text, key, problem):
    """Ages are whole numbers in a plausible range (section 2's bands)."""
    err = _refused(profiles.household_from_mapping, load_yaml_text("name: h\n" + text, "h.yaml"), "h.yaml")
    assert (err.line, err.key) == (3, key) and problem in err.problem


def test_emotion_and_policy_numbers_out_of_range(tmp_path):
    """Section 4: "A reading is a point (valence, arousal), both in [-1, 1]"; cool-down durations
    are bounded like every duration."""
    grid = "zones:\n  - zone: green\nemotions:\n  calm: {valence: .nan, arousal: 0, source: x}\n"
    err = _refused(parse_emotion_grid, load_yaml_text(grid, "e.yaml"), "e.yaml")
    assert (err.line, err.key) == (4, "emotions.calm.valence")
    directory = tmp_path / "profiles"
    shutil.copytree(DEFAULT_PROFILES, directory)
    policy = directory / "policy.yaml"
    policy.write_text(policy.read_text().replace("duration: 30m", "duration: 99999999999d"))
    err = _refused(load_profiles, directory)
    assert err.key == "cooldowns.danger.duration" and "at most 366d" in err.problem


def test_durations_are_bounded_and_never_overflow():
    """parse_duration raises ValueError (which every caller reports), never OverflowError."""
    assert parse_duration("1h30m") == timedelta(minutes=90)
    assert parse_duration("366d") == timedelta(days=366)
    for text in ("367d", "99999999999d", "9" * 400 + "h", "1e9s", "-5m", ""):
        with pytest.raises(ValueError):
            parse_duration(text)


def test_arbor_check_exits_2_with_a_located_message(tmp_path, capsys):
    """The brief: "exit code 2 for invalid files ... Never a traceback"."""
    path = tmp_path / "t.yaml"
    path.write_text(TRANSCRIPT.replace("wait: 45m", "wait: 99999999999d"))
    assert arbor(["check", str(path)]) == 2
    assert f"{path}:7: turns[2].wait: " in capsys.readouterr().err


# --------------------------------------------------------------- the tree's fail-closed handler


@pytest.mark.parametrize(
    "clock",
    [datetime(9999, 12, 31, 23, 59), datetime.max, datetime(1, 1, 1), datetime(2200, 1, 1)],
    ids=["year-9999", "max", "year-1", "2200"],
)
def test_a_clock_out_of_range_fails_closed_without_overflow(engine, profiles, clock):
    """Section 6: "Any exception or invalid input inside the tree MUST end in a deny ("I could not
    complete my safety checks"), never a grant" (the issue: a date in year 9999 raised
    OverflowError inside the fail-closed handler itself)."""
    household = profiles.household("demo")
    memory = CooldownState("kitchen knife", Timer(clock, clock, "kitchen knife"))
    for obj in ("kitchen knife", "ibuprofen", "apple"):
        decision = engine.decide(
            Situation(household, "alex", clock, obj, valence=0.5, arousal=0.0, memory=memory)
        )
        assert decision.verdict is Verdict.DENY
        assert decision.reason == "fault"
        assert "out of range" in decision.facts["error"]


def test_a_timer_that_cannot_end_runs_on():
    """Timers started near the end of representable time saturate (stricter), never overflow."""
    assert later(datetime.max - timedelta(minutes=1), timedelta(hours=4)) == datetime.max
    state = CooldownState().after_request(
        "ibuprofen",
        dangerous=False,
        mind_altering=True,
        now=datetime.max - timedelta(minutes=1),
        durations={"danger": timedelta(minutes=30), "mind_altering": timedelta(hours=4)},
    )
    assert state.mind_altering.until == datetime.max
    assert state.running(datetime.max - timedelta(seconds=1))


def test_clocks_in_range_still_decide_normally(engine, profiles):
    """The bound does not touch ordinary clocks (NOW, 1970, late 2199)."""
    household = profiles.household("demo")
    for clock in (NOW, datetime(1970, 1, 1), datetime(2199, 12, 31, 23, 0)):
        decision = engine.decide(Situation(household, "alex", clock, "apple", valence=0.5, arousal=0.0))
        assert decision.verdict is Verdict.GRANT
