"""The robot controller: motor commands, their checks, outcomes and durations.

Every command advances the simulated clock by its duration and returns a
:class:`CommandResult`; a failure the robot could meet in the world is reported, never raised.
Calling a command without an argument it needs (no target, no degrees) is a programming error
and raises ``ValueError``.

Navigation: ``MOVE_TO`` drives kinematically within the robot's current region to the nearest
collision-free stand-off pose from which the target is reachable, preferring (among the nearest
few) one from which the target is also visible; for a receptacle or its contents, poses in
front of the opening come first. Driving between regions is not supported yet;
``_path_length`` is the single place to add a waypoint planner.

Put-down: ON a surface goes to the free spot nearest the robot, IN a receptacle to the free spot
nearest the middle of its inner volume (most visible from in front of it); both within reach.
"""

from __future__ import annotations

import math

from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.clock import SimClock
from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import (
    angle_between,
    circle_hits_box,
    footprint_distance,
    heading_to,
    is_reachable,
    normalize_angle,
    overlaps,
    to_local,
)
from rosie_cli.world.handling import (
    container_of,
    find_spot,
    obstacles,
    set_open,
    slide_blocker,
    supports_of,
)
from rosie_cli.world.perception import Perception, robot_state
from rosie_cli.world.placement import (
    SPOT_CLEARANCE,
    Pose,
    floor_spot_in_front,
    front_poses,
    nearest_first,
    ring_poses,
)
from rosie_cli.world.scene import Scene
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand, Relation, RobotState

DRIVE_SPEED = 0.5
VISIBILITY_TRIES = 12
TURN_SPEED = math.radians(90.0)
DURATIONS = {
    MotorCommand.PICK_UP: 3.0,
    MotorCommand.PUT_DOWN: 3.0,
    MotorCommand.OPEN: 2.0,
    MotorCommand.CLOSE: 2.0,
    MotorCommand.TURN_ON: 1.5,
    MotorCommand.TURN_OFF: 1.5,
}


def _fail(command: MotorCommand, failure: Failure, detail: str) -> CommandResult:
    return CommandResult(command, False, 0.0, failure, detail)


def _ok(command: MotorCommand, duration: float, detail: str) -> CommandResult:
    return CommandResult(command, True, round(duration, 6), None, detail)


#: Directions (degrees from the robot's heading) tried for putting something on the floor.
FLOOR_DIRECTIONS = (0, 25, -25, 45, -45)  # all inside the camera's view
#: Clearance around a floor spot that leaves room for the robot to stand beside it later.
FLOOR_ROOM_TO_STAND = 0.7
#: Height that must be free above a floor spot (nothing put under a counter's overhang).
FLOOR_COLUMN = 1.9


