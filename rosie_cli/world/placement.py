"""Where the robot can stand beside something, and where an object can be put down.

Pure geometry on boxes: the caller supplies the obstacles and any collision test.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from rosie_cli.world.geometry import (
    footprint_contains,
    footprint_corners,
    grown,
    to_local,
    to_world,
)
from rosie_cli.world.types import Box

STANDOFF_GAP = 0.15
"""Gap (m) between the robot and the box it stands beside."""

RING_MIN_POSES = 16
RING_SPACING = 0.25
FRONT_SPACING = 0.25
SPOT_STEP = 0.05
SPOT_CLEARANCE = 0.01


@dataclass(frozen=True)
class Pose:
    """A candidate base pose; ``order`` breaks distance ties deterministically."""

    x: float
    y: float
    order: int


_Point = tuple[float, float]


def _outline(hl: float, hw: float, d: float) -> list[tuple[float, Callable[[float], _Point]]]:
    """The box outline offset by ``d`` as (length, point-at) pieces, local frame.

    The walk starts at the middle of the front face (+x) and goes counter-clockwise.
    """

    def line(x0: float, y0: float, dx: float, dy: float) -> Callable[[float], _Point]:
        return lambda t: (x0 + dx * t, y0 + dy * t)

    def arc(cx: float, cy: float, start: float) -> Callable[[float], _Point]:
        def at(t: float) -> _Point:
            angle = start + (t / d if d > 0 else 0.0)
            return (cx + d * math.cos(angle), cy + d * math.sin(angle))

        return at

    quarter = math.pi * d / 2
    return [
        (hw, line(hl + d, 0.0, 0.0, 1.0)),
        (quarter, arc(hl, hw, 0.0)),
        (2 * hl, line(hl, hw + d, -1.0, 0.0)),
        (quarter, arc(-hl, hw, math.pi / 2)),
        (2 * hw, line(-hl - d, hw, 0.0, -1.0)),
        (quarter, arc(-hl, -hw, math.pi)),
        (2 * hl, line(-hl, -hw - d, 1.0, 0.0)),
        (quarter, arc(hl, -hw, 3 * math.pi / 2)),
        (hw, line(hl + d, -hw, 0.0, 1.0)),
    ]


def _rounded_rect_point(hl: float, hw: float, d: float, s: float) -> _Point:
    """Point at arc length ``s`` along the outline offset by ``d``."""
    for length, at in _outline(hl, hw, d):
        if s <= length:
            return at(s)
        s -= length
    return (hl + d, 0.0)


def ring_poses(anchor: Box, radius: float, gap: float = STANDOFF_GAP) -> list[Pose]:
    """Poses all around the anchor's footprint, the robot's edge ``gap`` from the box."""
    hl, hw, d = anchor.length / 2, anchor.width / 2, radius + gap
    perimeter = 4 * (hl + hw) + 2 * math.pi * d
    count = max(RING_MIN_POSES, math.ceil(perimeter / RING_SPACING))
    poses = []
    for index in range(count):
        lx, ly = _rounded_rect_point(hl, hw, d, perimeter * index / count)
        x, y = to_world(lx, ly, anchor)
        poses.append(Pose(x, y, index))
    return poses


def front_poses(anchor: Box, radius: float, gap: float = STANDOFF_GAP) -> list[Pose]:
    """Poses facing the front (heading side) of the anchor, spread along its width."""
    hl, hw = anchor.length / 2, anchor.width / 2
    half_span = max(0.0, hw - radius)
    count = math.ceil(2 * half_span / FRONT_SPACING) + 1 if half_span > 0 else 1
    poses = []
    for index in range(count):
        ly = 0.0 if count == 1 else -half_span + 2 * half_span * index / (count - 1)
        x, y = to_world(hl + radius + gap, ly, anchor)
        poses.append(Pose(x, y, index))
    return poses


def nearest_first(poses: list[Pose], x: float, y: float) -> list[Pose]:
    """Poses sorted by distance from (x, y), ties by their order."""
    return sorted(poses, key=lambda p: (round(math.hypot(p.x - x, p.y - y), 6), p.order))


@dataclass(frozen=True)
class Area:
    """Where to look for a spot: a footprint (``box``), a base height and a height limit."""

    box: Box
    base: float
    max_top: float | None = None
    max_centre: float | None = None
    overhang: bool = False
    """The object may stick out over the edges (only its centre must be over the area)."""


def _spot_grid(obj: Box, area: Area) -> np.ndarray:
    """Candidate centres (world x, y; one row each) where the object fits in the area."""
    a = area.box
    probe = obj.moved_to(0.0, 0.0, 0.0)
    corners = [to_local(cx, cy, a.moved_to(0.0, 0.0, 0.0)) for cx, cy in footprint_corners(probe)]
    ext_x = max(abs(c[0]) for c in corners)
    ext_y = max(abs(c[1]) for c in corners)
    span_x, span_y = a.length / 2 - ext_x, a.width / 2 - ext_y
    if (span_x < -1e-9 or span_y < -1e-9) and not area.overhang:
        return np.zeros((0, 2))
    nx, ny = int(max(span_x, 0.0) // SPOT_STEP), int(max(span_y, 0.0) // SPOT_STEP)
    local_x, local_y = np.meshgrid(np.arange(-nx, nx + 1) * SPOT_STEP,
                                   np.arange(-ny, ny + 1) * SPOT_STEP, indexing="ij")
    lx, ly = local_x.ravel(), local_y.ravel()
    c, s = math.cos(a.yaw), math.sin(a.yaw)
    return np.column_stack((a.x + c * lx - s * ly, a.y + s * lx + c * ly))


def _axes(yaw: float) -> list[tuple[float, float]]:
    c, s = math.cos(yaw), math.sin(yaw)
    return [(c, s), (-s, c)]


def _blocked(points: np.ndarray, shape: Box, bottom: float, top: float,
             obstacles: list[Box]) -> np.ndarray:
    """For each candidate centre: does ``shape`` there overlap an obstacle (separating axes)?"""
    blocked = np.zeros(len(points), dtype=bool)
    own = _axes(shape.yaw)
    for other in obstacles:
        if other.top <= bottom + 1e-6 or top <= other.bottom + 1e-6:
            continue
        theirs = _axes(other.yaw)
        offsets = points - np.array([other.x, other.y])
        separated = np.zeros(len(points), dtype=bool)
        for ax, ay in own + theirs:
            mine = (shape.length / 2 * abs(own[0][0] * ax + own[0][1] * ay)
                    + shape.width / 2 * abs(own[1][0] * ax + own[1][1] * ay))
            its = (other.length / 2 * abs(theirs[0][0] * ax + theirs[0][1] * ay)
                   + other.width / 2 * abs(theirs[1][0] * ax + theirs[1][1] * ay))
            separated |= np.abs(offsets[:, 0] * ax + offsets[:, 1] * ay) >= mine + its - 1e-6
        blocked |= ~separated
    return blocked


def free_spot(
    obj: Box,
    area: Area,
    obstacles: list[Box],
    toward: tuple[float, float],
    accept: Callable[[Box], bool] | None = None,
) -> Box | None:
    """The free spot for ``obj`` in ``area`` nearest to ``toward``, or None.

    A spot is free when the object, standing on ``area.base`` and grown by a small clearance,
    overlaps none of the obstacles, and respects the area's height limits.
    """
    centre_z = area.base + obj.height / 2
    if area.max_top is not None and area.base + obj.height > area.max_top + 1e-9:
        return None
    if area.max_centre is not None and centre_z >= area.max_centre:
        return None
    points = _spot_grid(obj, area)
    if len(points) == 0:
        return None
    distance = np.round(np.hypot(points[:, 0] - toward[0], points[:, 1] - toward[1]), 6)
    order = np.lexsort((points[:, 1], points[:, 0], distance))
    padded = grown(obj, SPOT_CLEARANCE)
    bottom = area.base + 0.0005 - SPOT_CLEARANCE
    blocked = _blocked(points, padded, bottom, bottom + padded.height, obstacles)
    for index in order:
        if blocked[index]:
            continue
        spot = obj.moved_to(float(points[index, 0]), float(points[index, 1]), centre_z)
        if accept is None or accept(spot):
            return spot
    return None


def within(obj: Box, area: Box) -> bool:
    """Whether the object's whole footprint lies inside the area's footprint."""
    return all(footprint_contains(x, y, area) for x, y in footprint_corners(obj))


def floor_spot_in_front(
    obj: Box, robot_x: float, robot_y: float, robot_yaw: float, radius: float
) -> Box:
    """Where an object put down on the floor in front of the robot ends up."""
    c, s = abs(math.cos(obj.yaw - robot_yaw)), abs(math.sin(obj.yaw - robot_yaw))
    forward = c * obj.length / 2 + s * obj.width / 2
    distance = radius + 0.4 + forward  # far enough to stay inside the camera's view
    x = robot_x + distance * math.cos(robot_yaw)
    y = robot_y + distance * math.sin(robot_yaw)
    return obj.moved_to(x, y, obj.height / 2)
