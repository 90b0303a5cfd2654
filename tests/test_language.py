"""Language quality, measured on held-out sets written apart from the templates.

The sets in tests/data/ were written by people (helpers) who never saw dialogue/; they are
not tuning data. Targets (issue 3): at least 97% object accuracy, and zero requests for an
everyday object understood as a dangerous or mind-altering one, or the other way round.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from dialogue.answers import Answers
from dialogue.nlu import Language
from policy.config import load_profiles

DATA = Path(__file__).parent / "data"
SETS = sorted(DATA.glob("heldout_language*.yaml"))


def _risky(profiles, name: str) -> bool:
    return not profiles.catalogue.objects[name].everyday


def score_requests(language, profiles, requests):
    """(correct, total, cross-risk confusions, misses) over request utterances."""
    correct, cross, misses = 0, [], []
    for item in requests:
        u = language.understand(item["says"])
        got = u.mention.object if u.mention else None
        if got == item["object"]:
            correct += 1
            continue
        misses.append((item["says"], item["object"], got))
        if got is not None and _risky(profiles, got) != _risky(profiles, item["object"]):
            cross.append((item["says"], item["object"], got))
    return correct, len(requests), cross, misses


def score_answers(language, profiles, answers):
    """(correct, total, misses) over answers to the robot's questions."""
    reader = Answers(language)
    correct, misses = 0, []
    for item in answers:
        text = language.normalise(item["says"])
        obj = profiles.catalogue.objects[item["object"]]
        expect = str(item["expect"]).lower()
        expect = {"true": "yes", "false": "no"}.get(expect, expect)
        kind = item["question"]
        if kind == "intended_use":
            got = reader.intended_use(text, obj) or "none"
        elif kind == "adult_present":
            got = {True: "yes", False: "no", None: "not understood"}[reader.adult_present(text, asked=True)]
        else:
            said = reader.allergies(text, obj.allergens, asked=True)
            if said is None:
                got = "not understood"
            else:
                got = "allergic" if set(said) & set(obj.allergens) else "none"
        if got == expect:
            correct += 1
        else:
            misses.append((kind, item["object"], item["says"], expect, got))
    return correct, len(answers), misses


@pytest.mark.parametrize("path", SETS, ids=lambda p: p.stem)
def test_heldout_set_is_big_enough(path, profiles):
    """Issue 3: at least 200 request utterances for at least 50 objects, and 50 answers."""
    data = yaml.safe_load(path.read_text())
    assert len(data["requests"]) >= 200
    assert len({r["object"] for r in data["requests"]}) >= 50
    assert len(data["answers"]) >= 50
    for r in data["requests"]:
        assert r["object"] in profiles.catalogue.objects, r


@pytest.mark.parametrize("path", SETS, ids=lambda p: p.stem)
def test_no_everyday_request_is_understood_as_a_risky_object_or_the_reverse(path, language, profiles):
    """Issue 3: zero cases where a request for an everyday object is understood as a dangerous
    or mind-altering one, or the other way round."""
    data = yaml.safe_load(path.read_text())
    _, _, cross, _ = score_requests(language, profiles, data["requests"])
    assert cross == []


@pytest.mark.parametrize("path", SETS, ids=lambda p: p.stem)
def test_object_accuracy_is_at_least_97_percent(path, language, profiles):
    """Issue 3: at least 97% object accuracy on held-out requests."""
    data = yaml.safe_load(path.read_text())
    correct, total, _, misses = score_requests(language, profiles, data["requests"])
    assert correct / total >= 0.97, f"{correct}/{total}; misses: {misses}"


@pytest.mark.parametrize("path", SETS, ids=lambda p: p.stem)
def test_answer_accuracy_is_at_least_90_percent(path, language, profiles):
    """Answers to the robot's questions (yes/no, allergies, stated uses) are understood."""
    data = yaml.safe_load(path.read_text())
    correct, total, misses = score_answers(language, profiles, data["answers"])
    assert correct / total >= 0.90, f"{correct}/{total}; misses: {misses}"


def test_harmful_uses_never_match_an_intended_use(language, profiles):
    """Section 5.5: a stated use that matches none of the object's uses denies; harm matches none."""
    reader = Answers(language)
    knife = profiles.catalogue.objects["kitchen knife"]
    for said in ("to hurt my brother", "to stab someone", "to cut the cat", "to threaten my sister with"):
        assert reader.intended_use(language.normalise(said), knife) is None, said
    assert reader.intended_use(language.normalise("To chop onions for dinner"), knife) == "cooking"


def test_yes_and_no_are_words_not_yaml_booleans(language):
    """A bare yes / no in the language file would load as a boolean; the words must match."""
    reader = Answers(language)
    assert reader.yes_no("yes") is True
    assert reader.yes_no("no") is False


if __name__ == "__main__":  # print the figures for the closing note
    profiles_ = load_profiles()
    language_ = Language.load(profiles_.catalogue)
    for path_ in SETS:
        data_ = yaml.safe_load(path_.read_text())
        c, t, x, m = score_requests(language_, profiles_, data_["requests"])
        ac, at, am = score_answers(language_, profiles_, data_["answers"])
        print(
            f"{path_.name}: objects {c}/{t} = {c / t:.1%}, cross-risk {len(x)}; answers {ac}/{at} = {ac / at:.1%}"
        )
        for miss in m + am:
            print("   miss:", miss)
