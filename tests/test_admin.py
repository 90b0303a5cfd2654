"""Admin actions (section 5.4): the role and the speaker's own PIN are required; the household
file is changed only when both hold, with its comments kept."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from policy.config import load_profiles

ROOT = Path(__file__).resolve().parent.parent
DEMO = ROOT / "profiles" / "households" / "demo.yaml"


@pytest.fixture
def household(tmp_path) -> Path:
    path = tmp_path / "home.yaml"
    shutil.copy(DEMO, path)
    return path


@pytest.fixture(autouse=True)
def data_dir(tmp_path, monkeypatch) -> Path:
    """Every attempt is recorded: in a record of the test's own (ARBOR_DATA), never the user's."""
    data = tmp_path / "data"
    monkeypatch.setenv("ARBOR_DATA", str(data))
    return data


def admin(*args: str, pin: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "assistant.cli", "admin", *args, "--pin-stdin"],
        cwd=ROOT,
        input=pin + "\n",
        capture_output=True,
        text=True,
    )


def test_designating_a_personal_object_needs_the_role_and_the_speakers_own_pin(household):
    """Section 5.4: an admin action MUST require the role and the speaker's own PIN."""
    before = household.read_text()
    wrong_pin = admin(
        "personal", "tv remote", "--owner", "sam", "--as", "alex", "--household", str(household), pin="0000"
    )
    assert wrong_pin.returncode == 2 and "PIN" in wrong_pin.stderr
    others_pin = admin(
        "personal", "tv remote", "--owner", "sam", "--as", "alex", "--household", str(household), pin="5678"
    )
    assert others_pin.returncode == 2  # Jo's PIN does not confirm Alex's action
    no_role = admin(
        "personal", "tv remote", "--owner", "sam", "--as", "sam", "--household", str(household), pin="1234"
    )
    assert no_role.returncode == 2 and "role" in no_role.stderr
    assert household.read_text() == before
    done = admin(
        "personal",
        "remote",
        "--owner",
        "sam",
        "--share",
        "lu",
        "--as",
        "jo",
        "--household",
        str(household),
        pin="5678",
    )
    assert done.returncode == 0, done.stderr
    h = load_profiles().household(household)
    designation = h.personal_object("tv remote")
    assert designation.owner == "sam" and designation.shared_with == ("lu",)
    assert "# The demo household" in household.read_text()  # comments survive


def test_a_designator_cannot_take_over_someone_elses_personal_object(household):
    """'Objects previously designated as personal may not be selected by the next additional user.'"""
    before = household.read_text()
    done = admin(
        "personal",
        "reading glasses",
        "--owner",
        "jo",
        "--as",
        "jo",
        "--household",
        str(household),
        pin="5678",
    )
    assert done.returncode == 2 and "already personal" in done.stderr
    assert household.read_text() == before


def test_only_the_policy_owner_gives_or_takes_roles(household):
    """Section 5.4: the policy owner names who may designate personal objects."""
    refused = admin("role", "sam", "designator", "--as", "jo", "--household", str(household), pin="5678")
    assert refused.returncode == 2
    done = admin(
        "role", "jo", "designator", "--revoke", "--as", "alex", "--household", str(household), pin="1234"
    )
    assert done.returncode == 0, done.stderr
    assert "designator" not in load_profiles().household(household).member("jo").roles


# --- issue 11: hardening ------------------------------------------------------------------


def admin_in_process(monkeypatch, capsys, *args: str, pin: str) -> tuple[int, str]:
    """The same command in this process (fast), the PIN on standard input."""
    import io

    from assistant.cli import main

    monkeypatch.setattr(sys, "stdin", io.StringIO(pin + "\n"))
    capsys.readouterr()
    code = main(["admin", *args, "--pin-stdin"])
    out = capsys.readouterr()
    return code, out.out + out.err


def attempts(data: Path) -> list[dict]:
    import json
    import sqlite3

    conn = sqlite3.connect(data / "arbor.db")
    try:
        rows = conn.execute("select body from events where kind = 'admin' order by chain_seq").fetchall()
    finally:
        conn.close()
    return [json.loads(r[0]) for r in rows]


