"""Motion planning: routes around furniture and people, through passages, to free spots.

The annex (tests/worlds/annex.world) has something in the way of every straight route; the
routes are checked against the scalar geometry of ``world.geometry``, not the planner's own
vectorized tests.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rosie_cli.world.clearance import Footprint, Obstacles, footprints
from rosie_cli.world.geometry import (
    footprint_distance,
    segment_box_distance,
    segment_point_distance,
)
from rosie_cli.world.navigation import FREE_SPOT_RADIUS, NoRoute, Route
from rosie_cli.world.scene import COLLISION_SLOP
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Box, Failure, MotorCommand

ANNEX = Path(__file__).resolve().parents[1] / "worlds" / "annex.world"
GO = MotorCommand.GO_TO_XY


@pytest.fixture(scope="module")
def annex() -> Iterator[Simulation]:
    sim = Simulation.load(str(ANNEX))
    yield sim
    sim.close()


def clearance(sim: Simulation) -> float:
    return sim.scene.robot.radius - COLLISION_SLOP


def scalar_distance(f: Footprint, a: tuple[float, float], b: tuple[float, float]) -> float:
    if f.disc:
        return segment_point_distance(a, b, (f.x, f.y)) - f.hl
    return segment_box_distance(a, b, Box(f.x, f.y, 0.5, f.yaw, 2 * f.hl, 2 * f.hw, 1.0))


def point_distance(f: Footprint, p: tuple[float, float]) -> float:
    if f.disc:
        return math.dist(p, (f.x, f.y)) - f.hl
    return footprint_distance(p[0], p[1], Box(f.x, f.y, 0.5, f.yaw, 2 * f.hl, 2 * f.hw, 1.0))


def assert_drivable(sim: Simulation, start: tuple[float, float], route: Route) -> None:
    """Every leg keeps clear of every obstacle (the first may move away from what the start
    touches), stays in regions, and crosses between regions only where the map joins them."""
    found = footprints(sim.scene)
    limit = clearance(sim) - 1e-6
    joined = {frozenset((p.a, p.b)) for p in sim.known_map().passages}
    points = [start, *route.points]
    for index, (a, b) in enumerate(itertools.pairwise(points)):
        for f in found:
            touching = index == 0 and point_distance(f, a) < clearance(sim)
            if not touching:
                assert scalar_distance(f, a, b) >= limit, (f.name, a, b)
        steps = max(2, math.ceil(math.dist(a, b) / 0.02))
        rooms = [sim.spec.room_at(a[0] + (b[0] - a[0]) * i / steps,
                                  a[1] + (b[1] - a[1]) * i / steps) for i in range(steps + 1)]
        assert None not in rooms, (a, b)
        for here, there in itertools.pairwise(rooms):
            if here != there:
                assert frozenset((here, there)) in joined, (here, there, a, b)


# ---------------------------------------------------------------- the vectorized geometry


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-5, 5), min_size=4, max_size=4),
       st.floats(-3, 3), st.floats(-3, 3), st.floats(0.05, 2), st.floats(0.05, 2),
       st.floats(-math.pi, math.pi), st.booleans())
def test_vectorized_distances_match_the_geometry(ends: list[float], x: float, y: float,
                                                 hl: float, hw: float, yaw: float,
                                                 disc: bool) -> None:
    f = Footprint("f", x, y, yaw, hl, hl if disc else hw, disc)
    a, b = (ends[0], ends[1]), (ends[2], ends[3])
    obstacles = Obstacles([f])
    got = obstacles.segment_distance(*(np.array([v]) for v in (*a, *b)))[0, 0]
    assert max(got, 0.0) == pytest.approx(max(scalar_distance(f, a, b), 0.0), abs=1e-6)
    at = obstacles.point_distance(np.array([a[0]]), np.array([a[1]]))[0, 0]
    assert max(at, 0.0) == pytest.approx(max(point_distance(f, a), 0.0), abs=1e-6)


# ---------------------------------------------------------------- routes


@settings(max_examples=60, deadline=None)
@given(st.floats(0.3, 11.7), st.floats(0.3, 9.7), st.floats(0.3, 11.7), st.floats(0.3, 9.7))
def test_every_route_is_drivable(annex: Simulation, sx: float, sy: float, gx: float,
                                 gy: float) -> None:
    spot = annex.robot.navigator.free_spot(sx, sy)
    if spot is None:
        return
    annex.scene.robot.x, annex.scene.robot.y = spot
    route = annex.robot.navigator.route(gx, gy)
    if isinstance(route, Route):
        assert_drivable(annex, spot, route)
        assert math.dist(route.goal, (gx, gy)) <= FREE_SPOT_RADIUS + 1e-9
    else:  # only the storage room is shut away (its door is closed)
        assert route.reason in ("blocked", "taken") or annex.spec.room_at(gx, gy) is None
        if route.reason == "blocked":
            assert annex.spec.room_at(gx, gy) == "wp03" or annex.spec.room_at(*spot) == "wp03"


def test_around_the_table_between_the_centre_and_the_doorway() -> None:
    with Simulation.load(str(ANNEX)) as sim:
        sim.scene.robot.x, sim.scene.robot.y = 2.5, 2.5  # the study's waypoint
        start = (2.5, 2.5)
        route = sim.robot.navigator.route(5.0, 2.5)  # its doorway, behind table1
        assert isinstance(route, Route) and route.goal == (5.0, 2.5)
        assert route.length > 2.5 + 0.1
        assert_drivable(sim, start, route)
        result = sim.robot.execute(GO, x=5.0, y=2.5)
        assert result.ok and (sim.scene.robot.x, sim.scene.robot.y) == (5.0, 2.5)
        assert result.duration_s > 2.5 / 0.5


def test_a_taken_waypoint_gets_the_nearest_free_spot() -> None:
    with Simulation.load(str(ANNEX)) as sim:
        result = sim.robot.execute(GO, x=2.5, y=7.5)  # the lab's centre: under the desk
        assert result.ok, result.detail
        robot = sim.scene.robot
        assert sim.spec.room_at(robot.x, robot.y) == "wp05"
        assert 0.3 < math.dist((robot.x, robot.y), (2.5, 7.5)) <= FREE_SPOT_RADIUS
        assert "the free spot nearest (2.5, 7.5)" in result.detail
        assert not sim.scene.robot_collides(robot.x, robot.y)


def test_a_closed_door_blocks_until_it_is_opened() -> None:
    with Simulation.load(str(ANNEX)) as sim:
        before = (sim.scene.robot.x, sim.scene.robot.y)
        result = sim.robot.execute(GO, x=9.5, y=3.5)  # in the storage room
        assert not result.ok and result.failure is Failure.NO_PATH
        assert result.blocker == "door1"
        assert result.detail == "the way to (9.5, 3.5) is blocked by door1"
        assert (sim.scene.robot.x, sim.scene.robot.y) == before
        sim.experiment("open door1")
        assert sim.robot.execute(GO, x=9.5, y=3.5).ok
        assert sim.robot.state().waypoint == "wp03"


def test_people_in_the_way_are_gone_round() -> None:
    with Simulation.load(str(ANNEX)) as sim:
        sim.scene.robot.x, sim.scene.robot.y = 6.0, 3.5  # the hallway, south of Dana
        start = (6.0, 3.5)
        route = sim.robot.navigator.route(6.0, 6.5)  # straight through Dana
        assert isinstance(route, Route)
        assert_drivable(sim, start, route)
        assert sim.robot.execute(GO, x=9.5, y=7.5).ok  # past Eve in the kitchen's doorway
        assert sim.robot.state().waypoint == "wp04"


def test_backing_away_from_what_it_just_approached() -> None:
    with Simulation.load(str(ANNEX)) as sim:
        assert sim.robot.execute(MotorCommand.MOVE_TO, "mug1").ok  # at the study's table
        robot = sim.scene.robot
        start = (robot.x, robot.y)
        route = sim.robot.navigator.route(1.0, 1.0)
        assert isinstance(route, Route)
        assert_drivable(sim, start, route)
        assert sim.robot.execute(GO, x=1.0, y=1.0).ok


def test_no_way_when_the_walls_leave_none(maps_dir: Path) -> None:
    with Simulation.load(maps_dir / "interior-guard.info") as sim:
        western = sim.known_map().region("wp06")  # the map joins it to no other region
        assert western is not None
        route = sim.robot.navigator.route(western.x, western.y)
        assert isinstance(route, NoRoute) and route.reason == "walled"
        result = sim.robot.execute(GO, x=western.x, y=western.y)
        assert not result.ok and result.detail == "there is no way to (4, 7)"
        assert result.blocker is None
