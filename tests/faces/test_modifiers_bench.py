"""``rosie bench modifiers`` (ch. 9.6): move taught once, then nine tasks that combine it with a
modifier, each taught once and tested once; every one passes with no instruction for move."""

from __future__ import annotations

import io
import json
from dataclasses import replace
from pathlib import Path

from rich.console import Console

from rosie_cli.faces.modifiers import VARIATIONS, Evaluation, script_text
from rosie_cli.faces.modifiers_report import bench_modifiers

SCRIPT = Path(__file__).parents[2] / "transcripts" / "modifiers-kitchen" / \
    "move-variations.script"


def test_the_golden_transcript_is_the_evaluation() -> None:
    """The golden transcript runs exactly the lines the bench runs."""
    assert SCRIPT.read_text(encoding="utf-8") == script_text()


def test_every_variation_passes_with_no_instruction_for_move(tmp_path: Path) -> None:
    report = tmp_path / "modifiers.json"
    out = io.StringIO()
    assert bench_modifiers(0, report, Console(file=out, width=80))
    data = json.loads(report.read_text(encoding="utf-8"))
    tasks = data["tasks"]
    assert [t["name"] for t in tasks] == [v.name for v in VARIATIONS]
    assert all(t["passed"] and t["move_instructions"] == 0 and t["test_questions"] == 0
               for t in tasks)
    assert all(line.rstrip() == line and len(line) <= 80 for line in
               out.getvalue().splitlines() if "│" in line)  # the table fits 80 columns
    graphs = {t["name"]: t["graph"] for t in tasks}
    assert "start -> goal1 if utensil($1)" in graphs["test5"]  # a permanent split: no join
    assert not any("join" in line for line in graphs["test5"])
    assert any("loop counter of goal1 = 2" in line for line in graphs["test7"])
    assert any(line.startswith("proposed") and "contains($1)" in line
               for line in graphs["test4"])  # the until clause, kept with move


def test_a_variation_whose_world_is_wrong_fails() -> None:
    """Passing needs the world to be as it should be, not only no question."""
    evaluation = Evaluation()
    try:
        evaluation.run(())  # move taught
        record = evaluation.variation(replace(VARIATIONS[5], outcome=lambda world: False))
        assert not record.passed and record.test_questions == 0
    finally:
        evaluation.close()
