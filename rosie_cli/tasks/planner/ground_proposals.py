"""Proposals ground once per search, as a classical planner grounds its operators: every
match of every proposal rule in the relaxed look-ahead's state (``reachable``: every fact a
plan within the search's depth makes true is in it), each an instance that applies in a
state when its ground facts are a subset of the state's (and none of its absence tests
holds there). What a state proposes is then found by set inclusion, and a state made by a
step from another is tested again only for the instances a fact the step changed is in (or
an absence test of theirs names).

This is exact for every state whose facts are among the look-ahead's: a match in such a
state is a match there too (the look-ahead only adds facts), and an absence test of what no
step can change (a static predicate, ``Changes``) is as true there as in the start, where
the look-ahead tested it. A state whose facts are not all among them (made otherwise than
by steps from the start) is matched by the operator space, as before.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import match
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.planner.grounded import GroundCondition, ground_condition
from rosie_cli.tasks.planner.operators import OperatorSpace, op_order
from rosie_cli.tasks.planner.reachable import LookAhead, done_already, relaxed_condition


@dataclass(frozen=True)
class Instance:
    """One match of a proposal rule: the op it proposes, and its condition ground by the
    match (the facts it needs, and the absence tests a step can make true or false)."""

    op: Op
    rule: Rule
    bindings: Mapping[str, str] = field(compare=False, repr=False)
    condition: GroundCondition = GroundCondition()


def proposal_instances(space: OperatorSpace, start: State, reached: State,
                       matches: Iterable[tuple[Rule, Iterable[dict[str, str]]]] | None = None
                       ) -> list[Instance]:
    """Every match of the space's proposal rules in ``reached`` (``matches``: those the
    look-ahead found, each rule with its matches as relaxed; None: matched here) that
    proposes an op (ground, not excluded, not done already in ``start``), in rule and
    match order. An op proposed by several instances is one object in all of them, so the
    search's tables, keyed by op, find it by identity."""
    out: list[Instance] = []
    same: dict[Op, Op] = {}
    changed = space.changes

    def changing(conj: tuple[Fact, ...]) -> bool:
        return changed is None or not all(changed.static(f) for f in conj)

    if matches is None:
        matches = ((rule, match(relaxed_condition(space, rule.condition), reached))
                   for rule in space.proposal_rules())
    for rule, found in matches:
        assert rule.op is not None
        condition = rule.condition
        for bindings in found:
            op = rule.op.substitute(bindings)
            if op.variables() or op in space.exclude or \
                    done_already(condition, bindings, start):
                continue
            op = same.setdefault(op, op)
            out.append(Instance(op, rule, bindings,
                                ground_condition(condition, bindings, changing)))
    return out


class GroundProposals:
    """The proposal instances of one search, indexed by the facts they need and the names
    their absence tests read (once a state's instances are first asked for: a search tries
    the instances of the ops it does not skip, :meth:`restricted`)."""

    def __init__(self, reached: State, instances: list[Instance]) -> None:
        self.reached = reached
        self.instances = instances

    @cached_property
    def _index(self) -> _Index:
        return _Index(self.instances)

    def restricted(self, keep: Callable[[Op], bool]) -> GroundProposals:
        """The instances of the ops ``keep`` says, over the same look-ahead."""
        return GroundProposals(self.reached, [i for i in self.instances if keep(i.op)])

    def indexed(self) -> GroundProposals:
        """These proposals, their tables made (before the search that asks them)."""
        self._index  # noqa: B018 (made once asked for)
        return self

    def covers(self, state: State) -> bool:
        """Whether the instances are exact in ``state``: its facts are all reachable."""
        return state.facts <= self.reached.facts

    def applicable(self, state: State) -> frozenset[int]:
        """The instances that apply in ``state`` (by index)."""
        facts = state.facts
        return frozenset(i for i, (needs, absent) in enumerate(self._index.tests)
                         if needs <= facts and (absent is None or absent(state)))

    def applicable_after(self, before: frozenset[int], state: State,
                         gone: Iterable[Fact], new: Iterable[Fact]) -> frozenset[int]:
        """The instances that apply in ``state``, made from a state where ``before`` apply
        by taking away the facts ``gone`` and adding the facts ``new``."""
        index = self._index
        needing, testing = index.needing, index.testing
        out = set(before)
        maybe: set[int] = set(index.always)
        names: set[str] = set()
        for f in gone:
            out.difference_update(needing.get(f, ()))
            names.add(f.name)
        for f in new:
            maybe.update(needing.get(f, ()))
            names.add(f.name)
        for name in names:
            maybe.update(testing.get(name, ()))
        tests, facts = index.tests, state.facts
        for i in maybe:
            needs, absent = tests[i]
            if needs <= facts and (absent is None or absent(state)):
                out.add(i)
            else:
                out.discard(i)
        return frozenset(out)

    def ops(self, applicable: frozenset[int]) -> list[Op]:
        """The ops the instances ``applicable`` propose, each once, in op order (as
        ``OperatorSpace.proposals`` lists them)."""
        index = self._index
        found = index.listed.get(applicable)  # states of a search share sets of instances
        if found is None:
            rank, ops = index.rank, index.ops
            found = index.listed[applicable] = [ops[n] for n in sorted({rank[i]
                                                                        for i in applicable})]
        return found


class _Index:
    """The tables of :class:`GroundProposals`."""

    def __init__(self, instances: list[Instance]) -> None:
        self.needing: dict[Fact, list[int]] = {}
        self.testing: dict[str, list[int]] = {}
        #: instances an absence test of which names a predicate by a variable
        self.always: list[int] = []
        for i, instance in enumerate(instances):
            for f in instance.condition.needs:
                self.needing.setdefault(f, []).append(i)
            names = instance.condition.absent_names()
            if any(is_var(n) for n in names):
                self.always.append(i)
            for name in names:
                self.testing.setdefault(name, []).append(i)
        #: each instance's facts needed, and its absence tests where it has any
        self.tests = [(i.condition.needs, i.condition.none_absent if i.condition.ground_absent
                       or i.condition.open_absent else None) for i in instances]
        #: the ops in op order, and the place of each instance's op there
        self.ops = sorted({instance.op for instance in instances}, key=op_order)
        rank = {op: n for n, op in enumerate(self.ops)}
        self.rank = [rank[instance.op] for instance in instances]
        #: the ops of each set of instances asked for (a list not to be changed)
        self.listed: dict[frozenset[int], list[Op]] = {}


def ground_proposals(space: OperatorSpace, start: State, reached: State | LookAhead
                     ) -> GroundProposals:
    """The space's proposals ground in the relaxed look-ahead's state from ``start``
    (``reached``: the state, matched here, or the look-ahead with its matches there)."""
    if isinstance(reached, LookAhead):
        return GroundProposals(reached.state, proposal_instances(
            space, start, reached.state, reached.proposals))
    return GroundProposals(reached, proposal_instances(space, start, reached))


__all__ = ["GroundProposals", "Instance", "ground_proposals", "proposal_instances"]
