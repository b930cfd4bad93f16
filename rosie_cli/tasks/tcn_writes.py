"""Copy on write for task networks (tasks/tcn.py): what a checkpoint costs.

Before each instruction the agent takes a checkpoint of what it knows (``Agent.checkpoint``).
A checkpoint does not copy the networks' graphs: it shares them (``TaskConceptNetwork.shared``),
frozen (``nx.freeze``: a frozen graph is one a checkpoint holds, and stays so). A method that
changes a graph (marked :func:`writes`) first replaces a frozen one by a copy of it, its own;
so only a network changed after a checkpoint pays for a copy of its graph, once. ``restore``
puts the shared graphs back, frozen still, so a checkpoint can be restored again (``Undo.``).

Every write to a network's graph goes through such a method: a structural write that does not
(``tcn.graph.remove_edge``) raises on a shared graph; an attribute set or a stored list changed
in place would not, so ``tests/tasks/test_tcn_writes.py`` looks for both in the transcripts.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import wraps
from typing import Concatenate, ParamSpec, Protocol, TypeVar

import networkx as nx


class _Networked(Protocol):
    graph: nx.DiGraph


_N = TypeVar("_N", bound=_Networked)
_P = ParamSpec("_P")
_R = TypeVar("_R")

#: the names of the methods that change a network's graph (marked :func:`writes`)
WRITERS: list[str] = []


def writes(method: Callable[Concatenate[_N, _P], _R]) -> Callable[Concatenate[_N, _P], _R]:
    """A method that changes the graph: it makes the graph its network's own first (a copy,
    once, of a graph a checkpoint shares)."""
    @wraps(method)
    def write(self: _N, /, *args: _P.args, **kwargs: _P.kwargs) -> _R:
        if nx.is_frozen(self.graph):
            self.graph = self.graph.copy()
        return method(self, *args, **kwargs)
    WRITERS.append(method.__name__)
    return write


def share(graph: nx.DiGraph) -> nx.DiGraph:
    """``graph``, frozen (once): held by a checkpoint, it is never written again."""
    if not nx.is_frozen(graph):
        nx.freeze(graph)
    return graph
