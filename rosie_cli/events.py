"""Events: everything the session reports happening, as data for the faces to show.

The core never prints; it emits these to an :class:`EventLog`, and the faces render them (a
plain trace line each, or styled in the REPL).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum


class Event:
    """Base of all events."""


@dataclass(frozen=True)
class InstructorSaid(Event):
    text: str


class QuestionKind(StrEnum):
    """Why the agent asks the instructor; every kind counts in the report's ``questions``."""

    NEXT_GOAL_OR_SUBTASK = "next-goal-or-subtask"
    NEXT_SUBTASK = "next-subtask"
    FIND_HELP = "find-help"
    CLARIFICATION = "clarification"
    #: the next task of a to-do list, or its end
    LIST_ITEM = "list-item"


@dataclass(frozen=True)
class AgentSaid(Event):
    text: str
    question: QuestionKind | None = None


@dataclass(frozen=True)
class TaskStarted(Event):
    depth: int
    label: str


@dataclass(frozen=True)
class TaskEnded(Event):
    depth: int
    label: str
    failed: bool = False


@dataclass(frozen=True)
class Note(Event):
    """Informational, always shown (e.g. which referent an ambiguous phrase was taken as)."""

    text: str


@dataclass(frozen=True)
class Learned(Event):
    """A rule was learned (shown with --verbose)."""

    kind: str
    name: str


@dataclass(frozen=True)
class Anchored(Event):
    """A discrepancy between perception and belief, repaired (ch. 5.2.4; shown with
    --verbose)."""

    kind: str
    text: str


@dataclass(frozen=True)
class Searched(Event):
    """The planner searched for the next subtask (shown with --verbose)."""

    task: str
    outcome: str
    expanded: int
    elapsed_s: float
    plan: tuple[str, ...] = ()


@dataclass(frozen=True)
class ExperimenterDid(Event):
    command: str
    result: str


@dataclass(frozen=True)
class ExperimenterFailed(Event):
    command: str
    message: str


@dataclass(frozen=True)
class Rejected(Event):
    """Input the agent could not take in; nothing changed."""

    text: str
    message: str
    marked: str = ""
    hint: str = ""


@dataclass
class EventLog:
    """An append-only list of events, with a cursor for the caller of each request.

    ``stamps`` holds the wall-clock moment (``time.perf_counter``) each event was emitted;
    they are for measuring responsiveness only and never appear in a trace.
    """

    events: list[Event] = field(default_factory=list)
    stamps: list[float] = field(default_factory=list)
    #: called with each event as it is emitted (the experimenter's cues listen)
    listeners: list[Callable[[Event], None]] = field(default_factory=list)
    _cursor: int = 0

    def emit(self, event: Event) -> None:
        self.events.append(event)
        self.stamps.append(time.perf_counter())
        for listener in self.listeners:
            listener(event)

    def since_last(self) -> list[Event]:
        out = self.events[self._cursor:]
        self._cursor = len(self.events)
        return out
