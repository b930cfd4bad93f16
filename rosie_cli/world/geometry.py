"""Pure geometry on oriented boxes: the spatial relations and reachability.

Nothing here touches the simulator: the agent calls these functions on the boxes it *believes*
in, and the simulator calls them on the true boxes to compute ground-truth facts. A box stands
upright and is rotated only about the vertical axis (``Box.yaw``).
"""

from __future__ import annotations

import math

from rosie_cli.world.types import Box, RobotState

ON_TOLERANCE = 0.04
"""How far (m) the bottom of a box may be from the top of its support and still rest on it."""

IN_MARGIN = 0.02
"""Wall margin (m): a box is in a container when its centre is this far inside the walls."""

REACH_MAX_HEIGHT = 1.9
"""The robot cannot reach anything whose bottom is at or above this height (m)."""

_EPS = 1e-6

Point2 = tuple[float, float]
Point3 = tuple[float, float, float]


def normalize_angle(angle: float) -> float:
    """The same angle in ``(-pi, pi]``."""
    wrapped = (angle + math.pi) % (2 * math.pi) - math.pi
    return math.pi if wrapped == -math.pi else wrapped


def angle_between(a: float, b: float) -> float:
    """Signed smallest turn (radians) that takes heading ``a`` to heading ``b``."""
    return normalize_angle(b - a)


def heading_to(px: float, py: float, qx: float, qy: float) -> float:
    """Heading (radians) from point p toward point q; 0 when they coincide."""
    dx, dy = qx - px, qy - py
    if abs(dx) < _EPS and abs(dy) < _EPS:
        return 0.0
    return math.atan2(dy, dx)


def to_local(px: float, py: float, b: Box) -> Point2:
    """Coordinates of a world point in the box frame (x along the heading, y across)."""
    c, s = math.cos(b.yaw), math.sin(b.yaw)
    dx, dy = px - b.x, py - b.y
    return (c * dx + s * dy, -s * dx + c * dy)


def to_world(lx: float, ly: float, b: Box) -> Point2:
    """World coordinates of a point given in the box frame."""
    c, s = math.cos(b.yaw), math.sin(b.yaw)
    return (b.x + c * lx - s * ly, b.y + s * lx + c * ly)


def footprint_contains(px: float, py: float, b: Box, margin: float = 0.0) -> bool:
    """Whether a point lies in the box footprint shrunk by ``margin`` on every side."""
    lx, ly = to_local(px, py, b)
    return abs(lx) <= b.length / 2 - margin + _EPS and abs(ly) <= b.width / 2 - margin + _EPS


def contains_point(b: Box, p: Point3, margin: float = 0.0) -> bool:
    """Whether a 3-D point lies in the box grown by ``margin`` (shrunk if negative)."""
    if not b.bottom - margin - _EPS <= p[2] <= b.top + margin + _EPS:
        return False
    return footprint_contains(p[0], p[1], b, -margin)


def footprint_corners(b: Box) -> list[Point2]:
    """The four corners of the rotated footprint, counter-clockwise."""
    hl, hw = b.length / 2, b.width / 2
    return [to_world(sx * hl, sy * hw, b) for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))]


def footprint_distance(px: float, py: float, b: Box) -> float:
    """0 inside the footprint, else the horizontal distance from the point to it."""
    lx, ly = to_local(px, py, b)
    dx = max(abs(lx) - b.length / 2, 0.0)
    dy = max(abs(ly) - b.width / 2, 0.0)
    return math.hypot(dx, dy)


def is_on(a: Box, b: Box) -> bool:
    """``a`` rests on top of ``b``: bottom at b's top (within tolerance), centre over b."""
    if abs(a.bottom - b.top) > ON_TOLERANCE:
        return False
    return footprint_contains(a.x, a.y, b)


def is_in(a: Box, container: Box) -> bool:
    """``a`` stands inside the container: its base is within the container's height (not below
    its bottom, under its top less a margin) and its centre over the footprint (less a wall
    margin). So a bottle standing in a shallow sink is in it, though it sticks out."""
    if a.bottom < container.bottom - _EPS:
        return False
    if not a.bottom < container.top - IN_MARGIN or not a.z > container.bottom + IN_MARGIN:
        return False
    return footprint_contains(a.x, a.y, container, IN_MARGIN)


def is_reachable(robot: RobotState, b: Box) -> bool:
    """The box footprint is within the robot's reach and its bottom is below 1.9 m. (A box
    farther along x or y than its half length and half width together beyond reach is out
    of it, by more than rounding: no footprint point is nearer than that.)"""
    if b.bottom >= REACH_MAX_HEIGHT:
        return False
    far = robot.reach + 2 * _EPS + (b.length + b.width) / 2
    if abs(robot.x - b.x) > far or abs(robot.y - b.y) > far:
        return False
    return footprint_distance(robot.x, robot.y, b) <= robot.reach + _EPS


def _axes(b: Box) -> list[Point2]:
    c, s = math.cos(b.yaw), math.sin(b.yaw)
    return [(c, s), (-s, c)]


