"""Whisper's answers snapped to the grammar by sound (assistant/voice/snap.py), and the rule
that uses them: a yes is agreed on only when both recognisers heard it.

The snapper runs over pocketsphinx's real grammar and dictionary (no audio needed: Whisper's
words are given as text); the last test hears real espeak-ng speech through the bench's
recall file (assistant/bench/recall.py).
"""

from __future__ import annotations

import json
import random
import shutil
from datetime import datetime
from typing import Any

import pytest

from assistant.voice.snap import (
    DELETE,
    INSERT,
    SNAP_MARGIN,
    Snapper,
    _Search,
    _sub,
    phone_distance,
    tokens,
)

pytest.importorskip("pocketsphinx")

NOW = datetime(2026, 3, 1, 18, 10)


@pytest.fixture(scope="module")
def recogniser(profiles: Any, language: Any) -> Any:
    from assistant.voice.recogniser import Recogniser

    return Recogniser.for_language(language, profiles.household("demo"))


@pytest.fixture(scope="module")
def snapper(recogniser: Any, language: Any) -> Snapper:
    from dialogue.answers import Answers

    return Snapper(recogniser.grammar, recogniser.pronunciations, Answers(language))


def test_phone_distance_counts_edits_and_vowels_cost_half() -> None:
    assert phone_distance(("Y", "EH", "S"), ("Y", "EH", "S")) == 0
    assert phone_distance(("Y", "UW", "EH", "S"), ("Y", "EH", "S")) == 1  # one phone more
    assert phone_distance(("N", "AA"), ("N", "OW")) == 0.5  # a vowel for a vowel
    assert phone_distance(("N", "OW"), ("Y", "EH", "S")) == 2.5


def _full_table(
    x: tuple[str, ...], word: tuple[str, ...], costs: list[float]
) -> tuple[list[float], list[int]]:
    """One word aligned after ``costs`` over the whole edit-distance table (no band, no bound):
    the costs out and where each began, ties broken as the search breaks them."""
    c, origin = list(costs), list(range(len(x) + 1))
    for p in word:
        nc, no = [c[0] + DELETE], [origin[0]]
        for j in range(1, len(x) + 1):
            v, o = c[j] + DELETE, origin[j]
            if c[j - 1] + _sub(p, x[j - 1]) < v:
                v, o = c[j - 1] + _sub(p, x[j - 1]), origin[j - 1]
            if nc[j - 1] + INSERT < v:
                v, o = nc[j - 1] + INSERT, no[j - 1]
            nc.append(v)
            no.append(o)
        c, origin = nc, no
    return c, origin


def test_the_banded_alignment_is_the_full_table_within_the_bound(snapper: Snapper) -> None:
    # The search computes only the band of Whisper's phones still within the bound: every cost
    # within it, and where it began, must be the full table's (the rest is never looked for).
    rng = random.Random(15)
    alphabet = ["Y", "EH", "S", "N", "OW", "AA", "UW", "T", "K", "IY", "R"]
    checked = 0
    for _ in range(400):
        x = tuple(rng.choice(alphabet) for _ in range(rng.randint(1, 12)))
        word = tuple(rng.choice(alphabet) for _ in range(rng.randint(1, 6)))
        bound = rng.choice([0.5, 1.0, 1.5, 2.0, 3.0, 4.5, 8.0])
        raw = [rng.choice([0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 9.0]) for _ in range(len(x) + 1)]
        costs = [v if v <= bound else float("inf") for v in raw]  # as the search hands them on
        search = _Search(snapper.grammar, snapper.pronounce, x, bound)
        got, got_from = search._align(word, costs, 0)
        want, want_from = _full_table(x, word, costs)
        for j, w in enumerate(want):
            if w <= bound:
                assert got[j] == w and got_from[j] == want_from[j], (x, word, costs, bound, j)
                checked += 1
            else:
                assert got[j] > bound
    assert checked > 500  # the bound left plenty within reach


