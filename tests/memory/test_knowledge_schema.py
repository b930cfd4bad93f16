"""Knowledge files are checked whole against their schema: every bad field is a
KnowledgeFileError naming the file and the field's path; nothing else ever escapes.

The defects of issue 9 (each failed before the schema): deep nesting, a task without a graph
or with a string graph, a rule that is a string, versions 0, -1 and true, an unknown agent, a
missing version. The hypothesis test mutates a real taught knowledge file (drops keys,
changes types, removes and repeats list items) and installs what loads into a real session.
"""

from __future__ import annotations

import copy
import json
import tempfile
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.faces.dump import diff, dump_text
from rosie_cli.memory.persistence import VERSION, Knowledge, load_knowledge, parse_knowledge
from rosie_cli.memory.semantic import Edge
from rosie_cli.session import Session, SessionConfig
from tests.conftest import TRANSCRIPTS

_TAUGHT: list[Knowledge] = []


def taught() -> Knowledge:
    """Move taught once (one task, its rules), with an edge and a verb: every section."""
    if not _TAUGHT:
        session = Session(SessionConfig())
        session.say("Move the fork onto the table.")
        session.say("The only goal is that the fork is on the table.")
        known = session.knowledge()
        session.close()
        _TAUGHT.append(Knowledge(known.tasks, known.rules, known.agent,
                                 [Edge("name:alice", "preferred drink", "category:soda")],
                                 {"guide": "guide"}))
    return _TAUGHT[0]


def valid() -> dict[str, Any]:
    return json.loads(taught().to_json())


def bad(data: object) -> KnowledgeFileError:
    with pytest.raises(KnowledgeFileError) as caught:
        parse_knowledge(json.dumps(data), "k.json")
    assert caught.value.path == "k.json"
    return caught.value


def test_the_taught_file_is_valid_and_round_trips() -> None:
    text = taught().to_json()
    assert parse_knowledge(text, "k.json").to_json() == text


def test_deep_nesting_is_refused_without_recursing() -> None:
    with pytest.raises(KnowledgeFileError, match="nest more than 32 deep"):
        parse_knowledge("[" * 100_000, "k.json")


def test_a_string_with_brackets_is_not_nesting() -> None:
    data = valid()
    data["edges"][0][2] = "{[" * 500 + '\\"[' * 50
    assert parse_knowledge(json.dumps(data), "k.json").edges[0].tail == data["edges"][0][2]


@pytest.mark.parametrize(("change", "message"), [
    (lambda d: d["tasks"][0].pop("graph"), "tasks[0]: the field 'graph' is missing"),
    (lambda d: d["tasks"][0].update(graph="a graph"),
     "tasks[0].graph: expected a table, got a string"),
    (lambda d: d["rules"].__setitem__(2, "a rule"), "rules[2]: expected a table, got a string"),
    (lambda d: d["rules"][1].update(kind="bogus"),
     "rules[1].kind: expected one of goal-elaboration, select-next-goal, subtask-proposal, "
     "policy, task-proposal, action-model, opportunistic, got 'bogus'"),
    (lambda d: d["rules"][0]["condition"]["positive"].append([]),
     "rules[0].condition.positive[", ),
    (lambda d: d["tasks"][0]["graph"]["nodes"][1].update(slot_type=7),
     "tasks[0].graph.nodes[1].slot_type: expected one of object, relation, got a whole number"),
    (lambda d: d["tasks"][0]["graph"]["edges"][0].update(target="nowhere"),
     "tasks[0].graph.edges[0].target: there is no node 'nowhere'"),
    (lambda d: d["tasks"][0]["graph"]["nodes"].pop(0), "there is no task node"),
    (lambda d: d["tasks"].append(d["tasks"][0]), "tasks[1].handle: 'move1' is given twice"),
    (lambda d: d["rules"].append(d["rules"][0]), "is given twice (first at rules[0])"),
    (lambda d: d.update(agent="bogus"), "agent: expected one of normal, strict, "),
    (lambda d: d.update(verbs={"": "x"}), "verbs: expected one lowercase word, got ''"),
    (lambda d: d.update(edges=[["a", "b"]]), "edges[0]: expected an edge"),
    (lambda d: d.update(extra=1), "extra: a field this version does not know"),
])
def test_bad_fields_are_named_by_their_path(change: Any, message: str) -> None:
    data = valid()
    change(data)
    assert message in bad(data).message


