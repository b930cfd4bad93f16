"""Planning over action models: the operator space of a context, what a search expands, the
relaxed look-ahead and the relevance analyses, and the searches for the next subtask, by
name (one search per module)."""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.tasks.planner import astar, iddfs
from rosie_cli.tasks.planner.problem import Grounding, Limits, Outcome, Problem, Result, Step

SEARCHES: dict[str, Callable[[Problem, Limits], Result]] = {
    "iddfs": iddfs.search,
    "astar": astar.search,
}

__all__ = ["Grounding", "Limits", "Outcome", "Problem", "Result", "SEARCHES", "Step"]
