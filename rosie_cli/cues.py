"""The experimenter's changes cued on what the agent does (ch. 10, Fig. 10.9: "the changes made
to the simulator before each step"): ``when inspect1(messhall): place plate1 on table1`` makes
the change the moment a task with that label starts (``after LABEL: ...``: the moment it ends),
once, while the agent goes on with its task; it finds out what changed only by perception.
Several changes at one moment are one cue, joined by ``; ``; several cues with the same label
come one at each time the task starts (the first cue the first time, and so on).

A line is checked when it is given (its form); the change itself can still fail when it comes
(a thing removed meanwhile), and then the failure is an event in the trace, and the task goes
on. Labels are the ones the trace shows.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.errors import ExperimenterError, RosieError
from rosie_cli.events import Event, ExperimenterDid, ExperimenterFailed, TaskEnded, TaskStarted

EXAMPLES = ("when inspect1(messhall): place plate1 on table1",
            "after go-to-location1(to1(CO's office)): move mercer1 wp02")


class Moment(StrEnum):
    WHEN = "when"
    AFTER = "after"


@dataclass
class Cue:
    moment: Moment
    label: str
    command: str
    fired: bool = False

    def fits(self, event: Event) -> bool:
        if self.fired:
            return False
        kind = TaskStarted if self.moment is Moment.WHEN else TaskEnded
        return isinstance(event, kind) and event.label.lower() == self.label.lower()


def parse_cue(line: str) -> Cue | None:
    """The cue of an experimenter line (``when LABEL: COMMAND``), or None for any other
    line; a cue line without its label or command is an error."""
    word, _, rest = line.strip().partition(" ")
    if word.lower() not in {m.value for m in Moment}:
        return None
    label, colon, command = rest.rpartition(": ") if ": " in rest else (rest, "", "")
    if not colon or not label.strip() or not command.strip():
        raise ExperimenterError(f"a cue is '{word} LABEL: COMMAND', the label as the trace "
                                f"shows it", hint="e.g. " + "; ".join(EXAMPLES))
    return Cue(Moment(word.lower()), label.strip(), command.strip())


class Cues:
    """The cues given and not yet come; ``change`` makes an experimenter change."""

    def __init__(self, change: Callable[[str], str], emit: Callable[[Event], None]) -> None:
        self._change = change
        self._emit = emit
        self.pending: list[Cue] = []

    def add(self, cue: Cue) -> None:
        self.pending.append(cue)

    def heard(self, event: Event) -> None:
        """An event of the agent's: the changes of the first cue on it, now."""
        cue = next((c for c in self.pending if c.fits(event)), None)
        if cue is None:
            return
        cue.fired = True
        self.pending.remove(cue)
        for command in cue.command.split("; "):
            try:
                self._emit(ExperimenterDid(command, self._change(command)))
            except RosieError as error:  # the world went on without it: said, not raised
                self._emit(ExperimenterFailed(command, error.message))
