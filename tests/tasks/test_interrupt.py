"""Interrupting a learned task to insert steps (ch. 9.4.5, Table 9.7, Fig. 9.6): "Interrupt
check." makes the agent stop at the task's next decision point and ask for the next goal or
subtask; what it is told goes directly after the current node, until "Continue check."."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid, Event, TaskStarted
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.branches import decision_of
from rosie_cli.tasks.tcn import NodeKind, TaskConceptNetwork
from tests.events import said

ANNEX = str(Path(__file__).parent.parent / "worlds" / "annex.world")
NEXT_GOAL = "What is the next goal or subtask of check?"


@pytest.fixture
def office() -> Iterator[Session]:
    made = Session(SessionConfig(world="office"))
    yield made
    made.close()


def started(events: list[Event]) -> list[str]:
    return [e.label for e in events if isinstance(e, TaskStarted) and e.depth == 1]


def run(session: Session, lines: list[str]) -> list[Event]:
    events: list[Event] = []
    for line in lines:
        events += session.say(line)
    return events


def edges(tcn: TaskConceptNetwork) -> set[tuple[str, str, str]]:
    """The goal graph's ``next`` edges, each with its condition ("" for none)."""
    return {(u, v, " and ".join(d.get("condition") or ()))
            for u, v, d in tcn.graph.edges(data=True) if d.get("kind") == "next"}


def steps(tcn: TaskConceptNetwork) -> dict[str, str]:
    """What each goal node does: the task of its step (a join node does nothing)."""
    return {goal: tcn.subtask(tcn.steps(goal)[0]).task for goal in tcn.nodes_of(NodeKind.GOAL)
            if tcn.steps(goal)}


def rules_follow_graph(session: Session, tcn: TaskConceptNetwork) -> bool:
    """Every select-next-goal rule of the task is an edge of its goal graph."""
    pairs = {(tcn.goal_handle(u), tcn.goal_handle(v)) for u, v, _ in edges(tcn)}
    chosen = [(r.goal, r.next_goal) for r in session.agent.rules.of_kind(
        RuleKind.SELECT_NEXT_GOAL) if r.task == tcn.handle]
    return all(pair in pairs for pair in chosen)


def teach_check(session: Session) -> None:
    """The steps common to every room, taught checking the main office."""
    run(session, ["Check the main office.", "Yes.", "Go to the main office.", "Scan.",
                  "You are done."])


KITCHEN = ["Interrupt check.", "Check the kitchen.",
           "If you are in the kitchen, then open the fridge.",
           "If you are in the kitchen, then close the fridge.", "Continue check."]
COPY_ROOM = ["Interrupt check.", "Check the copy room.",
             "If you are in the copy room, then pick up the stapler.",
             "Put the stapler on the table.", "Continue check."]


def test_the_plain_task(office: Session) -> None:
    teach_check(office)
    check = office.tcn("check")
    assert edges(check) == {("start", "goal1", ""), ("goal1", "goal2", ""),
                            ("goal2", "terminal", "")}
    assert steps(check) == {"goal1": "go-to-location1", "goal2": "scan1"}


def test_a_standing_interrupt_stops_after_the_first_goal(office: Session) -> None:
    teach_check(office)
    assert said(office.say("Interrupt check.")) == ["Okay."]
    events = office.say("Check the kitchen.")
    assert started(events) == ["go-to-location1(to1(kitchen))"]
    assert said(events)[-1] == NEXT_GOAL


def test_conditional_steps_are_inserted_after_the_current_node(office: Session) -> None:
    teach_check(office)
    events = run(office, KITCHEN[:3])
    assert started(events)[-1] == "open1(fridge)"
    assert said(events)[-1] == NEXT_GOAL  # it asks again after doing it
    events = run(office, KITCHEN[3:])
    assert started(events) == ["close1(fridge)", "scan1()"]
    check = office.tcn("check")
    kitchen = "current($3)"
    assert check.slot("$3").default == ("kitchen",)  # that room, not the room checked
    assert edges(check) == {("start", "goal1", ""), ("goal1", "goal2", ""),
                            ("goal1", "goal3", kitchen), ("goal3", "goal2", ""),
                            ("goal3", "goal4", kitchen), ("goal4", "goal2", ""),
                            ("goal2", "terminal", "")}
    assert steps(check)["goal3"] == "open1" and steps(check)["goal4"] == "close1"


