"""For-each loops (ch. 9.5.3, 9.7: "beyond the scope of this work"): "For each plate on the
table, move it into the sink." as a taught step, its block form, and as a command. The things
that fit the description when the loop begins are fixed and each done once, by handle; the
learned task runs again over other things with no question."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest

from rosie_cli.errors import DialogueError, KnowledgeFileError, UnknownWordError
from rosie_cli.events import Event
from rosie_cli.faces.dump import dump_text, loop_clause
from rosie_cli.memory.persistence import load_knowledge
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks import loops
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.tcn import TaskConceptNetwork
from tests.events import said, started

MOVE = ("Move the fork onto the table.", "The only goal is that the fork is on the table.")


def moved(events: list[Event]) -> list[str]:
    return [label for label in started(events) if label.startswith("move1")]


def questions(events: list[Event]) -> int:
    return sum(1 for t in said(events) if t.startswith("What"))


def repeats(tcn: TaskConceptNetwork) -> list[str]:
    return [n for n in tcn.graph.nodes if loops.role(tcn, n) is loops.LoopRole.REPEAT]


def teach(session: Session, *lines: str) -> list[Event]:
    events: list[Event] = []
    for line in lines:
        events += session.say(line)
    return events


def make(config: SessionConfig | None = None) -> Session:
    made = Session(config or SessionConfig(world="modifiers-kitchen"))
    teach(made, *MOVE)
    return made


@pytest.fixture
def mk() -> Iterator[Session]:
    """The move-variations kitchen (Fig. 9.9): the ketchup and the mustard on the table, the
    plates in the pantry; move taught in its plain form."""
    made = make()
    yield made
    made.close()


def plates_on_table(session: Session) -> None:
    session.experiment("place plate1 on table1")
    session.experiment("place plate2 on table1")
    session.say("Scan.")


def test_the_step_makes_a_for_each_loop_in_the_graph(mk: Session) -> None:
    plates_on_table(mk)
    teach(mk, "Clear the table.", "For each plate on the table, move it into the sink.")
    tcn = mk.tcn("clear")
    (r,) = repeats(tcn)
    assert loops.kind(tcn, r) is loops.LoopKind.EACH and not loops.is_open(tcn, r)
    x = loops.exit_of(tcn, r)
    assert tcn.graph.edges[r, x]["condition"] == [f"^loop-done({r})"]
    thing, facts = loops.description(tcn, r)
    assert tcn.slot(thing).implicit and tcn.slot(thing).default == ("plate",)
    assert [str(f) for f in facts] == [f"plate({thing})", f"on({thing},$1)"]
    (body,) = loops.body(tcn, r)
    assert tcn.graph.nodes[body]["where"] == [f"^each({r},{thing})"]
    assert (body, r) in tcn.graph.edges
    (_, step), = [(n, op) for n, op in tcn.subtasks()]
    assert step.args[0].value == thing  # "it" is the loop's thing, no new entity
    clause = loop_clause(tcn, r)
    assert clause is not None and clause.text() == f"repeat, for each plate on the table ({thing})"


def test_each_plate_is_moved_once_in_order_and_the_task_runs_again(mk: Session) -> None:
    plates_on_table(mk)
    events = teach(mk, "Clear the table.", "For each plate on the table, move it into the sink.")
    assert moved(events) == ["move1(white plate, in1(sink))", "move1(blue plate, in1(sink))"]
    assert said(events)[-1] == "What is the next goal or subtask of clear?"
    teach(mk, "You are done.")
    mk.experiment("place plate2 on counter1")
    mk.say("Scan.")
    again = mk.say("Clear the counter.")
    assert questions(again) == 0
    assert moved(again) == ["move1(blue plate, in1(sink))"]  # one plate this time


def test_the_plate_and_other_things_of_my_own(mk: Session) -> None:
    """Condiments instead of plates, "the condiment" instead of "it"; run again over more."""
    events = teach(mk, "Stock the counter.", "Yes.",
                   "For every condiment on the table, move the condiment onto the counter.",
                   "You are done.")
    assert moved(events) == ["move1(red ketchup, on1(counter))",
                             "move1(yellow mustard, on1(counter))"]
    mk.experiment("place ketchup1 on table1")
    mk.say("Scan.")
    again = mk.say("Stock the counter.")
    assert questions(again) == 0 and moved(again) == ["move1(red ketchup, on1(counter))"]


def test_the_block_form(mk: Session) -> None:
    events = teach(mk, "Tidy the table.",
                   "For each condiment on the table, do the following tasks.",
                   "Pick it up.", "Put it into the sink.", "End the loop.")
    assert [s for s in started(events) if s.startswith(("pick-up1", "put-down1"))] == [
        "pick-up1(red ketchup)", "put-down1(red ketchup, in1(sink))",
        "pick-up1(yellow mustard)", "put-down1(yellow mustard, in1(sink))"]
    tcn = mk.tcn("tidy")
    (r,) = repeats(tcn)
    assert len(loops.body(tcn, r)) == 2 and not loops.is_open(tcn, r)
    assert said(teach(mk, "You are done."))[-1] == "I'm ready for a new task."


def test_do_the_following_tasks_for_each(mk: Session) -> None:
    plates_on_table(mk)
    events = teach(mk, "Clear the table.", "Do the following tasks for each plate on the table.",
                   "Move the plate into the sink.", "Repeat.", "You are done.")
    assert len(moved(events)) == 2 and len(set(moved(events))) == 2


def test_nothing_fits_the_loop_is_done_at_once(mk: Session) -> None:
    events = teach(mk, "Clear the table.", "For each plate on the table, move it into the sink.")
    assert moved(events) == []
    assert said(events)[-1] == "What is the next goal or subtask of clear?"
    teach(mk, "You are done.")
    again = mk.say("Clear the counter.")  # no plate on the counter either
    assert questions(again) == 0 and moved(again) == []
    assert not mk.agent.memory.state().named("plate") or all(
        not mk.agent.memory.has("imagined", f.args[0])
        for f in mk.agent.memory.state().named("plate"))


def test_an_unknown_word_is_refused_and_nothing_is_lost(mk: Session) -> None:
    teach(mk, "Clear the table.")
    with pytest.raises(UnknownWordError, match="unicorn"):
        mk.say("For each unicorn on the table, move it into the sink.")
    assert mk.waiting and not repeats(mk.tcn("clear"))


def test_a_place_not_known_is_refused(mk: Session) -> None:
    teach(mk, "Clear the table.")
    with pytest.raises(DialogueError, match="I don't know of the desk"):
        mk.say("For each plate on the desk, move it into the sink.")
    assert mk.waiting and not repeats(mk.tcn("clear"))


def test_a_step_not_about_the_thing_is_refused(mk: Session) -> None:
    plates_on_table(mk)
    teach(mk, "Clear the table.")
    with pytest.raises(DialogueError, match='about each plate: say "it" or "the plate"'):
        mk.say("For each plate on the table, move the fork into the sink.")
    tcn = mk.tcn("clear")
    assert mk.waiting and not repeats(tcn) and not list(tcn.slots())[1:]
    events = mk.say("For each plate on the table, move it into the sink.")  # nothing lost
    assert len(moved(events)) == 2


def test_as_a_command_once_for_each_and_no_task_is_learned(mk: Session) -> None:
    known = set(mk.agent.tcns)
    events = mk.say("For each condiment on the table, move it onto the counter.")
    assert moved(events) == ["move1(red ketchup, on1(counter))",
                             "move1(yellow mustard, on1(counter))"]
    assert set(mk.agent.tcns) == known and said(events)[-1] == "I'm ready for a new task."
    none = mk.say("For each condiment on the table, move it onto the counter.")
    assert moved(none) == [] and said(none) == \
        ["I know of no condiment on the table: there is nothing to do."]
    with pytest.raises(DialogueError, match="about each condiment"):
        mk.say("For each condiment on the counter, move the fork onto the table.")
    assert not mk.waiting


def test_a_for_each_loop_is_bounded_by_max_loop_rounds() -> None:
    config = SessionConfig(world="modifiers-kitchen",
                           agent=replace(AgentConfig(), max_loop_rounds=1))
    session = make(config)
    events = teach(session, "Stock the counter.", "Yes.",
                   "For each condiment on the table, move it onto the counter.")
    assert len(moved(events)) == 1
    assert said(events)[-1] == ("I gave up on stock: the loop of stock did not exit after 1 "
                                "rounds (max_loop_rounds).")
    session.close()


def test_a_for_each_loop_is_saved_and_loaded(tmp_path: Path, mk: Session) -> None:
    teach(mk, "Stock the counter.", "Yes.",
          "For each condiment on the table, move it onto the counter.", "You are done.")
    path = tmp_path / "k.json"
    mk.save(path)
    assert "repeat, for each condiment on the table" in dump_text(load_knowledge(path))
    loaded = Session(SessionConfig(world="modifiers-kitchen", knowledge=path))
    again = loaded.say("Stock the table.")  # the condiments are on the table again
    assert questions(again) == 0
    loaded.close()
    text = path.read_text().replace('"thing": "$2"', '"thing": 2')
    path.write_text(text)
    with pytest.raises(KnowledgeFileError, match="thing"):
        load_knowledge(path)
