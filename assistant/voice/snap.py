"""Whisper's words snapped to the grammar: the nearest sentence the context accepts, by sound.

Whisper writes free text, and for a one-word answer that text is often a homophone or a
near-miss of what the grammar listens for: a lone "yes" in a Lancashire voice comes out as
"U.S.", which names no yes at all. Compared word for word with pocketsphinx's "yes", that is a
disagreement, and the confirmation is not heard. :class:`Snapper` instead turns Whisper's words
into phones (pocketsphinx's own CMU dictionary, espeak-ng for words it lacks) and finds the
sentence of the current context's grammar whose phones are nearest (a weighted edit distance:
vowels swapped for vowels cost half, as accents mostly move vowels), so that "U.S."
(Y UW EH S) is one phone from "yes" (Y EH S) and four from "no" (N OW).

The search is a dynamic programme over the grammar's expressions (not its enumerated
sentences: the contexts hold millions), with the cost of every prefix of Whisper's phones
carried through each expression, and cut off at a bound: no sentence farther than
:data:`SNAP_RATIO` of Whisper's phones is looked for, nor one farther than pocketsphinx's own
sentence (a sentence of the same grammar, so the nearest is at least as near).

:meth:`Snapper.snap` also says how far the nearest answer of the *other* polarity is
(``opposite``: for a snapped yes the nearest sentence holding a no word, for a snapped no the
nearest holding a yes word and no no word; the same search, each cost vector in two halves),
so that a snapped yes is taken only when no no is nearly as near (:data:`SNAP_MARGIN`). The
rule that uses it is :func:`assistant.voice.hearing.combine`'s.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from .grammar import Alt, Node, Opt, Ref, Rep, Seq, VoiceGrammar, Word, prune, words_of

if TYPE_CHECKING:  # pragma: no cover - typing only
    from dialogue.answers import Answers

SNAP_RATIO = 0.34
"""The farthest a snapped sentence may be from Whisper's words: this share of their phones
(about one phone in three; "U.S." to "yes" is one in four)."""
SNAP_MARGIN = 1.5
"""How much nearer (in phones) the snapped sentence must be than the nearest answer of the other
polarity: a word about as near a no as a yes snaps to neither."""
SEARCH_BUDGET = 20000
"""The most word alignments one search may make: a search that would need more gives up, and
nothing is snapped (as without snapping). Short answers need a few hundred; a request of 15
to 20 phones a few thousand (on the third spoken set's requests: a median 0.17 s, at most
0.47 s, on two cores shared with other work)."""
INSERT = 1.0
"""Cost of a phone Whisper heard that the sentence lacks."""
DELETE = 1.0
"""Cost of a phone of the sentence Whisper did not hear."""
SUBSTITUTE = 1.0
VOWEL_FOR_VOWEL = 0.5
"""A vowel heard as another vowel (accents move vowels more than consonants)."""
VOWELS = frozenset(
    ["AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW"]
)  # fmt: skip
"""The CMU phone set's vowels (pocketsphinx's dictionary has no stress marks)."""

Pronounce = Callable[[str], Sequence[tuple[str, ...]]]
"""A word -> its pronunciations as CMU phones (empty when unknown)."""

_INF = float("inf")


@dataclass(frozen=True)
class Snap:
    """The grammar sentence nearest Whisper's words."""

    sentence: str
    """The sentence (grammar words, lower case); '' when none is within reach."""
    distance: float
    """Its phone edit distance from Whisper's words."""
    phones: int
    """How many phones Whisper's words have."""
    opposite: float | None = None
    """The distance of the nearest answer of the other polarity (a no for a snapped yes, a yes
    for a no; None: the sentence is neither; ``inf``: none within :data:`SNAP_MARGIN`)."""
    polarity: bool | None = None
    """The snapped sentence's yes (True) or no (False), as the dialogue reads it."""

    @property
    def found(self) -> bool:
        return bool(self.sentence)

    @property
    def clear(self) -> bool:
        """No answer of the other polarity is nearly as near (see :data:`SNAP_MARGIN`)."""
        return self.opposite is None or self.opposite >= self.distance + SNAP_MARGIN


def _sub(a: str, b: str) -> float:
    if a == b:
        return 0.0
    return VOWEL_FOR_VOWEL if a in VOWELS and b in VOWELS else SUBSTITUTE


def phone_distance(x: Sequence[str], y: Sequence[str]) -> float:
    """The weighted edit distance between two phone sequences (the same costs as the search)."""
    row = [j * INSERT for j in range(len(x) + 1)]
    for p in y:
        new = [row[0] + DELETE]
        for j in range(1, len(x) + 1):
            new.append(min(row[j] + DELETE, row[j - 1] + _sub(p, x[j - 1]), new[j - 1] + INSERT))
        row = new
    return row[-1]


