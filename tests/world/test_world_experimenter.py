"""Experimenter commands and their errors: the native verbs and the original harness's
``CMD`` lines, with the handles of its maps."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import ExperimenterError
from rosie_cli.world.entities import ROBOT_RADIUS
from rosie_cli.world.geometry import overlaps, segment_box_distance
from rosie_cli.world.harness import resolve
from rosie_cli.world.relocation import ROUTE_MARGIN, WAYPOINT_CLEARANCE, routes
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


# ------------------------------------------------------------ the native move and give


@pytest.fixture
def office() -> Iterator[Simulation]:
    """The office building (test_env.info): the robot in the kitchen (wp01) with Mary."""
    sim = Simulation.load("office")
    yield sim
    sim.close()


def keeps_off_the_robots_way(sim: Simulation, entity_id: str, room_id: str) -> bool:
    box = sim.scene.entities[entity_id].box
    room = sim.scene.spec.room(room_id)
    assert room is not None
    centre = (room.x, room.y)
    clear_of_legs = all(segment_box_distance(a, b, box) >= ROBOT_RADIUS + ROUTE_MARGIN
                        for a, b in routes(sim.scene.spec, room))
    return clear_of_legs and segment_box_distance(centre, centre, box) >= WAYPOINT_CLEARANCE


def test_move_puts_a_thing_on_the_floor_of_a_room_off_the_robots_way(office: Simulation) -> None:
    result = office.experiment("move soda1 conference room")
    assert result.startswith("moved soda1 to (") and result.endswith(
        "on the floor in wp03 (conference room)")
    soda = office.scene.entities["soda1"].box
    assert soda.bottom == pytest.approx(0.0)
    assert office.scene.room_of("soda1") == "wp03" and "at(soda1,wp03)" in office.facts()
    assert not any(f.startswith("on(soda1,") for f in office.facts())
    assert keeps_off_the_robots_way(office, "soda1", "wp03")
    assert office.experiment("move apple1 wp03").endswith("in wp03 (conference room)")
    assert not overlaps(office.scene.entities["apple1"].box, soda)
    assert keeps_off_the_robots_way(office, "apple1", "wp03")


def test_move_a_person_carries_what_they_hold(office: Simulation) -> None:
    assert office.experiment("give soda1 mary1") == "gave soda1 to mary1"
    assert office.experiment("give apple1 mary1") == "gave apple1 to mary1"
    assert office.experiment("give apple1 mary1") == "mary1 was already holding apple1"
    assert office.experiment("move mary1 wp04").endswith("in wp04 (copy room)")
    assert office.scene.room_of("mary1") == "wp04"
    assert {"holding(mary1,soda1)", "holding(mary1,apple1)", "at(soda1,wp04)",
            "at(apple1,wp04)"} <= set(office.facts())
    mary = office.scene.entities["mary1"].box
    assert mary.bottom == pytest.approx(0.0)
    assert keeps_off_the_robots_way(office, "mary1", "wp04")


def test_move_the_robot_and_what_it_holds(office: Simulation) -> None:
    assert office.robot.execute(MotorCommand.MOVE_TO, "fork1").ok
    assert office.robot.execute(MotorCommand.PICK_UP, "fork1").ok
    assert office.experiment("move robot Bob's office") == \
        "moved the robot to (3, 21) in wp06 (Bob's office)"
    assert office.robot.state().waypoint == "wp06" and office.robot.state().grabbed == "fork1"
    assert "at(fork1,wp06)" in office.facts()
    office.experiment("move fork1 wp01")  # out of the gripper, back to the kitchen
    assert office.robot.state().grabbed is None and office.scene.room_of("fork1") == "wp01"


def test_move_onto_a_surface_when_the_floor_is_full(world_file: Callable[..., Path]) -> None:
    path = world_file(CRAMPED)
    with Simulation.load(str(path)) as sim:
        result = sim.experiment("move cup1 wp02")
        assert result == "moved cup1 onto table2 in wp02 (closet)"
        assert "on(cup1,table2)" in sim.facts()
        with pytest.raises(ExperimenterError, match="no free spot for bob1 in wp02"):
            sim.experiment("move bob1 closet")  # a person never goes on a table


#: A lab and a closet too small for anything on its floor away from its waypoint.
CRAMPED = """
[robot]
at = [1.0, 1.0]
[[rooms]]
id = "wp01"
name = "lab"
center = [2.0, 2.0]
size = [4.0, 4.0]
[[rooms]]
id = "wp02"
name = "closet"
center = [4.8, 2.0]
size = [1.6, 1.6]
[[objects]]
id = "cup1"
category = "cup"
at = [1.0, 3.0, 0.0]
size = [0.1, 0.1, 0.1]
[[objects]]
id = "table2"
category = "table"
at = [5.15, 2.0, 0.0]
size = [0.5, 1.4, 0.75]
[[objects]]
id = "bob1"
category = "person"
name = "bob"
at = [3.0, 3.0]
"""


@pytest.mark.parametrize(
    ("line", "fragment"),
    [
        ("move soda1", "expected 'move OBJ ROOM'"),
        ("move soda1 attic", "no room 'attic'"),
        ("move table1 wp02", "furniture"),
        ("move sdoa1 wp02", "did you mean soda1"),
        ("give soda1 table1", "table1 is a table, not a person"),
        ("give table1 mary1", "table1 cannot be held"),
        ("give soda1", "expected 'give OBJ PERSON'"),
    ],
)
def test_move_and_give_errors(office: Simulation, line: str, fragment: str) -> None:
    before = office.facts()
    with pytest.raises(ExperimenterError) as caught:
        office.experiment(line)
    assert fragment in caught.value.message
    assert office.facts() == before


# ------------------------------------------------------------ the original harness's CMD lines


def test_cmd_move_by_waypoint_and_by_room_name(office: Simulation) -> None:
    result = office.experiment("!CMD move soda1_12 wp03 .")
    assert result.startswith("moved soda1 to (") and result.endswith("(soda1_12 is soda1)")
    assert office.scene.room_of("soda1") == "wp03"
    office.experiment("CMD move apple1 copy room")  # no end mark; our own id; a room name
    assert office.scene.room_of("apple1") == "wp04"
    office.experiment("CMD move juice1_4 kitchen1 .")  # a room name as a concept handle
    assert office.scene.room_of("juice1") == "wp01"
    office.experiment("cmd move alice1_40 wp09 .")  # a person; the verb in any case
    assert office.scene.room_of("alice1") == "wp09"
    office.experiment("CMD move robot wp02 .")
    assert office.robot.state().waypoint == "wp02"


def test_cmd_set_pred_opens_and_closes_what_is_openable(kitchen: Simulation) -> None:
    assert kitchen.experiment("CMD set-pred fridge1_37 is-open1 open2 .") == \
        "opened fridge1 (fridge1_37 is fridge1)"
    assert "open(fridge1)" in kitchen.facts()
    assert kitchen.experiment("CMD set-pred fridge1 is-open1 open2 .") == \
        "fridge1 was already open"
    kitchen.experiment("CMD set-pred fridge1 is-open1 closed2 .")
    assert "closed(fridge1)" in kitchen.facts()
    drawer = kitchen.scene.entities["drawer1"]
    closed_y = drawer.box.y
    kitchen.experiment("CMD set-pred drawer1_5 is-open1 open2 .")
    assert drawer.is_open is True and drawer.box.y > closed_y + 0.3  # it slid out
    kitchen.experiment("CMD set-pred drawer1_5 is-open1 closed2")
    assert drawer.is_open is False and drawer.box.y == pytest.approx(closed_y)


def test_cmd_set_pred_switches_on_and_off(kitchen: Simulation) -> None:
    assert kitchen.experiment("CMD set-pred lightswitch1_9 activation1 on2 .") == \
        "turned on lightswitch1 (lightswitch1_9 is lightswitch1)"
    assert "activated(lightswitch1)" in kitchen.facts()
    kitchen.experiment("CMD set-pred lightswitch1 is-on1 off2 .")
    assert "activated(lightswitch1)" not in kitchen.facts()


def test_cmd_set_pred_sets_a_lock_the_world_has() -> None:
    with Simulation.load("barracks") as sim:
        truck = sim.scene.entities["truck1"]
        assert truck.properties["is-locked"] == "not-locked"
        assert sim.experiment("CMD set-pred truck1_88 is-locked1 locked2 .") == \
            "set truck1 locked (truck1_88 is truck1)"
        assert truck.properties["is-locked"] == "locked"
        sim.experiment("CMD set-pred truck1 is-locked1 not-locked1 .")
        assert truck.properties["is-locked"] == "not-locked"


def test_cmd_place_with_concept_handles(kitchen: Simulation) -> None:
    assert kitchen.experiment("CMD place fork1_3 on1 table1_7 .") == \
        "placed fork1 on table1 (fork1_3 is fork1; table1_7 is table1)"
    assert "on(fork1,table1)" in kitchen.facts()
    kitchen.experiment("CMD place mug1 in1 fridge1 .")
    assert "in(mug1,fridge1)" in kitchen.facts()


def test_cmd_set_time_and_the_native_verbs(kitchen: Simulation) -> None:
    assert kitchen.experiment("CMD set-time 8 15 .") == "set the time to 08:15"
    assert kitchen.experiment("CMD set-time 9 30.") == "set the time to 09:30"
    assert kitchen.clock.time_of_day() == (9, 30)
    assert kitchen.experiment("CMD open pantry1_4 .") == "opened pantry1 (pantry1_4 is pantry1)"
    assert kitchen.experiment("CMD close pantry1 .") == "closed pantry1"
    assert kitchen.experiment("CMD on lightswitch1_2 .").startswith("turned on lightswitch1")
    assert kitchen.experiment("CMD wait 5 .") == "waited 5 seconds"
    assert kitchen.experiment("CMD teleport apple1_8 2 2 0 .").startswith(
        "teleported apple1 to (2, 2, 0)")
    assert kitchen.experiment("CMD give soda1_3 chef1_5 .") == \
        "gave soda1 to mary1 (soda1_3 is soda1; chef1_5 is mary1)"
    assert "holding(mary1,soda1)" in kitchen.facts()


@pytest.mark.parametrize(
    ("handle", "expected"),
    [
        ("fork1", "fork1"),  # our own id
        ("FORK1", "fork1"),
        ("fork1_12", "fork1"),  # the one fork
        ("spoon1_3", "spoon1"),
        ("refrigerator1_2", "fridge1"),  # a category alias
        ("mary1_30", "mary1"),  # a person by id
        ("chef1_30", "mary1"),  # by category
        ("mary", "mary1"),  # by name
        ("plate1_2", "plate2"),  # of two plates, the number says which
        ("plate1_1", "plate1"),
        ("plate2", "plate2"),
    ],
)
def test_handles_are_read_as_ids(kitchen: Simulation, handle: str, expected: str) -> None:
    assert resolve(kitchen.scene, handle).id == expected


@pytest.mark.parametrize(
    ("line", "fragments"),
    [
        # unknown handles: close ids suggested
        ("CMD move sofa1_3 wp01 .", ["no object 'sofa1_3'", "nothing of category sofa", "soda1"]),
        ("CMD set-pred fridg1_37 is-open1 open2 .", ["no object 'fridg1_37'", "fridge1"]),
        # several candidates: never a guess
        ("CMD place plate1_17 on1 table1 .", ["plate1_17 could be any of plate1, plate2"]),
        ("CMD place fork1 on1 plate1_9 .", ["could be any of plate1, plate2"]),
        # unknown or wrong predicates and values
        ("CMD set-pred fridge1 colour1 red1 .", ["unknown predicate 'colour1'", "is-open1",
                                                 "activation1", "is-locked1"]),
        ("CMD set-pred fridge1 is-open1 ajar2 .", ["is-open1 takes open2 or closed2",
                                                   "'ajar2'"]),
        ("CMD set-pred lightswitch1 activation1 open2 .", ["takes on2 or off2"]),
        ("CMD set-pred table1 is-open1 open2 .", ["table1 cannot be opened"]),
        ("CMD set-pred fridge1 activation1 on2 .", ["fridge1 cannot be turned on"]),
        ("CMD set-pred fridge1 is-locked1 locked2 .", ["fridge1 has no is-locked property"]),
        ("CMD set-pred fridge1 is-locked1 open2 .", ["is-locked1 takes locked2 or not-locked1"]),
        # missing arguments
        ("CMD move soda1 .", ["wrong arguments for CMD move", "CMD move OBJ ROOM ."]),
        ("CMD set-pred fridge1 is-open1 .", ["wrong arguments for CMD set-pred"]),
        ("CMD set-pred fridge1 is-open1 open2 closed2 .", ["wrong arguments for CMD set-pred"]),
        ("CMD place fork1 on1 .", ["wrong arguments for CMD place"]),
        ("CMD place fork1 under1 table1 .", ["expected 'on1' or 'in1'"]),
        ("CMD set-time 8 .", ["set-time H M"]),
        ("CMD set-time 25 00 .", ["expected a time of day"]),
        ("CMD open .", ["wrong arguments for open"]),
        ("CMD", ["a CMD line needs a verb", "move", "set-pred"]),
        ("CMD .", ["a CMD line needs a verb"]),
        ("CMD fly soda1 .", ["unknown CMD verb 'fly'"]),
        ("CMD mvoe soda1 wp01 .", ["did you mean 'move'"]),
        ("CMD move soda1 attic .", ["no room 'attic'", "wp01 (kitchen)"]),
        # a '.' in odd places
        ("CMD move . soda1 wp01", ["a '.' ends a CMD line", "before its end"]),
        ("CMD . move soda1 wp01", ["a '.' ends a CMD line"]),
        ("CMD move soda1 wp01 . .", ["a '.' ends a CMD line"]),
        ("CMD place fork1 .on1 table1 .", ["found '.on1'"]),
        ("CMD move soda1.12 wp01 .", ["no object 'soda1.12'"]),
    ],
)
def test_cmd_errors(kitchen: Simulation, line: str, fragments: list[str]) -> None:
    before = kitchen.facts()
    with pytest.raises(ExperimenterError) as caught:
        kitchen.experiment(line)
    for fragment in fragments:
        assert fragment in caught.value.message, caught.value.message
    assert caught.value.command == line
    assert kitchen.facts() == before
    assert kitchen.experiment("CMD set-time 8 15 .") == "set the time to 08:15"  # goes on


def test_a_door_does_not_close_on_what_stands_in_its_doorway() -> None:
    annex = Path(__file__).resolve().parents[1] / "worlds" / "annex.world"
    with Simulation.load(str(annex)) as sim:
        sim.experiment("open door1")
        sim.experiment("teleport robot 7.0 2.5 0")
        with pytest.raises(ExperimenterError, match="the robot stands in the doorway"):
            sim.experiment("close door1")
        sim.experiment("teleport robot 6.0 2.5 0")
        sim.experiment("teleport dana1 7.0 2.5 0")
        with pytest.raises(ExperimenterError, match="dana1 stands in the doorway"):
            sim.experiment("close door1")
        assert "open(door1)" in sim.facts()
        sim.experiment("teleport dana1 6.25 5.0 0")
        assert sim.experiment("close door1") == "closed door1"
