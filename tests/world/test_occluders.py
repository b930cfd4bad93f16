"""The broad phase of occlusion (``world/occluders.py``) decides rays as pybullet's ray test
does, and what perception sees with it is what it sees with every ray cast afresh: on
generated cluttered kitchens, after the robot drives and turns and things are moved, and with
a person holding things (issue 14; real pybullet, no mocks)."""

from __future__ import annotations

import math
import random
from itertools import groupby
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rosie_cli.world import sightlines
from rosie_cli.world.generate import kitchen_world
from rosie_cli.world.occluders import BLOCKED, REACHES, UNDECIDED
from rosie_cli.world.perception import Perception
from rosie_cli.world.scene import Scene
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import MotorCommand
from tests.world.oracle import brute_force, reaches


def _holders(scene: Scene) -> dict[str, str]:
    out: dict[str, str] = {}
    for person, held in scene.person_holding.items():
        for thing in held:
            out.setdefault(thing, person)
    return out




def _check(perception: Perception, scene: Scene) -> tuple[int, int]:
    """At the robot's pose now: every ray to a candidate decided as pybullet decides it, and
    the visible set (and fractions) as brute force finds them. (decided, rays)"""
    view = perception.view()
    camera = (view.x, view.y, view.z)
    rays = perception._rays(perception._candidates(view), view)
    ends = [p for _, points in rays for p in points]
    owners = [owner for owner, points in rays for _ in points]
    runs = [(owner, len(list(run))) for owner, run in groupby(owners)]
    verdicts = scene.occluders.decide(camera, ends, runs, _holders(scene))
    truth = reaches(scene, camera, ends, owners)
    for verdict, reached, end, owner in zip(verdicts.tolist(), truth, ends, owners, strict=True):
        assert verdict == UNDECIDED or (verdict == REACHES) == reached, (owner, end, verdict)
    expected = brute_force(perception, scene)
    assert perception.visible_ids() == set(expected)
    assert {p.id for p in perception.frame().percepts} == set(expected)
    visible = perception._visible(perception._candidates(view), view)
    held = scene.robot.held
    assert visible == {k: v for k, v in expected.items() if k != held}
    return int((verdicts != UNDECIDED).sum()), len(verdicts)


def _mirror_matches(scene: Scene) -> None:
    """Each body's mirrored boxes fill the bounds pybullet has for it."""
    rows = scene.occluders.rows()
    for body, mirrored in scene.occluders._bodies.items():
        if body not in scene._owner:
            continue
        lo, hi = scene._p.getAABB(body, physicsClientId=scene._cid)
        low, high = [math.inf] * 3, [-math.inf] * 3
        for r in range(mirrored.start, mirrored.stop):
            c, s = abs(float(rows.cos[r])), abs(float(rows.sin[r]))
            hx, hy, hz = (float(v) - 0.005 for v in rows.outer[:, r])
            half = (c * hx + s * hy, s * hx + c * hy, hz)
            for k in range(3):
                low[k] = min(low[k], float(rows.centre[k, r]) - half[k])
                high[k] = max(high[k], float(rows.centre[k, r]) + half[k])
        assert low == pytest.approx(lo, abs=1e-4) and high == pytest.approx(hi, abs=1e-4)


def _wander(sim: Simulation, rng: random.Random, steps: int) -> tuple[int, int]:
    """Drive and turn at random (things moved now and then), checking every pose."""
    scene = sim.scene
    movable = sorted(i for i, e in scene.entities.items() if e.info.grabbable)
    tables = sorted(i for i, e in scene.entities.items() if e.category in ("table", "desk"))
    decided = total = 0
    for step in range(steps):
        if step % 4 == 3 and movable and tables:
            try:
                sim.experiment(f"place {rng.choice(movable)} on {rng.choice(tables)}")
            except Exception:  # no free place there: nothing moved
                pass
        sim.robot.execute(MotorCommand.TURN, degrees=rng.uniform(-180.0, 180.0))
        sim.robot.execute(MotorCommand.DRIVE, distance=rng.uniform(-1.5, 1.5))
        d, n = _check(sim.perception, scene)
        decided, total = decided + d, total + n
    _mirror_matches(scene)
    return decided, total


def test_a_cluttered_kitchen_after_moves(tmp_path: Path) -> None:
    path = tmp_path / "k.world"
    path.write_text(kitchen_world(300, 7), encoding="utf-8")
    with Simulation.load(str(path), seed=7) as sim:
        _mirror_matches(sim.scene)
        decided, total = _wander(sim, random.Random(7), 14)
    assert total > 1000 and decided > 0.8 * total  # the broad phase decides most rays


@settings(max_examples=4, deadline=None)
@given(st.integers(20, 160), st.integers(0, 10_000))
def test_random_kitchens_after_moves(tmp_path_factory: pytest.TempPathFactory, n: int,
                                     seed: int) -> None:
    path = tmp_path_factory.mktemp("k") / "k.world"
    path.write_text(kitchen_world(n, seed), encoding="utf-8")
    with pytest.MonkeyPatch.context() as patch, Simulation.load(str(path), seed=seed) as sim:
        patch.setattr(sightlines, "FEWEST_BOXES", 0)  # perception decides rays here too
        _wander(sim, random.Random(seed), 6)


def test_what_a_person_holds_does_not_hide_them(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sightlines, "FEWEST_BOXES", 0)
    with Simulation.load("guide") as sim:
        scene = sim.scene
        people = sorted(i for i, e in scene.entities.items() if e.category == "person")
        things = sorted(i for i, e in scene.entities.items() if e.info.grabbable)
        assert people and len(things) >= 2
        person = scene.entities[people[0]].box
        scene.hand_to(people[0], things[0])
        scene.hand_to(people[0], things[1])
        assert _holders(scene)[things[0]] == people[0]
        checked = set()
        for k in range(12):  # from all round the person, near and far
            bearing, distance = k * math.pi / 6, 1.0 + (k % 3)
            x = person.x + distance * math.cos(bearing)
            y = person.y + distance * math.sin(bearing)
            with scene.looking_from(x, y, bearing + math.pi):
                if scene.robot_room() is not None:
                    _check(sim.perception, scene)
                    checked |= sim.perception.visible_ids()
        assert {people[0], things[0]} <= checked
        _mirror_matches(scene)


def test_verdicts_are_forgotten_when_a_body_moves(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sightlines, "FEWEST_BOXES", 0)
    path = tmp_path / "k.world"
    path.write_text(kitchen_world(60, 3), encoding="utf-8")
    with Simulation.load(str(path), seed=3) as sim:
        scene, perception = sim.scene, sim.perception
        assert perception.visible_ids()
        view = perception.view()
        camera = (view.x, view.y, view.z)
        assert scene.rays.verdicts_from(camera, _holders(scene))  # decided, not cast
        fork = scene.entities["fork1"].box
        scene.move("fork1", fork.moved_to(fork.x + 0.5, fork.y, fork.z))
        assert not scene.rays.verdicts_from(camera, _holders(scene))
        _check(perception, scene)
        assert BLOCKED != REACHES != UNDECIDED
