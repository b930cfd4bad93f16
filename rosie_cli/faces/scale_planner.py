"""The agent's search against a classical planner's on the same problems (issue 14; for
``bench/planner_vs_pyperplan.py`` and a future ``rosie bench scale``).

Golden transcripts are run; every problem the agent searches is caught at the search
registry (the search itself runs as always), written as PDDL (``tasks/planner/pddl.py``) and
solved by pyperplan's breadth-first search (pyperplan is a test dependency, imported only
here). pyperplan's expanded states are counted at its task's successor function.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rosie_cli.errors import ExportError, UsageError
from rosie_cli.tasks.planner import SEARCHES, Limits, Outcome, Problem, Result
from rosie_cli.tasks.planner.pddl import Pddl, export, searched_depth

#: Transcripts (under transcripts/, with the world of their folder) whose problems are
#: compared by default: the kitchen's move and store, the office's fill and deliver, a
#: branch, a loop over plates and the barracks' guard; together a few seconds.
SCRIPTS = ("move.script", "store.script", "store-recall.script", "branches.script",
           "fill-kitchen/fill.script", "modifiers-kitchen/clear-plates.script",
           "office/deliver.script", "barracks/guard-first.script")
ROOT = Path(__file__).resolve().parents[2] / "transcripts"
#: Reachable states past which a problem is not compared (the serve transcript's searches
#: over budget reach tens of thousands within the depth bound)
MAX_STATES = 3000
TEST_WORLDS = Path(__file__).resolve().parents[2] / "tests" / "worlds"


@dataclass(frozen=True)
class Searched:
    """A problem the agent searched and what its search found."""

    problem: Problem
    result: Result


@dataclass(frozen=True)
class Solved:
    """What pyperplan's breadth-first search found on an exported problem."""

    plan: tuple[str, ...] | None
    states: int
    seconds: float
    #: the seconds its grounding took (outside ``seconds``)
    grounding_s: float = 0.0


@contextmanager
def capture(name: str = "iddfs") -> Iterator[list[Searched]]:
    """Every problem searched by the search ``name`` while inside, in order."""
    caught: list[Searched] = []
    search = SEARCHES[name]

    def recording(problem: Problem, limits: Limits) -> Result:
        result = search(problem, limits)
        caught.append(Searched(problem, result))
        return result

    SEARCHES[name] = recording
    try:
        yield caught
    finally:
        SEARCHES[name] = search


def solve(pddl: Pddl) -> Solved:
    """pyperplan's breadth-first search on the exported domain and problem."""
    try:
        from pyperplan.grounding import ground
        from pyperplan.pddl.parser import Parser
        from pyperplan.search import breadth_first_search
    except ImportError:
        raise UsageError("pyperplan is not installed", hint="pip install '.[test]' (or "
                         "pip install pyperplan)") from None
    parser = Parser(None)
    parser.domInput, parser.probInput = pddl.domain, pddl.problem
    domain = parser.parse_domain(read_from_file=False)
    problem = parser.parse_problem(domain, read_from_file=False)
    grounding = time.perf_counter()
    task = ground(problem)
    grounding = time.perf_counter() - grounding
    expanded = [0]
    successors: Callable[[Any], Any] = task.get_successor_states

    def counted(state: Any) -> Any:
        expanded[0] += 1
        return successors(state)

    task.get_successor_states = counted
    started = time.perf_counter()
    plan = breadth_first_search(task)
    seconds = time.perf_counter() - started
    names = None if plan is None else tuple(op.name.strip("()").strip() for op in plan)
    return Solved(names, max(expanded[0], 1), seconds, grounding)


def world_of(script: Path) -> str | None:
    """The world a transcript runs in (as tests/test_transcripts.py says)."""
    if script.parent == ROOT:
        return None
    own = TEST_WORLDS / f"{script.parent.name}.world"
    return str(own) if own.exists() else script.parent.name


def searched_in(script: Path) -> list[Searched]:
    """Every problem the agent searches while running ``script``."""
    from rosie_cli.faces.script import ScriptRunner, read_script
    from rosie_cli.session import Session, SessionConfig

    session = Session(SessionConfig(world=world_of(script)))
    try:
        with capture() as caught:
            ScriptRunner(session).run(read_script(script))
    finally:
        session.close()
    return caught


#: the figures of a row that are times (the least of repeated runs is kept)
TIMES = ("per_state_us", "prepared_us", "pyperplan_per_state_us", "pyperplan_grounding_us")


def compare(scripts: tuple[str, ...] = SCRIPTS, repeat: int = 1) -> list[dict[str, object]]:
    """For each problem the agent searched in ``scripts``: its states and µs per state, and
    pyperplan's on the exported problem, with both plan lengths (None: no plan). With
    ``repeat`` runs (each transcript run again in a new session, each problem solved again
    by pyperplan), each time is the least of the runs, on both sides: a search of a few
    hundred µs, timed once, is as long as the machine happened to let it be."""
    if not ROOT.is_dir():
        raise UsageError(f"the golden transcripts are not at {ROOT}", hint="run it from a "
                         "source checkout of rosie_cli")
    rows = _run(scripts)
    for _ in range(repeat - 1):
        again = {str(r["problem"]): r for r in _run(scripts)}
        for row in rows:
            _least(row, again.get(str(row["problem"]), {}))
    return rows


def _least(row: dict[str, object], other: dict[str, object]) -> None:
    """Each time of ``row``, the least of its own and ``other``'s."""
    for key in TIMES:
        if row.get(key) is not None and other.get(key) is not None:
            row[key] = min(float(str(row[key])), float(str(other[key])))


def _run(scripts: tuple[str, ...]) -> list[dict[str, object]]:
    rows: list[dict[str, object]] = []
    for script in scripts:
        stem = script.removesuffix(".script")
        for number, found in enumerate(searched_in(ROOT / script), start=1):
            rows.append(_row(f"{stem}#{number}", found))
    return rows


def _row(name: str, found: Searched) -> dict[str, object]:
    result = found.result
    row: dict[str, object] = {
        "problem": name, "outcome": result.outcome.value, "states": result.expanded,
        "per_state_us": round(result.elapsed_s / max(result.expanded, 1) * 1e6, 1),
        "prepared_us": round(found.problem.prepared_s * 1e6, 1),
        "plan_length": len(result.plan) if result.outcome is Outcome.FOUND else None,
        "pyperplan_states": None, "pyperplan_per_state_us": None,
        "pyperplan_plan_length": None}
    try:
        pddl = export(found.problem, name, searched_depth(result, found.problem),
                      max_states=MAX_STATES)
    except ExportError as error:
        row["error"] = error.message
        return row
    solved = solve(pddl)
    row["pddl_differing_states"] = pddl.ground.differing
    row["pyperplan_states"] = solved.states
    row["pyperplan_per_state_us"] = round(solved.seconds / solved.states * 1e6, 1)
    row["pyperplan_grounding_us"] = round(solved.grounding_s * 1e6, 1)
    if solved.plan is not None:
        row["pyperplan_plan_length"] = len(solved.plan) - pddl.goal_steps
    return row
