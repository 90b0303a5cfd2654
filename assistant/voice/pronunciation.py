"""Pronunciations for words the recogniser's dictionary lacks: espeak-ng's phonemes mapped to
the CMU ARPAbet phones of pocketsphinx's acoustic model (cached on disk), a spelling-based
fallback when espeak-ng is missing, and the dictionary's own word list.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import re
import subprocess
from collections.abc import Iterable
from pathlib import Path

from .speech import DEFAULT_VOICE, espeak_binary, require_espeak

# espeak-ng's English phoneme mnemonics (``-x``) -> the CMU phones of the acoustic model.
_ESPEAK_TO_ARPABET: dict[str, tuple[str, ...]] = {
    "p": ("P",), "b": ("B",), "t": ("T",), "d": ("D",), "k": ("K",), "g": ("G",),
    "f": ("F",), "v": ("V",), "T": ("TH",), "D": ("DH",), "s": ("S",), "z": ("Z",),
    "S": ("SH",), "Z": ("ZH",), "h": ("HH",), "m": ("M",), "n": ("N",), "N": ("NG",),
    "l": ("L",), "r": ("R",), "w": ("W",), "j": ("Y",), "tS": ("CH",), "dZ": ("JH",),
    "t#": ("T",), "d#": ("D",), "?": ("T",), "x": ("K",), "r-": ("R",), "l#": ("L",),
    "n-": ("AH", "N"), "m-": ("AH", "M"), "@L": ("AH", "L"), "@l": ("AH", "L"), "l/": ("L",),
    "z#": ("Z",), "s#": ("S",), "C": ("HH",), "W": ("W",), "hw": ("W",),
    "a": ("AE",), "aa": ("AE",), "a#": ("AH",), "A:": ("AA",), "A@": ("AA", "R"), "A": ("AA",),
    "E": ("EH",), "e@": ("EH", "R"), "e": ("EH",), "I": ("IH",), "I2": ("IH",), "I#": ("IH",),
    "i": ("IY",), "i:": ("IY",), "i@": ("IY", "AH"), "i@3": ("IH", "R"), "0": ("AA",),
    "O:": ("AO",), "O": ("AO",), "O@": ("AO", "R"), "o@": ("AO", "R"), "U": ("UH",),
    "u:": ("UW",), "U@": ("UH", "R"), "V": ("AH",), "3:": ("ER",), "3": ("ER",), "@": ("AH",),
    "@2": ("AH",), "@5": ("AH",), "@-": ("AH",), "eI": ("EY",), "aI": ("AY",), "OI": ("OY",),
    "aU": ("AW",), "oU": ("OW",), "@U": ("OW",), "aI@": ("AY", "ER"), "aI3": ("AY", "ER"),
    "aU@": ("AW", "ER"), "u@": ("UW", "ER"), "0@": ("AA", "R"), "IR": ("IH", "R"), "VR": ("ER",),
    "ju:": ("Y", "UW"), "I@": ("IH", "R"), "e#": ("EH",), "o": ("OW",), "u": ("UW",),
}  # fmt: skip

_LETTER_PHONES: dict[str, tuple[str, ...]] = {
    "a": ("AE",), "b": ("B",), "c": ("K",), "d": ("D",), "e": ("EH",), "f": ("F",), "g": ("G",),
    "h": ("HH",), "i": ("IH",), "j": ("JH",), "k": ("K",), "l": ("L",), "m": ("M",), "n": ("N",),
    "o": ("AA",), "p": ("P",), "q": ("K",), "r": ("R",), "s": ("S",), "t": ("T",), "u": ("AH",),
    "v": ("V",), "w": ("W",), "x": ("K", "S"), "y": ("Y",), "z": ("Z",),
}  # fmt: skip
_DIGRAPHS = {"ch": ("CH",), "sh": ("SH",), "th": ("TH",), "ph": ("F",), "ng": ("NG",), "ck": ("K",),
             "ee": ("IY",), "oo": ("UW",), "ou": ("AW",), "ai": ("EY",), "ay": ("EY",), "ie": ("IY",),
             "ea": ("IY",), "oa": ("OW",), "qu": ("K", "W")}  # fmt: skip


def espeak_to_arpabet(mnemonics: str) -> list[str]:
    """espeak-ng ``-x --sep=_`` output for one word -> CMU phones (unknown phonemes dropped)."""
    phones: list[str] = []
    for raw in re.split(r"[_\s]+", mnemonics):
        p = raw.replace("'", "").replace(",", "").replace("%", "").replace("=", "")
        if not p or p in ("||", "|", ";"):
            continue
        while p:
            # longest known prefix first, so "aI@" beats "aI" and "tS" beats "t"
            for n in range(min(4, len(p)), 0, -1):
                if p[:n] in _ESPEAK_TO_ARPABET:
                    phones.extend(_ESPEAK_TO_ARPABET[p[:n]])
                    p = p[n:]
                    break
            else:
                p = p[1:]
    # "o@" followed by an explicit "r" gives R R: keep one of each run.
    return [ph for i, ph in enumerate(phones) if i == 0 or ph != phones[i - 1]]


def letter_pronunciation(word: str) -> list[str]:
    """A crude spelling-based pronunciation (used only when espeak-ng is missing)."""
    w = re.sub(r"[^a-z]", "", word.lower())
    out: list[str] = []
    i = 0
    while i < len(w):
        if w[i : i + 2] in _DIGRAPHS:
            out.extend(_DIGRAPHS[w[i : i + 2]])
            i += 2
            continue
        if not (i + 1 < len(w) and w[i] == w[i + 1]):
            out.extend(_LETTER_PHONES.get(w[i], ()))
        i += 1
    if w.endswith("e") and len(out) > 2 and out[-1] == "EH":
        out.pop()  # silent final e
    return out or ["AH"]


def espeak_pronunciations(words: Iterable[str], *, voice: str = DEFAULT_VOICE) -> dict[str, list[str]]:
    """CMU-phone pronunciations of ``words`` from espeak-ng's phonemes (one call for all).

    Falls back to :func:`letter_pronunciation` for any word espeak-ng gives nothing for (or
    when it is not installed), so every word gets a pronunciation.
    """
    words = [w for w in dict.fromkeys(words) if w]
    out: dict[str, list[str]] = {}
    if words and espeak_binary() is not None:
        # One word per line: espeak-ng reads stdin line by line and answers one line each.
        text = "\n".join(w.replace("'", "") if w.endswith("'s") else w for w in words) + "\n"
        try:
            proc = subprocess.run(
                [require_espeak(), "-v", voice, "-q", "-x", "--sep=_"],
                input=text,
                capture_output=True,
                text=True,
                check=False,
                timeout=30,
            )
            lines = [ln.strip() for ln in proc.stdout.splitlines() if ln.strip()]
            if len(lines) == len(words):
                for w, ln in zip(words, lines, strict=True):
                    phones = espeak_to_arpabet(ln)
                    if phones:
                        out[w] = phones
        except (OSError, subprocess.SubprocessError):
            pass
    for w in words:
        out.setdefault(w, letter_pronunciation(w))
    return out


def cached_pronunciations(
    words: list[str], cache_dir: str | Path | None, voice: str = DEFAULT_VOICE
) -> dict[str, list[str]]:
    """espeak-ng pronunciations of ``words``, cached in the user cache folder."""

    if not words:
        return {}
    key = hashlib.sha256(("\n".join(words) + f"\n{espeak_binary()}\n{voice}").encode()).hexdigest()[:16]
    path = None
    try:
        if cache_dir is None:
            from platformdirs import user_cache_dir

            cache_dir = user_cache_dir("arbor")
        path = Path(cache_dir) / f"pronunciations-{key}.json"
        if path.exists():
            cached = json.loads(path.read_text())
            if isinstance(cached, dict) and all(w in cached for w in words):
                return {w: list(cached[w]) for w in words}
    except (OSError, ValueError):
        path = None
    result = espeak_pronunciations(words, voice=voice)
    if path is not None:
        with contextlib.suppress(OSError):
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(json.dumps(result))
            tmp.replace(path)
    return result


_DICTIONARY_WORDS: frozenset[str] | None = None


def dictionary_words() -> frozenset[str]:
    """The words of pocketsphinx's US English pronunciation dictionary (empty if not installed)."""
    global _DICTIONARY_WORDS
    if _DICTIONARY_WORDS is None:
        words: set[str] = set()
        try:
            import pocketsphinx

            path = Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"
            with path.open(encoding="utf-8", errors="replace") as fh:
                for line in fh:
                    head = line.split(" ", 1)[0]
                    if "(" not in head:
                        words.add(head)
        except (ImportError, OSError):
            pass
        _DICTIONARY_WORDS = frozenset(words)
    return _DICTIONARY_WORDS


__all__ = [
    "cached_pronunciations",
    "dictionary_words",
    "espeak_pronunciations",
    "espeak_to_arpabet",
    "letter_pronunciation",
]
