"""The execution cycle's safety: a task that never ends stops, a stop request stops it, and
the session goes on; what the belief world keeps when things go out of sight."""

from __future__ import annotations

import random

from rosie_cli.agent import Agent
from rosie_cli.events import AgentSaid, EventLog, TaskEnded
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.memory.ontology import default_ontology
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.world.simulation import Simulation

TEACH = ["Move the fork onto the table.", "The only goal is that the fork is on the table."]


def said(events: list[object]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid)]


def test_a_task_that_takes_too_many_decisions_is_given_up() -> None:
    session = Session(SessionConfig(agent=AgentConfig(max_decisions=3)))
    session.say(TEACH[0])
    events = session.say(TEACH[1])
    assert said(events)[-1] == "I gave up on move: it took too many steps."
    assert [e.failed for e in events if isinstance(e, TaskEnded)][-1]
    assert not session.waiting and session.stack() == []
    events = session.say("Move the spoon onto the counter.")  # the session goes on
    assert said(events) == ["I'm ready for a new task."]


def test_a_stop_request_stops_at_the_next_decision() -> None:
    sim = Simulation.load()
    calls = {"n": 0}

    def interrupted() -> bool:
        calls["n"] += 1
        return calls["n"] > 4

    events = EventLog()
    lexicon = Lexicon.load()
    agent = Agent(sim.robot, sim.perception, lexicon, default_ontology(), AgentConfig(),
                  random.Random(0), events, interrupted)
    agent.wake()
    agent.hear(TEACH[0])
    agent.hear(TEACH[1])
    texts = said(events.events)
    assert texts[-1] == "I stopped."
    assert len(agent.executor.stack) == 0 and agent.discourse.waiting is None
    assert "on(fork1,table1)" not in sim.facts()


def test_object_permanence(session: Session) -> None:
    memory = session.agent.memory
    session.say("Open the fridge.")
    session.sim.experiment("place apple1 in fridge1")
    session.say("Close the fridge.")  # it sees the apple in the open fridge, then closes it
    apple, fridge = memory.by_anchor("apple1"), memory.by_anchor("fridge1")
    kitchen = session.agent.rooms.location("wp01")
    assert apple is not None and fridge is not None
    assert {str(f) for f in memory.relations_of(apple.handle)} == \
        {f"in({apple.handle},{fridge.handle})", f"in({apple.handle},{kitchen})"}
    assert memory.has("not-visible", apple.handle) and memory.has("confirmed", apple.handle)
    assert "apple1" not in session.sim.perception.visible_ids()


def test_an_object_gone_from_where_it_is_seen_is_no_longer_confirmed(
        session: Session) -> None:
    memory = session.agent.memory
    session.say("Pick up the soda.")
    session.say("Put the soda onto the table.")  # it has just put it there and sees it
    soda = memory.by_anchor("soda1")
    assert soda is not None and memory.has("visible", soda.handle)
    session.sim.experiment("place soda1 in fridge1")  # behind a closed door
    session.say("Pick up the apple.")
    assert soda.box is None, "its place is in plain view and it is not there"
    assert memory.has("not-confirmed", soda.handle)
    assert memory.relations_of(soda.handle) == []  # not even which room: it is lost


def test_help_finding_something_may_be_a_task_still_to_learn() -> None:
    """Asked for help finding a ketchup (there is none in the office building), the instructor
    names a task the agent does not know yet: once exploring has not found it either, that
    task is a subtask to learn, as any new task is (this used to crash)."""
    office = Session(SessionConfig(world="office"))
    try:
        office.say("Find the ketchup.")
        assert office.waiting
        events = office.say("Serve Charlie.")
        said = [e.text for e in events if isinstance(e, AgentSaid)]
        assert said[-1] == "What is the next goal or subtask of serve?"
        assert "serve1" in office.agent.tcns
    finally:
        office.close()


def test_a_circle_of_subtasks_is_broken() -> None:
    """The strict agent at the closed fridge with the spoon in its hand puts the spoon down
    (to free its hand), and a policy picks it up again: back in a state it has been in, it does
    not do again what it did there, so it opens the fridge instead. (Before, it went round
    until doing it again counted as failing, and then could not pick the spoon up at all: the
    one failure of ``rosie bench moves --seed 1``, task 28.)"""
    from rosie_cli.faces.moves import MovesExperiment
    from rosie_cli.tasks.innate.base import AgentVariant

    result = MovesExperiment(AgentVariant.STRICT, 28, 1).run()
    spoon = result.tasks[27]
    assert spoon.command == "Move the spoon into the fridge." and spoon.success
    steps = [task for depth, task in spoon.decomposition if depth == 1]
    assert steps.count("put-down1") <= 3 and "open1" in steps
