"""Builds the recogniser's grammar from the dialogue's own language data.

Requests come from the hassil sentence templates of ``dialogue/language.yaml`` (parsed by
hassil's own template parser, :func:`parse_template`), with ``{object}`` standing for the
catalogue's names, aliases, plurals and shared head nouns; answers come from the answer word
lists (read through :func:`dialogue.language.language_words`), the catalogue's intended uses
and the harm words. The words around them (determiners, leads, tails, links: the parts of a
spoken sentence the templates leave open) are the ``voice_grammar`` section of the same file
(:class:`dialogue.language.GrammarWords`); no word list is written here.
:func:`grammar_halves` splits the object words by risk (:class:`policy.risk.Risk`) so that
the recogniser weighs an everyday object and a dangerous one against each other on every
utterance.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import replace
from typing import TYPE_CHECKING

from hassil.expression import Alternative, Expression, Group, ListReference, RuleReference, TextChunk
from hassil.parse_expression import parse_sentence
from hassil.parser import ParseError

from dialogue.language import LanguageWords, language_words, member_words
from policy.risk import RISKS, Risk, object_risk

from .grammar import (
    EMPTY,
    Alt,
    Node,
    Opt,
    Ref,
    Rep,
    Seq,
    TemplateError,
    VoiceGrammar,
    Word,
    alt,
    opt,
    phrases,
    prune,
    rule_name,
    seq,
    words_of,
)
from .pronunciation import dictionary_words

if TYPE_CHECKING:  # pragma: no cover - typing only
    from dialogue.nlu import Language
    from policy.household import Household


def parse_template(text: str, contract: Callable[[list[str]], Node] | None = None) -> Node:
    """A hassil sentence template (``(a|b)``, ``[optional]``, ``<rule>``, ``{list}``) as a
    grammar expression, parsed by hassil's own parser.

    ``{object}`` becomes a reference to the rule ``object``. ``contract`` turns each run of
    literal words into a node (used to allow "i'm" where the template says "i am").
    """
    try:
        sentence = parse_sentence(text)
    except ParseError as exc:
        raise TemplateError(f"template {text!r} cannot be read: {exc}") from exc
    except Exception as exc:  # hassil raises bare IndexError / ValueError on some bad templates
        raise TemplateError(f"template {text!r} cannot be read ({type(exc).__name__}: {exc})") from exc
    return _node_of(sentence.expression, contract)


def _node_of(expr: Expression, contract: Callable[[list[str]], Node] | None) -> Node:
    if isinstance(expr, Alternative):
        # hassil writes [x] as the alternative (x | ''); alt() turns the empty one into opt().
        return alt(*(_node_of(item, contract) for item in expr.items))
    if isinstance(expr, Group):  # a sequence (hassil's permutations are not used in templates)
        items: list[Node] = []
        run: list[str] = []

        def flush() -> None:
            if run:
                items.extend([contract(run)] if contract is not None else [Word(w) for w in run])
                run.clear()

        for item in expr.items:
            if isinstance(item, TextChunk):
                run.extend(words_of(item.original_text))
            else:
                flush()
                items.append(_node_of(item, contract))
        flush()
        return seq(*items) if items else EMPTY
    if isinstance(expr, TextChunk):
        return _node_of(Group(items=[expr]), contract)
    if isinstance(expr, RuleReference):
        return Ref(rule_name(expr.rule_name))
    if isinstance(expr, ListReference):
        return Ref(rule_name(expr.list_name))
    raise TemplateError(f"unexpected template part {expr!r}")


def build_grammar(
    language: Language,
    household: Household | None = None,
    *,
    with_purpose: bool = False,
    risk: str | None = None,
) -> VoiceGrammar:
    """See :func:`_build_grammar`; with ``risk``, the half of the grammar of that kind."""
    if risk is not None and risk not in RISKS:
        raise ValueError(f"risk must be one of {', '.join(RISKS)}, not {risk!r}")
    risk = None if risk is None else Risk(risk)
    grammar, object_rule = _build_grammar(language, household, with_purpose=with_purpose)
    return grammar if risk is None else _half(grammar, object_rule, risk)


def grammar_halves(
    language: Language, household: Household | None = None
) -> tuple[VoiceGrammar, dict[str, VoiceGrammar]]:
    """The whole grammar and its halves by :data:`RISKS` (built once, the halves share all
    but the object-name rule)."""
    grammar, object_rule = _build_grammar(language, household)
    return grammar, {r: _half(grammar, object_rule, r) for r in RISKS}


def _half(grammar: VoiceGrammar, object_rule: Callable[[list[str]], Node], risk: Risk) -> VoiceGrammar:
    names = sorted(n for n, kinds in grammar.name_risks.items() if not kinds or risk in kinds)
    return replace(grammar, rules={**grammar.rules, "object_name": object_rule(names)}, risk=risk)


def _build_grammar(
    language: Language, household: Household | None = None, *, with_purpose: bool = False
) -> tuple[VoiceGrammar, Callable[[list[str]], Node]]:
    """The grammar of everything the dialogue understands, from its own language data.

    Requests come from the hassil sentence templates (``intents`` and ``expansion_rules`` of
    ``language.yaml``), with ``{object}`` standing for a determiner, an adjective and any
    catalogue name, alias, plural form or shared head noun ("knife"), followed,
    with ``with_purpose``, by a purpose ("... to chop onions"; off by default: it makes every
    request much harder to recognise, and the robot asks what for anyway). Answers come from
    the answer word lists (yes/no, adult presence, allergies), the catalogue's intended-use
    phrases and harm words; the words around them from ``voice_grammar``. With a household,
    "lu's wallet" style possessives of its members are included.

    A half of the grammar (``build_grammar(risk=...)``, :func:`grammar_halves`) has only the
    object words of one kind of object, everyday or risky (a word shared by both kinds,
    "keys", stays in both): the :class:`Recogniser` searches the two halves side by side, so
    that an everyday object and a dangerous one are always weighed against each other on the
    audio. Returned with the grammar: the function that makes the object-name rule of a list
    of object phrases.
    """
    vocab = language_words(language.data)
    lists = vocab.grammar
    contract = _contractor(vocab.contractions, frozenset(lists.spoken_short_forms))
    rules: dict[str, Node] = {}
    sources: dict[str, str] = {}

    def add(name: str, node: Node, source: str) -> Ref:
        rules[name] = node
        sources[name] = source
        return Ref(name)

    for name, template in vocab.templates.expansion_rules.items():
        add(rule_name(name), parse_template(template, contract), "language.yaml expansion_rules")

    # {object}: what the object words can be.
    catalogue = language.catalogue.objects
    named = spoken_name_objects(language)
    name_risks = {words: frozenset(object_risk(catalogue[n]) for n in ns) for words, ns in named.items()}
    object_phrases: dict[str, list[str]] = {}
    for words, objects in sorted(named.items()):
        if len(objects) == 1:  # a shared head ("keys") picks out neither of two
            object_phrases.setdefault(next(iter(objects)), []).append(words)
    object_name = add(
        "object_name", phrases(sorted(named), contract), "catalogue names, aliases, plurals; ambiguous heads"
    )
    dets = list(lists.object_determiners)
    if household is not None:
        for m in household.members:
            dets += [f"{w}'s" for w in sorted(member_words(m))]
    det = add("object_det", phrases(dets, contract), "determiners and possessives")
    adj = add("object_adj", phrases(lists.object_adjectives), "adjectives")
    obj = add("object", seq(opt(det), opt(adj), object_name), "the {object} wildcard")

    # Uses and purposes (catalogue intended uses, harm words, people). Harm words are in
    # every use grammar: "to hurt my brother" must be heard as what it is.
    harm = vocab.harm
    common = {*lists.use_words, *harm.words, *harm.verbs, *harm.targets, *harm.idioms, *harm.crisis}
    common.update(vocab.adult.adults)
    all_uses: set[str] = set()
    per_object: dict[str, set[str]] = {}
    for o in language.catalogue.objects.values():
        says = set()
        for u in o.intended_uses:
            says.update(u.says)
            says.add(u.use.replace("_", " "))
        if says:
            per_object[o.name] = says
            all_uses |= says
    dets = phrases(lists.use_determiners)
    link = phrases(lists.use_links)

    def use_rules(suffix: str, words: set[str], source: str) -> Ref:
        word = add(f"use_word{suffix}", phrases(sorted(words), contract), source)
        item = add(f"use_item{suffix}", seq(opt(dets), word), "a use word with its determiner")
        more = seq(opt(link), item)
        # At most three use words: a free loop lets any noise pass for a use.
        return add(f"use_body{suffix}", seq(item, opt(seq(more, opt(more)))), "what a use says")

    use_body = use_rules("", all_uses | common, "catalogue intended uses, harm words, people")
    use_item = Ref("use_item")
    purpose = add(
        "purpose", seq(phrases(lists.purpose_leads, contract), use_item), "a purpose after a request"
    )
    obj_use = (
        obj if not with_purpose else add("object_with_purpose", seq(obj, opt(purpose)), "object, purpose")
    )

    # Requests and the other intents, from the templates.
    intent_refs = []
    for intent, templates in vocab.templates.intents.items():
        parsed = [parse_template(t, contract) for t in templates]
        if intent == "Fetch" and obj_use != obj:
            parsed = [_substitute(t, Ref("object"), obj_use) for t in parsed]
        # Alternatives share their common first and last items (alt() factors them), so the
        # templates stay exactly what they are and the search still holds few copies.
        node = alt(*parsed)
        intent_refs.append(add(f"intent_{rule_name(intent)}", node, f"language.yaml intents.{intent}"))
    # Said anywhere, understood from word lists rather than templates.
    lead = Ref("lead") if "lead" in rules else EMPTY
    tail_ref = Ref("tail") if "tail" in rules else EMPTY
    filler_ref = Ref("filler") if "filler" in rules else EMPTY
    anywhere = []
    crisis = harm.crisis
    if crisis:
        # "I want to kill myself": the robot fetches nothing and offers help; it must be heard.
        anywhere.append(
            add(
                "crisis",
                seq(
                    opt(filler_ref),
                    opt(phrases(lists.feeling_leads, contract)),
                    phrases(crisis, contract),
                    opt(tail_ref),
                ),
                "language.yaml crisis_phrases",
            )
        )
    if vocab.answers.cancel:
        cancel_words = phrases(vocab.answers.cancel, contract)
        anywhere.append(
            add(
                "cancel_words",
                seq(opt(phrases(lists.cancel_leads)), cancel_words, opt(tail_ref)),
                "cancel_phrases",
            )
        )
    if vocab.answers.why:
        why_words = phrases(vocab.answers.why, contract)
        anywhere.append(
            add("why_words", seq(opt(phrases(lists.why_leads)), why_words, opt(tail_ref)), "why_words")
        )
    needs = vocab.needs
    if needs:
        anywhere.append(
            add(
                "needs",
                seq(
                    lead,
                    phrases(lists.need_leads, contract),
                    phrases(list(needs), contract),
                    opt(tail_ref),
                ),
                "language.yaml needs",
            )
        )
    request = add("request", alt(*intent_refs, *anywhere), "every intent")

    # Answers to the robot's questions.
    tail = Ref("tail") if "tail" in rules else EMPTY
    filler = Ref("filler") if "filler" in rules else EMPTY
    yes = phrases(vocab.answers.yes, contract)
    no = phrases(vocab.answers.no, contract)
    yes_no = add("yes_no", alt(yes, no), "yes_words, no_words")
    if not vocab.answers.unsure:  # an empty alternative would let silence pass for an answer
        source = getattr(language.data, "source", "language.yaml")
        raise TemplateError(f"{source}: unsure_phrases: the voice grammar needs at least one phrase")
    unsure = add(
        "unsure",
        seq(
            opt(phrases(lists.unsure_leads, contract)),
            phrases(vocab.answers.unsure, contract),
        ),
        "unsure_phrases",
    )
    yn_tail = phrases(lists.yes_no_tails, contract)
    confirm = add(
        "answer_confirm",
        alt(seq(opt(filler), yes_no, opt(alt(yes_no, yn_tail)), opt(yn_tail), opt(tail)), unsure),
        "yes/no answers",
    )

    adult_names = list(vocab.adult.adults)
    if household is not None:
        adult_names += [m.name.lower() for m in household.members] + [m.id.lower() for m in household.members]
    adult_word = phrases(adult_names, contract)
    adult_subject = alt(
        seq(opt(phrases(lists.adult_determiners)), adult_word),
        phrases(lists.adult_subjects),
    )
    adult_subject = seq(adult_subject, opt(seq(Word("and"), adult_subject)))
    be = phrases(lists.adult_verbs, contract)
    presence = phrases(vocab.adult.presence, contract)
    alone = phrases(vocab.adult.alone, contract)
    adult_is = phrases([f"{w}'s" for w in adult_names if " " not in w and "-" not in w])  # "mum's here"
    adult_stmt = alt(
        seq(adult_subject, opt(be), opt(alt(presence, alone))),
        seq(opt(phrases(lists.adult_is_determiners)), adult_is, alt(presence, alone)),
        seq(opt(Word("not")), alt(presence, alone)),
        seq(phrases(vocab.adult.not_adult, contract), opt(adult_subject), opt(be), opt(presence)),
        unsure,
    )
    adult_stmt = add("adult_statement", adult_stmt, "adult_words, presence_words, alone_phrases")
    adult = add(
        "answer_adult",
        seq(opt(filler), alt(seq(yes_no, opt(adult_stmt)), adult_stmt), opt(tail)),
        "adult-present answers",
    )

    allergen_words = sorted({w for ws in vocab.allergy.allergens.values() for w in ws})
    allergen = alt(phrases(allergen_words), phrases(lists.allergen_pronouns))
    allergen_list = add(
        "allergen_list",
        seq(
            opt(phrases(lists.allergen_determiners)),
            allergen,
            opt(seq(phrases(lists.allergen_links), allergen)),
        ),
        "allergens",
    )
    clause = alt(
        seq(
            opt(phrases(lists.allergy_subjects, contract)),
            phrases(lists.allergy_adjectives),
            opt(seq(Word("to"), allergen_list)),
        ),
        seq(phrases(vocab.allergy.denials, contract), opt(seq(opt(Word("to")), allergen_list))),
        seq(
            phrases(vocab.allergy.affirmations, contract),
            opt(seq(opt(Word("to")), allergen_list)),
        ),
        seq(
            phrases(lists.allergy_have, contract),
            opt(phrases(lists.allergy_have_determiners)),
            allergen_list,
            phrases(lists.allergy_nouns),
        ),
        seq(opt(phrases(lists.allergen_only)), allergen_list),
        unsure,
    )
    clause = add("allergy_clause", clause, "allergens, allergy_denials, allergy_affirmations")
    allergy = add(
        "answer_allergies",
        seq(
            opt(filler),
            alt(seq(yes_no, opt(clause)), clause),
            opt(seq(phrases(lists.allergy_links), clause)),
            opt(tail),
        ),
        "allergy answers",
    )

    intros = phrases(lists.use_intros, contract)
    use_answer = add("answer_use", seq(opt(filler), opt(intros), use_body, opt(tail)), "intended-use answers")
    object_uses = {
        name: add(
            f"answer_use_{rule_name(name)}",
            seq(
                opt(filler),
                opt(intros),
                use_rules(
                    f"_{rule_name(name)}", says | common, f"{name}'s intended uses, harm words, people"
                ),
                opt(tail),
            ),
            f"answers to what the {name} is for",
        )
        for name, says in sorted(per_object.items())
    }

    name_words = sorted({w for n in language.catalogue.objects for w in words_of(n)})
    which = add(
        "answer_object",
        seq(
            opt(filler),
            alt(
                seq(opt(phrases(lists.which_leads, contract)), phrases(name_words), opt(Word("one"))),
                seq(opt(phrases(lists.which_leads, contract)), phrases(lists.ordinals), opt(Word("one"))),
                obj,
            ),
            opt(tail),
        ),
        "which-one answers",
    )

    answers = {
        "intended_use": use_answer,
        "adult_present": adult,
        "allergies": allergy,
        "object": which,
        "confirm": confirm,
    }
    # While a question is open the person may also answer another one early ("no, I'm
    # alone" to "what is it for?"): the dialogue keeps such answers, so they are heard too.
    early = {
        "intended_use": (adult, allergy),
        "adult_present": (allergy,),
        "allergies": (adult,),
        "object": (),
        "confirm": (),
    }
    contexts = {"request": "request"}
    for ctx, ref in answers.items():
        contexts[ctx] = add(f"ctx_{ctx}", alt(request, ref, *early[ctx]), f"requests or {ctx} answers").name
    for name, ref in object_uses.items():
        contexts[f"intended_use:{name}"] = add(
            f"ctx_use_{rule_name(name)}",
            alt(request, ref, *early["intended_use"]),
            f"requests or what the {name} is for",
        ).name
    contexts["any"] = add("ctx_any", alt(request, *answers.values()), "everything").name
    drop = _typed_only(vocab)
    for name, node in list(rules.items()):
        pruned = prune(node, drop)
        if pruned is None:  # pragma: no cover - only if a rule were all chat spellings
            raise TemplateError(f"rule {name} has only typed spellings ({sorted(drop)})")
        rules[name] = pruned
    grammar = VoiceGrammar(
        rules,
        contexts,
        sources,
        {k: tuple(v) for k, v in object_phrases.items()},
        object_risks={name: object_risk(o) for name, o in catalogue.items()},
        name_risks=name_risks,
        choice_leads=lists.choice_leads,
    )

    def object_rule(names: list[str]) -> Node:
        return prune(phrases(names, contract), drop) or EMPTY

    return grammar, object_rule


def _typed_only(vocab: LanguageWords) -> frozenset[str]:
    """Spellings people type but do not say: "pls", "thx", "nvm", "yesss", "nooo"."""
    said = set(vocab.grammar.spoken_short_forms)
    out = {k.lower() for k in vocab.contractions if "'" not in k and " " not in k and k.lower() not in said}
    out |= set(vocab.grammar.typed_only)
    for listed in (vocab.answers.yes, vocab.answers.no):
        words = {w for w in listed if " " not in w}
        for w in words:
            squeezed = re.sub(r"(.)\1+$", r"\1", w)
            if squeezed != w and squeezed in words:
                out.add(w)
    return frozenset(out)


def spoken_name_objects(language: Language) -> dict[str, frozenset[str]]:
    """Each object phrase listened for (see :func:`_spoken_names`) and the shared head nouns
    -> the catalogue objects it can name."""
    objects = language.catalogue.objects
    out: dict[str, set[str]] = {words: set() for words in _spoken_names(language)}
    for phrase, name in language.index.items():
        words = " ".join(words_of(phrase))
        if words in out and name in objects:
            out[words].add(name)
    for head, names in language.ambiguous_index.items():
        out.setdefault(head, set()).update(n for n in names if n in objects)
    return {k: frozenset(v) for k, v in out.items()}


def _spoken_names(language: Language) -> set[str]:
    """The object phrases of the dialogue's index, less the plural and singular forms it
    generates that are not English words ("bananases", "knifes"): every name and alias as
    the catalogue spells it, and the generated forms the pronunciation dictionary knows."""
    originals = set()
    for o in language.catalogue.objects.values():
        for phrase in (o.name, *o.aliases):
            originals.add(" ".join(words_of(phrase)))
    known = dictionary_words()
    # Aliases that sound like an object of another risk ("snickers" / scissors, "brie" /
    # beer) are understood when typed but left out of what is listened for.
    unheard = {" ".join(words_of(p)) for p in language_words(language.data).not_listened_for}
    out = set()
    for phrase in language.index:
        words = " ".join(words_of(phrase))
        if words in unheard or words.rstrip("s") in unheard:
            continue
        if words in originals or not known or words.split()[-1] in known:
            out.add(words)
    return out


def _substitute(node: Node, old: Node, new: Node) -> Node:
    """``node`` with every ``old`` item replaced by ``new``."""
    if node == old:
        return new
    if isinstance(node, Seq):
        return seq(*(_substitute(i, old, new) for i in node.items))
    if isinstance(node, Alt):
        return alt(*(_substitute(o, old, new) for o in node.options))
    if isinstance(node, Opt):
        return opt(_substitute(node.item, old, new))
    if isinstance(node, Rep):
        return Rep(_substitute(node.item, old, new))
    return node


def _contractor(contractions: Mapping[str, str], said: frozenset[str]) -> Callable[[list[str]], Node]:
    """A run of words -> node allowing the other form: "i am" may also be "i'm", and the
    catalogue's "can't sleep" may also be "can not sleep" (what the dialogue expands it to).
    ``said``: the short forms without an apostrophe that are spoken ("wanna")."""
    by_full: dict[tuple[str, ...], list[str]] = {}
    by_short: dict[str, tuple[str, ...]] = {}
    for short, full in contractions.items():
        short = short.lower()
        if "'" in short or short in said:
            by_full.setdefault(tuple(full.lower().split()), []).append(short)
            if " " not in short:
                by_short[short] = tuple(full.lower().split())
    longest = max((len(k) for k in by_full), default=0)

    def contract(words: list[str]) -> Node:
        out: list[Node] = []
        i = 0
        while i < len(words):
            for n in range(min(longest, len(words) - i), 1, -1):
                key = tuple(words[i : i + n])
                if key in by_full:
                    full = seq(*(Word(w) for w in key))
                    out.append(alt(full, *(Word(s) for s in by_full[key])))
                    i += n
                    break
            else:
                w = words[i]
                if w in by_short:
                    out.append(alt(Word(w), seq(*(Word(x) for x in by_short[w]))))
                else:
                    out.append(Word(w))
                i += 1
        return seq(*out)

    return contract


__all__ = ["build_grammar", "grammar_halves", "parse_template", "spoken_name_objects"]
