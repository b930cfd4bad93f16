"""Approaching a target: ``MOVE_TO`` drives to a place to stand beside it, within the region.

The robot drives along a planned route (:mod:`rosie_cli.world.navigation`) to the nearest
collision-free stand-off pose of its current region that a route leads to and from which the
target is reachable, preferring (among the nearest few) one from which the target is also
visible; for a receptacle or its contents, poses in front of the opening come first. A target
in another region fails with ``NO_PATH``. When there is no place to stand, the failure names
what is in the way (``CommandResult.blocker``), and says so when it is something the robot can
change: an open drawer or door that, closed, would leave room.
"""

from __future__ import annotations

import math
from dataclasses import replace

from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.driving import Driver, failed, succeeded
from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import footprint_distance, heading_to, to_local
from rosie_cli.world.handling import container_of, supports_of
from rosie_cli.world.navigation import NoRoute, Route
from rosie_cli.world.perception import Perception
from rosie_cli.world.placement import Pose, front_poses, nearest_first, ring_poses
from rosie_cli.world.scene import Scene
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand

VISIBILITY_TRIES = 12
#: How many places to stand the robot looks from, at most, to see a place it cannot see.
LOOK_TRIES = 24
#: The share of a place's sample points the camera must see for the place to be in sight.
PLACE_IN_SIGHT = 0.6
#: How far from where it stands the robot goes to look at something from elsewhere (m).
ELSEWHERE = 0.8


