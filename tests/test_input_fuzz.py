"""Fuzz: mutated profile and transcript files never crash, hang or pass silently when invalid.

Issue 11, Deliver 9: "a fuzz test of at least 300 mutated profile and transcript files: ... 0
tracebacks, 0 hangs over 5 s, every invalid file refused with `file:line: key: problem`".
The brief: "Bad input: a clear message naming file, line and key (or the word not
understood); exit code 2 for invalid files ... Never a traceback."

The mutants are made deterministically from the shipped files (a fixed seed per mutant), by
an independent reading of their YAML structure (PyYAML's event stream, not Arbor's loader):
keys deleted, values of the wrong type, numbers out of range, bad UTF-8 and control
characters, anchors and aliases (an alias bomb among them), duplicated keys, truncation, deep
nesting, more than one document, unknown keys, and the domain's own traps (a misspelt allergen,
``USA`` for ``US``, a weak PIN hash, ``U`` on a dangerous category, a wait of 99999999999 days,
a start in the year 9999). Each goes through ``arbor check``'s own function in-process; a few
go through the real CLI in a subprocess.
"""

from __future__ import annotations

import functools
import random
import re
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

# Issue 13 moves these (assistant/check.py, assistant/scenarios/); the old homes are tried
# first, since an editable install of another checkout can answer for a module missing here.
try:
    from assistant.cli import check_file
except ImportError:
    from assistant.check import check_file

try:
    from assistant.replay import Replayer
    from assistant.transcript import load_transcript
except ImportError:
    from assistant.scenarios.replay import Replayer
    from assistant.scenarios.transcript import load_transcript
from policy.config import DEFAULT_PROFILES
from policy.schema import ProfileError

ROOT = Path(__file__).resolve().parent.parent
PROFILE_FILES = sorted(
    [
        *(DEFAULT_PROFILES / name for name in ("catalogue.yaml", "emotions.yaml", "policy.yaml")),
        *(DEFAULT_PROFILES / "households").glob("*.yaml"),
    ]
)
TRANSCRIPT_FILES = sorted((ROOT / "transcripts").glob("*.yaml"))
MUTANTS = 420
HANG_SECONDS = 5.0


@dataclass(frozen=True)
class Slot:
    """One mapping key of a file, found by PyYAML's events, with its plain value's span if any."""

    line: int  # 0-based line of the key
    col: int
    key: str
    path: str
    flow: bool  # inside {...}
    scalar: str | None  # the value when it is a plain scalar on the key's line
    span: tuple[int, int] | None  # the value's columns on that line


