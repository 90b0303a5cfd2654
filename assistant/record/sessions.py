"""Reading sessions back: the stored sessions and turns as values, and the queries that read them.

:func:`list_sessions` is ``arbor sessions``; :func:`load_session` reads one whole session, its
turns with their decisions (the full trace), help alerts and readings, with the record's head
as it was read, so a bag, an export or a report made from it names that head. A row that no
longer decodes is :class:`RecordUnreadable`, never skipped.
"""

from __future__ import annotations

import json
import sqlite3
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from dialogue.help import AlertReason, HelpAlert
from dialogue.turn import Sensors
from dialogue.understanding import Understanding
from policy.decision import Decision
from policy.memory import CooldownState

from .chain import format_head, read_head
from .errors import INSPECT, RecordUnreadable, StoreError, decode_json
from .memory import decode_state
from .schema import column_names, table_names


@dataclass(frozen=True)
class SessionSummary:
    """One row of ``arbor sessions``."""

    id: str
    household: str
    started_at: str
    clock_start: str
    turns: int
    grants: int
    denials: int
    asks: int
    ended_at: str | None
    app: str
    alerts: int = 0
    """Help alerts raised in the session (section 8: counted in ``arbor sessions``)."""


@dataclass(frozen=True)
class TurnRecord:
    """A stored user turn with its decision (if any)."""

    id: int
    seq: int
    clock: datetime
    speaker: str
    text: str
    sensors: Sensors
    reply: str
    kind: str
    object: str | None
    decision: Decision | None
    chain_hash: str | None
    alert: HelpAlert | None = None
    """The help alert this turn raised (a chained row of its own), if any."""
    understanding: Understanding | None = None
    """How the words were read (None for a turn recorded before readings were kept, or one
    no words were read for)."""


@dataclass(frozen=True)
class SessionRecord:
    """A whole stored session, with the record's chain head when it was read (``L:hash``)."""

    id: str
    household: str
    household_ref: Any
    app: str
    started_at: str
    ended_at: str | None
    clock_start: datetime
    memory_at_start: dict[str, CooldownState]
    turns: tuple[TurnRecord, ...] = field(default_factory=tuple)
    record_head: str = ""

    @property
    def alert_turns(self) -> tuple[TurnRecord, ...]:
        """The turns that raised a help alert, in order (the report lists them first)."""
        return tuple(t for t in self.turns if t.alert is not None)

    @property
    def alerts(self) -> tuple[HelpAlert, ...]:
        """The session's help alerts, in order."""
        return tuple(t.alert for t in self.alert_turns if t.alert is not None)


def sensors_from(data: dict[str, Any]) -> Sensors:
    """Sensor readings as stored (a field the record does not hold keeps its default)."""
    return Sensors(**{k: data.get(k) for k in Sensors.__dataclass_fields__ if k in data})


def list_sessions(conn: sqlite3.Connection) -> list[SessionSummary]:
    """Every session, oldest first, with counts."""
    alerts = (
        "(select count(*) from alerts a where a.session_id = s.id)" if "alerts" in table_names(conn) else "0"
    )
    rows = conn.execute(
        f"""
        select s.id, s.household, s.started_at, s.clock_start, s.ended_at, s.app,
          (select count(*) from turns t where t.session_id = s.id),
          (select count(*) from decisions d where d.session_id = s.id and d.verdict = 'grant'),
          (select count(*) from decisions d where d.session_id = s.id and d.verdict = 'deny'),
          (select count(*) from decisions d where d.session_id = s.id and d.verdict = 'ask'),
          {alerts}
        from sessions s order by s.rowid
        """
    ).fetchall()
    return [SessionSummary(r[0], r[1], r[2], r[3], r[6], r[7], r[8], r[9], r[4], r[5], r[10]) for r in rows]


def resolve_session(conn: sqlite3.Connection, ref: str) -> str:
    """A session id from an id, a unique id prefix, or 'last'."""
    if ref == "last":
        row = conn.execute("select id from sessions order by rowid desc limit 1").fetchone()
        if row is None:
            raise StoreError("there are no sessions yet")
        return row[0]
    escaped = ref.replace("\\", "\\\\").replace("%", "\\%").replace("_", "\\_")
    rows = conn.execute("select id from sessions where id like ? || '%' escape '\\'", [escaped]).fetchall()
    if len(rows) == 1:
        return rows[0][0]
    if not rows:
        raise StoreError(f"no session '{ref}' (see `arbor sessions`)")
    raise StoreError(f"'{ref}' matches {len(rows)} sessions; give more of the id")


