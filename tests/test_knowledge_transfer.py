"""Knowledge learned in one run serves in a later run through the knowledge file: rules,
task concept networks and semantic memory's edges (Permanently remember ...)."""

from __future__ import annotations

import json
from pathlib import Path

from rosie_cli.faces.cli import main

TEACH = """Permanently remember the fridge as the storage location of a ketchup.
Permanently remember the cupboard as the storage location of a mug.
Store the ketchup.
The goal is that the ketchup is in the storage location.
Recall the storage location of the ketchup.
You are done.
"""


def run(tmp_path: Path, name: str, text: str, knowledge: Path,
        world: str | None = None) -> dict[str, object]:
    script = tmp_path / f"{name}.script"
    script.write_text(text, encoding="utf-8")
    report = tmp_path / f"{name}.json"
    where = ["--world", world] if world else []
    assert main(["run", str(script), "--knowledge", str(knowledge), "--report",
                 str(report), *where]) == 0
    data = json.loads(report.read_text(encoding="utf-8"))
    assert isinstance(data, dict)
    return data


def test_a_task_taught_in_one_run_is_done_in_the_next(tmp_path: Path, capsys) -> None:
    knowledge = tmp_path / "knowledge.json"
    run(tmp_path, "teach", TEACH, knowledge)
    saved = json.loads(knowledge.read_text(encoding="utf-8"))
    assert ["category:mug", "storage location", "category:cupboard"] in saved["edges"]
    later = run(tmp_path, "use", "Store the green mug.\n", knowledge)
    facts = later["facts"]
    assert isinstance(facts, list)
    assert "in(mug1,cupboard1)" in facts
    assert later["questions"] == 0  # no question: recall, open, pick up, put down
    capsys.readouterr()


def test_dump_and_diff_show_semantic_edges(tmp_path: Path, capsys) -> None:
    before = tmp_path / "before.json"
    after = tmp_path / "after.json"
    run(tmp_path, "one", "Store the ketchup.\n", before)  # a knowledge file with no edge
    run(tmp_path, "two", TEACH, after)
    capsys.readouterr()
    assert main(["dump", "--knowledge", str(after)]) == 0
    dumped = capsys.readouterr().out
    assert "edge category:ketchup --storage location--> category:fridge" in dumped
    main(["diff", str(before), str(after)])
    changes = capsys.readouterr().out
    assert "+ edge category:mug --storage location--> category:cupboard added" in changes


def test_answers_when_nothing_was_asked_are_refused(tmp_path: Path, capsys) -> None:
    script = tmp_path / "idle.script"
    script.write_text('A water.\n"Hello."\nSay "Hello.".\n', encoding="utf-8")
    assert main(["run", str(script)]) == 0
    trace = capsys.readouterr().out.splitlines()
    assert trace.count("? I didn't ask anything.") == 2
    assert 'R: "Hello."' in trace  # and the session goes on


def test_serve_taught_in_one_run_serves_someone_else_in_the_next(tmp_path: Path,
                                                                 capsys) -> None:
    """The three teaching interactions of serve (transcripts/office/serve.script, up to its
    tests) in one run; in the next, Charlie is served with no instructor question: the rules,
    the task network and the preferences come from the knowledge file."""
    script = (Path(__file__).parent.parent / "transcripts" / "office" / "serve.script")
    teaching = script.read_text(encoding="utf-8").split("# Three tests")[0]
    knowledge = tmp_path / "knowledge.json"
    run(tmp_path, "teach", teaching, knowledge, world="office")
    saved = json.loads(knowledge.read_text(encoding="utf-8"))
    assert ["name:bob", "preferred drink", "category:juice"] in saved["edges"]
    later = run(tmp_path, "use", "Go to the kitchen.\nScan.\nServe Charlie.\nA soda.\n",
                knowledge, world="office")
    facts = later["facts"]
    assert isinstance(facts, list) and "holding(charlie1,soda1)" in facts
    assert later["questions"] == 0
    search = later["search"]
    assert isinstance(search, dict) and search["searches"] == 0
    capsys.readouterr()
