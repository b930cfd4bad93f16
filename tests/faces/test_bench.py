"""``rosie bench moves``: the experiment of ch. 7.5 run for real (a few tasks), its table, its
plot of search effort per task, its report and its errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rosie_cli.faces.bench import BLOCKS, effort_plot
from rosie_cli.faces.cli import main

FIGURES = {"success", "tasks", "unique_decompositions", "searches", "max_search_s",
           "rules_learned", "wall_s", "sim_s", "questions", "search_states_per_task"}


def test_bench_moves_prints_the_table_and_writes_the_report(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    report = tmp_path / "r.json"
    assert main(["bench", "moves", "--n", "3", "--agent", "normal",
                 "--report", str(report)]) == 0
    captured = capsys.readouterr()
    data = json.loads(report.read_text(encoding="utf-8"))
    assert data["world"] == "moves-kitchen" and data["n"] == 3 and data["seed"] == 0
    assert list(data["agents"]) == ["normal"]
    figures = data["agents"]["normal"]
    assert set(figures) == FIGURES
    assert figures["tasks"] == 3 and 0 <= figures["success"] <= 3
    assert len(figures["search_states_per_task"]) == 3
    assert figures["rules_learned"] > 0 and figures["sim_s"] > 0
    out = captured.out
    for label in ("Successes", "Unique decompositions", "Searches",
                  "Longest search for one task (s)", "Rules learned", "Wall time (s)",
                  "Simulated time (s)", "Instructor questions"):
        assert label in out
    assert f"{figures['success']}/3" in out
    assert "Rosie normal" in out and "97/100" in out and "17.26" in out
    assert "Search effort per task" in out and "normal │" in out
    assert "\x1b[" not in out and "\x1b[" not in captured.err  # not a terminal: plain text
    assert "3/3" in captured.err  # the progress bar's last state, on stderr


def test_both_agents_get_the_same_commands(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    report = tmp_path / "r.json"
    assert main(["bench", "moves", "--n", "2", "--seed", "3", "--report", str(report)]) == 0
    agents = json.loads(report.read_text(encoding="utf-8"))["agents"]
    assert list(agents) == ["normal", "strict"]
    assert all(a["tasks"] == 2 for a in agents.values())
    out = capsys.readouterr().out
    assert "normal │" in out and "strict │" in out


def test_at_least_one_task(capsys: pytest.CaptureFixture[str]) -> None:
    for bad in ("0", "-2", "x"):
        with pytest.raises(SystemExit) as caught:
            main(["bench", "moves", "--n", bad])
        assert caught.value.code == 2
    assert "--n" in capsys.readouterr().err


def test_an_unwritable_report_is_a_clear_error(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    report = tmp_path / "missing" / "r.json"
    assert main(["bench", "moves", "--n", "1", "--agent", "normal",
                 "--report", str(report)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"rosie: {report}: cannot write the report")
    assert main(["bench", "moves", "--n", "1", "--report", str(tmp_path)]) == 2
    assert "is a directory" in capsys.readouterr().err


def test_effort_plot_scales_to_the_peak_of_all_agents() -> None:
    lines = effort_plot({"normal": [0, 4, 8], "strict": [16, 0, 2]}, 80)
    assert "█ = 16" in lines[0]
    normal, strict = lines[1], lines[2]
    assert normal.startswith("normal │") and strict.startswith("strict │")
    assert normal.split("│")[1] == " " + BLOCKS[2] + BLOCKS[4]
    assert strict.split("│")[1] == "█ " + BLOCKS[1]
    assert normal.endswith("│  8") and strict.endswith("│ 16")
    assert lines[3].strip().startswith("1") and lines[3].endswith("3")


def test_effort_plot_bins_to_fit_the_width() -> None:
    series = {"normal": [i % 7 for i in range(100)], "strict": [3] * 99 + [50]}
    for width in (80, 40, 20):
        lines = effort_plot(series, width)
        assert all(len(line) <= width for line in lines)
        assert "the most of" in " ".join(lines)
        strict = next(line for line in lines if line.startswith("strict │"))
        assert strict.split("│")[1][-1] == "█"  # a bin shows its largest value
        assert strict.split("│")[1][0] == BLOCKS[1]
    assert len(effort_plot({"normal": [1] * 10}, 80)[1].split("│")[1]) == 10  # no binning


def test_effort_plot_without_tasks_or_searches() -> None:
    assert effort_plot({"normal": [], "strict": []}, 80)[1:] == [
        "normal (no tasks)", "strict (no tasks)"]
    lines = effort_plot({"normal": [0, 0]}, 80)
    assert "no search" in lines[0] and lines[1] == "normal │  │ 0"
