"""What can matter to a goal (tasks/planner/ground_relevance.py, tasks/planner/relevance.py)
and the relaxed look-ahead's tests of a state (tasks/planner/reachable.py), in a small
hand-made space and on the problems the agent searches in golden transcripts (caught at the
search registry)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from rosie_cli.faces.scale_planner import ROOT, searched_in
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind, RuleStore
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.tasks.planner import Outcome
from rosie_cli.tasks.planner.ground_proposals import ground_proposals
from rosie_cli.tasks.planner.ground_relevance import ground_relevance
from rosie_cli.tasks.planner.operators import OperatorSpace
from rosie_cli.tasks.planner.reachable import relaxed_look_ahead, relaxed_within
from rosie_cli.tasks.planner.relevance import relevance


def fact(name: str, *args: str) -> Fact:
    return Fact(name, args)


def _rule(kind: RuleKind, name: str, op: Op, condition: Condition = Condition(),
          *effects: Effect) -> Rule:
    return Rule(kind, name, condition, task="t1" if kind is RuleKind.SUBTASK_PROPOSAL else None,
                op=op, effects=effects)


def _kitchen() -> tuple[OperatorSpace, State]:
    """Look at anything; go to a room; pick up a thing in the room you are in; put what you
    hold into the fridge. Looking and going to the hall change nothing a goal of the fridge
    tests: the hall is not where the mug is."""
    x, r = "?x", "?r"
    rules = RuleStore()
    for rule in (
        _rule(RuleKind.SUBTASK_PROPOSAL, "p-look", Op("look1", (Arg("arg1", x),)),
              Condition((fact("object", x),))),
        _rule(RuleKind.ACTION_MODEL, "m-look", Op("look1", (Arg("arg1", x),)), Condition(),
              Effect(add=(fact("seen", x),))),
        _rule(RuleKind.SUBTASK_PROPOSAL, "p-go", Op("go1", (Arg("arg1", r),)),
              Condition((fact("room", r),), ((fact("at", r),),))),
        _rule(RuleKind.ACTION_MODEL, "m-go", Op("go1", (Arg("arg1", r),)),
              Condition((fact("at", "?old"),)),
              Effect(add=(fact("at", r),), delete=(fact("at", "?old"),))),
        _rule(RuleKind.SUBTASK_PROPOSAL, "p-pick", Op("pick1", (Arg("arg1", x),)),
              Condition((fact("object", x), fact("in", x, r), fact("at", r)))),
        _rule(RuleKind.ACTION_MODEL, "m-pick", Op("pick1", (Arg("arg1", x),)), Condition(),
              Effect(add=(fact("held", x),))),
        _rule(RuleKind.SUBTASK_PROPOSAL, "p-put", Op("put1", (Arg("arg1", x),)),
              Condition((fact("held", x),))),
        _rule(RuleKind.ACTION_MODEL, "m-put", Op("put1", (Arg("arg1", x),)), Condition(),
              Effect(add=(fact("in", x, "fridge"),), delete=(fact("held", x),))),
    ):
        rules.add(rule)
    start = State([fact("object", "mug"), fact("in", "mug", "kitchen"), fact("room", "kitchen"),
                   fact("room", "hall"), fact("at", "hall"), fact("object", "spoon"),
                   fact("in", "spoon", "hall")])
    return OperatorSpace(rules, "t1", None), start


def op(task: str, value: str) -> Op:
    return Op(task, (Arg("arg1", value),))


def test_ground_relevance_layers_the_ops_that_can_matter() -> None:
    space, start = _kitchen()
    reached = relaxed_look_ahead(space, start, lambda s: False, 10)
    relevant = ground_relevance(space, (fact("in", "mug", "fridge"),),
                                ground_proposals(space, start, reached))
    assert relevant.after(op("put1", "mug")) == 0
    assert relevant.after(op("pick1", "mug")) == 1
    assert relevant.after(op("go1", "kitchen")) == 2
    # going to the hall leaves the kitchen (it deletes at(kitchen)): relevant as well
    assert relevant.after(op("go1", "hall")) == 2
    # looking changes only seen(), which nothing tests; the spoon's steps are of no use
    assert relevant.after(op("look1", "mug")) is None
    assert relevant.after(op("put1", "spoon")) is None
    assert relevant.after(op("pick1", "spoon")) is None
    assert not relevant.matters(fact("seen", "mug"))
    assert not relevant.matters(fact("held", "spoon"))
    assert relevant.matters(fact("at", "kitchen")) and relevant.matters(fact("held", "mug"))
    # by name, every held and every look is alike: nothing is left out but seen()
    by_name = relevance(space, (fact("in", "mug", "fridge"),))
    assert by_name is not None and by_name.matters(fact("held", "spoon"))
    assert by_name.after(op("pick1", "spoon")) == 1


def test_the_relaxed_look_ahead_counts_the_steps_a_plan_needs_at_least() -> None:
    space, start = _kitchen()
    goal = fact("in", "mug", "fridge")

    def after(task: str) -> int | None:
        return {"put1": 0, "pick1": 1, "go1": 2}.get(task)

    def holds(s: State) -> bool:
        return goal in s
    assert not relaxed_within(space, start, holds, 2, after)
    assert relaxed_within(space, start, holds, 3, after)  # go, pick, put
    # a round has only the tasks that can be that far from the end: with going said to be in
    # no plan, or to need three steps after it, three are not enough
    assert not relaxed_within(space, start, holds, 3, lambda t: None if t == "go1" else 0)
    assert not relaxed_within(space, start, holds, 3,
                              lambda t: {"put1": 0, "pick1": 1, "go1": 3}.get(t))
    assert relaxed_within(space, start, holds, 3, lambda t: 0)  # every task in every round


def test_a_step_that_only_adds_what_it_needs_changes_nothing() -> None:
    """Recalling what is preferred, proposed only where it is known already, adds it again
    (and that something was recalled, which nothing tests): in no shortest plan. Forgetting
    it, which needs it as well, takes it away: relevant."""
    p = "?p"
    rules = RuleStore()
    for rule in (
        _rule(RuleKind.SUBTASK_PROPOSAL, "p-recall", Op("recall1", (Arg("arg1", p),)),
              Condition((fact("preferred", p),))),
        _rule(RuleKind.ACTION_MODEL, "m-recall", Op("recall1", (Arg("arg1", p),)), Condition(),
              Effect(add=(fact("preferred", p), fact("recalled", p)))),
        _rule(RuleKind.SUBTASK_PROPOSAL, "p-forget", Op("forget1", (Arg("arg1", p),)),
              Condition((fact("preferred", p),))),
        _rule(RuleKind.ACTION_MODEL, "m-forget", Op("forget1", (Arg("arg1", p),)), Condition(),
              Effect(delete=(fact("preferred", p),))),
        _rule(RuleKind.SUBTASK_PROPOSAL, "p-serve", Op("serve1", (Arg("arg1", p),)),
              Condition((fact("drink", p),), ((fact("preferred", p),),))),
        _rule(RuleKind.ACTION_MODEL, "m-serve", Op("serve1", (Arg("arg1", p),)), Condition(),
              Effect(add=(fact("served", p),))),
    ):
        rules.add(rule)
    space = OperatorSpace(rules, "t1", None)
    start = State([fact("drink", "tea"), fact("preferred", "tea")])
    reached = relaxed_look_ahead(space, start, lambda s: False, 10)
    relevant = ground_relevance(space, (fact("served", "tea"),),
                                ground_proposals(space, start, reached))
    assert relevant.after(op("serve1", "tea")) == 0
    assert relevant.after(op("forget1", "tea")) == 1
    assert relevant.after(op("recall1", "tea")) is None


@pytest.mark.parametrize("script", ["move.script", "store.script", "office/deliver.script",
                                    "modifiers-kitchen/move-variations.script"])
def test_every_step_of_a_plan_found_is_as_relevant_as_its_place_says(script: str) -> None:
    """A plan found is a shortest one: its step n from the end changes what the goal or a
    later step tests, so it is relevant with at most n - 1 steps after it."""
    checked = 0
    for found in searched_in(ROOT / script):
        if found.result.outcome is not Outcome.FOUND:
            continue
        plan = found.result.plan
        for i, step in enumerate(plan):
            after = found.problem.after(step)
            assert after is not None and after <= len(plan) - i - 1, (script, plan, step)
        checked += 1
    assert checked


@pytest.mark.parametrize("script", ["store.script", "office/serve.script",
                                    "modifiers-kitchen/test4.script"])
def test_what_relevance_prunes_leaves_the_first_plan_found_as_it_was(
        script: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """The same search without what relevance and the look-ahead cut (every op predicted and
    tried, every state by its own key, no state tested before it is expanded) finds the same
    plan, with at least as many states: each problem searched both ways when the agent
    searches it (later, what the agent has learned since would order the steps otherwise)."""
    from dataclasses import replace

    from rosie_cli.tasks.planner import SEARCHES, Limits, Problem, Result, iddfs
    from rosie_cli.tasks.planner.expansion import Expansion
    pairs: list[tuple[Result, Result]] = []

    def both(problem: Problem, limits: Limits) -> Result:
        used = problem.successors.__self__  # type: ignore[attr-defined]
        every = Expansion(used.space, used.start, used.failed, used.circle, used.history,
                          used.relevant, used.ground)
        plain = replace(problem, successors=every.successors, prefer=every.prefer,
                        key=every.key, after=lambda op: 0, within=lambda s, n: True,
                        alike=every.key)
        found = iddfs.search(problem, limits)
        pairs.append((found, iddfs.search(plain, limits)))
        return found
    monkeypatch.setitem(SEARCHES, "iddfs", both)
    searched_in(ROOT / script)
    assert pairs
    for found, again in pairs:
        assert again.outcome is found.outcome and again.plan == found.plan
        assert again.expanded >= found.expanded
    assert any(again.expanded > found.expanded for found, again in pairs)


_REL_TERMS = ["a", "b", "?x", "?y"]
_REL_FACTS = st.builds(lambda n, args: Fact(n, tuple(args)),
                       st.sampled_from(["on", "open", "?r"]),
                       st.lists(st.sampled_from(_REL_TERMS), min_size=1, max_size=2))


@given(st.lists(_REL_FACTS, max_size=6), st.lists(_REL_FACTS, min_size=1, max_size=6))
def test_patterns_overlap_a_fact_as_any_one_of_them_does(
        patterns: list[Fact], facts: list[Fact]) -> None:
    """The summary of a name's patterns (one of variables only, the ground ones, the rest)
    says what comparing the fact with each pattern says, of ground facts and patterns, asked
    before and after more patterns are added."""
    from rosie_cli.tasks.planner.ground_relevance import Patterns, _overlap

    found = Patterns()
    half = len(patterns) // 2
    for p in patterns[:half]:
        found.add(p)
    for f in facts:
        assert found.overlaps(f) == any(_overlap(f, p) for p in patterns[:half])
    for p in patterns[half:]:
        found.add(p)
    for f in facts:
        assert found.overlaps(f) == any(_overlap(f, p) for p in patterns)


@given(st.lists(_REL_FACTS, max_size=6), st.lists(
    st.builds(lambda n, args: Fact(n, tuple(args)), st.sampled_from(["on", "open"]),
              st.lists(st.sampled_from(["a", "b"]), min_size=1, max_size=2)), max_size=6))
def test_a_ground_fact_matters_as_it_overlaps(patterns: list[Fact], facts: list[Fact]) -> None:
    from rosie_cli.tasks.planner.ground_relevance import Patterns

    found = Patterns()
    for p in patterns:
        found.add(p)
    assert [found.matters(f) for f in facts] == [found.overlaps(f) for f in facts]
