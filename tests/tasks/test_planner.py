"""The iterative-deepening planner on small problems: shortest plans, bounds, pruning."""

from __future__ import annotations

from dataclasses import replace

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


def test_node_budget_ends_the_search() -> None:
    result = SEARCHES["iddfs"](counter_problem(63), Limits(max_depth=12, max_nodes=20))
    assert result.outcome is Outcome.BUDGET and result.expanded == 21


def test_the_wall_clock_net_is_its_own_outcome() -> None:
    result = SEARCHES["iddfs"](counter_problem(63), Limits(max_depth=12, time_s=0.0))
    assert result.outcome is Outcome.TIMEOUT


def test_a_search_stops_when_the_person_asks() -> None:
    asked = iter([False] * 5 + [True] * 1000)
    problem = replace(counter_problem(63), interrupted=lambda: next(asked))
    result = SEARCHES["iddfs"](problem, Limits(max_depth=12, max_nodes=10_000))
    assert result.outcome is Outcome.STOPPED and result.expanded == 6


def test_preferred_ops_are_tried_first() -> None:
    # two ways of reaching the goal in one step; the preferred one wins
    goal = fact("done")
    a, b = Op("a"), Op("b")

    def successors(state: State) -> list[tuple[Op, State]]:
        return [(a, State([goal])), (b, State([goal, Fact("extra", ())]))]
    problem = Problem(State([fact("start")]), (goal,), successors, lambda s, ops: {b})
    result = SEARCHES["iddfs"](problem, Limits())
    assert result.plan == (b,)


def _space(executed_ask: bool = False, waiting: bool = True):
    from rosie_cli.memory.matcher import Condition
    from rosie_cli.memory.procedural import Rule, RuleKind, RuleStore
    from rosie_cli.memory.schema import Effect
    from rosie_cli.tasks.innate.base import executed_fact
    from rosie_cli.tasks.planner.operators import OperatorSpace

    ask = Op("ask1", (Arg("arg1", "?q"), Arg("arg2", "?p")))
    remember = Op("remember1", (Arg("arg1", "?a"), Arg("arg2", "?d")))
    rules = RuleStore()
    for rule in (
        Rule(RuleKind.SUBTASK_PROPOSAL, "p-ask", Condition(
            (fact("question", "?q"), fact("person", "?p")),
            ((executed_fact(ask),), (fact("busy", "?p"),))), task="t1", op=ask),
        Rule(RuleKind.SUBTASK_PROPOSAL, "p-rem", Condition(
            (fact("answer", "?a"), fact("yes", "?a"), fact("slot", "?d"))), task="t1",
            op=remember),
        Rule(RuleKind.ACTION_MODEL, "m-ask", op=Op("ask1", (Arg("arg1", "?a1"),
                                                           Arg("arg2", "?a2"))),
             effects=(Effect(add=(fact("answer", "y"), fact("yes", "y"))),)),
        Rule(RuleKind.ACTION_MODEL, "m-rem", op=Op("remember1", (Arg("arg1", "?a1"),
                                                                Arg("arg2", "?a2"))),
             effects=(Effect(add=(fact("desired", "?a1"),)),)),
    ):
        rules.add(rule)
    if waiting:  # waiting for a person ends their being busy: "busy" is not static
        wait = Op("wait1", (Arg("arg1", "?p"),))
        rules.add(Rule(RuleKind.SUBTASK_PROPOSAL, "p-wait", Condition((fact("person", "?p"),)),
                       task="t1", op=wait))
        rules.add(Rule(RuleKind.ACTION_MODEL, "m-wait", op=Op("wait1", (Arg("arg1", "?a1"),)),
                       effects=(Effect(delete=(fact("busy", "?a1"),)),)))
    start = [fact("question", "q"), fact("person", "p"), fact("slot", "d"), fact("busy", "p")]
    if executed_ask:
        start.append(executed_fact(Op("ask1", (Arg("arg1", "q"), Arg("arg2", "p")))))
    return OperatorSpace(rules, "t1", None), State(start)


def test_a_relaxed_look_ahead_tells_a_hopeless_goal_without_searching() -> None:
    from rosie_cli.tasks.planner.reachable import could_reach

    def holds(s: State) -> bool:
        return fact("desired", "y") in s

    space, start = _space()
    # ask, then remember the yes: reachable (the absence test "busy" is relaxed away)
    assert could_reach(space, start, holds, rounds=4)
    assert could_reach(space, start, holds, rounds=1)  # undecided in one round: search
    space, asked = _space(executed_ask=True)
    # ... but once asked (and no yes came), nothing the agent can do gives a yes
    assert not could_reach(space, asked, holds, rounds=10)
    # and when nothing it can do ends the person's being busy, it cannot ask at all: the
    # absence test of a static predicate is made as written
    space, start = _space(waiting=False)
    assert not could_reach(space, start, holds, rounds=10)
