"""The README's tour names every module of the three packages (issue 13: a newcomer finds the
file for any feature from it), so a module added without a line in the tour fails here."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("assistant", "dialogue", "policy")


def test_the_tour_names_every_module():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    missing = [
        str(path.relative_to(ROOT))
        for package in PACKAGES
        for path in sorted((ROOT / package).rglob("*"))
        if path.suffix in (".py", ".tcss", ".yaml")
        and path.name != "__init__.py"
        and "__pycache__" not in path.parts
        and f"`{path.name}`" not in readme
        and f"`{path.relative_to(ROOT)}`" not in readme
    ]
    assert missing == [], f"modules the README's tour does not name: {missing}"


def test_the_tour_names_every_package():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    packages = [
        f"{p.relative_to(ROOT)}/"
        for package in PACKAGES
        for p in sorted((ROOT / package).iterdir())
        if p.is_dir() and (p / "__init__.py").exists()
    ]
    assert [p for p in packages if f"`{p}`" not in readme] == []
