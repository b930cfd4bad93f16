"""Perception in the default kitchen: view volume, occlusion by doors and walls, percepts."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Box, MotorCommand, ViewVolume

COUNTER_OBJECTS = {"fork1", "spoon1", "mug1"}
TABLE_OBJECTS = {"apple1", "soda1", "ketchup1", "mustard1", "cup1"}
PLATES = {"plate1", "plate2"}


def seen(sim: Simulation) -> set[str]:
    return {p.id for p in sim.perception.frame().percepts}


def test_at_start_the_counter_is_in_view_and_the_table_behind(kitchen: Simulation) -> None:
    visible = seen(kitchen)
    assert COUNTER_OBJECTS <= visible
    assert not visible & TABLE_OBJECTS
    assert not visible & PLATES
    assert "mary1" not in visible  # to the robot's right, outside the 100 degree view


def test_after_turning_round_the_table_objects_are_visible(kitchen: Simulation) -> None:
    assert kitchen.robot.execute(MotorCommand.TURN, degrees=180).ok
    visible = seen(kitchen)
    assert TABLE_OBJECTS <= visible
    assert not visible & COUNTER_OBJECTS
    assert not visible & PLATES  # the pantry is in view but closed


def test_plates_in_the_closed_pantry_are_never_visible(kitchen: Simulation) -> None:
    for target in ("pantry1", "plate1", "plate2", "table1", "garbage1", "watercooler1"):
        kitchen.robot.execute(MotorCommand.MOVE_TO, target)
        for _ in range(4):
            assert not seen(kitchen) & PLATES
            kitchen.robot.execute(MotorCommand.TURN, degrees=90)


def test_plates_become_visible_when_the_pantry_is_open(kitchen: Simulation) -> None:
    assert kitchen.robot.execute(MotorCommand.MOVE_TO, "pantry1").ok
    assert "pantry1" in seen(kitchen) and not seen(kitchen) & PLATES
    assert kitchen.robot.execute(MotorCommand.OPEN, "pantry1").ok
    assert PLATES <= seen(kitchen)
    assert kitchen.robot.execute(MotorCommand.CLOSE, "pantry1").ok
    assert not seen(kitchen) & PLATES


@pytest.mark.parametrize("receptacle", ["fridge1", "cupboard1", "drawer1"])
def test_contents_visible_from_the_standoff_of_an_open_receptacle(
    kitchen: Simulation, receptacle: str
) -> None:
    kitchen.experiment(f"open {receptacle}")
    kitchen.experiment(f"place fork1 in {receptacle}")
    kitchen.experiment(f"close {receptacle}")
    assert kitchen.robot.execute(MotorCommand.MOVE_TO, receptacle).ok
    assert "fork1" not in seen(kitchen)
    assert kitchen.robot.execute(MotorCommand.OPEN, receptacle).ok
    assert "fork1" in seen(kitchen)


def test_line_of_sight_of_a_place_ignores_what_is_there(kitchen: Simulation) -> None:
    plate = kitchen.scene.entities["plate1"].box
    kitchen.robot.execute(MotorCommand.MOVE_TO, "pantry1")
    assert kitchen.perception.in_view(plate)
    assert kitchen.perception.line_of_sight(plate) < 0.25
    kitchen.robot.execute(MotorCommand.OPEN, "pantry1")
    full = kitchen.perception.line_of_sight(plate)
    kitchen.experiment("place plate1 on table1")
    empty = kitchen.perception.line_of_sight(plate)
    assert full >= 0.5 and empty == pytest.approx(full)


def test_in_view(kitchen: Simulation) -> None:
    fork = kitchen.scene.entities["fork1"].box
    apple = kitchen.scene.entities["apple1"].box
    assert kitchen.perception.in_view(fork) and not kitchen.perception.in_view(apple)
    view = kitchen.perception.frame().view
    assert isinstance(view, ViewVolume)
    assert (view.x, view.y, view.z) == (3.0, 3.0, 1.25)
    assert view.hfov == pytest.approx(math.radians(100)) and view.max_range == 8.0
    assert view.vfov == pytest.approx(math.radians(80))


def test_percept_fields(kitchen: Simulation) -> None:
    kitchen.robot.execute(MotorCommand.TURN, degrees=-90)  # face west, toward Mary
    frame = kitchen.perception.frame()
    by_id = {p.id: p for p in frame.percepts}
    mary = by_id["mary1"]
    assert (mary.category, mary.name, mary.shape, mary.room) == ("chef", "mary", "cylinder", "wp01")
    assert by_id["fridge1"].states == frozenset({"closed"})
    kitchen.robot.execute(MotorCommand.TURN, degrees=-90)  # face north
    frame = kitchen.perception.frame()
    soda = {p.id: p for p in frame.percepts}["soda1"]
    assert (soda.category, soda.color, soda.shape) == ("soda", "blue", "cylinder")
    assert soda.box == kitchen.scene.entities["soda1"].box
    assert frame.robot.waypoint == "wp01" and frame.time_s == kitchen.clock.now_s == 2.0


def test_light_switch_states(kitchen: Simulation) -> None:
    kitchen.robot.execute(MotorCommand.MOVE_TO, "lightswitch1")
    switch = {p.id: p for p in kitchen.perception.frame().percepts}["lightswitch1"]
    assert switch.states == frozenset({"not-activated"})
    kitchen.robot.execute(MotorCommand.TURN_ON, "lightswitch1")
    switch = {p.id: p for p in kitchen.perception.frame().percepts}["lightswitch1"]
    assert switch.states == frozenset({"activated"})


def test_held_object_is_perceived_and_does_not_block(kitchen: Simulation) -> None:
    kitchen.robot.execute(MotorCommand.MOVE_TO, "mug1")
    assert kitchen.robot.execute(MotorCommand.PICK_UP, "mug1").ok
    kitchen.robot.execute(MotorCommand.TURN, degrees=180)
    frame = kitchen.perception.frame()
    held = {p.id: p for p in frame.percepts}["mug1"]
    assert held.box.z == pytest.approx(1.0)
    assert TABLE_OBJECTS <= {p.id for p in frame.percepts}


def test_walls_block_rays(world_file: Callable[..., Path], small_room: str) -> None:
    text = small_room + """
