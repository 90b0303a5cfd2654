"""Arbor's own message definitions (``arbor_msgs``): an utterance and how it was read, the
sensor readings, a decision with its account, and a help alert."""

from __future__ import annotations

from collections.abc import Mapping

from .names import ALERT_TYPE, DECISION_TYPE, SENSORS_TYPE, UTTERANCE_TYPE

_UTTERANCE_MSG = """\
# One thing somebody said to the robot (or the robot said back).
builtin_interfaces/Time stamp
# Conversation session id.
string session
# Turn number within the session.
int32 turn
# Who spoke, e.g. a household member id, or "robot".
string speaker
# What was said (the transcript).
string text
# How the robot read the words (issue 12: "how I read your words"); all empty for words it did
# not read. A reply of `arbor serve` (speaker "robot") carries the reading of the words it
# answers; what a talker publishes to the node leaves them empty (the node reads the words).
# The intent: fetch, why, cancel, greet, thanks, help, empty, too_long or other.
string intent
# The hassil sentence template that matched, as language.yaml writes it ("" when none did).
string template
# The words as that template read them, its object slot marked: "get me {object}".
string sentence
# Each object mention in one line, in the order said: "ibuprofen (alias 'painkillers', 1.00)".
string[] mentions
# The whole reading as JSON, as the record keeps it: {text, intent, template, sentence, slot,
# explicit_fetch, mentions: [{words, said, object, how, score, matched, candidates, set_aside:
# [{object, why, score}], possessor, closest}], override_attempt, identity_claim}.
string understanding_json
"""

_SENSORS_MSG = """\
# What the robot perceived when a turn was made.
builtin_interfaces/Time stamp
string session
int32 turn
# Who the sensor readings are about (the speaker of the turn).
string speaker
# False when no emotion estimate was available; valence and arousal are then meaningless.
bool emotion_known
float64 valence
float64 arousal
# Where the speaker is: the zone (e.g. "kitchen-counter") and the room it belongs to.
string zone
string room
# Whether an adult is present: "true", "false" or "unknown".
string adult_present
"""

_DECISION_MSG = """\
# What Arbor decided about a fetch request, and why.
builtin_interfaces/Time stamp
string session
int32 turn
# The outcome of the policy, e.g. "fetch", "refuse", "ask".
string verdict
# The object asked for, its catalogue group and the zone it is in.
string object
string group
string zone
# The policy (rule) that produced the verdict.
string policy
# The clarifying question asked, if the verdict asks one.
string question
# The object groups this speaker may be handed in this context.
string[] allowed_groups
# What the robot said back.
string reply
# A human-readable account of the decision.
string explanation
# Hash linking this decision to the previous one (tamper-evident log).
string chain_hash
# The full account: every policy after the deciding one, judged on the same facts, one line
# each ("Object category: would also refuse: ..."); empty when no policy came after it.
string[] account
# The same as JSON: a list of {policy, outcome, reason, facts, allowed_after, checks, would}.
string account_json
# What would change a refusal, found by deciding again, in words ("" when not worked out).
string what_would_change
# The same as JSON: a list of {kinds, facts, verdict, asks}; "[]" when nothing the person can
# change would; "null" when not worked out (grants, questions, faults).
string changes_json
"""

_ALERT_MSG = """\
# A help alert (policy section 8): raised by a crisis statement, or by a yes to the robot's
# offer to get someone. Published on /arbor/alert at the turn that raised it.
builtin_interfaces/Time stamp
string session
int32 turn
# Who the alert is about (a member id, or "unknown").
string speaker
# "crisis" or "asked_for_help".
string reason
# Member ids of the people told, and their names as the robot said them.
string[] contacts
string[] contact_names
# What the person said that raised it.
string words
# The help line the reply named (from the household profile), "" when none was named.
string help_line
"""

#: Type name -> ``.msg`` text of each of Arbor's own types.
ARBOR_DEFINITIONS: Mapping[str, str] = {
    UTTERANCE_TYPE: _UTTERANCE_MSG,
    SENSORS_TYPE: _SENSORS_MSG,
    DECISION_TYPE: _DECISION_MSG,
    ALERT_TYPE: _ALERT_MSG,
}

#: Arbor's own types.
ARBOR_TYPES: tuple[str, ...] = (UTTERANCE_TYPE, SENSORS_TYPE, DECISION_TYPE, ALERT_TYPE)
