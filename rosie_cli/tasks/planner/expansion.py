"""What a search expands: the successors of a state, the ops a policy prefers there, the same
successors with what each matched (for export), and the key a state is known by.

A state's proposals are found by the proposals ground for the search
(``tasks/planner/ground_proposals.py``: a subset test of each instance, and after a step only
of the instances the facts it changed concern). A step's next state is the model's prediction
without dependency records (:meth:`OperatorSpace.predict`, :meth:`OperatorSpace.change`); the
records are built for the plan found, when it is explained (:meth:`OperatorSpace.model`). What
an op changes and whether a policy prefers it are found by its models and policies ground once
by the op (``tasks/planner/grounded.py``: their preconditions a subset of the state's facts),
wherever the op binds every variable of them; and they are taken from the state a step came
from when no model (or policy) tests what the step changed (by name, or by name and first
argument where a pattern names its first argument).

States are known by the facts that matter: a history fact (``^executed``) that no pattern of a
proposal, policy, model or the goal could match is left out of a state's key, so two orders of
the same steps are one state; when some pattern tests the history of a task it does not name,
the whole history is kept.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from enum import Enum

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.ends import clause_model
from rosie_cli.tasks.innate.base import EXECUTED
from rosie_cli.tasks.planner import Step
from rosie_cli.tasks.planner.ground_proposals import GroundProposals
from rosie_cli.tasks.planner.grounded import (
    GroundCondition,
    GroundModel,
    PolicyIndex,
    ground_change,
    ground_models,
    ground_policies,
    policy_index,
)
from rosie_cli.tasks.planner.operators import OperatorSpace

#: The key of the start (how its facts differ from its own)
_NONE: frozenset[Fact] = frozenset()
#: A rule's dependencies: predicate names, and (name, first argument) pairs; None: any change.
Dependencies = tuple[frozenset[str], frozenset[tuple[str, str]]] | None
#: What a step adds and deletes (None: no model applies)
Change = tuple[frozenset[Fact], frozenset[Fact]] | None


class _Kind(Enum):
    """How a step of an op is predicted."""

    #: not at all: the op failed too often, or its steps change nothing that matters
    SKIPPED = "skipped"
    #: by its models, ground for the search
    GROUND = "ground"
    #: by its until clause (``space.predict``)
    CLAUSE = "clause"


@dataclass
class Expansion:
    """The expansion of one search from ``start``: not the ops that failed too often, nor at
    the start one that would go round in a circle."""

    space: OperatorSpace
    start: State
    failed: set[Op]
    circle: set[Op]
    #: the history patterns some condition or the goal tests (None: every history fact counts)
    history: tuple[Fact, ...] | None = ()
    #: whether a fact can matter to reaching the goal (None: every fact can)
    relevant: Callable[[Fact], bool] | None = None
    #: the proposals ground for the search (None: every state is matched by the space)
    ground: GroundProposals | None = None
    #: whether an op is in no shortest plan, its steps changing nothing that can matter
    #: (``Relevance.after`` is None): such a step is not predicted (None: every op may be)
    useless: Callable[[Op], bool] | None = None
    _ops: dict[State, list[Op]] = field(default_factory=dict)
    #: the ground proposal instances that apply in each state
    _applicable: dict[State, frozenset[int]] = field(default_factory=dict)
    _origin: dict[State, State] = field(default_factory=dict)
    _keys: dict[State, Hashable] = field(default_factory=dict)
    _changes: dict[State, dict[Op, Change]] = field(default_factory=dict)
    _changed: dict[State, tuple[set[str], set[tuple[str, str]]]] = field(default_factory=dict)
    _model_deps: dict[str, Dependencies] = field(default_factory=dict)
    _preferred: dict[State, dict[Op, bool]] = field(default_factory=dict)
    _alike: dict[State, Hashable] = field(default_factory=dict)
    #: each state's facts gone from its origin and new in it
    _delta: dict[State, tuple[frozenset[Fact], frozenset[Fact]]] = field(default_factory=dict)
    _history_tested: dict[Fact, bool] = field(default_factory=dict)
    #: each op's models ground by it (None: not exactly, the matcher decides)
    _grounded: dict[Op, list[GroundModel] | None] = field(default_factory=dict)
    #: each op's policies ground (in the look-ahead's state, with variables of their own)
    _ground_policies: dict[Op, list[GroundCondition]] = field(default_factory=dict)
    _covers: dict[State, bool] = field(default_factory=dict)
    #: how each op's steps are predicted
    _kinds: dict[Op, _Kind] = field(default_factory=dict)

    def __post_init__(self) -> None:
        space = self.space
        policies = space.rules.get(RuleKind.POLICY, space.task, space.goal) if space.goal else []
        self._policies = policies
        self._policy_deps = _union([_dependencies(r.condition) for r in policies])
        #: the tasks some policy can prefer an op of (no other op is preferred)
        self._preferring = space.policy_tasks()
        #: the policies ground in the look-ahead's state by op, once one is asked for
        self._policy_index: PolicyIndex | None = None

    def successors(self, s: State) -> list[tuple[Op, State]]:
        """The ops proposed in ``s`` that a model predicts, with the state each leads to; not
        those ``useless``: the state one leads to is alike ``s`` in every fact that matters,
        so a search would prune it anyway."""
        out = []
        origin, kinds = self._origin, self._kinds
        own = self._changes.setdefault(s, {})
        start = s is self.start
        for op in self.ops(s):
            kind = kinds.get(op)
            if kind is None:
                kind = kinds[op] = self._kind(op)
            if kind is _Kind.SKIPPED or (start and op in self.circle):
                continue
            if kind is _Kind.CLAUSE:
                child = self.space.predict(s, op)
                delta = None if child is None else \
                    (s.facts - child.facts, child.facts - s.facts)
            else:
                change = own[op] if op in own else own.setdefault(op, self._change(s, op))
                if change is None:
                    continue
                child, gone, new = s.change(add=change[0], delete=change[1])
                delta = gone, new
            if child is not None and delta is not None:
                out.append((op, child))
                if child not in origin:
                    origin[child] = s
                    self._delta[child] = delta
        return out

    def _kind(self, op: Op) -> _Kind:
        """How a step of ``op`` is predicted (if at all: not an op that failed, nor a useless
        one)."""
        if op in self.failed or (self.useless is not None and self.useless(op)):
            return _Kind.SKIPPED
        return _Kind.GROUND if clause_model(op) is None else _Kind.CLAUSE

    def prefer(self, s: State, ops: list[Op]) -> set[Op]:
        """The ops some policy prefers in ``s`` (as in the state it came from, for an op
        proposed there too, when no policy tests what changed between them)."""
        own: dict[Op, bool] = {}
        self._preferred[s] = own
        preferring = self._preferring
        if not preferring:
            return set()
        parent = self._origin.get(s)
        before = self._preferred.get(parent, {}) if parent is not None else {}
        kept = before if parent is not None and before and _untouched(
            self._policy_deps, *self._changes_from(parent, s)) else {}
        covered = self._covered(s)
        out = set()
        for op in ops:
            if op.task not in preferring:
                own[op] = False
                continue
            yes = kept.get(op)
            if yes is None:
                yes = self._prefers(s, op, covered)
            own[op] = yes
            if yes:
                out.add(op)
        return out

    def _prefers(self, s: State, op: Op, covered: bool) -> bool:
        """Whether some policy prefers ``op`` in ``s`` (as ``space.preferred`` says), by the
        policies ground for the op where the ground proposals are exact (``covered``)."""
        if not covered:
            return self.space.preferring(s, op) is not None
        for condition in self._policies_for(op):
            if condition.applies(s):
                return True
        return False

    def _policies_for(self, op: Op) -> list[GroundCondition]:
        """The policies ground for ``op``: by the op alone (remembered across searches), or,
        with variables of their own, by their every match in the look-ahead's state (each
        policy matched there once for the search, :class:`grounded.PolicyIndex`)."""
        found = self._ground_policies.get(op)
        if found is None:
            found = ground_policies(self._policies, op)
            if found is None:
                if self._policy_index is None:
                    assert self.ground is not None
                    self._policy_index = policy_index(self._policies, self.ground.reached)
                found = self._policy_index.conditions(op)
            self._ground_policies[op] = found
        return found

    def prepare(self) -> None:
        """Ground, before the search, the models and policies of every op the ground
        proposals can propose (but those skipped: failed, or useless), as a classical planner
        grounds its operators before it searches: the search then tests and applies them."""
        if self.ground is None:
            return
        for op in {i.op for i in self.ground.instances}:
            kind = self._kinds[op] = self._kind(op)
            if kind is _Kind.GROUND:
                self._ground_models(op)
            if kind is not _Kind.SKIPPED and op.task in self._preferring:
                self._policies_for(op)

    def steps(self, s: State) -> list[Step]:
        """The successors with what each matched, their dependency records (for export)."""
        out = []
        for p in self.space.proposals(s):
            if self._skipped(s, p.op):
                continue
            modelled, effects = self.space.model(s, p.op), self.space.effects(s, p.op)
            if modelled is None or effects is None:
                continue
            why = p.why + modelled.why
            out.append(Step(p.op, modelled.application.state, why.present,
                            why.absent + effects.conditions, effects.add, effects.delete))
        return out

    def key(self, s: State) -> Hashable:
        """What ``s`` is known by: its facts without the history no condition tests, as how
        they differ from the start's (a state's facts, and those of every other state of the
        search, are the start's with a few changes: two states have one key exactly when
        their facts but that history are the same, and the key is small). When an op is
        barred at the start, the start (and a state of the same facts, which shares its
        successors) is like no other state: the others' successors differ."""
        found = self._keys.get(s)
        if found is None:
            found = self._keys[s] = self._key(s)
        return found

    def _key(self, s: State) -> Hashable:
        if self.circle and s.facts == self.start.facts:
            return (s.facts,)
        if s == self.start:
            return _NONE
        parent = self._origin.get(s)
        before = self._keys.get(parent) if parent is not None else None
        if isinstance(before, frozenset):  # the parent's, and the change of the step
            gone, new = self._delta[s]
            changed = gone | new
            if self.history is None:
                return before ^ changed
            untested = [f for f in changed if f.name == EXECUTED and not self._tested(f)]
            return before ^ changed.difference(untested) if untested else before ^ changed
        return self._own(s) ^ self._own(self.start)

    def _own(self, s: State) -> frozenset[Fact]:
        """The facts of ``s`` a key is made of: not the history no condition tests."""
        return s.facts if self.history is None else frozenset(filter(self._counts, s.facts))

    def _counts(self, f: Fact) -> bool:
        """Whether a key has ``f`` (but history no condition tests)."""
        return f.name != EXECUTED or self._tested(f)

    def _tested(self, done: Fact) -> bool:
        """Whether some history pattern could match the history fact ``done``."""
        found = self._history_tested.get(done)
        if found is None:
            history = self.history or ()
            found = self._history_tested[done] = any(_fits(p, done) for p in history)
        return found

    def alike(self, s: State) -> Hashable:
        """What ``s`` is alike other states in (the same shortest plan to the goal): its
        relevant facts, as how they differ from the start's (the relevant facts of its key);
        the start is alike no other when an op is barred there."""
        key = self.key(s)
        if self.relevant is None or not isinstance(key, frozenset):
            return key
        found = self._alike.get(s)
        if found is None:
            found = self._alike[s] = frozenset(filter(self.relevant, key))
        return found

    def ops(self, s: State) -> list[Op]:
        """The ops of ``space.proposals(s)``, in the same order: by the ground proposals
        (tested again after a step only where the facts it changed concern them) wherever
        they are exact."""
        found = self._ops.get(s)
        if found is None:
            found = self._ops[s] = self._proposed_ops(s)
        return found

    def _proposed_ops(self, s: State) -> list[Op]:
        ground = self.ground
        if ground is None or not self._covered(s):
            return [p.op for p in self.space.proposals(s)]
        parent = self._origin.get(s)
        before = self._applicable.get(parent) if parent is not None else None
        if before is None:
            applicable = ground.applicable(s)
        else:
            gone, new = self._delta[s]
            applicable = ground.applicable_after(before, s, gone, new)
        self._applicable[s] = applicable
        return ground.ops(applicable)

    def _change(self, s: State, op: Op) -> Change:
        """What ``op`` changes in ``s`` (as ``space.change``): as in the state ``s`` came
        from when no model of the op tests what changed between them."""
        parent = self._origin.get(s)
        before = self._changes.get(parent, {}) if parent is not None else {}
        if op in before:
            assert parent is not None
            names, pairs = self._changes_from(parent, s)
            if _untouched(self._models_of(op.task), names, pairs):
                return before[op]
        grounded = self._ground_models(op)
        return self.space.change(s, op) if grounded is None else ground_change(grounded, s)

    def _ground_models(self, op: Op) -> list[GroundModel] | None:
        if op not in self._grounded:
            self._grounded[op] = ground_models(self.space.models(op.task), op)
        return self._grounded[op]

    def _covered(self, s: State) -> bool:
        """Whether the ground proposals (and policies) are exact in ``s``."""
        found = self._covers.get(s)
        if found is None:
            found = self._covers[s] = self.ground is not None and self.ground.covers(s)
        return found

    def _models_of(self, task: str) -> Dependencies:
        if task not in self._model_deps:
            self._model_deps[task] = _models_dependencies(self.space.models(task))
        return self._model_deps[task]

    def _changes_from(self, parent: State, s: State) -> tuple[set[str], set[tuple[str, str]]]:
        found = self._changed.get(s)
        if found is None:
            if self._origin.get(s) is parent:
                diff = self._delta[s][0] | self._delta[s][1]
            else:
                diff = parent.facts ^ s.facts
            found = self._changed[s] = ({f.name for f in diff},
                                        {(f.name, f.args[0]) for f in diff if f.args})
        return found

    def _skipped(self, s: State, op: Op) -> bool:
        return op in self.failed or (s is self.start and op in self.circle)


