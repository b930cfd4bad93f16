"""Loops in the goal graph (ch. 9.5.1-9.5.2, 9.7): repeat blocks taught as steps of a procedural
task; the repeat and exit nodes, the conditions on their edges; each round grounds its steps
again; every loop is bounded."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace

import pytest

from rosie_cli.errors import DialogueError, InputError
from rosie_cli.events import Event
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks import loops
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.tcn import TaskConceptNetwork
from tests.events import said, started

MOVE = ("Move the fork onto the table.", "The only goal is that the fork is on the table.")


def questions(events: list[Event]) -> int:
    return sum(1 for t in said(events) if t.startswith("What"))


def repeats(tcn: TaskConceptNetwork) -> list[str]:
    return [n for n in tcn.graph.nodes if loops.role(tcn, n) is loops.LoopRole.REPEAT]


def edge(tcn: TaskConceptNetwork, u: str, v: str) -> object:
    return tcn.graph.edges[u, v].get("condition")


@pytest.fixture
def kitchen() -> Iterator[Session]:
    made = Session(SessionConfig())
    yield made
    made.close()


@pytest.fixture
def mk() -> Iterator[Session]:
    """The move-variations kitchen (Fig. 9.9), move taught in its plain form."""
    made = Session(SessionConfig(world="modifiers-kitchen"))
    for line in MOVE:
        made.say(line)
    yield made
    made.close()


def teach(session: Session, *lines: str) -> list[Event]:
    events: list[Event] = []
    for line in lines:
        events += session.say(line)
    return events


def test_a_count_loop_is_a_repeat_and_an_exit_node(kitchen: Session) -> None:
    events = teach(kitchen, "Squaredance.", "Yes.", "Repeat the following tasks four times.",
                   "Drive forward 1 meter.", "Turn left.", "Repeat.")
    assert started(events).count("drive1(1 meter)") == 4
    tcn = kitchen.tcn("squaredance")
    (r,) = repeats(tcn)
    x = loops.exit_of(tcn, r)
    assert edge(tcn, r, x) == [f"^loop({r},4)"]
    body = loops.body(tcn, r)
    assert len(body) == 2 and (body[-1], r) in tcn.graph.edges
    assert not loops.is_open(tcn, r)
    teach(kitchen, "You are done.")
    again = kitchen.say("Squaredance.")
    assert questions(again) == 0 and started(again).count("turn1(left)") == 4


def test_a_while_loop_clears_the_plates_and_is_learned(mk: Session) -> None:
    mk.experiment("place plate1 on table1")
    mk.experiment("place plate2 on table1")
    events = teach(mk, "Clear the table.",
                   "Repeat the following tasks while a plate is on the table.",
                   "Move a plate from the table into the sink.", "Repeat.", "You are done.")
    moved = [label for label in started(events) if label.startswith("move1")]
    assert moved == ["move1(blue plate, in1(sink))", "move1(white plate, in1(sink))"]
    tcn = mk.tcn("clear")
    (r,) = repeats(tcn)
    (first,) = loops.body(tcn, r)
    assert edge(tcn, r, first) == ["on($2,$1)"] and edge(tcn, r, loops.exit_of(tcn, r)) is None
    assert tcn.graph.nodes[first]["where"] == ["on($2,$1)"]
    assert "from" not in {a.role for _, op in mk.tcn("move").subtasks() for a in op.args}
    mk.experiment("place plate1 on counter1")
    mk.experiment("place plate2 on counter1")
    mk.say("Scan.")
    again = mk.say("Clear the counter.")
    assert questions(again) == 0
    assert sum(1 for label in started(again) if label.startswith("move1")) == 2


def test_each_round_grounds_its_step_again(mk: Session) -> None:
    events = teach(mk, "Test7.", "Yes.", "Repeat the following task two times.",
                   "Move a condiment onto the counter.", "Repeat.")
    moved = [label for label in started(events) if label.startswith("move1")]
    assert len(moved) == 2 and len(set(moved)) == 2  # the ketchup and the mustard


def test_an_until_loop_with_a_clear_table_moves_everything_off(mk: Session) -> None:
    events = teach(mk, "Test9.", "Yes.", "Repeat the following task until the table is clear.",
                   "Move an object from the table onto the counter.", "Repeat.")
    tcn = mk.tcn("test9")
    (r,) = repeats(tcn)
    (exit_condition,) = edge(tcn, r, loops.exit_of(tcn, r))  # type: ignore[misc]
    assert exit_condition.startswith("not on(?any,")
    moved = [label for label in started(events) if label.startswith("move1")]
    assert len(moved) == len(set(moved)) >= 2
    assert said(events)[-1].startswith("What is the next goal or subtask of")


def test_an_until_loop_on_a_relation(mk: Session) -> None:
    events = teach(mk, "Test10.", "Yes.",
                   "Repeat the following task until the mug is in the sink.",
                   "Move the mug into the sink.", "Repeat.")
    assert started(events).count("move1(green mug, in1(sink))") == 1


def test_a_loop_in_a_loop(kitchen: Session) -> None:
    events = teach(kitchen, "Dance.", "Yes.", "Repeat the following tasks twice.",
                   "Drive forward 1 meter.", "Repeat the following task three times.",
                   "Turn left.", "Repeat.", "Repeat.", "You are done.")
    assert started(events).count("drive1(1 meter)") == 2
    assert started(events).count("turn1(left)") == 6
    tcn = kitchen.tcn("dance")
    outer, inner = repeats(tcn)
    assert loops.exit_of(tcn, inner) in loops.body(tcn, outer)
    assert edge(tcn, loops.exit_of(tcn, inner), outer) is None
    again = kitchen.say("Dance.")
    assert questions(again) == 0 and started(again).count("turn1(left)") == 6


def test_repeat_with_no_loop_open_is_refused(kitchen: Session) -> None:
    teach(kitchen, "Squaredance.", "Yes.")
    with pytest.raises(DialogueError, match="no loop to repeat"):
        kitchen.say("Repeat.")
    teach(kitchen, "Repeat the following tasks twice.")
    with pytest.raises(DialogueError, match="no steps yet"):
        kitchen.say("Repeat.")
    teach(kitchen, "Turn left.", "Repeat.")  # nothing was lost
    assert kitchen.waiting


def test_a_loop_while_idle_is_refused(kitchen: Session) -> None:
    with pytest.raises(DialogueError, match="only learn a loop as a step"):
        kitchen.say("Repeat the following tasks twice.")


def test_zero_times_is_refused(kitchen: Session) -> None:
    teach(kitchen, "Squaredance.", "Yes.")
    with pytest.raises(InputError, match="from 1 to 100 times"):
        kitchen.say("Repeat the following tasks 0 times.")
    assert kitchen.waiting


def test_a_while_condition_about_nothing_known_is_refused(mk: Session) -> None:
    teach(mk, "Test8.", "Yes.")
    with pytest.raises(DialogueError, match="things I know of"):
        mk.say("Repeat the following tasks while a stapler is on the table.")
    assert not repeats(mk.tcn("test8"))


def test_a_loop_that_never_exits_stops_at_its_limit() -> None:
    config = SessionConfig(agent=replace(AgentConfig(), max_loop_rounds=5))
    session = Session(config)
    events = teach(session, "Twirl.", "Yes.",
                   "Repeat the following task until the mug is in the sink.",
                   "Turn left.", "Repeat.")
    assert said(events)[-1] == \
        "I gave up on twirl: the loop of twirl did not exit after 5 rounds (max_loop_rounds)."
    assert started(events).count("turn1(left)") == 5
    tcn = session.tcn("twirl")
    assert repeats(tcn) and not session.waiting  # the task is still known
    session.say("Scan.")  # the session goes on
    session.close()


def test_a_loop_is_saved_and_loaded(tmp_path: object, kitchen: Session) -> None:
    from pathlib import Path

    from rosie_cli.errors import KnowledgeFileError
    from rosie_cli.memory.persistence import load_knowledge
    assert isinstance(tmp_path, Path)
    path = tmp_path / "k.json"
    teach(kitchen, "Squaredance.", "Yes.", "Repeat the following tasks twice.", "Turn left.",
          "Repeat.", "You are done.")
    kitchen.save(path)
    loaded = Session(SessionConfig(knowledge=path))
    again = loaded.say("Squaredance.")
    assert questions(again) == 0 and started(again).count("turn1(left)") == 2
    loaded.close()
    text = path.read_text().replace('"loop_kind": "count"', '"loop_kind": "sometimes"')
    path.write_text(text)
    with pytest.raises(KnowledgeFileError, match="loop_kind"):
        load_knowledge(path)
