"""Admin actions on a household file: who owns which personal object, who may designate.

Policy reference, section 5.4: changing who owns what, or who may designate, requires the
speaker to hold the role (owner or designator for personal objects; the policy owner for
roles) and to confirm with their own PIN. The check is ``Household.designate_personal`` /
``Household.set_role`` in the policy package; this module asks for the PIN without echo,
and writes the file back with ruamel.yaml so its comments and layout survive. The new file is
validated before it replaces the old one; nothing is written when any check fails.

Hardening: every attempt, allowed or refused, is a chained row of the session record (who,
what, the outcome; never the PIN). A refusal reads the same whether the role or the PIN was
wrong (and takes as long: a PIN is hashed either way). After 5 wrong attempts in a row a
member's admin actions are locked for 15 minutes; the lock is derived from those rows, so a
restart does not lift it. Roles go to adults only.

    arbor admin personal "reading glasses" --owner alex --share jo --as alex --household demo
    arbor admin role jo designator --revoke --as alex --household demo
"""

from __future__ import annotations

import argparse
import functools
import getpass
import io
import sys
from pathlib import Path
from typing import Any

from policy.config import load_profiles
from policy.household import hash_pin, verify_pin
from policy.schema import ProfileError, load_yaml_text

from ..errors import EXIT_INVALID, EXIT_OK
from ..record.admin import ADMIN_LOCK, ADMIN_TRIES
from ..record.errors import StoreError
from ..record.files import write_output
from ..record.store import Store

NEEDS = {"personal": ("owner", "designator"), "role": ("owner",)}
"""The roles that may do each action (the speaker must hold one, and confirm with their PIN)."""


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
    if args.pin_stdin or not sys.stdin.isatty():
        return sys.stdin.readline().strip()
    return getpass.getpass(f"PIN for {args.speaker}: ")


@functools.cache
def _stand_in_hash() -> str:
    return hash_pin("0", salt=b"arbor-no-such-pin")


def confirmed(household: Any, speaker: str, pin: str, roles: tuple[str, ...]) -> bool:
    """Whether ``speaker`` holds one of ``roles`` and ``pin`` is theirs; the PIN is hashed
    whichever part is wrong, so neither the answer nor its time tells which."""
    member = household.member(speaker)
    holds = member is not None and any(r in member.roles for r in roles) and bool(member.pin_hash)
    right = verify_pin(pin, member.pin_hash if holds else _stand_in_hash())
    return holds and right


def _adult(household: Any, member: str) -> bool:
    """Roles go to adults only (an unknown member is left to ``set_role``'s own message)."""
    return household.member(member) is None or household.band_of(member) == "A"


def refusal(speaker: str) -> str:
    """The one refusal for a wrong role or a wrong PIN."""
    return f"refused: {speaker} cannot confirm this (the role or the PIN is not right)"


def cmd_admin(args: argparse.Namespace) -> int:
    """arbor admin personal|role ...: an admin action confirmed with the speaker's PIN."""

    def fail(message: str) -> int:
        print(f"arbor admin {args.action}: {message}; nothing was changed", file=sys.stderr)
        return EXIT_INVALID

    profiles = load_profiles(args.profiles)
    speaker = args.speaker
    if args.action == "personal":
        target = f"{args.object} -> {args.owner}" + (
            f" (shared with {', '.join(args.share)})" if args.share else ""
        )
    else:
        target = f"{args.role} {'from' if args.revoke else 'to'} {args.member}"
    try:
        household = profiles.household(_household_path(profiles, args.household))
        store = Store.open(args.data)
    except (AdminError, StoreError, ProfileError) as exc:
        return fail(str(exc))
    try:
        name = household.name
        locked = store.admin_locked_until(name, speaker)
        if locked is not None:
            store.record_admin(name, speaker, args.action, target, "locked")
            return fail(
                f"admin actions for {speaker} are locked until {locked:%H:%M} after {ADMIN_TRIES} "
                "wrong attempts in a row"
            )
        pin = _read_pin(args)
        if not confirmed(household, speaker, pin, NEEDS[args.action]):
            store.record_admin(name, speaker, args.action, target, "refused")
            now_locked = store.admin_locked_until(name, speaker)
            extra = (
                f"; after {ADMIN_TRIES} wrong attempts in a row, admin actions for {speaker} are locked "
                f"for {int(ADMIN_LOCK.total_seconds() // 60)} minutes"
                if now_locked
                else ""
            )
            return fail(refusal(speaker) + extra)
        try:
            if args.action == "role" and not args.revoke and not _adult(household, args.member):
                raise AdminError(f"roles go to adults only, and {args.member} is not an adult member")
            if args.action == "personal":
                path = designate(
                    profiles, args.household, speaker, pin, args.object, args.owner, args.share or []
                )
                with_whom = f", shared with {', '.join(args.share)}" if args.share else ""
                done = f"{path}: the {args.object} is now personal to {args.owner}{with_whom}"
            else:
                granted = not args.revoke
                path = set_role(profiles, args.household, speaker, pin, args.member, args.role, granted)
                done = f"{path}: {args.member} {'now holds' if granted else 'no longer holds'} the {args.role} role"
        except (AdminError, StoreError, ProfileError) as exc:
            store.record_admin(name, speaker, args.action, target, "invalid", str(exc))
            return fail(str(exc))
        store.record_admin(name, speaker, args.action, target, "allowed")
        print(done)
        return EXIT_OK
    except StoreError as exc:
        return fail(str(exc))
    finally:
        store.close()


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
        q.add_argument(
            "--data", metavar="DIR", help="the record that keeps every attempt (default: the user data dir)"
        )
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
