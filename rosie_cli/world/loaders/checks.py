"""A world checked whole before anything is built from it, the same way for every format.

The loaders read each line or table on its own; here the finished :class:`WorldSpec` is
checked as a whole: every number finite and in a sane range (sizes from ``MIN_SIZE`` to
``MAX_SIZE``, positions within ``MAX_DISTANCE`` of the origin, headings within
``MAX_TURN``), regions of positive size with distinct ids, edges and doors between two
existing regions, and the robot starting inside a region and free (its disc overlapping no wall
and no object). Every problem found is listed (the first ``SHOWN_PROBLEMS``), each with its
line where the loader knew it and the entry it is about; the error's line is the first one's.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

from rosie_cli.errors import WorldFileError
from rosie_cli.world.catalogue import Catalogue, PhysicalKind
from rosie_cli.world.entities import ROBOT_HEIGHT, ROBOT_RADIUS, make_entity
from rosie_cli.world.geometry import circle_hits_box, footprint_contains
from rosie_cli.world.scene import COLLISION_SLOP
from rosie_cli.world.spec import (
    EdgeKind,
    EdgeSpec,
    ObjectSpec,
    ObjectState,
    RoomSpec,
    WallSpec,
    WorldSpec,
)
from rosie_cli.world.types import Box

MIN_SIZE = 0.001
"""The smallest length, width or height of an object, a wall or a doorway (m)."""
MAX_SIZE = 100.0
"""The largest length, width or height of an object, a wall or a doorway (m)."""
MAX_DISTANCE = 1000.0
"""How far from the origin anything may be (m): positions within 1 km."""
MAX_REGION = 2 * MAX_DISTANCE
"""The largest width or height of a region (m)."""
MAX_TURN = 4 * math.pi
"""The largest heading either way (radians; 720 degrees)."""
MAX_OBJECTS = 10_000
"""The most objects (furniture, things, people and doors) a world may have."""
SHOWN_PROBLEMS = 5

_SIZE_RANGE = "from 1 mm to 100 m"
_PLACE_RANGE = "within 1 km (1000 m) of the origin"


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a world: where (the line, if known, and the entry) and what."""

    line: int | None
    entry: str
    message: str

    def text(self) -> str:
        where = self.entry if self.line is None else f"line {self.line}, {self.entry}"
        return f"{where}: {self.message}"


def check_world(spec: WorldSpec, catalogue: Catalogue) -> None:
    """Raise WorldFileError listing what is wrong with the world, if anything is."""
    found = world_problems(spec, catalogue)
    if not found:
        return
    first = found[0]
    lines = [f"{first.entry}: {first.message}"]
    if len(found) > 1:
        lines.append(f"(and {len(found) - 1} more problem{'s' if len(found) > 2 else ''}:)")
        lines += [f"  {p.text()}" for p in found[1:SHOWN_PROBLEMS]]
        if len(found) > SHOWN_PROBLEMS:
            lines.append(f"  ... {len(found) - SHOWN_PROBLEMS} more")
    raise WorldFileError("\n".join(lines), path=spec.source, line=first.line)


def world_problems(spec: WorldSpec, catalogue: Catalogue) -> list[Problem]:
    """Everything wrong with the world, in the order of its parts: robot, regions, edges,
    walls, objects; then where the robot starts (only when its numbers are sane)."""
    found = list(_robot_numbers(spec))
    for room in spec.rooms:
        found += _room_problems(room)
    found += _duplicate_regions(spec.rooms)
    room_ids = {room.id for room in spec.rooms}
    for edge in spec.edges:
        found += _edge_problems(edge, room_ids)
    for wall in spec.walls:
        found += _wall_problems(wall)
    if len(spec.objects) > MAX_OBJECTS:
        found.append(Problem(None, "objects", f"{len(spec.objects):,} objects; a world has "
                             f"at most {MAX_OBJECTS:,}"))
    for obj in spec.objects:
        found += _object_problems(obj)
    if not found:
        found += _robot_place(spec, catalogue)
    return found


# ---------------------------------------------------------------- numbers


def _number(value: float | None) -> str:
    return "?" if value is None else f"{value:g}"


def _far(x: float, y: float) -> bool:
    """Whether a point is not a finite point within MAX_DISTANCE of the origin."""
    return not (math.isfinite(x) and math.isfinite(y) and math.hypot(x, y) <= MAX_DISTANCE)


