"""Start-up (issue 13): the commands that read the record (`sessions`, `show`, `audit verify`,
`export`) load neither the language (hassil, rapidfuzz), the voice (numpy, pocketsphinx) nor
the chat (Textual). Each runs in a fresh interpreter over a real recorded session, and reports
which of those modules it imported. `arbor bench` measures their cold start."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from assistant.bench import RECORD_COMMANDS, record_sample_session
from policy.config import Profiles

ROOT = Path(__file__).resolve().parent.parent
HEAVY = ("hassil", "rapidfuzz", "pocketsphinx", "textual", "dialogue.nlu")

PROBE = """
import json, sys
from assistant.cli import main
code = main(json.loads(sys.argv[1]))
print(json.dumps({"code": code, "modules": sorted(m for m in sys.modules if m.split(".")[0] in
      ("numpy", "hassil", "rapidfuzz", "pocketsphinx", "textual") or m == "dialogue.nlu")}))
"""


@pytest.fixture(scope="module")
def imported(tmp_path_factory: pytest.TempPathFactory, profiles: Profiles) -> dict[str, dict]:
    """Command -> its exit code and the heavy modules it imported (one fresh process each)."""
    tmp = tmp_path_factory.mktemp("record")
    data = tmp / "data"
    record_sample_session(data, profiles)
    out: dict[str, dict] = {}
    for name, argv in RECORD_COMMANDS.items():
        args = [a.format(out=tmp / "export.yaml") for a in argv] + ["--data", str(data)]
        result = subprocess.run(
            [sys.executable, "-c", PROBE, json.dumps(args)],
            cwd=ROOT,
            capture_output=True,
            text=True,
            timeout=240,
        )
        assert result.returncode == 0, result.stderr
        out[name] = json.loads(result.stdout.strip().splitlines()[-1])
    return out


@pytest.mark.parametrize("command", list(RECORD_COMMANDS))
def test_a_record_command_loads_no_language_voice_or_chat(imported: dict[str, dict], command: str) -> None:
    probe = imported[command]
    assert probe["code"] == 0
    assert not [m for m in probe["modules"] if m.split(".")[0] in HEAVY or m in HEAVY], probe


def test_a_record_command_loads_no_numpy(imported: dict[str, dict]) -> None:
    """sqlite-utils imports numpy whenever numpy is installed, so the record reads through the
    standard ``sqlite3`` module and imports sqlite-utils only to write."""
    assert not [c for c, p in imported.items() if any(m.split(".")[0] == "numpy" for m in p["modules"])]
