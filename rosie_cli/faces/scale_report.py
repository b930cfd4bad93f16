"""``rosie bench scale`` (issue 14): what learning many rules, seeing many objects and
searching cost, as tables side by side, with a progress bar.

- rules: a decision's mean wall time in the kitchen against learned rules (generated:
  ``faces/rules_scale.py``);
- objects: a perceptual update, a decision and a teach-and-six-moves script against the
  objects of a generated kitchen (``faces/scale.py``);
- planner: the agent's search against pyperplan's breadth-first search on the exported PDDL of
  the golden transcripts' problems (``faces/scale_planner.py``; from a source checkout).

``--report FILE.json`` writes ``{"rules": [{"n", "decision_ms"}], "objects": [{"n",
"perception_ms", "moved_ms", "decision_ms", "script_s"}], "planner": [{"problem", "states",
"per_state_us", "pyperplan_states", "pyperplan_per_state_us", "plan_length",
"pyperplan_plan_length", "prepared_us", "pyperplan_grounding_us"}]}``: each side's time
before its search (the agent's relevance analysis, pyperplan's grounding) apart from the
time per state, and both counted in by the summary.
"""

from __future__ import annotations

import json
import statistics
from collections.abc import Callable, Sequence
from pathlib import Path

from rich.console import Console
from rich.progress import Progress, TaskID
from rich.table import Table

from rosie_cli.errors import UsageError

RULES = (250, 1000, 2500, 5000)
OBJECTS = (10, 50, 100, 200, 400)
QUICK_RULES = (250, 1000)
QUICK_OBJECTS = (10, 50, 100)
#: the planner rows' keys: the table's seven, then each side's time before its search (in
#: the report and the summary)
PLANNER_KEYS = ("problem", "states", "per_state_us", "pyperplan_states",
                "pyperplan_per_state_us", "plan_length", "pyperplan_plan_length",
                "prepared_us", "pyperplan_grounding_us")


def bench_scale(seed: int, report_path: Path | None, out: Console, quick: bool = False,
                sizes: tuple[Sequence[int], Sequence[int]] | None = None,
                planner: bool = True, repeat: int = 1) -> dict[str, list[dict[str, object]]]:
    """Run it, print the tables (and write the report); the figures. ``sizes``: the rule
    counts and object counts instead of the default (or ``quick``) ones; ``repeat``: runs
    of the planner comparison, the least time of each kept (``scale_planner.compare``)."""
    rules, objects = sizes or ((QUICK_RULES, QUICK_OBJECTS) if quick else (RULES, OBJECTS))
    figures: dict[str, list[dict[str, object]]] = {"rules": [], "objects": [], "planner": []}
    note = "planner comparison not asked for"
    # drawn between the measurements only: a drawing thread would take the interpreter from
    # what is being timed (a search of 100 µs, a perceptual update of a few ms)
    with Progress(console=out, transient=True, auto_refresh=False) as progress:
        step = progress.add_task("scale", total=len(rules) + len(objects) + 1)
        figures["rules"] = _each(rules, _rules_row, progress, step, "rules")
        figures["objects"] = _each(objects, lambda n: _objects_row(n, seed), progress, step,
                                   "objects")
        progress.update(step, description="planner vs pyperplan", refresh=True)
        if planner:
            figures["planner"], note = _planner(repeat)
        progress.advance(step)
    out.print(_table("Learned rules (kitchen)", ("rules", "decision ms"), figures["rules"],
                     ("n", "decision_ms")))
    out.print(_table("Objects (generated kitchen)",
                     ("objects", "believed", "perception ms", "after a move ms", "decision ms",
                      "script s"),
                     figures["objects"],
                     ("n", "believed", "perception_ms", "moved_ms", "decision_ms",
                      "script_s")))
    if note:
        out.print(note)
    else:
        out.print(planner_table(figures["planner"]))
        out.print(planner_summary(figures["planner"]))
    if report_path is not None:
        try:
            report_path.write_text(json.dumps(figures, indent=1, sort_keys=True) + "\n",
                                   encoding="utf-8")
        except OSError as error:
            raise UsageError(f"cannot write the report {report_path}: "
                             f"{error.strerror}") from None
    return figures


