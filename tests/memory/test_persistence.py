"""Knowledge files: round trips, atomic writes, and clear errors for bad files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.memory.persistence import (
    Knowledge,
    load_knowledge,
    parse_knowledge,
    save_knowledge,
)
from rosie_cli.session import Session, SessionConfig


@pytest.fixture(scope="module")
def taught() -> Knowledge:
    session = Session(SessionConfig())
    session.say("Move the fork onto the table.")
    session.say("The only goal is that the fork is on the table.")
    knowledge = session.knowledge()
    session.close()
    return knowledge


def test_round_trip_is_identical(taught: Knowledge, tmp_path: Path) -> None:
    path = tmp_path / "k.json"
    save_knowledge(taught, path)
    again = load_knowledge(path)
    assert again.to_json() == taught.to_json()
    assert "move1" in again.tasks and len(again.rules) == len(taught.rules)
    assert [p.name for p in tmp_path.iterdir()] == ["k.json"]  # no temporary left behind


def test_file_is_sorted_and_deterministic(taught: Knowledge) -> None:
    data = json.loads(taught.to_json())
    names = [r["name"] for r in data["rules"]]
    assert names == sorted(names)
    assert taught.to_json() == Knowledge(taught.tasks, list(reversed(taught.rules)),
                                         taught.agent).to_json()


@pytest.mark.parametrize(("text", "message"), [
    ('{"format": "rosie-cli-knowledge", "version": 1, "tasks": [', "truncated"),
    ("not json at all", "not valid JSON"),
    ('{"format": "something-else", "version": 1}', "not a rosie_cli knowledge file"),
    ('{"format": "rosie-cli-knowledge", "version": 99, "tasks": [], "rules": []}', "newer"),
    ('{"format": "rosie-cli-knowledge", "version": 1, "tasks": [{}], "rules": []}',
     r"tasks\[0\]: the field 'handle' is missing"),
])
def test_bad_files_are_clear_errors(text: str, message: str) -> None:
    with pytest.raises(KnowledgeFileError, match=message):
        parse_knowledge(text, "k.json")


def test_missing_file_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(KnowledgeFileError, match="no such knowledge file"):
        load_knowledge(tmp_path / "absent.json")


def test_a_corrupt_file_is_not_overwritten_by_a_session(tmp_path: Path) -> None:
    path = tmp_path / "k.json"
    path.write_text("{ corrupt", encoding="utf-8")
    with pytest.raises(KnowledgeFileError):
        Session(SessionConfig(knowledge=path))
    assert path.read_text(encoding="utf-8") == "{ corrupt"
