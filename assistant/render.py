"""Renderings of decisions and replay results: rich for the terminal, the chat app and logs, and\nthe plain-data (JSON) form beside them."""

from __future__ import annotations

from typing import Any

from rich.console import Group
from rich.panel import Panel
from rich.table import Table
from rich.text import Text
from rich.tree import Tree

from dialogue.understanding import Understanding, reading_line
from policy.decision import Decision, Verdict
from policy.explain import renderings, reviewer_explanation, spoken_reply, status_words, tree_path

STATUS_STYLE = {"SUCCESS": "green", "FAILURE": "red", "RUNNING": "yellow", "INVALID": "dim"}
VERDICT_STYLE = {Verdict.GRANT: "bold green", Verdict.DENY: "bold red", Verdict.ASK: "bold yellow"}
ZONE_STYLE = {"green": "green", "yellow": "yellow", "orange": "dark_orange", "red": "red"}


def decision_tree(decision: Decision) -> Tree:
    """The decision's tick as a rich Tree, statuses coloured, unvisited nodes dimmed."""
    nodes = decision.nodes
    if not nodes:
        return Tree(Text("(no tree: the checks could not run)", style="red"))
    made: dict[int, Tree] = {}
    root: Tree | None = None
    for i, node in enumerate(nodes):
        label = Text.assemble(
            (node.name, STATUS_STYLE.get(node.status, "")), "  ", (status_words(node.status), "dim")
        )
        if node.parent is None or node.parent not in made:
            root = made[i] = Tree(label)
        else:
            made[i] = made[node.parent].add(label)
    assert root is not None
    return root


DECISION_KEYS = (
    "decision", "object", "group", "zone", "policy", "reason", "asks", "allowed_groups", "reply",
    "explanation", "path", "understanding",
)  # fmt: skip
"""The keys of :func:`decision_json`, in order (a spoken turn without a decision has them all, null)."""


def decision_json(decision: Decision, understanding: Understanding | None = None) -> dict[str, Any]:
    """A decision as plain data: the keys ``arbor decide --json`` (and ``arbor listen``) print,
    with the full account (``later``: each later policy judged on the same facts, with ``would``),
    what would change a refusal (``changes``, found by deciding again; ``[]``: nothing the person
    can change; ``null``: not worked out), how the words were read (``understanding``, as the
    record keeps it; null when no words were read), and every rendering of
    :func:`policy.explain.renderings`."""
    trace = decision.to_dict()
    data = {
        "decision": decision.verdict.value,
        "object": decision.object,
        "group": decision.group,
        "zone": decision.zone,
        "policy": decision.policy,
        "reason": decision.reason,
        "asks": decision.asks,
        "allowed_groups": list(decision.allowed_groups),
        "reply": spoken_reply(decision),
        "explanation": reviewer_explanation(decision),
        "path": [{"depth": d, "name": n, "status": s} for d, n, s in tree_path(decision)],
        "understanding": understanding.to_dict() if understanding is not None else None,
        "later": trace["later"],
        "changes": trace["changes"],
    }
    for key, value in renderings(decision).items():  # account, what_would_change, plain, tree, reasons
        data.setdefault(key, value)
    return data


def voice_turn_json(turn: Any) -> dict[str, Any]:
    """One spoken turn (``dialogue.confirm.VoiceTurn``) as ``arbor listen --json`` prints it:
    :func:`decision_json`'s keys (null without a decision) plus ``heard``."""
    said = turn.turn.understanding if turn.turn is not None else None
    if turn.decision is not None and turn.kind != "declined":
        out = decision_json(turn.decision, said)
    else:
        out = dict.fromkeys(DECISION_KEYS)
        out["allowed_groups"], out["path"] = [], []
        out["object"] = turn.object
        out["understanding"] = said.to_dict() if said is not None else None
    if turn.held:
        out["decision"], out["asks"], out["reason"] = "ask", "confirmation", "confirm_what_was_heard"
    if turn.kind == "choose":
        out["decision"], out["asks"], out["reason"] = "ask", "confirmation", "heard_two_ways"
    out["reply"] = turn.reply
    out["heard"] = turn.heard
    return out


class DecisionView:
    """A decision as reply (with how the words were read, dim, when given), reviewer
    explanation and tree path (``__rich__``)."""

    def __init__(
        self, decision: Decision, reply: str | None = None, understanding: Understanding | None = None
    ) -> None:
        self.decision = decision
        self.reply = reply if reply is not None else spoken_reply(decision)
        self.understanding = understanding

    def __rich__(self) -> Group:
        d = self.decision
        style = VERDICT_STYLE.get(d.verdict, "")
        head = Text.assemble(
            (d.verdict.value.upper(), style),
            f"  {d.object or '(object not known yet)'}  ",
            (f"group {d.group}", "cyan"),
            "  ",
            (f"zone {d.zone}", ZONE_STYLE.get(d.zone, "")),
        )
        said = Text(self.reply)
        if self.understanding is not None:
            said.append("\n" + reading_line(self.understanding), style="dim")
        return Group(
            Panel(said, title=head, title_align="left", border_style=style.split()[-1]),
            Panel(Text(reviewer_explanation(d)), title="Reviewer explanation", title_align="left"),
            Panel(decision_tree(d), title="Tree path", title_align="left"),
        )


def replay_table(result) -> Table:
    """A per-file table: turn, what was said, decision, pass/fail of each expectation."""
    mark = "[green]PASS[/]" if result.passed else "[red]FAIL[/]"
    table = Table(title=f"{mark} {result.name}  [dim]{result.source}[/]", title_justify="left", expand=False)
    table.add_column("turn", justify="right")
    table.add_column("said", overflow="fold", max_width=38)
    table.add_column("decision")
    table.add_column("checks", overflow="fold", max_width=60)
    for t in result.turns:
        style = {"grant": "green", "deny": "red", "ask": "yellow"}.get(t.decision, "dim")
        decision = t.decision + (f" ({t.policy})" if t.policy else "") + (f" ({t.asks})" if t.asks else "")
        checks = Text()
        for c in t.checks:
            if c.ok:
                checks.append(f"{c.key} ok  ", "green")
            else:
                checks.append(f"{c.key}: expected {c.expected!r}, got {c.actual!r}  ", "red")
        table.add_row(str(t.line or t.index + 1), t.user, Text(decision, style), checks or Text("-", "dim"))
    return table
