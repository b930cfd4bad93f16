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

#: A place of a fact made from a match: the index of an argument of the fact matched, or a
#: constant
Term = int | str


@dataclass(frozen=True)
class Template:
    """A fact made from a match: its name, and each argument's place or constant."""

    name: str
    terms: tuple[Term, ...]

    def made(self, args: tuple[str, ...]) -> Fact:
        return Fact(self.name, tuple([args[t] if t.__class__ is int else t  # type: ignore
                                      for t in self.terms]))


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


__all__ = ["OnePattern", "Template", "distinct_ok", "one_pattern", "places"]
