"""``rosie bench anchoring``: Fig. 5.5 as a table and a text bar chart, and the perception time
per update and per arm move of each agent (the dissertation: 410 ms for A1, 331 ms for A4)."""

from __future__ import annotations

import json
from pathlib import Path

from rich.console import Console
from rich.table import Table

from rosie_cli.faces.anchoring import AGENTS, DOMAINS, LIMIT, CellRecord, report, run_all

BAR = 30


def bench_anchoring(seed: int, report_path: Path | None, out: Console) -> None:
    with out.status("running the anchoring experiment ...") as status:
        cells = run_all(AGENTS, tuple(DOMAINS), seed,
                        progress=lambda cell: status.update(f"done {cell} ..."))
    figures = report(cells)
    out.print(_table(cells, figures))
    for line in _bars(cells):
        out.print(line, highlight=False)
    if report_path is not None:
        report_path.write_text(json.dumps(figures, indent=2, sort_keys=True) + "\n",
                               encoding="utf-8")


def _table(cells: list[CellRecord], figures: dict[str, object]) -> Table:
    table = Table(title=f"Moves to satisfy the second request (mean of 4 runs; over {LIMIT}: "
                  f"a failure, counted as {LIMIT + 1}; (n✗): n runs failed)")
    table.add_column("agent")
    for domain in DOMAINS:
        table.add_column(domain, justify="right")
    table.add_column("ms / update", justify="right")
    table.add_column("ms / move", justify="right")
    update = figures["update_ms"]
    per_move = figures["per_move_ms"]
    assert isinstance(update, dict) and isinstance(per_move, dict)
    for agent in AGENTS:
        row = [agent]
        for domain in DOMAINS:
            cell = next(c for c in cells if c.agent == agent and c.domain == domain)
            failed = sum(r.failed for r in cell.runs)
            mean = f">{LIMIT}" if cell.moves > LIMIT else f"{cell.moves:.1f}"
            row.append(mean if failed in (0, len(cell.runs)) else f"{mean} ({failed}✗)")
        row += [f"{update.get(agent, 0.0):.2f}", f"{per_move.get(agent, 0.0):.2f}"]
        table.add_row(*row)
    return table


def _bars(cells: list[CellRecord]) -> list[str]:
    lines = []
    for cell in cells:
        moves = min(cell.moves, LIMIT + 1)
        bar = "#" * round(BAR * moves / (LIMIT + 1))
        label = f">{LIMIT}" if cell.moves > LIMIT else f"{cell.moves:.1f}"
        lines.append(f"{cell.agent} {cell.domain} |{bar:<{BAR}}| {label}")
    return lines