def _each(sizes: Sequence[int], row: Callable[[int], dict[str, object]], progress: Progress,
          step: TaskID, what: str) -> list[dict[str, object]]:
    rows = []
    for n in sizes:
        progress.update(step, description=f"{what}: {n}", refresh=True)
        rows.append(row(n))
        progress.advance(step)
    return rows


def _rules_row(n: int) -> dict[str, object]:
    from rosie_cli.faces.rules_scale import decision_ms

    return dict(decision_ms((n,))[0])


def _objects_row(n: int, seed: int) -> dict[str, object]:
    from rosie_cli.faces.scale import perception_scale

    return dict(perception_scale((n,), seed)[0])


def _planner(repeat: int) -> tuple[list[dict[str, object]], str]:
    from rosie_cli.faces.scale_planner import compare

    try:
        rows = compare(repeat=repeat)
    except UsageError as error:
        return [], f"planner comparison skipped: {error.message}"
    except ImportError:
        return [], "planner comparison skipped: pyperplan is not installed " \
                   "(pip install pyperplan)"
    return [{k: r.get(k) for k in PLANNER_KEYS} for r in rows], ""


def planner_table(rows: Sequence[dict[str, object]]) -> Table:
    """The planner rows as a table of the seven figures (it fits 80 columns)."""
    table = _table("Search: the agent and pyperplan (pp) on the same exported problems",
                   ("problem", "states", "µs/state", "pp states", "pp µs/state", "plan",
                    "pp plan"), rows, PLANNER_KEYS[:7])
    table.caption = "pp: pyperplan's breadth-first search; µs/state: search only"
    return table


def planner_summary(rows: Sequence[dict[str, object]]) -> str:
    """The medians of µs per state, their ratio, and how often the agent expanded more states
    than pyperplan's breadth-first search for a plan of the same length."""
    solved = [r for r in rows if r.get("per_state_us") and r.get("pyperplan_per_state_us")]
    if not solved:
        return "no problem was solved by both"
    ours = statistics.median(float(str(r["per_state_us"])) for r in solved)
    theirs = statistics.median(float(str(r["pyperplan_per_state_us"])) for r in solved)
    more = sum(1 for r in solved if r.get("plan_length") == r.get("pyperplan_plan_length")
               and int(str(r["states"])) > int(str(r["pyperplan_states"])))
    return (f"{len(solved)} problems: median {ours:.0f} µs per state against pyperplan's "
            f"{theirs:.1f} ({ours / theirs:.0f}x); {_with_grounding(solved)}; more states than "
            f"pyperplan's breadth-first search for a plan of the same length in {more}")


def _with_grounding(rows: Sequence[dict[str, object]]) -> str:
    """Both sides' median µs per state with what each did before its search (the agent's
    relevance analysis, pyperplan's grounding) counted in."""
    def per_state(r: dict[str, object], seconds: str, before: str, states: str) -> float:
        spent = float(str(r[seconds])) * int(str(r[states])) + float(str(r.get(before) or 0))
        return spent / int(str(r[states]))
    ours = statistics.median(per_state(r, "per_state_us", "prepared_us", "states")
                             for r in rows)
    theirs = statistics.median(per_state(r, "pyperplan_per_state_us",
                                         "pyperplan_grounding_us", "pyperplan_states")
                               for r in rows)
    return f"with grounding, {ours:.0f} against {theirs:.0f} ({ours / theirs:.1f}x)"


def _table(title: str, headers: Sequence[str], rows: Sequence[dict[str, object]],
           keys: Sequence[str]) -> Table:
    """A figure is never cut: a table of problems has its headers wrap, and a problem's name
    folds onto a second line where the terminal is narrow."""
    table = Table(title=title)
    folding = keys[0] == "problem"
    cells = [["–" if row.get(k) is None else str(row.get(k)) for k in keys] for row in rows]
    for i, header in enumerate(headers):
        if i == 0 and folding:
            table.add_column(header, justify="left", overflow="fold")
            continue
        width = max(max((len(c[i]) for c in cells), default=1),
                    max(len(w) for w in header.split()))
        table.add_column(header, justify="right", min_width=width,
                         max_width=width if folding else None)
    for row_cells in cells:
        table.add_row(*row_cells)
    return table