_TOKEN = re.compile(r"[a-z0-9']+(?:\.[a-z0-9']+)*\.?")


def tokens(text: str) -> list[str]:
    """Whisper's text as words to pronounce: lower case, hyphens split, punctuation dropped;
    dotted abbreviations kept whole ("u.s.") so the dictionary can read them as letters."""
    out = []
    for tok in _TOKEN.findall(text.lower().replace("-", " ").replace("\u2019", "'")):
        tok = tok.strip("'")
        if tok and "." in tok.rstrip("."):
            out.append(tok if tok.endswith(".") else tok + ".")
        elif tok:
            out.append(tok.rstrip("."))
    return [t for t in out if t]


class _Result:
    """Costs of every prefix of Whisper's phones at the end of an expression, and for each
    where in the input it started and the words it took."""

    __slots__ = ("back", "costs")

    def __init__(self, costs: list[float], back: list[tuple[int, tuple[str, ...]] | None]) -> None:
        self.costs, self.back = costs, back


def _merge(a: _Result | None, b: _Result | None) -> _Result | None:
    if a is None:
        return b
    if b is None:
        return a
    costs, back = list(a.costs), list(a.back)
    for j, c in enumerate(b.costs):
        if c < costs[j]:
            costs[j], back[j] = c, b.back[j]
    return _Result(costs, back)


def _then(first: _Result, second: _Result) -> _Result:
    """``second`` (relative to ``first``'s output) relative to ``first``'s input."""
    back: list[tuple[int, tuple[str, ...]] | None] = []
    for entry in second.back:
        if entry is None:
            back.append(None)
            continue
        i, words = entry
        before = first.back[i]
        back.append(None if before is None else (before[0], before[1] + words))
    return _Result(second.costs, back)


class _OverBudget(Exception):
    """A search needed more than :data:`SEARCH_BUDGET` word alignments."""


