"""Bad knowledge files through the faces: ``rosie run``, ``rosie dump`` and ``rosie diff`` say
what is wrong and exit 2 (they printed tracebacks), and a knowledge path that cannot be saved
to is reported when the session starts, before any teaching (it was found only after the run,
so what was learned was lost)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.faces.cli import main
from rosie_cli.memory.persistence import Knowledge, load_knowledge, save_knowledge
from rosie_cli.session import Session, SessionConfig

TEACH = "Move the fork onto the table.\nThe only goal is that the fork is on the table.\n"
GOOD = Knowledge().to_json()


def script(tmp_path: Path) -> Path:
    path = tmp_path / "teach.script"
    path.write_text(TEACH, encoding="utf-8")
    return path


def broken(tmp_path: Path, change: str) -> Path:
    data = json.loads(GOOD)
    data["tasks"] = [{"handle": "move1", "word": "move", "graph": "a graph"}] \
        if change == "string graph" else [{"handle": "move1", "word": "move"}]
    if change == "string rule":
        data["tasks"], data["rules"] = [], ["a rule"]
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


@pytest.mark.parametrize(("change", "message"), [
    ("string graph", "bad.json: tasks[0].graph: expected a table, got a string"),
    ("no graph", "bad.json: tasks[0]: the field 'graph' is missing"),
    ("string rule", "bad.json: rules[0]: expected a table, got a string"),
])
@pytest.mark.parametrize("face", ["run", "dump", "diff"])
def test_bad_content_is_a_message_in_every_face(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], face: str, change: str,
        message: str) -> None:
    bad = broken(tmp_path, change)
    good = tmp_path / "good.json"
    good.write_text(GOOD, encoding="utf-8")
    argv = {"run": ["run", str(script(tmp_path)), "--knowledge", str(bad)],
            "dump": ["dump", str(bad)], "diff": ["diff", str(good), str(bad)]}[face]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert message in captured.err and "Traceback" not in captured.err
    assert captured.out == ""


def test_deep_nesting_is_a_message_in_dump(tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100_000, encoding="utf-8")
    assert main(["dump", str(deep)]) == 2
    assert "nest more than 32 deep" in capsys.readouterr().err


@pytest.mark.parametrize("where", ["missing folder", "read-only file", "symlink loop",
                                   "folder"])
def test_an_unsavable_path_is_reported_before_any_teaching(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], where: str) -> None:
    path = tmp_path / "k.json"
    if where == "missing folder":
        path = tmp_path / "nowhere" / "k.json"
    elif where == "read-only file":
        path.write_text(GOOD, encoding="utf-8")
        path.chmod(0o444)
    elif where == "symlink loop":
        path.symlink_to(path)
    else:
        path.mkdir()
    assert main(["run", str(script(tmp_path)), "--knowledge", str(path)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "", "the script ran although nothing could be saved"
    assert str(path) in captured.err
    with pytest.raises(KnowledgeFileError):
        Session(SessionConfig(knowledge=path))


def test_run_saves_through_a_symlink_keeping_mode(tmp_path: Path) -> None:
    target = tmp_path / "real.json"
    save_knowledge(Knowledge(), target)
    target.chmod(0o640)
    link = tmp_path / "k.json"
    link.symlink_to(target)
    assert main(["run", str(script(tmp_path)), "--knowledge", str(link)]) == 0
    assert link.is_symlink() and target.stat().st_mode & 0o777 == 0o640
    assert "move1" in load_knowledge(target).tasks


def test_a_new_knowledge_file_in_an_existing_folder_is_fine(tmp_path: Path) -> None:
    path = tmp_path / "k.json"
    assert main(["run", str(script(tmp_path)), "--knowledge", str(path)]) == 0
    assert "move1" in load_knowledge(path).tasks
