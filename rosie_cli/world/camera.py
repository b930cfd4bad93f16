"""Pictures of the scene for a person (``:snapshot``): what the robot's camera looks at, and the
world from above, rendered by pybullet's TinyRenderer (headless, in the scene's DIRECT
client). Each body is painted in its entity's colour, shaded as the renderer lit it; the
robot is drawn as its cylinder. This is for the human's eyes only: the agent never sees it
(its perception is ``perception.py``)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rosie_cli.world.scene import PARK_Z, WALL_ID, Scene
from rosie_cli.world.types import ViewVolume

WIDTH, HEIGHT = 400, 300
NEAR, FAR = 0.05, 60.0
TOP_FOV_DEG = 60.0
BACKGROUND = (200, 205, 215)
WALL = (150, 150, 150)
ROBOT = (255, 140, 0)
OTHER = (190, 170, 140)
#: the colours entities are said to have, as RGB
COLOURS: dict[str, tuple[int, int, int]] = {
    "red": (200, 40, 40), "green": (40, 160, 60), "blue": (40, 80, 200),
    "yellow": (230, 200, 40), "gray": (130, 130, 140), "grey": (130, 130, 140),
    "white": (240, 240, 240), "black": (30, 30, 30), "brown": (130, 80, 40),
    "orange": (240, 140, 30), "purple": (130, 50, 160), "pink": (240, 130, 170),
}


def robot_view(scene: Scene, view: ViewVolume) -> np.ndarray:
    """What the robot's camera looks at (its view volume's pose and vertical field)."""
    eye = (view.x, view.y, view.z)
    ahead = (math.cos(view.yaw) * math.cos(view.pitch), math.sin(view.yaw) * math.cos(view.pitch),
             math.sin(view.pitch))
    target = tuple(e + a for e, a in zip(eye, ahead))
    return _render(scene, eye, target, (0.0, 0.0, 1.0), math.degrees(view.vfov),
                   robot_drawn=False)


def top_view(scene: Scene) -> np.ndarray:
    """The whole world seen from above, north up, the robot drawn where it is."""
    boxes = [e.box for e in scene.entities.values()] + list(scene.wall_boxes)
    xs = [b.x for b in boxes] + [scene.robot.x]
    ys = [b.y for b in boxes] + [scene.robot.y]
    cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
    half = max(max(xs) - min(xs), (max(ys) - min(ys)) * WIDTH / HEIGHT) / 2 + 1.0
    height = half / math.tan(math.radians(TOP_FOV_DEG) / 2) * HEIGHT / WIDTH + 3.0
    return _render(scene, (cx, cy, height), (cx, cy, 0.0), (0.0, 1.0, 0.0), TOP_FOV_DEG,
                   robot_drawn=True)


def _render(scene: Scene, eye: Any, target: Any, up: Any, fov_deg: float,
            robot_drawn: bool) -> np.ndarray:
    """An RGB image (HEIGHT x WIDTH x 3, uint8) from ``eye`` looking at ``target``."""
    call = scene._call
    view = call("computeViewMatrix", eye, target, up)
    projection = call("computeProjectionMatrixFOV", fov_deg, WIDTH / HEIGHT, NEAR, FAR)
    robot = scene.robot
    if robot_drawn:
        scene._reset(scene._probe, (robot.x, robot.y, robot.height / 2), robot.yaw)
    try:
        _, _, rgba, _, seg = call("getCameraImage", WIDTH, HEIGHT, view, projection,
                                  renderer=scene._p.ER_TINY_RENDERER)
    finally:
        scene._reset(scene._probe, (0.0, 0.0, PARK_Z), 0.0)
    pixels = np.reshape(np.asarray(rgba, dtype=np.uint8), (HEIGHT, WIDTH, 4))[..., :3]
    bodies = np.reshape(np.asarray(seg, dtype=np.int64), (HEIGHT, WIDTH)) & ((1 << 24) - 1)
    return _painted(scene, pixels, np.where(np.asarray(seg) < 0, -1, bodies))


def _painted(scene: Scene, pixels: np.ndarray, bodies: np.ndarray) -> np.ndarray:
    """Each body's pixels in its entity's colour, shaded by the renderer's light."""
    shade = np.clip(pixels.mean(axis=2, keepdims=True) / 255.0, 0.35, 1.0)
    out = np.empty_like(pixels)
    out[...] = BACKGROUND
    for body in np.unique(bodies):
        if body < 0:
            continue
        mask = bodies == body
        out[mask] = (np.asarray(_colour(scene, int(body))) * shade[mask]).astype(np.uint8)
    return out


def _colour(scene: Scene, body: int) -> tuple[int, int, int]:
    if body == scene._probe:
        return ROBOT
    owner = scene._owner.get(body)
    if owner == WALL_ID:
        return WALL
    entity = scene.entities.get(owner or "")
    colour = entity.color if entity is not None else None
    return COLOURS.get(colour or "", OTHER)
