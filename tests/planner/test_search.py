"""The searches of ``tasks/planner`` on the problems the agent searches in golden transcripts:
IDDFS's transposition table and state keys keep its plans and expand no more states than
pyperplan's breadth-first search when plans are as long; A* finds valid shortest plans; the
expansion's incremental proposals and predictions without dependency records are those of the
operator space."""

from __future__ import annotations

from dataclasses import replace
from functools import cache

import pytest

from rosie_cli.faces.scale_planner import ROOT, Searched, capture, compare, searched_in, world_of
from rosie_cli.faces.script import ScriptRunner, read_script
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind, RuleStore
from rosie_cli.memory.schema import Op
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.innate.base import EXECUTED
from rosie_cli.tasks.planner import SEARCHES, Limits, Outcome, Problem, Result
from rosie_cli.tasks.planner.expansion import Expansion
from rosie_cli.tasks.planner.ground_proposals import ground_proposals
from rosie_cli.tasks.planner.history import history_tested
from rosie_cli.tasks.planner.operators import OperatorSpace

SCRIPTS = ("move.script", "store.script", "office/deliver.script",
           "barracks/guard-first.script")


@cache
def _searched(script: str) -> tuple[Searched, ...]:
    return tuple(searched_in(ROOT / script))


def _expansion(problem: Problem) -> Expansion:
    """A fresh expansion like the search's (the rules have been learned from since: what it
    matched then is not what they match now)."""
    owner = getattr(problem.successors, "__self__", None)
    assert isinstance(owner, Expansion)
    ground = owner.ground and ground_proposals(owner.space, owner.start, owner.ground.reached)
    return Expansion(owner.space, owner.start, owner.failed, owner.circle, owner.history,
                     owner.relevant, ground, owner.useless)


def _replayed(problem: Problem, plan: tuple[Op, ...]) -> State:
    """The state ``plan`` leads to, each op one of the successors of the state before."""
    state = problem.start
    for op in plan:
        children = dict(problem.successors(state))
        assert op in children, f"{op} is not a step from here"
        state = children[op]
    return state


@pytest.mark.parametrize("script", SCRIPTS)
def test_no_more_states_than_breadth_first_search_for_plans_as_long(script: str) -> None:
    rows = [r for r in compare((script,)) if r["pyperplan_plan_length"] is not None]
    assert rows
    for r in rows:
        if r["plan_length"] == r["pyperplan_plan_length"]:
            assert int(str(r["states"])) <= int(str(r["pyperplan_states"])), r["problem"]


@pytest.mark.parametrize("script", SCRIPTS)
def test_keys_and_the_transposition_table_keep_the_plan(script: str) -> None:
    for found in _searched(script):
        plain = replace(found.problem, key=lambda s: s, alike=lambda s: s)
        before = SEARCHES["iddfs"](plain, Limits())
        now = SEARCHES["iddfs"](found.problem, Limits())
        assert before.outcome is now.outcome is found.result.outcome
        assert before.plan == now.plan == found.result.plan
        assert now.expanded <= before.expanded


@pytest.mark.parametrize("script", SCRIPTS)
def test_astar_finds_valid_shortest_plans(script: str) -> None:
    for found in _searched(script):
        if found.result.outcome is not Outcome.FOUND:
            continue
        result = SEARCHES["astar"](found.problem, Limits())
        assert result.outcome is Outcome.FOUND
        assert found.problem.satisfied(_replayed(found.problem, result.plan))
        assert len(result.plan) == len(found.result.plan)


@pytest.mark.parametrize("script", SCRIPTS[:2])
def test_incremental_proposals_and_predictions_are_the_spaces(script: str) -> None:
    for found in _searched(script):
        expansion = _expansion(found.problem)
        problem = replace(found.problem, successors=expansion.successors)
        space = expansion.space
        state = problem.start
        for op in found.result.plan:
            assert expansion.ops(state) == \
                [p.op for p in space.proposals(state)]
            ops = [op for op, _ in problem.successors(state)]
            assert expansion.prefer(state, ops) == {
                p.op for p, _ in space.preferred(state, [p for p in space.proposals(state)
                                                         if p.op in ops])}
            steps = {s.op: s for s in expansion.steps(state)}
            for child_op, child in problem.successors(state):
                modelled = space.model(state, child_op)
                assert modelled is not None
                assert child == modelled.application.state == steps[child_op].child
            state = dict(problem.successors(state))[op]


