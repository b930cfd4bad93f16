"""The discourse stack (ch. 4.2): segments with a purpose and the event that satisfies it.

Giving a command pushes a segment whose purpose is to execute the task, satisfied by the
action event of that task. When the agent asks for what it lacks, a segment is pushed above it
whose purpose is to learn that knowledge, satisfied by the learning event; the instructor's next
message is interpreted in the context of the top segment.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING

from rosie_cli.events import QuestionKind
from rosie_cli.memory.schema import Op

if TYPE_CHECKING:
    from rosie_cli.interaction.clarify import Clarification


class Purpose(StrEnum):
    EXECUTE_TASK = "execute-task"
    LEARN_NEXT_GOAL = "learn-next-goal-or-subtask"
    LEARN_NEXT_SUBTASK = "learn-next-subtask"
    GET_FIND_HELP = "get-find-help"
    #: the ask task asked someone a question (not the instructor's knowledge: not counted)
    GET_ANSWER = "get-answer"
    #: the agent asked what the instructor's last sentence means ("on or in?", "a new task?")
    CLARIFY = "clarify"
    #: the next task of a to-do list being taught ("Complete the following tasks."), or its end
    LEARN_LIST_ITEM = "learn-list-item"
    #: the agent keeps a goal that holds (ch. 8.1.2): it waits for the world to change, for
    #: what it was told to wait for, or for "You are done." (not a question)
    KEEP_GOAL = "keep-goal"


class Satisfaction(StrEnum):
    ACTION_EVENT = "action-event"
    LEARNING_EVENT = "learning-event"


_QUESTIONS = {
    Purpose.LEARN_NEXT_GOAL: QuestionKind.NEXT_GOAL_OR_SUBTASK,
    Purpose.LEARN_NEXT_SUBTASK: QuestionKind.NEXT_SUBTASK,
    Purpose.GET_FIND_HELP: QuestionKind.FIND_HELP,
    Purpose.CLARIFY: QuestionKind.CLARIFICATION,
    Purpose.LEARN_LIST_ITEM: QuestionKind.LIST_ITEM,
}


@dataclass(frozen=True)
class Segment:
    purpose: Purpose
    satisfaction: Satisfaction
    task: Op | None = None
    #: Depth of the task segment the question is about (for questions).
    depth: int | None = None
    #: The entity the question is about (the one to find).
    about: str | None = None
    #: What a clarification question is about: the sentence in doubt, and what was asked.
    clarification: Clarification | None = None

    @property
    def question(self) -> QuestionKind | None:
        return _QUESTIONS.get(self.purpose)


class DiscourseStack:
    def __init__(self) -> None:
        self._segments: list[Segment] = []

    def push(self, segment: Segment) -> None:
        self._segments.append(segment)

    def pop(self) -> Segment:
        return self._segments.pop()

    @property
    def top(self) -> Segment | None:
        return self._segments[-1] if self._segments else None

    def satisfy(self, satisfaction: Satisfaction) -> None:
        """Pop segments satisfied by an event of this kind, from the top."""
        while self._segments and self._segments[-1].satisfaction is satisfaction:
            self._segments.pop()
            if satisfaction is Satisfaction.LEARNING_EVENT:
                break

    def clear(self) -> None:
        self._segments.clear()

    def __iter__(self) -> Iterator[Segment]:
        return iter(self._segments)

    def __len__(self) -> int:
        return len(self._segments)

    @property
    def waiting(self) -> Segment | None:
        """The question the agent is waiting on, if any."""
        top = self.top
        return top if top is not None and top.purpose is not Purpose.EXECUTE_TASK else None

    @property
    def clarifying(self) -> bool:
        """Whether the agent asked what the instructor's last sentence means."""
        top = self.top
        return top is not None and top.purpose is Purpose.CLARIFY

    def beneath(self) -> Segment | None:
        """The question waiting under a clarification (what the sentence in doubt answers)."""
        below = self._segments[-2] if len(self._segments) > 1 else None
        return below if below is not None and below.purpose is not Purpose.EXECUTE_TASK \
            else None
