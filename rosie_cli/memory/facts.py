"""Facts and states: the agent's symbolic world, as immutable data (pyperplan style).

A fact is ``name(arg, ...)``: ``fork(e3)``, ``closed(e9)``, ``on(e3, e7)``. A state is a frozen set
of facts with an index by predicate name, so matching looks only at the facts that can match.
In patterns (rule conditions, model effects), an argument or predicate name beginning with ``?``
is a variable.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from typing import NamedTuple

Bindings = Mapping[str, str]

#: The agent's own entity handle; a constant in every rule (never variablized).
SELF = "robot"


class Fact(NamedTuple):
    name: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.name}({','.join(self.args)})"

    @property
    def arity(self) -> int:
        return len(self.args)

    def substitute(self, bindings: Bindings) -> Fact:
        name = self.name
        return Fact(  # is_var, inline: patterns are substituted in every join
            bindings.get(name, name) if name[:1] == "?" else name,
            tuple([bindings.get(a, a) if a[:1] == "?" else a for a in self.args]),
        )

    def variables(self) -> Iterator[str]:
        if is_var(self.name):
            yield self.name
        yield from (a for a in self.args if is_var(a))

    def is_ground(self) -> bool:
        return next(self.variables(), None) is None


def fact(name: str, *args: str) -> Fact:
    return Fact(name, tuple(args))


def is_var(term: str) -> bool:
    return term.startswith("?")


def parse_fact(text: str) -> Fact:
    """``on(e1,e2)`` -> Fact("on", ("e1", "e2")); the inverse of ``str(fact)``."""
    name, _, rest = text.partition("(")
    inner = rest.rstrip(")")
    return Fact(name, tuple(a.strip() for a in inner.split(",")) if inner else ())


class State:
    """An immutable set of facts, indexed by predicate name and by (name, first argument)."""

    __slots__ = ("facts", "_by_name", "_by_first", "_hash", "_from")

    def __init__(self, facts: Iterable[Fact] = ()) -> None:
        self.facts: frozenset[Fact] = frozenset(facts)
        self._by_name: dict[str, tuple[Fact, ...]] | None = None
        self._by_first: dict[tuple[str, str], tuple[Fact, ...]] | None = None
        self._hash: int | None = None
        #: the state this one was changed from, and how, while its index is not yet built
        self._from: tuple[State, frozenset[Fact], frozenset[Fact]] | None = None

    def __contains__(self, item: object) -> bool:
        return item in self.facts

    def __iter__(self) -> Iterator[Fact]:
        return iter(self.facts)

    def __len__(self) -> int:
        return len(self.facts)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, State) and self.facts == other.facts

    def __hash__(self) -> int:
        if self._hash is None:
            self._hash = hash(self.facts)
        return self._hash

    def changed(self, add: Iterable[Fact] = (), delete: Iterable[Fact] = ()) -> State:
        """A new state: this one minus ``delete`` plus ``add`` (indexed from this one's index,
        if it has one, when its index is first asked for: search makes many states that differ
        from their parent in a few facts, and looks into few of them)."""
        return self.change(add, delete)[0]

    def change(self, add: Iterable[Fact] = (), delete: Iterable[Fact] = ()
               ) -> tuple[State, frozenset[Fact], frozenset[Fact]]:
        """:meth:`changed`, with the facts gone and the new ones."""
        facts = self.facts
        gone = frozenset(delete) & facts
        new = frozenset(add) - facts
        child = State((facts - gone) | new if gone or new else facts)
        if self._from is not None:  # one change at most waits for its parent's index
            self._index()
        if self._by_name is not None:
            child._from = (self, gone, new)
        return child, gone, new

    def is_indexed(self) -> bool:
        """Whether it has an index, or will have one from the state it was changed from."""
        return self._by_name is not None or self._from is not None

    def indexed(self) -> State:
        """This state, its index built (states changed from it are indexed from it)."""
        if self._by_name is None:
            self._index()
        return self

    def named(self, name: str) -> tuple[Fact, ...]:
        if self._by_name is None:
            self._index()
        assert self._by_name is not None
        return self._by_name.get(name, ())

    def named_first(self, name: str, first: str) -> tuple[Fact, ...]:
        if self._by_first is None:
            self._index()
        assert self._by_first is not None
        return self._by_first.get((name, first), ())

    def names(self) -> Iterable[str]:
        if self._by_name is None:
            self._index()
        assert self._by_name is not None
        return self._by_name.keys()

    def _reindex(self) -> None:
        """The index of the state this one was changed from, with the change."""
        assert self._from is not None
        parent, gone, new = self._from
        assert parent._by_name is not None and parent._by_first is not None
        self._from = None
        by_name, by_first = parent._by_name, parent._by_first
        if gone or new:
            by_name, by_first = dict(by_name), dict(by_first)
            for f in gone:
                _without(by_name, f.name, f)
                if f.args:
                    _without(by_first, (f.name, f.args[0]), f)
            for f in new:
                by_name[f.name] = (*by_name.get(f.name, ()), f)
                if f.args:
                    first = (f.name, f.args[0])
                    by_first[first] = (*by_first.get(first, ()), f)
        self._by_name, self._by_first = by_name, by_first

    def sorted(self) -> list[Fact]:
        return sorted(self.facts)

    def _index(self) -> None:
        if self._from is not None:
            self._reindex()
            return
        by_name: dict[str, list[Fact]] = {}
        by_first: dict[tuple[str, str], list[Fact]] = {}
        for f in self.facts:
            by_name.setdefault(f.name, []).append(f)
            if f.args:
                by_first.setdefault((f.name, f.args[0]), []).append(f)
        self._by_name = {k: tuple(v) for k, v in by_name.items()}
        self._by_first = {k: tuple(v) for k, v in by_first.items()}


def _without(index: dict, key: object, fact: Fact) -> None:
    """``index`` without ``fact`` under ``key``."""
    kept = tuple([g for g in index[key] if g != fact])
    if kept:
        index[key] = kept
    else:
        del index[key]
