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
the whole history is kept. What the search finds of each state is kept in one record of it
(:class:`Node`), found by the state's facts.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass, field

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.ends import clause_model
from rosie_cli.tasks.innate.base import EXECUTED
from rosie_cli.tasks.planner import Step
from rosie_cli.tasks.planner.dependencies import (
    Changed,
    Dependencies,
    changed,
    dependencies,
    fits,
    models_dependencies,
    union,
    untouched,
)
from rosie_cli.tasks.planner.ground_proposals import GroundProposals
from rosie_cli.tasks.planner.grounded import (
    GroundCondition,
    GroundModels,
    PolicyIndex,
    ground_models,
    ground_policies,
    policy_index,
)
from rosie_cli.tasks.planner.nodes import NONE, Change, Kind, Node
from rosie_cli.tasks.planner.operators import OperatorSpace

#: An op's models not ground yet
_UNGROUNDED = GroundModels(())
#: What an op changes in a state, not found yet
_UNKNOWN: Change = (NONE, NONE)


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
    #: each state's record, by its facts
    _nodes: dict[frozenset[Fact], Node] = field(default_factory=dict)
    _model_deps: dict[str, Dependencies] = field(default_factory=dict)
    _history_tested: dict[Fact, bool] = field(default_factory=dict)
    #: each op's models ground by it (None: not exactly, the matcher decides)
    _grounded: dict[Op, GroundModels | None] = field(default_factory=dict)
    #: each op's policies ground (in the look-ahead's state, with variables of their own)
    _ground_policies: dict[Op, list[GroundCondition]] = field(default_factory=dict)
    #: how each op's steps are predicted
    _kinds: dict[Op, Kind] = field(default_factory=dict)

    def __post_init__(self) -> None:
        space = self.space
        policies = space.rules.get(RuleKind.POLICY, space.task, space.goal) if space.goal else []
        self._policies = policies
        self._policy_deps = union([dependencies(r.condition) for r in policies])
        #: the tasks some policy can prefer an op of (no other op is preferred)
        self._preferring = space.policy_tasks()
        #: the policies ground in the look-ahead's state by op, once one is asked for
        self._policy_index: PolicyIndex | None = None
        #: the ground proposals of the ops a search tries (:meth:`prepare`: not those
        #: skipped)
        self._proposing = self.ground

    def node(self, s: State) -> Node:
        """The record of ``s`` (of every state of its facts)."""
        found = self._nodes.get(s.facts)
        if found is None:
            found = self._nodes[s.facts] = Node(s)
        return found

    def successors(self, s: State) -> list[tuple[Op, State]]:
        """The ops proposed in ``s`` that a model predicts, with the state each leads to; not
        those ``useless``: the state one leads to is alike ``s`` in every fact that matters,
        so a search would prune it anyway."""
        out = []
        nodes, kinds = self._nodes, self._kinds
        node = self.node(s)
        own = node.changes
        circle = self.circle if s is self.start else None
        for op in self._ops(node):
            kind = kinds.get(op) or self._kind_of(op)
            if kind is Kind.SKIPPED or (circle and op in circle):
                continue
            if kind is Kind.CLAUSE:
                child = self.space.predict(s, op)
                if child is None:
                    continue
                delta = (s.facts - child.facts, child.facts - s.facts)
            else:
                change = own.get(op, _UNKNOWN)
                if change is _UNKNOWN:
                    change = own[op] = self._change(node, op)
                if change is None:
                    continue
                child, gone, new = s.change(add=change[0], delete=change[1])
                delta = gone, new
            out.append((op, child))
            if child.facts not in nodes:
                made = nodes[child.facts] = Node(child)
                made.origin, made.delta = node, delta
        return out

    def _kind_of(self, op: Op) -> Kind:
        found = self._kinds.get(op)
        if found is None:
            found = self._kinds[op] = self._kind(op)
        return found

    def _tried(self, op: Op) -> bool:
        """Whether a search tries steps of ``op`` (its kind is not ``SKIPPED``)."""
        return self._kind_of(op) is not Kind.SKIPPED

    def _kind(self, op: Op) -> Kind:
        """How a step of ``op`` is predicted (if at all: not an op that failed, nor a useless
        one)."""
        if op in self.failed or (self.useless is not None and self.useless(op)):
            return Kind.SKIPPED
        return Kind.GROUND if clause_model(op) is None else Kind.CLAUSE

    def prefer(self, s: State, ops: list[Op]) -> set[Op]:
        """The ops some policy prefers in ``s`` (as in the state it came from, for an op
        proposed there too, when no policy tests what changed between them)."""
        node = self.node(s)
        own = node.preferred = {}
        preferring = self._preferring
        if not preferring:
            return set()
        parent = node.origin
        before = parent.preferred if parent is not None else {}
        kept = before if parent is not None and before and untouched(
            self._policy_deps, *self._changed(node)) else {}
        covered = self._covered(node)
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
        kinds = self._kinds
        for op in {i.op for i in self.ground.instances}:
            kind = kinds[op] = self._kind(op)
            if kind is Kind.GROUND:
                self._ground_models(op)
                self._models_of(op.task)
            if kind is not Kind.SKIPPED and op.task in self._preferring:
                self._policies_for(op)
        self._proposing = self.ground.restricted(
            lambda op: kinds[op] is not Kind.SKIPPED).indexed()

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
        node = self._nodes.get(s.facts)
        if node is None or node.key is None:  # not asked of this state before
            return self._key(self.node(s))
        return node.key

    def _key(self, node: Node) -> Hashable:
        found = node.key
        if found is None:
            found = node.key = self._made_key(node)
        return found

    def _made_key(self, node: Node) -> Hashable:
        s = node.state
        if self.circle and s.facts == self.start.facts:
            return (s.facts,)
        if s.facts == self.start.facts:
            return NONE
        parent = node.origin
        before = parent.key if parent is not None else None
        if isinstance(before, frozenset):  # the parent's, and the change of the step
            gone, new = node.delta
            diff = gone | new
            if self.history is None:
                return before ^ diff
            untested = [f for f in diff if f.name == EXECUTED and not self._tested(f)]
            return before ^ diff.difference(untested) if untested else before ^ diff
        return self._own(s) ^ self._own(self.start)

    def _own(self, s: State) -> frozenset[Fact]:
        """The facts of ``s`` a key is made of: not the history no condition tests."""
        if self.history is None:
            return s.facts
        return frozenset(f for f in s.facts if f.name != EXECUTED or self._tested(f))

    def _tested(self, done: Fact) -> bool:
        """Whether some history pattern could match the history fact ``done``."""
        history = self.history
        if not history:  # (None: every history fact counts, and none is asked about)
            return False
        found = self._history_tested.get(done)
        if found is None:
            found = self._history_tested[done] = any(fits(p, done) for p in history)
        return found

    def alike(self, s: State) -> Hashable:
        """What ``s`` is alike other states in (the same shortest plan to the goal): its
        relevant facts, as how they differ from the start's (the relevant facts of its key);
        the start is alike no other when an op is barred there."""
        node = self._nodes.get(s.facts)
        if node is not None and node.alike is not None:  # asked of this state before
            return node.alike
        node = self.node(s)
        key = self._key(node)
        if self.relevant is None or not isinstance(key, frozenset):
            return key
        found = node.alike
        if found is None:
            found = node.alike = frozenset(filter(self.relevant, key))
        return found

    def ops(self, s: State) -> list[Op]:
        """The ops of ``space.proposals(s)`` a search tries (not those skipped: failed, or
        useless), in the same order: by the ground proposals of those ops (tested again
        after a step only where the facts it changed concern them) wherever they are
        exact."""
        return self._ops(self.node(s))

    def _ops(self, node: Node) -> list[Op]:
        found = node.ops
        if found is None:
            found = node.ops = self._proposed_ops(node)
        return found

    def _proposed_ops(self, node: Node) -> list[Op]:
        ground, s = self._proposing, node.state
        if ground is None or not self._covered(node):
            return [p.op for p in self.space.proposals(s) if self._tried(p.op)]
        parent = node.origin
        before = parent.applicable if parent is not None else None
        if before is None:
            applicable = ground.applicable(s)
        else:
            gone, new = node.delta
            applicable = ground.applicable_after(before, s, gone, new)
        node.applicable = applicable
        if parent is not None and applicable == before and parent.ops is not None:
            return parent.ops  # the same instances: the same ops
        return ground.ops(applicable)

    def applicable(self, s: State) -> frozenset[int] | None:
        """The ground proposal instances found to apply in ``s`` (None: none were)."""
        return self.node(s).applicable

    def _change(self, node: Node, op: Op) -> Change:
        """What ``op`` changes in the node's state (as ``space.change``): as in the state it
        came from when no model of the op tests what changed between them."""
        parent = node.origin
        before = parent.changes.get(op, _UNKNOWN) if parent is not None else _UNKNOWN
        if before is not _UNKNOWN and untouched(self._models_of(op.task), *self._changed(node)):
            return before
        grounded = self._ground_models(op)
        s = node.state
        return self.space.change(s, op) if grounded is None else grounded.change(s)

    def _ground_models(self, op: Op) -> GroundModels | None:
        found = self._grounded.get(op, _UNGROUNDED)
        if found is _UNGROUNDED:
            found = self._grounded[op] = ground_models(self.space.models(op.task), op)
        return found

    def _covered(self, node: Node) -> bool:
        """Whether the ground proposals (and policies) are exact in the node's state: its
        facts are all reachable (those of its origin, if they are, but the new ones)."""
        found = node.covered
        if found is None:
            ground, parent = self.ground, node.origin
            if ground is None:
                found = False
            elif parent is not None and parent.covered:
                found = node.delta[1] <= ground.reached.facts
            else:
                found = ground.covers(node.state)
            node.covered = found
        return found

    def _models_of(self, task: str) -> Dependencies:
        if task not in self._model_deps:
            self._model_deps[task] = models_dependencies(self.space.models(task))
        return self._model_deps[task]

    def _changed(self, node: Node) -> Changed:
        """What the step from the node's origin changed."""
        found = node.changed
        if found is None:
            gone, new = node.delta
            found = node.changed = changed(gone | new)
        return found

    def _skipped(self, s: State, op: Op) -> bool:
        return op in self.failed or (s is self.start and op in self.circle)
