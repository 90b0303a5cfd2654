"""The glossary of the words the reviewer parts use (for the report and /help), as data with
stable anchor ids."""

from __future__ import annotations

from dataclasses import dataclass

from .wording import GROUP_WORDS, STATUS_WORDS, cap


@dataclass(frozen=True)
class GlossaryEntry:
    """One term the reviewer parts use, with a stable anchor id (``glossary-<section>-<slug>``)."""

    id: str
    """The anchor id, stable across versions ("glossary-terms-use-check")."""
    section: str
    """A key of :data:`GLOSSARY_SECTIONS`."""
    term: str
    """The term as the explanation writes it ("HA", "use check", "not visited")."""
    meaning: str
    """What it means, in one or two plain sentences."""


GLOSSARY_SECTIONS = {
    "groups": "Group codes",
    "zones": "Emotion zones",
    "terms": "Words in the explanation",
    "statuses": "Tree node statuses",
}
"""Section key -> its heading, in the order the report shows them."""


def _slug(text: str) -> str:
    return "-".join("".join(ch if ch.isalnum() else " " for ch in text.lower()).split())


def _entries() -> tuple[GlossaryEntry, ...]:
    rows: list[tuple[str, str, str]] = [
        ("groups", code, f"{cap(words)}.") for code, words in GROUP_WORDS.items() if code != "U"
    ]
    rows.append(
        ("groups", "U", "Someone the robot does not recognise, whatever their age; they share one memory.")
    )
    rows.append(
        (
            "groups",
            "I (HI, FAI, FRI)",
            "A child under five: the robot fetches nothing for them. Codes: H household, FA family, FR friend; "
            "then A adult, T teen (13 up to the adult age), C child (5 to 12), I under five.",
        )
    )
    rows += [
        ("zones", "green", "Calm, positive or neutral: no limit from emotion."),
        (
            "zones",
            "yellow",
            "Uneasy, or very stirred up; also the cautious default when no reading was sensed. "
            "Dangerous things and medicines need a use check.",
        ),
        (
            "zones",
            "orange",
            "Very low or sad: no medicines or alcohol; dangerous things only for adults of the "
            "household, with a use check.",
        ),
        (
            "zones",
            "red",
            "Very upset (anger, terror, panic): nothing dangerous, no medicines or alcohol, for anyone; "
            "the robot offers to get help.",
        ),
        (
            "terms",
            "policy",
            "One of the five checks, in order: object ordering (cool-down), emotional, object "
            "category, personal (privacy), context.",
        ),
        ("terms", "deciding policy", "The first policy, in order, that said no; it decides the refusal."),
        (
            "terms",
            "cool-down",
            "A wait after asking for something dangerous (30 minutes) or a medicine or alcohol "
            "(4 hours), per person, during which the robot is stricter.",
        ),
        (
            "terms",
            "cell",
            "One entry of a policy's table (cool-down or emotion zone by kind of object): deny, "
            "a use check, or the groups allowed.",
        ),
        (
            "terms",
            "use check",
            "The robot asks what the object is for and fetches it only for one of its uses "
            "(and, where the room is known, in a room that use is for).",
        ),
        (
            "terms",
            "leaf",
            "Where a path through the tree ends; it lists the groups that may have the object.",
        ),
        ("terms", "green leaf", "A leaf that lists some groups: those people may have the object."),
        ("terms", "pink leaf", "A leaf that lists no group: nobody may have the object then."),
        (
            "terms",
            "allowed after this policy",
            "The groups still allowed once this policy has narrowed them.",
        ),
        ("terms", "not reached", "The tree stopped before this policy: an earlier one decided."),
        ("terms", "not needed", "The policy had nothing to check for this request."),
        (
            "terms",
            "would also refuse",
            "Judged on the same facts after the decision, this later policy would say no too.",
        ),
        ("terms", "would pass", "Judged on the same facts, this later policy would let it through."),
        (
            "terms",
            "would need to ask",
            "Judged on the same facts, this later policy would first need an answer.",
        ),
        (
            "terms",
            "what would change it",
            "Found by deciding again with one fact changed (a later time, an adult "
            "present, a calm reading, another use); or nothing the person can change.",
        ),
        ("statuses", "success", "The node's check passed (SUCCESS)."),
        ("statuses", "failure", "The node's check said no (FAILURE); its branch goes to the decline leaf."),
        ("statuses", "running", "The node is waiting for an answer to a question (RUNNING)."),
        ("statuses", "not visited", "The tick did not reach this node (py_trees calls it INVALID)."),
    ]
    return tuple(
        GlossaryEntry(f"glossary-{section}-{_slug(term)}", section, term, meaning)
        for section, term, meaning in rows
    )


GLOSSARY: tuple[GlossaryEntry, ...] = _entries()
"""Every term the reviewer parts use, as data the report and /help show; ids are stable."""


def glossary_id(term: str) -> str | None:
    """The anchor id of a term ('HA', 'use check', 'red', 'INVALID'), or None if it has none."""
    key = STATUS_WORDS.get(term, term)
    for entry in GLOSSARY:
        if entry.term == key or entry.term.lower() == key.lower():
            return entry.id
    if key.endswith(("I",)) and len(key) <= 3:
        return next(e.id for e in GLOSSARY if e.term.startswith("I ("))
    return None
