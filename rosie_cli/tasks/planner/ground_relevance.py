"""Which ground facts and ops can matter to reaching a goal: a classical planner's relevance
analysis (pyperplan's), over the ops the relaxed look-ahead finds from the search's start.

Every op a plan of at most the search's depth can take is among those proposed in the
relaxed look-ahead's state after that many rounds (``reachable.relaxed_look_ahead``: every fact
such a plan makes true is in it), with every match of its proposals (``ground_proposals``)
and models there. Each
op *tests* the facts its proposal, models and conditional effects match (patterns, where a
negated or conditional test has variables of its own) and *changes* what its models add and
delete (but what it adds that every proposal of it needs: that holds already wherever it is
proposed), and that it was done (``^executed``). The goal's patterns matter; an op that changes
what matters is relevant, and what it tests matters too, layer by layer
(``Relevance.after``). A step of any other op changes nothing that matters, so it is in no
shortest plan, and two states alike in what matters have the same shortest plans.

Patterns are compared by overlap (the same arity, and at each place the same constant or a
variable on either side): more matters than an exact unification would say, never less.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field

from rosie_cli.memory.facts import Fact, is_var
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.ends import clause_model
from rosie_cli.tasks.innate.base import executed_fact
from rosie_cli.tasks.planner.ground_proposals import GroundProposals
from rosie_cli.tasks.planner.operators import OperatorSpace
from rosie_cli.tasks.planner.relevance import Relevance
from rosie_cli.tasks.planner.rounds import model_matches


@dataclass
class GroundOp:
    """An op of the relaxed look-ahead: what it tests and what it changes (patterns)."""

    op: Op
    tests: set[Fact] = field(default_factory=set)
    changes: set[Fact] = field(default_factory=set)
    #: the facts every proposal of it needs
    needs: frozenset[Fact] = frozenset()


class Patterns:
    """Patterns that matter, by name and arity (those named by a variable, by arity), each
    kept as a :class:`_Shape`: a ground fact is asked of one or two of them."""

    def __init__(self) -> None:
        self._named: dict[tuple[str, int], _Shape] = {}
        self._any: dict[int, _Shape] = {}
        self._memo: dict[Fact, bool] = {}
        self._added: set[Fact] = set()

    def add(self, pattern: Fact) -> None:
        if pattern in self._added:  # most tests are many ops' tests
            return
        self._added.add(pattern)
        arity = len(pattern.args)
        if is_var(pattern.name):
            shape = self._any.get(arity) or self._any.setdefault(arity, _Shape())
        else:
            shape = self._named.get((pattern.name, arity)) or self._named.setdefault(
                (pattern.name, arity), _Shape())
        if shape.add(pattern):
            self._memo.clear()

    def overlaps(self, fact: Fact) -> bool:
        """Whether some pattern could be the same fact as ``fact`` (itself a pattern)."""
        found = self._memo.get(fact)
        if found is None:
            found = self._memo[fact] = any(
                shape.overlaps(fact) for shape in self._shapes(fact))
        return found

    def matters(self, fact: Fact) -> bool:
        """``overlaps`` of a ground fact (a state's, as a search asks of each it reaches)."""
        arity = len(fact.args)
        shape = self._named.get((fact.name, arity))
        if shape is not None and shape.holds(fact):
            return True
        anything = self._any.get(arity)
        return anything is not None and anything.holds(fact)

    def _shapes(self, fact: Fact) -> Iterator[_Shape]:
        arity = len(fact.args)
        if is_var(fact.name):
            yield from (shape for (_, n), shape in self._named.items() if n == arity)
        else:
            named = self._named.get((fact.name, arity))
            if named is not None:
                yield named
        anything = self._any.get(arity)
        if anything is not None:
            yield anything


class _Shape:
    """The patterns of one name and arity: whether one has only variables for arguments
    (then every such fact overlaps it), the ground ones, and the others."""

    __slots__ = ("every", "ground", "partial")

    def __init__(self) -> None:
        self.every = False
        self.ground: set[Fact] = set()
        self.partial: list[Fact] = []

    def add(self, pattern: Fact) -> bool:
        """Add ``pattern`` (one not added before); whether that changes what overlaps it."""
        if all(is_var(a) for a in pattern.args):
            new, self.every = not self.every, True
            return new
        if pattern.is_ground():
            self.ground.add(pattern)
        else:
            self.partial.append(pattern)
        return True

    def holds(self, fact: Fact) -> bool:
        """``overlaps`` of a ground fact."""
        if self.every or fact in self.ground:
            return True
        return bool(self.partial) and any(_overlap(fact, p) for p in self.partial)

    def overlaps(self, fact: Fact) -> bool:
        """Whether one of its patterns could be ``fact`` (itself a pattern)."""
        return self.holds(fact) or (
            not fact.is_ground() and any(_overlap(fact, p) for p in self.ground))


def _overlap(a: Fact, b: Fact) -> bool:
    if len(a.args) != len(b.args):
        return False
    if a.name != b.name and not (is_var(a.name) or is_var(b.name)):
        return False
    return all(x == y or is_var(x) or is_var(y) for x, y in zip(a.args, b.args, strict=True))


def ground_relevance(space: OperatorSpace, goal: Iterable[Fact], proposals: GroundProposals,
                     models: Mapping[Op, list[tuple[Rule, dict[str, str]]]] | None = None
                     ) -> Relevance:
    """What can matter to reaching ``goal`` (patterns) in at most as many steps as the
    relaxed look-ahead took to the state ``proposals`` are ground in (``models``: every
    match there of each op's models, as the look-ahead found them; None: matched here)."""
    ops = _ground_ops(space, proposals, models)
    patterns = Patterns()
    for pattern in goal:
        patterns.add(pattern)
    layers: dict[Op, int] = {}
    pending = list(ops.values())
    layer = 0
    while pending:
        added = [g for g in pending if any(patterns.overlaps(c) for c in g.changes)]
        if not added:
            break
        for g in added:
            layers[g.op] = layer
            for t in g.tests:
                patterns.add(t)
        pending = [g for g in pending if g.op not in layers]
        layer += 1
    after = _Layers({op: layers.get(op) for op in ops})
    return Relevance(patterns.matters, after.__getitem__)


class _Layers(dict[Op, int | None]):
    """Each op's layer (None: it changes nothing that matters); 0 for an op not among them
    (no analysis of it was made), looked up by the search for every step."""

    def __missing__(self, op: Op) -> int | None:
        return 0


def _ground_ops(space: OperatorSpace, proposals: GroundProposals,
               models: Mapping[Op, list[tuple[Rule, dict[str, str]]]] | None
               ) -> dict[Op, GroundOp]:
    """Every op proposed in the look-ahead's state that some model of it applies to there."""
    ops: dict[Op, GroundOp] = {}
    for instance in proposals.instances:
        g = ops.setdefault(instance.op, GroundOp(instance.op, needs=instance.condition.needs))
        g.tests.update(instance.condition.needs)  # its positive patterns, ground
        g.tests.update(_negated(instance.rule.condition, instance.bindings))
        g.needs = g.needs & instance.condition.needs
    reached = proposals.reached
    for g in list(ops.values()):
        matched = model_matches(space, g.op, reached) if models is None else models[g.op]
        if not _modelled(g, matched):
            del ops[g.op]
    return ops


def _modelled(g: GroundOp, matched: list[tuple[Rule, dict[str, str]]]) -> bool:
    """Adds what ``g``'s models test and change by their matches ``matched``; whether any
    applies."""
    applies = bool(matched)
    adds: set[Fact] = set()
    deletes: set[Fact] = set()
    for model, bindings in matched:
        tests, added, deleted = _substituted(model, bindings)
        g.tests.update(tests)
        adds.update(added)
        deletes.update(deleted)
    clause = clause_model(g.op)  # an until predicate is a model of its subtask too
    if clause is not None:
        applies = True
        rule, bindings = clause
        adds.update(f.substitute(bindings) for e in rule.effects for f in e.add)
        deletes.update(f.substitute(bindings) for e in rule.effects for f in e.delete)
    # what it adds that every proposal of it needs holds already wherever it is proposed:
    # no change (recalling what is preferred, where it is known already)
    g.changes.update(deletes, (f for f in adds if f not in g.needs or f in deletes))
    if applies:
        g.changes.add(executed_fact(g.op))
    return applies


#: what a model tests, adds and deletes under bindings, by the model's identity (the entry
#: keeps the rule, so an identity is not reused while it is here), across searches
_SUBSTITUTED: dict[tuple[int, tuple[tuple[str, str], ...]],
                  tuple[Rule, tuple[tuple[Fact, ...], tuple[Fact, ...], tuple[Fact, ...]]]] = {}
_MOST = 20_000


def _substituted(model: Rule, bindings: Mapping[str, str]
                 ) -> tuple[tuple[Fact, ...], tuple[Fact, ...], tuple[Fact, ...]]:
    """What ``model`` tests (its condition's and its effects' patterns), adds and deletes
    under ``bindings``."""
    key = (id(model), tuple(sorted(bindings.items())))
    found = _SUBSTITUTED.get(key)
    if found is None:
        if len(_SUBSTITUTED) > _MOST:
            _SUBSTITUTED.clear()
        tests = [*_tested(model.condition, bindings), *(
            f for e in model.effects if e.when is not None for f in _tested(e.when, bindings))]
        found = _SUBSTITUTED[key] = (model, (
            tuple(tests), tuple(f.substitute(bindings) for e in model.effects for f in e.add),
            tuple(f.substitute(bindings) for e in model.effects for f in e.delete)))
    return found[1]


def _tested(condition: Condition, bindings: Mapping[str, str]) -> Iterator[Fact]:
    yield from (f.substitute(bindings) for f in condition.positive)
    yield from _negated(condition, bindings)


def _negated(condition: Condition, bindings: Mapping[str, str]) -> Iterator[Fact]:
    return (f.substitute(bindings) for conj in condition.negated for f in conj)


__all__ = ["ground_relevance"]
