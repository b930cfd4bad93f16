"""``rosie bench moves``: the experiment of ch. 7.5 (:mod:`rosie_cli.faces.moves`) as a face;
``rosie bench fill``: the experiment of ch. 8.4.2 (:mod:`rosie_cli.faces.fill`), Fig. 8.6 and 8.7.

It runs the experiment for each agent (the same seed gives each the same commands and changes),
shows a progress bar per agent on stderr, then prints on stdout a table like Table 7.4 (with the
dissertation's own figures beside ours) and a text plot of the search effort per task like
Fig. 7.6; optionally it writes the figures as JSON.
"""

from __future__ import annotations

import json
import math
import os
import textwrap
from collections.abc import Mapping, Sequence
from functools import partial
from pathlib import Path

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
)
from rich.table import Table
from rich.text import Text

from rosie_cli.errors import FileProblem
from rosie_cli.faces.fill import WORLD as FILL_WORLD
from rosie_cli.faces.fill import AgentRecord, run_agent
from rosie_cli.faces.moves import WORLD, MovesExperiment
from rosie_cli.faces.render import StyleName
from rosie_cli.tasks.innate.base import AgentVariant

Figures = Mapping[str, object]

# (row label, key of AgentResult.figures())
ROWS: tuple[tuple[str, str], ...] = (
    ("Successes", "success"),
    ("Unique decompositions", "unique_decompositions"),
    ("Searches", "searches"),
    ("Longest search for one task (s)", "max_search_s"),
    ("Rules learned", "rules_learned"),
    ("Wall time (s)", "wall_s"),
    ("Simulated time (s)", "sim_s"),
    ("Instructor questions", "questions"),
)

# Table 7.4 of the dissertation, as published; what it does not give is missing.
DISSERTATION: dict[str, dict[str, str]] = {
    "Rosie normal": {"success": "97/100", "unique_decompositions": "29", "searches": "25",
                     "max_search_s": "0.98", "rules_learned": "177", "wall_s": "2176"},
    "Rosie strict": {"success": "97/100", "unique_decompositions": "29", "searches": "56",
                     "max_search_s": "17.26", "rules_learned": "271", "wall_s": "2226"},
}
UNKNOWN = "–"
BLOCKS = " ▁▂▃▄▅▆▇█"  # index 0 (a space) is zero; 1..8 scale up to the peak


# ---- running --------------------------------------------------------------------------------
def run_moves(agents: Sequence[AgentVariant], n: int, seed: int,
              err: Console) -> dict[str, dict[str, object]]:
    """The figures of each agent's run, in order, with a progress bar per agent on ``err``."""
    figures: dict[str, dict[str, object]] = {}
    columns = (TextColumn("{task.description:<8}"), BarColumn(), MofNCompleteColumn(),
               TextColumn("tasks"), TimeElapsedColumn())
    with Progress(*columns, console=err) as progress:
        for agent in agents:
            bar = progress.add_task(agent.value, total=n)
            experiment = MovesExperiment(agent, n, seed)
            result = experiment.run(partial(progress.advance, bar))
            figures[agent.value] = result.figures()
    return figures


def bench_moves(agents: Sequence[AgentVariant], n: int, seed: int, report: Path | None,
                out: Console, err: Console) -> None:
    """Run, print the table and the plot on ``out``, write the report (if asked)."""
    if report is not None:
        check_writable(report)  # before a run that may take half an hour
    figures = run_moves(agents, n, seed, err)
    out.print(figures_table(figures, n, seed))
    out.print()
    series = {name: _per_task(f) for name, f in figures.items()}
    for line in effort_plot(series, out.width):
        out.print(Text(line), soft_wrap=True)
    if report is not None:
        write_report(report, {"world": WORLD, "n": n, "seed": seed, "agents": figures})


def _per_task(figures: Figures) -> list[int]:
    states = figures["search_states_per_task"]
    assert isinstance(states, list)
    return [int(s) for s in states]


# ---- the table ------------------------------------------------------------------------------
def figures_table(figures: Mapping[str, Figures], n: int, seed: int) -> Table:
    """Table 7.4: one column per agent run, then the dissertation's figures for reference."""
    title = Text(f"Moves in a changing kitchen (ch. 7.5): {n} tasks, seed {seed}",
                 style=StyleName.META_TITLE)
    table = Table(title=title, title_justify="left",
                  caption="Rosie normal/strict: the dissertation's Table 7.4 "
                          "(36.26 and 37.10 min wall)",
                  caption_justify="left")
    table.add_column("", no_wrap=True)
    for name in [*figures, *DISSERTATION]:
        table.add_column(Text(name, style=StyleName.META_KEY), justify="right")
    for label, key in ROWS:
        ours = [format_figure(key, f) for f in figures.values()]
        theirs = [d.get(key, UNKNOWN) for d in DISSERTATION.values()]
        table.add_row(label, *ours, *theirs)
    return table


def format_figure(key: str, figures: Figures) -> str:
    """One cell: successes as x/N, seconds with a fixed number of decimals, counts as is."""
    value = figures.get(key)
    if value is None:
        return UNKNOWN
    if key == "success":
        return f"{value}/{figures.get('tasks', '?')}"
    if key == "max_search_s":
        return f"{float(str(value)):.3f}"
    if key in ("wall_s", "sim_s"):
        return f"{float(str(value)):.1f}"
    return str(value)


