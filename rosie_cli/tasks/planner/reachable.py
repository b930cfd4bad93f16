"""Whether a goal can be reached at all, before a search spends its budget finding out.

A relaxed look-ahead: starting from the search's start state, every proposed subtask with an
action model adds what its model adds, nothing is ever deleted, and absence tests are not
made, except that a subtask already done in this task instance stays done (``^executed``
only grows), and that a test of what no step can change (a *static* predicate: no model of a
proposed task adds or deletes it, as ``imagined``) is made as written: its truth is the
start state's in every state a plan reaches (find is not proposed for an imagined drink, so
no relaxed plan picks one up). What the relaxed look-ahead cannot reach, no plan reaches;
what it can, a search may still fail to (it is an over-estimate). The agent asks, instead of
searching, when it is sure there is no plan: after Bob says no, nothing it knows how to do
makes a drink desired."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from dataclasses import dataclass

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Op, unify_op
from rosie_cli.tasks.ends import plain, until_fact
from rosie_cli.tasks.innate.base import executed_fact
from rosie_cli.tasks.planner.operators import Changes, OperatorSpace
from rosie_cli.tasks.planner.rounds import NewFacts, Rounds, by_name, done_already, relaxed


def could_reach(space: OperatorSpace, start: State, holds: Callable[[State], bool],
                rounds: int, deleting: bool = False) -> bool:
    """False only when no plan of at most ``rounds`` steps can make ``holds`` true. With
    ``deleting`` (a goal reached by taking facts away: "no objects are on the table"), the
    goal is also tested with every fact some reachable step could delete taken away."""
    return relaxed_steps(space, start, holds, rounds, deleting) is not None


def relaxed_steps(space: OperatorSpace, start: State, holds: Callable[[State], bool],
                  rounds: int, deleting: bool = False) -> int | None:
    """The rounds of the relaxed look-ahead from ``start`` before ``holds`` is true: no plan
    is shorter (a heuristic that never over-estimates, for a heuristic search); ``rounds``
    when not decided within them; None when no plan can make it true."""
    for done, (state, deleted, _) in enumerate(_layers(space, start, deleting)):
        if done == rounds:
            return rounds  # not decided within the bound: the search will tell
        if holds(state) or (deleting and holds(State(state.facts - deleted))):
            return done
    return None


def relaxed_within(space: OperatorSpace, start: State, holds: Callable[[State], bool],
                   steps: int, after: Callable[[str], int | None],
                   deleting: bool = False) -> bool:
    """Whether the relaxed look-ahead makes ``holds`` true within ``steps`` rounds (False:
    no plan of at most ``steps`` steps can). Round ``i`` has only the
    tasks a shortest plan can have ``i`` steps from its end (``after``: the fewest steps that
    follow one of a task's steps in a shortest plan, None: it is in none; as
    ``Relevance.after``), so a last round matches only what can change the goal."""
    def allowed(layer: int) -> Callable[[str], bool]:
        left = steps - layer - 1

        def may(task: str) -> bool:
            found = after(task)
            return found is not None and found <= left
        return may

    for done, (state, deleted, _) in enumerate(_layers(space, start, deleting, allowed)):
        if holds(state) or (deleting and holds(State(state.facts - deleted))):
            return True
        if done == steps:
            return False
    return False  # a round added nothing: no later one of fewer tasks adds more


def _layers(space: OperatorSpace, start: State, deleting: bool,
            allowed: Callable[[int], Callable[[str], bool]] | None = None,
            rounds: Rounds | None = None) -> Iterator[tuple[State, set[Fact], NewFacts]]:
    """The states of the relaxed look-ahead, round by round (with what a round could delete,
    when ``deleting``, and the facts new in it), until nothing more is added: ``allowed(i)``
    says which tasks may act in round ``i`` (from 0; None: every task, and then the rounds
    are semi-naive, ``rounds``, made here if not given)."""
    state = start
    deleted: set[Fact] = set()
    changed = space.changes
    if allowed is None and rounds is None:
        rounds = Rounds(space, start)
    new_facts: NewFacts | None = None
    for layer in itertools.count():
        yield state, deleted, new_facts or {}
        if allowed is None:
            assert rounds is not None
            added, removed = rounds.next(state, new_facts)
        else:
            added, removed = set(), set()
            for op in _proposed(space, state, start, changed, allowed(layer)):
                adds, deletes = _effects(space, state, op, changed)
                added |= adds
                removed |= deletes
        new, gone = added - state.facts, (removed - deleted) if deleting else set()
        if not new and not gone:
            return
        new_facts = by_name(new)
        deleted = deleted | gone
        state = State(state.facts | new)


@dataclass(frozen=True)
class LookAhead:
    """What the relaxed look-ahead found: the rounds before the goal could hold (None: it
    cannot), its last state, every match of each proposal rule there, and of the models of
    each op they propose (as relaxed)."""

    steps: int | None
    state: State
    proposals: list[tuple[Rule, list[dict[str, str]]]]
    models: dict[Op, list[tuple[Rule, dict[str, str]]]]


def relaxed_look_ahead(space: OperatorSpace, start: State, holds: Callable[[State], bool],
                       rounds: int, deleting: bool = False) -> LookAhead:
    """``relaxed_steps`` and the look-ahead's state after ``rounds`` rounds (or when nothing
    more is added) at once: every fact a plan of at most ``rounds`` steps can make true is in
    that state (the ground proposals and relevance analysis are ground there)."""
    steps: int | None = None
    state = start
    semi_naive = Rounds(space, start)
    for done, (state, deleted, new) in enumerate(
            _layers(space, start, deleting, rounds=semi_naive)):
        if steps is None and done < rounds and (
                holds(state) or (deleting and holds(State(state.facts - deleted)))):
            steps = done
        if done == rounds:
            semi_naive.next(state, new)  # what the last round's facts make match
            return LookAhead(rounds if steps is None else steps, state,
                             semi_naive.proposal_matches(), semi_naive.model_matches())
    return LookAhead(steps, state, semi_naive.proposal_matches(), semi_naive.model_matches())


def relaxed_condition(space: OperatorSpace, condition: Condition) -> Condition:
    """``condition`` as the relaxed look-ahead matches it (only static absence tests)."""
    return relaxed(condition, space.changes)


def _proposed(space: OperatorSpace, state: State, start: State, changed: Changes | None,
              may: Callable[[str], bool] | None = None) -> Iterator[Op]:
    seen: set[Op] = set()
    for rule in space.proposal_rules():
        assert rule.op is not None
        if may is not None and not may(rule.op.task):
            continue
        for op in _rule_ops(space, rule, state, start, changed):
            if op not in seen:
                seen.add(op)
                yield op


def _rule_ops(space: OperatorSpace, rule: Rule, state: State, start: State,
              changed: Changes | None) -> Iterator[Op]:
    """The ops ``rule`` proposes in ``state`` as the relaxed look-ahead matches it."""
    assert rule.op is not None
    for bindings in match(relaxed(rule.condition, changed), state):
        op = rule.op.substitute(bindings)
        if not (op.variables() or op in space.exclude or
                done_already(rule.condition, bindings, start)):
            yield op


def _effects(space: OperatorSpace, state: State, op: Op, changed: Changes | None
             ) -> tuple[set[Fact], set[Fact]]:
    """What ``op`` adds (and that it was done) and deletes, by any of its models that
    applies."""
    added: set[Fact] = set()
    deleted: set[Fact] = set()
    modelled = False
    for model in space.models(op.task):
        effects = _model_effects(model, state, plain(op), changed)
        if effects is not None:
            modelled = True
            added |= effects[0]
            deleted |= effects[1]
    clause = until_fact(op)  # an until predicate is a model of its subtask (ch. 9.3.2)
    if clause is not None:
        modelled = True
        added.add(clause)
    if modelled:
        added.add(executed_fact(op))
    return added, deleted


def _model_effects(model: Rule, state: State, op: Op, changed: Changes | None
                   ) -> tuple[set[Fact], set[Fact]] | None:
    """None if the model does not apply."""
    assert model.op is not None
    start = unify_op(model.op, op)
    if start is None:
        return None
    out: tuple[set[Fact], set[Fact]] | None = None
    for bindings in match(relaxed(model.condition, changed), state, start):
        out = out if out is not None else (set(), set())
        for effect in model.effects:
            instances = [bindings] if effect.when is None else \
                list(match(relaxed(effect.when, changed), state, bindings))
            for found in instances:
                out[0].update(g for g in (f.substitute(found) for f in effect.add)
                              if g.is_ground())
                out[1].update(g for g in (f.substitute(found) for f in effect.delete)
                              if g.is_ground())
    return out


__all__ = ["LookAhead", "could_reach", "done_already", "relaxed_condition",
           "relaxed_look_ahead", "relaxed_steps", "relaxed_within"]
