"""This session's decisions, in order, for the decision panel to step back and forth through.

Like a behaviour-tree debugger's tick log: each step keeps the decision (its tree and trace, from
which the explanation is made) and the sensor readings the turn read, so a reviewer looking at
step 2 of 5 sees exactly what the robot saw then, not what the sensors show now.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime

from dialogue.manager import Sensors
from dialogue.understanding import Understanding
from policy.decision import Decision


@dataclass(frozen=True)
class Step:
    """One decision of the session and what it read."""

    number: int
    """1-based position in the session."""
    at: datetime
    """The simulated clock when the turn was taken."""
    speaker_name: str
    text: str
    """What was said."""
    sensors: Sensors
    """The readings the turn read."""
    zone: str
    """The emotion zone of those readings."""
    decision: Decision
    understanding: Understanding | None = None
    """How the words were read."""

    @property
    def speaker(self) -> str:
        """The speaker's id (as the identity sensor reported it)."""
        return self.sensors.speaker

    def label(self) -> str:
        """One line for the history list."""
        obj = self.decision.object or "object not known yet"
        return f"{self.number} · {self.at:%H:%M} · {self.speaker_name}: {self.decision.verdict.value} {obj}"


class History:
    """The steps and which one the panel shows.

    Without a chosen step the panel follows the live conversation: it shows the current
    speaker's latest decision. Stepping back from there walks the whole session in order.
    """

    def __init__(self) -> None:
        self._steps: list[Step] = []
        self._chosen: int | None = None

    @property
    def steps(self) -> tuple[Step, ...]:
        """Every decision so far, oldest first."""
        return tuple(self._steps)

    @property
    def live(self) -> bool:
        """Whether the panel follows the conversation (no step chosen)."""
        return self._chosen is None

    def add(
        self,
        at: datetime,
        speaker_name: str,
        text: str,
        sensors: Sensors,
        zone: str,
        decision: Decision,
        understanding: Understanding | None = None,
    ) -> Step:
        """Record a decision; the panel goes back to following the conversation."""
        step = Step(len(self._steps) + 1, at, speaker_name, text, sensors, zone, decision, understanding)
        self._steps.append(step)
        self._chosen = None
        return step

    def last_for(self, speaker: str) -> Step | None:
        """The speaker's latest decision in this session."""
        return next((s for s in reversed(self._steps) if s.speaker == speaker), None)

    def shown(self, speaker: str) -> Step | None:
        """The step the panel shows: the chosen one, else the speaker's latest."""
        if self._chosen is not None:
            return self._steps[self._chosen]
        return self.last_for(speaker)

    def back(self, speaker: str) -> Step | None:
        """One decision earlier (from the live view: the one before the speaker's latest)."""
        if not self._steps:
            return None
        if self._chosen is None:
            current = self.last_for(speaker)
            self._chosen = len(self._steps) - 1 if current is None else max(0, current.number - 2)
        else:
            self._chosen = max(0, self._chosen - 1)
        return self._steps[self._chosen]

    def forward(self, speaker: str) -> Step | None:
        """One decision later; past the last one the panel follows the conversation again."""
        if self._chosen is None:
            return self.shown(speaker)
        if self._chosen + 1 >= len(self._steps):
            self._chosen = None
            return self.shown(speaker)
        self._chosen += 1
        return self._steps[self._chosen]

    def choose(self, number: int | None) -> None:
        """Show step ``number`` (1-based); None: follow the conversation."""
        if number is None or not 1 <= number <= len(self._steps):
            self._chosen = None
        else:
            self._chosen = number - 1