# ---- the plot -------------------------------------------------------------------------------
def effort_plot(series: Mapping[str, Sequence[int]], width: int) -> list[str]:
    """Fig. 7.6 as text: one row per agent of block characters, one column per task (or per
    bin of consecutive tasks, showing the bin's largest value, when there are more tasks than
    columns), scaled to the largest value of all agents; a space is no search at all.

    Every line fits in ``width`` characters (when ``width`` leaves room for one column)."""
    tasks = max((len(s) for s in series.values()), default=0)
    peak = max((max(s, default=0) for s in series.values()), default=0)
    label_w = max((len(name) for name in series), default=0)
    peak_w = len(str(peak))
    columns = max(1, min(tasks, width - label_w - peak_w - 4))  # "name │bars│ peak"
    per = math.ceil(tasks / columns) if tasks else 1
    lines = textwrap.wrap(_plot_title(peak, per), max(width, 1))
    if tasks == 0:
        return lines + [f"{name:<{label_w}} (no tasks)" for name in series]
    for name, values in series.items():
        bins = _binned(values, per)
        bars = "".join(_block(v, peak) for v in bins).ljust(-(-tasks // per))
        lines.append(f"{name:<{label_w}} │{bars}│ {max(values, default=0):>{peak_w}}")
    lines.append(_axis(label_w + 2, -(-tasks // per), tasks))
    return lines


def _plot_title(peak: int, per: int) -> str:
    scale = f"█ = {peak}" if peak else "no search in any task"
    binned = "" if per == 1 else f"; a column: the most of {per} tasks"
    return f"Search effort per task (states expanded; {scale}{binned})"


def _binned(values: Sequence[int], per: int) -> list[int]:
    return [max(values[i:i + per]) for i in range(0, len(values), per)]


def _block(value: int, peak: int) -> str:
    if value <= 0 or peak <= 0:
        return BLOCKS[0]
    return BLOCKS[max(1, min(8, math.ceil(value * 8 / peak)))]


def _axis(indent: int, columns: int, tasks: int) -> str:
    """``1`` under the first column, the last task number ending under the last column and
    ``task`` between them when there is room."""
    last = str(tasks)
    if tasks <= 1:
        return " " * indent + "1"
    body = list("1" + last.rjust(max(columns - 1, len(last) + 1)))
    middle = "task"
    start = (len(body) - len(middle)) // 2
    if start >= 2 and start + len(middle) <= len(body) - len(last) - 1:
        body[start:start + len(middle)] = middle
    return " " * indent + "".join(body)


# ---- fill (ch. 8.4.2) -----------------------------------------------------------------------
#: Fig. 8.6 as the dissertation describes it: instructions after training (training, tests 1-4).
FILL_EXPECTED = {"1": "none after training", "2": "none on tests 1-3; the detour on test 4",
                 "3": "the water steps every time"}


def bench_fill(agents: Sequence[str], seed: int, report: Path | None, out: Console) -> None:
    """Run the fill experiment for each agent; print Fig. 8.6 and 8.7; write the report."""
    if report is not None:
        check_writable(report)
    records = [run_agent(agent, seed) for agent in agents]
    out.print(fill_table(records, seed))
    out.print()
    for line in fill_decompositions(records):
        out.print(Text(line), soft_wrap=True)
    if report is not None:
        write_report(report, {"world": FILL_WORLD, "seed": seed,
                              "agents": {r.agent: r.figures() for r in records}})


def fill_table(records: Sequence[AgentRecord], seed: int) -> Table:
    """Fig. 8.6: the instructions each agent needed, for training and each test."""
    title = Text(f"Fill (ch. 8.4.2, Fig. 8.6): instructions needed, seed {seed}",
                 style=StyleName.META_TITLE)
    notes = [f"agent {r.agent} ({r.variant}): {r.note}" for r in records if r.note]
    table = Table(title=title, title_justify="left",
                  caption="; ".join(["a test the agent did not finish is marked with !",
                                     *notes]), caption_justify="left")
    for heading in ("agent", "training", "test 1", "test 2", "test 3", "test 4",
                    "the dissertation"):
        table.add_column(heading, justify="left" if heading in ("agent", "the dissertation")
                         else "right")
    for record in records:
        label = f"{record.agent} ({record.variant})"
        if record.note:
            table.add_row(label, *[UNKNOWN] * 5, FILL_EXPECTED[record.agent])
            continue
        cells = [f"{t.instructions}{'' if t.success else ' !'}" for t in record.tests]
        table.add_row(label, *cells, FILL_EXPECTED[record.agent])
    return table


def fill_decompositions(records: Sequence[AgentRecord]) -> list[str]:
    """Fig. 8.7: the subtasks of fill each agent did in each test, with what chose each."""
    lines = ["Subtasks of fill (Fig. 8.7): [i] instructed, [p] learned policy, "
             "[s] procedural subgoal, [P] plan"]
    marks = {"instructed": "i", "policy": "p", "procedural subgoal": "s", "plan": "P"}
    for record in records:
        lines.append(f"agent {record.agent} ({record.variant})")
        if record.note:
            lines.append(f"  {record.note}")
        for test in record.tests:
            steps = ", ".join(f"{label} [{marks[how.value]}]"
                              for label, how in test.decomposition)
            lines.append(f"  {test.name}: {steps or '(nothing)'}")
    return lines


# ---- the report -----------------------------------------------------------------------------
def check_writable(path: Path) -> None:
    """Raise FileProblem now if ``path`` could not be written later."""
    parent = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise FileProblem("cannot write the report: it is a directory", path=str(path))
    if not parent.is_dir():
        raise FileProblem("cannot write the report: no such directory", path=str(path))
    if not os.access(parent, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise FileProblem("cannot write the report: permission denied", path=str(path))


def write_report(path: Path, report: Mapping[str, object]) -> None:
    try:
        path.write_text(json.dumps(report, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    except OSError as error:
        raise FileProblem(f"cannot write the report: {error.strerror}",
                          path=str(path)) from None