def _bad_size(value: float, low: float = MIN_SIZE, high: float = MAX_SIZE) -> bool:
    return not (math.isfinite(value) and low <= value <= high)


def _bad_turn(yaw: float) -> bool:
    return not (math.isfinite(yaw) and abs(yaw) <= MAX_TURN)


def _turn_problem(line: int | None, entry: str, yaw: float) -> Problem:
    degrees = math.degrees(yaw) if math.isfinite(yaw) else yaw
    return Problem(line, entry, f"heading {_number(degrees)} degrees is out of range (from "
                                f"{-math.degrees(MAX_TURN):g} to {math.degrees(MAX_TURN):g})")


def _robot_numbers(spec: WorldSpec) -> Iterator[Problem]:
    robot = spec.robot
    if _far(robot.x, robot.y):
        yield Problem(robot.line, "the robot", f"start ({_number(robot.x)}, "
                      f"{_number(robot.y)}) is out of range: positions are {_PLACE_RANGE}")
    if _bad_turn(robot.yaw):
        yield _turn_problem(robot.line, "the robot", robot.yaw)


def _room_problems(room: RoomSpec) -> Iterator[Problem]:
    entry = f"region {room.id}" + (f" ({room.name})" if room.name else "")
    if _far(room.x, room.y):
        yield Problem(room.line, entry, f"centre ({_number(room.x)}, {_number(room.y)}) is out "
                      f"of range: positions are {_PLACE_RANGE}")
    for what, value in (("width", room.width), ("height", room.height)):
        if math.isfinite(value) and value <= 0:
            yield Problem(room.line, entry, f"{what} {_number(value)} m: a region's width and "
                          "height must be positive")
        elif _bad_size(value, 0.0, MAX_REGION):
            yield Problem(room.line, entry, f"{what} {_number(value)} m is out of range: a "
                          f"region is at most {MAX_REGION:g} m across")


def _duplicate_regions(rooms: tuple[RoomSpec, ...]) -> Iterator[Problem]:
    first: dict[str, RoomSpec] = {}
    for room in rooms:
        if room.id in first:
            earlier = first[room.id].line
            also = f" (first given at line {earlier})" if earlier is not None else ""
            yield Problem(room.line, f"region {room.id}", f"given twice{also}")
        else:
            first[room.id] = room


def _edge_problems(edge: EdgeSpec, room_ids: set[str]) -> Iterator[Problem]:
    kind = "door" if edge.kind is EdgeKind.DOOR else "edge"
    entry = f"the {kind} between {edge.a} and {edge.b}"
    for end in dict.fromkeys((edge.a, edge.b)):
        if end not in room_ids:
            known = ", ".join(sorted(room_ids)) or "none"
            yield Problem(edge.line, entry, f"there is no region {end} (regions: {known})")
    if edge.a == edge.b:
        yield Problem(edge.line, entry, "joins a region to itself: an edge joins two regions")
    if edge.x is not None and edge.y is not None and _far(edge.x, edge.y):
        yield Problem(edge.line, entry, f"doorway ({_number(edge.x)}, {_number(edge.y)}) is out "
                      f"of range: positions are {_PLACE_RANGE}")
    if edge.width is not None and _bad_size(edge.width):
        yield Problem(edge.line, entry, f"width {_number(edge.width)} m is out of range: "
                      f"sizes are {_SIZE_RANGE}")
    if _bad_turn(edge.yaw):
        yield _turn_problem(edge.line, entry, edge.yaw)


def _wall_problems(wall: WallSpec) -> Iterator[Problem]:
    entry = f"the wall from ({_number(wall.x1)}, {_number(wall.y1)}) to ({_number(wall.x2)}, " \
            f"{_number(wall.y2)})"
    if _far(wall.x1, wall.y1) or _far(wall.x2, wall.y2):
        yield Problem(wall.line, entry, f"out of range: positions are {_PLACE_RANGE}")
    for what, value in (("thickness", wall.thickness), ("height", wall.height)):
        if _bad_size(value):
            yield Problem(wall.line, entry, f"{what} {_number(value)} m is out of range: "
                          f"sizes are {_SIZE_RANGE}")


def object_entry(obj: ObjectSpec) -> str:
    """How a message names an object: its id and category."""
    return f"{obj.id} (a {obj.category})" if obj.id != obj.category else obj.id