def _projection(corners: list[Point2], axis: Point2) -> tuple[float, float]:
    values = [x * axis[0] + y * axis[1] for x, y in corners]
    return (min(values), max(values))


def footprints_overlap(a: Box, b: Box) -> bool:
    """Whether the rotated footprints intersect with positive area (separating axis test)."""
    ax, ay = a.half_extents_xy()
    bx, by = b.half_extents_xy()
    if abs(a.x - b.x) >= ax + bx - _EPS or abs(a.y - b.y) >= ay + by - _EPS:
        return False
    ca, cb = footprint_corners(a), footprint_corners(b)
    for axis in _axes(a) + _axes(b):
        amin, amax = _projection(ca, axis)
        bmin, bmax = _projection(cb, axis)
        if amax <= bmin + _EPS or bmax <= amin + _EPS:
            return False
    return True


def overlaps(a: Box, b: Box) -> bool:
    """Whether the boxes intersect with positive volume (touching faces do not count)."""
    if a.top <= b.bottom + _EPS or b.top <= a.bottom + _EPS:
        return False
    return footprints_overlap(a, b)


def grown(b: Box, margin: float) -> Box:
    """The same box grown by ``margin`` on every side (shrunk if negative)."""
    return Box(
        b.x,
        b.y,
        b.z,
        b.yaw,
        max(b.length + 2 * margin, 0.0),
        max(b.width + 2 * margin, 0.0),
        max(b.height + 2 * margin, 0.0),
    )


def sample_points(b: Box, shrink: float = 0.8) -> list[Point3]:
    """Nine points of a box: its centre and eight points toward the corners, shrunk."""
    hl, hw, hh = shrink * b.length / 2, shrink * b.width / 2, shrink * b.height / 2
    points: list[Point3] = [(b.x, b.y, b.z)]
    for sz in (1.0, -1.0):
        for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            wx, wy = to_world(sx * hl, sy * hw, b)
            points.append((wx, wy, b.z + sz * hh))
    return points


def circle_hits_box(px: float, py: float, radius: float, b: Box) -> bool:
    """Whether a disc of ``radius`` at (px, py) intersects the box footprint."""
    return footprint_distance(px, py, b) < radius - _EPS


def segment_point_distance(a: Point2, b: Point2, p: Point2) -> float:
    """Distance from point ``p`` to the segment from ``a`` to ``b``."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 < _EPS * _EPS else ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2
    t = min(max(t, 0.0), 1.0)
    return math.hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1])


def _segments_cross(a: Point2, b: Point2, c: Point2, d: Point2) -> bool:
    def side(p: Point2, q: Point2, r: Point2) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    d1, d2 = side(c, d, a), side(c, d, b)
    d3, d4 = side(a, b, c), side(a, b, d)
    return d1 * d2 < 0 and d3 * d4 < 0


def segment_box_distance(a: Point2, b: Point2, box: Box) -> float:
    """Horizontal distance from the segment ``a``-``b`` to the box footprint (0 if they meet).

    The distance a disc of radius r swept along the segment keeps from the box: the disc
    touches the footprint somewhere on the way exactly when this is below r.
    """
    if footprint_contains(a[0], a[1], box) or footprint_contains(b[0], b[1], box):
        return 0.0
    corners = footprint_corners(box)
    sides = list(zip(corners, corners[1:] + corners[:1], strict=True))
    if any(_segments_cross(a, b, c, d) for c, d in sides):
        return 0.0
    ends = min(footprint_distance(a[0], a[1], box), footprint_distance(b[0], b[1], box))
    return min([ends] + [segment_point_distance(a, b, c) for c in corners])


def overlap_fraction(a: Box, b: Box) -> float:
    """The fraction of ``a``'s volume inside ``b`` (SVS's overlap filter, ch. 5.2.2, Table
    5.1), from the boxes' axis-aligned bounds."""
    (ax0, ay0, az0), (ax1, ay1, az1) = a.aabb()
    (bx0, by0, bz0), (bx1, by1, bz1) = b.aabb()
    volume = (ax1 - ax0) * (ay1 - ay0) * (az1 - az0)
    if volume <= 0:
        return 0.0
    shared = (max(0.0, min(ax1, bx1) - max(ax0, bx0)) * max(0.0, min(ay1, by1) - max(ay0, by0))
              * max(0.0, min(az1, bz1) - max(az0, bz0)))
    return shared / volume


def union(a: Box, b: Box) -> Box:
    """The axis-aligned box around both (how a segmentation that merges two things sees
    them)."""
    (ax0, ay0, az0), (ax1, ay1, az1) = a.aabb()
    (bx0, by0, bz0), (bx1, by1, bz1) = b.aabb()
    x0, y0, z0 = min(ax0, bx0), min(ay0, by0), min(az0, bz0)
    x1, y1, z1 = max(ax1, bx1), max(ay1, by1), max(az1, bz1)
    return Box((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2, 0.0, x1 - x0, y1 - y0, z1 - z0)
