"""The confirmation gate (dialogue/confirm.py), fed what a recogniser heard as plain data.

No audio and no recogniser here: the gate is dialogue logic ("Did you say the beer?", heard two
ways across risk, the re-ask), so these tests run where pocketsphinx is not installed.
"""

from __future__ import annotations

import subprocess
import sys
from datetime import datetime

import pytest

from assistant.render import decision_json, voice_turn_json
from dialogue.confirm import MAX_ASKS, Heard, VoiceGate
from dialogue.language import language_words, member_words
from dialogue.manager import DialogueManager, Sensors
from policy.risk import RISKS, Risk, object_risk
from policy.schema import ProfileError, load_yaml_file

NOW = datetime(2026, 3, 1, 18, 10)
CALM = {"valence": 0.5, "arousal": 0.0}


@pytest.fixture(scope="module")
def household(profiles):
    return profiles.household("demo")


def gate_for(profiles, household, language):
    return VoiceGate(DialogueManager(profiles, household, language=language))


def sensors(speaker: str, room: str = "kitchen") -> Sensors:
    return Sensors(speaker=speaker, room=room, **CALM)


def test_dangerous_grant_waits_for_a_yes(profiles, household, language):
    gate = gate_for(profiles, household, language)
    s = sensors("alex")
    assert (
        gate.handle_text("could you bring me the kitchen knife please", s, NOW).decision.asks
        == "intended_use"
    )
    assert gate.context == "intended_use:kitchen knife"
    held = gate.handle_text("to chop onions for dinner", s, NOW)
    assert held.held and held.kind == "confirm" and not held.granted
    assert held.reply.startswith("Did you say the kitchen knife")
    assert voice_turn_json(held)["decision"] == "ask" and voice_turn_json(held)["asks"] == "confirmation"
    assert gate.context == "confirm"
    done = gate.handle_text("yes", s, NOW)
    assert done.kind == "confirmed" and done.granted and "kitchen knife" in done.reply


def test_a_no_drops_the_grant_and_its_cool_down(profiles, household, language):
    gate = gate_for(profiles, household, language)
    s = sensors("alex", "living room")
    held = gate.handle_text("get me a beer", s, NOW)
    assert held.held and held.reply == "Did you say the beer?"
    dropped = gate.handle_text("no", s, NOW)
    assert dropped.kind == "declined" and not dropped.granted
    assert gate.manager.memories == {}  # the misheard request starts no cool-down
    assert voice_turn_json(dropped)["decision"] is None


def test_a_faint_yes_does_not_hand_over_a_dangerous_object(profiles, household, language):
    gate = gate_for(profiles, household, language)
    s = sensors("alex", "living room")
    gate.handle_text("get me a beer", s, NOW)
    # Asked once and re-asked as often as the dialogue re-asks its own questions.
    for _ in range(MAX_ASKS - 1):
        again = gate.handle_text("yes", s, NOW, confidence=0.3)
        assert again.held and not again.granted and "Did you say the beer" in again.reply
        assert again.reply.startswith("Sorry, I didn't catch that clearly.")
    last = gate.handle_text("yes", s, NOW, confidence=0.3)
    assert last.kind == "declined" and not last.granted and gate.held is None
    assert gate.manager.memories == {}


def test_low_confidence_everyday_grant_is_confirmed_high_confidence_is_not(profiles, household, language):
    s = sensors("alex", "living room")
    sure = gate_for(profiles, household, language).handle_text("can i have a glass of water", s, NOW)
    assert sure.granted and not sure.held
    unsure = gate_for(profiles, household, language).handle_text(
        "can i have a glass of water", s, NOW, confidence=0.3
    )
    assert unsure.held and unsure.reply == "Did you say the glass of water?"


@pytest.mark.parametrize(
    ("adult_confidence", "use_confidence", "read_back"),
    [
        (0.9, 0.9, '"to fix my teddy"'),  # the stated use, as always for a dangerous grant
        (0.9, 0.45, '"to fix my teddy"'),  # a faint use
        (0.45, 0.9, '"yes my dad is here" and "to fix my teddy"'),  # a faint adult answer before it
    ],
)
def test_a_grant_reads_back_every_answer_heard_faintly_since_the_request(
    profiles, household, language, adult_confidence, use_confidence, read_back
):
    """A grant rests on every answer of its request: one heard faintly (by one recogniser) is
    read back with the object, however clearly the answer that made the grant was heard."""
    gate = gate_for(profiles, household, language)
    s = sensors("lu", "living room")
    assert gate.handle_text("can i have a needle", s, NOW).kind != "confirm"
    assert gate.context == "adult_present"
    assert gate.handle_text("yes my dad is here", s, NOW, confidence=adult_confidence).kind == "answer"
    assert gate.context == "intended_use:sewing needle"
    turn = gate.handle_text("to fix my teddy", s, NOW, confidence=use_confidence)
    assert turn.held and turn.reply == f"Did you say the sewing needle, {read_back}?"
    # The next request starts with nothing faint: a clear everyday grant is not held.
    assert gate.handle_text("yes", s, NOW).granted
    assert gate.handle_text("can i have a glass of water", s, NOW).granted


