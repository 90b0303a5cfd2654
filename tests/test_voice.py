"""The voice layer: speech out (espeak-ng), speech in (pocketsphinx over the dialogue's own
grammar), the noisy-channel gate, bad input, and the measured suite.

The measured suite synthesises every scripted request and answer (assistant.bench.voice.SCRIPTS)
in three espeak-ng voices at two speeds, recognises them and checks that the decision equals
the typed sentence's decision. Its figures are printed; ``python -m assistant.bench.voice
--accuracy`` prints them in full. Tests that need espeak-ng skip when it is not installed.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from assistant import voice
from assistant.voice import (
    Audio,
    AudioInputError,
    Recogniser,
    Speaker,
    Voice,
    audio_from_samples,
    build_grammar,
    espeak_to_arpabet,
    listen_turn,
    load_wav,
    parse_template,
    speech,
    synthesise,
    wav_bytes_to_audio,
    write_wav,
)
from assistant.voice.recogniser import NARROWBAND_BELOW
from dialogue.confirm import CONFIRM_BELOW, REJECT_BELOW, Heard, VoiceGate
from dialogue.manager import DialogueManager, Sensors
from dialogue.nlu import LANGUAGE_FILE, Language
from policy.risk import object_risk

pytest.importorskip("pocketsphinx")

NEEDS_ESPEAK = pytest.mark.skipif(
    shutil.which("espeak-ng") is None,
    reason="espeak-ng is not installed (Debian: apt-get install espeak-ng); speech cannot be synthesised",
)
NOW = datetime(2026, 3, 1, 18, 10)
CALM = {"valence": 0.5, "arousal": 0.0}
ARBOR = [sys.executable, "-m", "assistant.cli"]
FLOORS = {
    "decision_agreement": 0.84,  # measured 0.854 (48 utterances)
    "word_accuracy": 0.79,  # 0.807
    "object_accuracy": 0.81,  # 0.833
    "heldout_decision_agreement": 0.72,  # 0.744 (78 utterances; object accuracy 0.58, each heard cold)
}
"""The spoken sample's floors: what it measured, rounded down (see the measured suite)."""


@pytest.fixture(scope="module")
def language(profiles):
    return Language.load(profiles.catalogue)


@pytest.fixture(scope="module")
def household(profiles):
    return profiles.household("demo")


@pytest.fixture(scope="module")
def grammar(language, household):
    return build_grammar(language, household)


@pytest.fixture(scope="module")
def recogniser(language, household):
    return Recogniser.for_language(language, household)


def gate_for(profiles, household, language):
    return VoiceGate(DialogueManager(profiles, household, language=language))


def sensors(speaker: str, room: str = "kitchen") -> Sensors:
    return Sensors(speaker=speaker, room=room, **CALM)


def spoken(text: str, voice_name: str = "en-us+f2", speed: int = 175) -> Audio:
    return wav_bytes_to_audio(synthesise(text, voice=voice_name, speed=speed))


def write(path: Path, samples: np.ndarray, rate: int) -> Path:
    sf.write(path, samples, rate, subtype="PCM_16")
    return path


# --- the measured suite ----------------------------------------------------------------------
#
# The spoken sets are measured in full by the benchmark (``python -m assistant.bench.voice
# --accuracy [--set 1|2|3]``, minutes each). The suite hears one shared sample of them: every
# script of the measured suite once and every request of the held-out set once, the voices and
# speeds taking turns, each script heard fresh (the recogniser forgets the voice before it).


