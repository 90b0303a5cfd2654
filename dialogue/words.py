"""Word lists and spelling helpers the matchers share: request verbs and other glue words,
how many typos a word may hold, a rough key of how words sound, plural and singular forms,
and whether a word is common English (so never taken as a typo)."""

from __future__ import annotations

import functools
import re

COMMON_WORD_ZIPF = 3.0
"""Words at least this frequent in English (wordfreq's Zipf scale: 3 is about once per
million words) are real words, never taken as typos: "wife" is not "wine", "chop" not
"chips". Rarer forms ("hamer", "razer", "fone") may still be typos."""


@functools.cache
def is_common_word(word: str) -> bool:
    """Whether ``word`` is a common English word (wordfreq, a dependency; bundled data, no network)."""
    from wordfreq import zipf_frequency  # loaded on the first fuzzy look-up, not at start-up

    return zipf_frequency(word, "en") >= COMMON_WORD_ZIPF


REQUEST_VERBS = frozenset(
    [
        "get",
        "bring",
        "fetch",
        "grab",
        "hand",
        "pass",
        "give",
        "have",
        "want",
        "need",
        "borrow",
        "find",
        "toss",
        "chuck",
    ]
)
"""Verbs that ask for something: the object right after one is the one meant."""

VERBS = REQUEST_VERBS | frozenset(
    [
        "like",
        "would",
        "could",
        "can",
        "may",
        "might",
        "i",
        "we",
        "you",
        "please",
        "pick",
        "go",
        "take",
        "use",
        "is",
        "are",
        "am",
        "be",
        "do",
        "does",
        "did",
        "will",
        "shall",
        "should",
        "retrieve",
        "deliver",
        "love",
        "fancy",
        "looking",
        "after",
        "where",
        "what",
        "which",
    ]
)
"""Words around an object that are not part of its name: the request verbs and other glue."""


def max_typos(gram: str) -> int:
    """Typos (OSA edits: insert, delete, substitute, swap) tolerated in words this long."""
    n = len(gram.replace(" ", ""))
    if n < 4:
        return 0
    return 1 if n <= 7 else 2


_SOUNDS = (
    ("ough", "of"),
    ("augh", "af"),
    ("ight", "ite"),
    ("ph", "f"),
    ("gh", "g"),
    ("ck", "k"),
    ("wh", "w"),
    ("kn", "n"),
    ("qu", "kw"),
    ("x", "ks"),
    ("ee", "i"),
    ("ie", "i"),
    ("oo", "u"),
    ("ou", "u"),
    ("y", "i"),
    ("z", "s"),
    ("c", "k"),
)


def sound_key(phrase: str) -> str:
    """A rough key of how words sound: 'phone' and 'fone', 'cough' and 'coff' share one."""
    out = []
    for word in phrase.lower().split():
        for old, new in _SOUNDS:
            word = word.replace(old, new)
        word = re.sub(r"(.)\1+", r"\1", word)  # doubled letters
        if len(word) > 3 and word.endswith("e"):
            word = word[:-1]  # a silent final e
        out.append(word)
    return " ".join(out)


def number_variants(phrase: str) -> list[str]:
    words = phrase.split()
    last = words[-1]
    out = []
    if last.endswith("ies") and len(last) > 4:
        out.append(last[:-3] + "y")  # puppies -> puppy
        out.append(last[:-1])  # cookies -> cookie
    elif last.endswith(("ses", "xes", "ches", "shes")):
        out.append(last[:-2])
    elif last.endswith("s") and not last.endswith("ss") and len(last) > 3:
        out.append(last[:-1])
    if last.endswith("y") and len(last) > 3 and last[-2] not in "aeiou":
        out.append(last[:-1] + "ies")
    elif last.endswith(("s", "x", "ch", "sh")):
        out.append(last + "es")
    else:
        out.append(last + "s")
    return [" ".join([*words[:-1], v]) for v in out]