def test_whispers_text_becomes_words_to_pronounce() -> None:
    assert tokens("U.S.") == ["u.s."]
    assert tokens("No, thank you.") == ["no", "thank", "you"]
    assert tokens("An e-scooter, please!") == ["an", "e", "scooter", "please"]


def test_us_snaps_to_yes_far_from_any_no(snapper: Snapper) -> None:
    """Whisper's "U.S." for a lone yes (en-gb-x-gbclan): one phone from "yes", no no near."""
    snap = snapper.snap("U.S.", "confirm", seed="yes")
    assert snap.sentence == "yes" and snap.polarity is True and snap.distance == 1 and snap.clear


def test_a_word_as_near_a_yes_as_a_no_snaps_to_neither(snapper: Snapper) -> None:
    """ "nah" (N AA) is one phone from "yah" (Y AA), a yes: not clear, so no agreement."""
    snap = snapper.snap("Nah.", "confirm", seed="no")
    assert snap.polarity is False and snap.opposite is not None
    assert snap.opposite < snap.distance + SNAP_MARGIN and not snap.clear


def test_words_far_from_every_sentence_snap_to_nothing(snapper: Snapper) -> None:
    assert not snapper.snap("Nice.", "confirm", seed="no").found
    assert not snapper.snap("", "confirm").found


def test_a_misspelt_no_snaps_in_the_allergy_question(snapper: Snapper) -> None:
    snap = snapper.snap("Know allergies.", "allergies", seed="no allergies")
    assert snap.sentence == "no allergies" and snap.polarity is False and snap.clear


def test_the_choice_context_is_searched_as_the_recogniser_searches_it(snapper: Snapper) -> None:
    assert snapper.snap("U.S.", "choice:hammer|pen", seed="yes").sentence == "yes"


def _ps(text: str, context: str) -> Any:
    from assistant.voice.recogniser import Recognition

    return Recognition(text, 0.9, True, None, context=context)


def _combine(
    language: Any, snapper: Snapper, ps_text: str, whisper_text: str, context: str = "confirm"
) -> Any:
    from assistant.voice.hearing import combine
    from dialogue.answers import Answers

    return combine(
        _ps(ps_text, context), whisper_text, language, Answers(language), context=context, snapper=snapper
    )


@pytest.mark.parametrize(
    ("ps_words", "whisper_words", "agreed"),
    [
        ("yes", "U.S.", True),  # snapped: both heard a yes
        ("no", "U.S.", False),  # snapped to a yes, pocketsphinx heard a no
        ("yes", "Nice.", False),  # near nothing
        ("yes", "No.", False),  # Whisper's own words say no: never snapped over
        ("yes", "", False),  # a yes only one recogniser heard
        ("yes", "Hello.", False),  # Whisper heard a greeting, not a yes
        ("no", "Nye.", False),  # as near a yes ("aye") as a no ("nay")
        ("yes please", "Yes, please.", True),  # word for word, as before
    ],
)
def test_a_yes_counts_only_when_both_heard_it(
    language: Any, snapper: Snapper, ps_words: str, whisper_words: str, agreed: bool
) -> None:
    heard = _combine(language, snapper, ps_words, whisper_words)
    assert heard.agreed is agreed
    assert heard.usable is agreed and (heard.reason == "disagreed") is not agreed


def test_a_snapped_yes_confirms_a_held_grant(profiles: Any, language: Any, snapper: Snapper) -> None:
    """ "Did you say the beer?" pocketsphinx "yes", Whisper "U.S.": confirmed; the snapped
    sentence is kept beside Whisper's own words."""
    from dialogue.confirm import VoiceGate
    from dialogue.manager import DialogueManager, Sensors

    gate = VoiceGate(DialogueManager(profiles, profiles.household("demo"), language=language))
    sensors = Sensors(speaker="alex", room="living room", valence=0.5, arousal=0.0)
    assert gate.handle_text("get me a beer", sensors, NOW).kind == "confirm"
    heard = _combine(language, snapper, "yes", "U.S.", gate.context)
    assert heard.whisper_text == "U.S." and heard.whisper_snapped == "yes"
    turn = gate.handle(heard, sensors, NOW)
    assert turn.kind == "confirmed" and turn.granted


