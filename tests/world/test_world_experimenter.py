"""Experimenter commands and their errors."""

from __future__ import annotations

import pytest

from rosie_cli.errors import ExperimenterError
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import MotorCommand


def test_place_on_and_in(kitchen: Simulation) -> None:
    assert kitchen.experiment("place fork1 on table1") == "placed fork1 on table1"
    assert "on(fork1,table1)" in kitchen.facts() and "on(fork1,counter1)" not in kitchen.facts()
    assert kitchen.experiment("!place mug1 in fridge1") == "placed mug1 in fridge1"
    assert "in(mug1,fridge1)" in kitchen.facts() and "closed(fridge1)" in kitchen.facts()
    kitchen.experiment("place spoon1 on plate2")
    assert "on(spoon1,plate2)" in kitchen.facts() and "in(spoon1,pantry1)" in kitchen.facts()


def test_place_releases_the_held_object(kitchen: Simulation) -> None:
    kitchen.robot.execute(MotorCommand.MOVE_TO, "fork1")
    kitchen.robot.execute(MotorCommand.PICK_UP, "fork1")
    assert kitchen.experiment("place fork1 in sink1") == "placed fork1 in sink1"
    assert kitchen.robot.state().grabbed is None
    assert "in(fork1,sink1)" in kitchen.facts() and "grabbed(fork1)" not in kitchen.facts()


def test_open_close_on_off(kitchen: Simulation) -> None:
    assert kitchen.experiment("open pantry1") == "opened pantry1"
    assert kitchen.experiment("open pantry1") == "pantry1 was already open"
    assert kitchen.experiment("close pantry1") == "closed pantry1"
    assert kitchen.experiment("on lightswitch1") == "turned on lightswitch1"
    assert "activated(lightswitch1)" in kitchen.facts()
    assert kitchen.experiment("off lightswitch1") == "turned off lightswitch1"
    assert "activated(lightswitch1)" not in kitchen.facts()


def test_teleport_absolute_and_relative(kitchen: Simulation) -> None:
    assert kitchen.experiment("teleport apple1 2 2 0") == "teleported apple1 to (2, 2, 0) in wp01"
    apple = kitchen.scene.entities["apple1"].box
    assert (apple.x, apple.y, apple.bottom) == pytest.approx((2.0, 2.0, 0.0))
    kitchen.experiment("teleport apple1 -1 1 0 kitchen")  # relative to the kitchen's centre
    apple = kitchen.scene.entities["apple1"].box
    assert (apple.x, apple.y) == pytest.approx((2.0, 4.0))
    kitchen.experiment("teleport mary1 1 -1 0 wp01")
    assert kitchen.objects()[-1]["id"] == "watercooler1"
    mary = kitchen.scene.entities["mary1"].box
    assert (mary.x, mary.y) == pytest.approx((4.0, 2.0))
    assert "teleported the robot" in kitchen.experiment("teleport robot 2 2.5 0")
    assert (kitchen.robot.state().x, kitchen.robot.state().y) == (2.0, 2.5)


def test_clock_commands(kitchen: Simulation) -> None:
    assert kitchen.clock.time_of_day() == (8, 0)
    assert kitchen.experiment("set-time 17 45") == "set the time to 17:45"
    assert kitchen.clock.time_of_day() == (17, 45)
    assert kitchen.experiment("wait 900") == "waited 900 seconds"
    assert kitchen.clock.time_of_day() == (18, 0) and kitchen.clock.now_s == 900.0
    kitchen.experiment("set-time 23:59")
    kitchen.experiment("wait 120")
    assert kitchen.clock.time_of_day() == (0, 1)


@pytest.mark.parametrize(
    ("line", "fragments"),
    [
        ("place frok1 on table1", ["no object 'frok1'", "fork1"]),
        ("open fridge9", ["no object 'fridge9'", "fridge1"]),
        ("jump fork1", ["unknown experimenter verb 'jump'", "place OBJ on|in DEST", "wait"]),
        ("plcae fork1 on table1", ["did you mean 'place'"]),
        ("", ["empty"]),
        ("place fork1 table1", ["expected 'place OBJ on|in DEST'"]),
        ("place fork1 under table1", ["expected 'on' or 'in'"]),
        ("place fork1 on spoon1", ["not a surface"]),
        ("place fork1 in table1", ["not a receptacle"]),
        ("place table1 on counter1", ["only objects"]),
        ("open table1", ["cannot be opened"]),
        ("on fridge1", ["cannot be turned on"]),
        ("teleport fork1 1 2", ["teleport OBJ X Y Z [ROOM]"]),
        ("teleport fork1 a b c", ["expected numbers"]),
        ("teleport fork1 1 1 0 attic", ["no room 'attic'", "wp01 (kitchen)"]),
        ("teleport fork1 1 5.6 0.5", ["impossible placement", "table1"]),
        ("teleport fork1 1 5.3 1.0", ["impossible placement", "apple1"]),
        ("teleport fork1 3 3 0", ["impossible placement", "robot"]),
        ("teleport fork1 0 3 0", ["impossible placement", "wall"]),
        ("teleport robot 1 3 0", ["impossible placement"]),
        ("teleport fridge1 3 4 0", ["furniture"]),
        ("set-time 25 0", ["expected a time of day"]),
        ("set-time noon", ["set-time H M"]),
        ("wait -5", ["seconds >= 0"]),
        ("wait", ["wait SECONDS"]),
    ],
)
def test_errors(kitchen: Simulation, line: str, fragments: list[str]) -> None:
    before = kitchen.facts()
    with pytest.raises(ExperimenterError) as caught:
        kitchen.experiment(line)
    for fragment in fragments:
        assert fragment in caught.value.message
    assert caught.value.command == line.strip()
    assert kitchen.facts() == before


def test_impossible_placement_when_full(kitchen: Simulation) -> None:
    with pytest.raises(ExperimenterError, match="no free spot for mug1 in drawer1"):
        kitchen.experiment("place mug1 in drawer1")  # too tall: the drawer would not close
    kitchen.experiment("place plate2 on counter1")
    kitchen.experiment("place mug1 on plate2")
    with pytest.raises(ExperimenterError, match="no free spot for cup1 on plate2"):
        kitchen.experiment("place cup1 on plate2")
    facts = kitchen.facts()
    assert "on(plate2,counter1)" in facts and "on(mug1,plate2)" in facts
    assert "on(cup1,table1)" in facts
