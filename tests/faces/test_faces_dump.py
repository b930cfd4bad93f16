"""faces/dump.py: a goal graph in words (rosie dump --format text, :tcn) and rosie diff of
goal graphs: every node kind, mode and flag, every edge with its condition."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from goal_graphs import MOVE_PROCEDURE, SERVE_TEACHING, STORE, every_kind, teach

from rosie_cli.faces.cli import main
from rosie_cli.faces.dump import diff, dump_text, goal_words, tcn_text
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.persistence import Knowledge, load_knowledge
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import START, GoalMode, TaskConceptNetwork


def test_every_node_kind_and_edge_in_words() -> None:
    assert tcn_text(every_kind()) == [
        "task guide1 (guide)",
        "  slot $1: object (arg1)",
        "  slot $2: object (implicit, default drawer)",
        "  slot $3: object (implicit, default answer)",
        "  start",
        "  start -> goal1",
        "  goal1  achieve: in($1, $2) and closed($2)",
        "  goal1 -> goal2 if answered($3)",
        "  goal1 -> goal3 if not answered($3)",
        "  goal2  maintain: closed($1)",
        "  goal2 -> goal4",
        "  goal3  execute subtask1: pick-up1($1)",
        "  goal3 -> goal4",
        "  goal4  all of, any order: open1($1), press1($2)",
        "  goal4 -> goal5",
        "  goal5  avoid: no ?any with on(every object, $2)",
        "  goal5 -> goal1 if not done($1)",
        "  goal5 -> terminal if done($1)",
        "  goal6  execute in order: say1($3), then go-to1($2)",
        "  terminal",
        "  subtask1: pick-up1($1)  (of goal3)",
        "  subtask2: open1($1)  (of goal4)",
        "  subtask3: press1($2)  (of goal4)",
        "  subtask4: say1($3)  (of goal6)",
        "  subtask5: go-to1($2) if not imagined($2)  (of goal6)",
    ]


def test_avoid_joins_its_predicates_with_or_and_an_empty_list_says_so() -> None:
    tcn = TaskConceptNetwork("clear1", "clear")
    avoid = tcn.add_goal(START, (Fact("on", ("$1", "table")), Fact("in", ("$1", "sink"))),
                         mode=GoalMode.AVOID)
    todo = tcn.add_goal(avoid, composite=True)
    empty = tcn.add_goal(todo)
    assert goal_words(tcn, avoid) == "avoid: no ?any with on($1, table) and in($1, sink)"
    assert goal_words(tcn, todo) == "all of, any order: nothing yet"
    assert goal_words(tcn, empty) == "execute: nothing yet"


def test_an_innate_procedure_and_conditions_of_innate_edges(session: Session) -> None:
    assert "  goal1  execute: its built-in procedure" in tcn_text(session.tcn("drive"))
    put_down = tcn_text(session.tcn("put-down"))
    assert "  start -> goal1 if ^arg2(?r,?d)" in put_down
    assert "  start -> goal2 if not ^arg2(?r,?d)" in put_down


def test_taught_goals_and_procedures(session: Session) -> None:
    teach(session, STORE)
    teach(session, MOVE_PROCEDURE)
    store = tcn_text(session.tcn("store"))
    assert "  goal1  achieve: in($1, $2) and closed($2)" in store
    assert store.index("  goal1 -> terminal") < store.index("  terminal")
    move = tcn_text(session.tcn("move"))
    assert move[move.index("  start"):move.index("  terminal") + 1] == [
        "  start", "  start -> goal1",
        "  goal1  execute subtask1: pick-up1($1)", "  goal1 -> goal2",
        "  goal2  execute subtask2: put-down1($1, $2($3))", "  goal2 -> terminal",
        "  terminal"]


def test_a_taught_edge_condition_and_subtask_condition() -> None:
    office = Session(SessionConfig(world="office"))
    try:
        teach(office, SERVE_TEACHING)
        serve = tcn_text(office.tcn("serve"))
    finally:
        office.close()
    assert "  start -> goal1 if person($1)" in serve
    assert "  goal1  achieve: holding($1, $2)" in serve
    assert "  goal2  execute subtask4: remember1($2, preferred drink, $1, permanently)" \
        in serve
    assert "  subtask3: remember1($3, $2) if yes($4)  (of goal1)" in serve


def test_a_task_waiting_for_its_first_goal(session: Session) -> None:
    session.say("Move the fork onto the table.")
    lines = tcn_text(session.tcn("move"))
    assert lines[-2:] == ["  start", "  no goals yet"]


def test_the_dump_is_the_same_after_saving_and_loading(session: Session,
                                                       tmp_path: Path) -> None:
    teach(session, STORE)
    teach(session, MOVE_PROCEDURE)
    path = session.save(tmp_path / "k.json")
    assert dump_text(load_knowledge(path)) == dump_text(session.knowledge())
    assert dump_text(session.knowledge()) == dump_text(session.knowledge())


def _with_goal(knowledge: Knowledge, handle: str, goal: str, **changes: object) -> Knowledge:
    data = json.loads(json.dumps(knowledge.tasks))
    node = next(n for n in data[handle]["graph"]["nodes"] if n["id"] == goal)
    node.update(changes)
    return Knowledge(data, knowledge.rules, knowledge.agent, knowledge.edges, knowledge.verbs)


@pytest.mark.parametrize(("changes", "now"), [
    ({"mode": "maintain"}, "maintain: in($1, $2) and closed($2)"),
    ({"mode": "avoid"}, "avoid: no ?any with in($1, $2) and closed($2)"),
])
def test_diff_reports_a_goal_whose_mode_changed(session: Session, changes: dict[str, object],
                                                now: str) -> None:
    teach(session, STORE)
    before = session.knowledge()
    after = _with_goal(before, "store1", "goal1", **changes)
    assert diff(before, after) == [
        f"~ task store1: goal goal1 changed: achieve: in($1, $2) and closed($2) -> {now}"]
    assert diff(after, before)[0].endswith(f"{now} -> achieve: in($1, $2) and closed($2)")


def test_diff_reports_a_to_do_list_and_a_changed_condition(session: Session) -> None:
    teach(session, MOVE_PROCEDURE)
    before = session.knowledge()
    after = _with_goal(before, "move1", "goal1", composite=True)
    edges = after.tasks["move1"]["graph"]["edges"]
    next(e for e in edges if e["source"] == "start")["condition"] = ["visible($1)"]
    assert diff(before, after) == [
        "~ task move1: goal goal1 changed: execute subtask1: pick-up1($1) -> "
        "all of, any order: pick-up1($1)",
        "+ task move1: next start -> goal1 if visible($1)",
        "- task move1: next start -> goal1",
    ]


def test_rosie_dump_graph(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump", "--graph", "put-down"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("put-down1  goal graph of the innate task 'put-down'")
    assert "if not ^arg2(?r,?d)" in out and "║ terminal ║" in out
    assert main(["dump", "--graph", "blorp"]) == 2
    err = capsys.readouterr().err
    assert "I know no task called 'blorp'." in err and "put-down" in err
