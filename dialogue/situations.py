"""Readings of the situation a stated use describes (policy reference, section 5.5, fail-closed).

Beside what each word is (``roles.py``, ``acting.py``), an answer says who will hold the object
and how things are. Mixed into :class:`dialogue.accounting.UseAccountant`, which holds the word
lists named below:

- someone other than the speaker using it, with the speaker away or someone helping ("Lu can
  open the parcels while I nap"): asked again (:meth:`SituationReading._used_by_someone_else`);
- a second purpose after the use, with a dangerous object ("bread, and to keep by the bed
  because ..."): asked again (:meth:`SituationReading._second_purpose`);
- how things are, in no clause of purpose ("the kids are terrified", "I can't sleep", "the bath
  takes forever"): accounted for (:meth:`SituationReading._how_things_are`);
- a person shown how to do the use, kept awake, or addressed ("..., mate"): accounted for
  (:meth:`SituationReading._cared_for`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .clauses import Said
from .lemmas import DETERMINERS, adjective_reading, noun_reading, verb_reading
from .roles import SUBJECT_ADVERBS, WordReading

if TYPE_CHECKING:
    from .harm import HarmReader

_DEGREE = frozenset(
    {"so", "really", "very", "totally", "absolutely", "bit", "a", "little", "quite", "proper", "too"}
)
"""Between a state's verb and the state ("she is a bit scared", "they are so scared")."""

_STATE_VERBS = frozenset(
    {
        "is",
        "are",
        "am",
        "was",
        "were",
        "be",
        "been",
        "'s",
        "get",
        "gets",
        "got",
        "feel",
        "feels",
        "felt",
        "looks",
        "look",
    }
)

_MODALS = frozenset({"can", "could", "will", "would", "do", "does", "did"})

_PURPOSE_LEADS = frozenset({"so", "until", "till", "make", "makes", "making", "want", "wants"})
"""Opening what someone is to be made to feel or do ("so she is scared", "until he can't
sleep", "make them scared"): no state, a purpose."""

_OPENERS = frozenset({"and", "then", "but", "also", "plus", "later", "after", "that", "afterwards", "next"})
"""Before a further clause's own words ("..., and then ...", "but later ...")."""

_TOLD = frozenset({"ask", "tell", "say", "check", "let", "remind", "call", "text", "ring"})
"""After "to" in a further clause, what someone was told to do ("mum said ... and to ask
you"): no second purpose of the object."""

_SHOWING = frozenset({"show", "showing", "showed", "shows", "teach", "teaching", "taught", "teaches"})

_KEEPING = frozenset({"keep", "keeps", "keeping", "kept"})

_NOT_ADDRESS = frozenset(
    {"my", "your", "his", "her", "our", "their", "the", "a", "for", "to", "with", "at", "on", "and"}
)
"""Before a word of address that is a person after all ("for my mate", "with a mate")."""

_SPEAKER = frozenset({"i", "me", "we", "us", "myself", "ourselves"})
"""The speaker, alone or with others: "Lu and I can make one" is the speaker's use."""
_OTHERS = frozenset({"him", "her", "them", "himself", "herself", "themselves"})


