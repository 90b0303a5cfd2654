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
