"""Every rendering of one decision, all made from its structured trace (section 8).

One place to import them from; each lives in the module of its reader:

- :mod:`policy.reply`: :func:`spoken_reply` (one or two kind sentences that name the object and
  say what the person can do instead), its clauses with their facts (:func:`reply_reasons`),
  the :func:`question` of an ask, the answer to "why?" (:func:`why_reply`);
- :mod:`policy.review`: :func:`reviewer_explanation` (every policy in order with its outcome and
  the facts it used), the full account (:func:`account_line`), what would change a refusal
  (:func:`change_line`), the tree path (:func:`tree_path`, :func:`tree_text`);
- :mod:`policy.plain`: the decision in a family's words (:func:`plain_account`);
- :mod:`policy.glossary`: the terms the reviewer parts use (:data:`GLOSSARY`);
- :mod:`policy.wording`: the words they share (clock times, group names, status words).

:func:`renderings` gathers them, JSON-ready.
"""

from __future__ import annotations

from typing import Any

from .decision import Decision, would
from .glossary import GLOSSARY, GLOSSARY_SECTIONS, GlossaryEntry, glossary_id
from .plain import plain_account, plain_words
from .reply import offers_help, question, reply_reasons, spoken_reply, why_reply
from .review import (
    account_line,
    change_line,
    fact_lines,
    outcome_line,
    reviewer_explanation,
    tree_path,
    tree_path_text,
    tree_text,
)
from .wording import GROUP_WORDS, STATUS_WORDS, TIMER_WORDS, clock, groups_phrase, status_words


def renderings(decision: Decision) -> dict[str, Any]:
    """Every rendering of one decision, JSON-ready, for `--json`, the report and the bag: the
    spoken reply and its clauses (each with the trace facts it rests on), the reviewer
    explanation, the full account (each later policy: would also refuse / would pass / would
    need to ask, with its facts), what would change it, the plain words, and the tree (every
    node, 'not visited' where the tick did not go). The trace itself is ``decision.to_dict()``."""
    return {
        "reply": spoken_reply(decision),
        "reasons": [{"words": r.words, "facts": [list(p) for p in r.facts]} for r in reply_reasons(decision)],
        "explanation": reviewer_explanation(decision),
        "account": [
            {"policy": r.policy, "title": r.title, "would": would(r), "reason": r.reason, "facts": r.facts}
            for r in decision.later
        ],
        "changes": [c.to_dict() for c in decision.changes] if decision.changes is not None else None,
        "what_would_change": change_line(decision),
        "plain": list(plain_account(decision)),
        "tree": [
            {"depth": n.depth, "name": n.name, "status": n.status, "words": status_words(n.status)}
            for n in decision.nodes
        ],
    }


__all__ = [
    "GLOSSARY",
    "GLOSSARY_SECTIONS",
    "GROUP_WORDS",
    "STATUS_WORDS",
    "TIMER_WORDS",
    "GlossaryEntry",
    "account_line",
    "change_line",
    "clock",
    "fact_lines",
    "glossary_id",
    "groups_phrase",
    "offers_help",
    "outcome_line",
    "plain_account",
    "plain_words",
    "question",
    "renderings",
    "reply_reasons",
    "reviewer_explanation",
    "spoken_reply",
    "status_words",
    "tree_path",
    "tree_path_text",
    "tree_text",
    "why_reply",
]