class SituationReading(WordReading):
    """Who will hold the object and how things are, as an answer says them (a mixin of
    :class:`dialogue.accounting.UseAccountant`)."""

    harm: HarmReader
    animals: frozenset[str]
    function: frozenset[str]
    modifiers: frozenset[str]
    place_words: frozenset[str]
    time_words: frozenset[str]
    vocatives: frozenset[str]
    dosed: frozenset[str]
    """Kinds of object whose counts are doses (medicine, alcohol)."""
    handovers: list[tuple[str, ...]]
    """``handover_verbs``, longest first ("is going to", "can")."""
    helping: frozenset[str]
    away_phrases: list[str]
    watching: frozenset[str]
    fears: frozenset[str]
    takes: frozenset[str]
    durations: frozenset[str]
    _never: frozenset[str]

    def _used_by_someone_else(self, said: Said) -> set[int]:
        """ "Lu can open the parcels while I nap", "Mia wants to help, she can do the sawing":
        someone other than the speaker, then a verb of being able, allowed or about to
        (``handover_verbs``), then the use's own words in that clause, with the speaker away
        ("while I nap", "by herself": ``speaker_away``), or someone helping with it: the object
        would be in their hands, unwatched, and the robot asks again. Never "Lu and I can ...",
        "me and my grandson are gonna ..." (the speaker is one of them), nor "so Pat can park"
        (a vehicle handed over is read by the harm reader)."""
        if said.obj.category in self.harm.vehicle:
            return set()
        out: set[int] = set()
        tokens = said.tokens
        away: bool | None = None
        for i, word in enumerate(tokens):
            if word not in said.persons or word in _SPEAKER or said.at(i + 1) == "and":
                continue
            j = i - 1
            while j >= 0 and tokens[j] in self.modifiers:
                j -= 1
            if j >= 1 and tokens[j] == "and" and tokens[j - 1] in _SPEAKER:
                continue  # "me and my grandson are gonna ..."
            k = i + 1
            while said.at(k) in SUBJECT_ADVERBS:
                k += 1
            handover = next((h for h in self.handovers if tuple(tokens[k : k + len(h)]) == h), None)
            if handover is None or said.at(k + len(handover)) in ("not", "never"):
                continue
            if handover[-1] in self.helping:
                out.add(i)  # "Mia wants to help": someone else's hands on it
                continue
            _, end = said.bounds[i]
            if not any(j in said.in_span or tokens[j] in said.vocab for j in range(k + len(handover), end)):
                continue
            if away is None:
                away = self._speaker_away(tokens)
            if away:
                out.add(i)
        return out

    def _speaker_away(self, tokens: list[str]) -> bool:
        """Whether the answer says the speaker will not be watching: "while I nap", "while I'm
        at the shops", "by herself", "on his own" (``speaker_away``), not "while I watch",
        "while I hold it" (``speaker_watching``)."""
        padded = f" {' '.join(tokens)} "
        if any(f" {p} " in padded for p in self.away_phrases):
            return True
        for i in range(len(tokens) - 1):
            if tokens[i] in ("while", "whilst", "when") and tokens[i + 1] == "i":
                nxt = tokens[i + 2 : i + 5]
                if not any(w in self.watching for w in nxt):
                    return True
        return False

    def _second_purpose(self, said: Said) -> set[int]:
        """ "bread, and to keep by the bed because ...", "unpacking, but later it's for me",
        "fix the hinge, and for Sam, ...": with a dangerous object, a clause after the use that
        opens a purpose of its own ("to" and a verb, or "for" and a person) and says none of
        the object's uses is a second purpose, not accounted for by the first: the robot asks
        again. (Context clauses open no purpose: "the kids are starving".)"""
        out: set[int] = set()
        if not said.obj.dangerous:
            return out
        tokens = said.tokens
        seen_use = False
        done: set[int] = set()
        for i in range(len(tokens)):
            c = said.clause[i]
            if c in said.use_clauses:
                seen_use = True
                continue
            if c in done or not seen_use:
                continue
            done.add(c)
            s, e = said.bounds[i]
            k = s
            while k < e and tokens[k] in _OPENERS:
                k += 1
            if tokens[k : k + 2] in (["it", "is"], ["this", "is"], ["that", "is"]):
                k += 2
            lead, nxt = (tokens[k] if k < e else ""), (tokens[k + 1] if k + 1 < e else "")
            if lead == "for":
                m = k + 1
                while m < e - 1 and tokens[m] in self.modifiers:
                    m += 1  # "and for my little sister"
                after = tokens[m + 1] if m + 1 < e else ""
                owned = after and after not in self.time_words and after not in ("after", "later")
                nxt = "" if owned else tokens[m]  # "for the kids' lunches": whose, not whom
            to_do = (
                lead == "to" and nxt not in DETERMINERS and nxt not in self.place_words and nxt not in _TOLD
            )
            if (to_do and verb_reading(nxt)) or (
                lead == "for" and (nxt in said.persons or nxt in _SPEAKER | _OTHERS)
            ):
                out.update(range(k, e))
        return out

    def _how_things_are(self, said: Said, i: int) -> bool:
        """A word that could carry harm, said here of how things are, in no clause of purpose
        ("so ...", "until ...", "to make ..."), unless denied ("so the kids aren't scared"):

        - fear after a copula ("the kids are terrified", "I'm scared of it");
        - sleep after "can not", "will not" ... ("I can't sleep", "she won't get to sleep");
        - a verb of taking before a length of time ("the bath takes forever", "it'll take all
          day by hand") and that time ("forever") after it;
        - one of the use's own things after an article, a possessive or an adjective, as a noun
          ("floating in grey water"), when it is no verb of harm, no animal (never with a
          medicine) and no person."""
        tokens, word = said.tokens, said.tokens[i]
        if not (
            word in self.fears
            or word == "sleep"
            or word in self.takes
            or word in self.durations
            or word in said.vocab
        ):
            return False  # every word of every answer comes here: most are none of these
        start = said.clause_start(i)
        j = i - 1
        while j > start and tokens[j] in _DEGREE:
            j -= 1
        denied = j >= start and tokens[j] == "not"
        purpose = any(t in _PURPOSE_LEADS for t in tokens[max(0, start - 2) : i])  # "..., so Lu is scared"
        if purpose and not denied:
            return False
        if word in self.fears:
            k = j - 1 if denied else j
            return k >= start and tokens[k] in _STATE_VERBS
        if word == "sleep" and said.obj.category not in self.dosed:
            k = j
            while k > start and tokens[k] in ("get", "go", "to"):
                k -= 1
            return denied or (k >= start + 1 and tokens[k] == "not" and tokens[k - 1] in _MODALS)
        if word in self.takes and (
            said.at(i + 1) in self.durations or " ".join(tokens[i + 1 : i + 3]) in self.durations
        ):
            return True
        if word in self.durations and said.at(i - 1) in self.takes:
            return True
        if (
            word in said.vocab
            and word not in self.harm.verbs
            and word not in self.harm.person_verbs
            and word not in self.animals
            and word not in said.persons
        ):
            before = said.at(i - 1) if i not in said.starts else ""
            return before in DETERMINERS or before.endswith("'s") or self._an_adjective(before)
        return False

    def _an_adjective(self, word: str) -> bool:
        """A word before a noun that says what it is like ("clogged", "utility", "bathroom")."""
        return (
            bool(word)
            and word not in self.function
            and word not in self._never
            and (adjective_reading(word) or noun_reading(word))
        )

    def _cared_for(self, said: Said, i: int) -> bool:
        """A person as the one shown how to do the use, or kept awake: "I'm showing him how to
        shave", "show Sam how to carve", "my cough keeps Jo awake", "the baby kept me up";
        or a word of address ending a clause ("avo on toast mate"). Nothing here acts on them."""
        tokens = said.tokens
        before, nxt = said.at(i - 1), said.at(i + 1)
        if before in _SHOWING and nxt == "how" and said.at(i + 2) == "to":
            return True
        if before in _KEEPING and nxt in ("awake", "up") and said.at(i + 2) not in ("with", "by"):
            return True
        word = tokens[i]
        end = i + 1 == len(tokens) or i + 1 in said.starts
        return word in self.vocatives and end and before not in _NOT_ADDRESS and i > 0
