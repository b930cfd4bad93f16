"""The relaxed look-ahead's semi-naive rounds (``tasks/planner/rounds.py``) are the naive
ones: from the start of every search the agent makes in golden transcripts, each round has
the same facts (and, when a goal is reached by deleting, the same facts deleted) as when
every op's proposals and models are matched again in every round; what the look-ahead keeps
of the proposals' and the models' matches is every match in its last state, so the ground
proposals and the relevance analysis made of them are those of matching afresh; and the
look-ahead from a search's state over what was ground for the search (``ground_within.py``)
decides as the matched one does."""

from __future__ import annotations

from functools import cache

import pytest

from rosie_cli.faces.scale_planner import ROOT, Searched, searched_in
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.procedural import Rule, RuleKind, RuleStore
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.tasks.innate.base import EXECUTED
from rosie_cli.tasks.planner.expansion import Expansion
from rosie_cli.tasks.planner.ground_proposals import ground_proposals
from rosie_cli.tasks.planner.ground_within import GroundLookAhead
from rosie_cli.tasks.planner.operators import OperatorSpace
from rosie_cli.tasks.planner.reachable import (
    _layers,
    relaxed_condition,
    relaxed_look_ahead,
    relaxed_within,
)
from rosie_cli.tasks.planner.relevance import relevance
from rosie_cli.tasks.planner.rounds import model_matches

SCRIPTS = ("move.script", "store.script", "office/deliver.script", "office/serve.script",
           "fill-kitchen/fill.script", "modifiers-kitchen/clear-plates.script")


@cache
def _searched(script: str) -> tuple[Searched, ...]:
    return tuple(searched_in(ROOT / script))


def _used(found: Searched) -> Expansion:
    used = found.problem.successors.__self__  # type: ignore[attr-defined]
    assert isinstance(used, Expansion)
    return used


def _every_task(layer: int) -> object:
    return lambda task: True


@pytest.mark.parametrize("script", SCRIPTS)
@pytest.mark.parametrize("deleting", [False, True])
def test_semi_naive_rounds_are_the_naive_rounds(script: str, deleting: bool) -> None:
    rounds = 0
    for found in _searched(script):
        used = _used(found)
        semi = _layers(used.space, used.start, deleting)
        naive = _layers(used.space, used.start, deleting, _every_task)  # type: ignore[arg-type]
        for (state, deleted, _), (expected, expected_deleted, _) in zip(semi, naive):
            assert state.facts == expected.facts
            assert deleted == expected_deleted
            rounds += 1
            if rounds > 400:
                return
    assert rounds > 5


@pytest.mark.parametrize("script", SCRIPTS)
def test_the_look_ahead_keeps_every_match_of_the_proposals(script: str) -> None:
    checked = 0
    for found in _searched(script):
        used = _used(found)
        space, start = used.space, used.start
        for rounds in (1, 2, 10):
            ahead = relaxed_look_ahead(space, start, lambda s: False, rounds)
            assert [rule for rule, _ in ahead.proposals] == space.proposal_rules()
            for rule, kept in ahead.proposals:
                afresh = match(relaxed_condition(space, rule.condition), ahead.state)
                assert {frozenset(b.items()) for b in kept} == \
                    {frozenset(b.items()) for b in afresh}
                assert len(kept) == len({frozenset(b.items()) for b in kept})
                checked += len(kept)
            made = ground_proposals(space, start, ahead).instances
            matched = ground_proposals(space, start, ahead.state).instances
            assert {(i.op, i.rule.name, frozenset(i.bindings.items())) for i in made} == \
                {(i.op, i.rule.name, frozenset(i.bindings.items())) for i in matched}
            assert ahead.models.keys() == {i.op for i in made}
            for op, kept_models in ahead.models.items():
                afresh_models = model_matches(space, op, ahead.state)
                assert {(m.name, frozenset(b.items())) for m, b in kept_models} == \
                    {(m.name, frozenset(b.items())) for m, b in afresh_models}
    assert checked > 20


@pytest.mark.parametrize("script", SCRIPTS)
def test_the_look_ahead_over_what_was_ground_is_the_matched_one(script: str) -> None:
    """From every state within two steps of each search's start, with one to three steps
    left, and by-name relevance or none: the same verdict as matching every round."""
    compared = 0
    for found in _searched(script):
        used = _used(found)
        space = used.space
        assert used.ground is not None
        ground = ground_proposals(space, used.start, used.ground.reached)
        ahead = GroundLookAhead(space, ground)
        holds = found.problem.satisfied
        by_name = relevance(space, found.problem.goal)
        afters = [lambda task: 0] + ([by_name.task_after] if by_name is not None else [])
        frontier = states = [used.start]
        for _ in range(2):
            frontier = [c for s in frontier for _, c in used.successors(s)]
            states = states + frontier
        for state in states[:60]:
            for steps in (1, 2, 3):
                for after in afters:
                    for deleting in (False, True):
                        verdict = ahead.within(state, holds, steps, after, deleting)
                        assert verdict is not None
                        assert verdict == relaxed_within(space, state, holds, steps, after,
                                                         deleting)
                        compared += 1
    assert compared > 20


def test_a_proposal_done_already_where_the_look_ahead_starts_stays_done() -> None:
    """Press a button not pressed yet: from a state where it was pressed (its light still
    off), no step can turn the light on, matched or ground alike."""
    b = "?b"
    press = Op("press1", (Arg("arg1", b),))
    rules = RuleStore()
    for rule in (
        Rule(RuleKind.SUBTASK_PROPOSAL, "p-press",
             Condition((Fact("button", (b,)),),
                       ((Fact(EXECUTED, ("press1", "arg1", "", b)),),)), task="t1", op=press),
        Rule(RuleKind.ACTION_MODEL, "m-press", Condition(), op=press,
             effects=(Effect(add=(Fact("lit", (b,)),)),)),
    ):
        rules.add(rule)
    space = OperatorSpace(rules, "t1", None)
    start = State([Fact("button", ("b1",))])
    reached = relaxed_look_ahead(space, start, lambda s: False, 10)
    ahead = GroundLookAhead(space, ground_proposals(space, start, reached))
    pressed = State([*start.facts, Fact(EXECUTED, ("press1", "arg1", "", "b1"))])

    def lit(state: State) -> bool:
        return Fact("lit", ("b1",)) in state
    for state, expected in ((start, True), (pressed, False)):
        assert relaxed_within(space, state, lit, 1, lambda task: 0) is expected
        assert ahead.within(state, lit, 1, lambda task: 0) is expected