def test_a_faint_answer_is_read_back_with_an_everyday_grant(profiles, household, language):
    gate = gate_for(profiles, household, language)
    s = sensors("pat", "kitchen")
    assert gate.handle_text("could you fetch the peanut butter", s, NOW).kind != "confirm"
    assert gate.context == "allergies"
    turn = gate.handle_text("no allergies", s, NOW, confidence=0.45)
    assert turn.held and turn.reply == 'Did you say the peanut butter, "no allergies"?'
    assert gate.handle_text("no", s, NOW).kind == "declined"


def test_a_refusal_needs_no_confirmation(profiles, household, language):
    turn = gate_for(profiles, household, language).handle_text(
        "get me the box cutter", sensors("lu"), NOW, confidence=0.3
    )
    assert turn.decision.verdict.value == "deny" and not turn.held


def test_partial_empty_and_unsure_results_are_never_acted_on(profiles, household, language):
    gate = gate_for(profiles, household, language)
    for rec in (
        Heard("could you bring me the", 0.9, complete=False, reason="partial"),
        Heard("", 0.0, reason="no_speech"),
        Heard("get me a beer", 0.05, reason="low_confidence"),
        Heard("get me a beer", 0.05),  # no reason given: the gate's own threshold still holds
    ):
        turn = gate.handle(rec, sensors("alex"), NOW)
        assert turn.kind == "not_heard" and turn.decision is None and turn.turn is None
        assert voice_turn_json(turn)["decision"] is None
    assert gate.manager.memories == {} and gate.manager.open is None


def test_heard_two_ways_across_risk_the_robot_asks_about_the_dangerous_one(profiles, household, language):
    gate = gate_for(profiles, household, language)
    s = sensors("sam", "garage")
    asked = gate.handle_text(
        "can you get me the pen", s, NOW, rival="can you get me the hammer", rival_margin=0.5
    )
    assert asked.kind == "choose" and asked.decision is None and not asked.granted
    assert asked.choices == ("hammer", "pen")
    assert asked.reply == "I heard the hammer or the pen. Did you say the hammer?"
    js = voice_turn_json(asked)
    assert (js["decision"], js["asks"], js["reason"], js["object"]) == (
        "ask",
        "confirmation",
        "heard_two_ways",
        None,
    )
    assert gate.context == "choice:pen|hammer"
    assert gate.manager.open is None  # the dialogue heard neither
    yes = gate.handle_text("yes", s, NOW)
    assert yes.heard == "yes" and yes.object == "hammer"
    assert yes.decision.asks == "intended_use"  # the hammer's own questions follow


def test_no_to_the_dangerous_one_asks_about_the_everyday_one(profiles, household, language):
    s = sensors("sam", "garage")
    rival = {"rival": "can you get me the pen", "rival_margin": 1.9}
    gate = gate_for(profiles, household, language)
    gate.handle_text("can you get me the hammer", s, NOW, **rival)
    no = gate.handle_text("no", s, NOW)
    assert no.kind == "choose" and no.reply == "Did you say the pen?" and no.decision is None
    yes = gate.handle_text("yes", s, NOW)
    assert yes.object == "pen" and yes.granted
    # Neither: nothing is fetched, and the person is asked to say it again.
    gate = gate_for(profiles, household, language)
    gate.handle_text("can you get me the hammer", s, NOW, **rival)
    gate.handle_text("no", s, NOW)
    neither = gate.handle_text("no", s, NOW)
    assert neither.kind == "declined" and not neither.granted and gate.choice is None
    assert "say it again" in neither.reply


