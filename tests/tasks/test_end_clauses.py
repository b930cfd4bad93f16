"""End clauses (ch. 9.3, Tables 9.2 and 9.3; Test 4 of 9.6): "until 15:45" by the robot's clock,
as a command and as a learned step; an until predicate as the action model of the subtask that
carries it, which lets the agent explain that subtask and learn a policy for it."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import Event, Note, TaskEnded
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import Command
from rosie_cli.grammar.parser import SentenceParser
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.ends import UNTIL_OBJECT, UNTIL_TIME, clause_model, plain
from rosie_cli.tasks.planner.operators import OperatorSpace
from tests.events import said, started


@pytest.fixture
def office() -> Iterator[Session]:
    made = Session(SessionConfig(world="office"))
    yield made
    made.close()


@pytest.mark.parametrize(("sentence", "clock"), [
    ("Scan until 15:45.", "15:45"),
    ("Scan until 8:15 pm.", "20:15"),
    ("Explore till 5:30.", "05:30"),
    ("Scan until 12:05 am.", "00:05"),
])
def test_until_a_time_parses_to_the_24_hour_clock(sentence: str, clock: str) -> None:
    message = SentenceParser(Lexicon.load()).parse(sentence)
    assert isinstance(message, Command)
    assert message.end_clock == clock and message.until is None


def test_follow_until_a_time_ends_when_the_clock_gets_there(office: Session) -> None:
    office.experiment("set-time 15 40")
    events = office.say("Follow Bob until 15:45.")
    assert started(events)[0] == "follow1(bob, until1(15:45))"
    assert "I'll keep it so until 15:45." in said(events)
    assert not any(isinstance(e, TaskEnded) and e.depth == 0 for e in events)
    events = office.experiment("wait 400")
    assert any(isinstance(e, TaskEnded) and e.depth == 0 and not e.failed for e in events)
    assert "I'm ready for a new task." in said(events)


def test_the_next_occurrence_of_the_time(office: Session) -> None:
    """At 8:21, "until 8:20" is tomorrow's 8:20: a scan that ends anyway ends first."""
    office.experiment("set-time 8 21")
    events = office.say("Explore until 8:20.")
    assert started(events)[0] == "explore1(until1(08:20))"
    assert started(events).count("scan1()") > 3  # every waypoint, not one scan


def test_explore_until_a_time_stops_exploring(office: Session) -> None:
    office.experiment("set-time 8 19")
    events = office.say("Explore until 8:20.")
    assert 1 <= started(events).count("scan1()") <= 3
    assert "I finished before 08:20." not in said(events)


def test_a_task_that_ends_before_its_time_says_so(office: Session) -> None:
    events = office.say("Scan until 8:20 pm.")
    assert said(events) == ["I finished before 20:20.", "I'm ready for a new task."]


@pytest.mark.parametrize("sentence", ["Scan until 25:00.", "Scan until 8:60.",
                                      "Follow Bob till 13:15 pm.", "Scan until 0:00 am."])
def test_a_time_out_of_range_is_refused_and_nothing_is_lost(office: Session,
                                                            sentence: str) -> None:
    with pytest.raises(InputError) as caught:
        office.say(sentence)
    assert "is not a time of day" in str(caught.value.message)
    assert caught.value.examples
    assert started(office.say("Scan until 8:20."))[0] == "scan1(until1(08:20))"


def test_until_nothing_is_refused(office: Session) -> None:
    with pytest.raises(InputError):
        office.say("Scan until the nothing is visible.")
    with pytest.raises(InputError):
        office.say("Scan until nothing is visible.")
    assert started(office.say("Scan."))[0] == "scan1()"


def test_a_learned_step_keeps_its_time(office: Session) -> None:
    office.say("Patrol.")
    office.say("Yes.")
    office.say("Scan until 8:20.")
    office.say("You are done.")
    patrol = office.tcn("patrol")
    (op,) = [op for _, op in patrol.subtasks()]
    assert op.arg(UNTIL_TIME) == Arg(UNTIL_TIME, "08:20")
    proposals = [r for r in office.agent.rules.get(RuleKind.SUBTASK_PROPOSAL, patrol.handle)]
    assert any(r.op is not None and r.op.arg(UNTIL_TIME) is not None for r in proposals)
    events = office.say("Patrol.")
    assert "scan1(until1(08:20))" in started(events)
    assert not office.waiting


