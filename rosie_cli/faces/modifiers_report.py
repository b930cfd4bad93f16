"""``rosie bench modifiers``: the move-variations evaluation of ch. 9.6
(:mod:`rosie_cli.faces.modifiers`) printed as a table of the instructions each task needed, and
each goal graph learned beside the one the dissertation shows (Fig. 9.10, 9.11)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from rich.console import Console
from rich.table import Table
from rich.text import Text

from rosie_cli.faces.bench import write_report
from rosie_cli.faces.modifiers import MOVE_TRAINING, WORLD, Evaluation, VariationRecord
from rosie_cli.faces.render import StyleName
from rosie_cli.memory.persistence import check_writable

#: what the dissertation reports for every task (9.6): taught once, tested once, and no
#: further instruction for move
EXPECTED = "passed, with no instruction for move"


def bench_modifiers(seed: int, report: Path | None, out: Console) -> bool:
    """Run the evaluation; print the table and the goal graphs; write the report. True when
    every task passed with no instruction for move."""
    if report is not None:
        check_writable(report)
    evaluation = Evaluation(seed)
    try:
        records = evaluation.run()
    finally:
        evaluation.close()
    out.print(modifiers_table(records, seed))
    out.print()
    for record in records:
        out.print(Text(f"{record.name} ({record.modifier})", style=StyleName.META_TITLE))
        for line in record.graph:
            out.print(Text(f"  learned      {line}"), soft_wrap=True)
        out.print(Text(f"  dissertation {record.dissertation}"), soft_wrap=True)
        if record.problem:
            out.print(Text(f"  problem      {record.problem}"), soft_wrap=True)
    if report is not None:
        write_report(report, {"world": WORLD, "seed": seed,
                              "move_training": list(MOVE_TRAINING),
                              "tasks": [r.figures() for r in records]})
    return all(r.passed and r.move_instructions == 0 for r in records)


def modifiers_table(records: Sequence[VariationRecord], seed: int) -> Table:
    title = Text(f"Move variations (ch. 9.6, Fig. 9.10-9.11): move taught once "
                 f"({len(MOVE_TRAINING)} instructions), then each task taught once and "
                 f"tested once; seed {seed}", style=StyleName.META_TITLE)
    table = Table(title=title, title_justify="left", caption="taught: the instructor's "
                  "sentences in the task's training; for move: those given when move asked; "
                  "asked: questions in the test. The dissertation: every task " + EXPECTED +
                  ".", caption_justify="left")
    for heading in ("task", "modifier", "taught", "for move", "asked", "passed"):
        table.add_column(heading, justify="left" if heading in ("task", "modifier", "passed")
                         else "right")
    for r in records:
        table.add_row(r.name, r.modifier, str(r.instructions), str(r.move_instructions),
                      str(r.test_questions), "yes" if r.passed else "NO")
    return table
