"""Where the experimenter's ``move OBJ ROOM`` puts a thing, a person or the robot in a room.

A thing or a person goes to the free spot on the floor nearest the room's centre (its
waypoint) that keeps clear of the robot's way: ``WAYPOINT_CLEARANCE`` from the waypoint, and
the robot's radius and ``ROUTE_MARGIN`` from every straight leg the robot drives in the room
(from the waypoint to each doorway, and toward each room joined openly), with room to stand
beside it first (``STAND_CLEARANCE`` all round), else with only a small gap. Nothing goes
under a table or a counter's overhang (the spot is free up to ``FLOOR_COLUMN``), and a
person's spot leaves room for what they hold in front of them. The robot goes to its
waypoint, or the nearest free place. Pure placement: the caller moves the bodies.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.world.entities import ROBOT_RADIUS, hand_layout
from rosie_cli.world.floor import FLOOR_COLUMN
from rosie_cli.world.geometry import grown, overlaps, segment_box_distance
from rosie_cli.world.placement import SPOT_CLEARANCE, Area, free_spot
from rosie_cli.world.scene import Scene
from rosie_cli.world.spec import EdgeKind, RoomSpec, WorldSpec
from rosie_cli.world.types import Box

#: Clearance (m) around a moved thing that leaves room for the robot to stand beside it.
STAND_CLEARANCE = 0.7
#: How far (m), beyond the robot's radius, a moved thing keeps from the robot's way.
ROUTE_MARGIN = 0.1
#: How far (m) a moved thing keeps from the waypoint itself, where the robot stops and looks
#: round (so it is in the camera's view from there, not under it).
WAYPOINT_CLEARANCE = 1.0
#: Height (m) that must be free above a floor spot.
#: How far (m) inside a room's rectangle a spot must stay.
ROOM_MARGIN = 0.05

_Point = tuple[float, float]


def routes(spec: WorldSpec, room: RoomSpec) -> list[tuple[_Point, _Point]]:
    """The straight legs the robot drives in the room: from its waypoint to each doorway of the
    room, or toward each room joined to it openly."""
    centre = (room.x, room.y)
    legs: list[tuple[_Point, _Point]] = []
    for edge in spec.edges:
        if room.id not in (edge.a, edge.b):
            continue
        if edge.kind is EdgeKind.DOOR and edge.x is not None and edge.y is not None:
            legs.append((centre, (edge.x, edge.y)))
            continue
        other = spec.room(edge.b if edge.a == room.id else edge.a)
        if other is not None:
            legs.append((centre, (other.x, other.y)))
    return legs


def _room_area(room: RoomSpec) -> Area:
    box = Box(room.x, room.y, 0.0, 0.0, max(room.width - 2 * ROOM_MARGIN, 0.0),
              max(room.height - 2 * ROOM_MARGIN, 0.0), 0.0)
    return Area(box, 0.0)


def _obstacles(scene: Scene, ignore: set[str]) -> list[Box]:
    robot = scene.robot
    robot_box = Box(robot.x, robot.y, robot.height / 2, 0.0, 2 * robot.radius, 2 * robot.radius,
                    robot.height)
    boxes = [e.box for i, e in scene.entities.items() if i not in ignore and i != robot.held]
    return boxes + scene.wall_boxes + [robot_box]


def floor_spot(scene: Scene, entity_id: str, room: RoomSpec) -> Box | None:
    """The spot on the floor of ``room`` for the entity (see the module docstring), or None."""
    entity = scene.entities[entity_id]
    carried = scene.held_by(entity_id)
    others = _obstacles(scene, {entity_id, *carried})
    legs = routes(scene.spec, room)
    carried_boxes = [scene.entities[c].box for c in carried]

    def clear(box: Box) -> bool:
        if scene.spec.room_at(box.x, box.y) != room.id:
            return False
        centre = (room.x, room.y)
        if segment_box_distance(centre, centre, box) < WAYPOINT_CLEARANCE:
            return False
        if any(segment_box_distance(a, b, box) < ROBOT_RADIUS + ROUTE_MARGIN for a, b in legs):
            return False
        held = hand_layout(box, carried_boxes)
        return not any(overlaps(grown(h, -SPOT_CLEARANCE / 2), o) for h in held for o in others)

    shape = entity.box
    for clearance in (STAND_CLEARANCE, SPOT_CLEARANCE):
        found = _padded_spot(shape, clearance, others, room, clear)
        if found is not None:
            return found
    return None


def _padded_spot(shape: Box, clearance: float, others: list[Box], room: RoomSpec,
                 accept: Callable[[Box], bool]) -> Box | None:
    """A free spot for ``shape`` grown by ``clearance`` (and free up to ``FLOOR_COLUMN``); the
    spot returned is the shape itself, standing on the floor."""
    height = max(shape.height, FLOOR_COLUMN)
    probe = Box(shape.x, shape.y, height / 2, shape.yaw, shape.length + 2 * clearance,
                shape.width + 2 * clearance, height)

    def unpadded(box: Box) -> Box:
        return shape.moved_to(box.x, box.y, shape.height / 2)

    spot = free_spot(probe, _room_area(room), others, (room.x, room.y),
                     lambda box: accept(unpadded(box)))
    return unpadded(spot) if spot is not None else None


def robot_spot(scene: Scene, room: RoomSpec) -> tuple[float, float] | None:
    """Where the robot goes in ``room``: its waypoint, else the nearest free place in it."""
    robot = scene.robot
    side = 2 * robot.radius
    shape = Box(room.x, room.y, robot.height / 2, 0.0, side, side, robot.height)
    others = [e.box for i, e in scene.entities.items() if i != robot.held] + scene.wall_boxes

    def free(box: Box) -> bool:
        return scene.spec.room_at(box.x, box.y) == room.id and \
            not scene.robot_collides(box.x, box.y)

    spot = free_spot(shape, _room_area(room), others, (room.x, room.y), free)
    return (spot.x, spot.y) if spot is not None else None


#: Where removed things wait, in no room: a row far outside every map, one place each.
OFFSTAGE_XY = (-500.0, -500.0)
OFFSTAGE_STEP_M = 5.0


def offstage_spot(scene: Scene, entity_id: str) -> Box:
    """The entity's place off stage (its own, so removed things never overlap)."""
    index = sorted(scene.entities).index(entity_id)
    box = scene.entities[entity_id].box
    return box.moved_to(OFFSTAGE_XY[0] - OFFSTAGE_STEP_M * index, OFFSTAGE_XY[1], 0.0)
