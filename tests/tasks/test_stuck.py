"""A session never derails silently: when the agent cannot go on, it says why in one line,
naming what is in the way, and what the instructor can do (tell it the next step, or "Stop.")."""

from __future__ import annotations

from pathlib import Path

from rosie_cli.events import AgentSaid
from rosie_cli.session import Session, SessionConfig

ANNEX = Path(__file__).resolve().parents[1] / "worlds" / "annex.world"


def said(events: list[object]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid)]


def test_a_blocked_way_says_what_blocks_it_and_that_it_can_stop() -> None:
    session = Session(SessionConfig(world=str(ANNEX)))
    try:
        session.experiment("teleport dana1 5.0 7.5 0")  # Dana stands in the lab's doorway
        texts = said(session.say("Go to the lab."))
        assert texts == ['I couldn\'t go to the lab: Dana is in the way. What do I do next for '
                         'go-to-location? (Or say "Stop.")']
        assert session.waiting
        assert said(session.say("Stop.")) == ["I stopped."]
        assert not session.waiting and session.stack() == []
        session.experiment("teleport dana1 6.25 5.0 0")  # she steps back into the hallway
        assert said(session.say("Go to the lab.")) == ["I'm ready for a new task."]
        assert session.sim.robot.state().waypoint == "wp05"
    finally:
        session.close()


def test_an_open_drawer_in_the_way_is_said_and_closed() -> None:
    session = Session(SessionConfig(world=str(ANNEX)))
    try:
        session.say("Go to the kitchen.")
        session.experiment("open drawer1")
        texts = said(session.say("Pick up the apple."))
        assert texts == ["The open drawer is in the way of the red apple.",
                         "I'm ready for a new task."]
        facts = session.sim.facts()
        assert "closed(drawer1)" in facts and "grabbed(apple1)" in facts
    finally:
        session.close()


def test_a_top_level_failure_names_the_task_and_the_blocker(session: Session) -> None:
    session.experiment("teleport mary1 3.0 2.4 0")  # right in front of the robot
    texts = said(session.say("Drive forward two meters."))
    assert texts == ["I couldn't drive 2 meters: Mary is in the way.", "I'm ready for a new task."]
