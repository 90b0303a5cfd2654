"""The scenario library: every transcript under ``transcripts/`` replays with all its
expectations holding, through the library and through the ``arbor replay`` CLI.

Each transcript is written from the policy reference (``../shared/spec/policy.md``), not from
what the program happens to do.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from assistant.scenarios.replay import Replayer, TranscriptResult
from assistant.scenarios.transcript import load_transcript, transcript_files
from policy.config import Profiles

ROOT = Path(__file__).resolve().parents[1]
TRANSCRIPTS = ROOT / "transcripts"
MIN_TRANSCRIPTS = 30


@pytest.fixture(scope="module")
def replayer(profiles: Profiles) -> Replayer:
    """One replayer for the module (engine and language matcher built once)."""
    return Replayer(profiles)


def _files(folder: Path) -> list[Path]:
    return transcript_files([folder])


def _failure_lines(result: TranscriptResult) -> list[str]:
    """One readable line per failed check: file, line, key, expected, actual."""
    out = []
    for turn, check in result.failures:
        actual = check.actual
        if check.key in ("reply_contains", "reply_not_contains"):
            actual = f"reply {actual!r}"
        out.append(
            f"{result.source}:{turn.line}: {turn.user!r}: {check.key} "
            f"expected {check.expected!r}, actual {actual!r}"
        )
    return out


def _run_cli(*args: str | Path, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, COLUMNS="250", NO_COLOR="1", TERM="dumb")
    return subprocess.run(
        [sys.executable, "-m", "assistant.cli", *map(str, args)],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=240,
    )


def _last_line(text: str) -> str:
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else ""


# --- the library ---------------------------------------------------------------------------


def test_every_transcript_replays(profiles: Profiles, replayer: Replayer) -> None:
    """Replay the whole folder; list every failed check of every file."""
    files = _files(TRANSCRIPTS)
    assert files, f"no transcripts found under {TRANSCRIPTS}"
    problems: list[str] = []
    for path in files:
        transcript = load_transcript(path, profiles)
        result = replayer.replay(transcript)
        problems.extend(_failure_lines(result))
    assert not problems, f"{len(problems)} failed check(s):\n" + "\n".join(problems)


def test_library_has_enough_transcripts_each_with_a_story(profiles: Profiles) -> None:
    """At least 30 transcripts, and each says in meta.story what it shows and which rule."""
    files = _files(TRANSCRIPTS)
    assert len(files) >= MIN_TRANSCRIPTS, f"only {len(files)} transcripts in {TRANSCRIPTS}"
    missing = []
    for path in files:
        story = load_transcript(path, profiles).meta.get("story")
        if not isinstance(story, str) or len(story.split()) < 10:
            missing.append(path.name)
    assert not missing, "transcripts without a meta.story paragraph: " + ", ".join(missing)


def test_transcript_names_are_numbered_and_unique() -> None:
    """NN_short_name.yaml, no number used twice."""
    names = [p.name for p in _files(TRANSCRIPTS)]
    numbers = [n.split("_", 1)[0] for n in names]
    assert all(n.isdigit() and len(n) == 2 for n in numbers), names
    dupes = sorted({n for n in numbers if numbers.count(n) > 1})
    assert not dupes, f"transcript numbers used twice: {dupes}"


# --- the CLI -------------------------------------------------------------------------------


def test_cli_replays_the_folder() -> None:
    """``arbor replay transcripts/`` ends with 'N passed, 0 failed' and exits 0."""
    n = len(_files(TRANSCRIPTS))
    result = _run_cli("replay", "transcripts/")
    assert _last_line(result.stdout) == f"{n} passed, 0 failed", result.stdout[-3000:] + result.stderr
    assert result.returncode == 0, result.stderr


WRONG = """\
name: A deliberately wrong expectation
household: demo
start: 2026-03-01T12:00:00
meta: {story: The blanket is everyday; expecting a refusal must fail.}
turns:
  - sense: {speaker: alex, emotion: calm}
  - user: "Could you bring me a blanket?"
    expect: {decision: deny}
"""

INVALID = """\
name: An invalid transcript
household: demo
turns:
  - sense: {speaker: alex}
  - user: "Could you bring me a blanket?"
    expect:
      decision: grant
      decison: grant
"""


def test_cli_exits_1_on_a_failed_expectation(tmp_path: Path) -> None:
    path = tmp_path / "99_wrong.yaml"
    path.write_text(WRONG)
    result = _run_cli("replay", path)
    assert result.returncode == 1, result.stdout + result.stderr
    assert _last_line(result.stdout) == "0 passed, 1 failed", result.stdout


def test_cli_exits_2_on_an_invalid_transcript(tmp_path: Path) -> None:
    """An unknown key: exit 2, and the message names the file, the line and the key."""
    path = tmp_path / "98_invalid.yaml"
    path.write_text(INVALID)
    result = _run_cli("replay", path)
    assert result.returncode == 2, result.stdout + result.stderr
    message = " ".join((result.stderr + result.stdout).split())
    assert path.name in message, message
    assert "decison" in message, message
    assert ":8" in message, f"line 8 not named: {message}"
