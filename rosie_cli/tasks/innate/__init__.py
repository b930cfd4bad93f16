"""The innate tasks, one module per family, and their registry."""

from __future__ import annotations

from rosie_cli.tasks.innate import (
    communication,
    finding,
    liquids,
    locking,
    manipulation,
    mental,
    movement,
    perception,
    steering,
    superlatives,
)
from rosie_cli.tasks.innate.base import MOTOR_PREFIX, AgentVariant, InnateTask

INNATE_TASKS: tuple[InnateTask, ...] = (
    *manipulation.TASKS, *movement.TASKS, *steering.TASKS, *perception.TASKS, *finding.TASKS,
    *communication.TASKS, *mental.TASKS, *liquids.TASKS,
    *locking.TASKS, *superlatives.TASKS,
)

BY_HANDLE: dict[str, InnateTask] = {t.handle: t for t in INNATE_TASKS}
BY_PRIMITIVE: dict[str, InnateTask] = {t.primitive: t for t in INNATE_TASKS
                                      if t.motor or t.motor_mapping or t.mental}
BY_WORD: dict[str, InnateTask] = {t.word: t for t in INNATE_TASKS}


def is_primitive(task: str) -> bool:
    return task.startswith(MOTOR_PREFIX)


__all__ = ["AgentVariant", "BY_HANDLE", "BY_PRIMITIVE", "BY_WORD", "INNATE_TASKS",
           "InnateTask", "is_primitive"]
