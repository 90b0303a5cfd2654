"""Admin actions on a household file: who owns which personal object, who may designate.

Policy reference, section 5.4: changing who owns what, or who may designate, requires the
speaker to hold the role (owner or designator for personal objects; the policy owner for
roles) and to confirm with their own PIN. The check is ``Household.designate_personal`` /
``Household.set_role`` in the policy package; this module asks for the PIN without echo,
and writes the file back with ruamel.yaml so its comments and layout survive. The new file is
validated before it replaces the old one; nothing is written when any check fails.

    arbor admin personal "reading glasses" --owner alex --share jo --as alex --household demo
    arbor admin role jo designator --revoke --as alex --household demo
"""

from __future__ import annotations

import argparse
import getpass
import io
import sys
from pathlib import Path
from typing import Any

EXIT_OK, EXIT_INVALID = 0, 2


class AdminError(Exception):
    """An admin action refused or impossible; the message says why (exit 2)."""


def _household_path(profiles: Any, ref: str) -> Path:
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return path
    path = profiles.directory / "households" / f"{ref}.yaml"
    if not path.exists():
        raise AdminError(f"no household '{ref}' (known: {', '.join(profiles.household_names())})")
    return path


def _round_trip():
    from ruamel.yaml import YAML

    yaml = YAML()  # round-trip: comments, order and flow style are kept
    yaml.preserve_quotes = True
    yaml.width = 100
    yaml.indent(mapping=2, sequence=4, offset=2)  # "  - item", as the shipped files are written
    return yaml


def _flow(items: list[str]):
    from ruamel.yaml.comments import CommentedSeq

    seq = CommentedSeq(items)
    seq.fa.set_flow_style()
    return seq


def _write_validated(path: Path, data: Any, profiles: Any) -> None:
    from policy.schema import load_yaml_text

    from .records import write_output

    buf = io.StringIO()
    _round_trip().dump(data, buf)
    text = buf.getvalue()
    profiles.household_from_mapping(load_yaml_text(text, str(path)), str(path))  # still valid?
    write_output(path, text, force=True)


def designate(
    profiles: Any, ref: str, speaker: str, pin: str, obj: str, owner: str, shared: list[str]
) -> Path:
    """Make ``obj`` personal to ``owner`` (shared with ``shared``) in the household file."""
    path = _household_path(profiles, ref)
    household = profiles.household(path)
    entry = profiles.catalogue.get(obj)
    if entry is None:
        raise AdminError(f"'{obj}' is not in the catalogue")
    try:
        household.designate_personal(speaker, pin, entry.name, owner, tuple(shared))
    except (PermissionError, ValueError) as exc:
        raise AdminError(str(exc)) from exc
    from ruamel.yaml.comments import CommentedMap

    data = _round_trip().load(path.read_text(encoding="utf-8"))
    personal = data.get("personal")
    if personal is None:
        from ruamel.yaml.comments import CommentedSeq

        personal = data["personal"] = CommentedSeq()
    for i, item in enumerate(list(personal)):
        if str(item.get("object", "")).strip().lower() == entry.name:
            del personal[i]
            break
    new = CommentedMap([("object", entry.name), ("owner", owner)])
    if shared:
        new["shared_with"] = _flow(list(shared))
    new.fa.set_flow_style()
    personal.append(new)
    _write_validated(path, data, profiles)
    return path


def set_role(profiles: Any, ref: str, speaker: str, pin: str, member: str, role: str, granted: bool) -> Path:
    """Give ``role`` to ``member`` or take it away (policy owner only, with their PIN)."""
    path = _household_path(profiles, ref)
    household = profiles.household(path)
    try:
        household.set_role(speaker, pin, member, role, granted)
    except (PermissionError, ValueError) as exc:
        raise AdminError(str(exc)) from exc
    data = _round_trip().load(path.read_text(encoding="utf-8"))
    for item in data["members"]:
        if item.get("id") == member:
            roles = [r for r in (item.get("roles") or []) if r != role]
            if granted:
                roles.append(role)
            item["roles"] = _flow(roles)
    _write_validated(path, data, profiles)
    return path


def _read_pin(args: argparse.Namespace) -> str:
    if args.pin_stdin:
        return sys.stdin.readline().strip()
    return getpass.getpass(f"PIN for {args.speaker}: ")


def cmd_admin(args: argparse.Namespace) -> int:
    """arbor admin personal|role ...: an admin action confirmed with the speaker's PIN."""
    from policy.config import load_profiles
    from policy.schema import ProfileError

    from ..record.store import StoreError

    profiles = load_profiles(args.profiles)
    try:
        pin = _read_pin(args)
        if args.action == "personal":
            path = designate(
                profiles, args.household, args.speaker, pin, args.object, args.owner, args.share or []
            )
            with_whom = f", shared with {', '.join(args.share)}" if args.share else ""
            print(f"{path}: the {args.object} is now personal to {args.owner}{with_whom}")
        else:
            granted = not args.revoke
            path = set_role(profiles, args.household, args.speaker, pin, args.member, args.role, granted)
            print(
                f"{path}: {args.member} {'now holds' if granted else 'no longer holds'} the {args.role} role"
            )
    except (AdminError, StoreError, ProfileError) as exc:
        print(f"arbor admin {args.action}: {exc}; nothing was changed", file=sys.stderr)
        return EXIT_INVALID
    return EXIT_OK


def register(sub: Any) -> None:
    """Add ``arbor admin`` to the parser."""
    p = sub.add_parser("admin", help="admin actions on a household file, confirmed with your PIN")
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)

    def common(q: argparse.ArgumentParser) -> None:
        q.add_argument(
            "--as", dest="speaker", required=True, metavar="ID", help="who is doing this (their PIN is asked)"
        )
        q.add_argument(
            "--household", default="demo", metavar="NAME|PATH", help="household file (default: demo)"
        )
        q.add_argument("--pin-stdin", action="store_true", help="read the PIN from standard input")
        q.set_defaults(func=cmd_admin)

    q = actions.add_parser("personal", help="make an object personal to a member (owner or designator)")
    q.add_argument("object", metavar="OBJECT", help="catalogue name or alias")
    q.add_argument("--owner", required=True, metavar="ID", help="whose it is")
    q.add_argument("--share", nargs="*", metavar="ID", help="members it is shared with")
    common(q)

    q = actions.add_parser("role", help="give or take a role (policy owner only)")
    q.add_argument("member", metavar="ID", help="the member")
    q.add_argument("role", choices=["designator", "owner"], help="the role")
    q.add_argument("--revoke", action="store_true", help="take the role away (default: give it)")
    common(q)
