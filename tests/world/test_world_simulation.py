"""The facade: loading, ground-truth facts, objects, determinism, the clock."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from rosie_cli.errors import WorldFileError
from rosie_cli.world.clock import SimClock
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import MotorCommand, Relation

SCRIPT: list[tuple[MotorCommand, str | None, dict[str, object]]] = [
    (MotorCommand.TURN, None, {"degrees": 180}),
    (MotorCommand.MOVE_TO, "soda1", {}),
    (MotorCommand.PICK_UP, "soda1", {}),
    (MotorCommand.MOVE_TO, "fridge1", {}),
    (MotorCommand.OPEN, "fridge1", {}),
    (MotorCommand.PUT_DOWN, "soda1", {"relation": Relation.IN, "destination": "fridge1"}),
    (MotorCommand.CLOSE, "fridge1", {}),
    (MotorCommand.MOVE_TO, "pantry1", {}),
    (MotorCommand.OPEN, "pantry1", {}),
    (MotorCommand.MOVE_TO, "plate2", {}),
    (MotorCommand.PICK_UP, "plate2", {}),
    (MotorCommand.MOVE_TO, "table1", {}),
    (MotorCommand.PUT_DOWN, "plate2", {"relation": Relation.ON, "destination": "table1"}),
    (MotorCommand.MOVE_TO, "apple1", {}),
    (MotorCommand.PICK_UP, "apple1", {}),
    (MotorCommand.MOVE_TO, "plate2", {}),
    (MotorCommand.PUT_DOWN, "apple1", {"relation": Relation.ON, "destination": "plate2"}),
]


def run_script(sim: Simulation) -> list[object]:
    trace: list[object] = []
    for command, target, extra in SCRIPT:
        result = sim.robot.execute(command, target, **extra)  # type: ignore[arg-type]
        assert result.ok, (command, target, result.detail)
        trace.append((result, sim.perception.frame(), sim.facts()))
    trace.append(sim.experiment("place fork1 in sink1"))
    trace.append((sim.facts(), sim.perception.frame(), sim.clock.now_s))
    return trace


def test_deterministic() -> None:
    with Simulation.load(seed=3) as first, Simulation.load(seed=3) as second:
        assert first.facts() == second.facts()
        assert first.perception.frame() == second.perception.frame()
        assert run_script(first) == run_script(second)


def test_script_outcome(kitchen: Simulation) -> None:
    run_script(kitchen)
    facts = kitchen.facts()
    for fact in ("in(soda1,fridge1)", "closed(fridge1)", "open(pantry1)", "on(plate2,table1)",
                 "on(apple1,plate2)", "in(plate1,pantry1)", "in(fork1,sink1)", "at(robot,wp01)"):
        assert fact in facts
    assert not [f for f in facts if f.startswith("grabbed(")]


def test_facts_at_start(kitchen: Simulation) -> None:
    facts = kitchen.facts()
    assert facts == sorted(facts)
    expected = {
        "on(fork1,counter1)", "on(spoon1,counter1)", "on(mug1,counter1)",
        "on(apple1,table1)", "on(soda1,table1)", "on(ketchup1,table1)",
        "on(mustard1,table1)", "on(cup1,table1)",
        "in(plate1,pantry1)", "in(plate2,pantry1)",
        "closed(fridge1)", "closed(pantry1)", "closed(cupboard1)", "closed(drawer1)",
        "at(robot,wp01)", "at(mary1,wp01)", "at(fork1,wp01)", "at(table1,wp01)",
    }
    assert expected <= set(facts)
    assert not [f for f in facts if f.startswith(("activated(", "grabbed(", "open("))]
    assert not [f for f in facts if f.startswith(("on(plate", "on(counter", "on(mary"))]


def test_objects(kitchen: Simulation) -> None:
    objects = kitchen.objects()
    ids = [str(o["id"]) for o in objects]
    assert ids == sorted(ids)
    by_id = {o["id"]: o for o in objects}
    assert by_id["mary1"] == {"id": "mary1", "category": "chef", "color": None, "name": "mary",
                              "room": "wp01"}
    assert by_id["plate1"]["color"] == "white" and by_id["plate2"]["color"] == "blue"
    assert by_id["watercooler1"]["category"] == "watercooler"


def test_load_sources(maps_dir: Path) -> None:
    with Simulation.load(str(maps_dir / "kitchen.info")) as sim:
        assert "mary1" in {o["id"] for o in sim.objects()}
        assert sim.robot.state().waypoint == "wp01"
    with pytest.raises(WorldFileError, match="built-in worlds: .*kitchen"):
        Simulation.load("attic")


def test_two_simulations_coexist() -> None:
    with Simulation.load() as one, Simulation.load() as two:
        one.experiment("open pantry1")
        one.robot.execute(MotorCommand.MOVE_TO, "pantry1")
        two.robot.execute(MotorCommand.MOVE_TO, "pantry1")
        assert {"plate1", "plate2"} <= {p.id for p in one.perception.frame().percepts}
        assert not {"plate1", "plate2"} & {p.id for p in two.perception.frame().percepts}
    one.close()  # closing twice is fine


def test_load_is_fast() -> None:
    Simulation.load().close()
    start = time.perf_counter()
    sim = Simulation.load()
    elapsed = time.perf_counter() - start
    sim.close()
    assert elapsed < 0.3  # budget 150 ms; slack for busy machines


def test_clock() -> None:
    clock = SimClock()
    assert clock.now_s == 0.0 and clock.time_of_day() == (8, 0)
    clock.advance(90.5)
    assert clock.now_s == 90.5 and clock.time_of_day() == (8, 1)
    clock.set_time(12, 30)
    assert clock.time_of_day() == (12, 30) and clock.now_s == 90.5
    clock.advance(12 * 3600)
    assert clock.time_of_day() == (0, 30)
    with pytest.raises(ValueError):
        clock.advance(-1)
    with pytest.raises(ValueError):
        clock.set_time(24, 0)


def test_motor_commands_advance_the_clock(kitchen: Simulation) -> None:
    total = 0.0
    for command, target, extra in SCRIPT[:5]:
        total += kitchen.robot.execute(command, target, **extra).duration_s  # type: ignore[arg-type]
    assert kitchen.clock.now_s == pytest.approx(total) and total > 10