class _Search:
    """One nearest-sentence search: Whisper's phones, a bound, a memo.

    With ``need`` (a set of words), only sentences holding one of them count: every cost
    vector then has two halves, the paths that have not taken such a word yet and those that
    have (the first half of the start, the second of the end).
    """

    def __init__(
        self,
        grammar: VoiceGrammar,
        pronounce: Pronounce,
        phones: Sequence[str],
        bound: float,
        need: frozenset[str] | None = None,
    ) -> None:
        self.rules = grammar.rules
        self.pronounce = pronounce
        self.x = tuple(phones)
        self.bound = bound
        self.need = need
        self.width = len(self.x) + 1
        self.memo: dict[tuple[int, tuple[float, ...]], _Result | None] = {}
        self.budget = SEARCH_BUDGET
        self._rows: dict[str, list[float]] = {}
        """A grammar phone -> its substitution cost against each of Whisper's phones."""

    def run(self, node: Node) -> tuple[float, str] | None:
        """The nearest sentence of ``node`` within the bound (distance, words), or None (none
        within it, or the search over its budget)."""
        try:
            return self._run(node)
        except _OverBudget:
            return None

    def _run(self, node: Node) -> tuple[float, str] | None:
        m = len(self.x)
        start = [j * INSERT if j * INSERT <= self.bound else _INF for j in range(self.width)]
        if self.need is not None:
            start += [_INF] * self.width
        out = self.eval(node, start)
        end = len(start) - 1
        if out is None or out.costs[end] > self.bound or out.back[end] is None:
            return None
        entry = out.back[end]
        assert entry is not None and m >= 0
        return out.costs[end], " ".join(entry[1])

    def eval(self, node: Node, costs: list[float]) -> _Result | None:
        if min(costs) > self.bound:
            return None  # costs only grow along a path: nothing from here is within reach
        key = (id(node), tuple(costs))
        if key in self.memo:
            return self.memo[key]
        result = self._eval(node, costs)
        self.memo[key] = result
        return result

    def _identity(self, costs: list[float]) -> _Result:
        return _Result(list(costs), [(j, ()) if c < _INF else None for j, c in enumerate(costs)])

    def _eval(self, node: Node, costs: list[float]) -> _Result | None:
        if isinstance(node, Word):
            return self._word(node.text, costs)
        if isinstance(node, Ref):
            rule = self.rules.get(node.name)
            return None if rule is None else self.eval(rule, costs)
        if isinstance(node, Opt):
            return _merge(self._identity(costs), self.eval(node.item, costs))
        if isinstance(node, Alt):
            out: _Result | None = None
            for option in node.options:
                out = _merge(out, self.eval(option, costs))
            return out
        if isinstance(node, Seq):
            acc = self._identity(costs)
            for item in node.items:
                step = self.eval(item, acc.costs)
                if step is None:
                    return None
                acc = _then(acc, step)
            return acc
        if isinstance(node, Rep):
            acc_rep = self.eval(node.item, costs)
            for _ in range(len(self.x) + 2):  # each pass adds a copy; costs settle quickly
                if acc_rep is None:
                    return None
                again = self.eval(node.item, acc_rep.costs)
                if again is None:
                    break
                merged = _merge(acc_rep, _then(acc_rep, again))
                assert merged is not None
                if merged.costs == acc_rep.costs:
                    break
                acc_rep = merged
            return acc_rep
        raise TypeError(node)  # pragma: no cover

    def _word(self, word: str, costs: list[float]) -> _Result | None:
        w = self.width
        halves = [(costs, 0)] if self.need is None else [(costs[:w], 0), (costs[w:], w)]
        best: _Result | None = None
        for phones in self.pronounce(word):
            parts = [self._align(phones, half, offset) for half, offset in halves]
            if self.need is None:
                c, origin = parts[0]
            elif word in self.need:  # either way in, the word is taken: the second half out
                (c0, o0), (c1, o1) = parts
                c = [_INF] * w
                origin = [0] * w
                for j in range(w):
                    c[j], origin[j] = (c0[j], o0[j]) if c0[j] <= c1[j] else (c1[j], o1[j])
                c, origin = [_INF] * w + c, [0] * w + origin
            else:
                c, origin = parts[0][0] + parts[1][0], parts[0][1] + parts[1][1]
            if min(c) > self.bound:
                continue
            costs_out = [v if v <= self.bound else _INF for v in c]
            back = [(origin[j], (word,)) if v < _INF else None for j, v in enumerate(costs_out)]
            best = _merge(best, _Result(costs_out, back))
        return best

    def _align(self, phones: Sequence[str], costs: list[float], offset: int) -> tuple[list[float], list[int]]:
        """One word's phones after ``costs`` (one half): the costs out, and where each began.

        Costs only grow along a path, so only the band of Whisper's phones still within the
        bound is computed, phone by phone (the rest stays ``inf``: a cost above the bound is
        never part of a sentence looked for). The costs within the bound, and where each
        began, are those of the full edit-distance table (``tests/test_snap.py`` checks it)."""
        bound, m, inf = self.bound, len(self.x), _INF
        c = costs
        origin = list(range(offset, offset + m + 1))
        lo = next((j for j, v in enumerate(c) if v <= bound), -1)
        if lo < 0:
            return [inf] * (m + 1), origin
        self.budget -= 1
        if self.budget < 0:
            raise _OverBudget
        hi = next(j for j in range(m, lo - 1, -1) if c[j] <= bound)
        rows = self._rows
        for p in phones:
            row = rows.get(p)
            if row is None:
                row = rows[p] = [0.0, *(_sub(p, q) for q in self.x)]
            nc = [inf] * (m + 1)
            no = [0] * (m + 1)
            first = last = -1
            prev, prev_o = inf, 0  # the new cost one phone of Whisper's back, and its start
            j = lo
            stop = min(hi + 1, m)
            while j <= stop:
                v, o = c[j] + DELETE, origin[j]
                if j:
                    t = c[j - 1] + row[j]
                    if t < v:
                        v, o = t, origin[j - 1]
                t = prev + INSERT
                if t < v:
                    v, o = t, prev_o
                if v <= bound:
                    nc[j], no[j] = v, o
                    if first < 0:
                        first = j
                    last = j
                    prev, prev_o = v, o
                else:
                    prev = inf
                j += 1
            while j <= m and prev + INSERT <= bound:  # Whisper's phones past the band, inserted
                prev += INSERT
                nc[j], no[j] = prev, prev_o
                last = j
                j += 1
            if first < 0:
                return [inf] * (m + 1), origin
            c, origin, lo, hi = nc, no, first, last
        return c, origin


def searched_context(grammar: VoiceGrammar, context: str) -> str:
    """The context of ``grammar`` an utterance heard in ``context`` is searched in (as
    :class:`~assistant.voice.recogniser.Recogniser` maps it: an object's use question without
    a rule of its own is the general one, anything else unknown is "any")."""
    if context in grammar.contexts or context.startswith("choice:"):
        return context
    return "intended_use" if context.startswith("intended_use:") else "any"


