"""A building no transcript was written for (tests/worlds/annex.world): furniture in the way of
every straight route, people in the hallway and in a doorway, a closed door and a drawer under
a counter. Navigation to every room, approach to every object, and fetch and deliver across
rooms, with no question but the teaching ones."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.events import AgentSaid, Event
from rosie_cli.session import Session, SessionConfig

ANNEX = Path(__file__).resolve().parent / "worlds" / "annex.world"
READY = "I'm ready for a new task."
ROOMS = {"study": "wp01", "hallway": "wp02", "storage room": "wp03", "kitchen": "wp04",
         "lab": "wp05"}
#: What is in each room, as the instructor would name it.
OBJECTS = {
    "study": ["table", "red mug", "bookshelf"],
    "hallway": ["Dana"],
    "storage room": ["table", "stapler", "box"],
    "kitchen": ["counter", "drawer", "fridge", "apple", "fork", "Eve"],
    "lab": ["chair", "desk", "book"],
}


@pytest.fixture
def annex() -> Iterator[Session]:
    session = Session(SessionConfig(world=str(ANNEX)))
    yield session
    session.close()


def questions(events: list[Event]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid) and e.question is not None]


def done(session: Session, line: str) -> list[Event]:
    events = session.say(line)
    said = [e.text for e in events if isinstance(e, AgentSaid)]
    assert said[-1:] == [READY] and not questions(events), (line, said)
    return events


def test_navigation_to_every_room(annex: Session) -> None:
    for room in ("storage room", "lab", "kitchen", "study", "hallway", "storage room",
                 "study"):
        done(annex, f"Go to the {room}.")
        assert annex.sim.robot.state().waypoint == ROOMS[room], room
    assert "open(door1)" in annex.sim.facts()  # it opened the storage room's door


def test_approach_to_every_object(annex: Session) -> None:
    for room, things in OBJECTS.items():
        done(annex, f"Go to the {room}.")
        done(annex, "Scan.")  # what is in the room: the robot sees only what it faces
        for thing in things:
            the = thing if thing[0].isupper() else f"the {thing}"
            done(annex, f"Approach {the}.")


def test_fetch_and_deliver_across_rooms(annex: Session) -> None:
    teach = annex.say("Fetch the stapler from the storage room.")
    assert questions(teach)
    annex.say("The only goal is that the stapler is in the starting location.")
    done(annex, "First, remember the current location as the starting location.")
    assert "at(stapler1,wp01)" in annex.sim.facts()
    done(annex, "Fetch the book from the lab.")
    assert "at(book1,wp01)" in annex.sim.facts()
    assert questions(annex.say("Deliver the mug to Dana."))
    done(annex, "The only goal is that Dana is holding the mug.")
    assert "holding(dana1,mug1)" in annex.sim.facts()
    done(annex, "Deliver the book to Eve.")
    assert "holding(eve1,book1)" in annex.sim.facts()
    done(annex, "Go to the kitchen.")
    done(annex, "Deliver the stapler to Dana.")
    assert "holding(dana1,stapler1)" in annex.sim.facts()
