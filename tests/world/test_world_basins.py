"""Open basins (sink, garbage) in the kitchen of ch. 7.5: they fill from the back, nothing put
in them hides what is already there, and the robot looks past what is in the way."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pytest

from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Box, MotorCommand, Relation

MOVE, FACE, PICK, PUT = (MotorCommand.MOVE_TO, MotorCommand.FACE, MotorCommand.PICK_UP,
                         MotorCommand.PUT_DOWN)


@pytest.fixture
def moves() -> Iterator[Simulation]:
    sim = Simulation.load("moves-kitchen")
    yield sim
    sim.close()


def box(sim: Simulation, entity_id: str) -> Box:
    return sim.scene.entities[entity_id].box


def test_the_garbage_fills_from_the_back_so_a_fourth_thing_fits(moves: Simulation) -> None:
    for obj in ("cup1", "soda1", "spoon1"):
        moves.experiment(f"place {obj} in garbage1")
    garbage = box(moves, "garbage1")
    # the garbage faces south (its front is at the low y): the first things go to the back
    assert box(moves, "cup1").y > garbage.y
    assert moves.robot.execute(PICK, "mug1").ok or (
        moves.robot.execute(MOVE, "mug1").ok and moves.robot.execute(PICK, "mug1").ok)
    assert moves.robot.execute(MOVE, "garbage1").ok
    result = moves.robot.execute(PUT, "mug1", relation=Relation.IN, destination="garbage1")
    assert result.ok, result.detail
    assert {f"in({o},garbage1)" for o in ("cup1", "soda1", "spoon1", "mug1")} <= set(moves.facts())


def test_nothing_is_placed_in_front_of_a_lower_thing_in_a_basin(moves: Simulation) -> None:
    moves.experiment("place fork1 in sink1")
    moves.experiment("place soda1 in sink1")  # taller: not right in front of the fork
    fork, soda = box(moves, "fork1"), box(moves, "soda1")
    side_by_side = abs(fork.x - soda.x) >= (fork.width + soda.width) / 2 - 1e-9
    assert side_by_side
    assert moves.robot.execute(MOVE, "sink1").ok
    assert moves.robot.execute(FACE, "fork1").ok
    assert moves.perception.is_visible("fork1") and moves.perception.is_visible("soda1")


def test_facing_something_hidden_behind_another_thing_looks_from_elsewhere(
        moves: Simulation) -> None:
    # the fork at the back of the table, the soda right in front of it, the robot in front
    for obj, y in (("fork1", 5.55), ("soda1", 5.3)):
        b = box(moves, obj)
        moves.scene.move(obj, b.moved_to(1.5, y, 1.0 + b.height / 2))
    moves.experiment("teleport robot 1.5 4.4 0")
    moves.scene.robot.yaw = math.pi / 2  # facing the table: the soda hides the fork
    assert not moves.perception.is_visible("fork1")
    before = moves.robot.state()
    result = moves.robot.execute(FACE, "fork1")
    assert result.ok and "elsewhere" in result.detail, result.detail
    assert moves.perception.is_visible("fork1")
    assert moves.robot.state().x != before.x or moves.robot.state().y != before.y


def test_facing_something_in_a_closed_fridge_does_not_wander(moves: Simulation) -> None:
    moves.experiment("open fridge1")
    moves.experiment("place apple1 in fridge1")
    moves.experiment("close fridge1")
    before = moves.robot.state()
    result = moves.robot.execute(FACE, "apple1")
    after = moves.robot.state()
    assert result.ok and (after.x, after.y) == (before.x, before.y)
    assert not moves.perception.is_visible("apple1")
