"""Arbor's voice: speech out with espeak-ng, speech in with pocketsphinx over the dialogue's
own grammar, and the way from the microphone through the confirmation gate to the dialogue.

One module per job (each imported only when one of its names is first used, so importing
``assistant.voice`` costs nothing):

========================  ======================================================================
``api``                   :class:`Voice`, the small interface a front end (the chat) uses:
                          speak, record, hear in the gate's current context, respond
``speech``                espeak-ng: :func:`synthesise`, :func:`write_wav`, the non-blocking
                          :class:`Speaker`
``audio``                 :class:`Audio`, WAV files at any rate resampled to 16 kHz mono, the
                          silence and speech checks
``grammar``               the grammar expressions and :class:`VoiceGrammar` (JSGF, the search
                          graph, ``accepts``)
``builder``               :func:`build_grammar` from the dialogue's hassil templates, catalogue
                          and answer word lists
``pronunciation``         espeak-ng phonemes to CMU phones for words the dictionary lacks
``recogniser``            :class:`Recogniser` (pocketsphinx, the grammar's two halves side by
                          side) and its :class:`Recognition`
``hearing``               :class:`Hearing`: pocketsphinx and Whisper on one utterance, acted
                          on only when they agree (issue 15)
``microphone``            is there a microphone, and one utterance recorded from it
``errors``                :class:`VoiceError` and its kinds
========================  ======================================================================

The confirmation gate itself ("Did you say the beer?") is dialogue logic and lives in
:mod:`dialogue.confirm`; ``VoiceGate``, ``VoiceTurn`` and ``Heard`` are re-exported here.
"""

from __future__ import annotations

import importlib
from typing import Any

_HOMES: dict[str, str] = {
    **dict.fromkeys(("VoiceError", "AudioInputError", "VoiceUnavailable"), ".errors"),
    **dict.fromkeys(
        (
            "DEFAULT_SPEED", "DEFAULT_VOICE", "Speaker", "SpokenReply", "audio_player", "espeak_binary",
            "first_audio_ms", "synthesise", "write_wav",
        ),
        ".speech",
    ),
    **dict.fromkeys(
        ("MAX_SECONDS", "SAMPLE_RATE", "Audio", "audio_from_samples", "load_wav", "resample", "wav_bytes_to_audio"),
        ".audio",
    ),
    **dict.fromkeys(
        ("CONTEXTS", "EMPTY", "Alt", "Node", "Opt", "Ref", "Rep", "Seq", "TemplateError", "VoiceGrammar", "Word"),
        ".grammar",
    ),
    **dict.fromkeys(("build_grammar", "grammar_halves", "parse_template", "spoken_name_objects"), ".builder"),
    **dict.fromkeys(("espeak_pronunciations", "espeak_to_arpabet"), ".pronunciation"),
    **dict.fromkeys(("ACCENTS", "Recogniser", "Recognition", "RecognitionStream"), ".recogniser"),
    **dict.fromkeys(("Hearing", "HeardTwice", "combine"), ".hearing"),
    **dict.fromkeys(("MicrophoneStatus", "microphone_status", "record_utterance"), ".microphone"),
    **dict.fromkeys(
        ("Availability", "Voice", "listen_turn", "microphone_availability", "record_from_microphone",
         "speech_availability"),
        ".api",
    ),
    **dict.fromkeys(
        ("CHOOSE_BELOW", "CONFIRM_BELOW", "REJECT_BELOW", "Heard", "VoiceGate", "VoiceTurn"), "dialogue.confirm"
    ),
}  # fmt: skip
"""Public name -> the module that holds it."""


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    module = (
        importlib.import_module(home, __name__) if home.startswith(".") else importlib.import_module(home)
    )
    value = getattr(module, name)
    globals()[name] = value  # the next look-up is a plain attribute
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_HOMES})


__all__ = sorted(_HOMES)
