"""Which rays from the camera surely reach their thing, and which are surely blocked, decided
in numpy from the boxes of the ray world before pybullet's ray test (issue 14).

Every body the scene creates is mirrored here as the boxes of its collision shape (a box; the
panels of a hollow thing; a person's cylinder as the box round it and the box within it),
where the scene last put it (a box longer than ``PIECE``, a wall, as pieces side by side). A
ray from the camera to a sample point of a thing *reaches* it when pybullet's first hit is
that thing, something a person it is holds, or nothing (``world/sightlines.py``). For a ray,
with those bodies whose hit counts as reaching:

- it *reaches* when no other body's box, grown by ``EPSILON``, meets it: pybullet's hits lie
  on a shape (exactly for boxes, within 1e-4 m for cylinders, as measured; its convex cast
  stops within 1 mm), so its first hit is one of those bodies, or nothing;
- it is *blocked* when, from outside another body's grown box, it enters that body's box
  shrunk by ``EPSILON`` before it meets any grown box of those bodies: the shrunk box lies
  within the shape, so pybullet hits that body at least ``EPSILON`` before any of them (a ray
  that starts inside a body does not hit it, hence the camera outside);
- otherwise it is not decided here, and is cast.

So every ray decided here is decided as pybullet would; ``tests/world/test_occluders.py``
compares the two. Which boxes can meet which rays is a broad phase over cones from the camera:
a ray to a point of a thing lies in the cone round the bounding sphere of that thing's ray
ends, and a box can meet it only if the cone round its own bounding sphere overlaps that one,
no farther away than the thing's far side.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from itertools import chain

import numpy as np

Vec = tuple[float, float, float]

#: How far (m) a box is grown to say no ray can hit it, and shrunk to say a ray surely does:
#: far more than pybullet's error on a hit (1e-4 m) and the scene's rounding of shape sizes
#: (``Scene._box_shape``, 1e-5 m), far less than the sizes and gaps of things.
EPSILON = 0.005
#: The longest side (m) of a box of the broad phase: longer ones are cut in pieces.
PIECE = 2.0
#: Slack of the broad phase (m), so that rounding never leaves out a box.
_SLACK = 1e-6
#: ... and of its cosines
_ROUNDING = 1e-9

REACHES, BLOCKED, UNDECIDED = 1, 0, -1
"""What :meth:`Occluders.decide` says of a ray."""


@dataclass(frozen=True)
class Child:
    """One box of a body's collision shape, in the body's frame: the half extents of the box
    round it (``outer``) and of a box within it (``inner``), and its centre."""

    outer: Vec
    inner: Vec
    centre: Vec = (0.0, 0.0, 0.0)


def box_child(half: Vec, centre: Vec = (0.0, 0.0, 0.0)) -> Child:
    return Child(half, half, centre)


def cylinder_child(radius: float, height: float) -> Child:
    """An upright cylinder: the square round it and the one within it."""
    inner = radius / math.sqrt(2.0)
    return Child((radius, radius, height / 2), (inner, inner, height / 2))


def _pieces(child: Child) -> list[Child]:
    """A box longer or wider than ``PIECE`` as pieces no longer than that side by side (the
    same box grown, the pieces within it shrunk; smaller spheres round them)."""
    (hx, hy, hz), (x, y, z) = child.outer, child.centre
    if child.inner != child.outer or max(hx, hy) <= PIECE / 2:
        return [child]
    nx, ny = math.ceil(2 * hx / PIECE), math.ceil(2 * hy / PIECE)
    half = (hx / nx, hy / ny, hz)
    return [box_child(half, (x - hx + (2 * i + 1) * half[0], y - hy + (2 * j + 1) * half[1], z))
            for i in range(nx) for j in range(ny)]


@dataclass
class _Body:
    children: tuple[Child, ...]
    position: Vec
    yaw: float
    #: its rows, once built
    start: int = 0
    stop: int = 0


class _Rows:
    """Every mirrored box, one row each (in columns): where it is and how it is turned, its
    half extents grown and shrunk by ``EPSILON``, its bounding sphere's radius, its owner."""

    def __init__(self, bodies: Mapping[int, _Body], owners: Mapping[int, str]) -> None:
        kept = [(b, body) for b, body in sorted(bodies.items()) if b in owners]
        self.index: dict[str, int] = {}
        owner: list[int] = []
        for b, body in kept:
            body.start = len(owner)
            pieces = sum(len(_pieces(child)) for child in body.children)
            owner += [self.index.setdefault(owners[b], len(self.index))] * pieces
            body.stop = len(owner)
        children = [piece for _, body in kept for child in body.children
                    for piece in _pieces(child)]
        self.owner = np.array(owner, dtype=np.int64)
        self.local = np.array([c.centre for c in children], dtype=float).reshape(-1, 3)
        outer = np.array([c.outer for c in children], dtype=float).reshape(-1, 3) + EPSILON
        inner = np.array([c.inner for c in children], dtype=float).reshape(-1, 3) - EPSILON
        inner[inner.min(axis=1) <= 0.0] = np.nan  # too thin to shrink: never surely entered
        self.outer, self.inner = outer.T.copy(), inner.T.copy()
        self.radius = np.sqrt((outer ** 2).sum(axis=1)) + _SLACK
        self.centre = np.zeros((3, len(owner)))
        self.cos, self.sin = np.ones(len(owner)), np.zeros(len(owner))
        for _, body in kept:
            self.place(body)

    def place(self, body: _Body) -> None:
        c, s = math.cos(body.yaw), math.sin(body.yaw)
        rows = slice(body.start, body.stop)
        local = self.local[rows]
        self.centre[0, rows] = body.position[0] + c * local[:, 0] - s * local[:, 1]
        self.centre[1, rows] = body.position[1] + s * local[:, 0] + c * local[:, 1]
        self.centre[2, rows] = body.position[2] + local[:, 2]
        self.cos[rows], self.sin[rows] = c, s


