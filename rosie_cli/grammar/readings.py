"""The readings of an ambiguous parse, preferred first, without enumerating them all.

Lark's explicit-ambiguity tree shares its subtrees, so it stays small while the number of
readings it stands for grows like the Catalan numbers ("the fork on the fork of the fork on ...":
429 readings at five phrases). When a sentence has few readings they are all expanded and
sorted, as they always were; past :data:`MAX_READINGS`, only the best ones are built, by a
k-best dynamic programme over the shared tree (the preference is a sum over the tree, so the
best readings of a node are made from the best readings of its children).
"""

from __future__ import annotations

import heapq
from itertools import product
from typing import Any

from lark import Token, Tree
from lark.visitors import CollapseAmbiguities

from rosie_cli.grammar.lexicon import WordClass

#: readings kept of one sentence (the sentences people say have one or two)
MAX_READINGS = 8
AMBIG = "_ambig"
DESTINATION, RESTRICTION = "destination", "restriction"

Cost = tuple[int, int, int, int, int]
Node = Tree | Token
Scored = tuple[Cost, int, Node]  # cost, order of construction (ties), reading
ZERO: Cost = (0, 0, 0, 0, 0)


def ranked(tree: Tree) -> list[Tree]:
    """The readings of ``tree``, preferred first (see :func:`reading_cost`); at most
    :data:`MAX_READINGS`."""
    if count_readings(tree) <= MAX_READINGS:
        return sorted(CollapseAmbiguities().transform(tree), key=reading_cost)
    best = _Best(MAX_READINGS).of(tree, 0)
    return [reading for _, _, reading in best if isinstance(reading, Tree)]


def reading_cost(tree: Tree) -> Cost:
    """Prefer a relation phrase attached to the verb (a destination) over one inside a noun
    phrase, a destination's own noun phrase unrestricted, and phrasal-verb readings; then the
    reading of fewer, longer words: a proper name or a multi-word entry over the same words
    read one by one ("the storage room" is the room of that name, not a room for storage);
    then a proper name over a bare noun of the same word ("Pepper", someone's name)."""
    nested = sum(1 for d in tree.find_data(DESTINATION) for _ in d.find_data(RESTRICTION))
    restrictions = sum(1 for _ in tree.find_data(RESTRICTION))
    tokens = list(tree.scan_values(lambda v: isinstance(v, Token)))
    particles = sum(1 for t in tokens if t.type == "PARTICLE")
    kinds = sum(1 for t in tokens if t.type == WordClass.KIND.terminal)
    return (nested, restrictions, -particles, len(tokens), kinds)


def count_readings(tree: Tree) -> int:
    """How many readings the shared tree stands for (without building them)."""
    memo: dict[int, int] = {}

    def count(node: Node) -> int:
        if isinstance(node, Token):
            return 1
        found = memo.get(id(node))
        if found is None:
            counts = [count(child) for child in node.children]
            found = sum(counts) if node.data == AMBIG else _product(counts)
            memo[id(node)] = found
        return found

    return count(tree)


def _product(values: list[int]) -> int:
    out = 1
    for value in values:
        out *= value
    return out


def _add(a: Cost, b: Cost) -> Cost:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3], a[4] + b[4])


class _Best:
    """The ``k`` best readings of each node of a shared tree, under the context of how many
    destinations it is inside (a restriction there counts once per such destination, as
    :func:`reading_cost` counts it)."""

    def __init__(self, k: int) -> None:
        self.k = k
        self._memo: dict[tuple[int, int], list[Scored]] = {}
        self._made = 0

    def of(self, node: Node, inside: int) -> list[Scored]:
        if isinstance(node, Token):
            return [(_token_cost(node), 0, node)]
        key = (id(node), inside)
        found = self._memo.get(key)
        if found is None:
            found = self._memo[key] = self._build(node, inside)
        return found

    def _build(self, node: Tree, inside: int) -> list[Scored]:
        if node.data == AMBIG:
            options = [s for child in node.children for s in self.of(child, inside)]
            return heapq.nsmallest(self.k, options, key=lambda s: (s[0], s[1]))
        below = inside + (node.data == DESTINATION)
        own: Cost = (inside, 1, 0, 0, 0) if node.data == RESTRICTION else ZERO
        combos: list[tuple[Cost, list[Node]]] = [(own, [])]
        for child in node.children:
            options = self.of(child, below)
            joined = ((_add(cost, c), kids, reading)
                      for (cost, kids), (c, _, reading) in product(combos, options))
            combos = [(cost, [*kids, reading]) for cost, kids, reading in
                      heapq.nsmallest(self.k, joined, key=lambda j: j[0])]
        return [(cost, self._order(), Tree(node.data, kids, _meta(node)))
                for cost, kids in combos]

    def _order(self) -> int:
        self._made += 1
        return self._made


def _meta(node: Tree) -> Any:
    return getattr(node, "_meta", None)


def _token_cost(token: Token) -> Cost:
    return (0, 0, -(token.type == "PARTICLE"), 1, int(token.type == WordClass.KIND.terminal))
