"""Pure geometry on hand-made boxes (no simulator)."""

from __future__ import annotations

import math
import random

import pytest

from rosie_cli.world.broadphase import centres_over
from rosie_cli.world.geometry import (
    ON_TOLERANCE,
    angle_between,
    footprint_distance,
    is_in,
    is_on,
    is_reachable,
    normalize_angle,
    overlaps,
    sample_points,
)
from rosie_cli.world.types import Box, RobotState

TABLE = Box(0.0, 0.0, 0.5, 0.0, 2.0, 1.0, 1.0)  # top at 1.0, x in [-1, 1], y in [-0.5, 0.5]


def cube(x: float, y: float, bottom: float, size: float = 0.2, yaw: float = 0.0) -> Box:
    return Box(x, y, bottom + size / 2, yaw, size, size, size)


def robot_at(x: float, y: float) -> RobotState:
    return RobotState(x, y, 0.0, "wp01", None, 0.3, 0.9)


def test_on_needs_bottom_at_top_and_centre_over_footprint() -> None:
    assert is_on(cube(0.5, 0.2, 1.0), TABLE)
    assert is_on(cube(0.5, 0.2, 1.0 + ON_TOLERANCE - 0.001), TABLE)
    assert not is_on(cube(0.5, 0.2, 1.0 + ON_TOLERANCE + 0.01), TABLE)
    assert not is_on(cube(0.5, 0.2, 0.9), TABLE)
    assert not is_on(cube(1.2, 0.0, 1.0), TABLE)  # beside the table, at the right height


def test_on_a_rotated_surface() -> None:
    rotated = Box(0.0, 0.0, 0.5, math.pi / 2, 2.0, 1.0, 1.0)  # now long along y
    assert is_on(cube(0.0, 0.9, 1.0), rotated)
    assert not is_on(cube(0.9, 0.0, 1.0), rotated)
    diagonal = Box(0.0, 0.0, 0.5, math.pi / 4, 2.0, 0.2, 1.0)
    assert is_on(cube(0.6, 0.6, 1.0), diagonal)
    assert not is_on(cube(0.6, -0.6, 1.0), diagonal)


def test_in_needs_centre_inside_and_bottom_not_below() -> None:
    fridge = Box(0.0, 0.0, 1.0, 0.0, 0.8, 1.0, 2.0)
    assert is_in(cube(0.0, 0.0, 0.9), fridge)
    assert not is_in(cube(0.0, 0.0, 2.0), fridge)  # on top of it
    assert not is_in(cube(0.5, 0.0, 0.9), fridge)  # centre outside
    assert not is_in(cube(0.39, 0.0, 0.9), fridge)  # within the wall margin
    assert not is_in(cube(0.0, 0.0, -0.05), fridge)  # bottom below the container


def test_in_a_rotated_container() -> None:
    drawer = Box(1.0, 1.0, 0.8, math.pi / 2, 0.8, 0.4, 0.2)  # long along y
    assert is_in(cube(1.0, 1.3, 0.72, 0.1), drawer)
    assert not is_in(cube(1.3, 1.0, 0.72, 0.1), drawer)


def test_footprint_distance() -> None:
    assert footprint_distance(0.0, 0.0, TABLE) == 0.0
    assert footprint_distance(2.0, 0.0, TABLE) == pytest.approx(1.0)
    assert footprint_distance(2.0, 1.5, TABLE) == pytest.approx(math.hypot(1.0, 1.0))
    rotated = Box(0.0, 0.0, 0.5, math.pi / 2, 2.0, 1.0, 1.0)
    assert footprint_distance(2.0, 0.0, rotated) == pytest.approx(1.5)
    assert footprint_distance(0.0, 2.0, rotated) == pytest.approx(1.0)


def test_reachable_by_distance_and_height() -> None:
    assert is_reachable(robot_at(1.8, 0.0), TABLE)
    assert not is_reachable(robot_at(2.0, 0.0), TABLE)
    shelf_top = cube(0.0, 0.0, 1.9)
    assert not is_reachable(robot_at(0.5, 0.0), shelf_top)
    assert is_reachable(robot_at(0.5, 0.0), cube(0.0, 0.0, 1.85))


def test_overlaps() -> None:
    assert overlaps(cube(0.0, 0.0, 0.0), cube(0.1, 0.1, 0.1))
    assert not overlaps(cube(0.0, 0.0, 0.0), cube(0.2, 0.0, 0.0))  # touching faces
    assert not overlaps(cube(0.0, 0.0, 0.0), cube(0.0, 0.0, 0.2))  # stacked
    assert overlaps(cube(0.5, 0.2, 0.99), TABLE)
    # rotated 45 degrees: the corner reaches 0.141 from the centre
    assert overlaps(cube(0.0, 0.0, 0.0, yaw=math.pi / 4), cube(0.23, 0.0, 0.0))
    assert not overlaps(cube(0.0, 0.0, 0.0, yaw=math.pi / 4), cube(0.26, 0.0, 0.0))


def test_angles_and_samples() -> None:
    assert normalize_angle(3 * math.pi) == pytest.approx(math.pi)
    assert angle_between(math.radians(170), math.radians(-170)) == pytest.approx(math.radians(20))
    points = sample_points(TABLE)
    assert len(points) == 9 and points[0] == (0.0, 0.0, 0.5)
    assert all(abs(x) <= 0.8 + 1e-9 and abs(y) <= 0.4 + 1e-9 for x, y, _ in points)


def test_centres_over_keeps_every_support_in_order() -> None:
    # the broad phase of the support relation: every box a box is on or in is among its
    # candidates, in the same order, on a table of stacked and scattered boxes
    rng = random.Random(4)
    boxes = []
    for _ in range(300):
        base = rng.choice([0.0, 0.5, 0.75, 1.0])
        height = rng.uniform(0.05, 0.5)
        boxes.append(Box(rng.uniform(0, 4), rng.uniform(0, 4), base + height / 2,
                         rng.uniform(-math.pi, math.pi), rng.uniform(0.05, 1.5),
                         rng.uniform(0.05, 1.5), height))
    boxes.append(Box(2.0, 2.0, 0.25, 0.3, 1.0, 1.0, 0.5))
    boxes.append(Box(2.1, 1.9, 0.55, 0.0, 0.1, 0.1, 0.1))  # on the one before
    under = centres_over(boxes)
    pairs = 0
    for a, candidates in zip(boxes, under, strict=True):
        for j, b in enumerate(boxes):
            if b is not a and (is_on(a, b) or is_in(a, b)):
                assert j in candidates
                pairs += 1
        assert candidates == sorted(candidates)
    assert pairs > 10 and 300 in under[301]