class Approach:
    """Finds where to stand beside a target and drives there."""

    def __init__(self, scene: Scene, perception: Perception, driver: Driver) -> None:
        self._scene = scene
        self._perception = perception
        self._driver = driver

    def move_to(self, entity: Entity, believed: Box | None = None,
                elsewhere: bool = False) -> CommandResult:
        """Stand beside the entity; or beside where the agent believes it is (``believed``),
        which is where the robot goes if the belief is out of date. ``elsewhere``: from
        another side than where the robot stands now (to look at it from there)."""
        command = MotorCommand.MOVE_TO
        scene = self._scene
        if entity.id == scene.robot.held:
            return succeeded(command, 0.0, f"already holding {entity.id}")
        if believed is not None and believed != entity.box:
            entity = replace(entity, box=believed)
        here = scene.robot_room()
        there = scene.spec.room_at(entity.box.x, entity.box.y) or scene.room_of(entity.id)
        sides = scene.rooms_of(entity.id) if entity.kind is PhysicalKind.DOOR else (there,)
        if here not in sides:  # a door is approached from either of its rooms
            return failed(command, Failure.NO_PATH,
                          f"{entity.id} is in {there}, the robot in {here}: drive to "
                          f"{there} first")
        found = self._standoff(entity, elsewhere)
        if found is None:
            return self._no_place(entity)
        return succeeded(command, self._drive_to(found, entity.box), f"moved to {entity.id}")

    def _no_place(self, entity: Entity) -> CommandResult:
        """Why there is no place to stand: a route blocked on the way, or what takes every
        place within reach (an open drawer or door the robot could close, first)."""
        command = MotorCommand.MOVE_TO
        robot = self._scene.robot
        navigator = self._driver.navigator
        obstacles = navigator.obstacles()
        room = self._scene.robot_room()
        blocked: list[str] = []
        for tier in self._standoff_tiers(entity):
            for pose in nearest_first(tier, robot.x, robot.y):
                if self._scene.spec.room_at(pose.x, pose.y) != room or \
                        footprint_distance(pose.x, pose.y, entity.box) > robot.reach:
                    continue
                if not self._scene.robot_collides(pose.x, pose.y):
                    route = navigator.route(pose.x, pose.y)
                    if isinstance(route, NoRoute) and route.blockers:
                        return CommandResult(command, False, 0.0, Failure.NO_PATH,
                                             f"the way to {entity.id} is blocked by "
                                             f"{', '.join(route.blockers)}", route.blockers[0])
                    continue
                blocked += [b for b in obstacles.blockers(pose.x, pose.y, pose.x, pose.y,
                                                          navigator.clearance)
                            if b not in blocked and b != entity.id]
        changeable = [b for b in blocked if self._closable(b)]
        if changeable:
            return CommandResult(command, False, 0.0, Failure.NO_PATH,
                                 f"the open {changeable[0]} is in the way of every place to "
                                 f"stand beside {entity.id}", changeable[0])
        return failed(command, Failure.NO_PATH, f"no free place to stand beside {entity.id}")

    def _closable(self, entity_id: str) -> bool:
        """Something open that the robot could close (a drawer slid out, a door)."""
        other = self._scene.entities.get(entity_id)
        return other is not None and other.is_open is True

    def _standoff_tiers(self, entity: Entity) -> list[list[Pose]]:
        """Candidate poses, best tier first: in front of openings, else all around."""
        container = container_of(self._scene, entity)
        if container is not None:
            tiers = self._opening_tiers(container, strict=True)
            if container.kind is PhysicalKind.DRAWER and not container.is_open:
                # in a closed drawer: in front of it as it is (opening it steps back)
                tiers.append(front_poses(container.box, self._scene.robot.radius))
            return tiers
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

    def _standoff(self, entity: Entity, elsewhere: bool = False) -> Route | None:
        """The route to the nearest free pose a route leads to and from which the entity is
        reachable, preferring poses from which it would also be visible (at most
        ``VISIBILITY_TRIES`` per tier are looked from), then better tiers; if it is visible
        from none, the route to the nearest of the best tier."""
        robot = self._scene.robot
        room = self._scene.robot_room()
        fallback: Route | None = None
        for tier in self._standoff_tiers(entity):
            tries = 0
            for pose in nearest_first(tier, robot.x, robot.y):
                if self._scene.spec.room_at(pose.x, pose.y) != room:
                    continue
                if elsewhere and math.hypot(pose.x - robot.x, pose.y - robot.y) < ELSEWHERE:
                    continue
                if footprint_distance(pose.x, pose.y, entity.box) > robot.reach:
                    continue
                route = self._route(pose)
                if route is None:
                    continue
                fallback = fallback or route
                if tries < VISIBILITY_TRIES:
                    tries += 1
                    if self._visible_from(pose, entity):
                        return route
        return fallback

    def _route(self, pose: Pose) -> Route | None:
        """The route to a free pose (None if it is taken or no route leads there)."""
        if self._scene.robot_collides(pose.x, pose.y):
            return None
        route = self._driver.navigator.route(pose.x, pose.y)
        if isinstance(route, NoRoute) or route.goal != (pose.x, pose.y):
            return None
        return route

    def look_from_elsewhere(self, entity: Entity, believed: Box) -> float | None:
        """Stand where the believed place of the entity is in sight (not blocked by other
        things) and face it; the time it took, or None if no such place is near.

        Whether a place is in sight is a geometric question about the place, not about the
        entity, so the robot learns nothing here that it would not see from there.
        """
        robot = self._scene.robot
        room = self._scene.robot_room()
        target = replace(entity, box=believed)
        tries = 0
        for tier in self._standoff_tiers(target):
            for pose in nearest_first(tier, robot.x, robot.y):
                if tries >= LOOK_TRIES:
                    return None
                if (self._scene.spec.room_at(pose.x, pose.y) != room
                        or self._scene.robot_collides(pose.x, pose.y)):
                    continue
                tries += 1
                if self._place_in_sight_from(pose, believed):
                    route = self._route(pose)
                    if route is not None:
                        return self._drive_to(route, believed)
        return None

    def _drive_to(self, route: Route, facing: Box) -> float:
        """Drive the route, then face the box; the time it took."""
        duration = self._driver.follow(route)
        x, y = route.goal
        return duration + self._driver.turn_to(heading_to(x, y, facing.x, facing.y))

    def _place_in_sight_from(self, pose: Pose, place: Box) -> bool:
        with self._scene.looking_from(pose.x, pose.y,
                                      heading_to(pose.x, pose.y, place.x, place.y)):
            return (self._perception.in_view(place)
                    and self._perception.line_of_sight(place) >= PLACE_IN_SIGHT)

    def _visible_from(self, pose: Pose, entity: Entity) -> bool:
        """Whether the entity would be visible from the pose, facing it."""
        box = entity.box
        with self._scene.looking_from(pose.x, pose.y, heading_to(pose.x, pose.y, box.x, box.y)):
            return self._perception.is_visible(entity.id)
