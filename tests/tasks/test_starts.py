"""Start clauses (ch. 9.3, Table 9.2): "After thirty seconds, ...", "At 8:15, ..." (also
"3:45 pm"), "When the fridge is open, ...". The task begins then, on the robot's clock; a
task taught without one takes one with no further instruction."""

from __future__ import annotations

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, TaskStarted
from rosie_cli.session import Session, SessionConfig
from tests.events import said


def test_after_a_delay(kitchen: Session) -> None:
    before = kitchen.sim.clock.now_s
    kitchen.say("After thirty seconds, scan.")
    assert kitchen.sim.clock.now_s - before >= 30.0


@pytest.mark.parametrize(("line", "hours"), [("At 8:15, scan.", 8.25),
                                             ("At 3:45 pm, scan.", 15.75)])
def test_at_a_time_of_day(kitchen: Session, line: str, hours: float) -> None:
    kitchen.experiment("set-time 8 0")
    kitchen.say(line)
    assert hours <= kitchen.sim.clock.seconds_of_day() / 3600 < hours + 0.05


def test_when_something_is_seen(kitchen: Session) -> None:
    events = kitchen.say("When the fridge is open, close the fridge.")
    assert said(events) == ["I'll begin when the fridge is open."] and kitchen.waiting
    events = kitchen.experiment("open fridge1")
    assert said(events)[-1] == "I'm ready for a new task."
    assert "closed(fridge1)" in kitchen.sim.facts()


def test_a_taught_task_takes_a_start_clause_with_no_question(kitchen: Session) -> None:
    kitchen.say("Move the mug onto the table.")
    kitchen.say("The only goal is that the mug is on the table.")
    events = kitchen.say("After ten seconds, move the fork onto the table.")
    # the start clause is an argument of the task, shown as until clauses are (ch. 9.3.2)
    assert "move1(gray fork, on1(table), after1(10 seconds))" in [
        e.label for e in events if isinstance(e, TaskStarted)]
    assert said(events) == ["I'm ready for a new task."]


def _steps(session: Session, task: str) -> list[str]:
    tcn = session.tcn(task)
    return [str(op) for _, op in tcn.subtasks()]


def test_a_step_keeps_its_start_clause(kitchen: Session) -> None:
    """Tests 1 and 2 of 9.6: a step with a start time or delay is stored with it, and the
    learned task waits again the next time, with no question."""
    kitchen.say("Move the mug onto the table.")
    kitchen.say("The only goal is that the mug is on the table.")
    kitchen.experiment("set-time 8 10")
    kitchen.say("Test1.")
    kitchen.say("Yes.")
    kitchen.say("At 8:15, move the fork onto the table.")
    kitchen.say("After thirty seconds, move the spoon onto the table.")
    kitchen.say("You are done.")
    assert any("at:8:15" in step or "8:15" in step for step in _steps(kitchen, "test1"))
    kitchen.experiment("place fork1 on counter1")
    kitchen.experiment("place spoon1 on counter1")
    kitchen.experiment("set-time 8 0")
    before = kitchen.sim.clock.seconds_of_day()
    events = kitchen.say("Test1.")
    assert not kitchen.waiting and said(events) == ["I'm ready for a new task."]
    assert kitchen.sim.clock.seconds_of_day() - before >= 15 * 60 + 30  # waited till 8:15
    assert {"on(fork1,table1)", "on(spoon1,table1)"} <= set(kitchen.sim.facts())


def test_a_step_waits_for_what_it_is_told() -> None:
    """Test 3 of 9.6: between two steps the agent waits until it is told dinner is over."""
    kitchen = Session(SessionConfig(world="modifiers-kitchen"))
    kitchen.say("Move the fork onto the table.")
    kitchen.say("The only goal is that the fork is on the table.")
    kitchen.experiment("place fork1 on counter1")
    kitchen.say("Test1.")
    kitchen.say("Yes.")
    kitchen.say("Move the fork onto the table.")
    events = kitchen.say("When dinner is finished, move the fork into the sink.")
    assert "in(fork1,sink1)" not in kitchen.sim.facts() and kitchen.waiting
    events = kitchen.say("Dinner is finished.")
    assert "in(fork1,sink1)" in kitchen.sim.facts()
    kitchen.say("You are done.")
    kitchen.experiment("place fork1 on counter1")
    events = kitchen.say("Test1.")
    assert kitchen.waiting and "in(fork1,sink1)" not in kitchen.sim.facts()
    assert not any(e.question for e in events if isinstance(e, AgentSaid))  # it only waits
    kitchen.say("Dinner is over.")
    assert "in(fork1,sink1)" in kitchen.sim.facts() and not kitchen.waiting
    kitchen.close()


@pytest.mark.parametrize("line", ["After 90 minutes, scan.", "At 25:00, scan.",
                                  "At 13:00 pm, scan.", "When nothing is visible, scan.",
                                  "After three meters, scan."])
def test_start_clauses_that_mean_nothing(kitchen: Session, line: str) -> None:
    with pytest.raises(InputError):
        kitchen.say(line)
    assert not kitchen.waiting


def test_done_before_beginning_is_refused_and_stop_gives_up(kitchen: Session) -> None:
    kitchen.say("When the fridge is open, scan.")
    with pytest.raises(InputError, match="haven't begun"):
        kitchen.say("You are done.")
    assert said(kitchen.say("Stop.")) == ["I stopped."]
