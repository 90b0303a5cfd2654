"""Words by meaning: the lemmas and inflections of a word, for the stated-use readers.

A lemmatiser (lemminflect) decides what an inflection is: "cutting" is "cut", "headaches" is
"headache", but "mope" is not "mop" and "care" is not "car" (policy reference, section 5.5).
Every word's forms are cached, so judging an answer is only look-ups.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from typing import Any

DETERMINERS = frozenset(
    {"a", "an", "the", "my", "your", "his", "her", "our", "their", "some", "this", "that", "these", "those"}
)
"""Words a phrase may have or leave out ("open a parcel" = "open the parcel" = "open parcel")."""

_REGULAR_ENDINGS = ("s", "es", "d", "ed", "ing", "er", "est")


def _regular_forms(base: str) -> set[str]:
    """Spellings of ``base`` with a regular ending (a dropped e, a doubled consonant, y -> i):
    candidates only, each confirmed by the dictionary before it counts."""
    stems = {base, base[:-1] if base.endswith("e") else base, base + base[-1]}
    if base.endswith("y"):
        stems.add(base[:-1] + "i")
    return {stem + end for stem in stems for end in _REGULAR_ENDINGS}


def _regular_inflection(word: str, lemma: str) -> bool:
    """Whether ``word`` is ``lemma`` with a regular ending: 'mopped' of 'mop', 'taping' of
    'tape', 'curries' of 'curry' (not 'bit' of 'bite')."""
    return word in _regular_forms(lemma)


@functools.cache
def _lemminflect() -> Any:
    """lemminflect, loaded when the language is first built (it brings numpy and its tables;
    importing the dialogue stays cheap for the record's commands and the voice package)."""
    import lemminflect

    return lemminflect


@functools.cache
def frequent_english(n: int) -> frozenset[str]:
    """The ``n`` most frequent English words of wordfreq's bundled lists (no network; loaded
    when the language is first built), lower case, letters and inner apostrophes only."""
    import wordfreq

    return frozenset(w for w in wordfreq.top_n_list("en", n) if w.replace("'", "").isalpha())


def verb_reading(word: str) -> bool:
    """Whether the dictionary reads ``word`` as a verb ("gouge", "lop"; not "caveman", nor
    "lawnmower", which it does not know)."""
    readings = _dictionary_lemmas(word)
    return "VERB" in readings or "AUX" in readings


def finite_verb(word: str) -> bool:
    """Whether ``word`` is a verb in a form a subject takes, other than its base: a third
    person's or a past form ("climbs", "bought", "noticed"; not "climb", nor "climbing")."""
    if word.endswith("ing"):
        return False
    return any(lemma != word for lemma in _dictionary_lemmas(word).get("VERB", ()))


def adjective_reading(word: str) -> bool:
    """Whether the dictionary reads ``word`` as an adjective and never as an adverb ("swollen",
    "itchy"; not "much", "away", "extra")."""
    readings = _dictionary_lemmas(word)
    return "ADJ" in readings and "ADV" not in readings


def noun_reading(word: str) -> bool:
    """Whether the dictionary reads ``word`` as a noun at all ("tent", "windows", "cut")."""
    return "NOUN" in _dictionary_lemmas(word)


def a_noun(word: str) -> bool:
    """Whether the dictionary reads ``word`` as a noun and never as a verb ("delivery", not
    "ever" nor "cut")."""
    readings = _dictionary_lemmas(word)
    return "NOUN" in readings and not verb_reading(word)


def _dictionary_lemmas(word: str) -> dict[str, tuple[str, ...]]:
    return _lemminflect().getAllLemmas(word) if word.isalpha() and len(word) <= 40 else {}


def dictionary_word(word: str) -> bool:
    """Whether the dictionary knows ``word`` at all, as a lemma or an inflection ("mope",
    "bred"; not "tomatos", "cuttin")."""
    return bool(_dictionary_lemmas(word))


@functools.cache
def _spelling() -> Any:
    """pyspellchecker over its bundled English list (160,000 words: rare ones too, "cruet",
    "clopped"; not the common slips, "tomatos", "tonite"), one typing slip away at most."""
    from spellchecker import SpellChecker

    return SpellChecker(language="en", distance=1)


def load_spelling() -> None:
    """Load the spelling list now (about 0.3 s), so that no answer waits for it."""
    _spelling()


@functools.lru_cache(maxsize=1 << 16)
def english_word(word: str) -> bool:
    """Whether ``word`` is a word of English: the dictionary's, or the spelling list's. Only
    what is no word may be read as a slip of another ("mope" is a word, "tomatos" is not)."""
    return dictionary_word(word) or word in _spelling()


@functools.lru_cache(maxsize=1 << 12)
def one_slip_from(word: str) -> frozenset[str]:
    """The words of English one typing slip from ``word`` (a letter added, dropped, changed
    or two swapped), when ``word`` is no word itself: "tomatos" -> tomato, tomatoes."""
    if english_word(word):
        return frozenset()
    found = _spelling().candidates(word) or ()
    return frozenset(w[:-2] if w.endswith("'s") else w for w in found if w != word)


def _own_lemma(word: str) -> bool:
    """Whether the word is a base form of its own in the dictionary ("bit", "left", "dice")."""
    return any(word in forms for forms in _dictionary_lemmas(word).values())


@functools.lru_cache(maxsize=1 << 14)
def lemmas(word: str) -> frozenset[str]:
    """The word and the dictionary lemmas it may be an inflection of.

    A word that is a base form of its own ("bit", "left", "dice") is not also taken as an
    irregular form of another word ("bite", "leave", "die"): people mean the common reading,
    and a stated use should never match on a reading the speaker most likely did not mean.
    """
    out = {word}
    own = _own_lemma(word)
    for forms in _dictionary_lemmas(word).values():
        for lemma in forms:
            lemma = lemma.lower()
            if lemma == word or (own and not _regular_inflection(word, lemma)):
                continue
            out.add(lemma)
    return frozenset(out)


@functools.lru_cache(maxsize=1 << 14)
def inflections(base: str) -> frozenset[str]:
    """A base word and its inflections: lemminflect's tables, and regular spellings that the
    dictionary reads back as this base ("stinging", "knitted"); never an irregular form that
    is a word of its own ("bit" is not taken for "bite")."""
    out = {base}
    for forms in _lemminflect().getAllInflections(base).values():
        out.update(f for f in forms if _regular_inflection(f, base) or not _own_lemma(f))
    for form in _regular_forms(base):
        if any(base in found for found in _dictionary_lemmas(form).values()):
            out.add(form)
    if len(out) == 1 and base.isalpha() and not _dictionary_lemmas(base):
        # A word the dictionary does not know ("quesadilla"): its regular noun plural.
        for forms in _lemminflect().getAllInflectionsOOV(base, "NOUN").values():
            out.update(forms)
    return frozenset(out)


@functools.lru_cache(maxsize=1 << 14)
def word_forms(word: str) -> frozenset[str]:
    """Every form of the same word: the inflections of the word and of each of its lemmas.
    Built once per use word at load time, so that judging an answer is only look-ups."""
    return frozenset(f for base in lemmas(word) for f in inflections(base))


def all_forms(words: Iterable[str]) -> frozenset[str]:
    """Every form of every word (the harm verbs: "hurt", "hurting", "hurts" ...)."""
    return frozenset(f for w in words for f in word_forms(w))


def same_word(a: str, b: str) -> bool:
    """Whether two words are the same word, inflections aside."""
    return a == b or a in word_forms(b) or b in word_forms(a)


def content_words(text: str) -> list[str]:
    """The words of normalised ``text`` less determiners (which a phrase may or may not have)."""
    return [w for w in text.split() if w not in DETERMINERS]


NUMBERS = {
    w: n
    for n, w in enumerate(
        [
            "zero",
            "one",
            "two",
            "three",
            "four",
            "five",
            "six",
            "seven",
            "eight",
            "nine",
            "ten",
            "eleven",
            "twelve",
            "thirteen",
            "fourteen",
            "fifteen",
            "sixteen",
            "seventeen",
            "eighteen",
            "nineteen",
            "twenty",
        ]
    )
} | {"thirty": 30, "forty": 40, "fifty": 50, "hundred": 100, "dozen": 12}
"""Number words and their values (counts of pills, "day 3")."""