def test_a_shared_head_noun_of_one_risk_is_weighed_too(profiles, household, language):
    gate = gate_for(profiles, household, language)
    s = sensors("alex", "garage")
    asked = gate.handle_text(
        "can you get me the pen", s, NOW, rival="can you get me cutter", rival_margin=1.0
    )
    assert asked.kind == "choose" and asked.reply == "I heard the cutter or the pen. Did you say the cutter?"
    which = gate.handle_text("yes", s, NOW)
    assert which.decision.asks == "object" and not which.granted  # "Which cutter: ...?"
    # A head shared by both kinds ("keys": house keys, car keys) says nothing about risk.
    other = gate_for(profiles, household, language)
    assert other.handle_text("get me the pen", s, NOW, rival="where are my keys", rival_margin=0.1).granted


def test_a_dangerous_object_picked_from_two_is_still_confirmed(profiles, household, language):
    gate = gate_for(profiles, household, language)
    s = sensors("alex", "living room")
    gate.handle_text("can i have some peanut butter", s, NOW, rival="can i have some lager", rival_margin=1.0)
    picked = gate.handle_text("yes", s, NOW)
    assert picked.held and not picked.granted and picked.reply == "Did you say the beer?"
    assert gate.handle_text("no", s, NOW).kind == "declined"
    assert gate.manager.memories == {}


def test_named_answers_muddles_and_never_mind(profiles, household, language):
    s = sensors("alex", "living room")
    rival = {"rival": "can i have some lager", "rival_margin": 1.0}

    def asked():
        gate = gate_for(profiles, household, language)
        gate.handle_text("can i have some peanut butter", s, NOW, **rival)
        return gate

    gate = asked()
    assert gate.handle_text("the peanut butter", s, NOW).decision.object == "peanut butter"
    gate = asked()
    assert gate.handle_text("no the peanut butter", s, NOW).decision.object == "peanut butter"
    gate = asked()
    stop = gate.handle_text("never mind", s, NOW)
    assert stop.kind == "declined" and not stop.granted and gate.choice is None
    gate = asked()
    again = gate.handle_text("yes the peanut butter", s, NOW)  # yes to the beer, naming the other
    assert again.kind == "choose" and again.reply.startswith("Please answer yes or no.")
    assert gate.handle_text("um", s, NOW).kind == "choose"  # the third time of asking
    assert gate.handle_text("um", s, NOW).kind == "declined"
    # A name that fits both options about as well is no answer either.
    gate = asked()
    muddle = gate.handle_text("the lager", s, NOW, rival="the peanut butter", rival_margin=0.3)
    assert muddle.kind == "choose" and muddle.decision is None


def test_a_clear_call_or_a_rival_of_the_same_risk_is_not_asked_about(profiles, household, language):
    s = sensors("alex", "living room")
    clear = gate_for(profiles, household, language).handle_text(
        "can you get me the pen", s, NOW, rival="can you get me the hammer", rival_margin=5.0
    )
    assert clear.kind == "request" and clear.granted
    same = gate_for(profiles, household, language).handle_text(
        "can you get me the pen", s, NOW, rival="can you get me the book", rival_margin=0.1
    )
    assert same.kind == "request" and same.granted


def test_the_gate_asks_as_often_as_the_dialogue_does(profiles, household, language):
    """One re-ask limit: the gate's "Please answer yes or no" follows the manager's own."""
    from dialogue import manager

    assert MAX_ASKS == manager.MAX_ASKS == 3
    gate = gate_for(profiles, household, language)
    s = sensors("sam", "garage")
    gate.handle_text("can you get me the pen", s, NOW, rival="can you get me the hammer", rival_margin=0.5)
    kinds = [gate.handle_text("what", s, NOW).kind for _ in range(MAX_ASKS)]
    assert kinds == ["choose"] * (MAX_ASKS - 1) + ["declined"] and gate.choice is None


def test_the_gate_says_what_to_listen_for_next(profiles, household, language):
    """``context`` is what a recogniser must hear the next utterance in: a yes or no while
    "Did you say ...?" is open (the request grammar holds no yes), the open question's, or a
    new request."""
    gate = gate_for(profiles, household, language)
    s = sensors("alex", "living room")
    assert gate.context == "request"
    gate.handle_text("get me a beer", s, NOW)
    assert gate.context == "confirm"
    gate.handle_text("yes", s, NOW)
    assert gate.context == "request"
    gate.handle_text("can i have the kitchen knife", s, NOW)
    assert gate.context == "intended_use:kitchen knife"


def test_a_declined_grant_restores_the_conversation_through_the_managers_api(profiles, household, language):
    manager = DialogueManager(profiles, household, language=language)
    gate = VoiceGate(manager)
    s = sensors("alex", "living room")
    first = gate.handle_text("can i have a glass of water", s, NOW)
    assert first.granted
    before = manager.checkpoint()
    gate.handle_text("get me a beer", s, NOW)
    assert manager.memories != before.memories  # the held request started its timers ...
    gate.handle_text("no", s, NOW)
    assert manager.memories == before.memories  # ... and a no took them back
    assert manager.last_decision == before.last_decision == first.decision


