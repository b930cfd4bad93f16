"""A planning problem over action models, and the result of a search (one search per file in
this package, named in the registry of ``rosie_cli.tasks.planner``)."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from enum import StrEnum

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.tcn import GoalMode


@dataclass(frozen=True)
class Limits:
    """Bounds on one search: plan depth, expanded states, and wall time.

    The state budget is the only bound that ends a hopeless search, so the outcome does not
    depend on the machine's speed (same script, same trace). The wall-clock limit is a safety
    net far above what the budget takes (about a second on a slow machine); when it fires, the
    agent says so as a failure of its own (``Outcome.TIMEOUT``).
    """

    max_depth: int = 10
    max_nodes: int = 1000
    time_s: float = 120.0


@dataclass(frozen=True)
class Step:
    """One op applicable in a state, as the action models ground it there (for export, not
    for search): the state it leads to, the facts its proposal and model matched, the
    conjunctions the outcome depends on (partly ground: the rest of their variables are
    local), and what it adds and deletes."""

    op: Op
    child: State
    needs: tuple[Fact, ...] = ()
    #: conjunctions whose every instance keeps the truth it has here (tested absent by a
    #: proposal or model; the conditions of effects for every match)
    absent: tuple[tuple[Fact, ...], ...] = ()
    #: every fact the model adds and deletes here, whether or not it holds already
    add: tuple[Fact, ...] = ()
    delete: tuple[Fact, ...] = ()


@dataclass(frozen=True)
class Grounding:
    """What a problem is made of beyond its callbacks, so that it can be written down (as
    PDDL, ``planner/pddl.py``): every step from a state, and how the goal holds (its mode;
    ``pattern``: any match of it, for a goal with imagined arguments)."""

    steps: Callable[[State], list[Step]]
    mode: GoalMode = GoalMode.ACHIEVE
    pattern: Condition | None = None
    max_depth: int = 10


@dataclass(frozen=True)
class Problem:
    """Find a sequence of ops from ``start`` until every ``goal`` fact holds.

    ``successors(state)`` lists the applicable ops with the state each leads to (the action
    model's prediction); ops without a model are not listed. ``prefer(state, ops)`` returns the
    ops learned policies already suggest, tried first.
    """

    start: State
    goal: tuple[Fact, ...]
    successors: Callable[[State], list[tuple[Op, State]]]
    prefer: Callable[[State, list[Op]], set[Op]] = field(default=lambda s, ops: set())
    #: when the goal holds, if not simply when all its facts do
    test: Callable[[State], bool] | None = None
    #: which ops to try first, all else equal (lower first)
    rank: Callable[[Op], int] = field(default=lambda op: 0)
    #: whether the person asked to stop (Ctrl-C): checked at every expanded state
    interrupted: Callable[[], bool] = field(default=lambda: False)
    #: the problem as data, for export (None: a problem made without one)
    grounding: Grounding | None = None
    #: what a state is known by: states with one key have the same successors (by op, in
    #: the same order), preference and goal test (the facts without untested history)
    key: Callable[[State], Hashable] = field(default=lambda s: s)
    #: what a state is alike others in: alike states have the same shortest plan to the goal
    #: (their facts that can matter to it), so a search prunes one reached no shallower
    alike: Callable[[State], Hashable] = field(default=lambda s: s)
    #: steps at least left to the goal (a heuristic that never over-estimates), for a
    #: heuristic search; None: unreachable
    estimate: Callable[[State], int | None] = field(default=lambda s: 0)
    #: whether a plan of at most n steps could reach the goal from a state (a relaxed
    #: look-ahead: False only when none can), tried by a depth-bounded search with few
    #: steps left
    within: Callable[[State, int], bool] = field(default=lambda s, n: True)
    #: the fewest steps that follow an op in any shortest plan (None: it is in none), so a
    #: depth-bounded search with fewer left does not try it (``relevance.steps_after``)
    after: Callable[[Op], int | None] = field(default=lambda op: 0)
    #: the seconds it took to make the problem (the relaxed look-ahead and the relevance
    #: analysis: a classical planner's grounding), outside the search's own
    prepared_s: float = 0.0

    def satisfied(self, state: State) -> bool:
        if self.test is not None:
            return self.test(state)
        return all(g in state for g in self.goal)


class Outcome(StrEnum):
    FOUND = "found"
    EXHAUSTED = "exhausted"
    #: the state budget ran out (the bound that ends a hopeless search)
    BUDGET = "over budget"
    #: the wall-clock safety net fired (not expected: the budget comes first)
    TIMEOUT = "timeout"
    #: the person asked the agent to stop
    STOPPED = "stopped"


@dataclass(frozen=True)
class Result:
    outcome: Outcome
    plan: tuple[Op, ...] = ()
    expanded: int = 0
    elapsed_s: float = 0.0
    depth: int = 0
