"""Action models ground once per op, in pyperplan's style: an op's model applies in a state
when its ground preconditions are a subset of the state's facts (and no negated conjunction
holds), and it changes the state by a fixed add and delete set.

This is exact where the op binds every variable of a model's positive conditions: then
:meth:`OperatorSpace.change` finds the same first model, with the same single match, and the
same change. What an effect with a ``when`` condition does depends on the state, so those
effects are matched in each state (under the op's bindings), the others ground once; an
op's models, with their conditional effects, run as one function of Python code made from
them (``codegen.changer``). For an op whose model has variables of its own,
:func:`ground_models` says None and the search asks the matcher, as before. Policies are
ground for an op alike; one with variables of its own is ground in the relaxed look-ahead's
state, by every match there (:func:`ground_in`), for the states whose facts are all in it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property, partial
from typing import TypeVar

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.matcher import holds as matcher_holds
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Effect, Op, changes, unify_op
from rosie_cli.tasks.ends import plain
from rosie_cli.tasks.innate.base import executed_fact
from rosie_cli.tasks.planner.codegen import Mode, changer, generated
from rosie_cli.tasks.planner.compiled import Join, Template, join

#: What a step adds and deletes
Change = tuple[frozenset[Fact], frozenset[Fact]]
_EMPTY = State()
#: entries past which a table kept across searches is emptied
_MOST = 20_000


@dataclass(frozen=True)
class Exists:
    """A conjunction with variables of its own ("something open blocks it": ``blocks(?x,
    e6)``, ``open(?x)``): whether it matches in a state, by its join (compiled) until a first
    match; by the matcher where a pattern's name is a variable."""

    positive: tuple[Fact, ...]
    joined: Join | None = None
    #: whether it matches in a state
    holds: Callable[[State], bool] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        run = partial(matcher_holds, Condition(self.positive)) if self.joined is None else \
            generated(self.joined, Mode.HOLDS)
        object.__setattr__(self, "holds", run)


#: each absence test with variables of its own, as an :class:`Exists`, across searches (the
#: proposals are ground again in each search; a join made once is made into code once)
_EXISTS: dict[tuple[Fact, ...], Exists] = {}


def exists(conj: tuple[Fact, ...]) -> Exists:
    """``conj`` (with variables of its own) as an :class:`Exists`."""
    found = _EXISTS.get(conj)
    if found is None:
        if len(_EXISTS) > _MOST:
            _EXISTS.clear()
        found = _EXISTS[conj] = Exists(conj, join(conj))
    return found


@dataclass(frozen=True)
class GroundCondition:
    """A condition ground as far as a match goes: the facts it needs, and its absence tests
    (those of ground facts by membership, those with variables of their own by matching)."""

    needs: frozenset[Fact] = frozenset()
    ground_absent: tuple[frozenset[Fact], ...] = ()
    open_absent: tuple[Exists, ...] = ()

    def applies(self, state: State) -> bool:
        return self.needs <= state.facts and self.none_absent(state)

    def none_absent(self, state: State) -> bool:
        """Whether none of its absence tests holds in ``state``."""
        facts = state.facts
        for ground in self.ground_absent:  # loops, not any(): most conditions have none
            if ground <= facts:
                return False
        for conj in self.open_absent:
            if conj.holds(state):
                return False
        return True

    def absent_names(self) -> set[str]:
        """The names its absence tests read."""
        return {f.name for conj in (*self.ground_absent, *(c.positive for c in self.open_absent))
                for f in conj}


def ground_condition(condition: Condition, bindings: Mapping[str, str],
                     tested: Callable[[tuple[Fact, ...]], bool] = lambda conj: True
                     ) -> GroundCondition:
    """``condition`` under ``bindings`` (its absence tests only where ``tested``)."""
    absent = [tuple(f.substitute(bindings) for f in conj) for conj in condition.negated
              if tested(conj)]
    return GroundCondition(
        frozenset(p.substitute(bindings) for p in condition.positive),
        tuple(frozenset(c) for c in absent if all(f.is_ground() for f in c)),
        tuple(exists(c) for c in absent if not all(f.is_ground() for f in c)))


