"""Driving the robot's base: turning, driving straight to a point or a distance, stopping.

Driving is kinematic, but the path is checked: the robot's disc swept along the straight
segment must keep clear of the walls, of every entity that stands in the robot's height (solid
boxes; receptacles count as their whole box, people as upright cylinders; the held object does
not count) and must stay inside the regions of the map. Regions meet at their borders, and the
walls of a map have gaps at its doorways, so that driving through a doorway is driving straight
from one region into the next. A robot that already touches something may drive away from it.

Durations: turning at ``TURN_SPEED``, driving at ``DRIVE_SPEED``. A held object moves with the
robot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.geometry import (
    angle_between,
    footprint_distance,
    heading_to,
    normalize_angle,
    segment_box_distance,
    segment_point_distance,
)
from rosie_cli.world.scene import COLLISION_SLOP, Scene
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand

DRIVE_SPEED = 0.5
TURN_SPEED = math.radians(90.0)
DRIVE_STEP = 0.05
"""Driving a distance stops at the last free position on a grid of this step (m)."""

_AWAY = 0.001
WALL = "a wall"
OUTSIDE = "the edge of the map"

_Point = tuple[float, float]


@dataclass(frozen=True)
class _Obstacle:
    """Something the robot's disc must keep clear of: a box footprint, or a disc (people)."""

    name: str
    box: Box
    radius: float | None = None

    def distance(self, a: _Point, b: _Point) -> float:
        """Distance from the segment a-b to the obstacle's footprint."""
        if self.radius is not None:
            return segment_point_distance(a, b, (self.box.x, self.box.y)) - self.radius
        return segment_box_distance(a, b, self.box)

    def point_distance(self, p: _Point) -> float:
        if self.radius is not None:
            return math.hypot(p[0] - self.box.x, p[1] - self.box.y) - self.radius
        return footprint_distance(p[0], p[1], self.box)


