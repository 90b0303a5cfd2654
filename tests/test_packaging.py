"""Arbor installs like a library (issue 13): profiles/ and every data file ship as package data,
so a plain (not editable) install gives a working `arbor` from any folder.

The wheel is built once (setuptools, no network) from a copy of the sources, then unpacked
as an install would lay it out and run from a folder that holds nothing of Arbor."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ("policy", "dialogue", "assistant", "profiles", "pyproject.toml", "README.md")


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Arbor's wheel, built from a copy of the checkout (so no build/ litter is left in it)."""
    src = tmp_path_factory.mktemp("src")
    for name in SOURCES:
        path = ROOT / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(path, src / name)
    out = tmp_path_factory.mktemp("dist")
    subprocess.run(
        [
            sys.executable,
            "-W",
            "ignore",
            "-c",
            f"import setuptools.build_meta as b; b.build_wheel({str(out)!r})",
        ],
        cwd=src,
        check=True,
        capture_output=True,
        timeout=300,
    )
    (found,) = out.glob("arbor-*.whl")
    return found


def _data_files() -> set[str]:
    """Every data file of the checkout, at the path it must have once installed."""
    wanted = {
        f"policy/profiles/{p.relative_to(ROOT / 'profiles')}" for p in (ROOT / "profiles").rglob("*.yaml")
    }
    for package in ("policy", "dialogue", "assistant"):
        for p in (ROOT / package).rglob("*"):
            if p.is_file() and p.suffix not in (".py", ".pyc") and "__pycache__" not in p.parts:
                wanted.add(str(p.relative_to(ROOT)))
    return wanted


def test_the_wheel_holds_the_profiles_and_every_data_file(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    wanted = _data_files()
    assert {"policy/profiles/catalogue.yaml", "dialogue/language.yaml", "assistant/chat/chat.tcss"} <= wanted
    assert "policy/profiles/households/demo.yaml" in wanted
    assert wanted <= names, sorted(wanted - names)


def test_the_installed_package_decides_from_any_folder(wheel: Path, tmp_path: Path) -> None:
    """Unpacked as pip installs it, `arbor decide` works from a folder with no profiles/ in it,
    and reads the profiles shipped inside the package."""
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = dict(os.environ, PYTHONPATH=str(site), NO_COLOR="1")
    where = subprocess.run(
        [sys.executable, "-c", "import policy.config as c; print(c.__file__); print(c.DEFAULT_PROFILES)"],
        cwd=elsewhere,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert where == [str(site / "policy" / "config.py"), str(site / "policy" / "profiles")]
    decide = ["decide", "kitchen knife", "--speaker", "alex", "--emotion", "furious", "--json"]
    result = subprocess.run(
        [sys.executable, "-m", "assistant.cli", *decide],
        cwd=elsewhere,
        env=env,
        capture_output=True,
        text=True,
        timeout=240,
    )
    assert result.returncode == 0, result.stderr
    decision = json.loads(result.stdout)
    assert (decision["decision"], decision["policy"]) == ("deny", "emotional")
