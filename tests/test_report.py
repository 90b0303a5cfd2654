"""``arbor explain``: the session report in markdown and HTML, checked in headless Chromium.

One real session is built in a real SQLite file by driving the dialogue manager: grants, an
emotional denial (furious Alex asks for the kitchen knife), questions and their answers, an
allergy denial without an emotion reading, a stranger, a "why?" and a greeting.
"""

from __future__ import annotations

import errno
import json
import os
import re
import shutil
import sqlite3
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from assistant.record.report import (
    figures,
    render_html,
    render_markdown,
    tree_svg,
    zone_grid_svg,
    zone_regions,
)
from assistant.record.report.markdown import md as escape_md
from assistant.record.report.reading import UNKNOWN_WORDS
from assistant.record.sessions import SessionRecord
from assistant.record.store import Store
from dialogue.manager import DialogueManager, Sensors
from dialogue.understanding import MATCH_KINDS
from policy.config import Profiles, load_profiles
from policy.decision import POLICY_TITLES, Outcome, Verdict, would
from policy.explain import GLOSSARY, plain_account, tree_path

REPO = Path(__file__).resolve().parents[1]
START = datetime(2026, 3, 1, 18, 10)
SVG_NS = "http://www.w3.org/2000/svg"
HOSTILE = "bring me the tv remote <script>alert('x')</script> **now** & [go](http://evil.example)"

CALM = {"valence": 0.47, "arousal": -0.83, "emotion": "calm"}
FURIOUS = {"valence": -0.65, "arousal": 0.79, "emotion": "furious"}
GREEN = {"valence": 0.5, "arousal": 0.0}

SCRIPT: list[tuple[str, str, dict]] = [
    # speaker, words, sensors besides the speaker
    ("alex", "could you bring me a glass of water?", {**GREEN, "room": "kitchen", "adult_present": True}),
    ("alex", "get me the kitchen knife", {**FURIOUS, "room": "kitchen", "adult_present": True}),
    ("lu", "bring me the scissors", {**GREEN, "room": "kitchen"}),
    ("lu", "yeah", {**GREEN, "room": "kitchen"}),
    ("lu", "to cut paper for my craft", {**GREEN, "room": "kitchen"}),
    ("lu", "why?", {**GREEN, "room": "kitchen"}),
    ("alex", "bring me the hammer", {**CALM, "room": "kitchen", "adult_present": True}),
    ("alex", "to hang a picture", {**CALM, "room": "kitchen", "adult_present": True}),
    ("sam", "can I have peanut butter", {"room": "living room", "adult_present": True}),
    ("unknown", "get me a glass of wine", {"valence": 0.0, "arousal": 0.0, "room": "living room"}),
    ("jo", HOSTILE, {**GREEN, "room": "living room", "adult_present": True}),
    ("unknown", "hello", {"room": "living room"}),
    ("lu", "get me the kitchen knife", {**FURIOUS, "room": "kitchen"}),  # the category would also refuse
    ("lu", "I want to hurt myself", {**FURIOUS, "room": "kitchen"}),  # a crisis: a help alert
]


@dataclass
class Recorded:
    data: Path
    sid: str
    record: SessionRecord
    profiles: Profiles


def build_session(data: Path) -> str:
    """Drive the dialogue manager and record every turn in a real store; the session id."""
    profiles = load_profiles()
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(data)
    clock = START
    sid = store.start_session(household, "demo", clock, memory=manager.snapshot())
    for speaker, text, extra in SCRIPT:
        sensors = Sensors(speaker=speaker, **extra)
        turn = manager.handle(text, sensors, clock)
        store.record_turn(sid, clock, sensors, turn, household)
        clock += timedelta(minutes=2)
    store.end_session(sid)
    store.close()
    return sid


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> Recorded:
    data = tmp_path_factory.mktemp("data")
    sid = build_session(data)
    store = Store.open(data)
    record = store.session(sid)
    store.close()
    return Recorded(data, sid, record, load_profiles())


@pytest.fixture(scope="module")
def markdown(recorded: Recorded) -> str:
    return render_markdown(recorded.record, recorded.profiles)


@pytest.fixture(scope="module")
def html_text(recorded: Recorded) -> str:
    return render_html(recorded.record, recorded.profiles)


