"""Perception: what the robot's camera sees now, with a view volume and occlusion.

An entity is perceived when it is in the robot's region (or is the held object), its centre
or at least a quarter of its nine sample points lie in the view volume, and at least a quarter
of the rays from the camera to its sample points in view reach it before anything else (or
reach the point unobstructed: the inside of a hollow thing). Before any sample point or ray,
a broad phase over every entity at once (numpy, :func:`may_be_in_view`) leaves out what lies
wholly outside the view volume, so a frame costs what is in view, not what is in the world.
The rays of one frame are cast together (in batches of at most what pybullet takes). The robot
has no body in the ray world and the held object's body is parked, so neither blocks a ray.
"""

from __future__ import annotations

import math

import numpy as np

from rosie_cli.world.clock import SimClock
from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import contains_point, sample_points
from rosie_cli.world.liquids import contents, part_of
from rosie_cli.world.scene import Scene
from rosie_cli.world.types import Box, Percept, PerceptFrame, RobotState, ViewVolume

CAMERA_HEIGHT = 1.25
CAMERA_HFOV = math.radians(100.0)
CAMERA_VFOV = math.radians(80.0)
CAMERA_RANGE = 8.0
CAMERA_PITCH = math.radians(-25.0)
VISIBLE_FRACTION = 0.25
SAMPLE_COUNT = 9
PLACE_MARGIN = 0.01
_ENOUGH_IN_VIEW = math.ceil(VISIBLE_FRACTION * SAMPLE_COUNT)
#: Slack of the broad phase (m and radians), so that rounding never leaves out a candidate.
_SLACK = 1e-6


def may_be_in_view(boxes: list[Box], view: ViewVolume) -> np.ndarray:
    """For each box, whether any point of it may lie in the view volume (a mask).

    Each box is taken as its bounding sphere; a box is left out only when that sphere is
    wholly beyond the range, or wholly outside the horizontal or the vertical field of view,
    so every box with a point in view is kept (a few more may be).
    """
    if not boxes:
        return np.zeros(0, dtype=bool)
    shape = np.array([(b.x, b.y, b.z, b.length, b.width, b.height) for b in boxes])
    dx, dy, dz = shape[:, 0] - view.x, shape[:, 1] - view.y, shape[:, 2] - view.z
    radius = 0.5 * np.sqrt((shape[:, 3:] ** 2).sum(axis=1)) + _SLACK
    flat = np.hypot(dx, dy)
    far = np.hypot(flat, dz)
    bearing = np.mod(np.arctan2(dy, dx) - view.yaw + math.pi, 2 * math.pi) - math.pi
    across = np.arcsin(np.minimum(radius / np.maximum(flat, _SLACK), 1.0))
    across = np.where(flat > radius, across, math.pi)
    upward = np.arcsin(np.minimum(radius / np.maximum(far, _SLACK), 1.0))
    upward = np.where(far > radius, upward, math.pi)
    elevation = np.arctan2(dz, flat)
    in_range = flat - radius <= view.max_range
    in_width = np.abs(bearing) - across <= view.hfov / 2 + _SLACK
    in_height = np.abs(elevation - view.pitch) - upward <= view.vfov / 2 + _SLACK
    return np.asarray(in_range & in_width & in_height)


def robot_state(scene: Scene) -> RobotState:
    """Proprioception: the robot's pose, region and gripper."""
    robot = scene.robot
    return RobotState(
        x=robot.x,
        y=robot.y,
        yaw=robot.yaw,
        waypoint=scene.robot_room(),
        grabbed=robot.held,
        radius=robot.radius,
        reach=robot.reach,
    )