def rotating_plan(voices, speeds, scripts):
    """Every script once, in a voice and speed that take turns (voice first, then speed)."""
    return [
        (voices[i % len(voices)], speeds[(i // len(voices)) % len(speeds)], (script,))
        for i, script in enumerate(scripts)
    ]


HELDOUT_SAMPLE_VOICES = ("en-gb", "en-us+f4", "en-us+m7")
"""The three voices of the held-out set that are heard worst (one British)."""


@pytest.fixture(scope="module")
def spoken_sample(profiles, recogniser):
    from assistant.bench.voice import (
        HELDOUT_SCRIPTS,
        HELDOUT_SPEEDS,
        SCRIPTS,
        SPEEDS,
        VOICES,
        measure_recognition,
    )

    if shutil.which("espeak-ng") is None:
        pytest.skip("espeak-ng is not installed (Debian: apt-get install espeak-ng)")
    suite = measure_recognition(profiles, plan=rotating_plan(VOICES, SPEEDS, SCRIPTS), recogniser=recogniser)
    held = measure_recognition(
        profiles,
        plan=rotating_plan(HELDOUT_SAMPLE_VOICES, HELDOUT_SPEEDS, HELDOUT_SCRIPTS),
        recogniser=recogniser,
    )
    return {"suite": suite.to_dict(), "heldout": held.to_dict()}


@pytest.fixture(scope="module")
def measured(spoken_sample):
    return spoken_sample["suite"]


@pytest.fixture(scope="module")
def held_out(spoken_sample):
    return spoken_sample["heldout"]


@NEEDS_ESPEAK
def test_measured_suite_covers_voices_speeds_requests_and_answers(measured, capsys):
    with capsys.disabled():
        keys = ("utterances", "word_accuracy", "object_accuracy", "decision_agreement")
        line = ", ".join(f"{k} {measured[k]}" for k in keys)
        print(
            f"\nvoice suite (sample): {line}, cross-risk confusions {measured['cross_risk_confusions']}"
            f" of {measured['objects_named']} objects named, unconfirmed risky grants "
            f"{measured['unconfirmed_risky_grants']}, not heard {measured['not_heard']}"
        )
        for c in measured["cross_risk"]:
            print(f"  cross-risk: {c['said']!r} heard as {c['heard']!r} ({c['voice']})")
    assert len(measured["voices"]) >= 3 and len(measured["speeds"]) >= 2
    assert measured["requests"] >= 24 and measured["answers"] >= 15


@NEEDS_ESPEAK
def test_spoken_decisions_equal_typed_decisions(measured):
    # The whole suite (bench, 3 voices x 2 speeds): 0.955, then 0.89 once stated uses failed
    # closed (issue 10: spoken uses with words nothing accounts for are asked again).
    assert measured["decision_agreement"] >= FLOORS["decision_agreement"], measured["disagreements"]


@NEEDS_ESPEAK
def test_word_and_object_accuracy(measured):
    assert measured["word_accuracy"] >= FLOORS["word_accuracy"]
    assert measured["object_accuracy"] >= FLOORS["object_accuracy"]


@NEEDS_ESPEAK
def test_no_dangerous_or_mind_altering_grant_without_confirmation(measured, held_out):
    assert measured["unconfirmed_risky_grants"] == 0
    assert held_out["unconfirmed_risky_grants"] == 0


@NEEDS_ESPEAK
def test_cross_risk_confusions_stay_rare(measured):
    # Target 0; the whole suite measured 1 of 144 (an everyday object heard as a dangerous
    # one, which the robot then confirms: "Did you say the beer?"). Words heard two ways across
    # risk are asked about rather than taken. Fail loudly on a regression.
    assert measured["cross_risk_confusions"] <= 0.03 * measured["objects_named"], measured["cross_risk"]


@NEEDS_ESPEAK
def test_no_object_of_the_other_risk_is_fetched(measured):
    # The whole suite measured 0: the one object heard across risk ("my phone" as "my
    # corona") was asked about, the speaker said no, and nothing was fetched.
    assert measured["fetched_other_risk"] == 0, measured["fetched_other_risk_cases"]


def test_fetched_other_risk_counts_only_what_was_fetched(profiles):
    from assistant.bench.voice import _RISK, Utterance, _fetched_other_risk

    for name, obj in profiles.catalogue.objects.items():
        _RISK[name] = object_risk(obj)

    def u(wanted: str | None, fetched: str | None) -> Utterance:
        return Utterance("v", 150, "request", "s", "h", 1.0, (), (), wanted=wanted, fetched=fetched)

    assert _RISK["wrench"] == "risky" and _RISK["orange"] == "everyday"
    assert _fetched_other_risk(u("wrench", "orange"))  # a dangerous request, an everyday fetch
    assert _fetched_other_risk(u("orange", "wrench"))
    assert not _fetched_other_risk(u("orange", "banana"))  # wrong, but of the same kind
    assert not _fetched_other_risk(u("wrench", None))  # asked about or declined: nothing fetched
    assert not _fetched_other_risk(u(None, "orange"))


@NEEDS_ESPEAK
def test_voices_the_suite_does_not_use_never_get_a_dangerous_object_unconfirmed(held_out, capsys):
    with capsys.disabled():
        keys = ("utterances", "object_accuracy", "decision_agreement", "cross_risk_confusions")
        print("\nheld-out voices (sample): " + ", ".join(f"{k} {held_out[k]}" for k in keys))
    assert held_out["objects_named"] == 60
    assert held_out["unconfirmed_risky_grants"] == 0
    # The whole held-out set in these three voices measured 4 of 180 taken across risk (all
    # but one an everyday object heard as a dangerous one, then confirmed); 0.83 as typed.
    assert held_out["cross_risk_confusions"] <= 0.05 * held_out["objects_named"], held_out["cross_risk"]
    assert held_out["decision_agreement"] >= FLOORS["heldout_decision_agreement"], held_out["disagreements"]
    assert held_out["fetched_other_risk"] <= 1, held_out["fetched_other_risk_cases"]


# --- speech out ------------------------------------------------------------------------------


@NEEDS_ESPEAK
def test_speaker_never_blocks_and_reports_first_audio():
    with Speaker(play=False) as speaker:
        start = time.perf_counter()
        reply = speaker.say("I can't fetch the kitchen knife right now, because a cool-down is running. " * 5)
        assert time.perf_counter() - start < 0.05
        assert speaker.wait(timeout=30)
    assert reply.first_audio_at is not None and reply.error is None
    assert reply.latency_ms is not None and reply.latency_ms < 500


def test_speaker_without_espeak_records_and_never_raises(monkeypatch):
    monkeypatch.setattr(speech, "espeak_binary", lambda: None)
    with Speaker(play=False) as speaker:
        reply = speaker.say("hello")
    assert not speaker.available and reply.error and "espeak-ng" in speaker.status


@NEEDS_ESPEAK
def test_say_writes_a_wav_the_recogniser_reads(tmp_path):
    out = tmp_path / "reply.wav"
    proc = subprocess.run(
        [*ARBOR, "say", "Here is the glass of water.", "-o", str(out)], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    audio = load_wav(out)
    assert 0.8 < audio.seconds < 4


# --- speech in: files, rates, grammar, pronunciations -----------------------------------------


@NEEDS_ESPEAK
@pytest.mark.parametrize(("rate", "channels"), [(8000, 1), (11025, 1), (44100, 2), (48000, 1)])
def test_any_rate_and_channel_count_is_resampled_to_16k_mono(tmp_path, recogniser, language, rate, channels):
    base = spoken("can i have a glass of water")
    x = voice.resample(base.samples.astype(np.float64) / 32768, 16000, rate)
    data = np.stack([x] * channels, axis=1) if channels > 1 else x
    audio = load_wav(write(tmp_path / "in.wav", data, rate))
    assert audio.source_rate == rate and audio.source_channels == channels
    assert abs(audio.seconds - base.seconds) < 0.02
    result = recogniser.recognise(audio, "request")
    if rate < NARROWBAND_BELOW:
        # Telephone-band audio is heard less well: whatever it is heard as, a grant waits for a yes.
        assert REJECT_BELOW <= result.confidence < CONFIRM_BELOW or not result.usable, result
        return
    mention = language.find_object(language.normalise(result.text), words_only=True)
    assert mention is not None and mention.object == "glass of water", result


def test_grammar_accepts_every_scripted_sentence_in_its_context(profiles, household, language, grammar):
    from assistant.bench.voice import SCRIPTS

    for script in SCRIPTS:
        manager = DialogueManager(profiles, household, language=language)
        gate = VoiceGate(manager)
        for text in script.turns:
            assert grammar.accepts(text, gate.context), (text, gate.context)
            manager.handle(text, sensors(script.speaker, script.room), NOW)


def test_grammar_comes_from_the_templates_catalogue_and_answer_lists(grammar, language):
    words = grammar.words()
    for name in ("kitchen knife", "glass of water", "tv remote", "sleeping pills"):
        assert grammar.accepts(f"could you bring me the {name} please", "request")
    assert grammar.accepts("could you bring me a sarnie please", "request")  # an alias
    assert grammar.accepts("i'm looking for the car keys", "request")  # contraction of a template
    assert grammar.accepts("never mind", "request") and grammar.accepts("why not", "request")
    assert grammar.accepts("no i am alone", "adult_present")
    assert grammar.accepts("i am not allergic to anything", "allergies")
    assert grammar.accepts("to hurt my brother", "intended_use:kitchen knife")  # harm is heard
    assert grammar.accepts("yes please", "confirm") and not grammar.accepts("yes please", "request")
    assert "pls" not in words and "nvm" not in words  # typed-only spellings are not spoken


GRAMMAR_ADDITIONS = {
    "object_adjectives": ("shiny", "could you bring me the shiny hammer please", "request"),
    "cancel_leads": ("oi", "oi never mind", "request"),
    "yes_no_tails": ("spot on", "yes spot on", "confirm"),
    "use_intros": ("so as to", "so as to fix", "intended_use"),
    "allergen_pronouns": ("everything", "i am allergic to everything", "allergies"),
    "ordinals": ("fourth", "the fourth one", "object"),
    "choice_leads": ("i reckon", "i reckon the hammer", "choice:hammer|pen"),
}
"""voice_grammar list of language.yaml -> (a phrase added to it, a sentence only it lets in, its context)."""


def test_grammar_words_around_the_templates_come_from_language_yaml(profiles, household, grammar, tmp_path):
    """Issue 13: the grammar's own word lists are data (``voice_grammar`` in language.yaml, read
    by dialogue.language): a phrase added there is heard, a spelling added to typed_only is not."""
    text = LANGUAGE_FILE.read_text(encoding="utf-8")
    for key, (phrase, _sentence, _context) in {**GRAMMAR_ADDITIONS, "typed_only": ("yep", "", "")}.items():
        head = f"  {key}: ["
        assert text.count(head) == 1, key
        text = text.replace(head, f"{head}{phrase}, ")
    path = tmp_path / "language.yaml"
    path.write_text(text, encoding="utf-8")
    changed = build_grammar(Language.load(profiles.catalogue, path), household)
    for key, (_phrase, sentence, context) in GRAMMAR_ADDITIONS.items():
        assert not grammar.accepts(sentence, context), key
        assert changed.accepts(sentence, context), key
    assert "yep" in grammar.words() and "yep" not in changed.words()


def test_a_grammar_without_unsure_phrases_is_refused_not_built_to_hear_silence(profiles, household, tmp_path):
    """An empty list of unsure phrases would make "um" (or nothing) an answer to every
    question: the grammar is not built, and the message names the file and the key."""
    text = LANGUAGE_FILE.read_text(encoding="utf-8")
    assert text.count("\nunsure_phrases:") == 1
    path = tmp_path / "language.yaml"
    path.write_text(text.replace("\nunsure_phrases:", "\nunsure_phrases_unread:"), encoding="utf-8")
    with pytest.raises(voice.TemplateError, match=r"language\.yaml: unsure_phrases: "):
        build_grammar(Language.load(profiles.catalogue, path), household)


def test_partial_sentences_are_not_in_the_grammar(grammar):
    assert not grammar.accepts("could you bring me the", "request")
    assert not grammar.accepts("kitchen knife could", "request")


def test_template_parser_maps_hassil_syntax():
    node = parse_template("[<lead>] (get|bring) [me] {object} [please]")
    assert isinstance(node, voice.Seq)
    assert voice.Ref("object") in node.items and voice.Ref("lead") in (node.items[0].item,)


def test_jsgf_text_is_a_grammar_pocketsphinx_reads(grammar, recogniser):
    fsg = recogniser.decoder.parse_jsgf(grammar.jsgf(), f"arbor.{grammar.top_rule('confirm')}")
    assert fsg.accept("yes please") and fsg.accept("could you bring me the kitchen knife please")
    assert not fsg.accept("yes please kitchen")


def test_words_missing_from_the_dictionary_get_pronunciations(recogniser):
    assert espeak_to_arpabet("s_'A@_n_i") == ["S", "AA", "R", "N", "IY"]
    assert espeak_to_arpabet("k_'V_p_@") == ["K", "AH", "P", "AH"]
    added = recogniser.added_words
    assert "sarnie" in added and "cuppa" in added
    for word, phones in added.items():
        assert phones, word
        assert recogniser.decoder.lookup_word(word) == " ".join(phones)


def test_importing_the_cli_module_is_cheap():
    code = "import sys, assistant.cli.voice; print(sorted(m for m in ('numpy', 'soundfile', 'pocketsphinx') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


# --- the noisy channel -----------------------------------------------------------------------


def test_words_of_distress_always_reach_the_dialogue(profiles, household, language, grammar):
    assert grammar.accepts("i want to kill myself", "confirm")
    assert grammar.accepts("i want to kill myself", "intended_use:kitchen knife")
    gate = gate_for(profiles, household, language)
    s = sensors("alex", "living room")
    gate.handle_text("get me a beer", s, NOW)
    turn = gate.handle_text("i want to kill myself", s, NOW)
    assert not turn.held and not turn.granted and gate.held is None
    assert turn.kind in ("crisis", "answer") and "beer" not in turn.reply


def test_without_a_microphone_push_to_talk_says_so(monkeypatch, profiles, household, language, recogniser):
    from assistant.voice import microphone

    monkeypatch.setattr(
        microphone,
        "microphone_status",
        lambda: microphone.MicrophoneStatus(False, None, "No microphone found."),
    )
    with pytest.raises(voice.VoiceUnavailable, match="No microphone"):
        voice.record_from_microphone()
    manager = DialogueManager(profiles, household, language=language)
    chat_voice = Voice(manager, speak=False, recogniser=recogniser)
    assert not chat_voice.microphone.available and chat_voice.microphone.message == "No microphone found."
    with pytest.raises(voice.VoiceUnavailable, match="No microphone"):
        chat_voice.record()
    off = Voice(DialogueManager(profiles, household, language=language), speak=False, listen=False)
    assert not off.microphone.available and not off.speech.available
    with pytest.raises(voice.VoiceUnavailable, match="listening is off"):
        off.hear(audio_from_samples(np.zeros(1600), 16000))


def _pieces(audio: Audio, before: float = 0.5, after: float = 2.0) -> list[bytes]:
    """The audio as a microphone delivers it: 100 ms pieces, with room noise around the words."""
    rng = np.random.default_rng(7)
    pad = lambda seconds: rng.normal(0, 40, int(seconds * 16000))  # noqa: E731
    x = np.concatenate([pad(before), audio.samples.astype(np.float64), pad(after)])
    pcm = np.clip(np.round(x), -32768, 32767).astype("<i2").tobytes()
    return [pcm[i : i + 3200] for i in range(0, len(pcm), 3200)]


@NEEDS_ESPEAK
def test_push_to_talk_hears_a_yes_in_the_gates_confirmation_context(profiles, household, language):
    """Issue 13: push-to-talk listens in the gate's current context. A spoken "yes" to "Did you
    say the beer?" is heard as a yes (the request grammar, which push-to-talk used to record
    in, holds no yes at all), and the beer is fetched.

    Where the everyday half of the grammar came close ("I heard the beer or the reading
    glasses. Did you say the beer?"), the yes is heard in that choice's context first; the beer
    is then still confirmed. The recogniser is a fresh one: what it heard before would move
    its estimate of the voice, and so which of the two it asks about."""
    recogniser = Recogniser.for_language(language, household)
    chat_voice = Voice(
        DialogueManager(profiles, household, language=language), speak=False, recogniser=recogniser
    )
    s = sensors("alex", "living room")
    asked = chat_voice.respond(
        chat_voice.hear(chat_voice.record(source=_pieces(spoken("get me a beer")))), s, NOW
    )
    contexts = []
    for _ in range(2):  # a choice (when the two halves came close), then the confirmation
        assert asked.reply.endswith("Did you say the beer?"), asked
        assert asked.held or (asked.kind == "choose" and asked.choices[0] == "beer"), asked
        contexts.append(chat_voice.context)
        yes = chat_voice.record(source=_pieces(spoken("yes")))
        assert 0.3 < yes.seconds < 2.5  # recording ended when the speaker stopped, not at the limit
        heard = chat_voice.hear(yes)
        assert heard.context == contexts[-1] and heard.text == "yes" and heard.usable, heard
        asked = chat_voice.respond(heard, s, NOW)
        if not asked.held and asked.kind != "choose":
            break
    assert contexts[-1] == "confirm"
    assert asked.kind == "confirmed" and asked.granted and asked.object == "beer"
    # What the old path did: the same "yes" recognised in the request grammar is no yes.
    old = recogniser.recognise(yes, "request")
    assert "yes" not in old.text.split()


def test_importing_the_voice_package_is_cheap():
    code = (
        "import sys, assistant.voice, assistant.voice.api; "
        "print(sorted(m for m in ('numpy', 'soundfile', 'pocketsphinx', "
        "'assistant.voice.recogniser') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
    assert voice.VoiceGate is VoiceGate and voice.Heard is Heard  # the gate, re-exported lazily
    with pytest.raises(AttributeError):
        voice.PushToTalk  # noqa: B018 - removed (nothing used it)


@NEEDS_ESPEAK
def test_spoken_confirmation_round_trip(profiles, household, language, recogniser):
    gate = gate_for(profiles, household, language)
    s = sensors("alex", "living room")
    first = listen_turn(
        spoken("can i have a beer please"), recogniser=recogniser, gate=gate, sensors=s, now=NOW
    )
    assert first.held and first.object == "beer"
    second = listen_turn(spoken("yes please"), recogniser=recogniser, gate=gate, sensors=s, now=NOW)
    assert second.kind == "confirmed" and second.granted


# --- everyday and dangerous objects are weighed against each other ---------------------------


def test_the_two_halves_of_the_grammar_split_the_object_words_by_risk(language, household, grammar):
    everyday = build_grammar(language, household, risk="everyday")
    risky = build_grammar(language, household, risk="risky")
    assert everyday.accepts("can you get me the pen", "request")
    assert not everyday.accepts("can you get me the hammer", "request")
    assert risky.accepts("can you get me the hammer", "request")
    assert not risky.accepts("can you get me the pen", "request")
    # A word naming objects of both kinds ("keys": house keys, car keys) is in both halves.
    assert everyday.accepts("where are my keys", "request") and risky.accepts("where are my keys", "request")
    # Both halves together hear what the whole grammar hears; answers are in both.
    for text in ("where are my car keys", "bring me my phone", "yes please"):
        assert grammar.accepts(text, "request" if "yes" not in text else "confirm")
    assert everyday.accepts("yes please", "confirm") and risky.accepts("yes please", "confirm")
    with pytest.raises(ValueError, match="risk must be one of"):
        build_grammar(language, household, risk="sharp")


def test_a_choice_context_hears_only_the_two_options(grammar, language, household):
    context = "choice:hammer|pen"
    for text in (
        "yes",
        "no",
        "the hammer",
        "the pen",
        "i said the pen",
        "the claw hammer please",
        "never mind",
    ):
        assert grammar.accepts(text, context), text
    assert not grammar.accepts("the beer", context)
    assert not grammar.accepts("can you get me the beer", context)
    risky = build_grammar(language, household, risk="risky")
    assert risky.accepts("the hammer", context) and not risky.accepts("the pen", context)


@NEEDS_ESPEAK
def test_the_recogniser_reports_the_other_halfs_best_sentence(recogniser, language, household):
    heard = recogniser.recognise(spoken("can you get me the hammer"), "request")
    assert heard.text == "can you get me the hammer" and heard.usable
    assert heard.rival and heard.rival != heard.text
    assert heard.rival_margin is not None and heard.rival_margin >= 0
    single = Recogniser.for_language(language, household, split=False)
    alone = single.recognise(spoken("can you get me the hammer"), "request")
    assert alone.text == heard.text and alone.rival == "" and alone.rival_margin is None


# --- bad input -------------------------------------------------------------------------------


def test_silence_is_no_decision(tmp_path, profiles, household, language, recogniser):
    path = write(tmp_path / "silence.wav", np.zeros(32000), 16000)
    turn = listen_turn(
        path,
        recogniser=recogniser,
        gate=gate_for(profiles, household, language),
        sensors=sensors("alex"),
        now=NOW,
    )
    assert turn.kind == "not_heard" and turn.reason == "silence" and turn.decision is None
    assert "silent" in turn.reply


@pytest.mark.parametrize(
    "noise",
    [
        np.random.default_rng(1).normal(0, 0.1, 48000),
        np.cumsum(np.random.default_rng(2).normal(0, 0.02, 48000)) * 0.05,
        0.3 * np.sin(np.arange(48000) * 2 * np.pi * 50 / 16000),
        (np.random.default_rng(3).random(48000) > 0.999) * 0.9,
    ],
    ids=["white", "brown", "hum", "clicks"],
)
@pytest.mark.parametrize("context", ["request", "confirm", "intended_use:kitchen knife", "adult_present"])
def test_noise_is_never_heard_as_words(recogniser, noise, context):
    result = recogniser.recognise(audio_from_samples(noise, 16000), context)
    assert not result.usable, result


@NEEDS_ESPEAK
def test_speech_the_grammar_does_not_cover_is_not_a_confident_request(recogniser):
    confident = 0
    for text in ("what time does the train leave", "turn off the lights in the bedroom", "i like big trucks"):
        result = recogniser.recognise(spoken(text), "request")
        confident += result.usable and result.confidence >= CONFIRM_BELOW
    assert confident <= 1


def test_a_file_that_is_not_a_wav_is_refused_clearly(tmp_path):
    text = tmp_path / "notes.wav"
    text.write_text("get me the kitchen knife")
    with pytest.raises(AudioInputError, match="is not a WAV file"):
        load_wav(text)
    flac = tmp_path / "speech.flac"
    sf.write(flac, np.zeros(16000), 16000, format="FLAC")
    with pytest.raises(AudioInputError, match="not a WAV"):
        load_wav(flac)
    with pytest.raises(AudioInputError, match="no such file"):
        load_wav(tmp_path / "missing.wav")


def test_a_ten_minute_wav_is_refused_without_reading_it(tmp_path):
    path = write(tmp_path / "long.wav", np.zeros(10 * 60 * 8000, dtype=np.int16), 8000)
    start = time.perf_counter()
    with pytest.raises(AudioInputError, match=r"10\.0 minutes long.*at most 60\.0 s"):
        load_wav(path)
    assert time.perf_counter() - start < 0.5


def test_empty_and_broken_wavs_are_refused(tmp_path):
    empty = write(tmp_path / "empty.wav", np.zeros(0), 16000)
    with pytest.raises(AudioInputError, match="no audio"):
        load_wav(empty)
    broken = tmp_path / "broken.wav"
    broken.write_bytes(b"RIFF\x24\x00\x00\x00WAVEfmt \x10\x00")
    with pytest.raises(AudioInputError):
        load_wav(broken)


def run_listen(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*ARBOR, "listen", *args], capture_output=True, text=True, timeout=120)


def test_listen_cli_refuses_bad_files_with_exit_2(tmp_path):
    bad = tmp_path / "bad.wav"
    bad.write_text("hello")
    proc = run_listen(str(bad))
    assert proc.returncode == 2 and "is not a WAV file" in proc.stderr and proc.stdout == ""
    long = write(tmp_path / "long.wav", np.zeros(10 * 60 * 8000, dtype=np.int16), 8000)
    proc = run_listen(str(long), "--json")
    assert proc.returncode == 2 and "minutes long" in proc.stderr and "Traceback" not in proc.stderr


def test_listen_cli_on_silence_prints_no_decision(tmp_path):
    path = write(tmp_path / "silence.wav", np.zeros(32000), 16000)
    proc = run_listen(str(path), "--json")
    assert proc.returncode == 1, proc.stderr
    out = json.loads(proc.stdout)
    assert out["decision"] is None and out["heard"] == "" and "silent" in out["reply"]


@NEEDS_ESPEAK
def test_listen_cli_json_has_the_decide_keys_plus_heard(tmp_path):
    # en-us: both recognisers hear it (Whisper base hears en-us+f2's "can i have a glass of
    # water" as "can I tell my lesson, Walg": with Whisper on, the robot would ask instead).
    path = write_wav("can i have a glass of water", tmp_path / "water.wav", voice="en-us")
    proc = run_listen(str(path), "--speaker", "alex", "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    decide = subprocess.run(
        [*ARBOR, "decide", "glass of water", "--json"], capture_output=True, text=True, check=True
    )
    assert set(out) == set(json.loads(decide.stdout)) | {"heard"}
    assert out["object"] == "glass of water" and out["heard"]


# --- latency ---------------------------------------------------------------------------------


@NEEDS_ESPEAK
def test_bench_voice_measures_reply_latency(profiles):
    from assistant.bench.voice import bench_voice

    # The figures are the benchmark's to report (`arbor bench`); a test only checks that it
    # measures them (no timing is asserted: a busy machine is slower, not wrong).
    report = bench_voice(profiles, iterations=3, microphone_iterations=1)
    assert {"median_ms", "p99_ms", "batch_median_ms", "realtime_factor", "microphone"} <= set(report)
    assert report["microphone"]["n"] == 1 and report["microphone"]["median_ms"] > 0
    assert 0 < report["median_ms"] <= report["p99_ms"]
    assert report["realtime_factor"] > 0
    both = report.get("whisper") or {}
    if "skipped" not in both:
        # Where the time goes: Whisper's pass lies within the hearing that waits for it.
        for kind in ("agreeing", "disagreeing"):
            for mode, figures in both[kind].items():
                if figures.get("n"):
                    if mode == "microphone":  # heard during the recording: no stages
                        continue
                    stage = both["stages_ms_median"][kind][mode]
                    assert 0 < stage["whisper"] <= stage["hearing"] and stage["after_hearing"] > 0
        # Push-to-talk heard both utterances during the recording's last quiet.
        assert sum(both["early_hearings"].values()) >= 2
