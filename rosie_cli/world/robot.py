"""The robot controller: motor commands, their checks, outcomes and durations.

Every command advances the simulated clock by its duration and returns a
:class:`CommandResult`; a failure the robot could meet in the world is reported, never raised.
Calling a command without an argument it needs (no target, no degrees) is a programming error
and raises ``ValueError``.

Navigation: ``MOVE_TO`` (:mod:`rosie_cli.world.approach`) drives to a place to stand beside the
target within the robot's current region; a target in another region fails with ``NO_PATH``:
the agent drives there first, with ``GO_TO_XY`` (through the doorways of the known map) or
``DRIVE``. Those, ``TURN`` and ``STOP`` are in :mod:`rosie_cli.world.driving`; ``GIVE``,
``SAY`` and ``WAIT`` in :mod:`rosie_cli.world.social`.

Put-down: ON a surface goes to the free spot nearest the robot, IN a receptacle to the free spot
nearest the middle of its inner volume (most visible from in front of it); both within reach.
"""

from __future__ import annotations

import math
from dataclasses import replace

from rosie_cli.world import liquids, locks
from rosie_cli.world.approach import PLACE_IN_SIGHT, Approach
from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.clock import SimClock
from rosie_cli.world.driving import DRIVE_SPEED, Driver, failed, succeeded
from rosie_cli.world.entities import Entity
from rosie_cli.world.floor import PUT_DOWN_S, Floor
from rosie_cli.world.geometry import (
    angle_between,
    circle_hits_box,
    heading_to,
    is_reachable,
)
from rosie_cli.world.handling import (
    deep_in_reach,
    find_spot,
    front_of,
    set_open,
    slide_blocker,
)
from rosie_cli.world.measuring import PILE_REGIONS, pile_top
from rosie_cli.world.navigation import Navigator
from rosie_cli.world.perception import Perception, robot_state
from rosie_cli.world.scene import Scene
from rosie_cli.world.social import Social
from rosie_cli.world.timers import switch
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand, Relation, RobotState

DURATIONS = {
    MotorCommand.PICK_UP: 3.0,
    MotorCommand.PUT_DOWN: PUT_DOWN_S,
    MotorCommand.OPEN: 2.0,
    MotorCommand.CLOSE: 2.0,
    MotorCommand.TURN_ON: 1.5,
    MotorCommand.TURN_OFF: 1.5,
    MotorCommand.PRESS: 1.0,
    MotorCommand.POUR: 3.0,
}


_BASE_COMMANDS = frozenset({MotorCommand.TURN, MotorCommand.GO_TO_XY, MotorCommand.DRIVE,
                            MotorCommand.STOP})



