"""What crosses the line between the simulated world and the agent.

The agent never touches the simulator directly. It receives :class:`PerceptFrame` values from
perception, asks perception a line-of-sight question about a place (:meth:`Perception.line_of_sight`
in ``world.perception``), and sends motor commands whose outcome comes back as a
:class:`CommandResult`. Everything here is immutable data.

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


class Failure(StrEnum):
    """Why a motor command did not succeed."""

    UNKNOWN_TARGET = "unknown-target"
    NOT_VISIBLE = "not-visible"
    NOT_REACHABLE = "not-reachable"
    HAND_FULL = "hand-full"
    NOT_HOLDING = "not-holding"
    NOT_GRABBABLE = "not-grabbable"
    NOT_OPENABLE = "not-openable"
    NOT_ACTIVATABLE = "not-activatable"
    ALREADY = "already"
    CLOSED = "closed"
    NO_ROOM = "no-room"
    NO_PATH = "no-path"
    BAD_DESTINATION = "bad-destination"


@dataclass(frozen=True)
class CommandResult:
    """The controller's report on one motor command."""

    command: MotorCommand
    ok: bool
    duration_s: float
    failure: Failure | None = None
    detail: str = ""


@dataclass(frozen=True)
class Percept:
    """One entity as perception reports it now (only entities currently seen are reported).

    ``id`` is the tracker's identifier, stable over time (it is the world id, e.g. ``fork1``).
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


@dataclass(frozen=True)
class PerceptFrame:
    """One perceptual update: the robot, the view volume and what is visible in it."""

    time_s: float
    robot: RobotState
    view: ViewVolume
    percepts: tuple[Percept, ...]
