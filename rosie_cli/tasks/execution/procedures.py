"""Running innate procedures: the next step of a task whose innate knowledge is code."""

from __future__ import annotations

from rosie_cli.memory.schema import Op
from rosie_cli.tasks.execution.runtime import Runtime
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.innate import BY_HANDLE
from rosie_cli.tasks.innate.hooks import ProcedureView, Step
from rosie_cli.world.types import Box


class Procedures:
    def __init__(self, runtime: Runtime) -> None:
        self.rt = runtime

    @staticmethod
    def runs(task: str) -> bool:
        """Whether the task's steps come from a procedure (which decides its own repeats)."""
        innate = BY_HANDLE.get(task)
        return innate is not None and innate.procedure is not None

    def _where(self, handle: str) -> Box | None:
        memory = self.rt.memory
        return memory.entity(handle).box if handle in memory else None

    def step(self, segment: TaskSegment) -> Op | Step | None:
        """The procedure's next step for this task, or None if it has no procedure (or no
        step to propose, so the usual decision applies)."""
        innate = BY_HANDLE.get(segment.task)
        if innate is None or innate.procedure is None:
            return None
        limit = self.rt.config.max_failures
        failed = frozenset(op for op, n in segment.failures.items() if n >= limit)
        view = ProcedureView(segment.op, tuple(segment.executed),
                             self.rt.state_with(segment.context()), self.rt.building,
                             self.rt.body.anchoring.robot, segment.start_state, failed,
                             self._where)
        step = innate.procedure(view)
        return Step.FAILED if isinstance(step, Op) and step in failed else step
