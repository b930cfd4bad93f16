"""Motor commands: success, each failure kind, durations, placement without overlap."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from rosie_cli.world.geometry import angle_between, footprint_distance, heading_to, overlaps
from rosie_cli.world.loaders import load_world_spec
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import CommandResult, Failure, MotorCommand, Relation

MOVE, FACE, TURN = MotorCommand.MOVE_TO, MotorCommand.FACE, MotorCommand.TURN
PICK, PUT = MotorCommand.PICK_UP, MotorCommand.PUT_DOWN
OPEN, CLOSE = MotorCommand.OPEN, MotorCommand.CLOSE
ON, OFF = MotorCommand.TURN_ON, MotorCommand.TURN_OFF
KITCHEN_IDS = sorted(o.id for o in load_world_spec(None).objects)


def failed(result: CommandResult, failure: Failure) -> bool:
    return not result.ok and result.failure is failure and result.duration_s == 0.0


def fetch(sim: Simulation, obj: str) -> None:
    assert sim.robot.execute(MOVE, obj).ok
    assert sim.robot.execute(PICK, obj).ok


def no_overlaps(sim: Simulation, obj: str) -> bool:
    box = sim.scene.entities[obj].box
    others = [e for e in sim.scene.entities.values() if e.id != obj]
    return not any(overlaps(box, e.box) for e in others if not e.info.receptacle)


def test_move_to_stands_beside_faces_and_takes_time(kitchen: Simulation) -> None:
    result = kitchen.robot.execute(MOVE, "fork1")
    state = kitchen.robot.state()
    fork = kitchen.scene.entities["fork1"].box
    counter = kitchen.scene.entities["counter1"].box
    assert result.ok and result.failure is None
    assert footprint_distance(state.x, state.y, fork) <= state.reach
    assert footprint_distance(state.x, state.y, counter) == pytest.approx(0.45, abs=0.01)
    assert abs(angle_between(state.yaw, heading_to(state.x, state.y, fork.x, fork.y))) < 1e-9
    distance = math.hypot(state.x - 3.0, state.y - 3.0)
    assert result.duration_s >= distance / 0.5
    assert kitchen.clock.now_s == pytest.approx(result.duration_s)


@pytest.mark.parametrize("target", KITCHEN_IDS)
def test_move_to_every_entity_of_the_default_world(kitchen: Simulation, target: str) -> None:
    result = kitchen.robot.execute(MOVE, target)
    assert result.ok, result.detail
    state = kitchen.robot.state()
    assert not kitchen.scene.robot_collides(state.x, state.y)
    assert footprint_distance(state.x, state.y, kitchen.scene.entities[target].box) <= 0.9
    assert state.waypoint == "wp01"


def test_unknown_target(kitchen: Simulation) -> None:
    for command in (MOVE, FACE, PICK, OPEN, CLOSE, ON, OFF):
        assert failed(kitchen.robot.execute(command, "unicorn1"), Failure.UNKNOWN_TARGET)
    assert kitchen.clock.now_s == 0.0


def test_missing_arguments_are_programming_errors(kitchen: Simulation) -> None:
    with pytest.raises(ValueError):
        kitchen.robot.execute(TURN)
    with pytest.raises(ValueError):
        kitchen.robot.execute(PICK)


def test_turn_and_face(kitchen: Simulation) -> None:
    result = kitchen.robot.execute(TURN, degrees=90)
    assert result.ok and result.duration_s == pytest.approx(1.0)
    assert kitchen.robot.state().yaw == pytest.approx(0.0, abs=1e-9)  # from south to east
    result = kitchen.robot.execute(FACE, "mary1")  # Mary is due west
    assert result.ok and result.duration_s == pytest.approx(2.0)
    assert abs(kitchen.robot.state().yaw) == pytest.approx(math.pi)
    assert kitchen.clock.now_s == pytest.approx(3.0)


def test_pick_up(kitchen: Simulation) -> None:
    assert failed(kitchen.robot.execute(PICK, "apple1"), Failure.NOT_VISIBLE)  # behind
    assert failed(kitchen.robot.execute(PICK, "fork1"), Failure.NOT_REACHABLE)  # seen, far
    assert failed(kitchen.robot.execute(PICK, "table1"), Failure.NOT_GRABBABLE)
    assert failed(kitchen.robot.execute(PICK, "mary1"), Failure.NOT_GRABBABLE)
    kitchen.robot.execute(MOVE, "fork1")
    before = kitchen.clock.now_s
    result = kitchen.robot.execute(PICK, "fork1")
    assert result.ok and result.duration_s == 3.0 and kitchen.clock.now_s == before + 3.0
    assert kitchen.robot.state().grabbed == "fork1"
    assert "grabbed(fork1)" in kitchen.facts()
    assert not [f for f in kitchen.facts() if f.startswith("on(fork1")]
    assert failed(kitchen.robot.execute(PICK, "fork1"), Failure.ALREADY)
    assert failed(kitchen.robot.execute(PICK, "spoon1"), Failure.HAND_FULL)
    box = kitchen.scene.entities["fork1"].box
    assert box.z == pytest.approx(1.0)
    kitchen.robot.execute(TURN, degrees=90)  # the held object turns with the robot
    moved = kitchen.scene.entities["fork1"].box
    assert math.hypot(moved.x - box.x, moved.y - box.y) > 0.3


def test_put_down_on_a_surface(kitchen: Simulation) -> None:
    assert failed(kitchen.robot.execute(PUT, "fork1", relation=Relation.ON,
                                        destination="table1"), Failure.NOT_HOLDING)
    fetch(kitchen, "fork1")
    result = kitchen.robot.execute(PUT, "fork1", relation=Relation.ON, destination="table1")
    assert failed(result, Failure.NOT_VISIBLE)
    kitchen.robot.execute(TURN, degrees=180)  # the table is in view now, but far
    result = kitchen.robot.execute(PUT, "fork1", relation=Relation.ON, destination="table1")
    assert failed(result, Failure.NOT_REACHABLE)
    for bad in ("spoon1", "fridge1"):
        result = kitchen.robot.execute(PUT, "fork1", relation=Relation.ON, destination=bad)
        assert failed(result, Failure.BAD_DESTINATION)
    assert failed(kitchen.robot.execute(PUT, "fork1", relation=Relation.IN,
                                        destination="table1"), Failure.BAD_DESTINATION)
    assert failed(kitchen.robot.execute(PUT, "fork1", relation=Relation.ON,
                                        destination="nowhere1"), Failure.UNKNOWN_TARGET)
    kitchen.robot.execute(MOVE, "table1")
    result = kitchen.robot.execute(PUT, "fork1", relation=Relation.ON, destination="table1")
    assert result.ok and result.duration_s == 3.0
    assert "on(fork1,table1)" in kitchen.facts() and "grabbed(fork1)" not in kitchen.facts()
    assert no_overlaps(kitchen, "fork1")
    assert "fork1" in {p.id for p in kitchen.perception.frame().percepts}


def test_put_down_in_a_receptacle(kitchen: Simulation) -> None:
    fetch(kitchen, "mug1")
    kitchen.robot.execute(MOVE, "pantry1")
    result = kitchen.robot.execute(PUT, "mug1", relation=Relation.IN, destination="pantry1")
    assert failed(result, Failure.CLOSED)
    assert kitchen.robot.execute(OPEN, "pantry1").ok
    result = kitchen.robot.execute(PUT, "mug1", relation=Relation.IN, destination="pantry1")
    assert result.ok, result.detail
    facts = kitchen.facts()
    assert "in(mug1,pantry1)" in facts and "in(plate1,pantry1)" in facts
    assert not [f for f in facts if f.startswith("on(mug1")]
    assert no_overlaps(kitchen, "mug1")
    assert "mug1" in {p.id for p in kitchen.perception.frame().percepts}


def test_put_down_in_always_open_receptacles(kitchen: Simulation) -> None:
    for obj, receptacle in (("fork1", "sink1"), ("spoon1", "garbage1")):
        fetch(kitchen, obj)
        kitchen.robot.execute(MOVE, receptacle)
        result = kitchen.robot.execute(PUT, obj, relation=Relation.IN, destination=receptacle)
        assert result.ok, result.detail
        assert f"in({obj},{receptacle})" in kitchen.facts()


def test_put_down_on_the_floor(kitchen: Simulation) -> None:
    fetch(kitchen, "apple1")
    kitchen.robot.execute(TURN, degrees=180)
    result = kitchen.robot.execute(PUT, "apple1")
    assert result.ok
    apple = kitchen.scene.entities["apple1"].box
    assert apple.bottom == pytest.approx(0.0)
    assert not [f for f in kitchen.facts() if f.startswith(("on(apple1", "in(apple1"))]
    assert "apple1" in {p.id for p in kitchen.perception.frame().percepts}


def test_put_down_on_the_floor_facing_a_wall_turns_to_free_floor(kitchen: Simulation) -> None:
    fetch(kitchen, "fork1")
    kitchen.experiment("teleport robot 0.45 2 0")  # next to the west wall
    turn = angle_between(kitchen.robot.state().yaw, math.pi)
    kitchen.robot.execute(TURN, degrees=math.degrees(turn))  # facing the wall
    result = kitchen.robot.execute(PUT, "fork1")
    assert result.ok and kitchen.robot.state().grabbed is None
    assert abs(angle_between(kitchen.robot.state().yaw, math.pi)) > math.radians(30)
    assert "fork1" in {p.id for p in kitchen.perception.frame().percepts}  # it still sees it


def test_no_room(world_file: Callable[..., Path], small_room: str) -> None:
    text = small_room + """