@dataclass(frozen=True)
class Conditional:
    """An effect with a ``when`` condition, under an op's bindings: what it adds and deletes
    for each match of its condition in a state. A condition of patterns (with absence tests
    and distinct terms its variables make ground: ``reachable(?x)``, ``?x`` not ``e3``) is
    compiled to a join (``compiled.Join``), one of absence tests alone (not in a closed
    container) is tested as they are; any other is matched."""

    when: Condition
    bindings: tuple[tuple[str, str], ...]
    add: tuple[Fact, ...]
    delete: tuple[Fact, ...]
    #: the condition ground by the op and compiled, with what the effect adds and deletes
    #: as places of its slots (None: not compiled)
    joined: Join | None = None
    made: tuple[tuple[Template, ...], tuple[Template, ...]] = ((), ())
    #: a condition of absence tests alone, ground by the op: one instance when it applies,
    #: adding the ground facts of ``add``
    unless: GroundCondition | None = None
    ground_add: tuple[Fact, ...] = ()

    @cached_property
    def _applied(self) -> Callable[[State, set[Fact], set[Fact]], None]:
        """The compiled condition's code (``codegen``), adding and deleting what it does,
        made once asked for (a search runs an op's effects in its models' code,
        ``codegen.changer``)."""
        assert self.joined is not None
        return generated(self.joined, Mode.APPLY, self.made)

    def apply(self, state: State, adds: set[Fact], deletes: set[Fact]) -> None:
        """Put in ``adds`` every ground fact an instance in ``state`` adds, in ``deletes``
        every fact one deletes."""
        if self.unless is not None:  # one instance, of no bindings of its own
            if self.unless.applies(state):
                adds.update(self.ground_add)
                deletes.update(self.delete)
            return
        if self.joined is not None:
            self._applied(state, adds, deletes)
            return
        for found in match(self.when, state, dict(self.bindings)):
            for f in self.add:
                g = f.substitute(found)
                if g.is_ground():
                    adds.add(g)
            deletes.update(f.substitute(found) for f in self.delete)


def conditional(effect: Effect, bindings: Mapping[str, str]) -> Conditional:
    """``effect`` (with a ``when``) under an op's ``bindings``."""
    when = effect.when
    assert when is not None
    add = tuple(f.substitute(bindings) for f in effect.add)
    delete = tuple(f.substitute(bindings) for f in effect.delete)
    by_matcher = Conditional(when, tuple(sorted(bindings.items())), add, delete)
    if not when.positive and not when.distinct:  # its ground facts, made from no match
        return replace(by_matcher, unless=ground_condition(when, bindings),
                       ground_add=tuple(f for f in add if f.is_ground()))
    if not when.positive:
        return by_matcher
    compiled = join(tuple(f.substitute(bindings) for f in when.positive),
                    tuple(tuple(f.substitute(bindings) for f in conj) for conj in when.negated),
                    tuple((bindings.get(a, a), bindings.get(b, b)) for a, b in when.distinct))
    if compiled is None:
        return by_matcher
    made_add = [compiled.template(f) for f in add]
    made_delete = [compiled.template(f) for f in delete]
    if None in made_add or None in made_delete:
        return by_matcher  # a term neither the op nor a pattern binds
    return replace(by_matcher, joined=compiled,
                   made=(tuple(made_add), tuple(made_delete)))  # type: ignore[arg-type]


@dataclass(frozen=True)
class GroundModel:
    """One model of an op, ground by the op's arguments."""

    condition: GroundCondition
    #: what the effects without a ``when`` condition (and the op's history fact) change
    fixed: Change
    #: the effects with a ``when`` condition, matched in each state
    dynamic: tuple[Conditional, ...]


@dataclass(frozen=True)
class GroundModels:
    """An op's models ground by it, in order; and what the first that applies in a state
    changes there (None: none applies), as code made from them (``codegen.changer``)."""

    models: tuple[GroundModel, ...]
    change: Callable[[State], Change | None] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "change", changer(self.models))


#: ground rules by op, whether they are models, and the identity of the rules (rules are
#: immutable; the entry keeps them, so an identity is not reused while it is here), across
#: searches
_CACHE: dict[tuple[Op, bool, tuple[int, ...]], tuple[list[Rule], object]] = {}
_T = TypeVar("_T")


def ground_models(models: list[Rule], op: Op) -> GroundModels | None:
    """:func:`grounded` (the models of ``op``'s task, for the op without its end or start
    clause), remembered across searches while the models are the same rules."""
    return _remembered(models, op, True,
                       lambda found: None if found is None else GroundModels(tuple(found)))