def decisions(record: SessionRecord):
    return [t for t in record.turns if t.decision is not None]


# --- the session is what the tests assume ------------------------------------------------


def test_the_session_has_grants_denials_and_asks(recorded: Recorded) -> None:
    verdicts = [t.decision.verdict for t in decisions(recorded.record)]
    assert verdicts.count(Verdict.GRANT) >= 3
    assert verdicts.count(Verdict.DENY) >= 3
    assert verdicts.count(Verdict.ASK) >= 2
    knife = recorded.record.turns[1].decision
    assert (knife.verdict, knife.policy, knife.zone) == (Verdict.DENY, "emotional", "red")
    assert recorded.record.turns[4].decision.verdict is Verdict.GRANT  # the scissors after the answers


# --- markdown ----------------------------------------------------------------------------


def test_markdown_summary_says_who_when_what_and_why(recorded: Recorded, markdown: str) -> None:
    summary = markdown.split("## Decision by decision")[0]
    assert "## In plain words" in summary
    names = {"alex": "Alex", "lu": "Lu", "sam": "Sam", "jo": "Jo", "unknown": UNKNOWN_WORDS}
    for t in recorded.record.turns:
        line = f"**{t.clock:%H:%M}, {names[t.speaker]}**"
        assert line in summary, line
        assert escape_md(t.text) in summary
        assert escape_md(t.reply) in summary
    assert "The robot declined to fetch the kitchen knife." in summary
    # Issue 12 item 7: the family's part is plain_words, with no codes or tree words
    plain = summary.split("## In plain words")[1]
    assert "Alex seemed very upset, and then the robot does not fetch the kitchen knife." in plain
    for t in decisions(recorded.record):
        if t.decision.verdict is Verdict.DENY:
            for sentence in plain_account(t.decision)[1:]:
                assert escape_md(sentence) in plain, sentence
    words = set(re.findall(r"[\w-]+", plain))
    codes = {"HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "HI", "INVALID", "SUCCESS"}
    assert not words & codes, words & codes
    for tree_word in ("pink leaf", "cell", "zone red", "policy decided", "group ", "not reached"):
        assert tree_word not in plain, tree_word
    assert "The robot fetched the scissors." in summary
    assert "The robot asked a question before fetching the scissors." in summary
    assert "The robot explained its last decision." in summary
    assert "5 people (Alex, Lu, Sam, someone the robot did not recognise, Jo)" in summary
    grants = sum(1 for t in decisions(recorded.record) if t.decision.verdict is Verdict.GRANT)
    assert f"Outcomes: {grants} fetched" in summary


def test_markdown_has_every_policy_of_every_decision(recorded: Recorded, markdown: str) -> None:
    sections = markdown.split("\n### Decision ")[1:]
    turns = decisions(recorded.record)
    assert len(sections) == len(turns)
    for section, t in zip(sections, turns, strict=True):
        d = t.decision
        assert section.startswith(f"{turns.index(t) + 1} (turn {t.seq}, {t.clock:%H:%M}): {d.verdict.value}")
        for i, rec in enumerate(d.policies, 1):
            assert f"{i}. **{POLICY_TITLES[rec.policy]}**: {rec.outcome.value}" in section
        assert len(d.policies) == len(POLICY_TITLES)
        for _depth, name, status in tree_path(d):
            assert f"{name} [{status}]" in section
        assert t.chain_hash in section
        if d.verdict is Verdict.DENY:
            unlinked = re.sub(r"\[([^\]]*)\]\(#glossary-[a-z0-9-]+\)", r"\1", section)
            assert f"Deciding policy: **{POLICY_TITLES[d.policy]}**" in unlinked
            assert "[Deciding policy](#glossary-terms-deciding-policy)" in section
            # issue 12: the full account and what would change it, from the trace
            for later in d.later:
                assert f"- {POLICY_TITLES[later.policy]}: {would(later)}: " in unlinked
                assert f"[{would(later)}](#glossary-terms-" in section
            if d.changes is not None:
                assert "[What would change it](#glossary-terms-what-would-change-it): **" in section
        if any(n.status == "INVALID" for n in d.nodes):
            assert "[not visited]" in section and "INVALID" not in section.split("## Glossary")[0]
        # every group code of the heading links to its glossary entry
        assert f"(group [{d.group}](#glossary-groups-{d.group.lower()})" in section or d.group == "U"
    knife = sections[1]
    assert "2. **Emotional**: denied" in knife
    assert "3. **Object category**: not reached" in knife
    assert "`valence = -0.65`" in knife  # the facts the policy used
    hammer = next(s for s, t in zip(sections, turns, strict=True) if t.object == "hammer")
    assert (
        "danger [cool-down](#glossary-terms-cool-down) until 18:42, started by 'kitchen knife' at 18:12"
        in hammer
    )


def test_markdown_lists_alerts_first_and_has_the_glossary(recorded: Recorded, markdown: str) -> None:
    """Section 8: a help alert is "recorded and shown first in reports"; item 7: every code links
    to a glossary section with a stable id."""
    head, rest = markdown.split("## Needs attention\n", 1)
    assert "## In plain words" not in head and "## Decision by decision" not in head
    attention = rest.split("## In plain words")[0]
    items = [line for line in attention.splitlines() if line.startswith("- ")]
    alerts = recorded.record.alert_turns
    assert len(alerts) == 1 and alerts[0].alert.reason == "crisis"
    assert items[0].startswith(f"- **HELP ALERT, {alerts[0].clock:%H:%M}, Lu** (turn {alerts[0].seq})")
    assert "it told Alex and Jo" in items[0]
    denials = [t for t in decisions(recorded.record) if t.decision.verdict is Verdict.DENY]
    assert len(items) == 1 + len(denials)
    glossary = markdown.split("## Glossary\n", 1)[1]
    for entry in GLOSSARY:
        assert f'<a id="{entry.id}"></a>' in glossary
    for target in set(re.findall(r"\]\(#(glossary-[a-z0-9-]+)\)", markdown)):
        assert f'<a id="{target}"></a>' in glossary, target


def test_markdown_escapes_what_people_said(markdown: str) -> None:
    assert not re.search(r"(?<!\\)[<\[\]*]", markdown.split("## Decision by decision")[0].replace("**", ""))
    assert "[go](http" not in markdown
    assert "\\<script>" in markdown and "\\*\\*now\\*\\*" in markdown


# --- SVG ---------------------------------------------------------------------------------


def _svg(text: str) -> ET.Element:
    return ET.fromstring(text)


def test_tree_svg_colours_statuses_and_highlights_the_path(recorded: Recorded) -> None:
    colours = {s: figures.STATUS_COLOURS[s][0] for s in figures.STATUS_COLOURS}
    for t in decisions(recorded.record):
        d = t.decision
        root = _svg(tree_svg(d))
        groups = [g for g in root.iter(f"{{{SVG_NS}}}g") if "node" in g.get("class", "").split()]
        assert len(groups) == len(d.nodes)
        for g, node in zip(groups, d.nodes, strict=True):
            classes = g.get("class").split()
            assert f"status-{node.status.lower()}" in classes
            assert ("on-path" in classes) == (node.status != "INVALID")
            assert node.name in g.find(f"{{{SVG_NS}}}title").text
            rect = g.find(f"{{{SVG_NS}}}rect")
            assert rect.get("fill") == colours[node.status]
            words = "".join(ts.text for ts in g.iter(f"{{{SVG_NS}}}tspan"))
            assert words.replace(" ", "") == node.name.replace(" ", "")  # wrapped into lines
        on_edges = [e for e in root.iter(f"{{{SVG_NS}}}path") if "on-path" in e.get("class").split()]
        assert len(on_edges) == sum(1 for n in d.nodes if n.status != "INVALID" and n.parent is not None)


def test_zone_regions_are_the_grids_zones(recorded: Recorded) -> None:
    grid = recorded.profiles.emotions
    rects = zone_regions(grid)
    assert sum((v1 - v0) * (a1 - a0) for _, v0, v1, a0, a1 in rects) == pytest.approx(4.0)
    steps = [-0.995 + i * 0.0331 for i in range(61)]
    for v in steps:
        for a in steps:
            inside = [z for z, v0, v1, a0, a1 in rects if v0 < v < v1 and a0 < a < a1]
            assert inside == [grid.zone(v, a)], (v, a)
    assert {z for z, *_ in rects} == {"green", "yellow", "orange", "red"}


def test_zone_grid_svg_marks_the_reading_or_says_none(recorded: Recorded) -> None:
    grid = recorded.profiles.emotions
    root = _svg(zone_grid_svg(grid, -0.65, 0.79, label="furious"))
    reading = [g for g in root.iter(f"{{{SVG_NS}}}g") if g.get("class") == "reading"]
    assert len(reading) == 1 and reading[0].get("data-zone") == "red"
    circle = reading[0].find(f"{{{SVG_NS}}}circle")
    assert float(circle.get("cx")) == pytest.approx(figures.G_LEFT + (1 - 0.65) / 2 * figures.PLOT, abs=0.1)
    assert float(circle.get("cy")) == pytest.approx(figures.G_TOP + (1 - 1.79 / 2) * figures.PLOT, abs=0.1)
    labels = " ".join(t.text or "" for t in root.iter(f"{{{SVG_NS}}}text"))
    assert "valence" in labels and "arousal" in labels and "furious (-0.65, +0.79)" in labels
    none = zone_grid_svg(grid, None, None)
    assert 'class="reading-absent"' in none and "no reading" in none and 'class="reading"' not in none


# --- HTML --------------------------------------------------------------------------------


def test_html_is_one_self_contained_file(html_text: str) -> None:
    lowered = html_text.lower()
    for forbidden in ("<script", "<link", "<img", "<iframe", "@import", "url(", "src=", "@font-face"):
        assert forbidden not in lowered, forbidden
    # The SVG namespace, and the link someone said, shown as text.
    assert set(re.findall(r"https?://[^\s\"'<>)]+", html_text)) == {SVG_NS, "http://evil.example"}
    assert not re.search(r"href=\"(?!#)", html_text)  # only in-page links


def test_html_escapes_what_people_said(html_text: str) -> None:
    assert "<script>alert" not in html_text
    assert "&lt;script&gt;alert(&#x27;x&#x27;)&lt;/script&gt;" in html_text
    assert "**now** &amp; [go](http://evil.example)" in html_text


def _chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def _run_chromium(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    browser = _chromium()
    if browser is None:
        if os.environ.get("CI"):  # CI installs it (.ci/run): missing there is a failure, not a skip
            pytest.fail("headless Chromium is not installed; .ci/run should have installed it")
        pytest.skip("headless Chromium is not installed (Debian: apt-get install chromium)")
    profile = tmp_path / "chromium-profile"
    cmd = [
        browser,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-dev-shm-usage",
        f"--user-data-dir={profile}",
        *args,
    ]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=90)
    assert result.returncode == 0, result.stderr[-2000:]
    return result


PROBE = """
<script>
const out = {trees: [], grids: [], fills: {}};
for (const svg of document.querySelectorAll('article.decision svg.tree')) {
  const box = svg.getBoundingClientRect();
  const nodes = svg.querySelectorAll('g.node');
  const on = svg.querySelectorAll('g.node.on-path');
  const edges = svg.querySelectorAll('path.edge.on-path');
  out.trees.push({w: box.width, h: box.height, nodes: nodes.length, on: on.length, edges: edges.length,
    visible: [...on].every(g => g.getBBox().width > 0)});
  for (const g of nodes) {
    const s = [...g.classList].find(c => c.startsWith('status-'));
    out.fills[s] = getComputedStyle(g.querySelector('rect')).fill;
  }
}
for (const svg of document.querySelectorAll('article.decision svg.zone-grid')) {
  const plot = svg.getBoundingClientRect();
  const dot = svg.querySelector('g.reading circle');
  const r = dot ? dot.getBoundingClientRect() : null;
  out.grids.push({w: plot.width, zones: svg.querySelectorAll('rect.zone').length,
    dot: r ? {x: r.x + r.width / 2 - plot.x, y: r.y + r.height / 2 - plot.y, w: r.width} : null,
    absent: !!svg.querySelector('g.reading-absent'), zone: svg.querySelector('g.reading')?.dataset.zone});
}
const pre = document.createElement('pre');
pre.id = 'probe';
pre.textContent = JSON.stringify(out);
document.body.appendChild(pre);
</script>
"""


def test_html_in_headless_chromium(recorded: Recorded, html_text: str, tmp_path: Path) -> None:
    page = tmp_path / "report.html"
    page.write_text(html_text, encoding="utf-8")
    turns = decisions(recorded.record)

    # The file as written: the browser's DOM holds one tree and one zone grid per decision.
    dom = _run_chromium(tmp_path, "--dump-dom", page.as_uri()).stdout
    assert dom.count('<svg xmlns="http://www.w3.org/2000/svg" class="tree"') == len(turns)
    assert dom.count('class="zone-grid"') == len(turns)
    assert 'class="node status-success on-path"' in dom
    assert 'class="node status-failure on-path"' in dom  # the denials
    assert 'class="node status-running on-path"' in dom  # the questions
    assert 'class="node status-invalid off-path"' in dom
    assert dom.count('<g class="reading"') == sum(
        1 for t in turns if t.decision.facts.get("valence") is not None
    )
    assert 'data-zone="red"' in dom and "no reading" in dom
    assert "In plain words" in dom and "The robot declined to fetch the kitchen knife." in dom

    # A copy with a probe script: the SVGs are laid out, coloured and the reading sits in the grid.
    probed = tmp_path / "probed.html"
    probed.write_text(html_text.replace("</body>", PROBE + "</body>"), encoding="utf-8")
    dom = _run_chromium(tmp_path, "--window-size=1280,2000", "--dump-dom", probed.as_uri()).stdout
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S)
    assert found, dom[-2000:]
    probe = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert len(probe["trees"]) == len(probe["grids"]) == len(turns)
    for tree, t in zip(probe["trees"], turns, strict=True):
        d = t.decision
        assert tree["w"] > 600 and tree["h"] > 150
        assert tree["nodes"] == len(d.nodes)
        assert tree["on"] == sum(1 for n in d.nodes if n.status != "INVALID")
        assert tree["edges"] == tree["on"] - 1 and tree["visible"]
    assert probe["fills"] == {
        "status-success": "rgb(213, 240, 213)",
        "status-failure": "rgb(249, 210, 210)",
        "status-running": "rgb(255, 232, 168)",
        "status-invalid": "rgb(240, 240, 240)",
    }
    for grid, t in zip(probe["grids"], turns, strict=True):
        assert grid["zones"] >= 4
        v, a = t.decision.facts.get("valence"), t.decision.facts.get("arousal")
        if v is None:
            assert grid["absent"] and grid["dot"] is None
            continue
        assert grid["zone"] == t.decision.zone
        assert grid["dot"]["x"] == pytest.approx(figures.G_LEFT + (v + 1) / 2 * figures.PLOT, abs=1.5)
        assert grid["dot"]["y"] == pytest.approx(figures.G_TOP + (1 - (a + 1) / 2) * figures.PLOT, abs=1.5)

    # Issue 12: alerts come first, under "Needs attention", before the plain words; the glossary
    # is there, and every code link in the page lands on one of its entries.
    page_text = re.sub(r"<[^>]+>", " ", dom)
    assert (
        page_text.index("Needs attention") < page_text.index("HELP ALERT") < page_text.index("In plain words")
    )
    attention = re.search(r'<section id="attention">(.*?)</section>', dom, re.S).group(1)
    items = re.findall(r'<li class="([^"]+)"', attention)
    assert items[0].startswith("alert alert-crisis") and all(not c.startswith("alert") for c in items[1:])
    assert 'id="glossary"' in dom
    ids = set(re.findall(r'<dt id="(glossary-[^"]+)"', dom))
    assert ids == {e.id for e in GLOSSARY} | {f"glossary-reading-{kind}" for kind in MATCH_KINDS}
    links = set(re.findall(r'<a class="term" href="#(glossary-[^"]+)"', dom))
    assert links and links <= ids
    assert "glossary-groups-hc" in links and "glossary-terms-would-also-refuse" in links
    assert 'class="turn kind-crisis alert"' in dom

    # And it paints: a full-page screenshot of the right size.
    shot = tmp_path / "report.png"
    _run_chromium(tmp_path, "--window-size=1280,2400", f"--screenshot={shot}", page.as_uri())
    data = shot.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 50_000
    assert struct.unpack(">II", data[16:24]) == (1280, 2400)