#: what each list of models tests, by the identity of the rules (immutable; the entry keeps
#: them, so an identity is not reused while it is here), across searches
_MODEL_DEPS: dict[tuple[int, ...], tuple[list[Rule], Dependencies]] = {}
_MOST = 5_000


def _models_dependencies(models: list[Rule]) -> Dependencies:
    """What the conditions of ``models`` (and of their effects) test."""
    key = tuple(map(id, models))
    found = _MODEL_DEPS.get(key)
    if found is None:
        if len(_MODEL_DEPS) > _MOST:
            _MODEL_DEPS.clear()
        found = _MODEL_DEPS[key] = (list(models), _union([
            _dependencies(c) for m in models
            for c in (m.condition, *(e.when for e in m.effects if e.when is not None))]))
    return found[1]


def _fits(pattern: Fact, fact: Fact) -> bool:
    """Whether ``pattern`` could match ``fact`` (its constants are the fact's)."""
    return len(pattern.args) == len(fact.args) and all(
        is_var(p) or p == a for p, a in zip(pattern.args, fact.args, strict=True))


def _dependencies(condition: Condition) -> Dependencies:
    names: set[str] = set()
    pairs: set[tuple[str, str]] = set()
    for p in (*condition.positive, *(f for conj in condition.negated for f in conj)):
        if is_var(p.name):
            return None
        if p.args and not is_var(p.args[0]):
            pairs.add((p.name, p.args[0]))
        else:
            names.add(p.name)
    return frozenset(names), frozenset(pairs)


def _union(every: list[Dependencies]) -> Dependencies:
    names: set[str] = set()
    pairs: set[tuple[str, str]] = set()
    for deps in every:
        if deps is None:
            return None
        names |= deps[0]
        pairs |= deps[1]
    return frozenset(names), frozenset(pairs)


def _untouched(deps: Dependencies, names: set[str], pairs: set[tuple[str, str]]) -> bool:
    if deps is None:
        return False
    own_names, own_pairs = deps
    return own_names.isdisjoint(names) and own_pairs.isdisjoint(pairs)
