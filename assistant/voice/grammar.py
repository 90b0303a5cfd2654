"""The recogniser's grammar: a small expression algebra, and :class:`VoiceGrammar`.

A grammar is named rules of :data:`Node` expressions (words, sequences, alternatives,
optional and repeated items, references to rules) and one top rule per dialogue context.
:class:`VoiceGrammar` writes it as JSGF text, compiles a context into the finite-state
transitions pocketsphinx searches, and says whether a sentence is in it. What goes into the
rules (the dialogue's templates, the catalogue's names, the answer lists) is
:mod:`assistant.voice.builder`'s job.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from policy.risk import Risk

from .errors import VoiceError

CONTEXTS = ("request", "intended_use", "adult_present", "allergies", "object", "confirm", "any")
"""Grammar contexts: what the next utterance may be (a request, or an answer to a question)."""


@dataclass(frozen=True)
class Word:
    """A literal word of the grammar."""

    text: str


@dataclass(frozen=True)
class Seq:
    """Items one after another."""

    items: tuple[Node, ...]


@dataclass(frozen=True)
class Alt:
    """One of several alternatives."""

    options: tuple[Node, ...]


@dataclass(frozen=True)
class Opt:
    """An optional item."""

    item: Node


@dataclass(frozen=True)
class Ref:
    """A reference to a named rule."""

    name: str


@dataclass(frozen=True)
class Rep:
    """An item once or more (JSGF ``+``: one copy of the item in the search, looped)."""

    item: Node


Node = Word | Seq | Alt | Opt | Ref | Rep
"""A grammar expression."""

EMPTY = Seq(())


class TemplateError(VoiceError):
    """A sentence template the grammar builder cannot read."""


def words_of(phrase: str) -> list[str]:
    """A phrase as grammar words: lower case, hyphens split, other punctuation dropped."""
    phrase = phrase.lower().replace("\u2019", "'").replace("-", " ")
    out = []
    for w in re.sub(r"[^\w' ]+", " ", phrase).split():
        w = w.strip("'")
        if w:
            out.append(w)
    return out


def seq(*items: Node) -> Node:
    """A sequence, flattened (one item stands for itself)."""
    flat: list[Node] = []
    for item in items:
        if isinstance(item, Seq):
            flat.extend(item.items)
        else:
            flat.append(item)
    return flat[0] if len(flat) == 1 else Seq(tuple(flat))


def alt(*options: Node) -> Node:
    """Alternatives, de-duplicated, flattened and factored; an empty alternative makes it optional.

    Alternatives that start (or end) with the same item share it, so "kitchen knife |
    kitchen roll" becomes "kitchen (knife | roll)": the same language, a smaller search.
    """
    seen: dict[Node, None] = {}
    optional = False
    for option in options:
        for o in option.options if isinstance(option, Alt) else (option,):
            if o == EMPTY:
                optional = True
            else:
                seen.setdefault(o, None)
    # "nevermind" next to "never mind", "breadknife" next to "bread knife": one sound, one path.
    joined = {
        "".join(i.text for i in o.items)
        for o in seen
        if isinstance(o, Seq) and all(isinstance(i, Word) for i in o.items)
    }
    opts = [o for o in seen if not (isinstance(o, Word) and o.text in joined)]
    opts = _factor(opts, first=True)
    if len(opts) > 1:
        opts = _factor(opts, first=False)
    if not opts:
        return EMPTY
    node = opts[0] if len(opts) == 1 else Alt(tuple(opts))
    return opt(node) if optional else node


def _factor(options: list[Node], *, first: bool) -> list[Node]:
    groups: dict[Node, list[Node]] = {}
    for o in options:
        items = o.items if isinstance(o, Seq) else (o,)
        key = items[0] if first else items[-1]
        rest = items[1:] if first else items[:-1]
        groups.setdefault(key, []).append(seq(*rest) if rest else EMPTY)
    if len(groups) == len(options):
        return options
    out: list[Node] = []
    for key, rests in groups.items():
        if len(rests) == 1:
            rest = rests[0]
            out.append(seq(key, rest) if first else seq(rest, key))
        else:
            inner = alt(*rests)
            out.append(seq(key, inner) if first else seq(inner, key))
    return out


def opt(item: Node) -> Node:
    """An optional item."""
    if item == EMPTY or isinstance(item, Opt):
        return item
    return Opt(item)


def rule_name(name: str) -> str:
    """A template's rule or list name as a JSGF rule name."""
    return re.sub(r"\W+", "_", name.strip().lower())


