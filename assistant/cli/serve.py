"""Robot commands: ``arbor serve`` (a ROS 2 node over Zenoh) and ``arbor watch`` (a fleet)."""

from __future__ import annotations

import argparse
import signal
import threading
from pathlib import Path
from typing import Any

from ..errors import EXIT_OK, UsageError
from .parser import add_command, household_option, json_option

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7447"


def _endpoint(text: str) -> str:
    if "/" not in text:
        raise argparse.ArgumentTypeError(f"an endpoint looks like tcp/127.0.0.1:7447, not {text!r}")
    return text


def _domain(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a domain is a number from 0 to 232, not {text!r}") from None
    if not 0 <= value <= 232:
        raise argparse.ArgumentTypeError(f"a domain is a number from 0 to 232, not {value}")
    return value


def _network_options(p: argparse.ArgumentParser, *, listen: bool) -> None:
    if listen:
        p.add_argument(
            "--listen",
            action="append",
            type=_endpoint,
            metavar="ENDPOINT",
            help="also listen here (repeatable)",
        )
    p.add_argument(
        "--connect",
        action="append",
        type=_endpoint,
        metavar="ENDPOINT",
        help=f"Zenoh router or peer to connect to (repeatable; default {DEFAULT_ENDPOINT})",
    )
    p.add_argument("--domain", type=_domain, default=0, metavar="N", help="ROS_DOMAIN_ID (default 0)")


def register(sub: Any) -> None:
    """Add ``serve`` and ``watch`` to the ``arbor`` parser."""
    p = add_command(sub, "serve")
    household_option(p)
    p.add_argument(
        "--data", metavar="DIR", help="data directory (default: the user data dir; env ARBOR_DATA)"
    )
    p.add_argument("--robot", default="", metavar="NAME", help="the node's namespace: /NAME/arbor/...")
    _network_options(p, listen=True)
    p.set_defaults(func=cmd_serve)

    p = add_command(sub, "watch")
    _network_options(p, listen=False)
    json_option(p, help="stream JSON lines instead of the console")
    p.add_argument("--seconds", type=float, metavar="S", help="stop after S seconds (default: until Ctrl+C)")
    p.set_defaults(func=cmd_watch)


def _wait_for_signal(seconds: float | None = None) -> None:
    """Block until SIGINT or SIGTERM (or ``seconds``)."""
    done = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: done.set())
    done.wait(seconds)


def cmd_serve(args: argparse.Namespace) -> int:
    """arbor serve: run the node until SIGINT or SIGTERM."""
    import zenoh

    from policy.config import load_profiles

    from ..record.errors import StoreError
    from ..record.store import Store
    from ..serve.node import Node, NodeConfig

    robot = args.robot.strip("/")
    if robot and not all(
        part.replace("_", "").isalnum() and not part[0].isdigit() for part in robot.split("/")
    ):
        raise UsageError(
            f"--robot is a ROS name (letters, digits, _; not starting with a digit), not {args.robot!r}"
        )
    profiles = load_profiles(getattr(args, "profiles", None))
    ref: Any = args.household
    household = profiles.household(ref)
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") or path.exists():
        ref = str(path.resolve())
    try:
        Store.open(args.data).close()  # a bad data directory is an error before the network opens
    except StoreError as exc:
        raise UsageError(str(exc)) from exc
    config = NodeConfig(
        robot=robot,
        domain=args.domain,
        # Listening alone (no --connect) is a node others connect to, with no router needed.
        connect=tuple(args.connect or ([] if args.listen else [DEFAULT_ENDPOINT])),
        listen=tuple(args.listen or []),
    )
    node = Node(profiles, household, ref, lambda: Store.open(args.data), config)
    try:
        node.start()
    except StoreError as exc:
        node.stop()
        raise UsageError(str(exc)) from exc
    except zenoh.ZError as exc:
        node.stop()
        raise UsageError(
            f"cannot open the Zenoh session ({', '.join(config.connect + config.listen)}): {exc}"
        ) from exc
    print(
        f"arbor serve: node {config.namespace.rstrip('/')}/arbor, session {node.session_id}, "
        f"domain {config.domain}, "
        + ", ".join(
            [f"connecting to {e}" for e in config.connect] + [f"listening on {e}" for e in config.listen]
        ),
        flush=True,
    )
    try:
        _wait_for_signal()
    finally:
        node.stop()
        print(f"arbor serve: {node.turns} turns recorded in session {node.session_id}", flush=True)
    return EXIT_OK


def cmd_watch(args: argparse.Namespace) -> int:
    """arbor watch: the fleet's robots, decisions and alerts (JSON lines, or the console)."""
    import zenoh

    from ..watch import Watcher

    watcher = Watcher(domain=args.domain, connect=tuple(args.connect or [DEFAULT_ENDPOINT]))
    if args.json:
        import json
        import sys

        def emit(event: dict[str, Any]) -> None:
            sys.stdout.write(json.dumps(event, sort_keys=True) + "\n")
            sys.stdout.flush()

        try:
            watcher.start(emit)
        except zenoh.ZError as exc:
            raise UsageError(f"cannot reach a Zenoh router at {', '.join(watcher.connect)}: {exc}") from exc
        try:
            _wait_for_signal(args.seconds)
        finally:
            watcher.stop()
        return EXIT_OK
    from ..watch.app import WatchApp

    app = WatchApp(watcher, seconds=args.seconds)
    app.run()
    return EXIT_OK


__all__ = ["DEFAULT_ENDPOINT", "cmd_serve", "cmd_watch", "register"]
