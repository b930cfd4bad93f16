"""Iterative-deepening depth-first search over action models (ch. 6.3.3).

Depth limits grow one at a time, so the first plan found is a shortest one; a state already
reached with at least as much remaining depth is not expanded again. Children are ordered so
that ops whose predicted state satisfies more of the goal, and ops learned policies suggest,
come first; ties by the ops' order, so the search is deterministic.
"""

from __future__ import annotations

import time

from rosie_cli.memory.facts import State
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.planner.problem import Limits, Outcome, Problem, Result


class _Stop(Exception):
    """Raised inside the search when a limit is reached or the person asks to stop."""

    def __init__(self, outcome: Outcome) -> None:
        super().__init__(outcome.value)
        self.outcome = outcome


class _Search:
    def __init__(self, problem: Problem, limits: Limits) -> None:
        self.problem = problem
        self.limits = limits
        self.started = time.perf_counter()
        self.expanded = 0
        self.cut_off = False
        self._children: dict[State, list[tuple[Op, State]]] = {}
        self._goal_holds: dict[State, bool] = {}

    def run(self) -> Result:
        if self.problem.satisfied(self.problem.start):
            return self._result(Outcome.FOUND, (), 0)
        try:
            for depth in range(1, self.limits.max_depth + 1):
                self.cut_off = False
                plan = self._dls(self.problem.start, depth, {})
                if plan is not None:
                    return self._result(Outcome.FOUND, tuple(plan), depth)
                if not self.cut_off:
                    return self._result(Outcome.EXHAUSTED, (), depth)
        except _Stop as stop:
            return self._result(stop.outcome, (), 0)
        return self._result(Outcome.EXHAUSTED, (), self.limits.max_depth)

    def _satisfied(self, state: State) -> bool:
        found = self._goal_holds.get(state)
        if found is None:
            found = self._goal_holds[state] = self.problem.satisfied(state)
        return found

    def _dls(self, state: State, depth: int, seen: dict[State, int]) -> list[Op] | None:
        if self._satisfied(state):
            return []
        if depth == 0:
            self.cut_off = True
            return None
        if seen.get(state, -1) >= depth:
            return None
        seen[state] = depth
        for op, child in self._ordered(state):
            rest = self._dls(child, depth - 1, seen)
            if rest is not None:
                return [op, *rest]
        return None

    def _ordered(self, state: State) -> list[tuple[Op, State]]:
        cached = self._children.get(state)
        if cached is not None:
            return cached
        self._tick()
        children = [(op, child) for op, child in self.problem.successors(state) if child != state]
        preferred = self.problem.prefer(state, [op for op, _ in children])
        goal = self.problem.goal

        def key(item: tuple[Op, State]) -> tuple[int, int, int]:
            op, child = item
            return (-sum(1 for g in goal if g in child), 0 if op in preferred else 1,
                    self.problem.rank(op))

        ordered = sorted(children, key=key)
        self._children[state] = ordered
        return ordered

    def _tick(self) -> None:
        self.expanded += 1
        if self.expanded > self.limits.max_nodes:
            raise _Stop(Outcome.BUDGET)
        if self.problem.interrupted():
            raise _Stop(Outcome.STOPPED)
        if time.perf_counter() - self.started > self.limits.time_s:
            raise _Stop(Outcome.TIMEOUT)

    def _result(self, outcome: Outcome, plan: tuple[Op, ...], depth: int) -> Result:
        return Result(outcome, plan, self.expanded, time.perf_counter() - self.started, depth)


def search(problem: Problem, limits: Limits) -> Result:
    return _Search(problem, limits).run()