def phrases(items: Iterable[str], contract: Callable[[list[str]], Node] | None = None) -> Node:
    """Alternatives of literal phrases."""
    nodes = []
    for item in items:
        words = words_of(item)
        if words:
            nodes.append(contract(words) if contract else seq(*(Word(w) for w in words)))
    return alt(*nodes)


def prune(node: Node, drop: frozenset[str]) -> Node | None:
    """``node`` without the words in ``drop``; None when nothing of it is left to say."""
    if isinstance(node, Word):
        return None if node.text in drop else node
    if isinstance(node, Ref):
        return node
    if isinstance(node, Opt):
        inner = prune(node.item, drop)
        return EMPTY if inner is None else opt(inner)
    if isinstance(node, Rep):
        inner = prune(node.item, drop)
        return None if inner is None else Rep(inner)
    if isinstance(node, Seq):
        items = []
        for item in node.items:
            pruned = prune(item, drop)
            if pruned is None:
                return None
            items.append(pruned)
        return seq(*items) if items else EMPTY
    if isinstance(node, Alt):
        options = [o for o in (prune(o, drop) for o in node.options) if o is not None]
        return alt(*options) if options else None
    raise TypeError(node)


def _node_words(node: Node, rules: dict[str, Node], out: set[str], seen: set[str]) -> None:
    if isinstance(node, Word):
        out.add(node.text)
    elif isinstance(node, Seq):
        for i in node.items:
            _node_words(i, rules, out, seen)
    elif isinstance(node, Alt):
        for o in node.options:
            _node_words(o, rules, out, seen)
    elif isinstance(node, Opt | Rep):
        _node_words(node.item, rules, out, seen)
    elif isinstance(node, Ref) and node.name not in seen:
        seen.add(node.name)
        _node_words(rules[node.name], rules, out, seen)


def _jsgf(node: Node, top: bool = False) -> str:
    if isinstance(node, Word):
        return node.text
    if isinstance(node, Ref):
        return f"<{node.name}>"
    if isinstance(node, Opt):
        return f"[{_jsgf(node.item, top=True)}]"
    if isinstance(node, Rep):
        return f"({_jsgf(node.item, top=True)})+"
    if isinstance(node, Seq):
        inner = " ".join(_jsgf(i) for i in node.items)
        return inner
    if isinstance(node, Alt):
        inner = " | ".join(_jsgf(o, top=True) for o in node.options)
        return inner if top else f"({inner})"
    raise TypeError(node)