class Perception:
    """The robot's camera and the percepts it produces."""

    def __init__(self, scene: Scene, clock: SimClock) -> None:
        self._scene = scene
        self._clock = clock

    def view(self) -> ViewVolume:
        robot = self._scene.robot
        return ViewVolume(
            robot.x, robot.y, CAMERA_HEIGHT, robot.yaw,
            CAMERA_HFOV, CAMERA_VFOV, CAMERA_RANGE, CAMERA_PITCH,
        )

    def now_s(self) -> float:
        """The simulated time (the robot's own clock, not a percept)."""
        return self._clock.now_s

    def seconds_of_day(self) -> float:
        """The time of day on the robot's clock (``!set-time`` sets it), in seconds."""
        return self._clock.seconds_of_day()

    def frame(self) -> PerceptFrame:
        """One perceptual update: the robot, the view volume and everything visible now."""
        view = self.view()
        visible = self._visible(self._candidates(view), view)
        held = self._scene.robot.held
        if held is not None:
            visible.add(held)
        percepts = tuple(self._percept(self._scene.entities[i]) for i in sorted(visible))
        return PerceptFrame(self._clock.now_s, robot_state(self._scene), view, percepts)

    def visible_ids(self) -> set[str]:
        """Ids of the entities perception would report now."""
        view = self.view()
        visible = self._visible(self._candidates(view), view)
        if self._scene.robot.held is not None:
            visible.add(self._scene.robot.held)
        return visible

    def is_visible(self, entity_id: str) -> bool:
        """Whether perception would report this entity now."""
        if entity_id == self._scene.robot.held:
            return True
        entity = self._scene.entities.get(entity_id)
        if entity is None or self._scene.robot_room() not in self._scene.rooms_of(entity_id):
            return False
        return entity_id in self._visible([entity], self.view())

    def line_of_sight(self, box: Box) -> float:
        """Fraction of rays from the camera to the place's sample points that get there.

        A ray counts as getting there when nothing blocks it before it enters the place;
        whatever is inside the place does not count as blocking.
        """
        view = self.view()
        camera = (view.x, view.y, view.z)
        points = sample_points(box)
        hits = self._scene.cast([camera] * len(points), points)
        clear = sum(1 for hit in hits
                    if hit.entity is None or contains_point(box, hit.position, PLACE_MARGIN))
        return clear / len(points)

    def in_view(self, box: Box) -> bool:
        """Whether the box centre lies in the view volume (occlusion ignored)."""
        return self.view().contains(box.x, box.y, box.z)

    # ------------------------------------------------------------------ internals

    def _candidates(self, view: ViewVolume) -> list[Entity]:
        """What may be seen: in the robot's region, not held, and not wholly out of view."""
        scene = self._scene
        room = scene.robot_room()
        others = [e for i, e in scene.entities.items() if i != scene.robot.held]
        near = may_be_in_view([e.visual_box() for e in others], view)
        return [e for e, kept in zip(others, near, strict=True)
                if kept and room in scene.rooms_of(e.id)]

    def _visible(self, candidates: list[Entity], view: ViewVolume) -> set[str]:
        camera = (view.x, view.y, view.z)
        ends: list[tuple[float, float, float]] = []
        owners: list[str] = []
        cast: dict[str, int] = {}
        for entity in candidates:
            samples = sample_points(entity.visual_box())
            points = [p for p in samples if view.contains(*p)]
            if view.contains(*samples[0]) or len(points) >= _ENOUGH_IN_VIEW:
                ends.extend(points)
                owners.extend([entity.id] * len(points))
                cast[entity.id] = len(points)
        hits = self._scene.cast([camera] * len(ends), ends)
        reached: dict[str, int] = {}
        for owner, hit in zip(owners, hits, strict=True):
            # what someone holds is part of how they look: it does not hide them
            if hit.entity is None or hit.entity == owner or \
                    self._scene.holder_of(hit.entity) == owner:
                reached[owner] = reached.get(owner, 0) + 1
        return {owner for owner, count in reached.items()
                if count >= max(1, math.ceil(VISIBLE_FRACTION * cast[owner] - 1e-9))}

    def _room(self, entity_id: str) -> str | None:
        """The region the entity is seen in: the robot's, for a door between it and another."""
        here, rooms = self._scene.robot_room(), self._scene.rooms_of(entity_id)
        return here if here in rooms else self._scene.room_of(entity_id)

    def _percept(self, entity: Entity) -> Percept:
        return Percept(
            id=entity.id,
            category=entity.category,
            box=entity.box,
            color=entity.color,
            shape=entity.shape,
            name=entity.name,
            states=entity.states(),
            modifiers=entity.modifiers,
            room=self._room(entity.id),
            held_by=self._scene.holder_of(entity.id),
            contents=contents(entity),
            part_of=part_of(self._scene, entity),
        )
