"""Planning over action models: the operator space of a context, what a search expands, the
relaxed look-ahead and the relevance analyses, and the searches for the next subtask, by
name (one search per module)."""

from __future__ import annotations

import gc
from collections.abc import Callable

from rosie_cli.tasks.planner import astar, iddfs
from rosie_cli.tasks.planner.problem import Grounding, Limits, Outcome, Problem, Result, Step

SEARCHES: dict[str, Callable[[Problem, Limits], Result]] = {
    "iddfs": iddfs.search,
    "astar": astar.search,
}


def run_search(name: str, problem: Problem, limits: Limits) -> Result:
    """The search ``name`` (in ``SEARCHES``) on ``problem``, with Python's cyclic garbage
    collector paused while it runs. A search makes thousands of small objects that live
    until it ends, so the collector would otherwise run again and again, each full run
    going through the whole session's memory (world, grammar, rules: more than the search
    itself costs). What a search makes is bounded by its budget, and freed by reference
    counting when it ends; the collector runs as usual afterwards."""
    search = SEARCHES[name]
    enabled = gc.isenabled()
    gc.disable()
    try:
        return search(problem, limits)
    finally:
        if enabled:
            gc.enable()


__all__ = ["Grounding", "Limits", "Outcome", "Problem", "Result", "SEARCHES", "Step",
           "run_search"]
