"""The changing state of the world: entities (built from the spec) and the robot's body."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from rosie_cli.world.catalogue import Catalogue, CategoryInfo, PhysicalKind
from rosie_cli.world.geometry import IN_MARGIN, to_world
from rosie_cli.world.spec import ObjectSpec, ObjectState, RobotSpec
from rosie_cli.world.types import Box

#: The property of a thing with a lock, and its values (perceived as the thing's state).
LOCK_PROPERTY = "is-locked"
LOCKED, NOT_LOCKED = "locked", "not-locked"
LOCK_STATES = frozenset({LOCKED, NOT_LOCKED})

ROBOT_RADIUS = 0.3
ROBOT_HEIGHT = 1.3
ROBOT_REACH = 0.9
HAND_HEIGHT = 1.0
HAND_GAP = 0.05


@dataclass
class Entity:
    """One thing in the world (furniture, object or person) with its current state."""

    id: str
    category: str
    info: CategoryInfo
    box: Box
    color: str | None = None
    shape: str | None = None
    name: str | None = None
    modifiers: frozenset[str] = frozenset()
    grabbable: bool = False
    is_open: bool | None = None
    is_on: bool | None = None
    properties: dict[str, str] = field(default_factory=dict)

    @property
    def kind(self) -> PhysicalKind:
        return self.info.kind

    @property
    def openable(self) -> bool:
        return self.is_open is not None

    @property
    def activatable(self) -> bool:
        return self.is_on is not None

    @property
    def lockable(self) -> bool:
        """A thing with a lock (the truck: ``properties = { is-locked = "not-locked" }``)."""
        return self.properties.get(LOCK_PROPERTY) in LOCK_STATES

    @property
    def accessible(self) -> bool:
        """Things can be put in or taken out: always-open receptacles, or open ones."""
        return self.info.receptacle and self.is_open is not False

    def states(self) -> frozenset[str]:
        """Perceivable state words."""
        words: set[str] = set()
        if self.is_open is not None:
            words.add("open" if self.is_open else "closed")
        if self.is_on is not None:
            words.add("activated" if self.is_on else "not-activated")
        if self.lockable:
            words.add(self.properties[LOCK_PROPERTY])
        return frozenset(words)

    def slide_offset(self) -> float:
        """How far a drawer moves along its heading when it opens."""
        return self.info.slide * self.box.length if self.kind is PhysicalKind.DRAWER else 0.0

    def open_box(self) -> Box:
        """The box this entity occupies when open (drawers slide out; others stay)."""
        if self.kind is not PhysicalKind.DRAWER or self.is_open:
            return self.box
        dx = math.cos(self.box.yaw) * self.slide_offset()
        dy = math.sin(self.box.yaw) * self.slide_offset()
        return self.box.moved_to(self.box.x + dx, self.box.y + dy, self.box.z)

    def visual_box(self) -> Box:
        """The part perception samples: a closed drawer shows only its front panel."""
        if self.kind is not PhysicalKind.DRAWER or self.is_open:
            return self.box
        b, depth = self.box, min(self.info.wall * 2, self.box.length)
        x, y = to_world(b.length / 2 - depth / 2, 0.0, b)
        return Box(x, y, b.z, b.yaw, depth, b.width, b.height)

    def inner_volume(self) -> Box:
        """Receptacles: the volume things can be put in (the shelf or inner floor up)."""
        b, wall = self.box, self.info.wall
        floor = b.bottom + wall
        top = b.top
        if self.kind is PhysicalKind.RECEPTACLE:
            top = b.top - wall
            if wall < self.info.shelf < b.height - wall - 0.05:
                floor = b.bottom + self.info.shelf
        elif self.kind is PhysicalKind.DRAWER:
            top = b.top - wall
        elif self.kind is PhysicalKind.BASIN and self.info.depth is not None:
            floor = max(floor, b.top - self.info.depth)
        margin = wall + IN_MARGIN / 2
        return Box(
            b.x, b.y, (floor + top) / 2, b.yaw,
            max(b.length - 2 * margin, 0.0), max(b.width - 2 * margin, 0.0), max(top - floor, 0.0),
        )

    def shelf_level(self) -> float | None:
        """Height of the inner shelf of a receptacle, if it has one."""
        inner = self.inner_volume()
        if self.kind is PhysicalKind.RECEPTACLE and inner.bottom > self.box.bottom + self.info.wall:
            return inner.bottom
        return None


def make_entity(spec: ObjectSpec, catalogue: Catalogue) -> Entity:
    """The initial state of an entity described by the world file."""
    info = catalogue.info(spec.category, person=spec.person)
    grabbable = info.grabbable if spec.grabbable is None else spec.grabbable
    if info.kind is PhysicalKind.PERSON:
        grabbable = False
    is_open = None
    if info.openable:
        is_open = spec.state is ObjectState.OPEN
    is_on = None
    if info.activatable:
        is_on = spec.state is ObjectState.ACTIVATED
    entity = Entity(
        id=spec.id,
        category=spec.category,
        info=info,
        box=spec.box,
        color=spec.color,
        shape=spec.shape,
        name=spec.name,
        modifiers=frozenset(spec.modifiers),
        grabbable=grabbable,
        is_open=False if is_open else is_open,
        is_on=is_on,
        properties=dict(spec.properties),
    )
    if is_open:
        # an open drawer is described where it stands when closed, then slid out
        entity.box = entity.open_box()
        entity.is_open = True
    return entity


def person_hand_box(person: Box, obj: Box, across: float = 0.0) -> Box:
    """Where an object a person holds is: in front of the person (along the person's
    heading), just clear of the person's cylinder, centred ~1.0 m high, turned as they are;
    ``across`` (m) to the person's left of the middle."""
    radius = min(person.length, person.width) / 2
    x, y = to_world(radius + HAND_GAP + obj.length / 2, across, person)
    return Box(x, y, HAND_HEIGHT, person.yaw, obj.length, obj.width, obj.height)


