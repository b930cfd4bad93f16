"""A* over action models, with the relaxed look-ahead as its heuristic (``Problem.estimate``:
the rounds before the goal could hold if nothing were ever deleted; it never over-estimates,
so the first plan found is a shortest one, but not always the one IDDFS finds first).

For large problems: a state is expanded once (by key, ``Problem.key``), the most promising
first (least ``reached + estimate``; then the deeper, then the order it was found in, so the
search is deterministic). A state the estimate finds hopeless is never queued, nor a step
in no shortest plan (``Problem.after``). Chosen by
configuration (``AgentConfig.search = "astar"``); IDDFS stays the default.
"""

from __future__ import annotations

import heapq
from collections.abc import Hashable

from rosie_cli.memory.facts import State
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.planner.budget import Budget, Stop
from rosie_cli.tasks.planner.problem import Limits, Outcome, Problem, Result

#: (reached + estimate, -reached, order found, reached, state, ops to it)
_Entry = tuple[int, int, int, int, State, tuple[Op, ...]]


class _Search:
    def __init__(self, problem: Problem, limits: Limits) -> None:
        self.problem = problem
        self.limits = limits
        self.budget = Budget(problem, limits)
        self.queue: list[_Entry] = []
        self.found = 0
        #: the least depth each state was queued at
        self.least: dict[Hashable, int] = {}

    def run(self) -> Result:
        try:
            self._push(self.problem.start, 0, ())
            while self.queue:
                _, _, _, reached, state, plan = heapq.heappop(self.queue)
                if self.least.get(self.problem.alike(state), reached) < reached:
                    continue  # queued again, shallower, since
                if self.problem.satisfied(state):
                    return self.budget.result(Outcome.FOUND, plan, reached)
                if reached < self.limits.max_depth:
                    self._expand(state, reached, plan)
        except Stop as stop:
            return self.budget.result(stop.outcome)
        return self.budget.result(Outcome.EXHAUSTED, (), self.limits.max_depth)

    def _expand(self, state: State, reached: int, plan: tuple[Op, ...]) -> None:
        self.budget.tick()
        children = [(op, child) for op, child in self.problem.successors(state)
                    if child != state and self.problem.after(op) is not None]
        for op, child in sorted(children, key=lambda item: self.problem.rank(item[0])):
            self._push(child, reached + 1, (*plan, op))

    def _push(self, state: State, reached: int, plan: tuple[Op, ...]) -> None:
        key = self.problem.alike(state)
        if self.least.get(key, reached + 1) <= reached:
            return
        estimate = self.problem.estimate(state)
        if estimate is None:
            return
        self.least[key] = reached
        self.found += 1
        heapq.heappush(self.queue, (reached + estimate, -reached, self.found, reached, state,
                                    plan))


def search(problem: Problem, limits: Limits) -> Result:
    return _Search(problem, limits).run()