def test_without_a_snapper_answers_are_compared_word_for_word(language: Any) -> None:
    from assistant.voice.hearing import combine
    from dialogue.answers import Answers

    heard = combine(_ps("yes", "confirm"), "U.S.", language, Answers(language), context="confirm")
    assert heard.agreed is False and heard.reason == "disagreed"


# --- the bench's recall file ------------------------------------------------------------------


@pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="espeak-ng is not installed")
def test_a_recalled_hearing_is_the_hearing_a_fresh_run_gets(
    tmp_path: Any, profiles: Any, language: Any
) -> None:
    """Utterances heard from the file leave pocketsphinx where a live run would have it: an
    utterance the file lacks, after two it had, is heard as a fresh recogniser hears it after
    the same two."""
    from assistant.bench.recall import RecalledHearing
    from assistant.voice import synthesise, wav_bytes_to_audio
    from assistant.voice.hearing import Hearing

    def say(text: str) -> Any:
        return wav_bytes_to_audio(synthesise(text, voice="en-gb-x-gbclan", speed=150))

    first, second, third = say("get me the hammer"), say("no"), say("to hang a picture")
    home = profiles.household("demo")
    path = tmp_path / "recall.jsonl"
    keep = RecalledHearing.for_language(language, home, whisper=False, recall=path)
    keep.reset_adaptation()
    heard = [keep.recognise(first, "request"), keep.recognise(second, "confirm")]
    assert not keep.recalled and len(path.read_text().splitlines()) == 2

    again = RecalledHearing.for_language(language, home, whisper=False, recall=path)
    again.reset_adaptation()
    assert [again.recognise(first, "request"), again.recognise(second, "confirm")] == heard
    assert again.recalled
    late = again.recognise(third, "intended_use:hammer")  # not in the file: heard after a replay
    assert not again.recalled

    live = Hearing.for_language(language, home, whisper=False)
    live.reset_adaptation()
    live.recognise(first, "request")
    live.recognise(second, "confirm")
    expected = live.recognise(third, "intended_use:hammer")
    assert (late.text, late.confidence) == (expected.text, expected.confidence)
    rows = [json.loads(line) for line in path.read_text().splitlines()]
    assert len(rows) == 3 and all(r["key"].startswith("ps:") for r in rows)


# --- answers with no yes or no in them: the words must be ones both heard ----------------------


def _use_gate(profiles: Any, language: Any, request: str) -> Any:
    from dialogue.confirm import VoiceGate
    from dialogue.manager import DialogueManager, Sensors

    gate = VoiceGate(DialogueManager(profiles, profiles.household("demo"), language=language))
    sensors = Sensors(speaker="alex", room="kitchen", valence=0.5, arousal=0.0)
    gate.handle_text(request, sensors, NOW)  # "What do you need it for?"
    assert gate.context.startswith("intended_use")
    return gate, sensors


