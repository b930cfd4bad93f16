"""Whether a goal can be reached at all, before a search spends its budget finding out.

A relaxed look-ahead: starting from the search's start state, every proposed subtask with an
action model adds what its model adds, nothing is ever deleted, and absence tests are not
made, except that a subtask already done in this task instance stays done (``^executed``
only grows). What the relaxed look-ahead cannot reach, no plan reaches; what it can, a search
may still fail to (it is an over-estimate). The agent asks, instead of searching, when it is
sure there is no plan: after Bob says no, nothing it knows how to do makes a drink desired.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Op, unify_op
from rosie_cli.tasks.ends import plain, until_fact
from rosie_cli.tasks.innate.base import EXECUTED, executed_fact
from rosie_cli.tasks.operators import OperatorSpace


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
    state = start
    deleted: set[Fact] = set()
    for done in range(rounds):
        if holds(state) or (deleting and holds(State(state.facts - deleted))):
            return done
        added: set[Fact] = set()
        removed: set[Fact] = set()
        for op in _proposed(space, state, start):
            adds, deletes = _effects(space, state, op)
            added |= adds
            removed |= deletes
        new, gone = added - state.facts, (removed - deleted) if deleting else set()
        if not new and not gone:
            return None
        deleted |= gone
        state = State(state.facts | new)
    return rounds  # not decided within the bound: the search will tell


def _proposed(space: OperatorSpace, state: State, start: State) -> Iterator[Op]:
    seen: set[Op] = set()
    for rule in space.proposal_rules():
        assert rule.op is not None
        for bindings in match(_positive(rule.condition), state):
            op = rule.op.substitute(bindings)
            if op in seen or op.variables() or op in space.exclude or \
                    _done_already(rule.condition, bindings, start):
                continue
            seen.add(op)
            yield op


def _effects(space: OperatorSpace, state: State, op: Op) -> tuple[set[Fact], set[Fact]]:
    """What ``op`` adds (and that it was done) and deletes, by any of its models that
    applies."""
    added: set[Fact] = set()
    deleted: set[Fact] = set()
    modelled = False
    for model in space.models(op.task):
        effects = _model_effects(model, state, plain(op))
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


def _model_effects(model: Rule, state: State, op: Op) -> tuple[set[Fact], set[Fact]] | None:
    """None if the model does not apply."""
    assert model.op is not None
    start = unify_op(model.op, op)
    if start is None:
        return None
    out: tuple[set[Fact], set[Fact]] | None = None
    for bindings in match(_positive(model.condition), state, start):
        out = out if out is not None else (set(), set())
        for effect in model.effects:
            instances = [bindings] if effect.when is None else \
                list(match(_positive(effect.when), state, bindings))
            for found in instances:
                out[0].update(g for g in (f.substitute(found) for f in effect.add)
                              if g.is_ground())
                out[1].update(g for g in (f.substitute(found) for f in effect.delete)
                              if g.is_ground())
    return out


def _positive(condition: Condition) -> Condition:
    return Condition(condition.positive, (), condition.distinct)


def _done_already(condition: Condition, bindings: dict[str, str], start: State) -> bool:
    """A "not done yet" test (``-{^executed(...)}``) that already fails: it always will."""
    return any(all(f.name == EXECUTED for f in conj) and
               next(match(Condition(conj), start, bindings), None) is not None
               for conj in condition.negated)


__all__ = ["could_reach", "relaxed_steps"]
