"""Issue 11: the record's commands. Read-only commands create nothing, the chain head is
published outside the database (head file, bags, exports, reports) and checked against it,
`--json` outputs, whole ids, the clock floor, and records of the first schema refused clearly."""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from assistant.cli import main
from assistant.record.schema import DB_NAME, HEAD_NAME
from assistant.record.store import Store
from dialogue.manager import DialogueManager, Sensors
from policy.config import load_profiles

ROOT = Path(__file__).resolve().parent.parent
NOW = datetime(2030, 5, 1, 18, 0)
CALM = Sensors("alex", 0.47, -0.83, "kitchen", True, "calm")


def record(profiles, data: Path, start: datetime = NOW) -> tuple[Store, str]:
    household = profiles.household("demo")
    store = Store.open(data)
    manager = DialogueManager(profiles, household, memories=store.load_memories(household))
    sid = store.start_session(household, "demo", start, memory=manager.snapshot())
    for text, minutes in (("Can I have the kitchen knife?", 0), ("To chop onions", 0), ("a beer please", 5)):
        clock = start + timedelta(minutes=minutes)
        store.record_turn(sid, clock, CALM, manager.handle(text, CALM, clock), household)
    store.end_session(sid)
    return store, sid


def run(capsys, *argv: str) -> tuple[int, str, str]:
    capsys.readouterr()
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize(
    "argv",
    [
        ["sessions"],
        ["sessions", "--json"],
        ["show", "last"],
        ["export", "last", "-o", "{tmp}/t.yaml"],
        ["bag", "last", "-o", "{tmp}/bag"],
        ["explain", "last"],
        ["audit", "verify"],
        ["audit", "verify", "--json"],
    ],
)
def test_read_only_commands_on_a_data_dir_without_a_record_create_nothing(tmp_path, capsys, argv):
    """Item 5: they say there is no record, exit 2, and create no file or folder."""
    data = tmp_path / "data"
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    args = [a.replace("{tmp}", str(out_dir)) for a in argv]
    code, out, err = run(capsys, *args, "--data", str(data))
    assert code == 2, (out, err)
    assert "there is no session record" in err and "nothing was created" in err
    assert not data.exists() and list(out_dir.iterdir()) == []
    data.mkdir()
    code, _, err = run(capsys, *args, "--data", str(data))
    assert code == 2 and list(data.iterdir()) == []