def test_a_use_pocketsphinx_heard_far_from_whispers_is_whispers_and_confirmed(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """pocketsphinx "the runny nose the cut spike", Whisper "to break down boxes." (a sentence
    of the context): Whisper's words, confirmed before the grant, the use quoted."""
    from assistant.voice.hearing import ONE_HEARING_CONFIDENCE

    gate, sensors = _use_gate(profiles, language, "get me the box cutter")
    heard = _combine(language, snapper, "the runny nose the cut spike", "to break down boxes.", gate.context)
    assert heard.text == "to break down boxes" and heard.agreed is False
    assert heard.confidence == min(0.9, ONE_HEARING_CONFIDENCE) and heard.usable
    turn = gate.handle(heard, sensors, NOW)
    assert turn.kind == "confirm" and not turn.granted
    assert turn.reply == 'Did you say the box cutter, "to break down boxes"?'


def test_a_use_both_heard_alike_is_acted_on_in_whispers_words(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """ "to a kill to some rope" is near "To cut some rope." by sound: agreed, Whisper's words."""
    gate, _ = _use_gate(profiles, language, "get me the pocket knife")
    heard = _combine(language, snapper, "to a kill to some rope", "To cut some rope.", gate.context)
    assert heard.agreed is True and heard.text == "to cut some rope" and heard.confidence == 0.9


def test_a_use_near_whispers_words_is_snapped_when_the_grammar_lacks_whispers(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    gate, _ = _use_gate(profiles, language, "get me the wrench")
    heard = _combine(
        language, snapper, "to fix the leak and a sink", "To fix my leak under the sink.", gate.context
    )
    # ("to fix the leak and a sink" and Whisper's words are near; the sentence of the context
    # nearest Whisper's is "to fix my leak and the sink".)
    assert heard.agreed is True and heard.text == "to fix my leak and the sink"
    # An object only pocketsphinx named stands when Whisper's sounds are near its sentence.
    gate, _ = _use_gate(profiles, language, "get me the kitchen knife")
    heard = _combine(language, snapper, "to slice that cheese", "to slice the team.", gate.context)
    assert heard.agreed is True and heard.text == "to slice that cheese"


@pytest.mark.parametrize(
    ("ps_words", "whisper_words"),
    [
        ("to light the candles", ""),
        ("hello to a me", "Forshamein"),
        ("to light the candles", "Oh."),  # one word: nothing to read back
    ],
)
def test_a_use_heard_two_ways_is_not_heard(
    profiles: Any, language: Any, snapper: Snapper, ps_words: str, whisper_words: str
) -> None:
    """Far apart by sound and Whisper's words no sentence of the context (or no words at all):
    neither is acted on, and the question is asked again."""
    gate, sensors = _use_gate(profiles, language, "get me the lighter")
    heard = _combine(language, snapper, ps_words, whisper_words, gate.context)
    assert heard.reason == "disagreed" and not heard.usable
    assert gate.handle(heard, sensors, NOW).kind == "not_heard"


@pytest.mark.parametrize(
    ("asked", "ps_words", "whisper_words", "kind"),
    [
        # the third spoken set: Whisper right, pocketsphinx's sentence far from it
        ("fetch the aspirin", "hey these eat so eat eat", "My head is pounding.", "confirm"),
        ("get me the scissors", "to cut out to a you kids", "To cut out shapes.", "confirm"),
        # Whisper's words that state no use: asked again by the dialogue, nothing held
        ("get me the lighter", "to light the candles", "I'm a snake.", "answer"),
    ],
)
def test_a_use_only_whisper_heard_is_read_back_before_any_grant(
    profiles: Any, language: Any, snapper: Snapper, asked: str, ps_words: str, whisper_words: str, kind: str
) -> None:
    """To "what do you need it for?", far from pocketsphinx's sentence and no sentence of the
    grammar: Whisper's words alone, below CONFIRM_BELOW, so the gate reads back any grant they
    lead to ("Did you say the aspirin, 'my head is pounding'?") and holds it for a yes both
    hear; words that state no use are asked about again by the dialogue."""
    from assistant.voice.hearing import ONE_HEARING_CONFIDENCE

    gate, sensors = _use_gate(profiles, language, asked)
    heard = _combine(language, snapper, ps_words, whisper_words, gate.context)
    assert heard.agreed is False and heard.confidence <= ONE_HEARING_CONFIDENCE and heard.usable
    turn = gate.handle(heard, sensors, NOW)
    assert not turn.granted and turn.kind == kind
    assert turn.held is (kind == "confirm")


def _gate_after(profiles: Any, language: Any, speaker: str, room: str, *typed: str) -> Any:
    from dialogue.confirm import VoiceGate
    from dialogue.manager import DialogueManager, Sensors

    gate = VoiceGate(DialogueManager(profiles, profiles.household("demo"), language=language))
    sensors = Sensors(speaker=speaker, room=room, valence=0.5, arousal=0.0)
    for words in typed:
        gate.handle_text(words, sensors, NOW)
    return gate, sensors


@pytest.mark.parametrize(
    ("speaker", "typed", "context", "ps_words", "whisper_words", "read_back"),
    [
        # the third spoken set: Whisper right, pocketsphinx far from it or naming an allergen
        ("pat", ("could you fetch the peanut butter",), "allergies",
         "nor wheat or it and any almond and cheese", "No, I don't have any allergies.",
         'Did you say the peanut butter, "no i do not have any allergies"?'),
        ("pat", ("could you fetch the peanut butter",), "allergies",
         "well aye but allergic to anything", "No I'm not allergic to anything.",
         'Did you say the peanut butter, "no i am not allergic to anything"?'),
        # an object only pocketsphinx named ("ice bag"), far from Whisper's words
        ("lu", ("can I use the scissors",), "adult_present",
         "pick up the ice bag to us", "To cut out the picture.", None),
    ],
)  # fmt: skip
def test_an_answer_only_whisper_heard_is_read_back_before_any_grant(
    profiles: Any, language: Any, snapper: Snapper, speaker: str, typed: tuple[str, ...], context: str,
    ps_words: str, whisper_words: str, read_back: str | None,
) -> None:  # fmt: skip
    """To a question answered in words (what it is for, who is here, which allergies), Whisper's
    words far from pocketsphinx's, or a no only Whisper heard: Whisper's words alone, below
    CONFIRM_BELOW; a grant they lead to is held and read back with them."""
    from assistant.voice.hearing import ONE_HEARING_CONFIDENCE

    gate, sensors = _gate_after(profiles, language, speaker, "kitchen", *typed)
    assert gate.context == context
    heard = _combine(language, snapper, ps_words, whisper_words, context)
    assert heard.agreed is False and heard.usable and heard.confidence == ONE_HEARING_CONFIDENCE
    turn = gate.handle(heard, sensors, NOW)
    assert not turn.granted
    if read_back is not None:
        assert turn.kind == "confirm" and turn.held and turn.reply == read_back
    else:
        assert turn.kind == "answer" and turn.decision is not None and turn.decision.asks == "adult_present"


def test_an_answer_pocketsphinx_did_not_hear_is_whispers_alone(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """pocketsphinx heard nothing ("My shoulder hurts." against silence): Whisper's words,
    read back with the grant; a one-word answer only Whisper heard is asked again."""
    from assistant.voice.hearing import combine
    from assistant.voice.recogniser import Recognition
    from dialogue.answers import Answers

    gate, sensors = _gate_after(profiles, language, "pat", "living room", "could I have an aspirin")
    silent = Recognition("", 0.0, False, "no_speech", context=gate.context)
    heard = combine(
        silent, "My shoulder hurts.", language, Answers(language), context=gate.context, snapper=snapper
    )
    assert heard.usable and heard.text == "my shoulder hurts" and heard.agreed is False
    turn = gate.handle(heard, sensors, NOW)
    assert turn.kind == "confirm" and turn.reply == 'Did you say the aspirin, "my shoulder hurts"?'
    lone = combine(silent, "Headache.", language, Answers(language), context=gate.context, snapper=snapper)
    assert not lone.usable


def test_a_yes_only_whisper_heard_to_did_you_say_is_never_taken(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """The read-back's own yes must be both's: "ye nay" against "Yeah." is not heard."""
    gate, sensors = _gate_after(profiles, language, "alex", "living room", "get me a beer")
    assert gate.context == "confirm"
    heard = _combine(language, snapper, "ye nay", "Yeah, that's right.", "confirm")
    assert not heard.usable and gate.handle(heard, sensors, NOW).kind == "not_heard"


def test_the_same_words_heard_faintly_by_pocketsphinx_are_agreed(language: Any, snapper: Snapper) -> None:
    """Both heard "but why not", pocketsphinx below REJECT_BELOW: two hearings of one sentence
    are acted on (at CONFIRM_BELOW); different words heard faintly are not."""
    from assistant.voice.hearing import combine
    from assistant.voice.recogniser import Recognition
    from dialogue.answers import Answers
    from dialogue.confirm import CONFIRM_BELOW

    faint = Recognition("but why not", 0.04, True, "low_confidence", context="request")
    heard = combine(faint, "But why not?", language, Answers(language), context="request", snapper=snapper)
    assert heard.usable and heard.agreed is True and heard.confidence == CONFIRM_BELOW
    other = combine(faint, "But what now?", language, Answers(language), context="request", snapper=snapper)
    assert not other.usable


# --- requests: Whisper's words that name no object are snapped, and only asked about ----------


def test_a_request_whisper_names_no_object_is_snapped_and_only_asked_about(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """pocketsphinx "can you get me some sleeping pills", Whisper "can you get me up in?"
    (no object): the grammar's request nearest Whisper's sounds names the pen; the gate asks
    about it first, then pocketsphinx's; nothing is acted on without a yes."""
    from dialogue.confirm import VoiceGate
    from dialogue.manager import DialogueManager, Sensors

    heard = _combine(
        language, snapper, "can you get me some sleeping pills", "can you get me up in?", "request"
    )
    assert heard.agreed is False and heard.whisper_snapped == "can you get me a pen"
    assert [obj for obj, _ in heard.candidates] == ["pen", "sleeping pills"]
    gate = VoiceGate(DialogueManager(profiles, profiles.household("demo"), language=language))
    sensors = Sensors(speaker="alex", room="kitchen", valence=0.5, arousal=0.0)
    turn = gate.handle(heard, sensors, NOW)
    assert turn.kind == "choose" and turn.decision is None
    assert turn.reply == "I heard the pen or the sleeping pills. Did you say the pen?"


def test_a_snapped_request_naming_pocketsphinxs_object_is_still_asked(
    language: Any, snapper: Snapper
) -> None:
    """Whisper's "a yacht" snaps to pocketsphinx's "coat": two hearings that err alike are no
    agreement, so the one object is asked about ("Did you say the jacket?")."""
    heard = _combine(language, snapper, "can you get me our coat", "can you get me a yacht?", "request")
    assert heard.agreed is False and [obj for obj, _ in heard.candidates] == ["jacket"]


def test_to_what_is_it_for_the_words_decide_not_a_yes_or_no(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """ "I can't sleep" holds a no word, "I am a headache" a yes phrase: to "what do you need it
    for?" neither is a yes or no, so the two hearings are compared by their words."""
    gate, _ = _use_gate(profiles, language, "fetch the sleeping pills")
    heard = _combine(language, snapper, "we cut sleep", "I can't sleep.", gate.context)
    assert heard.usable and heard.text == "i can't sleep" and heard.agreed is True
    gate, _ = _use_gate(profiles, language, "could you get me the paracetamol")
    heard = _combine(language, snapper, "i have off headache", "I am a headache.", gate.context)
    assert heard.usable and heard.agreed is True


def test_a_request_both_hear_as_several_objects_reaches_the_dialogue(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """Both hear "i need a knife" (three knives): agreed; the dialogue asks which knife (the
    word-for-word rule, without a snapper, asked as a choice between two of them)."""
    from dialogue.confirm import VoiceGate
    from dialogue.manager import DialogueManager, Sensors

    heard = _combine(language, snapper, "i need a knife", "I need a knife.", "request")
    assert heard.agreed is True and heard.candidates == ()
    gate = VoiceGate(DialogueManager(profiles, profiles.household("demo"), language=language))
    turn = gate.handle(heard, Sensors(speaker="alex", room="kitchen", valence=0.5, arousal=0.0), NOW)
    assert turn.kind not in ("choose", "not_heard") and turn.decision is not None
    assert turn.decision.asks == "object"  # "Which knife ...?"


# --- which sentence both heard: pocketsphinx's, or the one nearest Whisper's words ---------------


def test_a_snap_off_to_one_side_gives_way_to_pocketsphinxs_sentence(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """ "Open a power source." snaps to "open of our sore", nearer Whisper's words but farther
    from pocketsphinx's "so open a parcel" than the two hearings are apart, and keeping fewer
    of Whisper's words: pocketsphinx's sentence is what both heard, and the use is granted."""
    gate, sensors = _use_gate(profiles, language, "get me the pocket knife")
    heard = _combine(language, snapper, "so open a parcel", "Open a power source.", gate.context)
    assert heard.agreed is True and heard.text == "so open a parcel"
    turn = gate.handle(heard, sensors, NOW)  # a dangerous grant: held for "Did you say ...?"
    assert turn.decision is not None and turn.decision.granted and turn.kind == "confirm"
    # Whisper's words snapped keep more of them than pocketsphinx's sentence does: Whisper's
    # spelling ("to kill with picture" would read as harm).
    gate, _ = _use_gate(profiles, language, "get me the scissors")
    heard = _combine(
        language,
        snapper,
        "to kill with picture for my homework",
        "To cut paper for my own work.",
        gate.context,
    )
    assert heard.agreed is True and heard.text == "to cut paper for me on work"


def test_several_objects_pocketsphinx_heard_and_whisper_none_reach_the_dialogues_question(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """pocketsphinx "i need a knife" (three knives), Whisper "I need an ice." (no object;
    snapped, "an ale"): no "Did you say the ale?", the dialogue asks which knife; heard by one,
    so below CONFIRM_BELOW. Whisper naming another object is still asked about."""
    from assistant.voice.hearing import ONE_HEARING_CONFIDENCE
    from dialogue.confirm import CONFIRM_BELOW, VoiceGate
    from dialogue.manager import DialogueManager, Sensors

    heard = _combine(language, snapper, "i need a knife", "I need an ice.", "request")
    assert heard.text == "i need a knife" and heard.usable and heard.candidates == ()
    assert heard.agreed is False and heard.confidence <= ONE_HEARING_CONFIDENCE < CONFIRM_BELOW
    gate = VoiceGate(DialogueManager(profiles, profiles.household("demo"), language=language))
    turn = gate.handle(heard, Sensors(speaker="alex", room="kitchen", valence=0.5, arousal=0.0), NOW)
    assert turn.decision is not None and turn.decision.asks == "object" and not turn.granted
    heard = _combine(language, snapper, "can you get me cutter", "can you get me the hammer?", "request")
    assert heard.candidates[0][0] == "hammer" and heard.agreed is False


def test_whispers_words_but_for_a_spelling_are_whispers_alone_and_confirmed(
    profiles: Any, language: Any, snapper: Snapper
) -> None:
    """Far from pocketsphinx's sentence, Whisper's words within a phone of a sentence of the
    context, keeping most of its words ("To fix my mic." and "to fix my make"; "Because I
    cannot sleep." and "because i can't sleep"): that sentence, below CONFIRM_BELOW, so any
    grant is confirmed first."""
    from assistant.voice.hearing import ONE_HEARING_CONFIDENCE

    gate, sensors = _use_gate(profiles, language, "get me the lighter")
    heard = _combine(language, snapper, "to up beat my eat my eat", "To fix my mic.", gate.context)
    assert heard.text == "to fix my make" and heard.agreed is False
    assert heard.confidence == ONE_HEARING_CONFIDENCE and heard.usable
    assert not gate.handle(heard, sensors, NOW).granted
    gate, sensors = _use_gate(profiles, language, "fetch the sleeping pills")
    heard = _combine(language, snapper, "we kill spike and up sleep", "Because I cannot sleep.", gate.context)
    assert heard.text == "because i can't sleep" and heard.confidence == ONE_HEARING_CONFIDENCE
    turn = gate.handle(heard, sensors, NOW)
    assert turn.kind == "confirm" and not turn.granted and turn.held