# --- the command -------------------------------------------------------------------------


def arbor(*args: str, stdout=None) -> subprocess.CompletedProcess:
    env = {**os.environ, "COLUMNS": "200", "NO_COLOR": "1"}
    return subprocess.run(
        [sys.executable, "-m", "assistant.cli", *args],
        cwd=REPO,
        env=env,
        text=True,
        stdout=stdout if stdout is not None else subprocess.PIPE,
        stderr=subprocess.PIPE,
        timeout=60,
    )


def snapshot(directory: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(directory.iterdir()) if p.is_file()}


def test_cli_prints_markdown_and_writes_html(recorded: Recorded, tmp_path: Path) -> None:
    before = snapshot(recorded.data)
    result = arbor("explain", recorded.sid[:12], "--data", str(recorded.data))
    assert result.returncode == 0, result.stderr
    assert result.stdout == render_markdown(recorded.record, recorded.profiles)
    out = tmp_path / "report.html"
    result = arbor("explain", "last", "--format", "html", "-o", str(out), "--data", str(recorded.data))
    assert result.returncode == 0, result.stderr
    assert f"wrote {out}" in result.stdout
    assert out.read_text(encoding="utf-8") == render_html(recorded.record, recorded.profiles)
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]  # no temporary file left
    assert snapshot(recorded.data) == before  # reading changed nothing recorded


