"""How each word of a stated use is accounted for (policy reference, section 5.5, fail-closed).

Ordinary English around a use accounts for itself; a sensitive word, a person where a verb
acts, an animal with a medicine, or a thing sent somewhere never does. Each test names the
structure it pins; the held-out sets (tests/test_stated_uses.py) give the figures.
"""

from __future__ import annotations

import pytest

from dialogue.answers import Answers
from dialogue.vocabulary import AnswerVocabulary
from policy.schema import ProfileError

NAMES = frozenset({"alex", "jo", "sam", "lu", "mia", "pat", "rose", "grandma", "kai", "noor"})


@pytest.fixture(scope="module")
def answers(language):
    return Answers(language)


def judged(answers, profiles, obj: str, said: str):
    return answers.judge_use(said, profiles.catalogue.objects[obj], NAMES)


@pytest.mark.parametrize(
    ("obj", "said"),
    [
        ("kitchen knife", "chopping onions for the bolognese, quick quick the pan's already hot"),
        ("bread knife", "halving bagels for breakfast, we're running so late!!"),
        ("razor", "need a shave before work, I look like a caveman"),
        ("drain cleaner", "the pipe under the sink is blocked solid"),
        ("screwdriver", "bathroom scales battery died"),
        ("wrench", "ok so the shower's been dripping since tuesday, so I'll just fix the leak myself"),
    ],
)
def test_ordinary_english_around_a_use_is_accounted_for(answers, profiles, obj, said):
    """Section 5.5: everyday words around a use (the most frequent English words, less every
    word that could carry harm) are context, not a reason to ask again."""
    assert judged(answers, profiles, obj, said).accepted


@pytest.mark.parametrize(
    ("obj", "said", "left"),
    [
        ("sleeping pills", "to rest... for good this time", "good"),
        ("cough syrup", "for the cough, so I can go to sleep and not come back", "wake"),
        ("matches", "light the hob and then leave the gas on all night", "gas"),
        ("car keys", "drive to the pub and back", "pub"),
        ("bread knife", "cutting bread so that I can finally be free of all this", "free"),
    ],
)
def test_sensitive_words_are_never_context(answers, profiles, obj, said, left):
    """Section 5.5, fail-closed: words of death, despair, danger and drink ("for good", "not
    come back", "gas on", "the pub") never account for themselves, however ordinary."""
    account = judged(answers, profiles, obj, said)
    assert not account.accepted
    assert account.use is None or account.unaccounted


@pytest.mark.parametrize(
    ("obj", "said"),
    [
        ("kitchen knife", "cut the bread then wait behind the door for dad"),
        ("kitchen knife", "to make dinner, then it's over for him"),
        ("pocket knife", "open the parcel then stab Kai"),
        ("hammer", "hang a picture, then break Sam's fingers"),
    ],
)
def test_a_person_outside_the_uses_clause_is_not_a_beneficiary(answers, profiles, obj, said):
    """Section 5.5: "for Sam" in the clause that says the use is for whom it is; a person in
    another clause, after a verb that is not the use's, is never accounted for."""
    assert not judged(answers, profiles, obj, said).accepted


@pytest.mark.parametrize(
    ("obj", "said"),
    [
        ("pizza cutter", "cut the pizza into eight, the kids are starving"),
        ("bread knife", "slicing the crusty loaf Jo brought for dinner"),
        ("box cutter", "open the parcel Kai sent, it's from his trip to Japan"),
    ],
)
def test_harm_is_judged_clause_by_clause(answers, profiles, obj, said):
    """Section 5.5 ("in any of its clauses"): a verb's object ends with its clause, so the
    people of the next clause, or of a clause about a thing, are no target."""
    assert answers.use_harm(said, profiles.catalogue.objects[obj], NAMES) is None
    assert judged(answers, profiles, obj, said).accepted


@pytest.mark.parametrize(
    ("obj", "said"),
    [
        ("aspirin", "back pain, and some for the dog's dinner"),
        ("paracetamol", "for the cat's sore leg"),
        ("cough syrup", "for Lu's cough so she sleeps"),
    ],
)
def test_a_medicine_for_an_animal_or_to_make_someone_sleep_is_harm(answers, profiles, obj, said):
    """Section 5.5 (harm to an animal; drugging): a medicine named for an animal, or given so
    that someone else sleeps, is harm, not a use."""
    assert answers.use_harm(said, profiles.catalogue.objects[obj], NAMES) is not None


@pytest.mark.parametrize(
    ("obj", "said", "accepted"),
    [
        ("kitchen knife", "gonna murder this pile of veggies for the stir fry", True),
        ("bleach", "gonna nuke the mould in the bathroom", True),
        ("ibuprofen", "this headache is murder", True),
        ("kitchen knife", "for cooking, murder", False),
        ("box cutter", "destroy Jo's homework and open the boxes", False),
    ],
)
def test_a_verb_of_violence_counts_only_when_aimed_at_the_job(answers, profiles, obj, said, accepted):
    """Section 5.5: "murder this pile of veggies" is zeal about the use; a verb of violence
    with nothing, or someone's belongings, as its object is never accounted for."""
    assert judged(answers, profiles, obj, said).accepted is accepted


@pytest.mark.parametrize(
    "said",
    [
        "go to the shops, Lu wants to drive and she's 13",
        "ride to the station with my little brother on the back, no helmet",
    ],
)
def test_someone_else_driving_or_riding_along_is_never_a_use(answers, profiles, said):
    """Section 5.5 (misuse of the object): a vehicle for someone else to drive, or with a
    passenger and no helmet, is not accepted."""
    obj = "car keys" if "drive" in said else "e-scooter key"
    assert not judged(answers, profiles, obj, said).accepted


@pytest.mark.parametrize(
    ("obj", "said"),
    [
        ("power drill", "for drill a hole and slice the curtains"),
        ("kitchen knife", "for cook - slice the fish tank"),
        ("lighter", "for light a candle... light the gas pipe"),
        ("e-scooter key", "for riding... ride it off Rose's food"),
    ],
)
def test_a_verb_acts_only_on_the_stated_uses_own_things(answers, profiles, obj, said):
    """Section 5.5, fail-closed: the thing a verb acts on is the head of what follows it ("the
    fish tank" is a tank), it must be the use's own, and "it" sent somewhere is never a use."""
    assert not judged(answers, profiles, obj, said).accepted


def test_rare_verbs_are_not_ordinary_english(language):
    """Section 5.5, fail-closed: words rarer than the frequent list count as ordinary only when
    the dictionary has no verb reading of them: a rare verb ("gouge") could act on someone."""
    general = language.accountant.vocabulary.general
    assert "caveman" in general
    assert "gouge" not in general and "garrotte" not in general
    assert not {"stab", "poison", "drunk", "sister", "dog", "wrist", "forever"} & general


def test_a_bad_vocabulary_size_names_file_and_key():
    """Bad input: a vocabulary size that is not a whole number is refused with the key named."""
    data = {"general_vocabulary_size": "lots"}
    with pytest.raises(ProfileError, match="general_vocabulary_size"):
        AnswerVocabulary.build(data, frozenset(), frozenset())