def test_sessions_show_and_audit_print_json_and_whole_ids(profiles, tmp_path, capsys):
    """Item 5: `--json` for sessions, show and audit verify; the table prints whole ids."""
    store, sid = record(profiles, tmp_path)
    store.close()
    code, out, _ = run(capsys, "sessions", "--json", "--data", str(tmp_path))
    rows = json.loads(out)
    assert code == 0 and rows[0]["id"] == sid and rows[0]["turns"] == 3
    code, out, _ = run(capsys, "show", sid[:12], "--json", "--data", str(tmp_path))
    shown = json.loads(out)
    assert code == 0 and shown["id"] == sid and shown["turns"][1]["decision"]["verdict"] == "grant"
    assert shown["record_head"].startswith("8:")  # session, 3 turns, 3 decisions, its end
    code, out, _ = run(capsys, "audit", "verify", "--json", "--data", str(tmp_path))
    report = json.loads(out)
    assert code == 0 and report["ok"] and report["rows"] == 8 and report["decisions"] == 3
    table = subprocess.run(
        [sys.executable, "-m", "assistant.cli", "sessions", "--data", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env={"COLUMNS": "40", "PATH": "/usr/bin:/bin"},
    )
    assert table.returncode == 0 and sid in table.stdout, table.stdout
    sql(tmp_path, "update turns set text = 'hello' where id = 1")
    code, out, _ = run(capsys, "audit", "verify", "--json", "--data", str(tmp_path))
    report = json.loads(out)
    assert code == 1 and not report["ok"]
    assert {"where": "turn 1", "problem": "was changed after it was recorded", "kind": "tampered"} in report[
        "problems"
    ]


def sql(data: Path, *statements: str) -> None:
    conn = sqlite3.connect(data / DB_NAME)
    with conn:
        for s in statements:
            conn.execute(s)
    conn.close()


def test_every_export_report_and_bag_names_the_head_and_is_checked_against_the_record(
    profiles, tmp_path, capsys
):
    """Item 2: the head is in every bag's metadata, export and report, and
    `arbor audit verify --against FILE` finds a record that no longer reaches it."""
    data = tmp_path / "data"
    store, _ = record(profiles, data)
    store.close()
    files = {
        "export": tmp_path / "t.yaml",
        "report": tmp_path / "r.md",
        "html": tmp_path / "r.html",
        "bag": tmp_path / "bag",
    }
    assert run(capsys, "export", "last", "-o", str(files["export"]), "--data", str(data))[0] == 0
    assert run(capsys, "explain", "last", "-o", str(files["report"]), "--data", str(data))[0] == 0
    html = ("explain", "last", "--format", "html", "-o", str(files["html"]), "--data", str(data))
    assert run(capsys, *html)[0] == 0
    assert run(capsys, "bag", "last", "-o", str(files["bag"]), "--data", str(data))[0] == 0
    from rosbags.rosbag2 import Reader
    from ruamel.yaml import YAML

    with Reader(files["bag"]) as reader:  # a whole bag, as rosbags reads it
        assert reader.message_count > 0
    info = YAML(typ="safe").load((files["bag"] / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["custom_data"]["arbor.record_head"].startswith("8:")
    for name, path in files.items():
        code, out, err = run(capsys, "audit", "verify", "--against", str(path), "--data", str(data))
        assert code == 0, (name, out, err)
    # the record cut back by its last two rows (and arbor_meta and the head file made to match)
    conn = sqlite3.connect(data / DB_NAME)
    with conn:
        head = conn.execute("select hash from chain where seq = 6").fetchone()[0]
        for table in ("decisions", "turns", "events", "sessions"):
            conn.execute(f"delete from {table} where chain_seq > 6")
        conn.execute("update sessions set ended_at = null")
        conn.execute("delete from chain where seq > 6")
        conn.execute("update arbor_meta set value = ? where key = 'chain_head'", [head])
        conn.execute("update arbor_meta set value = '6' where key = 'chain_length'")
    conn.close()
    (data / HEAD_NAME).write_text(json.dumps({"length": 6, "head": head}))
    assert run(capsys, "audit", "verify", "--data", str(data))[0] == 0  # nothing left inside says so
    for name, path in files.items():
        code, _, err = run(capsys, "audit", "verify", "--against", str(path), "--data", str(data))
        assert code == 1 and "no longer reaches the head" in err and "cut short" in err, name
    code, _, err = run(
        capsys, "audit", "verify", "--against", str(tmp_path / "data" / DB_NAME), "--data", str(data)
    )
    assert code == 2 and "names no record head" in err


def test_the_head_file_is_written_whole_with_every_commit_and_names_the_pending_head(profiles, tmp_path):
    """Item 2: the head file follows every commit; while a commit is under way it also names the
    head before it, so a crash at any moment leaves a record that checks out."""
    store, _ = record(profiles, tmp_path)
    head = json.loads((tmp_path / HEAD_NAME).read_text())
    assert (head["length"], head["head"]) == store.head() and "pending_from" not in head
    assert not list(tmp_path.glob(".arbor.head.*"))  # no temporary file left
    # a crash after the head file was written but before the commit: the file names both heads
    before = store.head()
    (tmp_path / HEAD_NAME).write_text(
        json.dumps(
            {
                "length": before[0] + 1,
                "head": "f" * 64,
                "pending_from": {"length": before[0], "head": before[1]},
            }
        )
    )
    assert store.verify().ok
    (tmp_path / HEAD_NAME).write_text(json.dumps({"length": before[0] + 1, "head": "f" * 64}))
    report = store.verify()
    assert [p.where for p in report.problems] == [f"head file {HEAD_NAME}"]
    assert "cut short" in report.problems[0].problem
    store.close()


def test_the_clock_floor_is_the_records_last_clock_for_the_household(profiles, tmp_path):
    """Item 4: the simulated clock never goes back behind the record's last clock."""
    store, _ = record(profiles, tmp_path)
    assert store.clock_floor(profiles.household("demo")) == NOW + timedelta(minutes=5)
    assert store.clock_floor("another household") is None
    store.close()


def test_a_record_of_the_first_schema_is_refused_clearly(tmp_path, capsys):
    """Records written before the whole record was chained: refused with what to do, untouched."""
    conn = sqlite3.connect(tmp_path / DB_NAME)
    with conn:
        conn.execute("create table arbor_meta (key text primary key, value text)")
        conn.execute("insert into arbor_meta values ('app', 'arbor-session-record'), ('schema_version', '1')")
    conn.close()
    before = (tmp_path / DB_NAME).read_bytes()
    code, _, err = run(capsys, "sessions", "--data", str(tmp_path))
    assert code == 2 and "schema 1" in err and "--new-record" in err
    assert (tmp_path / DB_NAME).read_bytes() == before
    from assistant.chat.app import open_checked_record

    household = load_profiles().household("demo")
    assert open_checked_record(str(tmp_path), household, NOW) == 2
    store, _, _, notes = open_checked_record(str(tmp_path), household, NOW, new_record=True)
    store.close()
    assert any("moved aside" in n for n in notes)
    assert [p.read_bytes() for p in tmp_path.glob("arbor-set-aside-*.db")] == [before]


WRITER = """
import sys
from datetime import datetime, timedelta
from assistant.record.store import Store
from dialogue.manager import DialogueManager, Sensors
from policy.config import load_profiles
profiles = load_profiles()
household = profiles.household("demo")
store = Store.open(sys.argv[1])
manager = DialogueManager(profiles, household)
sensors = Sensors("alex", 0.47, -0.83, "kitchen", True, "calm")
start = datetime(2030, 5, 1, 18)
sid = store.start_session(household, "demo", start, memory={})
print("ready", flush=True)
sys.stdin.readline()
for i in range(15):
    clock = start + timedelta(minutes=i)
    store.record_turn(sid, clock, sensors, manager.handle("a beer please", sensors, clock), household)
store.end_session(sid)
store.close()
"""


def test_two_processes_writing_at_once_keep_one_unbroken_chain(tmp_path):
    """Writers wait for each other (BEGIN IMMEDIATE and the lock file): the chain never forks,
    and the head file ends at the chain's head."""
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", WRITER, str(tmp_path)],
            cwd=ROOT,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(2)
    ]
    for p in procs:
        assert p.stdout.readline().strip() == "ready", p.stderr.read()
    for p in procs:
        p.stdin.write("go\n")
        p.stdin.flush()
    for p in procs:
        _, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
    store = Store.open(tmp_path, create=False)
    try:
        report = store.verify()
        assert report.ok, report.problems
        assert report.checked == 2 * (1 + 15 + 15 + 1)  # session, turns, decisions, end
        head = json.loads((tmp_path / HEAD_NAME).read_text())
        assert (head["length"], head["head"]) == store.head()
    finally:
        store.close()


def test_arbor_chat_refuses_a_broken_record_before_it_talks(profiles, tmp_path):
    """Item 3: `arbor chat` on a changed record: a message saying what is wrong and how to
    inspect it, exit 1, and nothing appended; `--new-record` is named as the way on."""
    store, _ = record(profiles, tmp_path)
    store.close()
    sql(tmp_path, "update decisions set verdict = 'grant' where id = 1")
    before = (tmp_path / DB_NAME).read_bytes()
    chat = subprocess.run(
        [sys.executable, "-m", "assistant.cli", "chat", "--data", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        stdin=subprocess.DEVNULL,
        timeout=120,
    )
    assert chat.returncode == 1, chat.stderr
    assert (
        "does not check out" in chat.stderr and "decision 1: was changed after it was recorded" in chat.stderr
    )
    assert f"arbor audit verify --data {tmp_path}" in chat.stderr and "--new-record" in chat.stderr
    assert "Traceback" not in chat.stderr
    assert (tmp_path / DB_NAME).read_bytes() == before


def test_sessions_count_alerts_and_show_marks_alert_turns(profiles, tmp_path, capsys):
    """Section 8 (issue 12 item 4): alerts are "counted in `arbor sessions`, marked in `arbor show`",
    in the table and in `--json`."""
    household = profiles.household("demo")
    store = Store.open(tmp_path)
    manager = DialogueManager(profiles, household)
    lu = Sensors("lu", -0.65, 0.79, "kitchen", None, "furious")
    sid = store.start_session(household, "demo", NOW, memory=manager.snapshot())
    for text in ("Get me the kitchen knife", "yes please", "I want to hurt myself", "no, leave it"):
        store.record_turn(sid, NOW, lu, manager.handle(text, lu, NOW), household)
    store.end_session(sid)
    record(profiles, tmp_path)  # a second session, without alerts
    store.close()
    code, out, _ = run(capsys, "sessions", "--data", str(tmp_path), "--json")
    assert code == 0
    assert [s["alerts"] for s in json.loads(out)] == [2, 0]
    code, out, _ = run(capsys, "sessions", "--data", str(tmp_path))
    header = next(line for line in out.splitlines() if "turns" in line)
    assert "alerts" in header
    code, out, _ = run(capsys, "show", sid, "--data", str(tmp_path), "--json")
    data = json.loads(out)
    assert [t["alert"]["reason"] if t["alert"] else None for t in data["turns"]] == [
        None,
        "asked_for_help",
        "crisis",
        None,
    ]
    assert [a["seq"] for a in data["alerts"]] == [2, 3]
    assert data["alerts"][1]["contact_names"] == ["Alex", "Jo"]
    code, out, _ = run(capsys, "show", sid, "--data", str(tmp_path))
    assert code == 0
    marked = [line for line in out.splitlines() if "ALERT" in line]
    assert any("2 ALERT" in line for line in marked) and any("3 ALERT" in line for line in marked)
    assert "HELP" in out and "2 help alert(s) in this session" in out


def test_show_says_how_each_turns_words_were_read(profiles, tmp_path, capsys, monkeypatch):
    """Issue 12 item 6: `arbor show` prints each turn's reading dim under what was said, and
    `--json` has it whole (as the record keeps it)."""
    household = profiles.household("demo")
    store = Store.open(tmp_path)
    manager = DialogueManager(profiles, household)
    sid = store.start_session(household, "demo", NOW)
    for i, text in enumerate(("get me the painkillers", "never mind", "scisors")):
        clock = NOW + timedelta(minutes=i)
        store.record_turn(sid, clock, CALM, manager.handle(text, CALM, clock))
    store.close()
    monkeypatch.setenv("COLUMNS", "400")  # a wide terminal: each cell on one line
    code, out, _ = run(capsys, "show", "last", "--data", str(tmp_path))
    assert code == 0
    flat = " ".join(out.split())
    assert "read as: ibuprofen (alias 'painkillers', 1.00) · template 'get me {object}'" in flat
    assert "read as: scissors (typo 'scisors', 0.93)" in flat
    code, out, _ = run(capsys, "show", "last", "--json", "--data", str(tmp_path))
    turns = json.loads(out)["turns"]
    assert [t["understanding"]["intent"] for t in turns] == ["fetch", "cancel", "fetch"]
    (typo,) = turns[2]["understanding"]["mentions"]
    assert (typo["object"], typo["how"], typo["said"], typo["score"]) == (
        "scissors",
        "typo",
        "scisors",
        0.933,
    )