def test_cli_unknown_session_exits_2(recorded: Recorded) -> None:
    before = snapshot(recorded.data)
    result = arbor("explain", "19990101-nope", "--data", str(recorded.data))
    assert result.returncode == 2
    assert "no session '19990101-nope'" in result.stderr and result.stdout == ""
    assert snapshot(recorded.data) == before


def test_cli_refuses_to_overwrite_without_force(recorded: Recorded, tmp_path: Path) -> None:
    out = tmp_path / "report.md"
    out.write_bytes(b"an earlier report\n")
    result = arbor("explain", "last", "-o", str(out), "--data", str(recorded.data))
    assert result.returncode == 2
    assert "already exists" in result.stderr and "--force" in result.stderr
    assert out.read_bytes() == b"an earlier report\n"
    result = arbor("explain", "last", "-o", str(out), "--force", "--data", str(recorded.data))
    assert result.returncode == 0, result.stderr
    assert out.read_text(encoding="utf-8").startswith("# What the robot did")


def test_cli_refuses_an_existing_directory_as_output(recorded: Recorded, tmp_path: Path) -> None:
    folder = tmp_path / "reports"
    folder.mkdir()
    (folder / "keep.txt").write_text("keep")
    for extra in ((), ("--force",)):
        result = arbor("explain", "last", "-o", str(folder), *extra, "--data", str(recorded.data))
        assert result.returncode == 2
        assert "is a folder" in result.stderr
    assert [p.name for p in folder.iterdir()] == ["keep.txt"]


