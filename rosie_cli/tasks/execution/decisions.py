"""What the agent decided and why: one record per subtask chosen (the task and goal it was
for, how it was chosen, the rule that chose it, what was left of the plan), kept for the
explanations of the interaction layer ("Why did you open the fridge?", ``:why``)."""

from __future__ import annotations

from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.execution.decide import Choice, How
from rosie_cli.tasks.execution.stack import TaskSegment

#: how many decisions are kept (the oldest go first)
KEPT = 1000


@dataclass(frozen=True)
class Decision:
    """``op`` was chosen for ``task`` (a step of ``outer``, outermost first) while its goal
    was ``goal`` (the node) with ``desired`` (the goal's facts), by ``how``; ``rule``: the
    policy that preferred it; ``plan``: the steps of the plan still to come after it."""

    op: Op
    task: Op
    outer: tuple[Op, ...]
    goal: str
    desired: tuple[Fact, ...]
    how: How
    rule: str | None = None
    plan: tuple[Op, ...] = ()


class DecisionLog:
    def __init__(self) -> None:
        self._kept: deque[Decision] = deque(maxlen=KEPT)

    def record(self, segment: TaskSegment, choice: Choice) -> None:
        self._kept.append(Decision(choice.op, segment.op, segment.outer,
                                   segment.goal_handle, segment.desired, choice.how,
                                   choice.rule, tuple(segment.plan)))

    def latest(self) -> Iterator[Decision]:
        """The decisions, the last one first."""
        return reversed(self._kept)

    def clear(self) -> None:
        self._kept.clear()