def ground_policies(policies: list[Rule], op: Op) -> list[GroundCondition] | None:
    """The conditions of the policies ground for ``op`` (``OperatorSpace.preferred`` matches
    them against the op itself), remembered across searches: some policy prefers it in a
    state when one of these applies there; None if one has variables of its own (then
    :func:`ground_in`)."""
    return _remembered(policies, op, False,
                       lambda found: None if found is None else [g.condition for g in found])


def _remembered(rules: list[Rule], op: Op, modelled: bool,
                made: Callable[[list[GroundModel] | None], _T]) -> _T:
    key = (op, modelled, tuple(map(id, rules)))
    found = _CACHE.get(key)
    if found is None:
        if len(_CACHE) > _MOST:
            _CACHE.clear()
        found = _CACHE[key] = (list(rules), made(
            grounded(rules, op, plain(op) if modelled else op)))
    return found[1]  # type: ignore[return-value]


def ground_in(rules: list[Rule], op: Op, reached: State) -> list[GroundCondition]:
    """The conditions of ``rules`` (policies, matched against ``op`` itself) ground by every
    match of their positive patterns in ``reached`` under the op's bindings. In a state
    whose facts are all in ``reached``, some rule matches ``op`` exactly when one of these
    applies: a match there is a match in ``reached``, and absence tests are made in each
    state."""
    out: list[GroundCondition] = []
    for rule, bindings in _unified(rules, op):
        condition = rule.condition
        positive = Condition(condition.positive, (), condition.distinct)
        out.extend(ground_condition(condition, found)
                   for found in match(positive, reached, bindings))
    return out


@dataclass(frozen=True)
class PolicyIndex:
    """The conditions of policies (matched against an op itself) ground by every match of
    their positive patterns in a state, by the op each prefers there: one match of each rule
    for a search, not one for each op (:func:`ground_in` says the same of one op). A rule
    whose op a match does not ground (a variable of the op no pattern binds) is ground by
    op."""

    by_op: Mapping[Op, list[GroundCondition]]
    by_matcher: list[Rule]
    reached: State

    def conditions(self, op: Op) -> list[GroundCondition]:
        """As ``ground_in(rules, op, reached)``, but in another order."""
        return [*self.by_op.get(op, ()), *ground_in(self.by_matcher, op, self.reached)]


def policy_index(rules: list[Rule], reached: State) -> PolicyIndex:
    """The conditions of ``rules`` ground in ``reached``, by op."""
    by_op: dict[Op, list[GroundCondition]] = {}
    by_matcher: list[Rule] = []
    for rule in rules:
        if rule.op is None:
            continue
        condition = rule.condition
        if not rule.op.variables() <= {v for p in condition.positive for v in p.variables()}:
            by_matcher.append(rule)
            continue
        positive = Condition(condition.positive, (), condition.distinct)
        for found in match(positive, reached):
            by_op.setdefault(rule.op.substitute(found), []).append(
                ground_condition(condition, found))
    return PolicyIndex(by_op, by_matcher, reached)


def _unified(rules: list[Rule], target: Op) -> Iterator[tuple[Rule, dict[str, str]]]:
    """Each rule (in order) whose op unifies with ``target``, with the bindings."""
    for rule in rules:
        if rule.op is not None:
            bindings = unify_op(rule.op, target)
            if bindings is not None:
                yield rule, bindings


def grounded(rules: list[Rule], op: Op, target: Op) -> list[GroundModel] | None:
    """The rules (``rules``: in order) ground by unifying their op with ``target``, leaving
    out those that can never apply to it; None if one cannot be ground exactly. What each
    changes is what the model does for ``op`` (with its history fact)."""
    out: list[GroundModel] = []
    for rule, bindings in _unified(rules, target):
        condition = rule.condition
        if any(is_var(t) and t not in bindings
               for p in condition.positive for t in (p.name, *p.args)):
            return None
        if not all(bindings.get(a, a) != bindings.get(b, b) for a, b in condition.distinct):
            continue
        out.append(GroundModel(
            ground_condition(condition, bindings),
            changes(_EMPTY, [e for e in rule.effects if e.when is None], bindings,
                    (executed_fact(op),)),
            tuple(conditional(e, bindings) for e in rule.effects if e.when is not None)))
    return out


def ground_change(models: GroundModels, state: State) -> Change | None:
    """What the first model that applies in ``state`` changes (None: none applies)."""
    return models.change(state)
