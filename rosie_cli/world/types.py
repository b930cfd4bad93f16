"""What crosses the line between the simulated world and the agent.

The agent never touches the simulator directly. It receives :class:`PerceptFrame` values from
perception, asks perception a line-of-sight question about a place (:meth:`Perception.line_of_sight`
in ``world.perception``), and sends motor commands whose outcome comes back as a
:class:`CommandResult`. It is given the building's map, a :class:`KnownMap` of regions and
passages (``Simulation.known_map()``). Everything here is immutable data.

Units: metres, seconds; angles in radians unless a name says ``_deg``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum


@dataclass(frozen=True)
class Box:
    """An oriented box standing upright: centre ``(x, y, z)``, heading ``yaw`` about +z.

    ``length`` runs along the heading, ``width`` across it, ``height`` up.
    """

    x: float
    y: float
    z: float
    yaw: float
    length: float
    width: float
    height: float

    @property
    def bottom(self) -> float:
        return self.z - self.height / 2

    @property
    def top(self) -> float:
        return self.z + self.height / 2

    def half_extents_xy(self) -> tuple[float, float]:
        """Half sizes of the axis-aligned footprint that contains the rotated box."""
        c, s = abs(math.cos(self.yaw)), abs(math.sin(self.yaw))
        hl, hw = self.length / 2, self.width / 2
        return (c * hl + s * hw, s * hl + c * hw)

    def aabb(self) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        hx, hy = self.half_extents_xy()
        return (
            (self.x - hx, self.y - hy, self.bottom),
            (self.x + hx, self.y + hy, self.top),
        )

    def moved_to(self, x: float, y: float, z: float) -> Box:
        return Box(x, y, z, self.yaw, self.length, self.width, self.height)


class Relation(StrEnum):
    """Spatial relations that perception-independent geometry can compute."""

    ON = "on"
    IN = "in"


class MotorCommand(StrEnum):
    """The primitive commands the robot controller accepts."""

    MOVE_TO = "move-to"
    FACE = "face"
    TURN = "turn"
    PICK_UP = "pick-up"
    PUT_DOWN = "put-down"
    OPEN = "open"
    CLOSE = "close"
    TURN_ON = "turn-on"
    TURN_OFF = "turn-off"
    LOCK = "lock"
    UNLOCK = "unlock"
    PRESS = "press"
    POUR = "pour"
    GO_TO_XY = "go-to-xy"
    DRIVE = "drive"
    STOP = "stop"
    GIVE = "give"
    SAY = "say"
    WAIT = "wait"


class Failure(StrEnum):
    """Why a motor command did not succeed (and, the last three, why a wait or an innate task
    with arguments it cannot take did not: the agent says them the same way)."""

    UNKNOWN_TARGET = "unknown-target"
    NOT_VISIBLE = "not-visible"
    NOT_REACHABLE = "not-reachable"
    HAND_FULL = "hand-full"
    NOT_HOLDING = "not-holding"
    NOT_GRABBABLE = "not-grabbable"
    NOT_OPENABLE = "not-openable"
    NOT_ACTIVATABLE = "not-activatable"
    NOT_LOCKABLE = "not-lockable"
    NOT_PRESSABLE = "not-pressable"
    NOT_FILLABLE = "not-fillable"
    EMPTY = "empty"
    ALREADY = "already"
    CLOSED = "closed"
    NO_ROOM = "no-room"
    NO_PATH = "no-path"
    BAD_DESTINATION = "bad-destination"
    NOT_A_PERSON = "not-a-person"
    NOT_HEARD = "not-heard"
    NOTHING_THERE = "nothing-there"
    NEVER_HAPPENED = "never-happened"
    ONLY_DESCRIBED = "only-described"
    UNFIT_AMOUNT = "unfit-amount"


@dataclass(frozen=True)
class CommandResult:
    """The controller's report on one motor command."""

    command: MotorCommand
    ok: bool
    duration_s: float
    failure: Failure | None = None
    detail: str = ""
    #: the world id of what was in the way, when something was (a wall: None)
    blocker: str | None = None
    #: the percept id the arm reached for where nothing is (noisy perception)
    absent: str | None = None


