"""The audit (``arbor audit verify``): the whole record checked against its chain and its heads.

:func:`verify_record` walks the chain from :data:`GENESIS`: every entry must follow the one
before and match its row's digest, every chained row must be in the chain, the head kept in
``arbor_meta``, the head file and every bag's published head must be reached, and a session's
end must be its chained end. It also checks the memory cache against the memory the chain
derives (a ``cache`` problem: the next chat start holds the stricter of the two). Nothing here
writes. :func:`verify_file` checks one bag, export or report against the record.
"""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from .chain import CHAINED, GENESIS, JSON_COLUMNS, chain_hash, published_heads, read_head, row_digest
from .errors import StoreError
from .lock import reading_head
from .memory import compare_memories, difference
from .schema import select_list, table_names


@dataclass(frozen=True)
class AuditProblem:
    """One problem the check found: where (``turn 12``, ``head file``, ...) and what.

    ``kind``: ``tampered`` (the chain or a chained row), ``unreadable`` (a row that does not
    decode: also tampered), or ``cache`` (the memory table disagrees with the memory the chain
    derives: the next chat start holds the stricter of the two and records it)."""

    where: str
    problem: str
    kind: str = "tampered"


@dataclass(frozen=True)
class AuditReport:
    """The result of ``verify()``: chain rows checked, decisions among them, the head, problems."""

    checked: int
    problems: tuple[AuditProblem, ...]
    decisions: int = 0
    head: str = ""

    @property
    def ok(self) -> bool:
        """No problem found."""
        return not self.problems

    def to_dict(self) -> dict[str, Any]:
        """What ``arbor audit verify --json`` prints."""
        return {
            "ok": self.ok,
            "rows": self.checked,
            "decisions": self.decisions,
            "head": self.head,
            "problems": [asdict(p) for p in self.problems],
        }


Problem = Callable[..., None]
"""How a check reports a problem: ``problem(where, text, kind="tampered")``."""


def verify_record(conn: sqlite3.Connection, path: Path, head_path: Path) -> AuditReport:
    """Check the whole record: the chain, every chained row, the head file, the heads the
    record published in its bags, and the memory cache against the memory the chain derives."""
    problems: list[AuditProblem] = []

    def problem(where: str, text: str, kind: str = "tampered") -> None:
        problems.append(AuditProblem(where, text, kind))

    prev, expected, decisions = GENESIS, 1, 0
    hashes: dict[int, str] = {}
    rows = conn.execute("select seq, kind, ref, digest, prev_hash, hash from chain order by seq").fetchall()
    present = table_names(conn)
    tables = {  # every chained row, by its id as the chain names it (one query per table)
        kind: {
            str(r[0]): r
            for r in (
                conn.execute(f"select {select_list(conn, table, columns)}, chain_seq from {table}").fetchall()
                if table in present
                else ()  # a record made before alerts were kept has no alerts table
            )
        }
        for kind, (table, columns) in CHAINED.items()
    }
    for seq, kind, ref, digest, prev_hash, digest_row in rows:
        where = f"{kind} {ref}"
        if seq != expected:
            problem(where, f"chain position {seq} where {expected} was due (rows were removed)")
        if prev_hash != prev:
            problem(where, "does not follow the row before it (a row was removed or re-ordered)")
        entry = {"seq": seq, "kind": kind, "ref": ref, "digest": digest}
        if chain_hash(prev_hash, entry) != digest_row:
            problem(where, "its chain entry was changed after it was recorded")
        prev, expected = digest_row, seq + 1
        hashes[seq] = digest_row
        if kind not in CHAINED:
            problem(where, f"the chain names an unknown kind of row {kind!r}")
            continue
        decisions += kind == "decision"
        table, columns = CHAINED[kind]
        found = tables[kind].get(ref)
        if found is None:
            problem(where, f"was deleted from the {table} table")
            continue
        content = dict(zip(columns, found[:-1], strict=True))
        if row_digest(content) != digest:
            problem(where, "was changed after it was recorded")
            for column in JSON_COLUMNS.get(kind, ()):
                try:
                    json.loads(content[column]) if content[column] is not None else None
                except (TypeError, ValueError):
                    problem(where, f"its {column} is not valid JSON", "unreadable")
        if found[-1] != seq:
            problem(where, f"its chain position reads {found[-1]}, the chain has it at {seq}")
    length = expected - 1
    named = {(kind, ref) for _, kind, ref, *_ in rows}
    for kind, (table, _) in CHAINED.items():
        loose = sum(1 for ref in tables[kind] if (kind, ref) not in named)
        if loose:
            problem(table, f"{loose} rows are not in the chain (added or moved outside Arbor)")
    _verify_meta(conn, length, prev, problem)
    _verify_ends(conn, problem)
    _verify_head_file(path, head_path, length, prev, hashes, problem)
    for bag in sorted((path.parent / "bags").glob("*/metadata.yaml")):
        for n, digest in published_heads(bag):
            if hashes.get(n) != digest:
                problem(
                    f"bag {bag.parent.name}",
                    f"the record no longer reaches the head this bag published (row {n}): "
                    "rows were removed or changed since",
                )
    _verify_memory(conn, path, problem)
    return AuditReport(length, tuple(problems), decisions, f"{length}:{prev}")


