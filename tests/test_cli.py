"""The rosie command's faces: run (trace, --check, --report, --knowledge), dump, diff."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

import pytest
from rich.console import Console

from rosie_cli.faces.cli import main
from rosie_cli.faces.render import THEME, styled_diff

from .conftest import TRANSCRIPTS

MOVE = TRANSCRIPTS / "move.script"


def test_run_prints_the_trace(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(MOVE)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == 'I: "Move the fork onto the table."'
    assert out[1] == "> move1(gray fork, on1(table))"
    assert out[-1] == 'R: "I\'m ready for a new task."'
    assert not any(line.startswith("###") for line in out)


def test_verbose_adds_informational_lines(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(MOVE), "--verbose"]) == 0
    out = capsys.readouterr().out
    assert "### learned policy rule policy*move1*move1goal1*pick-up1*1" in out


def test_check_against_a_wrong_golden_fails_with_a_diff(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    golden = tmp_path / "golden.trace"
    good = MOVE.with_suffix(".trace").read_text(encoding="utf-8")
    golden.write_text(good.replace("gray fork", "red fork", 1), encoding="utf-8")
    assert main(["run", str(MOVE), "--check", str(golden)]) == 1
    captured = capsys.readouterr()
    assert "-> move1(red fork, on1(table))" in captured.out
    assert "+> move1(gray fork, on1(table))" in captured.out
    assert "differs" in captured.err
    assert main(["run", str(MOVE), "--check", str(MOVE.with_suffix(".trace"))]) == 0
    lines = [line for line in capsys.readouterr().err.splitlines() if "matches" in line]
    assert len(lines) == 1 and re.fullmatch(r"rosie: trace matches golden \(\d+ lines\)",
                                            lines[0])


def test_a_diff_on_a_terminal_is_coloured() -> None:
    out = io.StringIO()
    console = Console(file=out, width=80, theme=THEME, force_terminal=True,
                      color_system="standard")  # as on a terminal
    console.print(styled_diff(["@@ -1 +1 @@", "-> move1(red fork)", "+> move1(gray fork)"]))
    text = out.getvalue()
    assert "\x1b[31m-> move1(red fork)" in text and "\x1b[32m+> move1(gray fork)" in text


def test_run_piped_into_a_reader_that_stops_early_ends_quietly() -> None:
    import subprocess
    import sys

    rosie = Path(sys.executable).parent / "rosie"
    if not rosie.exists():
        pytest.skip(f"no rosie command next to {sys.executable} (install the project)")
    done = subprocess.run(f"'{rosie}' run '{MOVE}' | head -1", shell=True, text=True,
                          capture_output=True, timeout=120,
                          executable="/bin/bash")
    assert done.stdout.startswith("I: ") and done.stdout.count("\n") == 1
    assert "Traceback" not in done.stderr and "BrokenPipe" not in done.stderr
    status = subprocess.run(f"'{rosie}' run '{MOVE}' | head -1 >/dev/null; "
                            "echo ${PIPESTATUS[0]}", shell=True, text=True,
                            capture_output=True, timeout=120, executable="/bin/bash")
    assert status.stdout.strip() == "0"


def test_report(tmp_path: Path) -> None:
    report = tmp_path / "r.json"
    assert main(["run", str(MOVE), "--report", str(report)]) == 0
    data = json.loads(report.read_text(encoding="utf-8"))
    assert set(data) >= {"trace", "questions", "objects", "facts", "learned", "time"}
    assert data["questions"] == 1
    fork = next(o for o in data["objects"] if o["id"] == "fork1")
    assert fork == {"id": "fork1", "category": "fork", "color": "gray", "name": None,
                    "room": "wp01"}
    assert "at(robot,wp01)" in data["facts"]
    assert data["learned"]["tasks"] == 1 and data["learned"]["rules.policy"] >= 4
    assert set(data["time"]) == {"wall_s", "sim_s"} and data["time"]["sim_s"] > 0


def test_knowledge_learned_in_one_run_serves_the_next(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    knowledge = tmp_path / "k.json"
    assert main(["run", str(MOVE), "--knowledge", str(knowledge)]) == 0
    later = tmp_path / "later.script"
    later.write_text("Move the apple onto the counter.\nMove the spoon into the sink.\n",
                     encoding="utf-8")
    report = tmp_path / "r.json"
    capsys.readouterr()
    assert main(["run", str(later), "--knowledge", str(knowledge), "--report",
                 str(report)]) == 0
    data = json.loads(report.read_text(encoding="utf-8"))
    assert data["questions"] == 0
    assert {"on(apple1,counter1)", "in(spoon1,sink1)"} <= set(data["facts"])


def test_same_script_world_and_seed_give_identical_trace_and_dump(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    outputs = []
    for name in ("a", "b"):
        knowledge = tmp_path / f"{name}.json"
        assert main(["run", str(MOVE), "--verbose", "--knowledge", str(knowledge)]) == 0
        outputs.append((capsys.readouterr().out, knowledge.read_bytes()))
    assert outputs[0] == outputs[1]


def test_dump_and_diff(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    first, second = tmp_path / "1.json", tmp_path / "2.json"
    one = tmp_path / "one.script"
    one.write_text("\n".join(MOVE.read_text(encoding="utf-8").splitlines()[:5]) + "\n",
                   encoding="utf-8")
    assert main(["run", str(one), "--knowledge", str(first)]) == 0
    assert main(["run", str(MOVE), "--knowledge", str(second)]) == 0
    capsys.readouterr()
    assert main(["dump", "--knowledge", str(second)]) == 0
    text = capsys.readouterr().out
    assert "task move1 (move)" in text and "prefer put-down1(?o, ?r(?d))" in text
    assert main(["dump", str(second)]) == 0  # the file may be given as it is
    assert capsys.readouterr().out == text
    assert main(["dump", str(first), "--knowledge", str(second)]) == 2
    assert "give the knowledge file once" in capsys.readouterr().err
    assert main(["dump", "--knowledge", str(second), "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out)["format"] == "rosie-cli-knowledge"
    assert main(["diff", str(first), str(first)]) == 0
    assert "no differences" in capsys.readouterr().out
    assert main(["diff", str(first), str(second)]) == 1
    changes = capsys.readouterr().out
    assert "+ policy rule policy*move1*move1goal1*open1*1 added" in changes
    assert "+ task-proposal rule propose*move1*2 added" in changes


def test_dump_without_knowledge_shows_innate_tasks(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump"]) == 0
    assert "task pick-up1 (pick-up) innate" in capsys.readouterr().out


@pytest.mark.parametrize("args", [
    ["run", "no/such/script.txt"],
    ["run", str(MOVE), "--knowledge", "{corrupt}"],
    ["run", str(MOVE), "--world", "no-such-world"],
    ["dump", "--knowledge", "no/such/knowledge.json"],
])
def test_bad_files_are_clear_errors(args: list[str], tmp_path: Path,
                                    capsys: pytest.CaptureFixture[str]) -> None:
    if args[-1] == "{corrupt}":
        bad = tmp_path / "bad.json"
        bad.write_text('{"format": "rosie-cli-knowledge", "vers', encoding="utf-8")
        args = [*args[:-1], str(bad)]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.startswith("rosie: ") and "Traceback" not in err


def test_ctrl_c_in_rosie_run_stops_the_script_and_keeps_what_was_learned(
        tmp_path: Path) -> None:
    import signal
    import subprocess
    import sys
    import time

    rosie = Path(sys.executable).parent / "rosie"
    if not rosie.exists():
        pytest.skip(f"no rosie command next to {sys.executable} (install the project)")
    script = tmp_path / "long.script"
    script.write_text("Store the soda.\n"
                      "The only goal is that the soda is in the fridge and the fridge is "
                      "closed.\n" + "Scan.\n" * 2000, encoding="utf-8")
    knowledge = tmp_path / "k.json"
    child = subprocess.Popen([str(rosie), "run", str(script), "--knowledge", str(knowledge)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout is not None
    for line in child.stdout:  # wait until the store task was learned and is done
        if "ready for a new task" in line:
            break
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=20)
    assert child.returncode == 130
    assert "interrupted: the script stopped before line" in out
    assert "Traceback" not in err and "what was learned until then is kept" in err
    saved = json.loads(knowledge.read_text(encoding="utf-8"))
    assert any(task["word"] == "store" for task in saved["tasks"])


def test_the_agent_choices_are_the_agent_variants() -> None:
    from rosie_cli.faces.cli import AGENTS
    from rosie_cli.tasks.innate.base import AgentVariant

    assert AGENTS == tuple(v.value for v in AgentVariant)


def test_the_search_choices_are_the_planner_registry() -> None:
    from rosie_cli.faces.cli import SEARCH_NAMES
    from rosie_cli.tasks.planner import SEARCHES

    assert sorted(SEARCH_NAMES) == sorted(SEARCHES)


def test_rosie_run_with_astar_finds_plans_of_the_same_length(
        capsys: pytest.CaptureFixture[str]) -> None:
    """The store transcript's trace with A*: the same tasks done (its plans are shortest)."""
    script = str(TRANSCRIPTS / "store.script")
    assert main(["run", "--search", "astar", script]) == 0
    astar = capsys.readouterr().out
    assert main(["run", script]) == 0
    iddfs = capsys.readouterr().out
    assert astar.count("\n") == iddfs.count("\n")
    assert astar.count("> put-down1") == iddfs.count("> put-down1") == 2