@functools.cache
def slots(text: str) -> tuple[Slot, ...]:
    """Every key of every mapping in ``text`` (block and flow), in order."""
    out: list[Slot] = []
    stack: list[list] = []  # [is_mapping, flow, want_key, key, key_event, index]
    for event in yaml.parse(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
        is_node = isinstance(event, yaml.ScalarEvent | yaml.MappingStartEvent | yaml.SequenceStartEvent)
        if is_node and stack:
            frame = stack[-1]
            if frame[0]:
                if frame[2]:
                    frame[3], frame[4] = getattr(event, "value", "?"), event
                elif isinstance(frame[4], yaml.ScalarEvent):
                    key_event = frame[4]
                    path = ".".join(f[3] if f[0] else f"[{f[5]}]" for f in stack)
                    plain = (
                        isinstance(event, yaml.ScalarEvent)
                        and not event.style
                        and event.start_mark.line == key_event.start_mark.line == event.end_mark.line
                    )
                    out.append(
                        Slot(
                            key_event.start_mark.line,
                            key_event.start_mark.column,
                            key_event.value,
                            path,
                            bool(frame[1]),
                            event.value if plain else None,
                            (event.start_mark.column, event.end_mark.column) if plain else None,
                        )
                    )
                frame[2] = not frame[2]
            else:
                frame[5] += 1
        if isinstance(event, yaml.MappingStartEvent | yaml.SequenceStartEvent):
            stack.append([isinstance(event, yaml.MappingStartEvent), event.flow_style, True, "", None, -1])
        elif isinstance(event, yaml.MappingEndEvent | yaml.SequenceEndEvent):
            stack.pop()
    return tuple(out)


NUMBER = re.compile(r"-?\d+(\.\d+)?")
OUT_OF_RANGE = ["99999999999999999999", "1.0e+999", ".nan", ".inf", "-.inf", "-99999999999", "131", "-1.5"]


def _replace_value(lines: list[str], slot: Slot, value: str) -> None:
    assert slot.span is not None
    line = lines[slot.line]
    lines[slot.line] = line[: slot.span[0]] + value + line[slot.span[1] :]


# A mutator returns (new bytes, must_refuse, what) or None when it does not apply to this file.
Mutator = Callable[[str, random.Random], tuple[bytes, bool, str] | None]


def _lines(text: str) -> list[str]:
    return text.splitlines(keepends=True)


def _join(lines: list[str]) -> bytes:
    return "".join(lines).encode("utf-8")


def delete_key(text: str, rng: random.Random):
    """Delete one key line (required or optional: either way, no traceback)."""
    candidates = [s for s in slots(text) if s.scalar is not None]
    if not candidates:
        return None
    slot = rng.choice(candidates)
    lines = _lines(text)
    if slot.flow:  # "key: value" and the comma after it go
        line = lines[slot.line]
        rest = line[slot.span[1] :]
        lines[slot.line] = line[: slot.col] + (rest[1:].lstrip(" ") if rest.startswith(",") else rest)
    else:
        del lines[slot.line]
    return _join(lines), False, f"deleted {slot.path}"


def swap_type(text: str, rng: random.Random):
    """A plain value replaced by a value of another type."""
    candidates = [s for s in slots(text) if s.scalar is not None and not s.path.startswith("meta")]
    if not candidates:
        return None
    slot = rng.choice(candidates)
    value = rng.choice(["[1, 2]", "{a: 1}", "42", "true", "~", "''", "3.5", "[]", "{}"])
    lines = _lines(text)
    _replace_value(lines, slot, value)
    return _join(lines), False, f"{slot.path}: {value}"


def huge_number(text: str, rng: random.Random):
    """A number replaced by one out of every range Arbor reads (ages, valence, bounds, min_age)."""
    candidates = [
        s
        for s in slots(text)
        if s.scalar is not None and NUMBER.fullmatch(s.scalar) and not s.path.startswith("meta")
    ]
    if not candidates:
        return None
    slot = rng.choice(candidates)
    value = rng.choice(OUT_OF_RANGE)
    lines = _lines(text)
    _replace_value(lines, slot, value)
    return _join(lines), True, f"{slot.path}: {value}"


def bad_utf8(text: str, rng: random.Random):
    """Bytes that are not UTF-8 (a stray byte, a surrogate, a cut multi-byte character)."""
    raw = text.encode("utf-8")
    at = rng.randrange(len(raw))
    junk = rng.choice([b"\xff", b"\xed\xa0\x80", b"\xc3", b"\x80\x80", b"\xf8\x88\x80\x80\x80"])
    return raw[:at] + junk + raw[at:], True, f"bytes {junk!r} at {at}"


def control_char(text: str, rng: random.Random):
    """A control character YAML does not allow, inside a value."""
    candidates = [s for s in slots(text) if s.scalar is not None]
    if not candidates:
        return None
    slot = rng.choice(candidates)
    char = rng.choice(["\x07", "\x1b", "\x00", "\x0b", "\x7f", "\ufffe"])
    lines = _lines(text)
    _replace_value(lines, slot, slot.scalar + char)
    return _join(lines), True, f"control {char!r} in {slot.path}"


def other_unicode(text: str, rng: random.Random):
    """Printable but odd unicode (right-to-left override, zero-width space, emoji): no crash."""
    candidates = [s for s in slots(text) if s.scalar is not None]
    if not candidates:
        return None
    slot = rng.choice(candidates)
    char = rng.choice(["\u202e", "\u200b", "\U0001f52a", "\u00e9", "\ufeff"])
    lines = _lines(text)
    _replace_value(lines, slot, slot.scalar + char)
    return _join(lines), False, f"unicode {char!r} in {slot.path}"


def alias(text: str, rng: random.Random):
    """One value anchored and reused elsewhere through an alias."""
    candidates = [s for s in slots(text) if s.scalar is not None]
    if len(candidates) < 2:
        return None
    first, second = sorted(rng.sample(candidates, 2), key=lambda s: (s.line, s.col))
    if first.line == second.line:
        return None
    lines = _lines(text)
    _replace_value(lines, first, f"&shared {first.scalar}")
    _replace_value(lines, second, "*shared")
    return _join(lines), True, f"alias {first.path} -> {second.path}"


def alias_bomb(text: str, rng: random.Random):
    """The billion laughs: nine levels of nine aliases each, appended as a new top-level key."""
    bomb = ['zz_bomb_0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n']
    for level in range(1, 10):
        bomb.append(f"zz_bomb_{level}: &l{level} [" + ", ".join([f"*l{level - 1}"] * 9) + "]\n")
    at = rng.choice(["start", "end"])
    body = "".join(bomb) + text if at == "start" else text.rstrip("\n") + "\n" + "".join(bomb)
    return body.encode(), True, f"alias bomb at the {at}"


def duplicate_key(text: str, rng: random.Random):
    """A key written twice in the same mapping."""
    candidates = [s for s in slots(text) if s.scalar is not None]
    if not candidates:
        return None
    slot = rng.choice(candidates)
    lines = _lines(text)
    if slot.flow:
        line = lines[slot.line]
        lines[slot.line] = line[: slot.span[1]] + f", {slot.key}: {slot.scalar}" + line[slot.span[1] :]
    else:
        lines.insert(slot.line + 1, " " * slot.col + f"{slot.key}: {slot.scalar}\n")
    return _join(lines), True, f"duplicate {slot.path}"


def truncate(text: str, rng: random.Random):
    """The file cut short at a random byte (may or may not still be valid)."""
    raw = text.encode("utf-8")
    return raw[: rng.randrange(len(raw))], False, "truncated"


def deep_nesting(text: str, rng: random.Random):
    """A value nested thousands of levels deep."""
    depth = rng.choice([100, 5000, 50_000])
    value = rng.choice(["[" * depth + "]" * depth, "{a: " * depth + "1" + "}" * depth])
    return (text.rstrip("\n") + f"\nzz_deep: {value}\n").encode(), True, f"nesting {depth}"


def second_document(text: str, rng: random.Random):
    """Two YAML documents in one file."""
    return (text.rstrip("\n") + "\n---\nname: other\n").encode(), True, "two documents"


def unknown_key(text: str, rng: random.Random):
    """A key nobody reads, at the top level (a typo must not pass silently)."""
    word = rng.choice(["turnz", "colour", "objcts", "memebers", "zones2"])
    return (text.rstrip("\n") + f"\n{word}: 1\n").encode(), True, f"unknown key {word}"


def python_tag(text: str, rng: random.Random):
    """A tag asking the loader to build a Python object."""
    value = rng.choice(["!!python/object/apply:os.system ['true']", "!!python/name:os.system", "!!binary zz"])
    return (text.rstrip("\n") + f"\nzz_tag: {value}\n").encode(), True, value


def not_a_mapping(text: str, rng: random.Random):
    """The whole file replaced by something that is not an Arbor mapping."""
    body = rng.choice(["", "# only a comment\n", "- a\n- b\n", "42\n", "~\n", "'text'\n", "{}\n", "[]\n"])
    return body.encode(), True, f"whole file {body!r}"


def tab_indent(text: str, rng: random.Random):
    """An indented line with a tab for indentation."""
    lines = _lines(text)
    indented = [i for i, line in enumerate(lines) if line.startswith("  ") and line.strip()]
    if not indented:
        return None
    i = rng.choice(indented)
    lines[i] = "\t" + lines[i].lstrip(" ")
    return _join(lines), False, f"tab on line {i + 1}"


def domain_trap(text: str, rng: random.Random):
    """Values of the right type that mean nothing, or too much, in Arbor's domain."""
    traps = [
        (r"allergies: \[peanuts\]", "allergies: [peanut]"),
        (r"allergies: \[shellfish\]", "allergies: [shell fish]"),
        (r"allergies: \[wheat\]", "allergies: [gluten-free]"),
        (r"jurisdiction: \w+", "jurisdiction: USA"),
        (r"jurisdiction: \w+", "jurisdiction: US-CA"),
        (r"jurisdiction: \w+", "jurisdiction: NO"),
        (r"pbkdf2_sha256\$100000\$[0-9a-f]+\$", "pbkdf2_sha256$1$$"),
        (r"pbkdf2_sha256\$100000\$", "pbkdf2_sha256$1000$"),
        (r"pbkdf2_sha256\$100000\$[0-9a-f]+\$", "pbkdf2_sha256$100000$00$"),
        (r"(fire:\n    description: .*\n    groups: \[)", r"\1U, "),
        (r"(chemical:\n    description: .*\n    groups: \[)", r"\1HC, "),
        (r"(medicine:\n    description: .*\n    groups: \[)", r"\1FRC, "),
        (r"(kitchen_blade:\n    description: .*\n    groups: \[)", r"\1HI, "),
        (r"allergens: \[peanuts\]", "allergens: [peanut]"),
        (r"- wait: \S+", "- wait: 99999999999d"),
        (r"- wait: \S+", "- wait: 367d"),
        (r"- wait: \S+", "- wait: 99999999999"),
        (r"(?m)^start: .*$", "start: 9999-12-31T23:59:59"),
        (r"(?m)^start: .*$", "start: 0001-01-01T00:00:00"),
        (r"(?m)^start: .*$", "start: 2026-13-01T00:00:00"),
        (r"(?m)^start: .*$", "start: 2026-02-30"),
        (r"duration: \S+", "duration: 99999999999d"),
        (r"age: \d+", "age: 99999999999"),
        (r"valence: \S+", "valence: .nan"),
        (r"arousal: \S+", "arousal: 1.0e+999"),
        (r"valence: \S+", "valence: 99999999999999999999"),
        (r"(?m)^objects:\n(.|\n)*", "objects: []\n"),
        (r"- name: [a-z ]+\n", "- name: '  '\n"),
        (r"household: \S+", 'household: "demo\\0.yaml"'),
        (r"household: \S+", "household: " + "x" * 5000 + ".yaml"),
    ]
    applicable = [(pattern, new) for pattern, new in traps if re.search(pattern, text)]
    if not applicable:
        return None
    pattern, new = rng.choice(applicable)

    def expand(match: re.Match) -> str:
        return new.replace(r"\1", match.group(1)) if match.groups() else new

    return re.sub(pattern, expand, text, count=1).encode(), True, f"{pattern} -> {new[:40]}"


MUTATORS: tuple[Mutator, ...] = (
    delete_key,
    swap_type,
    huge_number,
    bad_utf8,
    control_char,
    other_unicode,
    alias,
    alias_bomb,
    duplicate_key,
    truncate,
    deep_nesting,
    second_document,
    unknown_key,
    python_tag,
    not_a_mapping,
    tab_indent,
    domain_trap,
    domain_trap,
)


@dataclass(frozen=True)
class Mutant:
    """One generated file."""

    index: int
    seed_file: Path
    body: bytes
    must_refuse: bool
    what: str


def make_mutants(count: int = MUTANTS) -> list[Mutant]:
    """``count`` mutants, the same on every run: mutant i uses seed i."""
    seeds = [*PROFILE_FILES, *TRANSCRIPT_FILES]
    texts = {p: p.read_text(encoding="utf-8") for p in seeds}
    out: list[Mutant] = []
    i = 0
    while len(out) < count:
        rng = random.Random(i)
        # Profiles are few: weight them so they get about a third of the mutants.
        seed_file = rng.choice(PROFILE_FILES) if i % 3 == 0 else rng.choice(TRANSCRIPT_FILES)
        mutator = MUTATORS[i % len(MUTATORS)]
        made = mutator(texts[seed_file], rng)
        if made is not None:
            body, must_refuse, what = made
            out.append(Mutant(i, seed_file, body, must_refuse, f"{mutator.__name__}: {what}"))
        i += 1
    return out


def _write(tmp_path: Path, mutant: Mutant) -> Path:
    # A household file is checked as a household, a transcript beside the shipped ones can
    # still name a household file next to it; the name keeps the seed for reading failures.
    path = tmp_path / f"m{mutant.index:04d}_{mutant.seed_file.name}"
    path.write_bytes(mutant.body)
    return path


WHOLE_FILE = ("the file is empty", "is not an Arbor file")
LOCATED = re.compile(r"^(?P<file>.+?):(?P<line>\d+): (?P<rest>.+)$", re.S)


@pytest.fixture(scope="module")
def results(tmp_path_factory, profiles):
    """Every mutant through ``check_file`` (what ``arbor check`` runs), timed; a transcript it
    accepts is also replayed (what ``arbor replay`` runs)."""
    tmp = tmp_path_factory.mktemp("fuzz")
    replayer = Replayer(profiles)
    out = []
    for mutant in make_mutants():
        path = _write(tmp, mutant)
        started = time.perf_counter()
        try:
            check_file(path, profiles)
            outcome: object = None
            if mutant.seed_file.parent.name == "transcripts":  # accepted: it must also replay
                replayer.replay(load_transcript(path, profiles))
        except ProfileError as exc:
            outcome = exc
        except Exception as exc:  # a crash is what this test looks for
            outcome = ("crash", f"{type(exc).__name__}: {exc}"[:300])
        out.append((mutant, path, outcome, time.perf_counter() - started))
    return out


def test_every_seed_file_passes_before_it_is_mutated(profiles):
    """So a refusal below is the mutation's doing."""
    for path in (*PROFILE_FILES, *TRANSCRIPT_FILES):
        check_file(path, profiles)


def test_at_least_300_mutants_of_profiles_and_transcripts(results):
    """Deliver 9: "a fuzz test of at least 300 mutated profile and transcript files"."""
    assert len(results) >= 300
    seeds = {m.seed_file.parent.name for m, *_ in results}
    assert {"profiles", "households", "transcripts"} <= seeds
    kinds = {m.what.split(":")[0] for m, *_ in results}
    assert kinds == {m.__name__ for m in MUTATORS}


def test_no_mutant_gives_a_traceback(results):
    """Deliver 9: "0 tracebacks": every problem is a ProfileError (``arbor check`` exit 2)."""
    crashes = [(m.what, m.seed_file.name, o[1]) for m, _, o, _ in results if isinstance(o, tuple)]
    assert crashes == []


def test_no_mutant_hangs(results):
    """Deliver 9: "0 hangs over 5 s" (the alias bombs and 50 000-deep nestings included)."""
    slow = [(m.what, round(t, 2)) for m, _, _, t in results if t > HANG_SECONDS]
    assert slow == []


def _first_key_line(mutant: Mutant) -> int:
    """The 1-based line of the seed file's first key: above it (comments) no key can be named."""
    return slots(mutant.seed_file.read_text(encoding="utf-8"))[0].line + 1


def test_every_refusal_names_file_line_and_problem(results):
    """Deliver 9: "every invalid file refused with `file:line: key: problem`"; the brief: "a clear
    message naming file, line and key (or the word not understood)"."""
    bad = []
    for mutant, path, outcome, _ in results:
        if not isinstance(outcome, ProfileError):
            continue
        if (
            outcome.key == ""
            and outcome.problem.startswith(WHOLE_FILE)
            and str(outcome).startswith(f"{path}:")
        ):
            continue  # a problem of the whole file (empty, or no Arbor keys at all): no line to point at
        match = LOCATED.match(str(outcome))
        whole_file = outcome.key == "" and outcome.problem.startswith(
            (*WHOLE_FILE, "holds more than one YAML document")
        )
        if not match or match["file"] != str(path) or int(match["line"]) < 1 or not outcome.problem:
            bad.append((mutant.what, str(outcome)[:160]))
        elif not outcome.key and not whole_file and int(match["line"]) > _first_key_line(mutant):
            bad.append((mutant.what, "no key: " + str(outcome)[:160]))
    assert bad == []


def test_every_mutant_known_to_be_invalid_is_refused(results):
    """Deliver 6: "YAML with aliases is refused before it is expanded; numbers and dates out of
    range get `file:line: key: problem`"; and the profile traps of the issue (peanut, USA, a weak
    PIN hash, U on a dangerous category, an empty catalogue) are refused, not loaded."""
    passed = [(m.what, m.seed_file.name) for m, _, o, _ in results if m.must_refuse and o is None]
    assert passed == []


def test_refusals_by_kind_are_the_expected_ones(results):
    """Aliases are refused as aliases (before expansion), duplicates as duplicates, bad bytes as
    not UTF-8: the message says what is wrong, not just that something is."""
    expect = {
        "alias": "anchors and aliases",
        "alias_bomb": "anchors and aliases",
        "duplicate_key": "duplicate key",
        "bad_utf8": "not UTF-8",
        "deep_nesting": "nested deeper",
        "control_char": "not allowed",
        "second_document": "more than one YAML document",
        "unknown_key": "unknown key",
    }
    wrong = []
    for mutant, _, outcome, _ in results:
        kind = mutant.what.split(":")[0]
        if kind in expect and isinstance(outcome, ProfileError) and expect[kind] not in outcome.problem:
            wrong.append((mutant.what, str(outcome)[:160]))
    assert wrong == []


def test_a_handful_through_the_real_cli(results, tmp_path):
    """The real ``arbor check`` process: exit 2, one located error line, no traceback."""
    refused = [(m, p) for m, p, o, _ in results if isinstance(o, ProfileError)]
    kinds = ("alias_bomb", "huge_number", "domain_trap", "bad_utf8", "duplicate_key", "deep_nesting")
    chosen = [next(p for m, p in refused if m.what.startswith(k)) for k in kinds]
    proc = subprocess.run(
        [sys.executable, "-m", "assistant.cli", "check", *map(str, chosen)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout
    errors = [line for line in proc.stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == len(chosen)
    for path, line in zip(chosen, errors, strict=True):
        assert re.match(rf"error: {re.escape(str(path))}:\d+: \S", line), line