def _verify_meta(conn: sqlite3.Connection, length: int, head: str, problem: Problem) -> None:
    meta_length, meta_head = read_head(conn)
    if meta_head != head or meta_length != length:
        problem(
            "arbor_meta",
            f"the head the database keeps ({meta_length} rows) is not the chain's end ({length} rows)",
        )


def _verify_ends(conn: sqlite3.Connection, problem: Problem) -> None:
    ends = dict(
        conn.execute(
            "select session_id, body from events where kind = 'session_end' order by chain_seq"
        ).fetchall()
    )
    for sid, ended_at in conn.execute("select id, ended_at from sessions").fetchall():
        recorded = ends.get(sid)
        try:
            want = json.loads(recorded)["ended_at"] if recorded else None
        except (TypeError, ValueError, KeyError):
            want = "?"
        if ended_at != want:
            problem(f"session {sid}", "its end time was changed after it was recorded")


def _verify_head_file(
    path: Path, head_path: Path, length: int, head: str, hashes: dict[int, str], problem: Problem
) -> None:
    name = f"head file {head_path.name}"
    if not head_path.exists():
        if length:
            problem(
                name,
                "is missing (it is written with every commit): deleted, or the record was copied without it",
            )
        return
    try:
        with reading_head(path):
            data = json.loads(head_path.read_text(encoding="utf-8"))
        heads = [(int(data["length"]), str(data["head"]))]
        if data.get("pending_from"):
            heads.append((int(data["pending_from"]["length"]), str(data["pending_from"]["head"])))
    except (OSError, ValueError, KeyError, TypeError) as exc:
        problem(name, f"cannot be read ({exc}); it was edited or damaged")
        return
    if (length, head) in heads:
        return
    n, digest = heads[0]
    if n > length:
        problem(
            name,
            f"the record no longer reaches the head it published: it ends after row {length}, "
            f"the head file names row {n} (the record was cut short)",
        )
    elif hashes.get(n) == digest:
        problem(
            name,
            f"is older than the record: it names row {n}, the record has {length} rows "
            "(the head file was rolled back or replaced)",
        )
    else:
        problem(name, f"names a head the record does not reach (row {n}): rows were changed or replaced")


def _verify_memory(conn: sqlite3.Connection, path: Path, problem: Problem) -> None:
    names = {r[0] for r in conn.execute("select household from sessions union select household from memory")}
    for name in sorted(n for n in names if n is not None):
        try:
            derived, cached, differing = compare_memories(conn, path, name)
        except StoreError as exc:
            problem(f"memory of {name}", str(exc), "unreadable")
            continue
        for requester in differing:
            problem(
                f"memory of {name}",
                f"the stored cool-down memory of {requester} differs from the record "
                f"({difference(derived.get(requester), cached.get(requester))}); "
                "the next chat start holds the stricter and records it",
                "cache",
            )


def verify_file(conn: sqlite3.Connection, path: str | Path) -> AuditReport:
    """Check a bag, an export or a report against the record: does the record reach its head?"""
    heads = published_heads(path)
    if not heads:
        raise StoreError(f"{path} names no record head (not an Arbor bag, export or report?)")
    hashes = _chain_hashes(conn)
    length, head = read_head(conn)
    problems = tuple(
        AuditProblem(
            str(path),
            f"the record no longer reaches the head this file published (row {n}): "
            + ("it was cut short" if n > length else "rows were changed or replaced"),
        )
        for n, digest in heads
        if hashes.get(n) != digest
    )
    return AuditReport(length, problems, 0, f"{length}:{head}")


def _chain_hashes(conn: sqlite3.Connection) -> dict[int, str]:
    return dict(conn.execute("select seq, hash from chain").fetchall())
