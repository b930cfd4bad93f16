"""The operator space of one task context: which subtasks are proposed in a state, which a
policy prefers, and how an action model changes a state. Execution, search and explanation
all decide through this one place, so they can never disagree about what is possible."""

from __future__ import annotations

from collections.abc import Collection, Iterable, Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property

from rosie_cli.memory.facts import SELF, Fact, State, is_var
from rosie_cli.memory.matcher import match
from rosie_cli.memory.procedural import Rule, RuleKind, RuleStore
from rosie_cli.memory.schema import (
    Application,
    Op,
    Why,
    applied,
    apply_effects,
    changes,
    why_of,
)
from rosie_cli.memory.vocabulary import BLOCKS, PART_OF, SpatialRelation, is_context
from rosie_cli.tasks.ends import UNTIL, clause_model, plain, until_fact
from rosie_cli.tasks.innate.base import EXECUTED, executed_fact


@dataclass(frozen=True)
class Proposed:
    """A proposed subtask, the rule that proposed it and what that rule matched (``why``,
    made when asked for: most proposals are never explained)."""

    op: Op
    rule: Rule
    bindings: Mapping[str, str] = field(compare=False, repr=False)

    @cached_property
    def why(self) -> Why:
        return why_of(self.rule.condition, self.bindings)


@dataclass(frozen=True)
class Modelled:
    """The result of simulating an op: the rule used and the application with dependencies."""

    rule: Rule
    application: Application
    why: Why


@dataclass(frozen=True)
class Changes:
    """What the steps of a space can add or delete: predicates by name, and by arity those
    a model names by a variable (put down adds ``?r(?o, ?d)``: any relation); every other
    predicate is static."""

    names: frozenset[str]
    arities: frozenset[int] = frozenset()

    def static(self, fact: Fact) -> bool:
        return not is_var(fact.name) and fact.name not in self.names and \
            len(fact.args) not in self.arities


