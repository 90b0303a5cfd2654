"""``arbor bench --fleet N``: N robots on loopback, each an ``arbor serve`` process, each
handling a scripted conversation.

A Zenoh router runs in this process on 127.0.0.1; every robot is a separate ``arbor serve
--robot robotK`` process with its own record; one driver thread per robot plays the script
closed-loop (the next utterance goes once the reply to the last one has arrived, or its
timeout passed), the way a person waits for the robot. Measured in this process:

* **latency**: from putting an utterance to receiving its reply (the reply is published only
  after the turn is committed to the robot's SQLite record), median and p99 over every turn;
* **turns/s**: replies received over the wall time of the run, all robots together;
* **lost**: utterances whose reply did not arrive within the timeout;
* **CPU per turn**: the processor time the robots' processes (from ``/proc``) and this
  process (the router and the drivers) used during the run, over the turns: what a turn
  costs, whatever else the shared machine was doing meanwhile (the latencies depend on that).

The robots start before the clock starts (their start-up is not in the figures). The first
figures are over every turn; the ``steady_*`` figures leave out each robot's first pass through
the script (its first use of each path through the dialogue).
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

import zenoh

from ..record import bagtypes as bt
from ..record.bag import utterance_fields
from ..serve import wire
from ..serve.node import zenoh_config
from .stats import percentile

SCRIPT: tuple[tuple[str, str], ...] = (
    ("alex", "could you get me a glass of water"),
    ("lu", "get me the kitchen knife"),
    ("sam", "bring me the scissors"),
    ("sam", "to cut paper for school"),
    ("jo", "can you fetch my phone"),
    ("mia", "i want the candy"),
    ("rose", "please bring me my reading glasses"),
    ("alex", "thank you"),
    ("kai", "get me a beer"),
    ("unknown", "bring me the wine"),
)
"""The conversation every robot plays, round and round (speaker, words)."""

WARM_UP = len(SCRIPT)
START = datetime(2026, 3, 1, 9, 0)


def _cpu_seconds(pid: int) -> float:
    """User and system time of a process so far (``/proc/<pid>/stat``), 0 when unreadable."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return 0.0
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class _Robot:
    """The driver's side of one robot: its publisher and the replies it waits for."""

    def __init__(self, session: zenoh.Session, name: str) -> None:
        self.name = name
        key = wire.topic_key(0, f"/{name}{bt.TOPIC_UTTERANCE}", bt.UTTERANCE_TYPE)
        self.pub = session.declare_publisher(key, congestion_control=zenoh.CongestionControl.BLOCK)
        self.replied = threading.Event()
        self.last_reply = 0
        self.latencies: list[tuple[int, float]] = []
        self.lost = 0
        self.sent = 0

    def on_reply(self, turn: int) -> None:
        self.last_reply = turn
        self.replied.set()


