"""The relaxed look-ahead's semi-naive rounds (``tasks/planner/rounds.py``) are the naive
ones: from the start of every search the agent makes in golden transcripts, each round has
the same facts (and, when a goal is reached by deleting, the same facts deleted) as when
every op's proposals and models are matched again in every round; and what the look-ahead
keeps of the proposals' matches is every match in its last state, so the ground proposals
made of them are those matched afresh."""

from __future__ import annotations

from functools import cache

import pytest

from rosie_cli.faces.scale_planner import ROOT, Searched, searched_in
from rosie_cli.memory.matcher import match
from rosie_cli.tasks.planner.expansion import Expansion
from rosie_cli.tasks.planner.ground_proposals import ground_proposals
from rosie_cli.tasks.planner.reachable import _layers, relaxed_condition, relaxed_look_ahead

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
    assert checked > 20