class Driver:
    """Turns and drives the robot of a scene."""

    def __init__(self, scene: Scene) -> None:
        self._scene = scene

    # ------------------------------------------------------------------ turning

    def turn_to(self, yaw: float) -> float:
        """Turn in place to the heading; return the time it took."""
        robot = self._scene.robot
        turned = abs(angle_between(robot.yaw, yaw))
        robot.yaw = normalize_angle(yaw)
        self._scene.update_held()
        return turned / TURN_SPEED

    def turn(self, degrees: float) -> CommandResult:
        radians = math.radians(degrees)
        self._scene.robot.yaw = normalize_angle(self._scene.robot.yaw + radians)
        self._scene.update_held()
        duration = abs(radians) / TURN_SPEED
        return succeeded(MotorCommand.TURN, duration, f"turned {degrees:g} degrees")

    # ------------------------------------------------------------------ driving

    def go_to_xy(self, x: float, y: float) -> CommandResult:
        """Face the point and drive straight to it, or fail without moving."""
        command = MotorCommand.GO_TO_XY
        robot = self._scene.robot
        where = f"({x:g}, {y:g})"
        if self._scene.spec.room_at(x, y) is None:
            return failed(command, Failure.NO_PATH, f"{where} is outside every region of the map")
        length = math.hypot(x - robot.x, y - robot.y)
        if length < 1e-9:
            return succeeded(command, 0.0, f"already at {where}")
        heading = heading_to(robot.x, robot.y, x, y)
        free, blocker = self.free_run(heading, length)
        if blocker is not None:
            return failed(command, Failure.NO_PATH,
                          f"the way to {where} is blocked by {blocker} after {free:.2f} m")
        duration = self.turn_to(heading) + length / DRIVE_SPEED
        self._place(x, y)
        return succeeded(command, duration, f"drove to {where}")

    def drive(self, distance: float) -> CommandResult:
        """Drive straight along the heading (backward if negative) as far as it is free."""
        command = MotorCommand.DRIVE
        robot = self._scene.robot
        length = abs(distance)
        heading = robot.yaw if distance >= 0 else robot.yaw + math.pi
        free, blocker = self.free_run(heading, length)
        x, y = robot.x + free * math.cos(heading), robot.y + free * math.sin(heading)
        self._place(x, y)
        duration = round(free / DRIVE_SPEED, 6)
        way = "forward" if distance >= 0 else "backward"
        if blocker is not None:
            return CommandResult(command, False, duration, Failure.NO_PATH,
                                 f"drove {free:.2f} of {length:.2f} m {way}: "
                                 f"{blocker} is in the way")
        return succeeded(command, duration, f"drove {length:g} m {way}")

    def stop(self) -> CommandResult:
        return succeeded(MotorCommand.STOP, 0.0, "stopped")

    def _place(self, x: float, y: float) -> None:
        robot = self._scene.robot
        robot.x, robot.y = x, y
        self._scene.update_held()

    # ------------------------------------------------------------------ checking the way

    def free_run(self, heading: float, length: float) -> tuple[float, str | None]:
        """How far the robot can drive from where it is along ``heading``, up to ``length``:
        (the whole length, None), or (the last free multiple of ``DRIVE_STEP``, what is in
        the way)."""
        robot = self._scene.robot
        start = (robot.x, robot.y)
        dx, dy = math.cos(heading), math.sin(heading)
        end = (start[0] + dx * length, start[1] + dy * length)
        in_way = [o for o in self.obstacles(start, end) if self._blocks(o, start, end)]
        regions_ok = self._in_regions(start, end)
        if not in_way and regions_ok:
            return length, None
        steps = math.ceil(length / DRIVE_STEP - 1e-9)
        previous = start
        for step in range(1, steps + 1):
            done = min(step * DRIVE_STEP, length)
            point = (start[0] + dx * done, start[1] + dy * done)
            blocker = next((o.name for o in in_way if self._blocks(o, previous, point)), None)
            if blocker is None and self._scene.spec.room_at(*point) is None:
                blocker = OUTSIDE
            if blocker is not None:
                return (step - 1) * DRIVE_STEP, blocker
            previous = point
        return length, None

    def obstacles(self, a: _Point, b: _Point) -> list[_Obstacle]:
        """Walls and entities near the segment a-b that stand in the robot's height."""
        scene = self._scene
        robot = scene.robot
        reach = robot.radius + 0.01
        lo = (min(a[0], b[0]) - reach, min(a[1], b[1]) - reach)
        hi = (max(a[0], b[0]) + reach, max(a[1], b[1]) + reach)
        found = [_Obstacle(WALL, box) for box in scene.wall_boxes if _near(box, lo, hi)]
        for entity in scene.entities.values():
            box = entity.box
            if entity.id == robot.held or box.bottom >= robot.height or box.top <= 0.0:
                continue
            if entity.kind is PhysicalKind.DOOR and entity.is_open:
                continue
            if not _near(box, lo, hi):
                continue
            radius = None
            if entity.kind is PhysicalKind.PERSON:
                radius = max(min(box.length, box.width) / 2, 0.001)
            found.append(_Obstacle(entity.id, box, radius))
        return found

    def _blocks(self, obstacle: _Obstacle, a: _Point, b: _Point) -> bool:
        """Whether the robot's disc swept from a to b would run into the obstacle; a disc
        that touches it already at ``a`` is blocked only when it moves closer (or when its
        centre is inside the obstacle)."""
        clearance = self._scene.robot.radius - COLLISION_SLOP
        at_start = obstacle.point_distance(a)
        if at_start <= 0.0:
            return True
        if at_start < clearance:
            length = math.hypot(b[0] - a[0], b[1] - a[1])
            if length < 1e-12:
                return False
            t = min(_AWAY / length, 1.0)
            nudged = (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
            return obstacle.point_distance(nudged) < at_start - 1e-12
        return obstacle.distance(a, b) < clearance

    def _in_regions(self, a: _Point, b: _Point) -> bool:
        """Whether the whole segment lies in regions of the map (checked every step)."""
        spec = self._scene.spec
        for room in spec.rooms:
            if room.contains(*a) and room.contains(*b):
                return True  # a rectangle holds the whole segment between two of its points
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        steps = max(1, math.ceil(length / DRIVE_STEP))
        return all(spec.room_at(a[0] + (b[0] - a[0]) * i / steps,
                                a[1] + (b[1] - a[1]) * i / steps) is not None
                   for i in range(steps + 1))


def _near(box: Box, lo: _Point, hi: _Point) -> bool:
    hx, hy = box.half_extents_xy()
    return box.x - hx < hi[0] and lo[0] < box.x + hx and box.y - hy < hi[1] and lo[1] < box.y + hy


def succeeded(command: MotorCommand, duration: float, detail: str) -> CommandResult:
    return CommandResult(command, True, round(duration, 6), None, detail)


def failed(command: MotorCommand, failure: Failure, detail: str) -> CommandResult:
    """A failure: nothing happened, no time passed."""
    return CommandResult(command, False, 0.0, failure, detail)
