"""Iterative-deepening depth-first search over action models (ch. 6.3.3).

Depth limits grow one at a time, so the first plan found is a shortest one. States are known
by their key (``Problem.key``: states with one key have the same futures) and two tables
prune them:

- within an iteration, a state already reached with at least as much remaining depth is not
  expanded again (what is under it was searched, and held no plan);
- across iterations (a transposition table), a state reached deeper than the shallowest depth
  it was ever reached at is not expanded: in the first iteration that finds a plan, every
  state on every plan is at its least depth (else a shorter plan exists, found by an earlier
  iteration), and every state at its least depth is still reached there, so the plan found
  first, and whether the depth was cut off, are what they were without the table.

An op that is in no shortest plan with the steps left (``Problem.after``) is not tried; the
first plan found is still the first shortest one, as every step of a shortest plan passes.

Children are ordered so that ops whose predicted state satisfies more of the goal, and ops
learned policies suggest, come first; ties by the ops' order, so the search is deterministic.
"""

from __future__ import annotations

from collections.abc import Hashable

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.planner.budget import Budget, Stop
from rosie_cli.tasks.planner.problem import Limits, Outcome, Problem, Result

#: the steps left at most for which a state is first tested by the relaxed look-ahead (with
#: more, it is dearer than it saves: it rarely finds such a state hopeless), once a search
#: has expanded this many states (a small search costs less than the tests would)
LOOK_AHEAD = 1
LOOK_AHEAD_PAST = 24


class _Search:
    def __init__(self, problem: Problem, limits: Limits) -> None:
        self.problem = problem
        self.limits = limits
        self.budget = Budget(problem, limits)
        self.cut_off = False
        self._children: dict[Hashable, list[tuple[Op, State]]] = {}
        self._goal_holds: dict[Hashable, bool] = {}
        #: the least depth each state (by what it is alike others in) was reached at, in any
        #: iteration
        self._least: dict[Hashable, int] = {}
        #: the problem's callbacks, asked of every state and step
        self._key, self._alike, self._after = problem.key, problem.alike, problem.after
        #: the goal's facts, as a set where none is twice (a child's count of them is then
        #: one intersection)
        goal = problem.goal
        self._goal: frozenset[Fact] | tuple[Fact, ...] = \
            frozenset(goal) if len(set(goal)) == len(goal) else goal

    def run(self) -> Result:
        start = self.problem.start
        if self._satisfied(start, self._key(start)):
            return self.budget.result(Outcome.FOUND)
        try:
            for depth in range(1, self.limits.max_depth + 1):
                self.cut_off = False
                plan = self._dls(self.problem.start, 0, depth, {})
                if plan is not None:
                    return self.budget.result(Outcome.FOUND, tuple(plan), depth)
                if not self.cut_off:
                    return self.budget.result(Outcome.EXHAUSTED, (), depth)
        except Stop as stop:
            return self.budget.result(stop.outcome)
        return self.budget.result(Outcome.EXHAUSTED, (), self.limits.max_depth)

    def _satisfied(self, state: State, key: Hashable) -> bool:
        found = self._goal_holds.get(key)
        if found is None:
            found = self._goal_holds[key] = self.problem.satisfied(state)
        return found

    def _dls(self, state: State, reached: int, depth: int,
             seen: dict[Hashable, int]) -> list[Op] | None:
        """A plan from ``state`` of at most ``depth`` steps (at least one; a state with none
        left is a leaf, :meth:`_leaf`), or None."""
        key = self._key(state)
        if self._satisfied(state, key):
            return []
        alike = self._alike(state)
        least = self._least.get(alike)
        if least is not None and least < reached:
            return None
        self._least[alike] = reached
        if seen.get(alike, -1) >= depth:
            return None
        seen[alike] = depth
        if depth <= LOOK_AHEAD and self.budget.expanded >= LOOK_AHEAD_PAST and \
                not self.problem.within(state, depth):
            self.cut_off = True  # a plan with more steps left may still be
            return None
        for op, child in self._ordered(state, key):
            if self._skipped(op, child, reached + 1, depth):
                continue
            if depth == 1:  # a leaf: reached, and its goal tested
                if self._leaf(child, reached + 1):
                    return [op]
                continue
            rest = self._dls(child, reached + 1, depth - 1, seen)
            if rest is not None:
                return [op, *rest]
        return None

    def _leaf(self, state: State, reached: int) -> bool:
        """:meth:`_dls` of a state with no steps left: whether the goal holds there (else
        the depth cut a search off, and the least depth it was reached at is kept)."""
        if self._satisfied(state, self._key(state)):
            return True
        self.cut_off = True
        self._reach(state, reached)
        return False

    def _reach(self, state: State, reached: int) -> None:
        """Keep the least depth ``state`` (by what it is alike others in) was reached at."""
        alike = self._alike(state)
        least = self._least.get(alike)
        if least is None or least > reached:
            self._least[alike] = reached

    def _skipped(self, op: Op, child: State, reached: int, depth: int) -> bool:
        """Whether ``op`` is in no shortest plan with ``depth`` steps left. The state it
        leads to is still reached there: its least depth is kept, as if it were visited (so
        no state is expanded that would have been pruned without the cut)."""
        after = self._after(op)
        if after is not None and after < depth:
            return False
        if after is not None:
            self.cut_off = True  # in one only with more steps left
        if not self._satisfied(child, self._key(child)):
            self._reach(child, reached)
        return True

    def _ordered(self, state: State, key: Hashable) -> list[tuple[Op, State]]:
        cached = self._children.get(key)
        if cached is not None:
            return cached
        self.budget.tick()
        facts = state.facts
        children = [(op, child) for op, child in self.problem.successors(state)
                    if child.facts != facts]
        preferred = self.problem.prefer(state, [op for op, _ in children])
        goal, rank = self._goal, self.problem.rank

        def order(item: tuple[Op, State]) -> tuple[int, int, int]:
            op, child = item
            return (-len(goal & child.facts) if isinstance(goal, frozenset) else
                    -sum(1 for g in goal if g in child), 0 if op in preferred else 1, rank(op))

        ordered = sorted(children, key=order)
        self._children[key] = ordered
        return ordered


def search(problem: Problem, limits: Limits) -> Result:
    return _Search(problem, limits).run()