def test_the_located_message_names_the_file_and_the_field() -> None:
    data = valid()
    data["tasks"][0]["graph"] = "a graph"
    assert bad(data).located() == "k.json: tasks[0].graph: expected a table, got a string"


def test_the_whole_file_is_checked_not_only_its_start() -> None:
    data = valid()
    data["rules"][-1]["effects"] = [{"add": [["on", 3]], "delete": []}]
    last = len(data["rules"]) - 1
    assert bad(data).message.startswith(f"rules[{last}].effects[0].add[0]: expected a fact")


@pytest.mark.parametrize(("version", "message"), [
    (0, "version: format versions start at 1, not 0"),
    (-1, "version: format versions start at 1, not -1"),
    (True, "version: expected a whole number, got true"),
    ("3", "version: expected a whole number, got a string"),
    (2.5, "version: expected a whole number, got a number"),
    (VERSION + 4, f"made by a newer rosie_cli (format version {VERSION + 4}); this one reads "
     f"versions 1 to {VERSION}"),
])
def test_versions_are_whole_numbers_from_one(version: object, message: str) -> None:
    data = valid()
    data["version"] = version
    assert bad(data).message == message


def test_a_missing_version_is_not_called_newer() -> None:
    data = valid()
    del data["version"]
    message = bad(data).message
    assert "not a rosie_cli knowledge file" in message and "no format version" in message
    assert "newer" not in message


def test_older_versions_without_verbs_still_load() -> None:
    data = valid()
    data["version"] = 2
    del data["verbs"]
    assert parse_knowledge(json.dumps(data), "k.json").verbs == {}


def test_a_huge_integer_is_a_clear_error() -> None:
    with pytest.raises(KnowledgeFileError, match="not valid JSON"):
        parse_knowledge('{"version": 1' + "0" * 5000 + "}", "k.json")


# ---- mutation: whatever a file holds, the error is a KnowledgeFileError ------------------
ODD_VALUES = [None, True, 0, -1, 2.5, "", "x", [], {}, [["x"]], {"x": 1}]


def mutate(data: Any, draw: Any) -> Any:
    """One mutation at a random place: drop a key or item, change a value's type, repeat an
    item."""
    parent: Any = None
    key: Any = None
    node = data
    while isinstance(node, (dict, list)) and node and draw(st.integers(0, 3)) > 0:
        keys = sorted(node) if isinstance(node, dict) else list(range(len(node)))
        parent, key = node, draw(st.sampled_from(keys))
        node = node[key]
    if parent is None:
        return draw(st.sampled_from(ODD_VALUES)) if draw(st.booleans()) else data
    action = draw(st.sampled_from(["drop", "retype", "repeat"]))
    if action == "drop":
        del parent[key]
    elif action == "retype":
        parent[key] = copy.deepcopy(draw(st.sampled_from(ODD_VALUES)))
    elif isinstance(parent, list):
        parent.append(copy.deepcopy(parent[key]))
    return data


@settings(max_examples=120, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_mutated_files_load_or_fail_with_a_knowledge_file_error(data: st.DataObject) -> None:
    mutated = valid()
    for _ in range(data.draw(st.integers(1, 3))):
        mutated = mutate(mutated, data.draw)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "k.json"
        path.write_text(json.dumps(mutated), encoding="utf-8")
        try:
            knowledge = load_knowledge(path)
        except KnowledgeFileError as error:
            assert error.message and error.path == str(path)
            return
        dump_text(knowledge)
        diff(taught(), knowledge)
        assert parse_knowledge(knowledge.to_json()).to_json() == knowledge.to_json()
        session = Session(SessionConfig(knowledge=path))
        session.close()


def test_a_version_3_file_keeps_its_messages_sentences() -> None:
    """Before version 4 a message's sentence was ``sentence(m, "...")``; it is read as
    ``says`` (the name the noun "sentence" no longer clashes with), and only then."""
    from rosie_cli.faces.script import ScriptRunner, read_script

    session = Session(SessionConfig(world="office"))
    try:
        ScriptRunner(session).run(read_script(TRANSCRIPTS / "office" / "serve.script"))
        current = session.knowledge()
    finally:
        session.close()
    text = current.to_json()
    assert '"says"' in text
    old = json.loads(text.replace('"says"', '"sentence"'))
    old["version"] = 3
    assert parse_knowledge(json.dumps(old), "k.json").to_json() == text
    old["version"] = VERSION  # a version 4 file means what it says
    assert '"sentence"' in parse_knowledge(json.dumps(old), "k.json").to_json()