[[objects]]
id = "stool1"
category = "table"
at = [2.2, 1.0, 0.0]
size = [0.3, 0.3, 0.8]
[[objects]]
id = "block1"
category = "block"
at = [2.2, 1.0, 0.8]
size = [0.2, 0.2, 0.2]
[[objects]]
id = "block2"
category = "block"
at = [1.0, 2.0, 0.0]
size = [0.2, 0.2, 0.2]
"""
    with Simulation.load(str(world_file(text))) as sim:
        fetch(sim, "block2")
        sim.robot.execute(MOVE, "stool1")
        result = sim.robot.execute(PUT, "block2", relation=Relation.ON, destination="stool1")
        assert failed(result, Failure.NO_ROOM)
        result = sim.robot.execute(PUT, "block2", relation=Relation.ON, destination="block1")
        assert result.ok, result.detail  # blocks are stackable
        assert "on(block2,block1)" in sim.facts() and "on(block1,stool1)" in sim.facts()


def test_no_path_to_another_room(world_file: Callable[..., Path], small_room: str) -> None:
    text = small_room.replace("chain = [[0, 0], [0, 4], [4, 4], [4, 0], [0, 0]]",
                              "chain = [[0, 0], [0, 4], [8, 4], [8, 0], [0, 0]]")
    text = text.replace("[[walls]]", '[[rooms]]\nid = "wp02"\ncenter = [6.0, 2.0]\n'
                        'size = [4.0, 4.0]\n[[walls]]', 1)
    text += ('[[objects]]\nid = "ball1"\ncategory = "ball"\nat = [6.0, 2.0]\n'
             'size = [0.2, 0.2, 0.2]\n')
    with Simulation.load(str(world_file(text))) as sim:
        result = sim.robot.execute(MOVE, "ball1")
        assert failed(result, Failure.NO_PATH) and "wp02" in result.detail


def test_no_path_when_boxed_in(world_file: Callable[..., Path], small_room: str) -> None:
    text = small_room + """
