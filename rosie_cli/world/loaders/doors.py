"""Door leaves from doorways: the box of a door that fills the gap in the walls.

A door is given by its doorway point and heading (the normal of the wall it is in, pointing
from one region into the other) and, optionally, its width. Without a width, the door fills
the gap: it reaches across the doorway, from the point, to the nearest wall on either side
(at most ``MAX_HALF_GAP`` each way; ``DEFAULT_WIDTH`` when no wall is found at all).
"""

from __future__ import annotations

import math

from rosie_cli.world.geometry import footprint_contains
from rosie_cli.world.spec import WallSpec
from rosie_cli.world.types import Box

DOOR_THICKNESS = 0.05
DOOR_HEIGHT = 2.1
DEFAULT_WIDTH = 1.0
MAX_HALF_GAP = 2.0
MIN_WIDTH = 0.4
_STEP = 0.01


def door_box(x: float, y: float, yaw: float, width: float | None,
             walls: tuple[WallSpec, ...]) -> Box:
    """The leaf of a door at the doorway point (x, y) facing ``yaw``."""
    if width is not None:
        return Box(x, y, DOOR_HEIGHT / 2, yaw, DOOR_THICKNESS, width, DOOR_HEIGHT)
    ux, uy = -math.sin(yaw), math.cos(yaw)
    boxes = [w.box() for w in walls]
    left = _free_run(x, y, ux, uy, boxes)
    right = _free_run(x, y, -ux, -uy, boxes)
    left = left if left is not None else right
    right = right if right is not None else left
    if left is None or right is None or left + right < MIN_WIDTH:
        left = right = DEFAULT_WIDTH / 2  # no gap to fill: a door of the usual width
    shift = (left - right) / 2
    return Box(x + ux * shift, y + uy * shift, DOOR_HEIGHT / 2, yaw, DOOR_THICKNESS,
               left + right, DOOR_HEIGHT)


def _free_run(x: float, y: float, ux: float, uy: float, walls: list[Box]) -> float | None:
    """How far from (x, y) along (ux, uy) the first wall begins (None: none within reach)."""
    steps = int(MAX_HALF_GAP / _STEP)
    for step in range(1, steps + 1):
        t = step * _STEP
        px, py = x + ux * t, y + uy * t
        if any(footprint_contains(px, py, wall) for wall in walls):
            return t  # the leaf reaches (to within a step) into the wall: no gap
    return None