[[walls]]
from = [2.0, 0.5]
to = [2.0, 3.5]
[[objects]]
id = "ball1"
category = "ball"
at = [3.0, 1.0, 0.0]
size = [0.3, 0.3, 0.3]
"""
    with Simulation.load(str(world_file(text))) as sim:
        ball = sim.scene.entities["ball1"].box
        assert sim.perception.in_view(ball)
        assert "ball1" not in seen(sim)
        assert sim.perception.line_of_sight(ball) == 0.0
        sim.experiment("teleport ball1 1.7 1.4 0")
        assert "ball1" in seen(sim)


def test_only_the_robots_region_is_perceived(
    world_file: Callable[..., Path], small_room: str
) -> None:
    text = small_room.replace('size = [4.0, 4.0]', 'size = [4.0, 4.0]\n[[rooms]]\nid = "wp02"\n'
                              'center = [6.0, 2.0]\nsize = [4.0, 4.0]') + """
[[objects]]
id = "ball1"
category = "ball"
at = [5.0, 1.0, 0.0]
size = [0.3, 0.3, 0.3]
"""
    text = text.replace("chain = [[0, 0], [0, 4], [4, 4], [4, 0], [0, 0]]",
                        "chain = [[0, 0], [0, 4], [8, 4], [8, 0], [0, 0]]")
    with Simulation.load(str(world_file(text))) as sim:
        assert sim.perception.in_view(sim.scene.entities["ball1"].box)
        assert sim.perception.line_of_sight(sim.scene.entities["ball1"].box) == 1.0
        assert "ball1" not in seen(sim)


def test_frame_is_fast(kitchen: Simulation) -> None:
    kitchen.perception.frame()
    times = []
    for _ in range(30):
        start = time.perf_counter()
        kitchen.perception.frame()
        times.append(time.perf_counter() - start)
    assert sorted(times)[len(times) // 2] < 0.004  # budget 2 ms; slack for busy machines


def test_box_helper_unchanged() -> None:
    assert Box(0, 0, 1, 0, 1, 1, 2).bottom == 0