def hand_layout(person: Box, objs: list[Box]) -> list[Box]:
    """Where the things a person holds are, in the order given: side by side in front of the
    person, a small gap between them, the row centred on the person's heading."""
    total = sum(o.width for o in objs) + HAND_GAP * max(len(objs) - 1, 0)
    left = total / 2
    boxes = []
    for obj in objs:
        boxes.append(person_hand_box(person, obj, left - obj.width / 2))
        left -= obj.width + HAND_GAP
    return boxes


@dataclass
class RobotBody:
    """The robot's pose and gripper."""

    x: float
    y: float
    yaw: float
    radius: float = ROBOT_RADIUS
    height: float = ROBOT_HEIGHT
    reach: float = ROBOT_REACH
    held: str | None = None
    held_yaw: float = 0.0

    @classmethod
    def from_spec(cls, spec: RobotSpec) -> RobotBody:
        return cls(spec.x, spec.y, spec.yaw)

    def hand_box(self, obj: Box) -> Box:
        """Where a held object is: in front of the robot, centred ~1.0 m high."""
        yaw = self.yaw + self.held_yaw
        c, s = abs(math.cos(self.held_yaw)), abs(math.sin(self.held_yaw))
        forward = c * obj.length / 2 + s * obj.width / 2
        probe = Box(self.x, self.y, 0.0, self.yaw, 0.0, 0.0, 0.0)
        x, y = to_world(self.radius + HAND_GAP + forward, 0.0, probe)
        return Box(x, y, HAND_HEIGHT, yaw, obj.length, obj.width, obj.height)


Panel = tuple[tuple[float, float, float], tuple[float, float, float]]
"""A box of a collision shape: its half extents and its centre in the body's frame."""


def hollow_panels(entity: Entity) -> list[Panel]:
    """Panels of a hollow kind in the box frame (x = heading = the open side)."""
    b, t = entity.box, min(entity.info.wall, entity.box.height / 4)
    hl, hw, hh = b.length / 2, b.width / 2, b.height / 2
    kind = entity.kind
    inner = entity.inner_volume()
    floor = inner.bottom - b.z
    panels: list[Panel] = [
        ((hl, hw, t / 2), (0.0, 0.0, floor - t / 2)),
        ((t / 2, hw, hh), (-hl + t / 2, 0.0, 0.0)),
        ((hl, t / 2, hh), (0.0, hw - t / 2, 0.0)),
        ((hl, t / 2, hh), (0.0, -hw + t / 2, 0.0)),
    ]
    if kind is PhysicalKind.RECEPTACLE:
        panels.append(((hl, hw, t / 2), (0.0, 0.0, hh - t / 2)))
        if entity.shelf_level() is not None:
            panels.append(((hl, hw, t / 2), (0.0, 0.0, -hh + t / 2)))
    else:
        panels.append(((t / 2, hw, hh), (hl - t / 2, 0.0, 0.0)))
    return panels


def closure_panel(entity: Entity) -> Panel | None:
    """The door panel (front) or drawer cover (top) that is present only while closed."""
    if not entity.openable:
        return None
    b, t = entity.box, min(entity.info.wall, entity.box.height / 4)
    hl, hw, hh = b.length / 2, b.width / 2, b.height / 2
    if entity.kind is PhysicalKind.DRAWER:
        return ((hl, hw, t / 2), (0.0, 0.0, hh - t / 2))
    return ((t / 2, hw, hh), (hl - t / 2, 0.0, 0.0))
