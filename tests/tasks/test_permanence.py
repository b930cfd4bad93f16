"""What the robot shut away stays believed where it put it (ch. 5, 7.3.3), and room memory keeps
the newest sighting of a thing: the belief world across drawers, doors and rooms."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.events import AgentSaid, TaskStarted
from rosie_cli.session import Session, SessionConfig

ANNEX = Path(__file__).resolve().parents[1] / "worlds" / "annex.world"


def said(events: list[object]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid)]


def started(events: list[object]) -> list[str]:
    return [e.label for e in events if isinstance(e, TaskStarted)]


@pytest.fixture
def annex() -> Iterator[Session]:
    session = Session(SessionConfig(world=str(ANNEX)))
    yield session
    session.close()


def shut_the_fork_away(session: Session) -> None:
    for line in ("Open the drawer.", "Pick up the fork.", "Put the fork into the drawer.",
                 "Close the drawer."):
        assert said(session.say(line))[-1] == "I'm ready for a new task.", line


def test_what_it_shut_in_a_drawer_is_still_there(session: Session) -> None:
    shut_the_fork_away(session)
    fork = session.agent.memory.by_anchor("fork1")
    drawer = session.agent.memory.by_anchor("drawer1")
    assert fork is not None and drawer is not None
    session.say("Turn around.")
    state = session.agent.memory.state()
    assert ("in", (fork.handle, drawer.handle)) in {(f.name, f.args) for f in state}
    assert session.agent.memory.has("confirmed", fork.handle)  # not lost: believed there
    events = session.say("Pick up the fork.")
    labels = started(events)
    assert "open1(drawer)" in labels and not any(a.startswith("find1") for a in labels)
    assert said(events) == ["I'm ready for a new task."]
    assert "grabbed(fork1)" in session.sim.facts()


def test_find_opens_the_drawer_it_shut_in_another_room(annex: Session) -> None:
    annex.say("Go to the kitchen.")
    shut_the_fork_away(annex)
    annex.say("Go to the study.")
    events = annex.say("Pick up the fork.")
    labels = started(events)
    assert "go-to-location1(to1(kitchen))" in labels and "open1(drawer)" in labels
    assert not any(e.question for e in events if isinstance(e, AgentSaid))  # no help asked
    assert "grabbed(fork1)" in annex.sim.facts()


def test_the_newest_sighting_wins_over_an_old_room(annex: Session) -> None:
    """Seen on the study's table, then (moved behind the robot's back) on the lab's desk, the
    mug is not brought back onto the study's table by the study's older snapshot."""
    annex.say("Go to the lab.")  # it saw the mug in the study before leaving
    annex.experiment("place mug1 on desk1")
    annex.say("Scan.")  # and sees it in the lab now
    annex.say("Go to the hallway.")
    annex.say("Go to the study.")
    memory = annex.agent.memory
    assert memory.by_anchor("mug1") is None  # not back on the study's table
    events = annex.say("Pick up the mug.")
    assert "go-to-location1(to1(lab))" in started(events)
    assert not any(e.question for e in events if isinstance(e, AgentSaid))
    assert "grabbed(mug1)" in annex.sim.facts()


def test_what_it_carries_is_not_left_in_a_room(annex: Session) -> None:
    annex.say("Pick up the mug.")
    annex.say("Go to the lab.")
    study = annex.agent.episodic.latest("wp01")
    assert study is not None
    mug = annex.agent.memory.by_anchor("mug1")
    assert mug is not None and all(e.handle != mug.handle for e in study.entities)