class RobotController:
    """Executes motor commands on the scene."""

    def __init__(self, scene: Scene, perception: Perception, clock: SimClock) -> None:
        self._scene = scene
        self._perception = perception
        self._clock = clock
        self._driver = Driver(scene)
        self._approach = Approach(scene, perception, self._driver)
        self._social = Social(scene, perception)
        self._floor = Floor(scene, perception, self._driver)

    @property
    def navigator(self) -> Navigator:
        """The motion planner the base drives with."""
        return self._driver.navigator

    def state(self) -> RobotState:
        return robot_state(self._scene)

    def execute(self, command: MotorCommand, target: str | None = None, *,
                relation: Relation | None = None, destination: str | None = None,
                degrees: float | None = None, x: float | None = None, y: float | None = None,
                distance: float | None = None, box: Box | None = None, elsewhere: bool = False,
                text: str | None = None, seconds: float | None = None) -> CommandResult:
        """Run one motor command; the clock advances by its duration.

        ``TURN`` needs ``degrees``, ``GO_TO_XY`` needs ``x`` and ``y``, ``DRIVE`` needs
        ``distance`` (metres; negative: backward), ``STOP`` needs nothing; the others need a
        target id (and ``PUT_DOWN`` on or in something a relation and a destination).
        ``MOVE_TO`` and ``FACE`` go by ``box``, where the agent believes the target is, when
        it is given (the belief may be out of date: the robot then finds nothing there).
        ``MOVE_TO`` with ``elsewhere`` stands on another side than where the robot is now.
        ``GIVE``: the held object and a person (``destination``); ``SAY``: ``text``, to a
        person or (target None) the instructor; ``WAIT``: ``seconds`` (>= 0).
        """
        command = MotorCommand(command)
        if command in _BASE_COMMANDS:
            result = self._drive(command, degrees, x, y, distance)
            self._social.come_along()
        elif command is MotorCommand.WAIT:
            result = self._social.wait(seconds)
        elif command is MotorCommand.SAY:
            result = self._social.say(target, text)
        else:
            if target is None:
                raise ValueError(f"{command.name} needs a target id")
            result = self._dispatch(command, target, relation, destination, box, elsewhere)
        self._clock.advance(result.duration_s)
        return result

    def _drive(
        self, command: MotorCommand, degrees: float | None, x: float | None, y: float | None,
        distance: float | None,
    ) -> CommandResult:
        if command is MotorCommand.TURN:
            if degrees is None:
                raise ValueError("TURN needs degrees")
            return self._driver.turn(degrees)
        if command is MotorCommand.GO_TO_XY:
            if x is None or y is None:
                raise ValueError("GO_TO_XY needs x and y")
            return self._driver.go_to_xy(x, y)
        if command is MotorCommand.DRIVE:
            if distance is None:
                raise ValueError("DRIVE needs a distance")
            return self._driver.drive(distance)
        return self._driver.stop()

    def _dispatch(
        self, command: MotorCommand, target: str, relation: Relation | None,
        destination: str | None, believed: Box | None = None, elsewhere: bool = False,
    ) -> CommandResult:
        entity = self._scene.entities.get(target)
        if entity is None:
            return failed(command, Failure.UNKNOWN_TARGET, f"there is no {target!r} in this world")
        if command is MotorCommand.MOVE_TO:
            return self._approach.move_to(entity, believed, elsewhere)
        if command is MotorCommand.FACE:
            return self._face(entity, believed)
        if command is MotorCommand.PICK_UP:
            return self._pick_up(entity)
        if command is MotorCommand.PUT_DOWN:
            return self._put_down(entity, relation, destination)
        if command is MotorCommand.GIVE:
            return self._social.give(entity, destination)
        if command in (MotorCommand.OPEN, MotorCommand.CLOSE):
            return self._open_close(command, entity)
        if command is MotorCommand.PRESS:
            return self._press(entity)
        if command is MotorCommand.POUR:
            return self._pour(entity, destination)
        if command in (MotorCommand.LOCK, MotorCommand.UNLOCK):
            return locks.lock(command, entity, self._access(command, entity))
        return self._switch(command, entity)

    # ------------------------------------------------------------------ driving

    def _turn_to(self, yaw: float) -> float:
        return self._driver.turn_to(yaw)

    def _face(self, entity: Entity, believed: Box | None = None) -> CommandResult:
        robot = self._scene.robot
        if entity.id == robot.held:
            return succeeded(MotorCommand.FACE, 0.0, f"{entity.id} is in the gripper")
        where = believed or entity.box
        duration = self._turn_to(heading_to(robot.x, robot.y, where.x, where.y))
        if self._perception.line_of_sight(where) < PLACE_IN_SIGHT:
            # something is in the way: look from where the place is in sight, if there is one
            moved = self._approach.look_from_elsewhere(entity, where)
            if moved is not None:
                return succeeded(MotorCommand.FACE, duration + moved,
                                 f"faced {entity.id} from elsewhere")
        return succeeded(MotorCommand.FACE, duration, f"faced {entity.id}")

    # ------------------------------------------------------------------ manipulation

    def _access(self, command: MotorCommand, entity: Entity) -> CommandResult | None:
        """A failure if the entity is not visible or not reachable now, else None."""
        if not self._perception.is_visible(entity.id):
            return failed(command, Failure.NOT_VISIBLE, f"{entity.id} is not visible")
        if not is_reachable(self.state(), entity.box):
            return failed(command, Failure.NOT_REACHABLE, f"{entity.id} is out of reach")
        return None

    def _pick_up(self, entity: Entity) -> CommandResult:
        command = MotorCommand.PICK_UP
        held = self._scene.robot.held
        if held == entity.id:
            return failed(command, Failure.ALREADY, f"already holding {entity.id}")
        if held is not None:
            return failed(command, Failure.HAND_FULL, f"the gripper already holds {held}")
        if not entity.grabbable:
            return failed(command, Failure.NOT_GRABBABLE, f"{entity.id} cannot be picked up")
        problem = self._access(command, entity)
        if problem is not None:
            return problem
        holder = self._scene.holder_of(entity.id)  # taken from a person's hands: theirs no more
        self._scene.let_go(entity.id)
        self._scene.hold(entity.id, angle_between(self._scene.robot.yaw, entity.box.yaw))
        source = f" from {holder}" if holder is not None else ""
        return succeeded(command, DURATIONS[command], f"picked up {entity.id}{source}")

    def _put_down(
        self, entity: Entity, relation: Relation | None, destination: str | None
    ) -> CommandResult:
        command = MotorCommand.PUT_DOWN
        if self._scene.robot.held != entity.id:
            return failed(command, Failure.NOT_HOLDING, f"the robot is not holding {entity.id}")
        if relation is None:
            if destination is not None:
                return failed(command, Failure.BAD_DESTINATION,
                             f"say whether to put {entity.id} on or in {destination}")
            return self._floor.put_down(entity)
        if destination is None:
            raise ValueError("PUT_DOWN with a relation needs a destination id")
        dest = self._scene.entities.get(destination)
        if dest is None:
            return failed(command, Failure.UNKNOWN_TARGET, f"there is no {destination!r} here")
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
            return failed(command, Failure.BAD_DESTINATION, detail)
        if relation is Relation.ON and not dest.info.surface:
            return failed(command, Failure.BAD_DESTINATION, f"{dest.id} is not a surface")
        if relation is Relation.IN and not dest.info.receptacle:
            return failed(command, Failure.BAD_DESTINATION, f"{dest.id} is not a receptacle")
        if relation is Relation.IN and dest.is_open is False:
            return failed(command, Failure.CLOSED, f"{dest.id} is closed")
        holder = self._scene.holder_of(dest.id)
        if holder is not None:
            return failed(command, Failure.BAD_DESTINATION, f"{holder} is holding {dest.id}")
        return self._access(command, dest)

    def _put_at(self, entity: Entity, relation: Relation, dest: Entity) -> CommandResult:
        command = MotorCommand.PUT_DOWN
        robot = self._scene.robot
        state = self.state()
        toward = (robot.x, robot.y) if relation is Relation.ON else None
        if relation is Relation.IN and dest.kind is PhysicalKind.BASIN:
            toward = deep_in_reach(dest)
        elif relation is Relation.IN and dest.kind is PhysicalKind.RECEPTACLE:
            toward = front_of(dest)  # front row first, so what is inside stays in sight
        spot, moved = None, 0.0
        for hidden_ok in (False, True):  # hidden in a basin only if there is no other room
            spot = find_spot(self._scene, entity, dest, relation, toward,
                             lambda box: is_reachable(state, box), hidden_ok)
            if spot is None:  # nothing free within reach: step along to a free spot further on
                spot, moved = self._step_to_free_spot(entity, relation, dest, toward, hidden_ok)
            if spot is not None:
                break
        if spot is None and relation is Relation.ON and dest.category in PILE_REGIONS:
            top = pile_top(self._scene, dest)  # a bin that is taken: on top of its pile
            if top is not dest:
                return self._put_at(entity, relation, top)
        if spot is None:
            detail = f"no free spot {relation} {dest.id} within reach"
            return failed(command, Failure.NO_ROOM, detail)
        self._scene.release(spot)
        liquids.put_in(self._scene, entity, dest)
        return succeeded(command, DURATIONS[command] + moved,
                         f"put {entity.id} {relation} {dest.id}")

    def _step_to_free_spot(self, entity: Entity, relation: Relation, dest: Entity,
                           toward: tuple[float, float] | None,
                           hidden_ok: bool) -> tuple[Box | None, float]:
        """A free spot elsewhere on/in the destination and a place to stand within reach of it,
        in the same room; the robot moves there (part of putting down, as a person steps along
        a counter). Returns the spot and the time it took, or (None, 0)."""
        spot = find_spot(self._scene, entity, dest, relation, toward, hidden_ok=hidden_ok)
        if spot is None:
            return None, 0.0
        held = self._scene.robot.held
        marker = replace(dest, id=f"{dest.id}#spot", box=spot)
        result = self._approach.move_to(marker, spot)
        self._scene.robot.held = held
        self._scene.update_held()
        if not result.ok or not is_reachable(self.state(), spot):
            return None, result.duration_s
        return spot, result.duration_s

    def _open_close(self, command: MotorCommand, entity: Entity) -> CommandResult:
        if not entity.openable:
            return failed(command, Failure.NOT_OPENABLE, f"{entity.id} cannot be opened or closed")
        want = command is MotorCommand.OPEN
        word = "open" if want else "closed"
        if entity.is_open == want:
            return failed(command, Failure.ALREADY, f"{entity.id} is already {word}")
        problem = self._access(command, entity)
        if problem is not None:
            return problem
        robot = self._scene.robot
        if not want and entity.kind is PhysicalKind.DOOR and \
                circle_hits_box(robot.x, robot.y, robot.radius, entity.box):
            return failed(command, Failure.NO_ROOM, f"the robot stands in the way of {entity.id}")
        stepped = 0.0
        if want and entity.kind is PhysicalKind.DRAWER:
            blocker = slide_blocker(self._scene, entity)
            if blocker == "robot":
                stepped = self._step_out_of_the_way(entity) or 0.0
                blocker = slide_blocker(self._scene, entity)
            if blocker is not None:
                return failed(command, Failure.NO_ROOM,
                             f"{entity.id} cannot slide out: {blocker} is in the way")
        set_open(self._scene, entity, want)
        return succeeded(command, DURATIONS[command] + stepped,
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
            return failed(command, Failure.NOT_ACTIVATABLE, detail)
        want = command is MotorCommand.TURN_ON
        word = "on" if want else "off"
        if entity.is_on == want:
            return failed(command, Failure.ALREADY, f"{entity.id} is already {word}")
        problem = self._access(command, entity)
        if problem is not None:
            return problem
        switch(self._clock, entity, want, after=DURATIONS[command])
        return succeeded(command, DURATIONS[command], f"turned {word} {entity.id}")


    # ------------------------------------------------------------------ liquids

    def _press(self, entity: Entity) -> CommandResult:
        command = MotorCommand.PRESS
        if not entity.info.pressable:
            return failed(command, Failure.NOT_PRESSABLE, f"{entity.id} cannot be pressed")
        problem = self._access(command, entity)
        if problem is not None:
            return problem
        filled = liquids.press(self._scene, entity)
        what = f": filled {', '.join(filled)}" if filled else ""
        return succeeded(command, DURATIONS[command], f"pressed {entity.id}{what}")

    def _pour(self, source: Entity, destination: str | None) -> CommandResult:
        """Pour the held ``source`` into ``destination`` (a fillable thing or a drain)."""
        command = MotorCommand.POUR
        if destination is None:
            raise ValueError("POUR needs a destination id")
        if self._scene.robot.held != source.id:
            return failed(command, Failure.NOT_HOLDING, f"the robot is not holding {source.id}")
        target = self._scene.entities.get(destination)
        if target is None:
            return failed(command, Failure.UNKNOWN_TARGET, f"there is no {destination!r} here")
        if target.id == source.id:
            return failed(command, Failure.BAD_DESTINATION, f"cannot pour {source.id} into itself")
        if not (target.info.fillable or target.info.drain):
            return failed(command, Failure.NOT_FILLABLE, f"{target.id} cannot hold a liquid")
        if liquids.contents(source) is None:
            return failed(command, Failure.EMPTY, f"{source.id} is empty")
        problem = self._access(command, target)
        if problem is not None:
            return problem
        substance = liquids.pour(source, target)
        return succeeded(command, DURATIONS[command],
                         f"poured the {substance} of {source.id} into {target.id}")