@pytest.mark.parametrize("script", SCRIPTS[:2])
def test_dependency_records_of_the_plan_found(script: str) -> None:
    """The records are built for the plan found, after the search, as the explanation
    builds them: the model's, for each step in the state before it."""
    for found in _searched(script):
        problem, space = found.problem, _expansion(found.problem).space
        state = problem.start
        for op in found.result.plan:
            modelled = space.model(state, op)
            assert modelled is not None
            assert space.predict(state, op) == modelled.application.state
            records = [modelled.why, *modelled.application.added.values(),
                       *modelled.application.deleted.values()]
            assert all(f in state for why in records for f in why.present)
            state = modelled.application.state
        assert problem.satisfied(state)


def test_astar_is_chosen_by_configuration() -> None:
    script = ROOT / "store.script"
    session = Session(SessionConfig(world=world_of(script),
                                    agent=AgentConfig(search="astar")))
    try:
        with capture("astar") as caught, capture("iddfs") as other:
            ScriptRunner(session).run(read_script(script))
    finally:
        session.close()
    assert caught and not other
    assert all(c.result.outcome is Outcome.FOUND for c in caught)


def test_a_changed_state_is_indexed_from_its_parent_when_asked() -> None:
    parent = State([Fact("on", ("a", "b")), Fact("on", ("c", "b")), Fact("clear", ("a",))])
    parent.indexed()
    child = parent.changed(add=[Fact("on", ("d", "b"))], delete=[Fact("on", ("a", "b"))])
    grandchild = child.changed(add=[Fact("clear", ("d",))])
    assert child.is_indexed() and grandchild.is_indexed()
    assert grandchild.named("on") == (Fact("on", ("c", "b")), Fact("on", ("d", "b")))
    assert grandchild.named_first("clear", "d") == (Fact("clear", ("d",)),)
    fresh = State(grandchild.facts)
    assert {n: set(fresh.named(n)) for n in fresh.names()} == \
        {n: set(grandchild.named(n)) for n in grandchild.names()}


def test_history_is_kept_where_a_condition_tests_it() -> None:
    def rule(*negated: Fact) -> Rule:
        return Rule(RuleKind.SUBTASK_PROPOSAL, "r", Condition((Fact("a", ("?x",)),),
                                                              (negated,)), op=Op("t1"))

    assert history_tested([rule(Fact("b", ("?x",)))], ()) == ()
    tested = Fact(EXECUTED, ("t1", "arg1", "", "?x"))
    assert history_tested([rule(tested)], ()) == (tested,)
    assert history_tested([], (Fact(EXECUTED, ("t2",)),)) == (Fact(EXECUTED, ("t2",)),)
    assert history_tested([rule(Fact(EXECUTED, ("?t", "?x")))], ()) is None
    space = OperatorSpace(RuleStore(), "t0", None)
    start = State([Fact("a", ("e1",))])
    expansion = Expansion(space, start, set(), set(), (tested,))
    kept = start.changed(add=[Fact(EXECUTED, ("t1", "arg1", "", "e1"))])
    other = start.changed(add=[Fact(EXECUTED, ("t1", "arg1", "", "e1", "arg2", "on", "e2")),
                               Fact(EXECUTED, ("t3", "arg1", "", "e1"))])
    assert expansion.key(kept) != expansion.key(start) == expansion.key(other)


def test_a_search_pauses_the_cyclic_collector_and_always_gives_it_back(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """While a search runs the collector is off; after it, it is on again, whether the
    search ended or raised (Ctrl-C); and one turned off by its caller stays off."""
    import gc

    from rosie_cli.tasks.planner import run_search

    seen: list[bool] = []

    def observing(problem: Problem, limits: Limits) -> Result:
        seen.append(gc.isenabled())
        if problem.goal:
            raise KeyboardInterrupt
        return SEARCHES["iddfs"](problem, limits)

    monkeypatch.setitem(SEARCHES, "observing", observing)
    start = State([Fact("here", ("a",))])
    problem = Problem(start, (), lambda s: [])
    assert gc.isenabled()
    run_search("observing", problem, Limits())
    with pytest.raises(KeyboardInterrupt):
        run_search("observing", replace(problem, goal=(Fact("there", ("a",)),)), Limits())
    assert seen == [False, False] and gc.isenabled()
    gc.disable()
    try:
        run_search("observing", problem, Limits())
        assert not gc.isenabled()
    finally:
        gc.enable()
