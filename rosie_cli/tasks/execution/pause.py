"""Why the execution cycle stopped and what it waits for (the executor's result)."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.tasks.execution.stack import TaskSegment


class PauseKind(StrEnum):
    IDLE = "idle"
    ASK_NEXT_GOAL = "ask-next-goal"
    ASK_NEXT_SUBTASK = "ask-next-subtask"
    ASK_FIND_HELP = "ask-find-help"
    #: the ask task asked someone a question and waits for the answer
    AWAIT_ANSWER = "await-answer"
    #: the goal is one to keep and holds: the agent waits for the world or the instructor
    KEEPING = "keeping"
    #: a to-do list being taught has all its tasks done so far: the next one, or its end
    ASK_LIST_ITEM = "ask-list-item"
    #: the task begins when something is seen to hold, and it does not yet
    WAIT_TO_BEGIN = "wait-to-begin"
    STOPPED = "stopped"
    GAVE_UP = "gave-up"


@dataclass(frozen=True)
class Pause:
    kind: PauseKind
    segment: TaskSegment | None = None
    #: what the question is about (the entity to find); why the agent gave up
    about: str | None = None
