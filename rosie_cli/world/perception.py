"""Perception: what the robot's camera sees now, with a view volume and occlusion.

An entity is perceived when it is in the robot's region (or is the held object), its centre
or at least a quarter of its nine sample points lie in the view volume, and at least a quarter
of the rays from the camera to its sample points in view reach it before anything else (or
reach the point unobstructed: the inside of a hollow thing). Before any sample point or ray,
a broad phase over every entity at once (numpy, :func:`may_be_in_view`) leaves out what lies
wholly outside the view volume, so a frame costs what is in view, not what is in the world.
The rays of one frame are cast together (in batches of at most what pybullet takes); exact
perception, which needs only what is seen and not how much of it, casts first as many of each
thing's rays as it needs to be seen and the others only for a thing one of those did not
reach (each ray's hit is the same whichever batch it is in, so what is seen is too). The robot
has no body in the ray world and the held object's body is parked, so neither blocks a ray.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from rosie_cli.world.clock import SimClock
from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import Point3, contains_point, footprint_contains, sample_points
from rosie_cli.world.inview import contained
from rosie_cli.world.liquids import contents, part_of
from rosie_cli.world.measuring import measures
from rosie_cli.world.scene import Scene
from rosie_cli.world.sightlines import Sightlines
from rosie_cli.world.spec import CameraSpec, PerceptionSpec
from rosie_cli.world.tracking import Tracker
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


def _needed(cast: int) -> int:
    """How many of the rays cast to a thing must reach it for it to be seen."""
    return max(1, math.ceil(VISIBLE_FRACTION * cast - 1e-9))


def may_be_in_view(boxes: list[Box], view: ViewVolume) -> np.ndarray:
    """For each box, whether any point of it may lie in the view volume (a mask).

    Each box is taken as its bounding sphere; a box is left out only when that sphere is
    wholly beyond the range, or wholly outside the horizontal or the vertical field of view,
    so every box with a point in view is kept (a few more may be).
    """
    if not boxes:
        return np.zeros(0, dtype=bool)
    return _spheres_in_view(_shapes(boxes), view)


def _shapes(boxes: list[Box]) -> np.ndarray:
    return np.array([(b.x, b.y, b.z, b.length, b.width, b.height) for b in boxes])


def _spheres_in_view(shape: np.ndarray, view: ViewVolume) -> np.ndarray:
    """:func:`may_be_in_view` of boxes given as rows of (x, y, z, length, width, height)."""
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


def fixed_view(camera: CameraSpec) -> ViewVolume:
    """The view volume of a camera fixed in the world, looking from ``at`` to ``look``."""
    (x, y, z), (lx, ly, lz) = camera.at, camera.look
    flat = math.hypot(lx - x, ly - y)
    return ViewVolume(x, y, z, math.atan2(ly - y, lx - x), CAMERA_HFOV, CAMERA_VFOV,
                      CAMERA_RANGE, math.atan2(lz - z, flat))


class Perception:
    """The robot's camera (or the world's fixed one) and the percepts it produces.

    With noisy perception a :class:`~rosie_cli.world.tracking.Tracker` turns what the camera
    sees into percepts under ids of its own, with its segmentation and tracking errors; the
    robot's commands name those ids (:meth:`world_id`). With ``attend`` (domain D3), only the
    things on one thing of that category are in view at a time: the one the arm last used.
    """

    def __init__(self, scene: Scene, clock: SimClock, spec: PerceptionSpec | None = None,
                 tracker: Tracker | None = None) -> None:
        self._scene = scene
        self._clock = clock
        self.spec = spec or PerceptionSpec()
        self.tracker = tracker
        self.noisy = tracker is not None
        self._fixed = fixed_view(self.spec.camera) if self.spec.camera is not None else None
        attendable = sorted(i for i, e in scene.entities.items()
                            if self.spec.attend is not None and e.category == self.spec.attend)
        #: the one thing of the attended category whose contents are in view
        self.attended: str | None = attendable[0] if attendable else None
        #: the boxes of the last frame's broad phase, and their rows
        self._shape: tuple[list[Box], np.ndarray] = ([], np.zeros((0, 6)))
        #: each thing's sample points, with the box they are of
        self._samples: dict[str, tuple[Box, list[Point3]]] = {}
        #: the robot's camera's view volume, as last asked for (the same while it stays)
        self._view: ViewVolume | None = None

    def view(self) -> ViewVolume:
        if self._fixed is not None:
            return self._fixed
        robot = self._scene.robot
        last = self._view
        if last is None or not (last.x is robot.x and last.y is robot.y
                                and last.yaw is robot.yaw):  # the very floats, signed zeros
            last = self._view = ViewVolume(robot.x, robot.y, CAMERA_HEIGHT, robot.yaw,
                                           CAMERA_HFOV, CAMERA_VFOV, CAMERA_RANGE,
                                           CAMERA_PITCH)
        return last

    # ---- the perception layer's ids ---------------------------------------------------
    def world_id(self, percept_id: str | None) -> str | None:
        """The thing a percept id stands for, as the arm's controller grasps it (itself with
        exact perception; None for a percept of nothing)."""
        if self.tracker is None or percept_id is None:
            return percept_id
        return self.tracker.world_of(percept_id)

    def percept_id(self, world_id: str | None) -> str | None:
        """The id perception reports a thing under now (None if it has none)."""
        if self.tracker is None or world_id is None:
            return world_id
        return self.tracker.track_of(world_id)

    def grasped(self, percept_id: str) -> None:
        """The arm grasped what that percept is of (its track goes on in the gripper)."""
        if self.tracker is not None:
            self.tracker.grasped(percept_id)

    def move_anchor(self, percept_id: str, box: Box) -> None:
        """The agent put that thing there (ch. 5.2.2: move-anchor)."""
        if self.tracker is not None:
            self.tracker.move_anchor(percept_id, box)

    def change_anchor_id(self, new: str, old: str) -> None:
        """That percept is the anchor ``old`` (change-anchor-id)."""
        if self.tracker is not None:
            self.tracker.change_anchor_id(new, old)

    def merge_anchors(self, keep: str, others: tuple[str, ...]) -> None:
        """Those percepts are parts of ``keep`` (merge-anchors)."""
        if self.tracker is not None:
            self.tracker.merge_anchors(keep, others)

    def attend_to(self, world_id: str) -> None:
        """The arm used this thing (or what stands on one): that one of the attended category
        is the one in view now."""
        if self.spec.attend is None or world_id not in self._scene.entities:
            return
        box = self._scene.entities[world_id].box
        under = self._attendable_under(box)
        if self._scene.entities[world_id].category == self.spec.attend:
            self.attended = world_id
        elif under is not None:
            self.attended = under

    def _attendable_under(self, box: Box) -> str | None:
        """The thing of the attended category whose footprint holds the box's centre."""
        for i, e in sorted(self._scene.entities.items()):
            if e.category == self.spec.attend and box.z >= e.box.bottom and \
                    footprint_contains(box.x, box.y, e.box):
                return i
        return None

    def _attended_away(self, entity: Entity) -> bool:
        """It stands on a thing of the attended category other than the one in view."""
        if self.spec.attend is None or entity.category == self.spec.attend:
            return False
        under = self._attendable_under(entity.box)
        return under is not None and under != self.attended

    def now_s(self) -> float:
        """The simulated time (the robot's own clock, not a percept)."""
        return self._clock.now_s

    def seconds_of_day(self) -> float:
        """The time of day on the robot's clock (``!set-time`` sets it), in seconds."""
        return self._clock.seconds_of_day()

    def frame(self) -> PerceptFrame:
        """One perceptual update: the robot, the view volume and everything visible now."""
        view = self.view()
        candidates = self._candidates(view)
        # what is seen, with the fraction of it seen (the tracker's; exact perception needs
        # only what is seen)
        seen = self._visible(candidates, view) if self.noisy else \
            dict.fromkeys(sorted(self._sighted(candidates, view)), 1.0)
        held = self._scene.robot.held
        if held is not None:
            seen[held] = 1.0
        percepts = tuple(self._percept(self._scene.entities[i]) for i in sorted(seen))
        robot = robot_state(self._scene)
        if self.tracker is not None:
            percepts = self.tracker.update(self._clock.now_s, percepts, seen, held)
            robot = replace(robot, grabbed=self.percept_id(held))
        return PerceptFrame(self._clock.now_s, robot, view, percepts)

    def visible_ids(self) -> set[str]:
        """Ids of the entities perception would report now (world ids)."""
        view = self.view()
        visible = self._sighted(self._candidates(view), view)
        if self._scene.robot.held is not None:
            visible.add(self._scene.robot.held)
        return visible

    def is_visible(self, entity_id: str) -> bool:
        """Whether perception would report this entity now."""
        if entity_id == self._scene.robot.held:
            return True
        entity = self._scene.entities.get(entity_id)
        if entity is None or self._scene.robot_room() not in self._scene.rooms_of(entity_id) \
                or self._attended_away(entity):
            return False
        return entity_id in self._sighted([entity], self.view())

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
        """Whether the box centre lies in the view volume (occlusion ignored), and not on a
        thing of the attended category other than the one in view."""
        if self.spec.attend is not None:
            under = self._attendable_under(box)
            if under is not None and under != self.attended and \
                    box.bottom >= self._scene.entities[under].box.top - 0.005:
                return False
        return self.view().contains(box.x, box.y, box.z)

    # ------------------------------------------------------------------ internals

    def _candidates(self, view: ViewVolume) -> list[Entity]:
        """What may be seen: in the robot's region, not held, and not wholly out of view."""
        scene = self._scene
        room = scene.robot_room()
        others = [e for i, e in scene.entities.items() if i != scene.robot.held]
        boxes = [e.visual_box() for e in others]
        if not boxes:
            return []
        if boxes != self._shape[0]:  # something moved, or came or went: rows again
            self._shape = (boxes, _shapes(boxes))
        near: list[bool] = _spheres_in_view(self._shape[1], view).tolist()
        return [e for e, kept in zip(others, near, strict=True)
                if kept and room in scene.rooms_of(e.id) and not self._attended_away(e)]

    def _visible(self, candidates: list[Entity], view: ViewVolume) -> dict[str, float]:
        """What is seen, with the fraction of its rays in view that reach it."""
        rays = self._rays(candidates, view)
        lines = Sightlines(self._scene, (view.x, view.y, view.z), rays)
        reached = lines.counts([(k, 0, len(points)) for k, (_, points) in enumerate(rays)])
        return {owner: count / len(points) for (owner, points), count in zip(rays, reached,
                                                                             strict=True)
                if count >= _needed(len(points))}

    def _sighted(self, candidates: list[Entity], view: ViewVolume) -> set[str]:
        """What is seen (the keys of :meth:`_visible`), casting fewer rays: first as many of
        each thing's as it needs; the rest only for a thing some of those did not reach."""
        rays = self._rays(candidates, view)
        lines = Sightlines(self._scene, (view.x, view.y, view.z), rays)
        needed = [_needed(len(points)) for _, points in rays]
        reached = lines.counts([(k, 0, need) for k, need in enumerate(needed)])
        again = [k for k, (count, need) in enumerate(zip(reached, needed, strict=True))
                 if count < need]
        more = lines.counts([(k, needed[k], len(rays[k][1])) for k in again])
        return {owner for k, (owner, _) in enumerate(rays) if reached[k] == needed[k]} | \
            {rays[k][0] for k, extra in zip(again, more, strict=True)
             if reached[k] + extra >= needed[k]}

    def _rays(self, candidates: list[Entity],
              view: ViewVolume) -> list[tuple[str, list[tuple[float, float, float]]]]:
        """Each candidate enough of which is in view, with its sample points in view (its
        centre, if in view, first)."""
        out = []
        samples = [self._sample_points(entity) for entity in candidates]
        inside = iter(contained(view, [p for points in samples for p in points]))
        for entity, points in zip(candidates, samples, strict=True):
            mask = [next(inside) for _ in points]
            kept = [p for p, m in zip(points, mask, strict=True) if m]
            if mask[0] or len(kept) >= _ENOUGH_IN_VIEW:
                out.append((entity.id, kept))
        return out

    def _sample_points(self, entity: Entity) -> list[Point3]:
        """``sample_points`` of the thing's visual box (made again only when it moved)."""
        box = entity.visual_box()
        known = self._samples.get(entity.id)
        if known is None or known[0] != box:
            known = self._samples[entity.id] = (box, sample_points(box))
        return known[1]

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
            measures=measures(self._scene, entity),
        )
