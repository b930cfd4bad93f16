"""Matching conjunctions of fact patterns against a state: a backtracking join.

Variables are bound left to right, always extending the most selective pattern next (the one
with the fewest candidate facts under the current bindings, found from its name and first
argument alone), so a rule with a dozen conditions still looks at only a handful of facts.
Negated conjunctions are tested by absence once every positive pattern is bound.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

from rosie_cli.memory.facts import Bindings, Fact, State


@dataclass(frozen=True)
class Condition:
    """A conjunction of patterns, negated conjunctions that must not match, and variable
    pairs that must bind different values."""

    positive: tuple[Fact, ...] = ()
    negated: tuple[tuple[Fact, ...], ...] = ()
    distinct: tuple[tuple[str, str], ...] = ()

    def variables(self) -> set[str]:
        out = {v for p in self.positive for v in p.variables()}
        out.update(v for conj in self.negated for p in conj for v in p.variables())
        return out

    def substitute(self, bindings: Bindings) -> Condition:
        return Condition(
            tuple(p.substitute(bindings) for p in self.positive),
            tuple(tuple(p.substitute(bindings) for p in conj) for conj in self.negated),
            self.distinct,
        )


def match(condition: Condition, state: State, bindings: Bindings | None = None) -> Iterator[
        dict[str, str]]:
    """Every extension of ``bindings`` under which the condition holds in ``state``."""
    start = dict(bindings or {})
    for found in _join(list(condition.positive), state, start):
        if _distinct_ok(condition.distinct, found) and not any(
            _exists(conj, state, found) for conj in condition.negated
        ):
            yield found


def match_new(condition: Condition, state: State, new: Mapping[str, Sequence[Fact]],
              bindings: Bindings | None = None) -> Iterator[dict[str, str]]:
    """The matches of ``match(condition, state, bindings)`` in which some positive pattern
    matches a fact of ``new`` (facts of ``state`` by name): what a state that grew by those
    facts matches that it did not before, when the condition's absence tests cannot change
    (semi-naive evaluation). A match of several new facts may come more than once."""
    start = dict(bindings or {})
    positive = condition.positive
    for index, pattern in enumerate(positive):
        concrete = pattern.substitute(start)
        facts = [f for fs in new.values() for f in fs] if concrete.name[:1] == "?" else \
            new.get(concrete.name, ())
        rest = None
        for fact in facts:
            extended = unify(concrete, fact, start)
            if extended is None:
                continue
            if rest is None:
                rest = Condition(positive[:index] + positive[index + 1:], condition.negated,
                                 condition.distinct)
            yield from match(rest, state, extended)


def holds(condition: Condition, state: State, bindings: Bindings | None = None) -> bool:
    return next(match(condition, state, bindings), None) is not None


def match_all(patterns: Sequence[Fact], state: State,
              bindings: Bindings | None = None) -> Iterator[dict[str, str]]:
    """Shorthand for a purely positive conjunction."""
    return match(Condition(tuple(patterns)), state, bindings)


def unify(pattern: Fact, ground: Fact, bindings: Bindings) -> dict[str, str] | None:
    """Extend ``bindings`` so that ``pattern`` equals ``ground``, or None."""
    terms, values = pattern.args, ground.args
    if len(terms) != len(values):
        return None
    out = dict(bindings)
    if not _bind(pattern.name, ground.name, out):
        return None
    for term, value in zip(terms, values, strict=False):  # lengths checked above
        if not _bind(term, value, out):
            return None
    return out


def _bind(term: str, value: str, out: dict[str, str]) -> bool:
    """Whether ``term`` can equal ``value`` under ``out`` (binding it there if a new
    variable)."""
    if term[:1] != "?":
        return term == value
    bound = out.get(term)
    if bound is None:
        out[term] = value
        return True
    return bound == value


def candidates(pattern: Fact, state: State) -> Sequence[Fact]:
    """Facts of ``state`` that could match ``pattern`` (already substituted)."""
    return _candidates(pattern.name, pattern.args[0] if pattern.args else None,
                       len(pattern.args), state)


def _candidates(name: str, first: str | None, arity: int, state: State) -> Sequence[Fact]:
    if name[:1] == "?":  # is_var, inline: asked for every pattern of every join
        return [f for n in state.names() for f in state.named(n) if len(f.args) == arity]
    if first is not None and first[:1] != "?":
        return state.named_first(name, first)
    return state.named(name)


#: The variables of each pattern (patterns are few and reused: rule conditions).
_VARIABLES: dict[Fact, frozenset[str]] = {}
_MOST_PATTERNS = 50_000


def _variables_of(pattern: Fact) -> frozenset[str]:
    found = _VARIABLES.get(pattern)
    if found is None:
        if len(_VARIABLES) > _MOST_PATTERNS:  # a long session's one-off patterns
            _VARIABLES.clear()
        found = _VARIABLES[pattern] = frozenset(pattern.variables())
    return found


def _join(pending: list[Fact], state: State, bindings: dict[str, str]) -> Iterator[
        dict[str, str]]:
    if not pending:
        yield bindings
        return
    best: tuple[int, int, Sequence[Fact]] | None = None
    for index, pattern in enumerate(pending):
        variables = _variables_of(pattern)
        if bindings.keys() >= variables:
            concrete = pattern.substitute(bindings) if variables else pattern
            if concrete not in state.facts:
                return
            # a pattern bound already: no new bindings, one way on
            yield from _join(pending[:index] + pending[index + 1:], state, bindings)
            return
        name = bindings.get(pattern.name, pattern.name)
        first = bindings.get(pattern.args[0], pattern.args[0]) if pattern.args else None
        found = _candidates(name, first, len(pattern.args), state)
        if not found:
            return
        if best is None or len(found) < best[0]:
            best = (len(found), index, found)
    assert best is not None
    _, index, found = best
    concrete = pending[index].substitute(bindings)
    rest = pending[:index] + pending[index + 1:]
    for ground in found:
        extended = unify(concrete, ground, bindings)
        if extended is not None:
            yield from _join(rest, state, extended)


def _exists(conjunction: tuple[Fact, ...], state: State, bindings: dict[str, str]) -> bool:
    return next(_join(list(conjunction), state, bindings), None) is not None


def _distinct_ok(pairs: tuple[tuple[str, str], ...], bindings: dict[str, str]) -> bool:
    return all(bindings.get(a, a) != bindings.get(b, b) for a, b in pairs)
