"""Every MUST of ``../shared/spec/policy.md`` is pinned by a test that names it.

The spec's page says so itself ("Where this page says MUST, the shipped defaults behave
exactly so and a test pins it"). This test reads the page and, for every MUST in it, looks for
a test that quotes it (the MUST and the words that follow it, whitespace aside), so that a MUST
added to the spec without a test fails here, naming the line.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT.parent / "shared" / "spec" / "policy.md"
WORDS_AFTER = 3
"""How many words after MUST (or MUST NOT) a test must quote."""


def _flat(text: str) -> str:
    """Lower case, markup and quotes gone, whitespace one space: a quote across lines matches."""
    text = re.sub(r"[`*\"'\u201c\u201d#]", "", text)
    return " ".join(text.lower().split())


def spec_musts(path: Path = SPEC) -> list[tuple[int, str]]:
    """(line, quote) for every MUST of the page after its opening paragraph's definition."""
    lines = path.read_text(encoding="utf-8").splitlines()
    flat_lines = [_flat(line) for line in lines]
    joined, starts = "", []
    for line in flat_lines:
        starts.append(len(joined))
        joined += line + " "
    found = []
    for m in re.finditer(r"\bmust( not)?((?: [^ ]+){" + str(WORDS_AFTER) + "})", joined):
        line_no = max(i for i, s in enumerate(starts) if s <= m.start()) + 1
        quote = re.split(r"[.;:()]", m.group(0).strip())[0].rstrip(", ")  # up to the sentence's end
        if "where this page says must" in joined[max(0, m.start() - 30) : m.end()]:
            continue  # the page's definition of MUST, not a rule
        found.append((line_no, quote))
    return found


@pytest.fixture(scope="module")
def tests_text() -> str:
    return _flat(" ".join(p.read_text(encoding="utf-8") for p in sorted(ROOT.glob("tests/test_*.py"))))


@pytest.mark.skipif(not SPEC.exists(), reason=f"the spec is not beside this checkout ({SPEC})")
def test_every_must_of_the_policy_spec_is_named_by_a_test(tests_text):
    musts = spec_musts()
    assert len(musts) >= 15, musts  # the page has them; a parse that finds none is wrong
    own = _flat(Path(__file__).read_text(encoding="utf-8"))
    others = tests_text.replace(own, "")
    missing = [f"policy.md:{line}: {quote!r}" for line, quote in musts if quote not in others]
    assert not missing, "MUSTs no test quotes:\n" + "\n".join(missing)
