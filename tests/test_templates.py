"""The pruned template matcher (dialogue/templates.py) against hassil's own, unpruned.

Pruning a word-list rule to the alternatives whose words an utterance has must never change
what matches, nor which match comes first: the intent, the sentence template and the object
slot's words are compared on requests built from every catalogue name and every word of the
rules (each filler, courtesy and fetch verb at least once), on their prefixes and on
non-requests.
"""

from __future__ import annotations

import itertools
import random

from hassil import recognize


def _reading(result):
    if result is None:
        return None
    entity = result.entities.get("object")
    return (
        result.intent.name,
        result.intent_sentence.text if result.intent_sentence is not None else None,
        None if entity is None else (str(entity.value), str(entity.text)),
    )


def _sentences(language) -> list[str]:
    rng = random.Random(15)
    rules = language.fetch_intents._lists
    fillers = [""] + [f"{w} " for w in rules["filler"]]
    verbs = list(rules["fetch_verb"])
    overs = [""] + [f" {w}" for w in rules["over"]]
    courtesies = [""] + [f" {w}" for w in rules["courtesy"]]
    names = sorted(language.catalogue.objects)
    out = []
    for name, verb in itertools.product(names, verbs):
        lead = rng.choice(fillers) + rng.choice(["", "could you ", "can you please "])
        tail = rng.choice(overs) + rng.choice(courtesies) + rng.choice(courtesies)
        out.append(f"{lead}{verb} me the {name}{tail}")
    for courtesy, name in zip(courtesies, itertools.cycle(names), strict=False):
        out += [f"i want the {name}{courtesy}", f"the {name}{courtesy}", f"where is my {name}{courtesy}"]
    out += [s.rsplit(" ", 1)[0] for s in out[::7]]  # cut short
    out += [
        "why",
        "why not",
        "never mind",
        "thank you so much",
        "help me please",
        "yes",
        "no",
        "hi there robot",
    ]
    out += ["to cut paper for school", "my big sister is here", "pick-up the keys", "get me a pick-up truck"]
    return out


def test_pruned_rules_match_as_hassil_does(language):
    sentences = _sentences(language)
    assert len(sentences) > 1500
    for templates in (language.fetch_intents, language.intents):
        differ = [
            s
            for s in sentences
            if _reading(templates.recognize(s)) != _reading(recognize(s, templates.intents))
        ]
        assert differ == []
    matched = sum(language.fetch_intents.recognize(s) is not None for s in sentences)
    assert matched > len(sentences) // 2  # the sentences are requests, mostly
