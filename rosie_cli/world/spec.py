"""The description of a world as a loader produces it: rooms, walls, robot pose and objects.

A :class:`WorldSpec` is immutable; the scene is built from it and keeps the changing state.
Units: metres; angles in radians (loaders convert the degrees of the files). Each part keeps
the line of the file it came from, where the loader knows it, for the messages of
:mod:`rosie_cli.world.loaders.checks`; lines are not compared.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

from rosie_cli.world.types import Box

DEFAULT_WALL_THICKNESS = 0.1
DEFAULT_WALL_HEIGHT = 2.5


class EdgeKind(StrEnum):
    """How two rooms are joined."""

    OPEN = "open"
    DOOR = "door"


class ObjectState(StrEnum):
    """The state words a world file may give an object."""

    OPEN = "open"
    CLOSED = "closed"
    ACTIVATED = "activated"
    NOT_ACTIVATED = "not-activated"


@dataclass(frozen=True)
class RoomSpec:
    """A rectangular region (room or hallway) centred at ``(x, y)``; its id is its waypoint."""

    id: str
    name: str | None
    x: float
    y: float
    width: float
    height: float
    #: the line of the file that gives the region (None when not known); not compared
    line: int | None = field(default=None, compare=False)

    def contains(self, px: float, py: float) -> bool:
        inside_x = abs(px - self.x) <= self.width / 2 + 1e-9
        return inside_x and abs(py - self.y) <= self.height / 2 + 1e-9

    @property
    def area(self) -> float:
        return self.width * self.height


@dataclass(frozen=True)
class EdgeSpec:
    """Rooms ``a`` and ``b`` are joined, openly or through a doorway at ``(x, y)``."""

    a: str
    b: str
    kind: EdgeKind
    x: float | None = None
    y: float | None = None
    yaw: float = 0.0
    width: float | None = None
    is_open: bool = True
    line: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class WallSpec:
    """A straight wall segment from ``(x1, y1)`` to ``(x2, y2)``."""

    x1: float
    y1: float
    x2: float
    y2: float
    thickness: float = DEFAULT_WALL_THICKNESS
    height: float = DEFAULT_WALL_HEIGHT
    line: int | None = field(default=None, compare=False)

    def box(self) -> Box:
        """The wall as a box standing on the floor (a segment of length 0 gives a post)."""
        length = math.hypot(self.x2 - self.x1, self.y2 - self.y1)
        yaw = math.atan2(self.y2 - self.y1, self.x2 - self.x1) if length > 0 else 0.0
        return Box(
            (self.x1 + self.x2) / 2,
            (self.y1 + self.y2) / 2,
            self.height / 2,
            yaw,
            length + self.thickness,
            self.thickness,
            self.height,
        )


@dataclass(frozen=True)
class RobotSpec:
    """The robot's start pose."""

    x: float
    y: float
    yaw: float
    line: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class ObjectSpec:
    """One entity of the world as the file gives it.

    ``box`` is the full box (centre z). ``grabbable`` is ``None`` when the file does not say
    (the catalogue decides). ``state`` is ``None`` when the file does not say (openable
    things then start closed, activatable ones off). ``properties`` keeps other predicates
    the loader understood (``contents``, ``temp_id``, ``controls``, ``is-locked``...).
    """

    id: str
    category: str
    box: Box
    color: str | None = None
    shape: str | None = None
    name: str | None = None
    modifiers: tuple[str, ...] = ()
    grabbable: bool | None = None
    state: ObjectState | None = None
    person: bool = False
    rgb: tuple[int, int, int] | None = None
    properties: tuple[tuple[str, str], ...] = ()
    line: int | None = field(default=None, compare=False)


class PerceptionModel(StrEnum):
    """How perception reports what the camera sees (ch. 5.2): ``exact`` reports each seen
    thing as itself, under its world id; ``noisy`` runs a bottom-up tracker with seeded
    segmentation and tracking errors (E1-E5), under ids of its own."""

    EXACT = "exact"
    NOISY = "noisy"


@dataclass(frozen=True)
class CameraSpec:
    """A camera fixed in the world (the tabletop's Kinect), looking from ``at`` to ``look``;
    without one, the camera is the robot's own."""

    at: tuple[float, float, float]
    look: tuple[float, float, float]


@dataclass(frozen=True)
class PerceptionSpec:
    """A world's perception: its model, a fixed camera, and ``attend``: a category of which
    only one thing's contents are in view at a time (the bins of domain D3, ch. 5.4.1)."""

    model: PerceptionModel = PerceptionModel.EXACT
    camera: CameraSpec | None = None
    attend: str | None = None
    line: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class WorldSpec:
    """A whole world: where it came from, its rooms, connections, walls, robot and objects."""

    name: str
    source: str
    robot: RobotSpec
    rooms: tuple[RoomSpec, ...] = ()
    edges: tuple[EdgeSpec, ...] = ()
    walls: tuple[WallSpec, ...] = ()
    objects: tuple[ObjectSpec, ...] = field(default_factory=tuple)
    perception: PerceptionSpec = field(default_factory=PerceptionSpec)

    def room(self, room_id: str) -> RoomSpec | None:
        for room in self.rooms:
            if room.id == room_id:
                return room
        return None

    def room_named(self, word: str) -> RoomSpec | None:
        """The room whose id or name is ``word`` (names compared without case)."""
        for room in self.rooms:
            if room.id == word or (room.name is not None and room.name.lower() == word.lower()):
                return room
        return None

    def room_at(self, px: float, py: float) -> str | None:
        """Waypoint id of the region containing the point (the smallest one if several)."""
        best: RoomSpec | None = None
        for room in self.rooms:
            if room.contains(px, py) and (best is None or room.area < best.area - 1e-9):
                best = room
        return best.id if best is not None else None

    def object(self, object_id: str) -> ObjectSpec | None:
        for obj in self.objects:
            if obj.id == object_id:
                return obj
        return None


def waypoint_id(number: int) -> str:
    """Region number N is waypoint ``wpNN`` (``1`` -> ``wp01``)."""
    return f"wp{number:02d}"


def concept_word(handle: str) -> str:
    """Rosie's concept handle without its trailing digits (``red1`` -> ``red``)."""
    word = handle.rstrip("0123456789")
    return word if word else handle
