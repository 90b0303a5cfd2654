"""The report's glossary links: the codes and terms of the reviewer's parts, each linked to its
glossary entry (``policy.glossary``), in markdown or HTML."""

from __future__ import annotations

import re
from collections.abc import Callable

from policy.explain import glossary_id

_CODES = ("HA", "HT", "HC", "FAA", "FAT", "FAC", "FRA", "FRT", "FRC", "HI", "FAI", "FRI")
_TERMS = (
    "would also refuse",
    "would need to ask",
    "would pass",
    "allowed after this policy",
    "what would change it",
    "deciding policy",
    "pink leaf",
    "green leaf",
    "use check",
    "not visited",
    "cool-down",
    "cell",
)
_LINKABLE = re.compile(
    r"(?<![\w-])(?:zone (?P<zone>green|yellow|orange|red)|(?P<term>"
    + "|".join(re.escape(t) for t in _TERMS)
    + r")|(?P<code>"
    + "|".join(_CODES)
    + r"))(?![\w-])",
    re.IGNORECASE,
)


def link_terms(text: str, link: Callable[[str, str], str]) -> str:
    """Already-escaped reviewer text with each code and term linked to its glossary entry:
    ``link(id, words)`` makes one link (markdown or HTML)."""

    def one(m: re.Match[str]) -> str:
        if m.group("zone"):
            key, shown = m.group("zone").lower(), m.group(0)
        elif m.group("code"):
            if m.group("code") != m.group("code").upper():
                return m.group(0)
            key = shown = m.group("code")
        else:
            key, shown = m.group("term").lower(), m.group(0)
        target = glossary_id(key)
        return link(target, shown) if target else shown

    return _LINKABLE.sub(one, text)


def md_link(target: str, words: str) -> str:
    """A markdown link to a glossary entry (``words`` already escaped)."""
    return f"[{words}](#{target})"


def html_link(target: str, words: str) -> str:
    """An HTML link to a glossary entry (``words`` already escaped)."""
    return f'<a class="term" href="#{target}">{words}</a>'


READING_TITLE = "How words are read"
"""The glossary section of the match kinds of "How the words were read" (alias, typo, ...)."""