class OperatorSpace:
    """Proposals, preferences and models for subtasks of ``task`` under goal ``goal``.

    ``exclude`` are the ops being executed (the task and the ones it is a step of): proposing
    one of them again would go round in circles. The same task with other arguments is fine
    (approaching the fridge while approaching the spoon in it).
    """

    def __init__(self, rules: RuleStore, task: str, goal: str | None,
                 exclude: Iterable[Op] = (), every: bool = False) -> None:
        self.rules = rules
        self.task = task
        self.goal = goal
        self.exclude = frozenset(exclude)
        #: whether ``proposals`` matches every rule whatever tasks it is asked for
        self.every = every

    @cached_property
    def _proposal_rules(self) -> list[Rule]:
        return self.rules.get(RuleKind.SUBTASK_PROPOSAL, self.task) + \
            self.rules.of_kind(RuleKind.TASK_PROPOSAL)

    def proposal_rules(self) -> list[Rule]:
        return self._proposal_rules

    @cached_property
    def changes(self) -> Changes | None:
        """What some step of this space can change (None: anything, as an until clause
        naming its predicate by a variable)."""
        names, arities = {EXECUTED}, set()
        tasks = set()
        for rule in self._proposal_rules:
            assert rule.op is not None
            tasks.add(rule.op.task)
            clause = rule.op.arg(UNTIL)
            if clause is not None and clause.relation:
                if is_var(clause.relation):
                    return None
                names.add(clause.relation)
        for task in tasks:
            for model in self.models(task):
                for f in (f for e in model.effects for f in (*e.add, *e.delete)):
                    (arities.add(len(f.args)) if is_var(f.name) else names.add(f.name))
        return Changes(frozenset(names), frozenset(arities))

    def models(self, task: str) -> list[Rule]:
        return _models_for(self.rules, task)

    def proposals(self, state: State, tasks: Collection[str] | None = None) -> list[Proposed]:
        """Every proposed subtask in ``state``, deduplicated, in a deterministic order; with
        ``tasks``, only the subtasks of those tasks (the same ones, in the same order, as
        those of the whole list: only a rule proposing a task proposes its subtasks, so no
        other rule is matched)."""
        return self.collect((rule, rule.matches(state))
                            for rule in self._proposing(None if self.every else tasks))

    def collect(self, matched: Iterable[tuple[Rule, Iterable[dict[str, str]]]]
                ) -> list[Proposed]:
        """The proposals of rules matched (in rule order, each with its matches): the first
        rule and match of each op, ops not excluded, in op order."""
        found: dict[Op, Proposed] = {}
        for rule, matches in matched:
            assert rule.op is not None
            for bindings in matches:
                op = rule.op.substitute(bindings)
                if op in found or op in self.exclude or op.variables():
                    continue
                found[op] = Proposed(op, rule, bindings)
        return [found[op] for op in sorted(found, key=op_order)]

    def _proposing(self, tasks: Collection[str] | None) -> Iterable[Rule]:
        """The proposal rules of subtasks of ``tasks`` (None: of every task), in order."""
        if tasks is None:
            return self._proposal_rules
        own = [r for r in self.rules.get(RuleKind.SUBTASK_PROPOSAL, self.task)
               if r.op is not None and r.op.task in tasks]
        return own + [r for task in sorted(tasks)
                      for r in self.rules.get(RuleKind.TASK_PROPOSAL, task)]

    def policy_tasks(self) -> frozenset[str]:
        """The tasks some policy rule of this context prefers subtasks of: only their
        proposals can be preferred."""
        if self.goal is None:
            return frozenset()
        return frozenset(r.op.task for r in self.rules.get(RuleKind.POLICY, self.task, self.goal)
                         if r.op is not None)

    def preferred(self, state: State, candidates: list[Proposed]) -> list[tuple[Proposed, Rule]]:
        """Candidates some policy rule of this context prefers, with the rule."""
        out: list[tuple[Proposed, Rule]] = []
        for candidate in candidates:
            rule = self.preferring(state, candidate.op)
            if rule is not None:
                out.append((candidate, rule))
        return out

    def preferring(self, state: State, op: Op) -> Rule | None:
        """The first policy rule of this context that prefers ``op`` in ``state``."""
        if self.goal is None:
            return None
        for rule in self.rules.get(RuleKind.POLICY, self.task, self.goal):
            if next(rule.matches(state, op), None) is not None:
                return rule
        return None

    def model(self, state: State, op: Op) -> Modelled | None:
        """Simulate ``op`` with the first action model that applies (to it without its end
        clause), or None if none does; an until predicate the op carries is a model of it
        too (ch. 9.3.2), on its own or on top of the task's."""
        clause = clause_model(op)
        for rule in _models_for(self.rules, op.task):
            for bindings in rule.matches(state, plain(op)):
                return _modelled(state, op, rule, bindings, clause)
        return _modelled(state, op, *clause, None) if clause is not None else None

    def predict(self, state: State, op: Op) -> State | None:
        """The state :meth:`model` predicts (``model(state, op).application.state``), without
        its dependency records: what a search needs of each step."""
        clause = clause_model(op)
        for rule in _models_for(self.rules, op.task):
            for bindings in rule.matches(state, plain(op)):
                if clause is None:
                    return applied(state, rule.effects, bindings, (executed_fact(op),))
                return _done(applied(state, rule.effects, bindings), op, clause)
        return _done(state, op, clause) if clause is not None else None

    def change(self, state: State, op: Op) -> tuple[frozenset[Fact], frozenset[Fact]] | None:
        """For an op without an end clause: what :meth:`predict` adds and deletes
        (``state.changed(*change)`` is its prediction), or None if no model applies."""
        assert clause_model(op) is None
        for rule in _models_for(self.rules, op.task):
            for bindings in rule.matches(state, plain(op)):
                return changes(state, rule.effects, bindings, (executed_fact(op),))
        return None

    def effects(self, state: State, op: Op) -> Effects | None:
        """For export: what the model :meth:`model` uses does in ``state``, every fact it
        adds or deletes (whether or not it holds already), and the conditions its effects
        were matched with (ground as far as the op goes)."""
        clause = clause_model(op)
        parts = [clause] if clause is not None else []
        for rule in _models_for(self.rules, op.task):
            for bindings in rule.matches(state, plain(op)):
                return _effects(state, op, [(rule, bindings), *parts])
        return _effects(state, op, parts) if parts else None

    def has_model(self, op: Op) -> bool:
        return bool(_models_for(self.rules, op.task)) or until_fact(op) is not None