@dataclass(frozen=True)
class Percept:
    """One entity as perception reports it now (only entities currently seen are reported).

    ``id`` is the tracker's identifier: with exact perception the world id (``fork1``), stable
    over time; with noisy perception the tracker's own (``p12``), which it may lose, swap,
    merge or split (ch. 5.2).
    ``category`` is the most specific category word (``fork``, ``fridge``, ``chef``...).
    ``states`` holds perceivable state words among: ``open``, ``closed``, ``activated``,
    ``not-activated``. ``modifiers`` holds other adjectives from the world file (``firey``).
    """

    id: str
    category: str
    box: Box
    color: str | None = None
    shape: str | None = None
    name: str | None = None
    states: frozenset[str] = frozenset()
    modifiers: frozenset[str] = frozenset()
    room: str | None = None
    #: the person holding it, when one is (seen in their hand)
    held_by: str | None = None
    #: what a container holds (``water``, ``milk``), when it holds something
    contents: str | None = None
    #: the tracker id of the thing it is a part of (a water cooler's button: the cooler)
    part_of: str | None = None
    #: what a measuring region shows of it while it rests there (``("weight", "312")`` on
    #: the scale, ch. 5.4.1): properties nothing else reveals
    measures: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True)
class RobotState:
    """Proprioception: where the robot is, what it holds, which region it is in."""

    x: float
    y: float
    yaw: float
    waypoint: str | None
    grabbed: str | None
    radius: float
    reach: float


@dataclass(frozen=True)
class ViewVolume:
    """The camera's view region, ignoring occlusion.

    ``pitch`` tilts the optical axis about the horizontal (negative = looking down); the
    vertical field of view is centred on it.
    """

    x: float
    y: float
    z: float
    yaw: float
    hfov: float
    vfov: float
    max_range: float
    pitch: float = 0.0

    def contains(self, px: float, py: float, pz: float) -> bool:
        dx, dy, dz = px - self.x, py - self.y, pz - self.z
        horizontal = math.hypot(dx, dy)
        if horizontal > self.max_range:
            return False
        if horizontal < 1e-6:
            return True
        bearing = math.atan2(dy, dx) - self.yaw
        bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
        if abs(bearing) > self.hfov / 2:
            return False
        return abs(math.atan2(dz, horizontal) - self.pitch) <= self.vfov / 2


class RegionKind(StrEnum):
    """What kind of region a waypoint stands for (the rule is in ``world.building``)."""

    ROOM = "room"
    HALLWAY = "hallway"


@dataclass(frozen=True)
class Region:
    """One waypoint of the known map: a rectangular region centred at the waypoint.

    ``name`` is lower case (``"alice's office"``), or None for an unnamed region.
    """

    waypoint: str
    name: str | None
    kind: RegionKind
    x: float
    y: float
    width: float
    height: float

    def contains(self, px: float, py: float) -> bool:
        inside_x = abs(px - self.x) <= self.width / 2 + 1e-9
        return inside_x and abs(py - self.y) <= self.height / 2 + 1e-9


@dataclass(frozen=True)
class Passage:
    """An edge of the waypoint graph, ``a`` < ``b``: through the doorway point ``door``, or
    open (``door`` None: the regions simply meet)."""

    a: str
    b: str
    door: tuple[float, float] | None

    def other(self, waypoint: str) -> str | None:
        """The waypoint at the other end, or None if ``waypoint`` is not an end."""
        if waypoint == self.a:
            return self.b
        return self.a if waypoint == self.b else None


@dataclass(frozen=True)
class KnownMap:
    """The building's map the robot is given as prior knowledge (not ground truth about
    objects): regions sorted by waypoint, passages sorted by (a, b)."""

    regions: tuple[Region, ...]
    passages: tuple[Passage, ...]

    def region(self, waypoint: str) -> Region | None:
        for region in self.regions:
            if region.waypoint == waypoint:
                return region
        return None

    def neighbours(self, waypoint: str) -> list[tuple[str, Passage]]:
        """The regions joined to ``waypoint``, each with its passage, sorted by waypoint."""
        found = [(other, p) for p in self.passages
                 if (other := p.other(waypoint)) is not None]
        return sorted(found, key=lambda pair: pair[0])


@dataclass(frozen=True)
class PerceptFrame:
    """One perceptual update: the robot, the view volume and what is visible in it."""

    time_s: float
    robot: RobotState
    view: ViewVolume
    percepts: tuple[Percept, ...]
