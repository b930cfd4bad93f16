"""The iterative-deepening planner on small problems: shortest plans, bounds, pruning."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, State, fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.tasks.planner import SEARCHES, Limits, Outcome, Problem


def counter_problem(goal: int, limits_ok: bool = True) -> Problem:
    """States count(n); ops inc (n+1) and dbl (2n)."""
    def successors(state: State) -> list[tuple[Op, State]]:
        (n,) = [int(f.args[0]) for f in state]
        out = []
        for name, value in (("dbl", 2 * n), ("inc", n + 1)):
            if value <= 64:
                out.append((Op(name, (Arg("arg1", str(n)),)), State([fact("count", str(value))])))
        return out
    return Problem(State([fact("count", "1")]), (fact("count", str(goal)),), successors)


def test_finds_a_shortest_plan() -> None:
    result = SEARCHES["iddfs"](counter_problem(8), Limits(max_depth=6))
    assert result.outcome is Outcome.FOUND
    assert [op.task for op in result.plan] == ["dbl", "dbl", "dbl"]


def test_goal_already_true_is_an_empty_plan() -> None:
    result = SEARCHES["iddfs"](counter_problem(1), Limits())
    assert result.outcome is Outcome.FOUND and result.plan == ()


def test_depth_bound_exhausts() -> None:
    result = SEARCHES["iddfs"](counter_problem(63), Limits(max_depth=3))
    assert result.outcome is Outcome.EXHAUSTED


def test_unreachable_goal_stops_early_when_nothing_was_cut_off() -> None:
    def successors(state: State) -> list[tuple[Op, State]]:
        return []
    problem = Problem(State([fact("a")]), (fact("b"),), successors)
    result = SEARCHES["iddfs"](problem, Limits(max_depth=10))
    assert result.outcome is Outcome.EXHAUSTED and result.depth == 1


def test_node_budget_times_out() -> None:
    result = SEARCHES["iddfs"](counter_problem(63), Limits(max_depth=12, max_nodes=20))
    assert result.outcome is Outcome.TIMEOUT


def test_preferred_ops_are_tried_first() -> None:
    # two ways of reaching the goal in one step; the preferred one wins
    goal = fact("done")
    a, b = Op("a"), Op("b")

    def successors(state: State) -> list[tuple[Op, State]]:
        return [(a, State([goal])), (b, State([goal, Fact("extra", ())]))]
    problem = Problem(State([fact("start")]), (goal,), successors, lambda s, ops: {b})
    result = SEARCHES["iddfs"](problem, Limits())
    assert result.plan == (b,)
