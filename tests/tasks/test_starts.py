"""Start clauses (ch. 9.3, Table 9.2): "After thirty seconds, ...", "At 8:15, ..." (also
"3:45 pm"), "When the fridge is open, ...". The task begins then, on the robot's clock; a
task taught without one takes one with no further instruction."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, Event, TaskStarted
from rosie_cli.session import Session, SessionConfig


@pytest.fixture
def kitchen() -> Iterator[Session]:
    made = Session(SessionConfig())
    yield made
    made.close()


def said(events: list[Event]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid)]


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
    assert "move1(gray fork, on1(table))" in [e.label for e in events
                                              if isinstance(e, TaskStarted)]
    assert said(events) == ["I'm ready for a new task."]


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