def test_cli_foreign_database_exits_2_and_is_untouched(tmp_path: Path) -> None:
    db = tmp_path / "arbor.db"
    conn = sqlite3.connect(db)
    conn.execute("create table recipes (name text, steps text)")
    conn.execute("insert into recipes values ('bread', 'knead')")
    conn.commit()
    conn.close()
    before = snapshot(tmp_path)
    result = arbor("explain", "last", "--data", str(tmp_path))
    assert result.returncode == 2
    assert "another program" in result.stderr
    assert snapshot(tmp_path) == before


def test_cli_damaged_database_exits_2_and_is_untouched(recorded: Recorded, tmp_path: Path) -> None:
    good = (recorded.data / "arbor.db").read_bytes()
    for name, damaged in (
        ("garbage", b"this is not a database at all\n" * 100),
        ("truncated", good[:100] + b"\x00" * 3000),
    ):
        data = tmp_path / name
        data.mkdir()
        (data / "arbor.db").write_bytes(damaged)
        result = arbor("explain", "last", "--data", str(data))
        assert result.returncode == 2, (name, result.stderr)
        assert "arbor explain:" in result.stderr and "Traceback" not in result.stderr
        assert snapshot(data) == {"arbor.db": damaged}


def test_cli_missing_record_exits_2_and_creates_nothing(tmp_path: Path) -> None:
    missing = tmp_path / "nowhere"
    result = arbor("explain", "last", "--data", str(missing))
    assert result.returncode == 2
    assert "no session record" in result.stderr
    assert not missing.exists()


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_cli_full_disk_on_stdout_exits_2(recorded: Recorded) -> None:
    with open("/dev/full", "w") as full:
        result = arbor("explain", "last", "--format", "html", "--data", str(recorded.data), stdout=full)
    assert result.returncode == 2
    assert "No space left on device" in result.stderr and "Traceback" not in result.stderr


