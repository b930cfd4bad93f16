"""The relaxed look-ahead from a state of a search (``reachable.relaxed_within``), made over
what was ground for the search instead of by matching in every round.

The relaxed look-ahead matches proposals and models without their absence tests (but those
of static predicates), so whatever matches in a state matches in every larger one: a match
in a state whose facts are all in the look-ahead's last state (``GroundProposals.reached``)
is a match there too. So each proposal instance proposes its op in a round when the facts it
needs are there (and it is not done already in the state the look-ahead starts from), and each
match of an op's models in the last state (and of their conditional effects) adds and deletes
what it does when the facts it needs are there: a test of subsets, round by round, the same
rounds as matching. A round whose facts are not all in the last state (not met in a search:
its states are within the look-ahead's depth) is not decided here.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cached_property

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, holds, match
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.ends import until_fact
from rosie_cli.tasks.innate.base import EXECUTED, executed_fact
from rosie_cli.tasks.planner.ground_proposals import GroundProposals, Instance
from rosie_cli.tasks.planner.operators import OperatorSpace
from rosie_cli.tasks.planner.rounds import model_matches, relaxed

#: what a match adds and deletes when the facts it needs hold
_Part = tuple[frozenset[Fact], frozenset[Fact], frozenset[Fact]]


@dataclass(frozen=True)
class _Modelled:
    """An op's models matched in the last state: each match (what it needs, adds, deletes)
    with the instances of its conditional effects; and the op's end clause, if any."""

    matches: tuple[tuple[_Part, tuple[_Part, ...]], ...]
    clause: Fact | None
    done: Fact


class GroundLookAhead:
    """The relaxed look-ahead of one search, over its ground proposals."""

    def __init__(self, space: OperatorSpace, ground: GroundProposals,
                 models: Mapping[Op, list[tuple[Rule, dict[str, str]]]] | None = None) -> None:
        """``models``: every match of each op's models in the last state, as the look-ahead
        found them (None: matched here, when first needed)."""
        self.space = space
        self.ground = ground
        self.reached = ground.reached.facts
        self.models = models
        self._modelled: dict[Op, _Modelled] = {}

    @cached_property
    def proposals(self) -> list[tuple[Instance, tuple[frozenset[Fact] | Condition, ...]]]:
        """Each proposal instance with its "not done yet" tests (made at the first look: most
        searches never look ahead from a state)."""
        return [(i, _done_tests(i)) for i in self.ground.instances]

    def within(self, start: State, holds_goal: Callable[[State], bool], steps: int,
               after: Callable[[str], int | None], deleting: bool = False) -> bool | None:
        """``relaxed_within(space, start, holds_goal, steps, after, deleting)``, or None
        when a round's facts are not all in the last state (then it is not exact here)."""
        proposals = [i for i, done in self.proposals if not _done_in(done, start)]
        state, deleted = start, frozenset[Fact]()
        for layer in range(steps + 1):
            if not state.facts <= self.reached:
                return None
            if holds_goal(state) or (deleting and holds_goal(State(state.facts - deleted))):
                return True
            if layer == steps:
                return False
            left = steps - layer - 1
            added, removed = self._round(state.facts, proposals, left, after)
            new = added - state.facts
            gone = (removed - deleted) if deleting else frozenset()
            if not new and not gone:
                return False  # a round added nothing: no later one of fewer tasks adds more
            deleted = deleted | gone
            state = State(state.facts | new)
        return False

    def _round(self, facts: frozenset[Fact], proposals: list[Instance], left: int,
               after: Callable[[str], int | None]) -> tuple[set[Fact], set[Fact]]:
        ops = {i.op for i in proposals if i.condition.needs <= facts}
        added: set[Fact] = set()
        removed: set[Fact] = set()
        for op in ops:
            found = after(op.task)
            if found is None or found > left:
                continue
            modelled = self._modelled_of(op)
            applies = modelled.clause is not None
            for (needs, adds, deletes), whens in modelled.matches:
                if not needs <= facts:
                    continue
                applies = True
                added |= adds
                removed |= deletes
                for w_needs, w_adds, w_deletes in whens:
                    if w_needs <= facts:
                        added |= w_adds
                        removed |= w_deletes
            if modelled.clause is not None:
                added.add(modelled.clause)
            if applies:
                added.add(modelled.done)
        return added, removed

    def _modelled_of(self, op: Op) -> _Modelled:
        found = self._modelled.get(op)
        if found is None:
            reached = self.ground.reached
            matched = self.models[op] if self.models is not None and op in self.models \
                else model_matches(self.space, op, reached)
            found = self._modelled[op] = _modelled(self.space, op, matched, reached)
        return found


def _modelled(space: OperatorSpace, op: Op, matched: list[tuple[Rule, dict[str, str]]],
              reached: State) -> _Modelled:
    """What each match of the op's models (``matched``, in ``reached``) needs, adds and
    deletes, with the instances of its conditional effects there."""
    changed = space.changes
    out = []
    for model, bindings in matched:
        fixed = [e for e in model.effects if e.when is None]
        whens = tuple(
            (_needs(effect.when, found), _ground(effect.add, found),
             _ground(effect.delete, found))
            for effect in model.effects if effect.when is not None
            for found in match(relaxed(effect.when, changed), reached, bindings))
        part = (_needs(model.condition, bindings),
                frozenset().union(*(_ground(e.add, bindings) for e in fixed)),
                frozenset().union(*(_ground(e.delete, bindings) for e in fixed)))
        out.append((part, whens))
    return _Modelled(tuple(out), until_fact(op), executed_fact(op))


def _needs(condition: Condition, bindings: dict[str, str]) -> frozenset[Fact]:
    return frozenset(p.substitute(bindings) for p in condition.positive)


def _ground(templates: tuple[Fact, ...], bindings: dict[str, str]) -> frozenset[Fact]:
    return frozenset(g for g in (f.substitute(bindings) for f in templates) if g.is_ground())


def _done_tests(instance: Instance) -> tuple[frozenset[Fact] | Condition, ...]:
    """The instance's "not done yet" tests (``-{^executed(...)}``), ground by its match (a
    set of facts, or a condition where it has variables of its own): one that fails in the
    state the look-ahead starts from always will."""
    bindings = dict(instance.bindings)
    out: list[frozenset[Fact] | Condition] = []
    for conj in instance.rule.condition.negated:
        if all(f.name == EXECUTED for f in conj):
            ground = tuple(f.substitute(bindings) for f in conj)
            out.append(frozenset(ground) if all(f.is_ground() for f in ground)
                       else Condition(ground))
    return tuple(out)


def _done_in(tests: tuple[frozenset[Fact] | Condition, ...], state: State) -> bool:
    return any(test <= state.facts if isinstance(test, frozenset) else holds(test, state)
               for test in tests)


__all__ = ["GroundLookAhead"]