def op_order(op: Op) -> tuple[str, tuple[tuple[str, str, str], ...]]:
    """Op order (the dataclass's: task, then arguments field by field), as plain tuples,
    compared without calling the dataclasses' methods."""
    return op.task, tuple((a.role, a.value, a.relation) for a in op.args)


def _modelled(state: State, op: Op, rule: Rule, bindings: dict[str, str],
              clause: tuple[Rule, dict[str, str]] | None) -> Modelled:
    application = apply_effects(state, rule.effects, bindings)
    if clause is not None:  # the end clause's predicate, after what the task's model did
        extra = apply_effects(application.state, clause[0].effects, clause[1])
        application = Application(extra.state, {**application.added, **extra.added},
                                  {**application.deleted, **extra.deleted})
        rule = replace(rule, effects=rule.effects + clause[0].effects)
    done = executed_fact(op)
    application.state = application.state.changed(add=(done,))
    application.added.setdefault(done, Why())
    return Modelled(rule, application, why_of(rule.condition, bindings))


def _done(state: State, op: Op, clause: tuple[Rule, dict[str, str]] | None) -> State:
    """``state`` after the end clause's predicate (if any), with ``op`` done."""
    if clause is not None:
        state = applied(state, clause[0].effects, clause[1])
    return state.changed(add=(executed_fact(op),))


@dataclass(frozen=True)
class Effects:
    add: tuple[Fact, ...]
    delete: tuple[Fact, ...]
    conditions: tuple[tuple[Fact, ...], ...]


def _effects(state: State, op: Op, parts: list[tuple[Rule, dict[str, str]]]) -> Effects:
    adds: dict[Fact, None] = {}
    deletes: dict[Fact, None] = {}
    conditions: list[tuple[Fact, ...]] = []
    for rule, bindings in parts:
        for effect in rule.effects:
            found: list[dict[str, str]] = [dict(bindings)]
            if effect.when is not None:
                when = effect.when.substitute(bindings)
                conditions += [when.positive, *when.negated]
                found = list(match(effect.when, state, bindings))
            for instance in found:
                adds.update((f, None) for f in (t.substitute(instance) for t in effect.add)
                            if f.is_ground())
                deletes.update((t.substitute(instance), None) for t in effect.delete)
    adds[executed_fact(op)] = None
    return Effects(tuple(adds), tuple(f for f in deletes if f not in adds and f.is_ground()),
                   tuple(c for c in conditions if c))


def _models_for(rules: RuleStore, task: str) -> list[Rule]:
    return rules.get(RuleKind.ACTION_MODEL, task)


def relevant_entities(state: State, seeds: Iterable[str]) -> frozenset[str]:
    """The seeds, what holds them (transitively: the surface or receptacle they are on or in;
    a person holding one), what is in the way of them, their parts (the cooler's button), and
    the object in the robot's hand: the entities worth planning about."""
    spatial = {r.value for r in SpatialRelation}
    out = set(seeds) | {SELF}
    out.update(f.args[0] for f in state.named("grabbed"))
    frontier = list(out)
    while frontier:
        entity = frontier.pop()
        for name in spatial:
            for f in state.named_first(name, entity):
                if f.args[1] not in out:
                    out.add(f.args[1])
                    frontier.append(f.args[1])
        for f in state.named("holding"):  # someone holding it
            if f.args[1] == entity and f.args[0] not in out:
                out.add(f.args[0])
        for f in state.named(BLOCKS):  # something in the way of it
            if f.args[1] == entity and f.args[0] not in out:
                out.add(f.args[0])
                frontier.append(f.args[0])
        for f in state.named(PART_OF):  # a part of it (the water cooler's button)
            if f.args[1] == entity and f.args[0] not in out:
                out.add(f.args[0])
    return frozenset(out)


def project(state: State, entities: frozenset[str], symbols: frozenset[str]) -> State:
    """The part of ``state`` about ``entities``: facts whose entity arguments are all in it.
    ``symbols`` are every entity handle (other arguments are constants and always kept)."""
    def keep(f: Fact) -> bool:
        if is_context(f.name):
            return True
        return all(a in entities or a not in symbols for a in f.args)
    return State(f for f in state if keep(f))