def run_fleet(
    robots: int = 20,
    turns: int = 500,
    *,
    timeout: float = 10.0,
    rate: float | None = None,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Start ``robots`` serve processes, drive ``turns`` scripted turns through each, report.

    Without ``rate`` each robot's next utterance goes as soon as the last reply is in (the
    fleet's throughput, every robot talking at once, without pause); with ``rate`` a robot
    speaks at most ``rate`` times a second (people pause; the latency of a fleet that is
    not saturated), robot ``k`` of ``N`` offset by ``k / (N * rate)`` seconds, so the fleet's
    utterances come spread over each ``1 / rate`` seconds, not all twenty in the same
    instant (robots in lock-step measured a burst of twenty turns on two cores every half
    second, not people talking)."""
    say = progress or (lambda line: None)
    load_before = os.getloadavg()[0]  # before the robots start: the machine's other work
    endpoint = f"tcp/127.0.0.1:{_free_port()}"
    router = zenoh.open(zenoh_config("router", (), (endpoint,)))
    client = zenoh.open(zenoh_config("client", (endpoint,)))
    ts = wire.typestore()
    utterance = ts.types[bt.UTTERANCE_TYPE]
    names = [f"robot{k}" for k in range(1, robots + 1)]
    ready: set[str] = set()

    def on_token(sample: zenoh.Sample) -> None:
        token = wire.parse_token(str(sample.key_expr))
        if token is not None and token.kind == "MS" and token.topic.endswith(bt.TOPIC_UTTERANCE):
            ready.add(token.namespace.strip("/"))

    keep = [client.liveliness().declare_subscriber("@ros2_lv/0/**", on_token, history=True)]
    drivers = {name: _Robot(client, name) for name in names}

    def on_reply(sample: zenoh.Sample) -> None:
        robot = str(sample.key_expr).split("/")[1]
        msg = ts.deserialize_cdr(bytes(sample.payload.to_bytes()), bt.UTTERANCE_TYPE)
        drivers[robot].on_reply(int(msg.turn))

    keep.append(client.declare_subscriber("0/*/arbor/reply/**", on_reply))
    root = Path(__file__).resolve().parent.parent.parent
    env = {**os.environ, "PYTHONPATH": str(root) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    procs: list[subprocess.Popen] = []
    with tempfile.TemporaryDirectory(prefix="arbor-fleet-") as tmp:
        try:
            say(f"starting {robots} robots (arbor serve processes) on {endpoint}")
            for name in names:
                command = [sys.executable, "-m", "assistant.cli", "serve", "--robot", name]
                command += ["--connect", endpoint, "--data", str(Path(tmp) / name)]
                quiet = subprocess.DEVNULL
                procs.append(subprocess.Popen(command, cwd=root, env=env, stdout=quiet, stderr=quiet))
            end = time.monotonic() + 60 + 15 * robots
            while len(ready) < robots:
                if time.monotonic() > end or any(p.poll() is not None for p in procs):
                    raise RuntimeError(f"only {len(ready)} of {robots} robots came up")
                time.sleep(0.1)
            say(f"{robots} robots up; {turns} turns each")

            def drive(robot: _Robot, index: int) -> None:
                begun = time.perf_counter() + (index / (robots * rate) if rate else 0.0)
                for k in range(1, turns + 1):
                    if rate:
                        time.sleep(max(0.0, begun + (k - 1) / rate - time.perf_counter()))
                    speaker, text = SCRIPT[(k - 1) % len(SCRIPT)]
                    when = START + timedelta(minutes=k)
                    msg = utterance(  # the words only: the node reads them itself
                        stamp=bt.stamp(when), session=robot.name, turn=k, speaker=speaker, text=text,
                        **utterance_fields(None),
                    )  # fmt: skip
                    payload = bytes(ts.serialize_cdr(msg, bt.UTTERANCE_TYPE))
                    att = wire.encode_attachment(wire.Attachment(k, time.time_ns(), bytes(16)))
                    robot.replied.clear()
                    t0 = time.perf_counter()
                    robot.pub.put(payload, attachment=att)
                    robot.sent += 1
                    if not robot.replied.wait(timeout) or robot.last_reply != k:
                        robot.lost += 1
                        continue
                    robot.latencies.append((k, time.perf_counter() - t0))

            threads = [
                threading.Thread(target=drive, args=(r, i), daemon=True)
                for i, r in enumerate(drivers.values())
            ]
            robots_cpu = sum(_cpu_seconds(p.pid) for p in procs)
            own = os.times()
            started = time.perf_counter()
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            wall = time.perf_counter() - started
            robots_cpu = sum(_cpu_seconds(p.pid) for p in procs) - robots_cpu
            done = os.times()
            driver_cpu = done.user + done.system - own.user - own.system
        finally:
            for p in procs:
                if p.poll() is None:
                    p.send_signal(signal.SIGTERM)
            for p in procs:
                with contextlib.suppress(subprocess.TimeoutExpired):
                    p.wait(timeout=60)
                if p.poll() is None:
                    p.kill()
            for item in keep:
                with contextlib.suppress(Exception):
                    item.undeclare()
            client.close()
            router.close()
    every = sorted(x for r in drivers.values() for _, x in r.latencies)
    steady = sorted(x for r in drivers.values() for k, x in r.latencies if k > WARM_UP)
    first = sorted(x for r in drivers.values() for k, x in r.latencies if k <= WARM_UP)

    def ms(values: list[float], q: float) -> float | None:
        return round(percentile(values, q) * 1000, 2) if values else None

    replied = sum(r.sent - r.lost for r in drivers.values())
    return {
        "robots": robots,
        "turns_per_robot": turns,
        "rate_per_robot": rate,
        "record_sync": os.environ.get("ARBOR_SYNC") or "full",  # the robots' record (see Store)
        "turns": replied,
        "lost": sum(r.lost for r in drivers.values()),
        "wall_s": round(wall, 2),
        "turns_per_s": round(replied / wall, 1) if wall else 0.0,
        "latency_ms_median": ms(every, 0.5),
        "latency_ms_p99": ms(every, 0.99),
        "latency_ms_max": ms(every, 1.0),
        "steady_latency_ms_median": ms(steady, 0.5),
        "steady_latency_ms_p99": ms(steady, 0.99),
        "first_pass_latency_ms_median": ms(first, 0.5),
        "first_pass_latency_ms_p99": ms(first, 0.99),
        "cpu_ms_per_turn_robots": round(robots_cpu * 1000 / replied, 2) if replied else None,
        "cpu_ms_per_turn_driver": round(driver_cpu * 1000 / replied, 2) if replied else None,
        "cpus": os.cpu_count(),
        "load_average_1m_before": round(load_before, 2),
        "load_average_1m": round(os.getloadavg()[0], 2),
        "targets": {"lost": 0, "latency_ms_p99": 20.0},
    }


__all__ = ["SCRIPT", "run_fleet"]
