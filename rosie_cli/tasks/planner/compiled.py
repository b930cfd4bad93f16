"""Patterns compiled for the search's innermost loops: one pattern matched against one fact
at a time, and facts made from what it matched.

A search tests the same few conditional effects and absence tests in every state it
expands (``grounded.Conditional``, ``grounded.Exists``). Matched by unification, each fact
costs a new bindings dict and a substitution of every fact made; compiled once, a match is a
comparison of argument places (the pattern's constants, its repeated variables) and a fact
made is a tuple of the matched fact's arguments and constants.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from rosie_cli.memory.facts import Fact, State, is_var

_FACT = tuple.__new__
#: A place of a fact made from a match: the index of an argument of the fact matched, or a
#: constant
Term = int | str


@dataclass(frozen=True)
class Template:
    """A fact made from a match: its name, and each argument's place or constant."""

    name: str
    terms: tuple[Term, ...]

    def __post_init__(self) -> None:
        # a fact of one argument from the match (the usual one) is made without a loop
        one = self.terms[0] if len(self.terms) == 1 and self.terms[0].__class__ is int else None
        object.__setattr__(self, "_one", one)

    def made(self, args: tuple[str, ...]) -> Fact:
        # tuple.__new__: a NamedTuple's own constructor is a Python function
        one: int | None = self._one  # type: ignore[attr-defined]
        if one is not None:
            return _FACT(Fact, (self.name, (args[one],)))
        terms = [args[t] if t.__class__ is int else t for t in self.terms]
        return _FACT(Fact, (self.name, tuple(terms)))


@dataclass(frozen=True)
class OnePattern:
    """A pattern without a variable for its name, compiled: the facts of a state it matches
    are those of its name (and first argument, where that is a constant) of its arity whose
    arguments have its constants, and one value wherever one variable repeats."""

    pattern: Fact
    constants: tuple[tuple[int, str], ...]
    repeats: tuple[tuple[int, int], ...]
    #: the place of each variable's first occurrence
    slots: tuple[tuple[str, int], ...]

    def matched(self, state: State) -> list[tuple[str, ...]]:
        """The arguments of each fact of ``state`` the pattern matches (a list: there are
        few, and a search asks in every state it expands)."""
        pattern, constants = self.pattern, self.constants
        by_first = bool(constants) and constants[0][0] == 0
        facts = state.named_first(pattern.name, pattern.args[0]) if by_first else \
            state.named(pattern.name)
        if not facts:
            return []
        arity = len(pattern.args)
        if not self.repeats and len(constants) == by_first:  # the lookup was the test
            return [f.args for f in facts if len(f.args) == arity]
        return [f.args for f in facts if len(f.args) == arity and self._fits(f.args)]

    def _fits(self, args: tuple[str, ...]) -> bool:
        for i, value in self.constants:
            if args[i] != value:
                return False
        for i, j in self.repeats:
            if args[i] != args[j]:
                return False
        return True

    def term(self, term: str) -> Term | None:
        """Where ``term`` is in a match: a variable's place (None: not the pattern's), a
        constant itself."""
        if not is_var(term):
            return term
        return dict(self.slots).get(term)

    def template(self, fact: Fact) -> Template | None:
        """``fact`` made from a match (None: it has a variable the pattern does not bind)."""
        terms = tuple(self.term(a) for a in fact.args)
        if is_var(fact.name) or any(t is None for t in terms):
            return None
        return Template(fact.name, terms)  # type: ignore[arg-type]


def one_pattern(pattern: Fact) -> OnePattern | None:
    """``pattern`` compiled (None: its name is a variable)."""
    if is_var(pattern.name):
        return None
    constants: list[tuple[int, str]] = []
    repeats: list[tuple[int, int]] = []
    slots: dict[str, int] = {}
    for i, a in enumerate(pattern.args):
        if not is_var(a):
            constants.append((i, a))
        elif a in slots:
            repeats.append((slots[a], i))
        else:
            slots[a] = i
    return OnePattern(pattern, tuple(constants), tuple(repeats), tuple(slots.items()))


def distinct_ok(pairs: tuple[tuple[Term, Term], ...], args: tuple[str, ...]) -> bool:
    """Whether the terms of each pair differ in a match of arguments ``args``."""
    for a, b in pairs:
        if (args[a] if a.__class__ is int else a) == (
                args[b] if b.__class__ is int else b):
            return False
    return True


def places(pattern: OnePattern, pairs: Mapping[str, str] | tuple[tuple[str, str], ...]
           ) -> tuple[tuple[Term, Term], ...] | None:
    """The pairs of terms compiled to places of ``pattern`` (None: one it does not bind)."""
    items = pairs.items() if isinstance(pairs, Mapping) else pairs
    out = tuple((pattern.term(a), pattern.term(b)) for a, b in items)
    if any(t is None for pair in out for t in pair):
        return None
    return out  # type: ignore[return-value]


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


@dataclass(frozen=True)
class Join:
    """A conjunction of patterns compiled into steps over variable slots, with absence tests
    of facts its variables make ground and pairs of terms that must differ."""

    steps: tuple[Step, ...]
    slots: tuple[str, ...]
    absent: tuple[tuple[Template, ...], ...] = ()
    distinct: tuple[tuple[Term, Term], ...] = ()

    def matches(self, state: State) -> list[tuple[str, ...]]:
        """The value of every slot, for each match in ``state``."""
        out: list[tuple[str, ...]] = []
        self._from(0, state, [""] * len(self.slots), out)
        return out

    def _from(self, i: int, state: State, values: list[str],
              out: list[tuple[str, ...]]) -> None:
        if i == len(self.steps):
            if self._holds(state, values):
                out.append(tuple(values))
            return
        step = self.steps[i]
        first = step.first
        facts = state.named(step.name) if first is None else state.named_first(
            step.name, values[first] if first.__class__ is int else first)  # type: ignore
        for fact in facts:
            args = fact.args
            if len(args) != step.arity:
                continue
            for place, slot in step.binds:
                values[slot] = args[place]
            for place, term in step.equal:
                if args[place] != (values[term] if term.__class__ is int else term):
                    break
            else:
                self._from(i + 1, state, values, out)

    def _holds(self, state: State, values: list[str]) -> bool:
        facts = state.facts
        for conj in self.absent:
            if all(t.made(values) in facts for t in conj):  # type: ignore[arg-type]
                return False
        return distinct_ok(self.distinct, values)  # type: ignore[arg-type]

    def template(self, fact: Fact) -> Template | None:
        """``fact`` made from a match's slots (None: a variable no pattern binds)."""
        slot = {v: n for n, v in enumerate(self.slots)}
        terms = tuple(slot.get(a) if is_var(a) else a for a in fact.args)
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
    made = Join(tuple(steps), tuple(slots))
    absent = [tuple(made.template(f) for f in conj) for conj in negated]
    pairs = tuple((slots.get(a) if is_var(a) else a, slots.get(b) if is_var(b) else b)
                  for a, b in distinct)
    if any(t is None for conj in absent for t in conj) or \
            any(t is None for pair in pairs for t in pair):
        return None
    return Join(made.steps, made.slots, tuple(absent), pairs)  # type: ignore[arg-type]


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


__all__ = ["Join", "OnePattern", "Step", "Template", "distinct_ok", "join", "one_pattern",
           "places"]
