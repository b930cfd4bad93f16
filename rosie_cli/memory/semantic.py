"""Semantic memory's long-term knowledge of the building: its regions and how they connect.

The agent is given the map (ch. 5.3.1): regions (rooms and hallways), each with a waypoint, and
passages between them (open, or through a doorway). The waypoint graph is a networkx graph;
paths are found with A* over it, edge costs being the distances driven (through the doorway
point where there is one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import networkx as nx

if TYPE_CHECKING:
    from rosie_cli.world.types import KnownMap


@dataclass(frozen=True)
class Place:
    """A region as the agent knows it."""

    waypoint: str
    name: str | None
    kind: str
    x: float
    y: float


class Building:
    def __init__(self, known: KnownMap) -> None:
        self.places = {r.waypoint: Place(r.waypoint, r.name, r.kind.value, r.x, r.y)
                       for r in known.regions}
        self.graph: nx.Graph = nx.Graph()
        for wp in sorted(self.places):
            self.graph.add_node(wp)
        for p in known.passages:
            if p.a in self.places and p.b in self.places:
                self.graph.add_edge(p.a, p.b, door=p.door, weight=self._length(p.a, p.b, p.door))

    def _length(self, a: str, b: str, door: tuple[float, float] | None) -> float:
        pa, pb = self.places[a], self.places[b]
        if door is None:
            return math.hypot(pa.x - pb.x, pa.y - pb.y)
        return math.hypot(pa.x - door[0], pa.y - door[1]) + \
            math.hypot(door[0] - pb.x, door[1] - pb.y)

    def path(self, start: str, goal: str) -> list[str] | None:
        """Waypoints from ``start`` to ``goal`` (both included), by A*; None if unreachable."""
        if start not in self.graph or goal not in self.graph:
            return None

        def straight(u: str, v: str) -> float:
            a, b = self.places[u], self.places[v]
            return math.hypot(a.x - b.x, a.y - b.y)
        try:
            return list(nx.astar_path(self.graph, start, goal, heuristic=straight,
                                      weight="weight"))
        except nx.NetworkXNoPath:
            return None

    def distance(self, start: str, goal: str) -> float:
        path = self.path(start, goal)
        if path is None:
            return math.inf
        return sum(self.graph.edges[u, v]["weight"] for u, v in zip(path, path[1:],
                                                                      strict=False))

    def door(self, a: str, b: str) -> tuple[float, float] | None:
        if not self.graph.has_edge(a, b):
            return None
        door: tuple[float, float] | None = self.graph.edges[a, b]["door"]
        return door

    def nearest(self, start: str, candidates: set[str]) -> str | None:
        """The candidate waypoint closest by path from ``start`` (ties by id)."""
        reachable = [(self.distance(start, c), c) for c in sorted(candidates)]
        reachable = [(d, c) for d, c in reachable if d < math.inf]
        return min(reachable)[1] if reachable else None


# ---- long-term edges between concepts and instances (B.5, Fig. B.1) ----------------------
NAME_KEY = "name:"
CATEGORY_KEY = "category:"


@dataclass(frozen=True, order=True)
class Edge:
    """``head --label--> tail`` in semantic memory. A node is a long-term instance (a named
    person or place, ``name:alice``) or a category (``category:soda``)."""

    head: str
    label: str
    tail: str


class SemanticEdges:
    """Edges learned by ``Permanently remember X as the L of Y``: at most one tail per head
    and label (remembering again replaces it)."""

    def __init__(self, edges: list[Edge] | None = None) -> None:
        self._tails: dict[tuple[str, str], str] = {}
        #: edges the agent was given with the map (Alice's office is the office of Alice):
        #: known, but not learned, so not saved
        self._given: dict[tuple[str, str], str] = {}
        for edge in edges or []:
            self.remember(edge)

    def give(self, edge: Edge) -> None:
        self._given[(edge.head, edge.label)] = edge.tail

    def remember(self, edge: Edge) -> bool:
        """Store the edge; False if it was known already."""
        key = (edge.head, edge.label)
        if self._tails.get(key) == edge.tail:
            return False
        self._tails[key] = edge.tail
        return True

    def recall(self, heads: list[str], label: str) -> str | None:
        """The tail of the first head (most specific first) that has the labelled edge."""
        for head in heads:
            tail = self._tails.get((head, label)) or self._given.get((head, label))
            if tail is not None:
                return tail
        return None

    def snapshot(self) -> dict[tuple[str, str], str]:
        """The learned edges, to go back to with :meth:`restore`."""
        return dict(self._tails)

    def restore(self, snapshot: dict[tuple[str, str], str]) -> None:
        self._tails = dict(snapshot)

    def all(self) -> list[Edge]:
        return sorted(Edge(h, label, t) for (h, label), t in self._tails.items())

    def given(self) -> list[Edge]:
        """The edges that came with the map (not learned, not saved)."""
        return sorted(Edge(h, label, t) for (h, label), t in self._given.items())
