"""Action models and policies ground once per op (``tasks/planner/grounded.py``) do what the matcher
does: on the problems the agent searches in golden transcripts, every state within a few
steps of the start has the same successors, in the same order, as the operator space's own
proposals and predictions give; states made of random parts of those states are changed and
preferred alike; and proposals are sorted as ops compare."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rosie_cli.faces.scale_planner import ROOT, Searched, searched_in
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.tasks.ends import clause_model
from rosie_cli.tasks.planner.expansion import Expansion
from rosie_cli.tasks.planner.ground_proposals import ground_proposals
from rosie_cli.tasks.planner.grounded import (
    Conditional,
    ground_change,
    ground_in,
    ground_models,
)
from rosie_cli.tasks.planner.operators import op_order

SCRIPTS = ("store.script", "office/deliver.script", "modifiers-kitchen/clear-plates.script")
_CAUGHT: dict[str, list[Searched]] = {}


def _caught(script: str) -> list[Searched]:
    if script not in _CAUGHT:
        _CAUGHT[script] = searched_in(ROOT / script)
    return _CAUGHT[script]


def _by_matcher(expansion: Expansion, state: State) -> list[tuple[Op, State]]:
    space = expansion.space
    out = []
    for p in space.proposals(state):
        if p.op in expansion.failed or (state is expansion.start and p.op in expansion.circle):
            continue
        child = space.predict(state, p.op)
        if child is not None:
            out.append((p.op, child))
    return out


def _reached(expansion: Expansion, depth: int) -> list[State]:
    frontier, seen = [expansion.start], [expansion.start]
    for _ in range(depth):
        frontier = [c for s in frontier for _, c in expansion.successors(s)]
        seen += frontier
    return seen


def _expansion(searched: Searched) -> Expansion:
    """An expansion like the search's, its proposals ground again (the rules have been
    learned from since the search), predicting every op (useless ones too)."""
    used = searched.problem.successors.__self__  # type: ignore[attr-defined]
    assert used.ground is not None
    ground = ground_proposals(used.space, used.start, used.ground.reached)
    return Expansion(used.space, used.start, used.failed, used.circle, used.history,
                     used.relevant, ground)


@pytest.mark.parametrize("script", SCRIPTS)
def test_successors_are_the_matchers_state_by_state(script: str) -> None:
    caught = _caught(script)
    assert caught
    for searched in caught:
        expansion = _expansion(searched)
        for state in _reached(expansion, 2):
            assert expansion.successors(state) == _by_matcher(expansion, state)


@pytest.mark.parametrize("script", (*SCRIPTS, "branches.script", "office/serve.script"))
def test_ground_proposals_are_the_matchers_in_every_state_a_search_reaches(script: str
                                                                            ) -> None:
    """Within three steps of each start: the same ops, in the same order, as the operator
    space matches, found by the ground instances (every such state's facts are reachable)
    and, after a step, by testing again only the instances the step concerns."""
    states = 0
    for searched in _caught(script):
        expansion = _expansion(searched)
        assert expansion.ground is not None
        for state in _reached(expansion, 3):
            assert expansion.ground.covers(state)
            assert expansion.ops(state) == [p.op for p in expansion.space.proposals(state)]
            assert expansion.ground.applicable(state) == expansion.applicable(state)
            states += 1
    assert states > 20


@pytest.mark.parametrize("script", SCRIPTS)
def test_a_prepared_expansion_proposes_the_matchers_ops_but_those_it_skips(script: str
                                                                           ) -> None:
    """Prepared, an expansion tests only the instances of ops it tries (not those that
    failed, nor useless ones): the matcher's ops, in the same order, less those."""
    skipped = states = 0
    for searched in _caught(script):
        used = searched.problem.successors.__self__  # type: ignore[attr-defined]
        assert used.ground is not None and used.useless is not None
        ground = ground_proposals(used.space, used.start, used.ground.reached)
        expansion = Expansion(used.space, used.start, used.failed, used.circle, used.history,
                              used.relevant, ground, used.useless)
        expansion.prepare()
        for state in _reached(expansion, 3):
            proposed = [p.op for p in expansion.space.proposals(state)]
            tried = [op for op in proposed
                     if op not in used.failed and not used.useless(op)]
            assert expansion.ops(state) == tried
            skipped += len(proposed) - len(tried)
            states += 1
    assert states > 10 and skipped > 0


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_ground_models_change_states_as_the_matcher_does(data: st.DataObject) -> None:
    searched = data.draw(st.sampled_from(_caught("store.script")))
    used = searched.problem.successors.__self__  # type: ignore[attr-defined]
    space, start = used.space, searched.problem.start
    facts = sorted(start.facts)
    kept = data.draw(st.lists(st.booleans(), min_size=len(facts), max_size=len(facts)))
    state = State(f for f, keep in zip(facts, kept, strict=True) if keep or f.name[0] == "^")
    for p in space.proposals(start):
        grounded = ground_models(space.models(p.op.task), p.op)
        if grounded is None or clause_model(p.op) is not None:
            continue
        change = ground_change(grounded, state)
        expected = space.change(state, p.op)
        assert change == expected, p.op


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_ground_policies_prefer_what_the_matcher_prefers(data: st.DataObject) -> None:
    script = data.draw(st.sampled_from(SCRIPTS))
    searched = data.draw(st.sampled_from(_caught(script)))
    used = searched.problem.successors.__self__  # type: ignore[attr-defined]
    space, start = used.space, searched.problem.start
    facts = sorted(start.facts)
    kept = data.draw(st.lists(st.booleans(), min_size=len(facts), max_size=len(facts)))
    state = State(f for f, keep in zip(facts, kept, strict=True) if keep or f.name[0] == "^")
    policies = space.rules.get(RuleKind.POLICY, space.task, space.goal) if space.goal else []
    for p in space.proposals(start):
        grounded = ground_in(policies, p.op, used.ground.reached)
        assert any(g.applies(state) for g in grounded) == bool(space.preferred(state, [p]))


_WORDS = st.sampled_from(["", "a", "ab", "b", "?x"])
_OPS = st.builds(Op, _WORDS, st.lists(st.builds(Arg, _WORDS, _WORDS, _WORDS),
                                      max_size=3).map(tuple))


@given(st.lists(_OPS, max_size=8, unique=True))
def test_proposals_are_sorted_as_ops_compare(ops: list[Op]) -> None:
    assert sorted(ops, key=op_order) == sorted(ops)


def test_conditional_effects_of_each_kind_change_states_as_the_matcher_does() -> None:
    """Approach a thing: it is reachable unless in something closed (absence tests alone),
    nothing else is (one pattern), and it is beside whatever it is on, where that is a
    table (the matcher): in states with the thing in a closed box, an open one, or on a
    table, the ground model changes what the operator space's model does."""
    from rosie_cli.memory.procedural import Rule, RuleStore
    from rosie_cli.memory.schema import Effect
    from rosie_cli.tasks.planner.operators import OperatorSpace

    o = "?o"
    approach = Op("approach1", (Arg("arg1", o),))
    model = Rule(RuleKind.ACTION_MODEL, "m-approach", Condition((Fact("object", (o,)),)),
                 op=approach, effects=(
                     Effect(delete=(Fact("reachable", ("?x",)),),
                            when=Condition((Fact("reachable", ("?x",)),))),
                     Effect(add=(Fact("reachable", (o,)),),
                            when=Condition((), ((Fact("in", (o, "?c")),
                                                 Fact("closed", ("?c",))),))),
                     Effect(add=(Fact("beside", ("?t",)),),
                            when=Condition((Fact("on", (o, "?t")), Fact("table", ("?t",)))))))
    rules = RuleStore()
    rules.add(model)
    space = OperatorSpace(rules, "t1", None)
    op = Op("approach1", (Arg("arg1", "mug"),))
    grounded = ground_models(space.models("approach1"), op)
    assert grounded is not None
    base = [Fact("object", ("mug",)), Fact("reachable", ("fork",)), Fact("reachable", ("cup",))]
    states = [
        State([*base, Fact("in", ("mug", "box")), Fact("closed", ("box",))]),
        State([*base, Fact("in", ("mug", "box"))]),
        State([*base, Fact("on", ("mug", "t1")), Fact("table", ("t1",))]),
        State([*base, Fact("on", ("mug", "shelf"))]),
    ]
    changes = [ground_change(grounded, s) for s in states]
    assert changes == [space.change(s, op) for s in states]
    assert Fact("reachable", ("mug",)) not in changes[0][0]  # type: ignore[index]
    assert Fact("reachable", ("mug",)) in changes[1][0]  # type: ignore[index]
    assert Fact("beside", ("t1",)) in changes[2][0]  # type: ignore[index]


_NAMES = st.sampled_from(["blocks", "open", "in"])
_TERMS = st.sampled_from(["a", "b", "c"])
_FACTS = st.builds(lambda n, x, y: Fact(n, (x, y) if n != "open" else (x,)), _NAMES, _TERMS,
                   _TERMS)
_PATTERNS = st.builds(lambda n, x, y: Fact(n, (x, y) if n != "open" else (x,)), _NAMES,
                      st.sampled_from(["a", "b", "?x", "?y"]), st.sampled_from(["a", "?x"]))


@given(st.lists(_FACTS, max_size=8), st.lists(_PATTERNS, min_size=1, max_size=3))
def test_an_absence_test_with_variables_of_its_own_holds_as_the_matcher_says(
        facts: list[Fact], conj: list[Fact]) -> None:
    from rosie_cli.memory.matcher import holds
    from rosie_cli.tasks.planner.grounded import exists

    state = State(facts)
    assert exists(tuple(conj)).holds(state) == holds(Condition(tuple(conj)), state)


_OP_TERMS = st.sampled_from(["a", "b", "?o", "?x", "?y"])


def _compiled_as_matched(when: Condition, made: list[Fact], bound: str, state: State
                         ) -> Conditional:
    """The effect of ``when`` adding ``made[:2]`` and deleting the rest, for an op binding
    ``?o`` to ``bound``, compiled; it changes ``state`` as the matcher's does."""
    from dataclasses import replace

    from rosie_cli.memory.schema import Effect
    from rosie_cli.tasks.planner.grounded import conditional

    effect = Effect(add=tuple(made[:2]), delete=tuple(made[2:]), when=when)
    compiled = conditional(effect, {"?o": bound})
    by_matcher = replace(compiled, joined=None)
    got: tuple[set[Fact], set[Fact]] = (set(), set())
    want: tuple[set[Fact], set[Fact]] = (set(), set())
    compiled.apply(state, *got)
    by_matcher.apply(state, *want)
    assert got == want
    return compiled


@given(st.lists(_FACTS, max_size=8), _PATTERNS,
       st.lists(st.tuples(_OP_TERMS, _OP_TERMS), max_size=2),
       st.lists(st.builds(lambda n, x: Fact(n, (x,)), st.sampled_from(["open", "shut"]),
                          _OP_TERMS), min_size=1, max_size=3),
       st.sampled_from(["a", "b", "c"]))
def test_a_one_pattern_conditional_effect_is_compiled_to_what_the_matcher_gives(
        facts: list[Fact], pattern: Fact, distinct: list[tuple[str, str]],
        made: list[Fact], bound: str) -> None:
    """One pattern, compiled (its constants, a repeated variable, distinct terms, and facts
    made from a match), changes a state as matching its condition does; where a term is one
    neither the op (``?o``) nor the pattern binds, the matcher matches it."""

    when = Condition((Fact(pattern.name, tuple(a if a != "b" else "?o" for a in pattern.args)),),
                     distinct=tuple(distinct))
    compiled = _compiled_as_matched(when, made, bound, State(facts))
    free = {t for pair in distinct for t in pair} | {a for f in made for a in f.args}
    if free <= {"a", "b", "?o", *pattern.args}:
        assert compiled.joined is not None


def test_a_conditional_effect_of_two_patterns_is_compiled_to_a_join() -> None:
    from rosie_cli.memory.schema import Effect
    from rosie_cli.tasks.planner.grounded import conditional

    when = Condition((Fact("in", ("?x", "?o")), Fact("open", ("?x",))))
    effect = Effect(add=(Fact("visible", ("?x",)),), when=when)
    c = conditional(effect, {"?o": "box"})
    assert c.joined is not None
    adds: set[Fact] = set()
    c.apply(State([Fact("in", ("m", "box")), Fact("open", ("m",)), Fact("in", ("n", "box"))]),
            adds, set())
    assert adds == {Fact("visible", ("m",))}


_JOIN_FACTS = st.builds(lambda n, x, y: Fact(n, (x, y) if n != "open" else (x,)),
                        st.sampled_from(["in", "on", "open"]), _TERMS, _TERMS)
_JOIN_PATTERNS = st.builds(lambda n, x, y: Fact(n, (x, y) if n != "open" else (x,)),
                           st.sampled_from(["in", "on", "open"]),
                           st.sampled_from(["a", "?o", "?x", "?y"]),
                           st.sampled_from(["b", "?o", "?x", "?y"]))


@given(st.lists(_JOIN_FACTS, max_size=10), st.lists(_JOIN_PATTERNS, min_size=2, max_size=3),
       st.lists(st.lists(_JOIN_PATTERNS, min_size=1, max_size=2), max_size=1),
       st.lists(st.tuples(_OP_TERMS, _OP_TERMS), max_size=1),
       st.lists(st.builds(lambda n, x: Fact(n, (x,)), st.sampled_from(["seen", "near"]),
                          st.sampled_from(["a", "?o", "?x", "?y"])), min_size=1, max_size=3),
       st.sampled_from(["a", "b", "c"]))
def test_a_conditional_effect_of_more_patterns_is_compiled_to_what_the_matcher_gives(
        facts: list[Fact], positive: list[Fact], negated: list[list[Fact]],
        distinct: list[tuple[str, str]], made: list[Fact], bound: str) -> None:
    """A condition of several patterns (shared and repeated variables, constants, the op's
    argument), absence tests and distinct terms, compiled to a join, changes a state as
    matching it does; with a variable no pattern binds, the matcher matches it."""

    when = Condition(tuple(positive), tuple(tuple(c) for c in negated), tuple(distinct))
    compiled = _compiled_as_matched(when, made, bound, State(facts))
    bound_vars = {a for p in positive for a in p.args} | {"?o"}
    used = {t for c in negated for f in c for t in f.args} | {
        t for pair in distinct for t in pair} | {a for f in made for a in f.args}
    if {t for t in used if t.startswith("?")} <= bound_vars:
        assert compiled.joined is not None


def test_a_compiled_join_keeps_its_absence_tests_and_distinct_terms() -> None:
    """Things in the box, open, not on the shelf, other than the box's lid: what the
    matcher finds, and the join (compiled) finds the same."""
    from dataclasses import replace

    from rosie_cli.memory.schema import Effect
    from rosie_cli.tasks.planner.grounded import conditional

    when = Condition((Fact("in", ("?x", "?o")), Fact("open", ("?x",))),
                     ((Fact("on", ("?x", "shelf")),),), (("?x", "lid"),))
    effect = Effect(add=(Fact("seen", ("?x",)),), delete=(Fact("near", ("?x",)),), when=when)
    compiled = conditional(effect, {"?o": "box"})
    assert compiled.joined is not None
    state = State([Fact("in", (x, "box")) for x in ("a", "b", "c", "lid")] +
                  [Fact("open", (x,)) for x in ("a", "b", "lid")] +
                  [Fact("on", ("b", "shelf"))])
    for c in (compiled, replace(compiled, joined=None)):
        adds: set[Fact] = set()
        deletes: set[Fact] = set()
        c.apply(state, adds, deletes)
        assert adds == {Fact("seen", ("a",))} and deletes == {Fact("near", ("a",))}