@dataclass
class VoiceGrammar:
    """The recogniser's grammar: named rules and one top rule per dialogue context."""

    rules: dict[str, Node]
    """Rule name -> expression (every rule, the contexts' top rules included)."""
    contexts: dict[str, str]
    """Context (see :data:`CONTEXTS`) -> the name of its top rule."""
    sources: dict[str, str] = field(default_factory=dict)
    """Rule name -> where it came from (for reports)."""
    object_phrases: dict[str, tuple[str, ...]] = field(default_factory=dict)
    """Catalogue object -> the phrases that name it alone (every object, in either half)."""
    risk: Risk | None = None
    """The half of the grammar this is (see :func:`~assistant.voice.builder.build_grammar`),
    or None for all of it."""
    object_risks: dict[str, Risk] = field(default_factory=dict)
    """Catalogue object -> its kind."""
    name_risks: dict[str, frozenset[Risk]] = field(default_factory=dict)
    """Object phrase listened for -> the kinds of the objects it can name."""
    choice_leads: tuple[str, ...] = ()
    """What may come before either name in a ``choice:`` answer ("i said", "i meant"; the
    ``voice_grammar.choice_leads`` of ``language.yaml``)."""

    def top(self, context: str) -> Node:
        """The expression of a context. Besides the named ones (:data:`CONTEXTS` and
        ``intended_use:OBJECT``), ``choice:A|B`` is the answer to "I heard the A or the B. Did
        you say the A?": yes or no, either object's phrases (with "the", "I said", ...), or
        never mind."""
        if context.startswith("choice:"):
            return self._choice(context.removeprefix("choice:").split("|"))
        return Ref(self.top_rule(context))

    def _choice(self, objects: list[str]) -> Node:
        # A half hears only its own kind's option, so that the two options are weighed
        # against each other once more, on the answer.
        mine = [o for o in objects if self.risk is None or self.object_risks.get(o) in (None, self.risk)]
        # An option may be a shared head noun ("cutter"): then it is its own phrase.
        names = sorted({p for o in mine for p in self.object_phrases.get(o, (o,))})
        if not names:
            return Ref(self.top_rule("confirm"))

        def maybe(rule: str) -> Node:
            return opt(Ref(rule)) if rule in self.rules else EMPTY

        said = seq(
            maybe("filler"),
            opt(phrases(self.choice_leads)),
            maybe("object_det"),
            phrases(names),
            opt(Word("please")),
        )
        others = [Ref(r) for r in ("answer_confirm", "cancel_words") if r in self.rules]
        return alt(said, *others)

    def words(self) -> set[str]:
        """Every word the grammar can produce."""
        out: set[str] = set()
        seen: set[str] = set()
        for name in self.contexts.values():
            _node_words(Ref(name), self.rules, out, seen)
        return out

    def jsgf(self, name: str = "arbor") -> str:
        """The whole grammar as JSGF text (each context's top rule is public)."""
        public = set(self.contexts.values())
        lines = ["#JSGF V1.0;", "", f"grammar {name};", ""]
        for rule, node in self.rules.items():
            prefix = "public " if rule in public else ""
            lines.append(f"{prefix}<{rule}> = {_jsgf(node, top=True)};")
        return "\n".join(lines) + "\n"

    def transitions(self, context: str = "any") -> tuple[int, int, list[tuple[Any, ...]]]:
        """The finite-state grammar of ``context``: (start, final, transitions).

        Each transition is ``(from, to, probability, word)`` or ``(from, to, probability)``
        for a null one, as ``pocketsphinx.Decoder.create_fsg`` takes them. Alternatives share
        their start and end states (no null fan-out) and null transitions are closed over
        here, so the search stays small; sphinxbase's own JSGF compiler makes a null
        transition per alternative, which for this grammar costs seconds and hundreds of MB.
        """
        words: list[tuple[int, int, str]] = []
        nulls: dict[int, set[int]] = {}
        counter = [2]

        def state() -> int:
            counter[0] += 1
            return counter[0] - 1

        def null(a: int, b: int) -> None:
            if a != b:
                nulls.setdefault(a, set()).add(b)

        def build(node: Node, a: int, b: int, depth: int) -> None:
            if depth > 200:
                raise TemplateError("grammar rules nest too deeply (a rule refers to itself?)")
            if isinstance(node, Word):
                words.append((a, b, node.text))
            elif isinstance(node, Ref):
                build(self.rules[node.name], a, b, depth + 1)
            elif isinstance(node, Alt):
                for o in node.options:
                    build(o, a, b, depth + 1)
            elif isinstance(node, Opt):
                build(node.item, a, b, depth + 1)
                null(a, b)
            elif isinstance(node, Rep):
                s1, s2 = state(), state()
                null(a, s1)
                build(node.item, s1, s2, depth + 1)
                null(s2, s1)
                null(s2, b)
            elif isinstance(node, Seq):
                if not node.items:
                    null(a, b)
                    return
                cur = a
                for k, item in enumerate(node.items):
                    nxt = b if k == len(node.items) - 1 else state()
                    build(item, cur, nxt, depth + 1)
                    cur = nxt
            else:  # pragma: no cover
                raise TypeError(node)

        start, final = 0, 1
        build(self.top(context), start, final, 0)
        # Close the null transitions (the search follows one null hop at a time).
        closed: dict[int, set[int]] = {}
        for a in nulls:
            seen: set[int] = set()
            stack = list(nulls[a])
            while stack:
                s = stack.pop()
                if s in seen or s == a:
                    continue
                seen.add(s)
                stack.extend(nulls.get(s, ()))
            closed[a] = seen
        out_degree: dict[int, int] = {}
        for a, _, _ in words:
            out_degree[a] = out_degree.get(a, 0) + 1
        for a, targets in closed.items():
            out_degree[a] = out_degree.get(a, 0) + len(targets)
        # Every way out of a state is equally likely (as pocketsphinx's JSGF compiler does).
        trans: list[tuple[Any, ...]] = [(a, b, 1.0 / out_degree[a], w) for a, b, w in words]
        for a, targets in closed.items():
            trans.extend((a, b, 1.0 / out_degree[a]) for b in sorted(targets))
        return start, final, trans

    def top_rule(self, context: str) -> str:
        """The top rule of a context ('any' when the context is unknown)."""
        return self.contexts.get(context, self.contexts["any"])

    def accepts(self, text: str, context: str = "any") -> bool:
        """Whether the grammar of ``context`` matches the whole of ``text`` (words, lower case)."""
        words = tuple(text.lower().split())
        memo: dict[tuple[int, int], frozenset[int]] = {}
        ends = self._ends(self.top(context), words, 0, memo)
        return len(words) in ends

    def _ends(
        self, node: Node, words: tuple[str, ...], i: int, memo: dict[tuple[int, int], frozenset[int]]
    ) -> frozenset[int]:
        key = (id(node), i)
        hit = memo.get(key)
        if hit is not None:
            return hit
        result: frozenset[int]
        if isinstance(node, Word):
            result = frozenset({i + 1}) if i < len(words) and words[i] == node.text else frozenset()
        elif isinstance(node, Ref):
            memo[key] = frozenset()  # guards against (unexpected) left recursion
            result = self._ends(self.rules[node.name], words, i, memo)
        elif isinstance(node, Opt):
            result = frozenset({i}) | self._ends(node.item, words, i, memo)
        elif isinstance(node, Rep):
            acc_rep: set[int] = set()
            frontier = {i}
            while frontier:
                nxt_rep: set[int] = set()
                for j in frontier:
                    nxt_rep |= self._ends(node.item, words, j, memo)
                frontier = nxt_rep - acc_rep
                acc_rep |= nxt_rep
            result = frozenset(acc_rep)
        elif isinstance(node, Alt):
            acc: set[int] = set()
            for o in node.options:
                acc |= self._ends(o, words, i, memo)
            result = frozenset(acc)
        elif isinstance(node, Seq):
            current = {i}
            for item in node.items:
                nxt: set[int] = set()
                for j in current:
                    nxt |= self._ends(item, words, j, memo)
                current = nxt
                if not current:
                    break
            result = frozenset(current)
        else:  # pragma: no cover
            raise TypeError(node)
        memo[key] = result
        return result


__all__ = [
    "CONTEXTS",
    "EMPTY",
    "Alt",
    "Node",
    "Opt",
    "Ref",
    "Rep",
    "Seq",
    "TemplateError",
    "VoiceGrammar",
    "Word",
    "alt",
    "opt",
    "phrases",
    "prune",
    "rule_name",
    "seq",
    "words_of",
]