[[walls]]
chain = [[2.5, 2.5], [2.5, 3.5], [3.5, 3.5], [3.5, 2.5], [2.5, 2.5]]
[[objects]]
id = "ball1"
category = "ball"
at = [3.0, 3.0, 0.0]
size = [0.2, 0.2, 0.2]
"""
    with Simulation.load(str(world_file(text))) as sim:
        assert failed(sim.robot.execute(MOVE, "ball1"), Failure.NO_PATH)


def test_open_and_close(kitchen: Simulation) -> None:
    assert failed(kitchen.robot.execute(OPEN, "table1"), Failure.NOT_OPENABLE)
    assert failed(kitchen.robot.execute(OPEN, "sink1"), Failure.NOT_OPENABLE)  # always open
    assert failed(kitchen.robot.execute(CLOSE, "fridge1"), Failure.ALREADY)
    assert failed(kitchen.robot.execute(OPEN, "pantry1"), Failure.NOT_VISIBLE)
    assert failed(kitchen.robot.execute(OPEN, "fridge1"), Failure.NOT_REACHABLE)
    kitchen.robot.execute(MOVE, "fridge1")
    result = kitchen.robot.execute(OPEN, "fridge1")
    assert result.ok and result.duration_s == 2.0 and "open(fridge1)" in kitchen.facts()
    assert failed(kitchen.robot.execute(OPEN, "fridge1"), Failure.ALREADY)
    assert kitchen.robot.execute(CLOSE, "fridge1").ok and "closed(fridge1)" in kitchen.facts()


def test_drawer_slides_out_with_its_contents(kitchen: Simulation) -> None:
    kitchen.experiment("open drawer1")
    kitchen.experiment("place spoon1 in drawer1")
    kitchen.experiment("close drawer1")
    spoon_closed = kitchen.scene.entities["spoon1"].box
    assert "in(spoon1,drawer1)" in kitchen.facts()
    kitchen.robot.execute(MOVE, "drawer1")
    assert kitchen.robot.execute(OPEN, "drawer1").ok
    spoon_open = kitchen.scene.entities["spoon1"].box
    assert spoon_open.y - spoon_closed.y == pytest.approx(0.4)  # half the drawer's length
    assert "in(spoon1,drawer1)" in kitchen.facts()
    assert kitchen.robot.execute(CLOSE, "drawer1").ok
    assert kitchen.scene.entities["spoon1"].box == spoon_closed


def test_opening_a_drawer_steps_back_out_of_its_way(kitchen: Simulation) -> None:
    kitchen.experiment("teleport robot 4.5 1.5 0")
    kitchen.robot.execute(FACE, "drawer1")
    before = kitchen.robot.state()
    result = kitchen.robot.execute(OPEN, "drawer1")
    assert result.ok and "open(drawer1)" in kitchen.facts()
    after = kitchen.robot.state()
    assert after.y > before.y and after.x == pytest.approx(before.x)
    assert result.duration_s > 2.0  # opening, plus the step back


def test_drawer_blocked_when_the_robot_cannot_step_back(kitchen: Simulation) -> None:
    kitchen.experiment("teleport robot 4.5 1.5 0")
    kitchen.experiment("teleport mary1 4.5 2.15 0")
    kitchen.robot.execute(FACE, "drawer1")
    assert failed(kitchen.robot.execute(OPEN, "drawer1"), Failure.NO_ROOM)


def test_turn_on_and_off(kitchen: Simulation) -> None:
    assert failed(kitchen.robot.execute(ON, "fridge1"), Failure.NOT_ACTIVATABLE)
    assert failed(kitchen.robot.execute(ON, "lightswitch1"), Failure.NOT_VISIBLE)
    kitchen.robot.execute(FACE, "lightswitch1")
    assert failed(kitchen.robot.execute(ON, "lightswitch1"), Failure.NOT_REACHABLE)
    kitchen.robot.execute(MOVE, "lightswitch1")
    assert failed(kitchen.robot.execute(OFF, "lightswitch1"), Failure.ALREADY)
    result = kitchen.robot.execute(ON, "lightswitch1")
    assert result.ok and result.duration_s == 1.5 and "activated(lightswitch1)" in kitchen.facts()
    assert failed(kitchen.robot.execute(ON, "lightswitch1"), Failure.ALREADY)
    assert kitchen.robot.execute(OFF, "lightswitch1").ok
    assert "activated(lightswitch1)" not in kitchen.facts()


def test_commands_are_fast(kitchen: Simulation) -> None:
    steps = [(MOVE, "soda1", {}), (PICK, "soda1", {}), (MOVE, "counter1", {}),
             (PUT, "soda1", {"relation": Relation.ON, "destination": "counter1"})]
    times = []
    for command, target, extra in steps:
        start = time.perf_counter()
        assert kitchen.robot.execute(command, target, **extra).ok  # type: ignore[arg-type]
        times.append(time.perf_counter() - start)
    assert max(times) < 0.02  # budget 5 ms; slack for busy machines