class Occluders:
    """The ray world's boxes (every body whose ``owners`` entry names what it is of)."""

    def __init__(self, owners: Mapping[int, str]) -> None:
        self._owners = owners
        self._bodies: dict[int, _Body] = {}
        self._rows: _Rows | None = None

    def add(self, body: int, children: Sequence[Child], position: Vec, yaw: float) -> None:
        """A body was created there, with those boxes."""
        self._bodies[body] = _Body(tuple(children), position, yaw)
        self._rows = None

    def place(self, body: int, position: Vec, yaw: float) -> None:
        """A body was put there."""
        known = self._bodies.get(body)
        if known is None:
            return
        known.position, known.yaw = position, yaw
        if self._rows is not None and known.stop > known.start:
            self._rows.place(known)

    def boxes(self) -> int:
        """How many boxes the ray world has (as the broad phase cuts them)."""
        return len(self.rows().owner)

    def rows(self) -> _Rows:
        if self._rows is None:
            self._rows = _Rows(self._bodies, self._owners)
        return self._rows

    def decide(self, camera: Vec, ends: Sequence[Vec], runs: Sequence[tuple[str, int]],
               holders: Mapping[str, str]) -> np.ndarray:
        """For each ray from the camera to an end: ``REACHES``, ``BLOCKED`` or ``UNDECIDED``.
        ``runs``: whose points the ends are, in order (an owner and how many of its ends come
        next). A ray reaches its owner when pybullet's first hit is the owner, something
        ``holders`` says the owner holds, or nothing."""
        rows = self.rows()
        if not ends or not len(rows.owner):
            return np.full(len(ends), REACHES)
        c = np.array(camera, dtype=float)
        p = np.fromiter(chain.from_iterable(ends), float, 3 * len(ends)).reshape(-1, 3).T
        count = np.array([n for _, n in runs], dtype=np.int64)
        first = np.cumsum(count) - count
        ray, box = _pairs(c, p, first, count, rows)
        holder = np.full(len(rows.index), -2, dtype=np.int64)
        for thing, person in holders.items():
            if thing in rows.index and person in rows.index:
                holder[rows.index[thing]] = rows.index[person]
        who = np.repeat(np.array([rows.index.get(o, -1) for o, _ in runs], dtype=np.int64),
                        count)[ray]
        mine = rows.owner[box]
        own = (mine == who) | (holder[mine] == who)
        start, step, grown, outside = _grown(c, (p - c[:, None])[:, ray], rows, box)
        meets = grown <= 1.0
        other = np.bincount(ray[meets & ~own], minlength=len(ends)) > 0
        reached = np.full(len(ends), np.inf)
        np.minimum.at(reached, ray[own], grown[own])
        suspect = np.flatnonzero(meets & ~own & outside)
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            s_in, s_out = _slab(start[:, suspect], step[:, suspect], rows.inner[:, box[suspect]])
        surely = s_in < np.minimum(s_out, 1.0)
        blocker = np.full(len(ends), np.inf)
        np.minimum.at(blocker, ray[suspect[surely]], s_in[surely])
        return np.where(other, np.where(blocker < reached, BLOCKED, UNDECIDED), REACHES)


