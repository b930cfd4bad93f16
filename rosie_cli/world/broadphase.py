"""Broad phases for the spatial relations: which pairs of boxes can be related at all.

The narrow tests (``geometry.is_on``, ``geometry.is_in``, ``geometry.overlap_fraction``) are
exact; what is here only leaves out pairs those tests would reject, so that relating ``n``
boxes costs about ``n log n`` rather than ``n * n`` tests, and gives the very same pairs, in
the same order, as testing every pair:

- :func:`centres_over`: a uniform grid over the footprints' bounding rectangles, queried at
  each box's centre (``is_on`` and ``is_in`` both need the centre over the footprint);
- :func:`aabbs_meeting`: for two lists of boxes, the pairs whose axis-aligned bounds share a
  volume (``overlap_fraction`` is 0 for every other pair), sorted along x and swept.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right

import numpy as np

from rosie_cli.world.types import Box

SLACK = 1e-5
"""A hair to spare (m) round a footprint's bounding rectangle (as ``geometry`` had it)."""

_MARGIN = 1e-9
"""What the grid and the sweep add round each interval, so that rounding never loses a pair
the exact test would keep."""

_MAX_CELLS = 64
"""A footprint over more grid cells than this is tested against every centre instead."""

_MIN_PAIRS, _MAX_PAIRS = 1 << 11, 1 << 18
"""The fewest and most pairs :func:`aabbs_meeting` tests all at once."""


def centres_over(boxes: list[Box]) -> list[list[int]]:
    """For each box, the indices (ascending) of the boxes it might be on or in: those whose
    footprint's bounding rectangle holds its centre, with ``SLACK`` to spare.

    The footprints are put in the cells of a uniform grid (as wide as a typical footprint)
    they cover, and each centre is tested only against the boxes of its own cell and the few
    that cover too many cells to be put in them; all with numpy, sorting by cell.
    """
    if not boxes:
        return []
    bounds = np.array([(b.x, b.y, *b.half_extents_xy()) for b in boxes])
    x, y = bounds[:, 0], bounds[:, 1]
    hx, hy = bounds[:, 2] + SLACK, bounds[:, 3] + SLACK
    cell = max(_median(np.maximum(bounds[:, 2], bounds[:, 3])) * 2, 0.05)
    i0, i1 = _span(x, hx, cell)
    j0, j1 = _span(y, hy, cell)
    count = (i1 - i0 + 1) * (j1 - j0 + 1)
    small = np.flatnonzero(count <= _MAX_CELLS)
    owner = np.repeat(small, count[small])
    first = np.cumsum(count[small]) - count[small]
    within = np.arange(len(owner)) - np.repeat(first, count[small])
    rows = np.repeat(j1[small] - j0[small] + 1, count[small])
    keys = _key(i0[owner] + within // rows, j0[owner] + within % rows)
    order = np.argsort(keys, kind="stable")
    keys, owner = keys[order], owner[order]
    here = _key(np.floor(x / cell).astype(np.int64), np.floor(y / cell).astype(np.int64))
    begin, end = np.searchsorted(keys, here, "left"), np.searchsorted(keys, here, "right")
    sizes = end - begin
    a = np.repeat(np.arange(len(boxes)), sizes)
    b = owner[np.repeat(begin - np.cumsum(sizes) + sizes, sizes) + np.arange(len(a))]
    big = np.flatnonzero(count > _MAX_CELLS)
    a = np.concatenate([a, np.repeat(np.arange(len(boxes)), len(big))])
    b = np.concatenate([b, np.tile(big, len(boxes))])
    keep = (np.abs(x[a] - x[b]) <= hx[b]) & (np.abs(y[a] - y[b]) <= hy[b])
    a, b = a[keep], b[keep]
    pairs = np.lexsort((b, a))
    a, b = a[pairs], b[pairs]
    cuts = np.searchsorted(a, np.arange(len(boxes) + 1))
    flat = b.tolist()
    return [flat[cuts[k]:cuts[k + 1]] for k in range(len(boxes))]


def _median(values: np.ndarray) -> float:
    """``np.median`` of a non-empty 1-D array of finite numbers, the same float, without
    the import of ``numpy.ma`` its NaN check costs (40 ms, at start-up)."""
    ordered = np.sort(values)
    half = len(ordered) // 2
    if len(ordered) % 2:
        return float(ordered[half])
    return float((ordered[half - 1] + ordered[half]) / 2)


def _span(centre: np.ndarray, half: np.ndarray, cell: float) -> tuple[np.ndarray, np.ndarray]:
    """The first and last grid cells (along one axis) each interval covers."""
    return (np.floor((centre - half - _MARGIN) / cell).astype(np.int64),
            np.floor((centre + half + _MARGIN) / cell).astype(np.int64))


def _key(i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """One integer per grid cell."""
    return i * (1 << 31) + j


def aabbs_meeting(first: list[Box], second: list[Box]) -> list[list[int]]:
    """For each box of ``first``, the indices (ascending) of the boxes of ``second`` whose
    axis-aligned bounds share a positive volume with its own (the only pairs whose
    ``overlap_fraction`` either way is above 0): every pair at once with numpy (the same
    float minimum, maximum and difference as one by one), or swept along x when there are
    too few pairs for numpy to pay or too many for memory."""
    if not first or not second:
        return [[] for _ in first]
    if not _MIN_PAIRS <= len(first) * len(second) <= _MAX_PAIRS:
        return _swept(first, second)
    a = np.array([(*lo, *hi) for lo, hi in (b.aabb() for b in first)])
    b = np.array([(*lo, *hi) for lo, hi in (b.aabb() for b in second)])
    meet = np.ones((len(first), len(second)), dtype=bool)
    for k in range(3):
        meet &= np.minimum(a[:, None, k + 3], b[None, :, k + 3]) - \
            np.maximum(a[:, None, k], b[None, :, k]) > 0
    rows, columns = np.divmod(np.flatnonzero(meet), len(second))
    cuts = np.searchsorted(rows, np.arange(len(first) + 1)).tolist()
    flat = columns.tolist()
    return [flat[cuts[i]:cuts[i + 1]] for i in range(len(first))]


def _swept(first: list[Box], second: list[Box]) -> list[list[int]]:
    """:func:`aabbs_meeting`, the boxes of ``second`` sorted along x and swept."""
    low = [b.aabb() for b in second]
    order = sorted(range(len(second)), key=lambda j: low[j][0][0])
    starts = [low[j][0][0] for j in order]
    widest = max(hi[0] - lo[0] for lo, hi in low)
    out = []
    for a in first:
        (ax0, ay0, az0), (ax1, ay1, az1) = a.aabb()
        begin = bisect_left(starts, ax0 - widest - _MARGIN)
        end = bisect_right(starts, ax1 + _MARGIN)
        out.append(sorted(
            j for j in order[begin:end]
            if min(ax1, low[j][1][0]) - max(ax0, low[j][0][0]) > 0
            and min(ay1, low[j][1][1]) - max(ay0, low[j][0][1]) > 0
            and min(az1, low[j][1][2]) - max(az0, low[j][0][2]) > 0))
    return out