def load_session(conn: sqlite3.Connection, path: Path, ref: str) -> SessionRecord:
    """A whole session with its turns and decisions; an undecodable row is RecordUnreadable."""
    sid = resolve_session(conn, ref)
    found = conn.execute("select * from sessions where id = ?", [sid])
    s = dict(zip([c[0] for c in found.description], found.fetchone(), strict=True))
    alerts = session_alerts(conn, path, sid)
    understood = "t.understanding" if "understanding" in column_names(conn, "turns") else "null"
    turns = []
    for row in conn.execute(
        f"""
        select t.id, t.seq, t.clock, t.speaker, t.text, t.sensors, t.reply, t.kind, t.object,
               d.trace, d.hash, d.id, {understood}
        from turns t left join decisions d on d.turn_id = t.id
        where t.session_id = ? order by t.seq
        """,
        [sid],
    ).fetchall():
        where = f"turn {row[0]}"
        try:
            trace = decode_json(row[9], f"the trace of decision {row[11]}", path)
            decision = Decision.from_dict(trace) if trace else None
            sensors = sensors_from(decode_json(row[5], f"the sensors of {where}", path))
            clock = datetime.fromisoformat(row[2])
            reading = decode_json(row[12], f"the understanding of {where}", path)
            understanding = Understanding.from_dict(reading) if reading is not None else None
        except RecordUnreadable:
            raise
        except (AttributeError, KeyError, TypeError, ValueError) as exc:
            raise RecordUnreadable(
                f"{path}: {where} or its decision cannot be read ({type(exc).__name__}: {exc}); "
                f"the record was edited or damaged, {INSPECT}"
            ) from exc
        turns.append(
            TurnRecord(
                id=row[0],
                seq=row[1],
                clock=clock,
                speaker=row[3],
                text=row[4],
                sensors=sensors,
                reply=row[6],
                kind=row[7],
                object=row[8],
                decision=decision,
                chain_hash=row[10],
                alert=alerts.get(row[0]),
                understanding=understanding,
            )
        )
    at_start = decode_json(s["memory_at_start"] or "{}", f"the memory at the start of session {sid}", path)
    try:
        memory = {k: decode_state(v, f"session {sid}", path) for k, v in dict(at_start).items()}
        household_ref = json.loads(s["household_ref"])
        clock_start = datetime.fromisoformat(s["clock_start"])
    except RecordUnreadable:
        raise
    except (TypeError, ValueError) as exc:
        raise RecordUnreadable(f"{path}: session {sid} cannot be read ({exc}); {INSPECT}") from exc
    return SessionRecord(
        id=sid,
        household=s["household"],
        household_ref=household_ref,
        app=s["app"],
        started_at=s["started_at"],
        ended_at=s["ended_at"],
        clock_start=clock_start,
        memory_at_start=memory,
        turns=tuple(turns),
        record_head=format_head(read_head(conn)),
    )


def session_alerts(conn: sqlite3.Connection, path: Path, session_id: str) -> dict[int, HelpAlert]:
    """The session's help alerts by the id of the turn that raised each."""
    if "alerts" not in table_names(conn):
        return {}
    out: dict[int, HelpAlert] = {}
    for row in conn.execute(
        "select id, turn_id, speaker, reason, contacts, contact_names, words, help_line "
        "from alerts where session_id = ? order by chain_seq",
        [session_id],
    ).fetchall():
        where = f"alert {row[0]}"
        try:
            out[int(row[1])] = HelpAlert(
                speaker=row[2],
                reason=AlertReason(row[3]),
                contacts=tuple(decode_json(row[4], f"the contacts of {where}", path)),
                contact_names=tuple(decode_json(row[5], f"the contact names of {where}", path)),
                words=row[6] or "",
                help_line=row[7] or "",
            )
        except RecordUnreadable:
            raise
        except (TypeError, ValueError) as exc:
            raise RecordUnreadable(f"{path}: {where} cannot be read ({exc}); {INSPECT}") from exc
    return out


def latest_clock(conn: sqlite3.Connection, path: Path, name: str) -> datetime | None:
    """The latest simulated clock the record holds for the household (a chat never starts before it)."""
    row = conn.execute(
        """
        select max(c) from (
          select t.clock as c from turns t join sessions s on s.id = t.session_id where s.household = ?
          union all select clock_start from sessions where household = ?)
        """,
        [name, name],
    ).fetchone()
    if not row or row[0] is None:
        return None
    try:
        return datetime.fromisoformat(row[0])
    except ValueError as exc:
        raise RecordUnreadable(f"{path}: a clock {row[0]!r} is not a time; {INSPECT}") from exc
