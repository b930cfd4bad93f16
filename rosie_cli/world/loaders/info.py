"""Reader of the original Rosie map format (``.info``) and its ``.names`` sidecar.

The format is line based (see ``shared/rosie-maps/README.md``). Lines are turned into raw
records first (:mod:`rosie_cli.world.loaders.info_lines`), then into a :class:`WorldSpec`
here: ids are assigned in file order, ``scale`` is applied to every coordinate and size, and
room names come from ``name`` lines in the file or in the sidecar. A thing whose line gives no
state starts as the original agent reads it (the catalogue's ``info_state``: a pantry open, a
fridge closed); native world files do not use that.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from rosie_cli.world.catalogue import Catalogue, CategoryInfo, default_catalogue
from rosie_cli.world.loaders.doors import door_box
from rosie_cli.world.loaders.files import read_world_text
from rosie_cli.world.loaders.info_lines import (
    EdgeRecord,
    ObjectRecord,
    RegionRecord,
    parse_lines,
    parse_name_line,
)
from rosie_cli.world.loaders.predicates import PredicateSummary, summarize
from rosie_cli.world.spec import (
    EdgeKind,
    EdgeSpec,
    ObjectSpec,
    ObjectState,
    RobotSpec,
    RoomSpec,
    WallSpec,
    WorldSpec,
    concept_word,
    waypoint_id,
)
from rosie_cli.world.types import Box

DOOR = "door"


@dataclass
class _IdAllocator:
    """Gives every entity a unique id, in file order."""

    used: set[str] = field(default_factory=set)

    def exact_or_next(self, name: str) -> str:
        if name not in self.used:
            self.used.add(name)
            return name
        return self.numbered(concept_word(name))

    def numbered(self, base: str) -> str:
        number = 1
        while f"{base}{number}" in self.used:
            number += 1
        ident = f"{base}{number}"
        self.used.add(ident)
        return ident


def read_names(path: Path) -> dict[str, str]:
    """Room names from a ``.names`` sidecar (``name wpNN WORDS...`` lines)."""
    names: dict[str, str] = {}
    for number, raw in enumerate(read_world_text(path).splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        waypoint, words = parse_name_line(line.split(), path=str(path), line=number)
        names[waypoint] = words
    return names


def load_info(path: Path, catalogue: Catalogue | None = None) -> WorldSpec:
    """Load a ``.info`` map (and the ``.names`` sidecar beside it, if any)."""
    catalogue = catalogue or default_catalogue()
    parsed = parse_lines(read_world_text(path), path=str(path))
    names = dict(parsed.names)
    sidecar = path.with_suffix(".names")
    if sidecar.is_file():
        names.update(read_names(sidecar))
    s = parsed.scale
    rooms = tuple(_room(r, s, names) for r in parsed.regions)
    robot = RobotSpec(0.0, 0.0, 0.0)
    if parsed.robot is not None:
        rx, ry, ryaw = parsed.robot
        robot = RobotSpec(rx * s, ry * s, ryaw, parsed.robot_line)
    ids = _IdAllocator()
    objects = tuple(_object(rec, s, ids, catalogue) for rec in parsed.objects)
    walls = tuple(WallSpec(w.x1 * s, w.y1 * s, w.x2 * s, w.y2 * s, line=w.line)
                  for w in parsed.walls)
    edges = tuple(_edge(e, s) for e in parsed.edges)
    doors = tuple(_door(edge, ids, walls) for edge, record in zip(edges, parsed.edges,
                                                                strict=True) if record.leaf)
    return WorldSpec(
        name=path.stem,
        source=str(path),
        robot=robot,
        rooms=rooms,
        edges=edges,
        walls=walls,
        objects=objects + doors,
    )


def _door(edge: EdgeSpec, ids: _IdAllocator, walls: tuple[WallSpec, ...]) -> ObjectSpec:
    """The door of a ``door`` line: a leaf filling the doorway, open if the line says so
    (ids ``door1``, ``door2``... after every object of the map)."""
    assert edge.x is not None and edge.y is not None
    box = door_box(edge.x, edge.y, edge.yaw, edge.width, walls)
    state = ObjectState.OPEN if edge.is_open else ObjectState.CLOSED
    return ObjectSpec(ids.numbered(DOOR), DOOR, box, state=state, line=edge.line)


def _room(record: RegionRecord, s: float, names: dict[str, str]) -> RoomSpec:
    waypoint = waypoint_id(record.number)
    return RoomSpec(waypoint, names.get(waypoint), record.cx * s, record.cy * s,
                    record.w * s, record.h * s, line=record.line)


def _edge(record: EdgeRecord, s: float) -> EdgeSpec:
    if record.door is None:
        return EdgeSpec(waypoint_id(record.a), waypoint_id(record.b), EdgeKind.OPEN,
                        line=record.line)
    x, y, yaw = record.door
    return EdgeSpec(
        waypoint_id(record.a),
        waypoint_id(record.b),
        EdgeKind.DOOR,
        x * s,
        y * s,
        yaw,
        record.width * s if record.width is not None else None,
        record.is_open,
        line=record.line,
    )


def _object(rec: ObjectRecord, s: float, ids: _IdAllocator, catalogue: Catalogue) -> ObjectSpec:
    summary = summarize(rec.predicates)
    category = catalogue.canonical(summary.category or rec.category)
    info = catalogue.info(category, person=rec.person)
    ident = _object_id(rec, category, summary, ids)
    box = _object_box(rec, s, info.size)
    return ObjectSpec(
        id=ident,
        category=category,
        box=box,
        color=summary.color,
        shape=summary.shape or info.shape,
        name=summary.name,
        modifiers=summary.modifiers,
        grabbable=summary.grabbable,
        state=rec.state or summary.state or _initial_state(info),
        person=rec.person,
        rgb=rec.rgb,
        properties=tuple(sorted(dict(rec.properties + summary.properties).items())),
        line=rec.line,
    )


def _initial_state(info: CategoryInfo) -> ObjectState | None:
    """The state a category starts in when its line says nothing, as the original agent reads
    its maps (the catalogue's ``info_state``: a pantry starts open)."""
    return ObjectState(info.info_state) if info.info_state is not None else None


def _object_id(
    rec: ObjectRecord, category: str, summary: PredicateSummary, ids: _IdAllocator
) -> str:
    if rec.person and summary.name_handle is not None:
        return ids.exact_or_next(summary.name_handle)
    if rec.name is not None:
        return ids.exact_or_next(rec.name.lower())
    return ids.numbered(category)


def _object_box(
    rec: ObjectRecord, s: float, default: tuple[float, float, float] | None
) -> Box:
    yaw = math.radians(rec.rot)
    if rec.size is None:
        # people: no size columns; they stand on the floor and keep their real size
        length, width, height = default or (0.5, 0.5, 1.8)
        return Box(rec.x * s, rec.y * s, height / 2, yaw, length, width, height)
    length, width, height = (v * s for v in rec.size)
    base = rec.z * s - (height / 2 if rec.z_is_centre else 0.0)
    return Box(rec.x * s, rec.y * s, base + height / 2, yaw, length, width, height)