def _object_problems(obj: ObjectSpec) -> Iterator[Problem]:
    box, entry = obj.box, object_entry(obj)
    if _far(box.x, box.y) or not (math.isfinite(box.z) and abs(box.z) <= MAX_DISTANCE):
        yield Problem(obj.line, entry, f"position ({_number(box.x)}, {_number(box.y)}, "
                      f"{_number(box.bottom)}) is out of range: positions are {_PLACE_RANGE}")
    sizes = (box.length, box.width, box.height)
    if any(_bad_size(value) for value in sizes):
        shown = " x ".join(_number(value) for value in sizes)
        yield Problem(obj.line, entry, f"size {shown} m is out of range: lengths, widths and "
                      f"heights are {_SIZE_RANGE}")
    if _bad_turn(box.yaw):
        yield _turn_problem(obj.line, entry, box.yaw)


# ---------------------------------------------------------------- where the robot starts


def _robot_place(spec: WorldSpec, catalogue: Catalogue) -> list[Problem]:
    """The robot inside a region, and free of every wall and object."""
    robot = spec.robot
    where = f"start ({robot.x:g}, {robot.y:g})"
    if spec.rooms and spec.room_at(robot.x, robot.y) is None:
        regions = "; ".join(_extent(room) for room in spec.rooms[:3])
        more = "..." if len(spec.rooms) > 3 else ""
        return [Problem(robot.line, "the robot", f"{where} is in no region: the robot must "
                        f"start inside one ({regions}{more})")]
    found = []
    for wall in spec.walls:
        if circle_hits_box(robot.x, robot.y, ROBOT_RADIUS - COLLISION_SLOP, wall.box()):
            line = f" (line {wall.line})" if wall.line is not None else ""
            found.append(Problem(robot.line, "the robot", f"{where} is in the wall from "
                                 f"({wall.x1:g}, {wall.y1:g}) to ({wall.x2:g}, {wall.y2:g})"
                                 f"{line}: the robot must start free of walls"))
    for obj in spec.objects:
        box = _blocking_box(obj, catalogue)
        if box is not None and _hits(robot.x, robot.y, box, obj, catalogue):
            found.append(_inside_problem(spec, obj, box))
    return found


def _extent(room: RoomSpec) -> str:
    x0, x1 = room.x - room.width / 2, room.x + room.width / 2
    y0, y1 = room.y - room.height / 2, room.y + room.height / 2
    return f"{room.id} covers x {x0:g} to {x1:g}, y {y0:g} to {y1:g}"


def _blocking_box(obj: ObjectSpec, catalogue: Catalogue) -> Box | None:
    """Where the object stands in the robot's way at the start (None: not in its way): an
    open door is out of the way, an open drawer is slid out, anything wholly above the robot
    or below the floor is not in its way."""
    entity = make_entity(obj, catalogue)
    if entity.kind is PhysicalKind.DOOR and obj.state is ObjectState.OPEN:
        return None
    box = entity.open_box() if entity.kind is PhysicalKind.DRAWER and \
        obj.state is ObjectState.OPEN else obj.box
    if box.bottom >= ROBOT_HEIGHT or box.top <= 0.0:
        return None
    return box


def _hits(x: float, y: float, box: Box, obj: ObjectSpec, catalogue: Catalogue) -> bool:
    """Whether the robot's disc at (x, y) overlaps the object (a person is an upright
    cylinder, everything else its box)."""
    reach = ROBOT_RADIUS - COLLISION_SLOP
    if catalogue.info(obj.category, person=obj.person).kind is PhysicalKind.PERSON:
        person = min(box.length, box.width) / 2
        return math.hypot(x - box.x, y - box.y) < reach + person
    return circle_hits_box(x, y, reach, box)


def _inside_problem(spec: WorldSpec, obj: ObjectSpec, box: Box) -> Problem:
    robot = spec.robot
    how = "inside" if footprint_contains(robot.x, robot.y, box) else "overlapping"
    line = f" (line {obj.line})" if obj.line is not None else ""
    return Problem(robot.line, "the robot", f"start ({robot.x:g}, {robot.y:g}) is {how} "
                   f"{object_entry(obj)}{line}: the robot (a disc of radius {ROBOT_RADIUS:g} m) "
                   "must start free of every object")
