"""What bounds every search: the expanded states (the budget), the person asking to stop,
and the wall-clock safety net; and the result a search returns."""

from __future__ import annotations

import time

from rosie_cli.memory.schema import Op
from rosie_cli.tasks.planner.problem import Limits, Outcome, Problem, Result


class Stop(Exception):
    """Raised inside a search when a limit is reached or the person asks to stop."""

    def __init__(self, outcome: Outcome) -> None:
        super().__init__(outcome.value)
        self.outcome = outcome


class Budget:
    """Counts expanded states; :meth:`tick` raises :class:`Stop` past a limit."""

    def __init__(self, problem: Problem, limits: Limits) -> None:
        self.problem = problem
        self.limits = limits
        self.started = time.perf_counter()
        self.expanded = 0

    def tick(self) -> None:
        self.expanded += 1
        if self.expanded > self.limits.max_nodes:
            raise Stop(Outcome.BUDGET)
        if self.problem.interrupted():
            raise Stop(Outcome.STOPPED)
        if time.perf_counter() - self.started > self.limits.time_s:
            raise Stop(Outcome.TIMEOUT)

    def result(self, outcome: Outcome, plan: tuple[Op, ...] = (), depth: int = 0) -> Result:
        return Result(outcome, plan, self.expanded, time.perf_counter() - self.started, depth)