class Snapper:
    """Snaps free text to the nearest sentence of a :class:`VoiceGrammar` context, by sound.

    ``pronounce`` gives a word's pronunciations (:meth:`Recogniser.pronunciations`: the
    dictionary pocketsphinx decodes with, espeak-ng for words it lacks). ``answers`` is the
    dialogue's yes/no reader: the words it reads as a yes (or a no) on their own are the ones
    that make a sentence an answer of that polarity for :attr:`Snap.opposite`.
    """

    def __init__(self, grammar: VoiceGrammar, pronounce: Pronounce, answers: Answers) -> None:
        self.grammar = grammar
        self.pronounce = pronounce
        self.answers = answers
        self._polar: dict[bool, frozenset[str]] = {}
        self._without_no: VoiceGrammar | None = None
        self._lock = threading.RLock()

    def phones(self, text: str) -> tuple[str, ...]:
        """Free text as one sequence of phones (each word's first pronunciation)."""
        out: list[str] = []
        for tok in tokens(text):
            prons = self.pronounce(tok)
            if not prons and "." in tok:  # "u.s." unknown: its letters
                prons = [p for letter in tok.split(".") if letter for p in self.pronounce(letter)[:1]]
                prons = [tuple(ph for pron in prons for ph in pron)] if prons else []
            if prons:
                out.extend(prons[0])
        return tuple(out)

    def top(self, grammar: VoiceGrammar, context: str) -> Node:
        """A context's expression, as the recogniser searches it."""
        return grammar.top(searched_context(grammar, context))

    def nearest(
        self, phones: Sequence[str], context: str, bound: float, grammar: VoiceGrammar | None = None
    ) -> tuple[float, str] | None:
        """The nearest sentence of ``context`` within ``bound`` phones (distance, words), or None."""
        g = grammar or self.grammar
        return _Search(g, self.pronounce, phones, bound).run(self.top(g, context))

    def accepts(self, text: str, context: str) -> str:
        """``text`` as the context's grammar words when the grammar accepts it as it is ('' if not)."""
        words = " ".join(words_of(text))
        if not words:
            return ""
        return words if self.grammar.accepts(words, searched_context(self.grammar, context)) else ""

    def polar_words(self, polarity: bool) -> frozenset[str]:
        """The grammar's words that are a yes (``True``) or a no on their own, as the dialogue reads them."""
        with self._lock:
            if polarity not in self._polar:
                norm = self.answers.lang.normalise
                self._polar[polarity] = frozenset(
                    w for w in self.grammar.words() if self.answers.yes_no(norm(w)) is polarity
                )
            return self._polar[polarity]

    def opposite(self, polarity: bool) -> tuple[VoiceGrammar, frozenset[str]]:
        """The grammar to search for the nearest answer of the other polarity, and the words
        such a sentence must hold: a no word for a yes (a no word makes any sentence a no);
        for a no, a yes word and, the no words left out, no no word."""
        if polarity:
            return self.grammar, self.polar_words(False)
        with self._lock:
            if self._without_no is None:
                drop = self.polar_words(False)
                rules = {
                    n: p for n, node in self.grammar.rules.items() if (p := prune(node, drop)) is not None
                }
                self._without_no = replace(self.grammar, rules=rules)
        return self._without_no, self.polar_words(True)

    def prepare(self) -> None:
        """Find the yes and no words and build the grammar without the no words now (a
        fraction of a second), rather than on the first answer snapped."""
        self.opposite(True)
        self.opposite(False)

    def snap(self, text: str, context: str, *, seed: str = "") -> Snap:
        """The sentence of ``context`` nearest ``text`` by sound (see the module doc).

        ``seed`` is a sentence known to be in the grammar (pocketsphinx's): its distance bounds
        the search. When the nearest sentence is a yes or a no, the nearest answer of the
        other polarity is looked for too (:attr:`Snap.opposite`).
        """
        x = self.phones(text)
        if not x:
            return Snap("", _INF, 0)
        bound = SNAP_RATIO * len(x)
        if seed:
            bound = min(bound, phone_distance(x, self.phones(seed)))
        found = self.nearest(x, context, bound)
        if found is None:
            return Snap("", _INF, len(x))
        distance, sentence = found
        polarity = self.answers.yes_no(self.answers.lang.normalise(sentence))
        if polarity is None:
            return Snap(sentence, distance, len(x))
        grammar, need = self.opposite(polarity)
        other = _Search(grammar, self.pronounce, x, distance + SNAP_MARGIN - 1e-9, need).run(
            self.top(grammar, context)
        )
        return Snap(sentence, distance, len(x), _INF if other is None else other[0], polarity)


__all__ = [
    "SNAP_MARGIN",
    "SNAP_RATIO",
    "Snap",
    "Snapper",
    "phone_distance",
    "searched_context",
    "tokens",
]
