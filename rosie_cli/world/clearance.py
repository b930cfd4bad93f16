"""How close the robot's disc may come to things: footprints and vectorized clearance tests.

Everything that stands in the robot's height is an obstacle for its base: walls, furniture,
objects on the floor, a closed door's leaf (an open door is not there), and people, who are
upright discs. The held object does not count. :func:`footprints` lists them from the scene;
:class:`Obstacles` holds them as numpy arrays, so that the distance from many segments (or
points) to every obstacle is one vectorized computation (the motion planner tests thousands
of segments when it builds a region's roadmap).

A segment is *clear* when the robot's disc swept along it keeps ``clearance`` from every
obstacle: the distance from the segment to each footprint is at least ``clearance``. From a
start that already touches something, moving away from it is allowed (the distance to a
convex footprint then only grows along the segment), as in :mod:`rosie_cli.world.driving`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.scene import Scene
from rosie_cli.world.types import Box

WALL = "a wall"
#: How far (m) a start is nudged along a segment to tell moving away from moving closer.
AWAY = 0.001

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Footprint:
    """An obstacle in the plane: a rectangle (half sizes ``hl`` along ``yaw``, ``hw`` across)
    or, for ``disc``, a disc of radius ``hl``."""

    name: str
    x: float
    y: float
    yaw: float
    hl: float
    hw: float
    disc: bool = False

    @classmethod
    def of_box(cls, name: str, box: Box) -> Footprint:
        return cls(name, box.x, box.y, box.yaw, box.length / 2, box.width / 2)

    def corners(self, grow: float) -> list[tuple[float, float]]:
        """Points around the footprint at least ``grow`` from it: the corners of the grown
        rectangle, or a hexagon around the grown disc."""
        if self.disc:
            ring = (self.hl + grow) / math.cos(math.pi / 6)
            return [(self.x + ring * math.cos(a), self.y + ring * math.sin(a))
                    for a in (i * math.pi / 3 + math.pi / 6 for i in range(6))]
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hl, hw = self.hl + grow, self.hw + grow
        return [(self.x + c * lx - s * ly, self.y + s * lx + c * ly)
                for lx, ly in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw))]


def footprints(scene: Scene) -> list[Footprint]:
    """Every obstacle to the robot's base now: walls, then entities in file order."""
    robot = scene.robot
    found = [Footprint.of_box(WALL, box) for box in scene.wall_boxes]
    for entity in scene.entities.values():
        box = entity.box
        if entity.id == robot.held or box.bottom >= robot.height or box.top <= 0.0:
            continue
        if entity.kind is PhysicalKind.DOOR and entity.is_open:
            continue
        if entity.kind is PhysicalKind.PERSON:
            radius = max(min(box.length, box.width) / 2, 0.001)
            found.append(Footprint(entity.id, box.x, box.y, 0.0, radius, radius, True))
        else:
            found.append(Footprint.of_box(entity.id, box))
    return found


