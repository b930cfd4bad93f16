"""The built-in barracks as the guard demonstration (ch. 10) meets it: every named room is
reached from the robot's start by "Go to the ROOM." (the western sentry-post and the armory
too, which the map leaves cut off: see the world file's header); the alarm in the eastern
hallway, behind the robot as it arrives, is found and turned on; and a person the agent is
told the place of is looked for there first."""

from __future__ import annotations

import pytest

from rosie_cli.memory.facts import fact
from rosie_cli.session import Session, SessionConfig
from rosie_cli.world.spec import WorldSpec
from tests.events import said, started


def _named_rooms() -> list[tuple[str, str]]:
    spec = Session(SessionConfig(world="barracks")).sim.scene.spec
    assert isinstance(spec, WorldSpec)
    return [(room.id, room.name) for room in spec.rooms if room.name]


ROOMS = _named_rooms()


@pytest.fixture
def barracks() -> Session:
    return Session(SessionConfig(world="barracks"))


@pytest.mark.parametrize(("waypoint", "name"), ROOMS, ids=[r[1] for r in ROOMS])
def test_every_named_room_is_reached_from_the_start(barracks: Session, waypoint: str,
                                                    name: str) -> None:
    here = barracks.sim.scene.robot_room()
    events = barracks.say(f"Go to the {name}.")
    assert not barracks.waiting, said(events)
    assert waypoint == here or f"go-to-waypoint1({waypoint})" in started(events)
    assert barracks.sim.scene.robot_room() == waypoint


def test_the_western_sentry_post_is_reached_from_the_motorpool(barracks: Session) -> None:
    barracks.say("Go to the motorpool.")
    barracks.say("Go to the western sentry-post.")
    assert not barracks.waiting
    assert barracks.sim.scene.robot_room() == "wp06"


def test_the_alarm_behind_the_robot_is_found_and_turned_on(barracks: Session) -> None:
    barracks.say("Go to the eastern hallway.")
    assert not barracks.sim.scene.entities["alarm1"].is_on
    events = barracks.say("Turn on the alarm.")
    assert not barracks.waiting, said(events)
    assert started(events)[:2] == ["turn-on1(alarm)", "find1(alarm)"]
    assert barracks.sim.scene.entities["alarm1"].is_on  # ground truth
    state = barracks.agent.memory.state()  # and perceived
    alarms = {f.args[0] for f in state if f.name == "alarm"}
    assert len(alarms) == 1 and fact("activated", *alarms) in state


def test_a_person_not_where_last_seen_is_looked_for_before_asking(barracks: Session) -> None:
    """A person moves about: not in their office, the CO is looked for around the building
    before the instructor is asked (ch. 10.3, the CO moved to the messhall)."""
    barracks.experiment("!move co1 quarters")  # behind the robot's back
    barracks.say("Scan.")  # the CO is not in the office any more
    barracks.say("Go to the eastern hallway.")
    events = barracks.say('Say "There is a fire." to the CO.')
    labels = started(events)
    assert not barracks.waiting and not [s for s in said(events) if "can you help" in s]
    assert "go-to-location1(to1(co's office))" in labels and "explore1(until1(visible(co)))" in \
        labels and "There is a fire." in said(events)


def test_a_told_room_is_where_the_person_is_looked_for_first(barracks: Session) -> None:
    barracks.experiment("!move co1 quarters")
    barracks.say("Scan.")
    barracks.say("Go to the eastern hallway.")
    barracks.say("The CO is in the quarters.")
    events = barracks.say('Say "There is a fire." to the CO.')
    labels = started(events)
    drives = [label for label in labels if label.startswith("go-to-location1")]
    assert drives[0] == "go-to-location1(to1(quarters))" and "explore1" not in str(labels)
    assert "There is a fire." in said(events) and not barracks.waiting
