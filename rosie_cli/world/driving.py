"""Driving the robot's base: turning, driving along a planned route or a distance, stopping.

Driving is kinematic, but the way is checked: the robot's disc swept along it must keep clear
of the walls and of everything that stands in the robot's height
(:mod:`rosie_cli.world.clearance`), and stay inside the regions of the map. ``GO_TO_XY``
drives along the route the motion planner finds (:mod:`rosie_cli.world.navigation`): around
furniture and people, through the passages between regions, to the nearest free spot when the
point itself is taken; it fails, without moving, only when there is no way, and then says what
is in the way. ``DRIVE`` goes straight along the heading as far as it is free. A robot that
already touches something may drive away from it.

Durations: turning at ``TURN_SPEED``, driving at ``DRIVE_SPEED``. A held object moves with the
robot.
"""

from __future__ import annotations

import math

import numpy as np

from rosie_cli.world.clearance import Obstacles, footprints
from rosie_cli.world.geometry import angle_between, heading_to, normalize_angle
from rosie_cli.world.navigation import Navigator, NoRoute, Route
from rosie_cli.world.scene import COLLISION_SLOP, Scene
from rosie_cli.world.types import CommandResult, Failure, MotorCommand

DRIVE_SPEED = 0.5
TURN_SPEED = math.radians(90.0)
DRIVE_STEP = 0.05
"""Driving a distance stops at the last free position on a grid of this step (m)."""

OUTSIDE = "the edge of the map"


class Driver:
    """Turns and drives the robot of a scene."""

    def __init__(self, scene: Scene) -> None:
        self._scene = scene
        self.navigator = Navigator(scene)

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
        """Drive to the point along the planned route, or fail without moving."""
        command = MotorCommand.GO_TO_XY
        robot = self._scene.robot
        where = f"({x:g}, {y:g})"
        if self._scene.spec.room_at(x, y) is None:
            return failed(command, Failure.NO_PATH, f"{where} is outside every region of the map")
        if math.hypot(x - robot.x, y - robot.y) < 1e-9:
            return succeeded(command, 0.0, f"already at {where}")
        route = self.navigator.route(x, y)
        if isinstance(route, NoRoute):
            return _no_route(command, where, route)
        duration = self.follow(route)
        if route.goal != (x, y):
            return succeeded(command, duration, f"drove to ({route.goal[0]:.2f}, "
                                                f"{route.goal[1]:.2f}), the free spot nearest "
                                                f"{where}")
        return succeeded(command, duration, f"drove to {where}")

    def follow(self, route: Route) -> float:
        """Drive through the route's points; the time it took (facing the last leg)."""
        robot = self._scene.robot
        duration = 0.0
        for x, y in route.points:
            length = math.hypot(x - robot.x, y - robot.y)
            if length < 1e-9:
                continue
            duration += self.turn_to(heading_to(robot.x, robot.y, x, y)) + length / DRIVE_SPEED
            self._place(x, y)
        return duration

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
                                 f"{blocker} is in the way",
                                 blocker if blocker in self._scene.entities else None)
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
        clearance = robot.radius - COLLISION_SLOP
        steps = max(1, math.ceil(length / DRIVE_STEP - 1e-9))
        done = np.minimum(np.arange(steps + 1) * DRIVE_STEP, length)
        xs = robot.x + math.cos(heading) * done
        ys = robot.y + math.sin(heading) * done
        obstacles = Obstacles(footprints(self._scene))
        near = obstacles.subset(obstacles.near(float(xs.min()) - 1, float(ys.min()) - 1,
                                               float(xs.max()) + 1, float(ys.max()) + 1))
        clear = near.clear(xs[:-1], ys[:-1], xs[1:], ys[1:], clearance, from_start=True)
        spec = self._scene.spec
        for step in range(1, steps + 1):
            x, y = float(xs[step]), float(ys[step])
            if not clear[step - 1]:
                blockers = near.blockers(float(xs[step - 1]), float(ys[step - 1]), x, y,
                                         clearance, from_start=True)
                return (step - 1) * DRIVE_STEP, blockers[0] if blockers else OUTSIDE
            if spec.room_at(x, y) is None:
                return (step - 1) * DRIVE_STEP, OUTSIDE
        return length, None


def _no_route(command: MotorCommand, where: str, why: NoRoute) -> CommandResult:
    """The failure for a point the robot cannot get to, naming what is in the way."""
    blocker = why.blockers[0] if why.blockers else None
    if why.reason == "taken":
        detail = f"{where} is taken by {blocker or 'something'} and nothing near it is free"
    elif blocker is not None:
        detail = f"the way to {where} is blocked by {', '.join(why.blockers)}"
    else:
        detail = f"there is no way to {where}"
    return CommandResult(command, False, 0.0, Failure.NO_PATH, detail, blocker)


def succeeded(command: MotorCommand, duration: float, detail: str) -> CommandResult:
    return CommandResult(command, True, round(duration, 6), None, detail)


def failed(command: MotorCommand, failure: Failure, detail: str) -> CommandResult:
    """A failure: nothing happened, no time passed."""
    return CommandResult(command, False, 0.0, failure, detail)