class Obstacles:
    """Footprints as arrays, for distances from many segments at once."""

    def __init__(self, found: list[Footprint]) -> None:
        self.items = found
        self.x = np.array([f.x for f in found], dtype=float)
        self.y = np.array([f.y for f in found], dtype=float)
        self.cos = np.cos(np.array([f.yaw for f in found], dtype=float))
        self.sin = np.sin(np.array([f.yaw for f in found], dtype=float))
        self.hl = np.array([f.hl for f in found], dtype=float)
        self.hw = np.array([f.hw for f in found], dtype=float)
        self.disc = np.array([f.disc for f in found], dtype=bool)
        ac, as_ = np.abs(self.cos), np.abs(self.sin)
        reach = np.where(self.disc, self.hl, ac * self.hl + as_ * self.hw)
        across = np.where(self.disc, self.hl, as_ * self.hl + ac * self.hw)
        #: axis-aligned bounds of each footprint: x0, y0, x1, y1
        self.bounds = np.stack([self.x - reach, self.y - across, self.x + reach,
                                self.y + across], axis=1) if found else np.zeros((0, 4))

    def __len__(self) -> int:
        return len(self.items)

    def subset(self, mask: NDArray[np.bool_]) -> Obstacles:
        return Obstacles([f for f, keep in zip(self.items, mask, strict=True) if keep])

    def near(self, x0: float, y0: float, x1: float, y1: float) -> NDArray[np.bool_]:
        """Which footprints reach into the rectangle [x0, x1] x [y0, y1]."""
        b = self.bounds
        return (b[:, 0] <= x1) & (b[:, 2] >= x0) & (b[:, 1] <= y1) & (b[:, 3] >= y0)

    # ------------------------------------------------------------------ distances

    def _local(self, px: Array, py: Array) -> tuple[Array, Array]:
        """Points (shape P) in every footprint's frame (shape P x M)."""
        dx = px[:, None] - self.x[None, :]
        dy = py[:, None] - self.y[None, :]
        return self.cos * dx + self.sin * dy, -self.sin * dx + self.cos * dy

    def point_distance(self, px: Array, py: Array) -> Array:
        """Distance from each point to each footprint (P x M; negative inside a disc)."""
        lx, ly = self._local(px, py)
        return np.where(self.disc, np.hypot(lx, ly) - self.hl, self._box_distance(lx, ly))

    def _box_distance(self, lx: Array, ly: Array) -> Array:
        """Distance from local points to the rectangles (0 inside)."""
        outside_x = np.maximum(np.abs(lx) - self.hl, 0.0)
        return np.hypot(outside_x, np.maximum(np.abs(ly) - self.hw, 0.0))

    def segment_distance(self, ax: Array, ay: Array, bx: Array, by: Array) -> Array:
        """Distance from each segment a-b to each footprint (P x M)."""
        lax, lay = self._local(ax, ay)
        lbx, lby = self._local(bx, by)
        dx, dy = lbx - lax, lby - lay
        length2 = np.maximum(dx * dx + dy * dy, 1e-18)
        corners = np.minimum(self._box_distance(lax, lay), self._box_distance(lbx, lby))
        for sx, sy in ((1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)):
            qx, qy = sx * self.hl, sy * self.hw
            corners = np.minimum(corners, _to_segment(qx, qy, lax, lay, dx, dy, length2))
        box = np.where(_crosses(lax, lay, dx, dy, self.hl, self.hw), 0.0, corners)
        disc = _to_segment(0.0, 0.0, lax, lay, dx, dy, length2) - self.hl
        return np.where(self.disc, disc, box)

    def _far(self, ax: Array, ay: Array, bx: Array, by: Array, clearance: float,
             from_start: bool) -> NDArray[np.bool_]:
        """Per segment and footprint (P x M): whether the segment keeps clear of it."""
        far = self.segment_distance(ax, ay, bx, by) >= clearance
        if from_start:
            start = self.point_distance(ax, ay)
            length = np.maximum(np.hypot(bx - ax, by - ay), 1e-12)
            t = np.minimum(AWAY / length, 1.0)
            nudged = self.point_distance(ax + (bx - ax) * t, ay + (by - ay) * t)
            touching = start < clearance
            away = (start > 0.0) & (nudged >= start - 1e-12)
            far = np.where(touching, away, far)
        return far

    def clear(self, ax: Array, ay: Array, bx: Array, by: Array, clearance: float,
              from_start: bool = False) -> NDArray[np.bool_]:
        """Which segments keep ``clearance`` from every footprint; ``from_start``: a start
        that touches something may move away from it."""
        if not len(self):
            return np.ones(len(ax), dtype=bool)
        return np.all(self._far(ax, ay, bx, by, clearance, from_start), axis=1)

    def free(self, px: Array, py: Array, clearance: float) -> NDArray[np.bool_]:
        """Which points keep ``clearance`` from every footprint."""
        if not len(self):
            return np.ones(len(px), dtype=bool)
        return np.all(self.point_distance(px, py) >= clearance, axis=1)

    def blockers(self, ax: float, ay: float, bx: float, by: float, clearance: float,
                 from_start: bool = False) -> list[str]:
        """The footprints the segment a-b comes too close to, nearest to ``a`` first."""
        if not len(self):
            return []
        a_x, a_y, b_x, b_y = (np.array([v]) for v in (ax, ay, bx, by))
        far = self._far(a_x, a_y, b_x, b_y, clearance, from_start)[0]
        start = self.point_distance(a_x, a_y)[0]
        hit = [i for i in range(len(self)) if not far[i]]
        return [self.items[i].name for i in sorted(hit, key=lambda i: (start[i], i))]


def _to_segment(qx: float | Array, qy: float | Array, ax: Array, ay: Array, dx: Array,
                dy: Array, length2: Array) -> Array:
    """Distance from point q to the segment a + t (dx, dy), t in [0, 1]."""
    t = np.clip(((qx - ax) * dx + (qy - ay) * dy) / length2, 0.0, 1.0)
    return np.hypot(ax + t * dx - qx, ay + t * dy - qy)


def _crosses(ax: Array, ay: Array, dx: Array, dy: Array, hl: Array, hw: Array
             ) -> NDArray[np.bool_]:
    """Whether the segment a + t d, t in [0, 1], meets the rectangle |x| <= hl, |y| <= hw
    (Liang-Barsky clipping)."""
    lo = np.zeros_like(ax)
    hi = np.ones_like(ax)
    inside = np.ones(ax.shape, dtype=bool)
    for a, d, h in ((ax, dx, hl), (ay, dy, hw)):
        flat = np.abs(d) < 1e-12
        inside &= ~flat | (np.abs(a) <= h)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            t1 = np.where(flat, -np.inf, (-h - a) / d)
            t2 = np.where(flat, np.inf, (h - a) / d)
        lo = np.maximum(lo, np.minimum(t1, t2))
        hi = np.minimum(hi, np.maximum(t1, t2))
    return inside & (lo <= hi)
