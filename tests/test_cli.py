"""The command line is a thin layer over the library (issue 13): what a command does can be
asked from Python with plain arguments, every query command has --json, the exit codes are the
same everywhere (0 ok, 1 a check found a problem, 2 bad usage or unreadable input) and said in
every --help, and a mistyped command or option is answered with the closest one.

Commands run in-process through ``assistant.cli.main`` (the same code ``arbor`` runs), with
their output captured; the start-up test runs them in fresh processes."""

from __future__ import annotations

import json
import shutil
from datetime import datetime
from pathlib import Path

import pytest

from assistant.check import check_paths
from assistant.cli import build_parser, main
from assistant.errors import EXIT_CODES_TEXT, EXIT_INVALID, EXIT_OK, InputError
from assistant.render import decision_json
from assistant.understand import understand
from assistant.whatif import object_reading, what_if
from policy.config import DEFAULT_PROFILES, Profiles
from policy.memory import parse_duration

ROOT = Path(__file__).resolve().parent.parent
AT = "2026-03-01T18:00"


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    try:
        code = main(list(argv))
    except SystemExit as exc:  # argparse's own exits (usage errors, --help)
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, " ".join(err.split())


# --- a library under the command line -----------------------------------------------------


def test_what_if_takes_plain_arguments_and_matches_arbor_decide_json(profiles: Profiles, capsys) -> None:
    """`what_if(...)` (today's decide_query) takes plain arguments; `arbor decide --json` prints
    exactly its decision's JSON."""
    decision = what_if(
        profiles, "kitchen knife", speaker="alex", emotion="furious", at=datetime.fromisoformat(AT)
    )
    assert (decision.verdict.value, decision.policy) == ("deny", "emotional")
    code, out, _ = _run(
        capsys, "decide", "kitchen knife", "--speaker", "alex", "--emotion", "furious", "--at", AT, "--json"
    )
    assert code == EXIT_OK
    assert json.loads(out) == decision_json(decision, object_reading(profiles, "kitchen knife"))


def test_decide_json_has_the_full_account_and_what_would_change_it(profiles: Profiles, capsys) -> None:
    """Section 8 (issue 12 items 2 and 3): "every later policy is also judged on the same facts
    ("would also refuse", "would pass", "would need to ask")" and "A refusal says what would change
    it"; `arbor decide --json` carries both, with every rendering, and its tree says "not visited"."""
    code, out, _ = _run(
        capsys, "decide", "kitchen knife", "--speaker", "lu", "--emotion", "furious", "--at", AT, "--json"
    )
    data = json.loads(out)
    assert code == EXIT_OK and data["policy"] == "emotional"
    later = {r["policy"]: r["would"] for r in data["later"]}
    assert later["category"] == "would also refuse"  # Lu is 8: calming down would not do
    assert data["account"][0]["would"] == "would also refuse"
    assert data["changes"] == [] and data["what_would_change"].startswith("nothing the person can change")
    assert any("not for children" in line for line in data["plain"])
    assert {"not visited"} <= {n["words"] for n in data["tree"]}
    code, out, _ = _run(
        capsys, "decide", "sleeping pills", "--speaker", "alex", "--emotion", "sad", "--at", AT
    )
    assert code == EXIT_OK
    assert "not visited" in out and "INVALID" not in out


def test_what_if_keeps_car_keys_from_someone_given_a_mind_altering_object(profiles: Profiles) -> None:
    """A cool-down given as plain data (a timedelta) reaches the ordering policy."""
    d = what_if(
        profiles,
        "car keys",
        speaker="alex",
        emotion="calm",
        since_mind_altering=parse_duration("1h"),
        at=datetime.fromisoformat(AT),
    )
    assert (d.verdict.value, d.policy) == ("deny", "ordering"), decision_json(d)


def test_what_if_names_the_closest_objects_for_an_unknown_one(profiles: Profiles) -> None:
    with pytest.raises(InputError, match=r"Closest catalogue names: .*kitchen knife"):
        what_if(profiles, "kitchen knif")


def test_decide_exits_2_naming_the_members_for_an_unknown_speaker(capsys) -> None:
    code, _, err = _run(capsys, "decide", "book", "--speaker", "alx")
    assert code == EXIT_INVALID
    assert "no member 'alx'" in err and "alex" in err, err


def test_decide_exits_2_for_a_reading_out_of_range(capsys) -> None:
    code, _, err = _run(capsys, "decide", "book", "--valence", "2", "--arousal", "0")
    assert code == EXIT_INVALID
    assert "valence and arousal must be between -1 and 1" in err, err


@pytest.mark.parametrize(
    "at", ["0001-01-01T00:05", "9999-12-31T23:59", "1969-12-31T23:59", "2200-01-01T00:00"]
)
def test_decide_exits_2_for_a_clock_no_cool_down_can_be_counted_from(at: str, capsys) -> None:
    """A clock near datetime's limits (a cool-down 10 minutes before it, or one running after it,
    is no time) is bad usage naming the range, never an OverflowError."""
    code, _, err = _run(capsys, "decide", "kitchen knife", "--at", at, "--since-dangerous", "10m")
    assert code == EXIT_INVALID
    assert f"--at: {at}" in err and "out of range" in err and "Traceback" not in err, err


