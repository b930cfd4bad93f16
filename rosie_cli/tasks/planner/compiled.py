"""Conjunctions compiled for the search's innermost loops: patterns matched against one fact
at a time over variable slots (:class:`Join`), and facts made from what they matched.

A search tests the same few conditional effects and absence tests in every state it
expands (``grounded.Conditional``, ``grounded.Exists``). Matched by unification, each fact
costs a new bindings dict and a substitution of every fact made; compiled once, a match is a
comparison of argument places (constants, variables bound before, a repeated variable) and
a fact made is a tuple of the slots' values and constants. A join runs as Python code made
from it (``tasks/planner/codegen.py``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from rosie_cli.memory.facts import Fact, is_var

#: A term of a fact made from a match, or of a step's pattern: a slot (the variable it
#: binds), or a constant
Term = int | str


@dataclass(frozen=True)
class Template:
    """A fact made from a match: its name, and each argument's place or constant."""

    name: str
    terms: tuple[Term, ...]


@dataclass(frozen=True)
class Step:
    """One pattern of a :class:`Join`: the facts of its name (and first argument, from a
    constant or a variable bound before), of its arity, whose arguments bind new variables
    (``binds``: place, slot) and equal constants or bound variables (``equal``)."""

    name: str
    arity: int
    first: Term | None
    binds: tuple[tuple[int, int], ...]
    equal: tuple[tuple[int, Term], ...]


#: The tests a :class:`Join` makes once its steps so far have bound their slots: absence
#: tests, and pairs of terms that must differ
Tests = tuple[tuple[tuple[Template, ...], ...], tuple[tuple[Term, Term], ...]]


@dataclass(frozen=True)
class Join:
    """A conjunction of patterns compiled into steps over variable slots, with absence tests
    of facts its variables make ground and pairs of terms that must differ. Each test is made
    as soon as the steps before have bound its slots (a room the robot is in fails "not in
    the current room" before the objects confirmed there are gone through)."""

    steps: tuple[Step, ...]
    slots: tuple[str, ...]
    absent: tuple[tuple[Template, ...], ...] = ()
    distinct: tuple[tuple[Term, Term], ...] = ()
    #: the tests made after each step (the first: before any), None where there are none
    levels: tuple[Tests | None, ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # the step after which each slot is bound (steps bind slots in order)
        bound_by = [n for n, step in enumerate(self.steps) for _ in step.binds]

        def level(terms: list[Term]) -> int:
            return max((bound_by[t] + 1 for t in terms if t.__class__ is int), default=0)

        absent: list[list[tuple[Template, ...]]] = [[] for _ in range(len(self.steps) + 1)]
        distinct: list[list[tuple[Term, Term]]] = [[] for _ in range(len(self.steps) + 1)]
        for conj in self.absent:
            absent[level([t for made in conj for t in made.terms])].append(conj)
        for pair in self.distinct:
            distinct[level(list(pair))].append(pair)
        tests: list[Tests | None] = [
            (tuple(a), tuple(d)) if a or d else None for a, d in zip(absent, distinct)]
        object.__setattr__(self, "levels", tuple(tests))

    def template(self, fact: Fact) -> Template | None:
        """``fact`` made from a match's slots (None: a variable no pattern binds)."""
        return _template(fact, {v: n for n, v in enumerate(self.slots)})


def _template(fact: Fact, slots: Mapping[str, int]) -> Template | None:
    terms = tuple(slots.get(a) if is_var(a) else a for a in fact.args)
    if is_var(fact.name) or any(t is None for t in terms):
        return None
    return Template(fact.name, terms)  # type: ignore[arg-type]


def join(positive: tuple[Fact, ...], negated: tuple[tuple[Fact, ...], ...] = (),
         distinct: tuple[tuple[str, str], ...] = ()) -> Join | None:
    """The conjunction compiled, its patterns in the order they bind most (None: a pattern
    named by a variable, or an absence test or distinct pair with a variable no pattern
    binds)."""
    if any(is_var(p.name) for p in positive):
        return None
    slots: dict[str, int] = {}
    steps: list[Step] = []
    pending = list(positive)
    while pending:
        pattern = max(pending, key=lambda p: _bound(p, slots))
        pending.remove(pattern)
        steps.append(_step(pattern, slots))
    absent = [tuple(_template(f, slots) for f in conj) for conj in negated]
    pairs = tuple((slots.get(a) if is_var(a) else a, slots.get(b) if is_var(b) else b)
                  for a, b in distinct)
    if any(t is None for conj in absent for t in conj) or \
            any(t is None for pair in pairs for t in pair):
        return None
    return Join(tuple(steps), tuple(slots), tuple(absent), pairs)  # type: ignore[arg-type]


def _bound(pattern: Fact, slots: Mapping[str, int]) -> tuple[bool, int]:
    """How much of ``pattern`` is known with ``slots`` bound: its first argument, and how
    many arguments."""
    known = [not is_var(a) or a in slots for a in pattern.args]
    return (bool(known) and known[0], sum(known))


def _step(pattern: Fact, slots: dict[str, int]) -> Step:
    """``pattern`` as a step, binding its new variables in ``slots``."""
    binds: list[tuple[int, int]] = []
    equal: list[tuple[int, Term]] = []
    first: Term | None = None
    for place, a in enumerate(pattern.args):
        if not is_var(a):
            equal.append((place, a))
        elif a in slots:
            equal.append((place, slots[a]))
        else:
            slots[a] = len(slots)
            binds.append((place, slots[a]))
    if equal and equal[0][0] == 0:
        first = equal.pop(0)[1]
    return Step(pattern.name, len(pattern.args), first, tuple(binds), tuple(equal))


__all__ = ["Join", "Step", "Template", "Term", "Tests", "join"]