def _cones(c: np.ndarray, centre: np.ndarray,
           radius: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Unit directions (3 x n) from the camera to spheres, their distances, and the cosine and
    sine of the half angle of the cone round each (``nan``: a sphere round the camera)."""
    towards = centre - c[:, None]
    far = np.sqrt(towards[0] ** 2 + towards[1] ** 2 + towards[2] ** 2)
    unit = towards / np.maximum(far, _SLACK)
    sine = np.where(far > radius, radius / np.maximum(far, _SLACK), np.nan)
    return unit, far, np.sqrt(1.0 - sine ** 2), sine


def _pairs(c: np.ndarray, p: np.ndarray, first: np.ndarray, count: np.ndarray,
           rows: _Rows) -> tuple[np.ndarray, np.ndarray]:
    """(ray, box) for every box that may meet a ray: by the cones round each run of rays'
    ends and round each box, of boxes no farther than the run's far side."""
    group = np.repeat(np.arange(len(first)), count)
    centre = np.add.reduceat(p, first, axis=1) / count
    spread = np.sqrt(((p - centre[:, group]) ** 2).sum(axis=0))
    reach = np.maximum.reduceat(spread, first) + _SLACK
    g_unit, g_far, g_cos, g_sin = _cones(c, centre, reach)
    near = _near(c, rows, g_unit, g_sin, (g_far + reach).max())
    b_unit, b_far, b_cos, b_sin = _cones(c, rows.centre[:, near], rows.radius[near])
    limit = np.outer(g_cos, b_cos) - np.outer(g_sin, b_sin)  # cos of the sum of half angles
    close = ~(g_unit.T @ b_unit < limit - _ROUNDING)  # nan (a cone round the camera): close
    close &= (b_far - rows.radius[near])[None, :] <= (g_far + reach)[:, None]
    g, b = np.divmod(np.flatnonzero(close), len(near))
    times = count[g]
    within = np.arange(times.sum()) - np.repeat(np.cumsum(times) - times, times)
    return np.repeat(first[g], times) + within, np.repeat(near[b], times)


def _near(c: np.ndarray, rows: _Rows, g_unit: np.ndarray, g_sin: np.ndarray,
          farthest: float) -> np.ndarray:
    """The boxes no farther than ``farthest`` whose cones meet the cone round all the runs'
    cones (about their mean direction), or all of them no farther for a run's cone round
    the camera."""
    b_unit, b_far, _, b_sin = _cones(c, rows.centre, rows.radius)
    near = b_far - rows.radius <= farthest
    axis = g_unit.sum(axis=1)
    length = math.sqrt(float(axis @ axis))
    if np.isnan(g_sin).any() or length < 0.5:
        return np.flatnonzero(near)
    axis /= length
    widest = float((np.arccos(np.clip(axis @ g_unit, -1.0, 1.0)) + np.arcsin(g_sin)).max())
    apart = np.arccos(np.clip(axis @ b_unit, -1.0, 1.0)) - np.arcsin(b_sin)
    return np.flatnonzero(near & ~(apart > widest + _SLACK))


def _grown(c: np.ndarray, towards: np.ndarray, rows: _Rows, box: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """For each (ray, box) pair (the ray from the camera ``towards`` its end): the ray's start
    and step in the box's frame, where (as a fraction of the ray) it first meets the grown
    box (``inf`` if it does not), and whether it starts outside that box."""
    start = _local(c[:, None] - rows.centre, rows.cos, rows.sin)[:, box]
    step = _local(towards, rows.cos[box], rows.sin[box])
    step[np.abs(step) < 1e-200] = 1e-200  # along a face: never nan, however it lies
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        g_in, g_out = _slab(start, step, rows.outer[:, box], thin=False)
    entry = np.maximum(g_in, 0.0)
    return start, step, np.where(entry <= np.minimum(g_out, 1.0), entry, np.inf), g_in > 0.0


def _local(offset: np.ndarray, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
    """Offsets (3 x n) from boxes' centres in the boxes' own frames (turned by minus their
    yaw)."""
    x, y = offset[0], offset[1]
    return np.stack([cos * x + sin * y, cos * y - sin * x, offset[2]])


def _slab(start: np.ndarray, step: np.ndarray, half: np.ndarray,
          thin: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Where each line ``start + t * step`` enters and leaves the box of those half extents
    about the origin (``thin``: ``nan`` half extents may be among them, never entered)."""
    inverse = 1.0 / step
    low, high = (-half - start) * inverse, (half - start) * inverse
    near, far = np.minimum(low, high), np.maximum(low, high)
    t_in = np.maximum(np.maximum(near[0], near[1]), near[2])
    t_out = np.minimum(np.minimum(far[0], far[1]), far[2])
    if not thin:
        return t_in, t_out
    return np.where(np.isnan(t_in), np.inf, t_in), np.where(np.isnan(t_out), -np.inf, t_out)