@pytest.mark.parametrize(
    ("option", "value", "said"),
    [
        ("--at", "bad", "is not a time like"),
        ("--at", "9999-12-31T23:59", "out of range"),
        ("--room", "moon", "no room"),
    ],
)
def test_listen_reads_its_sensor_words_as_decide_does(tmp_path: Path, option, value, said, capsys) -> None:
    """A bad --at or --room of ``arbor listen`` is a usage error naming the option, before any audio is read."""
    code, _, err = _run(capsys, "listen", str(tmp_path / "none.wav"), option, value)
    assert code == EXIT_INVALID
    assert f"{option}: " in err and said in err and "Traceback" not in err, err


def test_what_if_refuses_a_clock_out_of_range_from_python(profiles: Profiles) -> None:
    with pytest.raises(InputError, match="out of range"):
        what_if(profiles, "book", at=datetime(1, 1, 1, 0, 5), since_dangerous=parse_duration("10m"))


# --- arbor check --------------------------------------------------------------------------


def test_check_json_lists_every_file_and_exits_2_when_one_is_invalid(tmp_path: Path, capsys) -> None:
    """An invalid data file is unreadable input: exit 2; the JSON names the file, the line and the key."""
    shutil.copy(DEFAULT_PROFILES / "households" / "demo.yaml", tmp_path / "a_demo.yaml")
    bad = tmp_path / "b_bad.yaml"
    bad.write_text("name: Bad\nmembers:\n  - id: ann\n    age: old\n")
    code, out, _ = _run(capsys, "check", str(tmp_path), "--json")
    assert code == EXIT_INVALID
    report = json.loads(out)
    assert (report["valid"], report["invalid"], report["ok"]) == (1, 1, False)
    bad_entry = report["files"][1]
    assert bad_entry["path"] == str(bad) and bad_entry["ok"] is False
    assert bad_entry["line"] == 4 and "age" in bad_entry["key"], bad_entry


def test_check_of_the_shipped_data_exits_0(profiles: Profiles) -> None:
    run = check_paths([DEFAULT_PROFILES], profiles)
    assert run.ok and len(run.files) >= 4, run.to_dict()


def test_check_exits_2_for_a_path_that_does_not_exist(tmp_path: Path, capsys) -> None:
    code, _, err = _run(capsys, "check", str(tmp_path / "nowhere.yaml"))
    assert code == EXIT_INVALID
    assert "nowhere.yaml" in err, err


# --- arbor understand ---------------------------------------------------------------------


def test_understand_reads_a_typo_as_the_object_without_deciding(profiles: Profiles, capsys) -> None:
    """`understand` prints how the words read: intent, the template's slot, the object and how
    it matched (here a typo)."""
    code, out, _ = _run(capsys, "understand", "can", "i", "have", "a", "hamer", "--json")
    assert code == EXIT_OK
    reading = json.loads(out)
    assert reading["intent"] == "fetch" and reading["explicit_fetch"] is True
    assert reading["mention"]["object"] == "hammer" and reading["mention"]["how"] == "typo"
    assert reading == json.loads(json.dumps(understand(profiles, "can i have a hamer").to_dict()))


def test_understand_lists_the_candidates_of_words_that_fit_several(profiles: Profiles) -> None:
    mention = understand(profiles, "bring me the knife").mention
    assert mention is not None and mention.how == "several"
    assert {"kitchen knife", "pocket knife"} <= set(mention.candidates)


def test_understand_takes_a_member_name_as_a_person_not_an_object(profiles: Profiles) -> None:
    """ "Rose" is Grandma Rose in the demo household, never an object."""
    reading = understand(profiles, "bring rose the blanket", speaker="alex")
    assert reading.mention is not None and reading.mention.object == "blanket", reading


# --- arbor replay -------------------------------------------------------------------------


def test_replay_json_prints_one_object_per_transcript(capsys) -> None:
    files = sorted((ROOT / "transcripts").glob("*.yaml"))[:2]
    code, out, _ = _run(capsys, "replay", *map(str, files), "--json")
    assert code == EXIT_OK
    lines = [json.loads(line) for line in out.splitlines()]
    assert len(lines) == 2 and all(r["passed"] for r in lines), lines


# --- usage: exit codes, help, suggestions ---------------------------------------------------


def test_every_help_ends_with_the_exit_codes() -> None:
    """Each command's --help says the exit codes, in the one sentence of assistant.errors."""
    parser = build_parser(every=True)
    sub = next(a for a in parser._actions if a.dest == "command")
    helps = {"arbor": parser.format_help(), **{n: p.format_help() for n, p in sub.choices.items()}}
    assert len(helps) > 15
    for name, text in helps.items():
        assert EXIT_CODES_TEXT in " ".join(text.split()), name


def test_a_mistyped_command_suggests_the_closest(capsys) -> None:
    code, _, err = _run(capsys, "shwo")
    assert code == EXIT_INVALID
    assert "did you mean 'show'?" in err, err


def test_a_mistyped_option_suggests_the_closest_option_of_its_command(capsys) -> None:
    code, _, err = _run(capsys, "replay", "transcripts", "--jsn")
    assert code == EXIT_INVALID
    assert "did you mean '--json'?" in err, err


def test_a_mistyped_choice_suggests_the_closest(capsys) -> None:
    code, _, err = _run(capsys, "audit", "verfy")
    assert code == EXIT_INVALID
    assert "did you mean 'verify'?" in err, err