def test_the_until_model_is_only_about_the_step_that_carries_it() -> None:
    with_clause = Op("press1", (Arg("arg1", "e6"), Arg("until", "e11", "contains"),
                                Arg(UNTIL_OBJECT, "water")))
    found = clause_model(with_clause)
    assert found is not None
    rule, bindings = found
    assert bindings == {"?until": "e11", "?until-object": "water"}
    assert clause_model(plain(with_clause)) is None
    assert plain(with_clause) == Op("press1", (Arg("arg1", "e6"),))


# ---- Table 9.3: fill, with the until clause for the missing model of the button -----------

TABLE_9_3 = (
    "Fill the green mug with water.",
    "The only goal is that the green mug contains water.",
    "Pick up the green mug.",
    "Put the green mug into the watercooler.",
    "If the green mug is in the watercooler, then press the blue button on the watercooler "
    "until the green mug contains water.",
)


@pytest.fixture
def filled() -> Iterator[tuple[Session, list[Event]]]:
    made = Session(SessionConfig(world="fill-kitchen"))
    events: list[Event] = []
    for line in TABLE_9_3:
        events += made.say(line)
    yield made, events
    made.close()


def test_the_press_is_explained_by_its_until_clause(
        filled: tuple[Session, list[Event]]) -> None:
    session, events = filled
    notes = [e.text for e in events if isinstance(e, Note)]
    assert not any("could not explain" in n or "procedural subgoal" in n for n in notes)
    fill = session.tcn("fill")
    policies = {r.op.task for r in session.agent.rules.get(RuleKind.POLICY, fill.handle,
                                                           fill.goal_handle("goal1"))
                if r.op is not None}
    assert {"pick-up1", "put-down1", "press1"} <= policies
    assert any(f.args[1] == "water" for f in session.agent.memory.state().named("contains"))


def test_the_learned_fill_needs_no_question_for_another_mug(
        filled: tuple[Session, list[Event]]) -> None:
    session, _ = filled
    session.experiment("empty mug1")
    session.experiment("place mug2 on counter1")
    events = session.say("Fill the blue mug with water.")
    assert not session.waiting
    assert "press1(blue button, until1(contains(blue mug, water)))" in started(events)
    assert said(events) == ["I'm ready for a new task."]


def test_a_plain_press_has_no_such_model(filled: tuple[Session, list[Event]]) -> None:
    session, _ = filled
    space = OperatorSpace(session.agent.rules, "fill1", None)
    state = session.agent.memory.state()
    button = next(f.args[0] for f in state.named("pressable"))
    plain_press = space.model(state, Op("press1", (Arg("arg1", button),)))
    assert plain_press is None or not any(f.name == "contains"
                                          for f in plain_press.application.added)


# ---- Test 4 of the move variations (9.6), in the kitchen whose cooler fills by itself ------

TEST_4 = (
    "Move the fork onto the table.",
    "The only goal is that the fork is on the table.",
    "Test4.",
    "Yes.",
    "The only goal is that the green mug contains water.",
    "If the green mug is not in the watercooler, then move the green mug into the watercooler "
    "until the green mug contains water.",
)
MOVE_INTO_COOLER = "move1(green mug, in1(watercooler), until1(contains(green mug, water)))"


def test_test4_learns_a_policy_for_move_and_runs_again_with_no_questions(
        tmp_path: Path) -> None:
    knowledge = tmp_path / "test4.json"
    session = Session(SessionConfig(world="modifiers-kitchen"))
    events: list[Event] = []
    for line in TEST_4:
        events += session.say(line)
    assert MOVE_INTO_COOLER in started(events)
    assert not session.waiting
    test4 = session.tcn("test4")
    assert any(r.op is not None and r.op.task == "move1" for r in session.agent.rules.get(
        RuleKind.POLICY, test4.handle, test4.goal_handle("goal1")))
    assert not any("could not explain" in e.text for e in events if isinstance(e, Note))
    session.save(knowledge)
    session.close()
    again = Session(SessionConfig(world="modifiers-kitchen", knowledge=knowledge))
    events = again.say("Test4.")
    assert MOVE_INTO_COOLER in started(events)
    assert said(events) == ["I'm ready for a new task."]
    assert any(f.args[1] == "water" for f in again.agent.memory.state().named("contains"))
    again.close()


def test_test4_in_one_session_after_the_mug_is_emptied_and_put_back() -> None:
    session = Session(SessionConfig(world="modifiers-kitchen"))
    for line in TEST_4:
        session.say(line)
    session.experiment("empty mug1")
    session.experiment("place mug1 on counter1")
    session.say("Scan.")  # it sees the mug is empty (else it remembers it full)
    events = session.say("Test4.")
    assert MOVE_INTO_COOLER in started(events)
    assert said(events) == ["I'm ready for a new task."]
    session.close()
