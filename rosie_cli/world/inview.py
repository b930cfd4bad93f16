"""Which of many points lie in a view volume, at once.

numpy decides every point that lies clearly inside or outside the volume; a point within
``MARGIN`` of one of its boundaries (the range, the camera's own axis, the edges of the two
fields of view) is decided by :meth:`ViewVolume.contains` itself, the one definition, so the
answer is that of the scalar test, point for point, however numpy rounds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from rosie_cli.world.types import ViewVolume

Point3 = tuple[float, float, float]

#: How near a boundary (m or radians) a point is handed to the scalar test: far more than
#: numpy's and math's results can differ by, far less than any distance in a world.
MARGIN = 1e-7
#: ``ViewVolume.contains``: nearer the camera's vertical than this, a point is in view
_AXIS = 1e-6


def contained(view: ViewVolume, points: Sequence[Point3]) -> list[bool]:
    """For each point, ``view.contains(*point)``."""
    if not points:
        return []
    p = np.asarray(points, dtype=float)
    dx, dy, dz = p[:, 0] - view.x, p[:, 1] - view.y, p[:, 2] - view.z
    horizontal = np.hypot(dx, dy)
    bearing = np.abs(np.mod(np.arctan2(dy, dx) - view.yaw + math.pi, 2 * math.pi) - math.pi)
    elevation = np.abs(np.arctan2(dz, horizontal) - view.pitch)
    inside = (horizontal <= view.max_range) & (
        (horizontal < _AXIS) | ((bearing <= view.hfov / 2) & (elevation <= view.vfov / 2)))
    near = ((np.abs(horizontal - view.max_range) <= MARGIN)
            | (np.abs(horizontal - _AXIS) <= MARGIN)
            | (np.abs(bearing - view.hfov / 2) <= MARGIN)
            | (np.abs(elevation - view.vfov / 2) <= MARGIN))
    out: list[bool] = inside.tolist()
    for i in np.flatnonzero(near).tolist():
        out[i] = view.contains(*points[i])
    return out
