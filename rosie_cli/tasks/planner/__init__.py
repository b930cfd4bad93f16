"""Searches for the next subtask, by name (one search per module)."""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.tasks.planner import iddfs
from rosie_cli.tasks.planner.problem import Limits, Outcome, Problem, Result

SEARCHES: dict[str, Callable[[Problem, Limits], Result]] = {
    "iddfs": iddfs.search,
}

__all__ = ["Limits", "Outcome", "Problem", "Result", "SEARCHES"]