def test_a_refusal_reads_the_same_whether_the_role_or_the_pin_was_wrong(household, monkeypatch, capsys):
    """Item 7: the refusal does not tell who holds a role before any PIN is checked."""
    role = ("role", "kai", "designator", "--household", str(household))
    no_role = admin_in_process(monkeypatch, capsys, *role, "--as", "jo", pin="5678")
    wrong_pin = admin_in_process(monkeypatch, capsys, *role, "--as", "alex", pin="0000")
    stranger = admin_in_process(monkeypatch, capsys, *role, "--as", "nobody", pin="1234")
    assert no_role[0] == wrong_pin[0] == stranger[0] == 2
    texts = {
        text.replace(who, "WHO")
        for text, who in ((no_role[1], "jo"), (wrong_pin[1], "alex"), (stranger[1], "nobody"))
    }
    assert len(texts) == 1, texts


def test_every_attempt_is_a_chained_row_without_the_pin(household, data_dir, monkeypatch, capsys):
    """Item 7: allowed and refused attempts are in the record (and in its chain); the PIN never is."""
    from assistant.record.store import Store

    args = ("role", "kai", "designator", "--household", str(household), "--as", "alex")
    assert admin_in_process(monkeypatch, capsys, *args, pin="9876")[0] == 2
    assert admin_in_process(monkeypatch, capsys, *args, pin="1234")[0] == 0
    rows = attempts(data_dir)
    assert [r["outcome"] for r in rows] == ["refused", "allowed"]
    assert all(r["speaker"] == "alex" and r["action"] == "role" for r in rows)
    raw = (data_dir / "arbor.db").read_bytes()
    assert b"9876" not in raw and b"1234" not in raw
    store = Store.open(data_dir)
    assert store.verify().ok and store.verify().checked == 2
    store.close()


def test_five_wrong_pins_lock_the_members_admin_actions_for_15_minutes(
    household, data_dir, monkeypatch, capsys
):
    """Item 7: after 5 wrong PINs the right one is refused too, and a new process (a restart)
    finds the lock in the record; it ends after 15 minutes."""
    from datetime import datetime, timedelta

    from assistant.record.store import Store

    before = household.read_text()
    args = ("role", "kai", "designator", "--household", str(household), "--as", "alex")
    for _ in range(4):
        assert admin_in_process(monkeypatch, capsys, *args, pin="0000")[0] == 2
    code, text = admin_in_process(monkeypatch, capsys, *args, pin="0000")
    assert code == 2 and "locked for 15 minutes" in text
    code, text = admin_in_process(monkeypatch, capsys, *args, pin="1234")
    assert code == 2 and "locked until" in text
    restarted = admin(*args, pin="1234")  # a new process
    assert restarted.returncode == 2 and "locked until" in restarted.stderr, restarted.stderr
    assert household.read_text() == before
    assert [r["outcome"] for r in attempts(data_dir)] == ["refused"] * 5 + ["locked"] * 2
    name = load_profiles().household(household).name
    store = Store.open(data_dir)
    try:
        until = store.admin_locked_until(name, "alex")
        assert until is not None and until - datetime.now() <= timedelta(minutes=15)
        assert store.admin_locked_until(name, "alex", until + timedelta(seconds=1)) is None
        assert store.admin_locked_until(name, "jo") is None  # another member is not locked
    finally:
        store.close()


def test_roles_go_to_adults_only(household, monkeypatch, capsys):
    """Item 7: the owner cannot make a child (or a teenager) an owner or a designator."""
    before = household.read_text()
    for member in ("lu", "sam", "noor"):
        code, text = admin_in_process(
            monkeypatch,
            capsys,
            "role",
            member,
            "owner",
            "--household",
            str(household),
            "--as",
            "alex",
            pin="1234",
        )
        assert code == 2 and "adults only" in text
    assert household.read_text() == before


def test_arbor_pin_reads_the_pin_from_standard_input_never_the_command_line():
    """Item 7: no `--pin` argument; the PIN comes from a prompt or standard input."""
    from policy.household import verify_pin

    def pin(*args: str, stdin: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [sys.executable, "-m", "assistant.cli", "pin", *args],
            cwd=ROOT,
            input=stdin,
            capture_output=True,
            text=True,
        )

    done = pin(stdin="2468\n")
    assert done.returncode == 0 and verify_pin("2468", done.stdout.strip())
    assert pin("--pin", "2468", stdin="").returncode == 2  # argparse: unrecognised argument
    bad = pin(stdin="12\n")
    assert bad.returncode == 2 and "4 to 12 digits" in bad.stderr