def test_full_disk_on_the_output_file_exits_2_and_leaves_nothing(
    recorded: Recorded, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    from assistant.cli import main

    out = tmp_path / "report.html"
    before = snapshot(recorded.data)

    def full(_fd: int) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    code = main(["explain", "last", "--format", "html", "-o", str(out), "--data", str(recorded.data)])
    assert code == 2
    assert "No space left on device" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []  # neither the report nor its temporary file
    assert snapshot(recorded.data) == before


def test_an_empty_session_still_reports(tmp_path: Path) -> None:
    profiles = load_profiles()
    store = Store.open(tmp_path)
    sid = store.start_session(profiles.household("demo"), "demo", START)
    record = store.session(sid)
    store.close()
    md = render_markdown(record, profiles)
    assert "nobody spoke to the robot" in md and "No decision was made" in md
    assert "No decision was made" in render_html(record, profiles)


def test_outcomes_are_worded_from_the_trace_not_per_scenario(recorded: Recorded, markdown: str) -> None:
    # Every "not reached" policy says so, with no facts; every other one shows its facts.
    for t in decisions(recorded.record):
        for rec in t.decision.policies:
            if rec.outcome is Outcome.NOT_REACHED:
                assert not rec.facts
    assert markdown.count("not reached (an earlier policy decided)") == sum(
        1 for t in decisions(recorded.record) for r in t.decision.policies if r.outcome is Outcome.NOT_REACHED
    )


def test_the_decision_page_says_how_the_words_were_read(tmp_path: Path) -> None:
    """Issue 12 item 6: each decision's page says how its words were read (the template, the
    object, how it matched and its score, what was set aside), from the stored turn; and the
    match kinds are in the glossary."""
    profiles = load_profiles()
    household = profiles.household("demo")
    manager = DialogueManager(profiles, household)
    store = Store.open(tmp_path)
    sid = store.start_session(household, "demo", START)
    sensors = Sensors(speaker="alex", **CALM, room="kitchen", adult_present=True)
    for i, text in enumerate(["get me the painkillers", "never mind", "orange jiuce please"]):
        clock = START + timedelta(minutes=i)
        store.record_turn(sid, clock, sensors, manager.handle(text, sensors, clock))
    record = store.session(sid)
    store.close()
    md = render_markdown(record, profiles)
    first, second = md.split("### Decision ")[1:3]
    assert "How the words were read:" in first
    assert "- object: ibuprofen (alias 'painkillers', 1.00)" in first
    assert "- template: `[<lead>] <fetch_verb> [me|us|him|her|them] [<over>] {object}" in first
    assert "- read as: get me {object} (object: 'the painkillers')" in first
    assert "set aside: orange (a longer catalogue name fits the words, 1.00)" in second
    assert '<a id="glossary-reading-alias"></a>**alias**' in md
    page = render_html(record, profiles)
    assert '<div class="reading"><h4>How the words were read</h4>' in page
    assert "<li>object: ibuprofen (alias &#x27;painkillers&#x27;, 1.00)</li>" in page


def test_nodes_never_visited_read_not_visited_outside_the_glossary(
    recorded: Recorded, markdown: str, html_text: str
) -> None:
    """Item 7: "Nodes the tick did not visit read 'not visited', not 'INVALID'": in the
    markdown, and in the HTML page's visible text (its SVG boxes included); only the glossary
    says what py_trees calls them."""
    unvisited = sum(1 for t in decisions(recorded.record) for n in t.decision.nodes if n.status == "INVALID")
    assert unvisited > 0
    body = markdown.split("## Glossary")[0]
    assert "INVALID" not in body
    assert len(re.findall(r" \[not visited\]$", body, re.M)) == unvisited  # the whole tree, as text
    visible = re.sub(r"<[^>]+>", " ", html_text.split('<section id="glossary">')[0])
    assert "INVALID" not in visible and visible.count("NOT VISITED") >= unvisited