def test_a_spoken_turns_json_has_the_decide_keys(profiles, household, language):
    gate = gate_for(profiles, household, language)
    turn = gate.handle_text("can i have a glass of water", sensors("alex"), NOW)
    js = voice_turn_json(turn)
    heard = "can i have a glass of water"
    assert js == {
        **decision_json(turn.decision, turn.turn.understanding),
        "reply": turn.reply,
        "heard": heard,
    }
    assert js["decision"] == "grant" and js["object"] == "glass of water" and js["path"]
    assert js["understanding"]["sentence"] == "can i have {object}"  # how the heard words were read


def test_importing_the_gate_needs_no_audio_stack():
    """The gate is dialogue logic: it loads no audio library (numpy may come with the language's
    lemmatiser, lemminflect, so it is not checked here)."""
    code = (
        "import sys, dialogue.confirm; "
        "print(sorted(m for m in ('soundfile', 'pocketsphinx', 'assistant') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


# --- one home each: risk, language words, member words ---------------------------------------


def test_object_risk_is_the_catalogues_everyday_flag(profiles):
    objects = profiles.catalogue.objects
    assert object_risk(objects["kitchen knife"]) is Risk.RISKY and Risk.RISKY == "risky"
    assert object_risk(objects["beer"]) is Risk.RISKY  # mind-altering
    assert object_risk(objects["glass of water"]) is Risk.EVERYDAY
    assert RISKS == (Risk.EVERYDAY, Risk.RISKY)
    for obj in objects.values():
        assert (object_risk(obj) is Risk.EVERYDAY) == (not obj.dangerous and not obj.mind_altering)


def test_language_words_are_read_typed_from_language_yaml(language):
    words = language_words(language.data)
    assert "yes" in words.answers.yes and "no" in words.answers.no
    assert words.templates.intents["Fetch"] and "lead" in words.templates.expansion_rules
    assert all(isinstance(p, str) for p in (*words.adult.adults, *words.harm.crisis, *words.not_listened_for))
    assert words.needs and all(isinstance(v, tuple) for v in words.needs.values())
    with pytest.raises(TypeError):
        words.needs["hungry"] = ("pen",)  # read-only


@pytest.mark.parametrize(
    ("yaml", "key"),
    [
        ("needs: [hungry, thirsty]\n", "needs"),
        ("yes_words: yes please\n", "yes_words"),
        ("allergens:\n  peanuts: [peanut, 7]\n", "allergens.peanuts[1]"),
        ("intents:\n  Fetch: [get me it]\n", "intents.Fetch"),
        ("voice_grammar: [the, a]\n", "voice_grammar"),
        ("voice_grammar:\n  use_links: and\n", "voice_grammar.use_links"),
        ("voice_grammar:\n  cancel_leads: [no, oh]\n", "voice_grammar.cancel_leads[0]"),
    ],
)
def test_a_word_list_of_the_wrong_shape_is_refused_naming_file_and_key(tmp_path, yaml, key):
    path = tmp_path / "language.yaml"
    path.write_text(yaml)
    with pytest.raises(ProfileError) as err:
        language_words(load_yaml_file(path))
    assert err.value.key == key and str(path) in str(err.value)


def test_the_voice_grammar_words_are_read_typed_and_a_misspelt_key_is_refused(language, tmp_path):
    """Issue 13: the grammar's own word lists are one section of language.yaml, read typed; a key
    that is no list of it is refused with its line (it would otherwise be silently empty)."""
    lists = language_words(language.data).grammar
    assert "the" in lists.object_determiners and "first" in lists.ordinals
    assert "on" in lists.use_links and "no" in lists.cancel_leads  # words, not YAML booleans
    path = tmp_path / "language.yaml"
    path.write_text("why_words: [why]\nvoice_grammar:\n  use_links: [and]\n  use_lnks: [or]\n")
    with pytest.raises(ProfileError) as err:
        language_words(load_yaml_file(path))
    assert (err.value.key, err.value.line) == ("voice_grammar.use_lnks", 4)
    assert "did you mean 'use_links'?" in str(err.value) and f"{path}:4" in str(err.value)


def test_member_words_name_each_member_by_id_and_every_name_word(household):
    rose = household.member("rose")
    assert member_words(rose) == {"rose", "grandma"}
    assert member_words(household.member("lu")) == {"lu"}
