"""Driving between regions: GO_TO_XY, DRIVE, STOP, the waypoint, perception across rooms."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import pytest

from rosie_cli.errors import ExperimenterError
from rosie_cli.world.geometry import segment_box_distance
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand

GO, DRIVE, STOP = MotorCommand.GO_TO_XY, MotorCommand.DRIVE, MotorCommand.STOP


def pose(sim: Simulation) -> tuple[float, float, float]:
    state = sim.robot.state()
    return (state.x, state.y, state.yaw)


def refused(sim: Simulation, result: CommandResult, before: tuple[float, float, float]) -> bool:
    """Failed with NO_PATH, did not move, took no time."""
    return (not result.ok and result.failure is Failure.NO_PATH and result.duration_s == 0.0
            and pose(sim) == before and sim.clock.now_s == 0.0)


def test_go_to_xy_turns_drives_and_takes_time(two_rooms: Simulation) -> None:
    result = two_rooms.robot.execute(GO, x=3.0, y=1.0)
    assert result.ok and result.failure is None, result.detail
    assert result.duration_s == pytest.approx(2.0 / 0.5)  # already facing east: no turn
    result = two_rooms.robot.execute(GO, x=3.0, y=2.0)
    assert result.ok and result.duration_s == pytest.approx(1.0 + 1.0 / 0.5)  # 90 deg, 1 m
    assert pose(two_rooms) == pytest.approx((3.0, 2.0, math.pi / 2))  # faces its way
    assert two_rooms.clock.now_s == pytest.approx(7.0)
    assert two_rooms.robot.execute(GO, x=3.0, y=2.0).duration_s == 0.0  # already there


@pytest.mark.parametrize(("x", "y", "around"), [
    (6.0, 3.5, "a wall"),    # through the wall between the rooms: by the doorway instead
    (3.0, 3.6, "table1"),    # the table stands on the straight way
    (0.6, 3.5, "bob1"),      # so does Bob
])
def test_go_to_xy_goes_around_what_is_in_the_way(
    two_rooms: Simulation, x: float, y: float, around: str
) -> None:
    straight = math.hypot(x - 1.0, y - 1.0)
    result = two_rooms.robot.execute(GO, x=x, y=y)
    assert result.ok, result.detail
    assert pose(two_rooms)[:2] == pytest.approx((x, y))
    assert result.duration_s > straight / 0.5  # a longer way than the straight line


def test_go_to_xy_blocked_does_not_move(two_rooms: Simulation) -> None:
    two_rooms.experiment("teleport ball1 4.0 2.0 0")  # fills the doorway
    before = pose(two_rooms)
    result = two_rooms.robot.execute(GO, x=6.0, y=1.0)
    assert refused(two_rooms, result, before), result
    assert result.detail == "the way to (6, 1) is blocked by ball1"
    assert result.blocker == "ball1"


def test_go_to_xy_outside_every_region(two_rooms: Simulation) -> None:
    before = pose(two_rooms)
    result = two_rooms.robot.execute(GO, x=9.0, y=2.0)
    assert refused(two_rooms, result, before) and "outside every region" in result.detail


def test_through_the_doorway_into_the_next_region(two_rooms: Simulation) -> None:
    sim = two_rooms
    assert sim.robot.state().waypoint == "wp01" and "at(robot,wp01)" in sim.facts()
    assert sim.robot.execute(MotorCommand.MOVE_TO, "ball1").failure is Failure.NO_PATH
    for x, y in ((2.0, 2.0), (4.0, 2.0), (6.0, 2.0)):  # waypoint, doorway, waypoint
        result = sim.robot.execute(GO, x=x, y=y)
        assert result.ok, result.detail
    assert sim.robot.state().waypoint == "wp02" and "at(robot,wp02)" in sim.facts()
    assert "ball1" in {p.id for p in sim.perception.frame().percepts}
    assert sim.robot.execute(MotorCommand.MOVE_TO, "ball1").ok  # now in the same region


def test_the_held_object_comes_along(two_rooms: Simulation) -> None:
    sim = two_rooms
    assert sim.robot.execute(MotorCommand.MOVE_TO, "cup1").ok
    assert sim.robot.execute(MotorCommand.PICK_UP, "cup1").ok
    for x, y in ((2.0, 2.0), (4.0, 2.0), (6.0, 2.0)):
        assert sim.robot.execute(GO, x=x, y=y).ok
    cup = sim.scene.entities["cup1"].box
    assert cup.x > 6.0 and cup.y == pytest.approx(2.0)
    assert "at(cup1,wp02)" in sim.facts() and "grabbed(cup1)" in sim.facts()


def test_drive_full_partial_and_backward(two_rooms: Simulation) -> None:
    sim = two_rooms
    result = sim.robot.execute(DRIVE, distance=1.0)
    assert result.ok and result.duration_s == pytest.approx(2.0)
    assert pose(sim) == pytest.approx((2.0, 1.0, 0.0))
    result = sim.robot.execute(DRIVE, distance=5.0)  # into the wall at x = 4
    assert not result.ok and result.failure is Failure.NO_PATH
    x = sim.robot.state().x
    assert x == pytest.approx(3.65)  # last 5 cm step before the wall's face (3.95) - radius
    assert "drove 1.65 of 5.00 m" in result.detail and "a wall" in result.detail
    assert result.duration_s == pytest.approx(1.65 / 0.5)
    result = sim.robot.execute(DRIVE, distance=-1.0)
    assert result.ok and pose(sim) == pytest.approx((2.65, 1.0, 0.0))  # heading kept


def test_drive_stops_at_the_edge_of_the_map(
    world_file: Callable[..., Path], small_room: str
) -> None:
    text = small_room.replace("[[walls]]\nchain = [[0, 0], [0, 4], [4, 4], [4, 0], [0, 0]]", "")
    with Simulation.load(str(world_file(text))) as sim:
        result = sim.robot.execute(DRIVE, distance=4.0)
        assert result.failure is Failure.NO_PATH and "edge of the map" in result.detail
        assert sim.robot.state().x == pytest.approx(4.0)


def test_driving_away_from_something_it_touches(two_rooms: Simulation) -> None:
    sim = two_rooms
    sim.scene.robot.x, sim.scene.robot.y = 3.67, 1.0  # 0.28 m from the wall's face: touching
    result = sim.robot.execute(DRIVE, distance=0.2)  # closer still: refused
    assert result.failure is Failure.NO_PATH and "drove 0.00 of 0.20 m" in result.detail
    result = sim.robot.execute(GO, x=3.9, y=1.0)  # too close to the wall: the nearest free spot
    assert result.ok and "the free spot nearest (3.9, 1)" in result.detail
    assert sim.robot.state().x == pytest.approx(3.65, abs=0.01)
    assert sim.robot.execute(GO, x=2.5, y=1.0).ok  # away from it


def test_stop_and_missing_arguments(two_rooms: Simulation) -> None:
    result = two_rooms.robot.execute(STOP)
    assert result.ok and result.duration_s == 0.0 and result.command is STOP
    with pytest.raises(ValueError):
        two_rooms.robot.execute(GO, x=1.0)
    with pytest.raises(ValueError):
        two_rooms.robot.execute(DRIVE)


def test_teleport_robot_keeps_the_waypoint(two_rooms: Simulation) -> None:
    assert "in wp02" in two_rooms.experiment("teleport robot 6 1 0")
    assert two_rooms.robot.state().waypoint == "wp02" and "at(robot,wp02)" in two_rooms.facts()
    assert "in wp01" in two_rooms.experiment("teleport robot 0 0 0 lab")
    with pytest.raises(ExperimenterError, match="outside every room"):
        two_rooms.experiment("teleport robot 9 2 0")
    assert two_rooms.robot.state().waypoint == "wp01"


def test_perception_never_shows_another_room() -> None:
    with Simulation.load("office") as sim:
        copy_room = {o["id"] for o in sim.objects() if o["room"] == "wp04"}
        assert {"book1", "papers1", "stapler1", "table2"} <= copy_room
        sim.experiment("teleport robot 4.5 5.4 0")  # the north-east of the kitchen
        for degrees in range(0, 360, 30):  # looking all around, toward the copy room too
            sim.robot.execute(MotorCommand.TURN, degrees=30)
            frame = sim.perception.frame()
            assert frame.robot.waypoint == "wp01"
            assert all(p.room == "wp01" for p in frame.percepts), degrees
            assert not copy_room & {p.id for p in frame.percepts}


def test_segment_box_distance() -> None:
    box = Box(0.0, 0.0, 0.5, 0.0, 2.0, 1.0, 1.0)  # x -1..1, y -0.5..0.5
    assert segment_box_distance((-3.0, 0.0), (3.0, 0.0), box) == 0.0  # through it
    assert segment_box_distance((-3.0, 1.5), (3.0, 1.5), box) == pytest.approx(1.0)
    assert segment_box_distance((2.0, 2.0), (3.0, 3.0), box) == pytest.approx(math.hypot(1, 1.5))
    assert segment_box_distance((2.0, -2.0), (2.0, 2.0), box) == pytest.approx(1.0)
