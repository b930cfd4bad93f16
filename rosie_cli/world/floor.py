"""Putting something down on the floor (``PUT_DOWN`` with no destination).

In view in front of the robot if there is room, else it turns to the nearest free direction
(left before right) first, so it still sees the object; spots with room to stand beside them
later come first, and spots it would not see (tucked between furniture) last. Nothing goes
under a counter's overhang: a floor spot is free up to ``FLOOR_COLUMN``.
"""

from __future__ import annotations

import math

from rosie_cli.world.approach import PLACE_IN_SIGHT
from rosie_cli.world.driving import Driver, failed, succeeded
from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import overlaps
from rosie_cli.world.handling import obstacles
from rosie_cli.world.perception import Perception
from rosie_cli.world.placement import SPOT_CLEARANCE, floor_spot_in_front
from rosie_cli.world.scene import Scene
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand

PUT_DOWN_S = 3.0
#: Directions (degrees from the robot's heading) tried for putting something on the floor.
FLOOR_DIRECTIONS = (0, 25, -25, 45, -45, 90, -90, 135, -135, 180)
#: Of those, the ones that need no turn to keep the object in the camera's view.
FLOOR_IN_VIEW = FLOOR_DIRECTIONS[:5]
#: Clearance around a floor spot that leaves room for the robot to stand beside it later.
FLOOR_ROOM_TO_STAND = 0.7
#: Height that must be free above a floor spot (nothing put under a counter's overhang).
FLOOR_COLUMN = 1.9


class Floor:
    """Puts what the robot holds on the floor of its region."""

    def __init__(self, scene: Scene, perception: Perception, driver: Driver) -> None:
        self._scene = scene
        self._perception = perception
        self._driver = driver

    def put_down(self, entity: Entity) -> CommandResult:
        """On the floor: in view in front of the robot if there is room, else it turns to the
        nearest free direction (left before right) first, so it still sees the object; spots
        with room to stand beside them later come first, and spots it would not see (tucked
        between furniture) last."""
        command = MotorCommand.PUT_DOWN
        robot = self._scene.robot
        others = obstacles(self._scene, {entity.id})
        passes = ((FLOOR_ROOM_TO_STAND, FLOOR_IN_VIEW, True),
                  (SPOT_CLEARANCE, FLOOR_IN_VIEW, True),
                  (FLOOR_ROOM_TO_STAND, FLOOR_DIRECTIONS, True),
                  (SPOT_CLEARANCE, FLOOR_DIRECTIONS, True),
                  (SPOT_CLEARANCE, FLOOR_DIRECTIONS, False))
        for clearance, directions, seen in passes:
            for turn in directions:
                heading = robot.yaw + math.radians(turn)
                spot = floor_spot_in_front(entity.box, robot.x, robot.y, heading, robot.radius)
                if self._floor_free(spot, clearance, others) and \
                        (not seen or self._in_sight(spot, heading)):
                    turning = self._driver.turn_to(heading)
                    self._scene.release(spot)
                    return succeeded(command, PUT_DOWN_S + turning,
                                     f"put {entity.id} down on the floor")
        return failed(command, Failure.NO_ROOM, "no free floor around the robot")

    def _in_sight(self, spot: Box, heading: float) -> bool:
        """Whether the camera, turned to ``heading``, would see most of the spot."""
        robot = self._scene.robot
        with self._scene.looking_from(robot.x, robot.y, heading):
            return self._perception.line_of_sight(spot) >= PLACE_IN_SIGHT

    def _floor_free(self, spot: Box, clearance: float, others: list[Box]) -> bool:
        column = Box(spot.x, spot.y, FLOOR_COLUMN / 2, spot.yaw, spot.length + 2 * clearance,
                     spot.width + 2 * clearance, FLOOR_COLUMN)
        if any(overlaps(column, other) for other in others):
            return False
        return self._scene.spec.room_at(spot.x, spot.y) == self._scene.robot_room()
