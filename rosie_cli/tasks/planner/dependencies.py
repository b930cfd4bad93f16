"""What a rule's conditions read, so that a search can tell whether what it found in one
state still holds in the next: predicate names, and (name, first argument) pairs where a
pattern names its first argument; None when a pattern's name is a variable (any change)."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, is_var
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule

#: A rule's dependencies: predicate names, and (name, first argument) pairs; None: any change.
Dependencies = tuple[frozenset[str], frozenset[tuple[str, str]]] | None
#: What a step changed: the names, and the (name, first argument) pairs
Changed = tuple[set[str], set[tuple[str, str]]]

#: what each list of models tests, by the identity of the rules (immutable; the entry keeps
#: them, so an identity is not reused while it is here), across searches
_MODEL_DEPS: dict[tuple[int, ...], tuple[list[Rule], Dependencies]] = {}
_MOST = 5_000


def models_dependencies(models: list[Rule]) -> Dependencies:
    """What the conditions of ``models`` (and of their effects) test."""
    key = tuple(map(id, models))
    found = _MODEL_DEPS.get(key)
    if found is None:
        if len(_MODEL_DEPS) > _MOST:
            _MODEL_DEPS.clear()
        found = _MODEL_DEPS[key] = (list(models), union([
            dependencies(c) for m in models
            for c in (m.condition, *(e.when for e in m.effects if e.when is not None))]))
    return found[1]


def dependencies(condition: Condition) -> Dependencies:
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


def union(every: list[Dependencies]) -> Dependencies:
    names: set[str] = set()
    pairs: set[tuple[str, str]] = set()
    for deps in every:
        if deps is None:
            return None
        names |= deps[0]
        pairs |= deps[1]
    return frozenset(names), frozenset(pairs)


def changed(diff: frozenset[Fact]) -> Changed:
    """The names and pairs of the facts ``diff``."""
    return {f.name for f in diff}, {(f.name, f.args[0]) for f in diff if f.args}


def untouched(deps: Dependencies, names: set[str], pairs: set[tuple[str, str]]) -> bool:
    if deps is None:
        return False
    own_names, own_pairs = deps
    return own_names.isdisjoint(names) and own_pairs.isdisjoint(pairs)


def fits(pattern: Fact, fact: Fact) -> bool:
    """Whether ``pattern`` could match ``fact`` (its constants are the fact's)."""
    return len(pattern.args) == len(fact.args) and all(
        is_var(p) or p == a for p, a in zip(pattern.args, fact.args, strict=True))


__all__ = ["Changed", "Dependencies", "changed", "dependencies", "fits", "models_dependencies",
           "union", "untouched"]