class RobotController:
    """Executes motor commands on the scene."""

    def __init__(self, scene: Scene, perception: Perception, clock: SimClock) -> None:
        self._scene = scene
        self._perception = perception
        self._clock = clock

    def state(self) -> RobotState:
        return robot_state(self._scene)

    def execute(
        self,
        command: MotorCommand,
        target: str | None = None,
        *,
        relation: Relation | None = None,
        destination: str | None = None,
        degrees: float | None = None,
    ) -> CommandResult:
        """Run one motor command; the clock advances by its duration."""
        command = MotorCommand(command)
        if command is MotorCommand.TURN:
            if degrees is None:
                raise ValueError("TURN needs degrees")
            result = self._turn(degrees)
        else:
            if target is None:
                raise ValueError(f"{command.name} needs a target id")
            result = self._dispatch(command, target, relation, destination)
        self._clock.advance(result.duration_s)
        return result

    def _dispatch(
        self, command: MotorCommand, target: str, relation: Relation | None, destination: str | None
    ) -> CommandResult:
        entity = self._scene.entities.get(target)
        if entity is None:
            return _fail(command, Failure.UNKNOWN_TARGET, f"there is no {target!r} in this world")
        if command is MotorCommand.MOVE_TO:
            return self._move_to(entity)
        if command is MotorCommand.FACE:
            return self._face(entity)
        if command is MotorCommand.PICK_UP:
            return self._pick_up(entity)
        if command is MotorCommand.PUT_DOWN:
            return self._put_down(entity, relation, destination)
        if command in (MotorCommand.OPEN, MotorCommand.CLOSE):
            return self._open_close(command, entity)
        return self._switch(command, entity)

    # ------------------------------------------------------------------ driving

    def _turn_to(self, yaw: float) -> float:
        robot = self._scene.robot
        turned = abs(angle_between(robot.yaw, yaw))
        robot.yaw = normalize_angle(yaw)
        self._scene.update_held()
        return turned / TURN_SPEED

    def _turn(self, degrees: float) -> CommandResult:
        radians = math.radians(degrees)
        self._scene.robot.yaw = normalize_angle(self._scene.robot.yaw + radians)
        self._scene.update_held()
        return _ok(MotorCommand.TURN, abs(radians) / TURN_SPEED, f"turned {degrees:g} degrees")

    def _face(self, entity: Entity) -> CommandResult:
        robot = self._scene.robot
        if entity.id == robot.held:
            return _ok(MotorCommand.FACE, 0.0, f"{entity.id} is in the gripper")
        duration = self._turn_to(heading_to(robot.x, robot.y, entity.box.x, entity.box.y))
        return _ok(MotorCommand.FACE, duration, f"faced {entity.id}")

    def _path_length(self, x: float, y: float) -> float | None:
        """Length of the way to (x, y) within the current region (None: no way)."""
        robot = self._scene.robot
        if self._scene.spec.room_at(x, y) != self._scene.robot_room():
            return None
        return math.hypot(x - robot.x, y - robot.y)

    def _move_to(self, entity: Entity) -> CommandResult:
        command = MotorCommand.MOVE_TO
        scene = self._scene
        if entity.id == scene.robot.held:
            return _ok(command, 0.0, f"already holding {entity.id}")
        here, there = scene.robot_room(), scene.room_of(entity.id)
        if there != here:
            return _fail(command, Failure.NO_PATH,
                         f"{entity.id} is in {there}, the robot in {here}: driving between "
                         "rooms is not supported yet")
        pose = self._standoff(entity)
        if pose is None:
            return _fail(command, Failure.NO_PATH, f"no free place to stand beside {entity.id}")
        robot = scene.robot
        distance = self._path_length(pose.x, pose.y) or 0.0
        duration = 0.0
        if distance > 1e-6:
            duration += self._turn_to(heading_to(robot.x, robot.y, pose.x, pose.y))
        robot.x, robot.y = pose.x, pose.y
        duration += distance / DRIVE_SPEED
        duration += self._turn_to(heading_to(pose.x, pose.y, entity.box.x, entity.box.y))
        return _ok(command, duration, f"moved to {entity.id}")

    def _standoff_tiers(self, entity: Entity) -> list[list[Pose]]:
        """Candidate poses, best tier first: in front of openings, else all around."""
        container = container_of(self._scene, entity)
        if container is not None:
            return self._opening_tiers(container, strict=True)
        if entity.info.receptacle:
            return self._opening_tiers(entity, strict=False)
        return [self._around(entity)]

    def _around(self, entity: Entity) -> list[Pose]:
        """Poses around the entity and around what it rests on."""
        radius = self._scene.robot.radius
        poses = ring_poses(entity.open_box(), radius)
        for rank, support in enumerate(supports_of(self._scene, entity), start=1):
            poses += [Pose(p.x, p.y, rank * 10_000 + p.order)
                      for p in ring_poses(support.box, radius)]
        return poses

    def _opening_tiers(self, receptacle: Entity, *, strict: bool) -> list[list[Pose]]:
        """In front of the opening; then around its support but still facing the opening;
        then (unless ``strict``, or for open-top basins) anywhere around."""
        anchor = receptacle.open_box()
        around = self._around(receptacle)
        facing = [p for p in around if to_local(p.x, p.y, anchor)[0] > anchor.length / 2]
        tiers = [front_poses(anchor, self._scene.robot.radius), facing]
        if not strict or receptacle.kind is PhysicalKind.BASIN:
            tiers.append(around)
        return tiers

    def _standoff(self, entity: Entity) -> Pose | None:
        """The nearest free pose from which the entity is reachable, preferring poses from
        which it would also be visible (at most ``VISIBILITY_TRIES`` are looked from)."""
        robot = self._scene.robot
        room = self._scene.robot_room()
        for tier in self._standoff_tiers(entity):
            fallback: Pose | None = None
            tries = 0
            for pose in nearest_first(tier, robot.x, robot.y):
                if self._scene.spec.room_at(pose.x, pose.y) != room:
                    continue
                if footprint_distance(pose.x, pose.y, entity.box) > robot.reach:
                    continue
                if self._scene.robot_collides(pose.x, pose.y):
                    continue
                fallback = fallback or pose
                if tries < VISIBILITY_TRIES:
                    tries += 1
                    if self._visible_from(pose, entity):
                        return pose
            if fallback is not None:
                return fallback
        return None

    def _visible_from(self, pose: Pose, entity: Entity) -> bool:
        """Whether the entity would be visible from the pose, facing it."""
        robot = self._scene.robot
        saved = (robot.x, robot.y, robot.yaw)
        robot.x, robot.y = pose.x, pose.y
        robot.yaw = heading_to(pose.x, pose.y, entity.box.x, entity.box.y)
        self._scene.update_held()
        try:
            return self._perception.is_visible(entity.id)
        finally:
            robot.x, robot.y, robot.yaw = saved
            self._scene.update_held()

    # ------------------------------------------------------------------ manipulation

    def _access(self, command: MotorCommand, entity: Entity) -> CommandResult | None:
        """A failure if the entity is not visible or not reachable now, else None."""
        if not self._perception.is_visible(entity.id):
            return _fail(command, Failure.NOT_VISIBLE, f"{entity.id} is not visible")
        if not is_reachable(self.state(), entity.box):
            return _fail(command, Failure.NOT_REACHABLE, f"{entity.id} is out of reach")
        return None

    def _pick_up(self, entity: Entity) -> CommandResult:
        command = MotorCommand.PICK_UP
        held = self._scene.robot.held
        if held == entity.id:
            return _fail(command, Failure.ALREADY, f"already holding {entity.id}")
        if held is not None:
            return _fail(command, Failure.HAND_FULL, f"the gripper already holds {held}")
        if not entity.grabbable:
            return _fail(command, Failure.NOT_GRABBABLE, f"{entity.id} cannot be picked up")
        problem = self._access(command, entity)
        if problem is not None:
            return problem
        self._scene.hold(entity.id, angle_between(self._scene.robot.yaw, entity.box.yaw))
        return _ok(command, DURATIONS[command], f"picked up {entity.id}")

    def _put_down(
        self, entity: Entity, relation: Relation | None, destination: str | None
    ) -> CommandResult:
        command = MotorCommand.PUT_DOWN
        if self._scene.robot.held != entity.id:
            return _fail(command, Failure.NOT_HOLDING, f"the robot is not holding {entity.id}")
        if relation is None:
            if destination is not None:
                return _fail(command, Failure.BAD_DESTINATION,
                             f"say whether to put {entity.id} on or in {destination}")
            return self._put_on_floor(entity)
        if destination is None:
            raise ValueError("PUT_DOWN with a relation needs a destination id")
        dest = self._scene.entities.get(destination)
        if dest is None:
            return _fail(command, Failure.UNKNOWN_TARGET, f"there is no {destination!r} here")
        problem = self._destination_problem(entity, Relation(relation), dest)
        if problem is not None:
            return problem
        return self._put_at(entity, Relation(relation), dest)

    def _destination_problem(
        self, entity: Entity, relation: Relation, dest: Entity
    ) -> CommandResult | None:
        command = MotorCommand.PUT_DOWN
        if dest.id == entity.id:
            detail = f"cannot put {entity.id} {relation} itself"
            return _fail(command, Failure.BAD_DESTINATION, detail)
        if relation is Relation.ON and not dest.info.surface:
            return _fail(command, Failure.BAD_DESTINATION, f"{dest.id} is not a surface")
        if relation is Relation.IN and not dest.info.receptacle:
            return _fail(command, Failure.BAD_DESTINATION, f"{dest.id} is not a receptacle")
        if relation is Relation.IN and dest.is_open is False:
            return _fail(command, Failure.CLOSED, f"{dest.id} is closed")
        return self._access(command, dest)

    def _put_at(self, entity: Entity, relation: Relation, dest: Entity) -> CommandResult:
        command = MotorCommand.PUT_DOWN
        robot = self._scene.robot
        state = self.state()
        toward = (robot.x, robot.y) if relation is Relation.ON else None
        spot = find_spot(self._scene, entity, dest, relation, toward,
                         lambda box: is_reachable(state, box))
        if spot is None:
            detail = f"no free spot {relation} {dest.id} within reach"
            return _fail(command, Failure.NO_ROOM, detail)
        self._scene.release(spot)
        return _ok(command, DURATIONS[command], f"put {entity.id} {relation} {dest.id}")

    def _put_on_floor(self, entity: Entity) -> CommandResult:
        """On the floor beside the robot, turning through 45-degree steps from the front (left
        before right): first where there is room to stand beside it later, else anywhere
        free."""
        command = MotorCommand.PUT_DOWN
        robot = self._scene.robot
        others = obstacles(self._scene, {entity.id})
        for clearance in (FLOOR_ROOM_TO_STAND, SPOT_CLEARANCE):
            for turn in FLOOR_DIRECTIONS:
                spot = floor_spot_in_front(entity.box, robot.x, robot.y,
                                           robot.yaw + math.radians(turn), robot.radius)
                column = Box(spot.x, spot.y, FLOOR_COLUMN / 2, spot.yaw,
                             spot.length + 2 * clearance, spot.width + 2 * clearance,
                             FLOOR_COLUMN)
                blocked = any(overlaps(column, other) for other in others)
                if not blocked and self._scene.spec.room_at(spot.x, spot.y) == \
                        self._scene.robot_room():
                    self._scene.release(spot)
                    return _ok(command, DURATIONS[command],
                               f"put {entity.id} down on the floor")
        return _fail(command, Failure.NO_ROOM, "no free floor around the robot")

    def _open_close(self, command: MotorCommand, entity: Entity) -> CommandResult:
        if not entity.openable:
            return _fail(command, Failure.NOT_OPENABLE, f"{entity.id} cannot be opened or closed")
        want = command is MotorCommand.OPEN
        word = "open" if want else "closed"
        if entity.is_open == want:
            return _fail(command, Failure.ALREADY, f"{entity.id} is already {word}")
        problem = self._access(command, entity)
        if problem is not None:
            return problem
        stepped = 0.0
        if want and entity.kind is PhysicalKind.DRAWER:
            blocker = slide_blocker(self._scene, entity)
            if blocker == "robot":
                stepped = self._step_out_of_the_way(entity) or 0.0
                blocker = slide_blocker(self._scene, entity)
            if blocker is not None:
                return _fail(command, Failure.NO_ROOM,
                             f"{entity.id} cannot slide out: {blocker} is in the way")
        set_open(self._scene, entity, want)
        return _ok(command, DURATIONS[command] + stepped,
                   f"{'opened' if want else 'closed'} {entity.id}")

    def _step_out_of_the_way(self, drawer: Entity) -> float | None:
        """Back away along the drawer's heading until it can slide out (part of opening it,
        as a person steps back to pull a drawer); the time it took, or None if it can't."""
        robot = self._scene.robot
        opened = drawer.open_box()
        hx, hy = math.cos(drawer.box.yaw), math.sin(drawer.box.yaw)
        room = self._scene.robot_room()
        for step in range(1, 21):
            x, y = robot.x + hx * 0.05 * step, robot.y + hy * 0.05 * step
            if circle_hits_box(x, y, robot.radius, opened):
                continue
            if self._scene.spec.room_at(x, y) != room or self._scene.robot_collides(x, y):
                return None
            robot.x, robot.y = x, y
            self._scene.update_held()
            return 0.05 * step / DRIVE_SPEED
        return None

    def _switch(self, command: MotorCommand, entity: Entity) -> CommandResult:
        if not entity.activatable:
            detail = f"{entity.id} cannot be turned on or off"
            return _fail(command, Failure.NOT_ACTIVATABLE, detail)
        want = command is MotorCommand.TURN_ON
        word = "on" if want else "off"
        if entity.is_on == want:
            return _fail(command, Failure.ALREADY, f"{entity.id} is already {word}")
        problem = self._access(command, entity)
        if problem is not None:
            return problem
        entity.is_on = want
        return _ok(command, DURATIONS[command], f"turned {word} {entity.id}")