def test_each_room_gets_its_steps_with_no_questions(office: Session) -> None:
    teach_check(office)
    run(office, KITCHEN)
    run(office, COPY_ROOM)
    check = office.tcn("check")
    copy_room = "current($5)"
    assert check.slot("$5").default == ("name:copy room",)
    # after goal1 came a choice (the kitchen's branch or on): the copy room's branch rejoins
    # at a join node that makes that choice after it
    assert {e for e in edges(check) if "goal5" in e or "goal6" in e or "goal7" in e} == {
        ("goal1", "goal5", copy_room), ("goal1", "goal6", ""), ("goal5", "goal7", ""),
        ("goal7", "goal6", ""), ("goal6", "goal2", ""), ("goal6", "goal3", "current($3)")}
    assert decision_of(check, "goal6") == "goal1" and "goal6" not in steps(check)
    assert steps(check)["goal5"] == "pick-up1" and steps(check)["goal7"] == "put-down1"
    kitchen = office.say("Check the kitchen.")
    copy = office.say("Check the copy room.")
    main = office.say("Check the main office.")
    for events in (kitchen, copy, main):
        assert not [e for e in events if isinstance(e, AgentSaid) and e.question]
    # the branches for being in the kitchen: it looks around the kitchen before it takes them
    assert started(kitchen) == ["go-to-location1(to1(kitchen))", "scan1()", "open1(fridge)",
                                "close1(fridge)", "scan1()"]
    assert "pick-up1(black stapler)" in started(copy)
    assert "put-down1(black stapler, on1(table))" in started(copy)
    assert "open1(fridge)" not in started(copy)
    assert started(main) == ["go-to-location1(to1(main office))", "scan1()"]
    assert rules_follow_graph(office, check)


def test_continue_resumes_the_graph_and_the_interrupt_ends(office: Session) -> None:
    teach_check(office)
    run(office, KITCHEN)
    events = office.say("Check the copy room.")
    assert not [e for e in events if isinstance(e, AgentSaid) and e.question]


# ---- while the agent waits for the instructor, in a world of our own ----------------------
@pytest.fixture
def annex() -> Iterator[Session]:
    made = Session(SessionConfig(world=ANNEX))
    run(made, ["Tidy the lab.", "Go to the lab.", 'Ask "Is it tidy?"', "Yes.", "Scan.",
               "You are done."])
    yield made
    made.close()


def test_interrupt_while_a_question_waits(annex: Session) -> None:
    tidy = annex.tcn("tidy")
    run(annex, ["Tidy the study.", "Yes."])  # uninterrupted: its rules are compiled
    assert ("goal2", "goal3", "") in edges(tidy)
    annex.say("Tidy the kitchen.")
    assert annex.waiting  # the person's answer
    assert said(annex.say("Interrupt tidy.")) == ["Okay."]
    assert annex.waiting  # the question stays asked
    assert said(annex.say("No."))[-1] == "What is the next goal or subtask of tidy?"
    events = run(annex, ["Turn left.", "Resume tidy."])
    assert started(events) == ["turn1(left)", "scan1()"]
    assert edges(tidy) == {("start", "goal1", ""), ("goal1", "goal2", ""),
                           ("goal2", "goal4", ""), ("goal4", "goal3", ""),
                           ("goal3", "terminal", "")}
    assert rules_follow_graph(annex, tidy)  # the rule from goal2 to goal3 went
    events = run(annex, ["Tidy the lab.", "Yes."])
    assert started(events)[-2:] == ["turn1(left)", "scan1()"]  # without a condition: always


# ---- misuse ----------------------------------------------------------------------------------
@pytest.mark.parametrize(("line", "words"), [
    ("Continue check.", "nothing to continue"),
    ("Interrupt scan.", "without being taught"),
    ("Interrupt pick up.", "without being taught"),
    ("Interrupt discard.", "teach me first"),
])
def test_misuse_when_idle(office: Session, line: str, words: str) -> None:
    teach_check(office)
    with pytest.raises(DialogueError) as error:
        office.say(line)
    assert words in error.value.message and error.value.examples
    events = run(office, KITCHEN[:2])  # nothing lost: it goes on as before
    assert said(events)[-1] == NEXT_GOAL


def test_a_task_still_to_come_is_interrupted_the_next_time_it_runs(office: Session) -> None:
    """Said while the agent is busy with another task (ch. 10.2.4: inspect, while guard is
    taught): the question stays asked, and the task stops when it runs next."""
    teach_check(office)
    run(office, ["Tidy the main office.", "Scan.", "You are done."])
    run(office, KITCHEN[:2])
    assert office.waiting
    assert said(office.say("Interrupt tidy.")) == ["Okay."]
    assert office.waiting  # the question stays asked
    assert started(office.say("Continue check.")) == ["scan1()"]
    if office.waiting:
        office.say("You are done.")
    events = office.say("Tidy the main office.")
    assert office.waiting and said(events)[-1] == "What is the next goal or subtask of tidy?"


@pytest.mark.parametrize(("line", "words"), [
    ("You are done.", "Continue check"),
    ("The only goal is that the fridge is open.", "only"),
])
def test_what_cannot_be_inserted(office: Session, line: str, words: str) -> None:
    teach_check(office)
    run(office, KITCHEN[:2])
    with pytest.raises(DialogueError) as error:
        office.say(line)
    assert words in error.value.message
    assert office.waiting
    events = office.say("Continue check.")
    assert started(events) == ["scan1()"]
    assert edges(office.tcn("check")) == {("start", "goal1", ""), ("goal1", "goal2", ""),
                                          ("goal2", "terminal", "")}
