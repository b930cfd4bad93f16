"""Task operators and action-model effects: the vocabulary rules are written in.

An :class:`Op` is a task with its arguments, ground (``put-down1(e3, on(e7))``) or a template
over variables (``put-down1(?o, ?r(?d))``). An :class:`Effect` adds and deletes facts, once or for
every match of its ``when`` condition; applying effects records which facts each added or
deleted fact depends on, which is what explanation-based learning backtraces through.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from rosie_cli.memory.facts import Bindings, Fact, State, is_var
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.vocabulary import COMPLEMENT, ContextPredicate


@dataclass(frozen=True, order=True)
class Arg:
    """One argument: ``arg1`` an entity; ``arg2`` a partial predicate ``relation(entity)``."""

    role: str
    value: str
    relation: str = ""

    def substitute(self, bindings: Bindings) -> Arg:
        return Arg(
            self.role,
            bindings.get(self.value, self.value) if is_var(self.value) else self.value,
            bindings.get(self.relation, self.relation) if is_var(self.relation) else self.relation,
        )

    def terms(self) -> tuple[str, ...]:
        return (self.relation, self.value) if self.relation else (self.value,)

    def context_fact(self) -> Fact:
        return Fact("^" + self.role, self.terms())


@dataclass(frozen=True, order=True)
class Op:
    """A task operator: the task's handle (``move1``) and its arguments, ordered by role."""

    task: str
    args: tuple[Arg, ...] = ()

    def __hash__(self) -> int:
        """The hash of its fields, computed once: ops are keys of the planner's tables,
        looked up many times for each state of a search."""
        try:
            return self._hash  # type: ignore[attr-defined]
        except AttributeError:
            found = hash((self.task, self.args))
            object.__setattr__(self, "_hash", found)
            return found

    def substitute(self, bindings: Bindings) -> Op:
        return Op(self.task, tuple(a.substitute(bindings) for a in self.args))

    def renamed(self, names: dict[str, str]) -> Op:
        """The op with entity handles renamed (two entities became one)."""
        if not names:
            return self
        return Op(self.task, tuple(Arg(a.role, names.get(a.value, a.value), a.relation)
                                   for a in self.args))

    def arg(self, role: str) -> Arg | None:
        return next((a for a in self.args if a.role == role), None)

    def entities(self) -> tuple[str, ...]:
        return tuple(a.value for a in self.args)

    def variables(self) -> set[str]:
        return {t for a in self.args for t in a.terms() if is_var(t)}

    def context_facts(self) -> tuple[Fact, ...]:
        return tuple(a.context_fact() for a in self.args)

    def __str__(self) -> str:
        inner = ", ".join(f"{a.relation}({a.value})" if a.relation else a.value for a in self.args)
        return f"{self.task}({inner})"


def unify_op(template: Op, ground: Op, bindings: Bindings | None = None) -> dict[str, str] | None:
    """Bindings under which ``template`` equals ``ground``, or None."""
    if template.task != ground.task or len(template.args) != len(ground.args):
        return None
    out = dict(bindings or {})
    for t, g in zip(template.args, ground.args, strict=True):
        if t.role != g.role:
            return None
        for term, value in ((t.value, g.value), (t.relation, g.relation)):
            if is_var(term):
                if out.setdefault(term, value) != value:
                    return None
            elif term != value:
                return None
    return out


def goal_facts(desired: Iterable[Fact]) -> tuple[Fact, ...]:
    """Context facts ``^goal(name, args...)`` that let rules test the current goal."""
    return tuple(Fact(ContextPredicate.GOAL.value, (d.name, *d.args)) for d in desired)


@dataclass(frozen=True)
class Effect:
    """Add and delete facts; with a ``when`` condition, once for every match of it."""

    add: tuple[Fact, ...] = ()
    delete: tuple[Fact, ...] = ()
    when: Condition | None = None


def becomes(word: str, entity: str) -> Effect:
    """The effect that a state word now holds of ``entity`` (and its complement no longer)."""
    return Effect(add=(Fact(word, (entity,)),), delete=(Fact(COMPLEMENT[word], (entity,)),))


@dataclass(frozen=True)
class Why:
    """What a derived fact depended on: facts that were present, and conjunctions that were
    tested absent (partly ground; their remaining variables are local to the test)."""

    present: tuple[Fact, ...] = ()
    absent: tuple[tuple[Fact, ...], ...] = ()

    def __add__(self, other: Why) -> Why:
        return Why(self.present + other.present, self.absent + other.absent)


def why_of(condition: Condition, bindings: Bindings) -> Why:
    """The dependency record of a condition matched under ``bindings``."""
    ground = condition.substitute(bindings)
    return Why(ground.positive, ground.negated)


@dataclass
class Application:
    """The result of applying effects: the new state and, for every fact added or deleted,
    what in the old state it depended on (what a ``when`` condition matched)."""

    state: State
    added: dict[Fact, Why] = field(default_factory=dict)
    deleted: dict[Fact, Why] = field(default_factory=dict)


def apply_effects(state: State, effects: Iterable[Effect], bindings: Bindings) -> Application:
    """Apply effects under ``bindings``; a fact left with an unbound variable is not added (so
    one model serves a task with and without its optional arguments)."""
    adds: dict[Fact, Why] = {}
    deletes: dict[Fact, Why] = {}
    for effect in effects:
        for found, support in _instances(effect, state, bindings):
            for f in effect.add:
                ground = f.substitute(found)
                if ground.is_ground():
                    adds.setdefault(ground, support)
            for f in effect.delete:
                ground = f.substitute(found)
                if ground in state:
                    deletes.setdefault(ground, support)
    added = {f: s for f, s in adds.items() if f not in state}
    new_state = state.changed(add=added, delete=(f for f in deletes if f not in adds))
    return Application(new_state, added, deletes)


def changes(state: State, effects: Iterable[Effect], bindings: Bindings,
            also: Iterable[Fact] = ()) -> tuple[frozenset[Fact], frozenset[Fact]]:
    """What effects do in ``state``, without dependency records: every ground fact they add
    (and ``also``), every one they delete and do not add; ``state.changed(*changes(...))``
    is the state :func:`apply_effects` makes (what a search needs of a model: the records are
    built for the plan found, when it is explained)."""
    adds: dict[Fact, None] = dict.fromkeys(also)
    deletes: dict[Fact, None] = {}
    for effect in effects:
        instances = (bindings,) if effect.when is None else match(effect.when, state, bindings)
        for found in instances:
            for f in effect.add:
                ground = f.substitute(found)
                if ground.is_ground():
                    adds[ground] = None
            for f in effect.delete:
                deletes[f.substitute(found)] = None
    return frozenset(adds), frozenset(f for f in deletes if f not in adds)


def applied(state: State, effects: Iterable[Effect], bindings: Bindings,
            also: Iterable[Fact] = ()) -> State:
    """The state :func:`apply_effects` makes, without the dependency records."""
    add, delete = changes(state, effects, bindings, also)
    return state.changed(add=add, delete=delete)


def _instances(effect: Effect, state: State,
               bindings: Bindings) -> Iterable[tuple[dict[str, str], Why]]:
    if effect.when is None:
        yield dict(bindings), Why()
        return
    for found in match(effect.when, state, bindings):
        yield found, why_of(effect.when, found)
