"""``rosie bench guard``: the guard demonstration of ch. 10 (:mod:`rosie_cli.faces.guard`)
printed as Table 10.1 beside the dissertation's, and the learned hierarchy as Fig. 10.10."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console
from rich.table import Table
from rich.text import Text

from rosie_cli.faces.bench import write_report
from rosie_cli.faces.guard import WORLD, GuardRecord, PhaseRecord, run_guard
from rosie_cli.faces.render import StyleName
from rosie_cli.memory.persistence import check_writable

#: Table 10.1 and 10.3's counts: (training, test)
DISSERTATION = {"wall": ("17.1 min", "27.8 min"), "tasks": ("224", "389"),
                "rules": ("676", "23"), "questions": ("-", "0")}
#: the final learned chunks by kind (10.3)
DISSERTATION_KINDS = {"subtask-proposal": 54, "policy": 40, "action-model": 4,
                      "goal-elaboration": 120, "select-next-goal": 213}


def bench_guard(seed: int, report: Path | None, out: Console) -> bool:
    """Run prior, training and test; print Table 10.1 and Fig. 10.10; write the report.
    True when the test asked nothing and no phase met a problem."""
    if report is not None:
        check_writable(report)
    record = run_guard(seed)
    out.print(guard_table(record, seed))
    out.print()
    out.print(Text("Learned hierarchy (Fig. 10.10; * learned, (n) versions of a subtask)",
                   style=StyleName.META_TITLE))
    for line in record.hierarchy:
        out.print(Text(line), soft_wrap=True)
    for phase in record.phases.values():
        for problem in phase.problems:
            out.print(Text(f"{phase.name}: {problem}", style=StyleName.ERROR), soft_wrap=True)
    if report is not None:
        write_report(report, {"world": WORLD, "seed": seed,
                              **{n: p.figures() for n, p in record.phases.items()},
                              "hierarchy": record.hierarchy})
    test = record.phases["test"]
    return test.questions == 0 and not any(p.problems for p in record.phases.values())


def guard_table(record: GuardRecord, seed: int) -> Table:
    training, test = record.phases["training"], record.phases["test"]
    table = Table(title=Text(f"Guard (ch. 10, Table 10.1), seed {seed}",
                             style=StyleName.META_TITLE), title_justify="left",
                  caption=f"prior tasks (fetch, ensure): {_brief(record.phases['prior'])}",
                  caption_justify="left")
    for heading in ("", "training", "test", "Rosie training", "Rosie test"):
        table.add_column(heading, justify="left" if not heading else "right")
    rows = [("Wall time", f"{training.wall_s:.1f} s", f"{test.wall_s:.1f} s", "wall"),
            ("Simulated time", f"{training.sim_s / 60:.1f} min", f"{test.sim_s / 60:.1f} min",
             None),
            ("Executed tasks", str(training.tasks), str(test.tasks), "tasks"),
            ("Learned rules", str(sum(training.rules.values())), str(sum(test.rules.values())),
             "rules"),
            ("Instructor questions", str(training.questions), str(test.questions),
             "questions")]
    for label, ours_training, ours_test, key in rows:
        theirs = DISSERTATION.get(key or "", ("-", "-"))
        table.add_row(label, ours_training, ours_test, *theirs)
    for kind, theirs_n in DISSERTATION_KINDS.items():
        table.add_row(f"  {kind}", str(training.rules.get(kind, 0)),
                      str(test.rules.get(kind, 0)), f"{theirs_n} (final)", "")
    return table


def _brief(phase: PhaseRecord) -> str:
    return f"{phase.tasks} tasks, {sum(phase.rules.values())} rules, " \
           f"{phase.questions} questions, {phase.wall_s:.1f} s"
