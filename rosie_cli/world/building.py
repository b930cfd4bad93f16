"""The building's layout as the robot is told it: regions, their kinds, and passages.

:func:`known_map` turns the rooms and edges of a :class:`WorldSpec` into the agent's
:class:`KnownMap`. :func:`with_default_region` gives a world without regions one region.

The kind of a region (:class:`RegionKind`) follows this rule, in order:

1. a region whose name has the word ``hall`` or ``hallway`` (``south hallway``) is a HALLWAY;
   any other named region is a ROOM (``messhall`` is one word: a ROOM);
2. an unnamed region that is long and thin (its long side at least ``THIN_RATIO`` times its
   short side) is a HALLWAY;
3. an unnamed square-ish region joined openly (no doorway) to at least two hallways is a
   HALLWAY too: a corner or crossing of hallways (applied until nothing changes);
4. any other unnamed region is a ROOM.
"""

from __future__ import annotations

import re

from rosie_cli.world.spec import EdgeKind, RoomSpec, WorldSpec
from rosie_cli.world.types import KnownMap, Passage, Region, RegionKind

THIN_RATIO = 2.0
"""Long side / short side from which an unnamed region counts as a hallway."""

DEFAULT_REGION_ID = "wp01"
DEFAULT_REGION_MARGIN = 0.5
"""How far (m) the default region reaches past the robot and objects of a world without walls."""

_HALL_WORD = re.compile(r"\bhall(way)?s?\b")


def _named_kind(room: RoomSpec) -> RegionKind | None:
    """The kind by rules 1 and 2, or None when the shape and name do not decide it."""
    if room.name is not None:
        return RegionKind.HALLWAY if _HALL_WORD.search(room.name.lower()) else RegionKind.ROOM
    long_side, short_side = max(room.width, room.height), min(room.width, room.height)
    return RegionKind.HALLWAY if long_side >= THIN_RATIO * short_side else None


def region_kinds(spec: WorldSpec) -> dict[str, RegionKind]:
    """The kind of every region of the world (the rule is in the module's docstring)."""
    decided = {room.id: _named_kind(room) for room in spec.rooms}
    open_neighbours: dict[str, set[str]] = {room.id: set() for room in spec.rooms}
    for edge in spec.edges:
        if edge.kind is EdgeKind.OPEN and edge.a in open_neighbours and edge.b in open_neighbours:
            open_neighbours[edge.a].add(edge.b)
            open_neighbours[edge.b].add(edge.a)
    changed = True
    while changed:
        changed = False
        for ident, kind in decided.items():
            halls = [n for n in open_neighbours[ident] if decided[n] is RegionKind.HALLWAY]
            if kind is None and len(halls) >= 2:
                decided[ident] = RegionKind.HALLWAY
                changed = True
    return {ident: kind or RegionKind.ROOM for ident, kind in decided.items()}


def known_map(spec: WorldSpec) -> KnownMap:
    """The regions (sorted by waypoint) and passages (each with a < b, sorted) of the world."""
    kinds = region_kinds(spec)
    regions = tuple(
        Region(room.id, room.name.lower() if room.name else None, kinds[room.id],
               room.x, room.y, room.width, room.height)
        for room in sorted(spec.rooms, key=lambda r: r.id)
    )
    passages: set[Passage] = set()
    for edge in spec.edges:
        a, b = sorted((edge.a, edge.b))
        door = None
        if edge.kind is EdgeKind.DOOR and edge.x is not None and edge.y is not None:
            door = (edge.x, edge.y)
        passages.add(Passage(a, b, door))
    ordered = sorted(passages, key=lambda p: (p.a, p.b, p.door is not None, p.door or (0, 0)))
    return KnownMap(regions, tuple(ordered))


def _extent(spec: WorldSpec) -> tuple[float, float, float, float]:
    """The walls' extent (x0, y0, x1, y1), grown to take in the robot and every object."""
    xs: list[float] = []
    ys: list[float] = []
    for wall in spec.walls:
        xs += [wall.x1, wall.x2]
        ys += [wall.y1, wall.y2]
    margin = 0.0 if spec.walls else DEFAULT_REGION_MARGIN
    points = [(spec.robot.x, spec.robot.y)] + [(o.box.x, o.box.y) for o in spec.objects]
    xs += [p[0] - margin for p in points] + [p[0] + margin for p in points]
    ys += [p[1] - margin for p in points] + [p[1] + margin for p in points]
    return min(xs), min(ys), max(xs), max(ys)


def with_default_region(spec: WorldSpec) -> WorldSpec:
    """The world itself if it has regions; else the same world with one unnamed region
    ``wp01`` covering the walls' extent (and the robot and every object's centre)."""
    if spec.rooms:
        return spec
    x0, y0, x1, y1 = _extent(spec)
    width = max(x1 - x0, 2 * DEFAULT_REGION_MARGIN)
    height = max(y1 - y0, 2 * DEFAULT_REGION_MARGIN)
    room = RoomSpec(DEFAULT_REGION_ID, None, (x0 + x1) / 2, (y0 + y1) / 2, width, height)
    return WorldSpec(spec.name, spec.source, spec.robot, (room,), spec.edges, spec.walls,
                     spec.objects)
