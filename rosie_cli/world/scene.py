"""The physical scene: kinematic pybullet bodies used only for collision queries and rays.

One pybullet client (DIRECT mode, no GUI, no stepping) per scene, so several simulations can
live in one process. Every entity has a main body; receptacles with a door and drawers have a
second body (the door panel or the drawer's cover) that is *parked* far below the floor while
the receptacle is open. A door (the leaf in a doorway) has only its main body, parked while the
door is open; it belongs to the regions on both sides of its doorway. A held object's body is
parked too, so that it never blocks a ray; the robot has no body in the ray world at all (a
probe body is moved in only for collision queries). What a person holds (any number of things)
stays in the ray world, side by side in front of the person, and moves with them.
"""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from rosie_cli.errors import WorldFileError
from rosie_cli.world.catalogue import Catalogue, PhysicalKind
from rosie_cli.world.entities import (
    Entity,
    Panel,
    RobotBody,
    closure_panel,
    hand_layout,
    hollow_panels,
    make_entity,
)
from rosie_cli.world.occluders import Child, Occluders, box_child, cylinder_child
from rosie_cli.world.rays import RayHit, RayMemo
from rosie_cli.world.spec import WorldSpec
from rosie_cli.world.types import Box

PARK_Z = -100.0
WALL_ID = "#wall"
COLLISION_SLOP = 0.005
#: How far beyond its leaf the regions on either side of a door are looked for (m).
DOOR_SIDE = 0.2
MIN_HALF = 0.001
#: The most rays cast in one ``rayTestBatch``: pybullet refuses more than
#: ``MAX_RAY_INTERSECTION_BATCH_SIZE`` (16,384), and for exactly that many it returns one hit
#: fewer (measured with pybullet 3.2.7), so a batch stays well below it.
RAY_BATCH = 8192
_Vec = tuple[float, float, float]
#: the pybullet calls that change nothing in the ray world
_QUERIES = frozenset({"rayTestBatch", "getClosestPoints"})

_PYBULLET: Any = None


def pybullet_module() -> Any:
    """Import pybullet once, hiding the build banner it prints on stderr."""
    global _PYBULLET
    if _PYBULLET is None:
        _PYBULLET = _quiet_import()
    return _PYBULLET


def _quiet_import() -> Any:
    sys.stderr.flush()
    try:
        saved = os.dup(2)
    except OSError:
        import pybullet

        return pybullet
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), 2)
            import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
    return pybullet


def _quaternion(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


class Scene:
    """The entities, the walls and the robot, mirrored into a pybullet client."""

    def __init__(self, spec: WorldSpec, catalogue: Catalogue) -> None:
        self.spec = spec
        self._p = pybullet_module()
        self._cid: int = self._p.connect(self._p.DIRECT)
        self._shapes: dict[tuple[Any, ...], int] = {}
        self._owner: dict[int, str] = {}
        self.entities: dict[str, Entity] = {}
        self._main: dict[str, int] = {}
        self._closure: dict[str, tuple[int, _Vec]] = {}
        self.robot = RobotBody.from_spec(spec.robot)
        #: person id -> the objects the person holds, in the order they got them (never empty)
        self.person_holding: dict[str, list[str]] = {}
        #: person id -> what the person heard the robot say, in order
        self.heard: dict[str, list[str]] = {}
        self.wall_boxes: list[Box] = [wall.box() for wall in spec.walls]
        self._walls: list[tuple[int, Box]] = []
        self._probe = -1
        #: the hits of rays cast since a body last moved (``world/rays.py``)
        self.rays = RayMemo()
        #: every body's boxes where they are, to decide rays without casting them
        self.occluders = Occluders(self._owner)
        self._closed = self._cid < 0
        if self._closed:
            raise WorldFileError("cannot start the physics engine (pybullet)", path=spec.source)
        try:
            self._build(spec, catalogue)
        except self._p.error as exc:
            self.close()
            raise WorldFileError(f"cannot build the physical scene: {exc}",
                                 path=spec.source) from exc

    # ------------------------------------------------------------------ building

    def _build(self, spec: WorldSpec, catalogue: Catalogue) -> None:
        for wall_box in self.wall_boxes:
            body = self._box_body(wall_box)
            self._owner[body] = WALL_ID
            self._walls.append((body, wall_box))
        for obj in sorted(spec.objects, key=lambda o: o.id):
            self._add(make_entity(obj, catalogue))
        radius, height = self.robot.radius, self.robot.height
        shape = self._call("createCollisionShape", self._p.GEOM_CYLINDER, radius=radius,
                           height=height)
        self._probe = int(self._call("createMultiBody", 0, shape,
                                     basePosition=(0.0, 0.0, PARK_Z)))

    def _call(self, name: str, *args: Any, **kwargs: Any) -> Any:
        if name not in _QUERIES:  # a body created or moved: the rays' hits may change
            self.rays.forget()
        return getattr(self._p, name)(*args, physicsClientId=self._cid, **kwargs)

    def _box_shape(self, half: _Vec) -> int:
        half = _clamped(half)
        key = ("box", *(round(v, 5) for v in half))
        if key not in self._shapes:
            self._shapes[key] = self._call("createCollisionShape", self._p.GEOM_BOX,
                                           halfExtents=half)
        return self._shapes[key]

    def _box_body(self, box: Box) -> int:
        half = (box.length / 2, box.width / 2, box.height / 2)
        body = int(self._call("createMultiBody", 0, self._box_shape(half),
                              basePosition=(box.x, box.y, box.z),
                              baseOrientation=_quaternion(box.yaw)))
        return self._mirrored(body, [box_child(_clamped(half))], box, box.yaw)

    def _mirrored(self, body: int, children: list[Child], box: Box, yaw: float) -> int:
        """The body, its boxes told to the occluders where it was created."""
        self.occluders.add(body, children, (box.x, box.y, box.z), yaw)
        return body

    def _compound_body(self, box: Box, panels: list[Panel]) -> int:
        shape = self._call(
            "createCollisionShapeArray",
            [self._p.GEOM_BOX] * len(panels),
            halfExtents=[_clamped(half) for half, _ in panels],
            collisionFramePositions=[centre for _, centre in panels],
        )
        body = int(self._call("createMultiBody", 0, shape, basePosition=(box.x, box.y, box.z),
                              baseOrientation=_quaternion(box.yaw)))
        return self._mirrored(body, [box_child(_clamped(h), c) for h, c in panels], box,
                              box.yaw)

    def _person_body(self, box: Box) -> int:
        radius = max(min(box.length, box.width) / 2, MIN_HALF)
        key = ("cylinder", round(radius, 5), round(box.height, 5))
        if key not in self._shapes:
            self._shapes[key] = self._call("createCollisionShape", self._p.GEOM_CYLINDER,
                                           radius=radius, height=box.height)
        body = int(self._call("createMultiBody", 0, self._shapes[key],
                              basePosition=(box.x, box.y, box.z)))
        return self._mirrored(body, [cylinder_child(radius, box.height)], box, 0.0)

    def _add(self, entity: Entity) -> None:
        self.entities[entity.id] = entity
        if entity.info.receptacle:
            body = self._compound_body(entity.box, hollow_panels(entity))
        elif entity.kind is PhysicalKind.PERSON:
            body = self._person_body(entity.box)
        else:
            body = self._box_body(entity.box)
        self._main[entity.id] = body
        self._owner[body] = entity.id
        closure = closure_panel(entity)
        if closure is not None:
            half, centre = closure
            panel = Box(0.0, 0.0, 0.0, 0.0, 2 * half[0], 2 * half[1], 2 * half[2])
            closure_body = self._box_body(panel)
            self._closure[entity.id] = (closure_body, centre)
            self._owner[closure_body] = entity.id
        self._place_bodies(entity)

    # ------------------------------------------------------------------ state changes

    def _reset(self, body: int, position: _Vec, yaw: float) -> None:
        self._call("resetBasePositionAndOrientation", body, position, _quaternion(yaw))
        self.occluders.place(body, position, yaw)

    def _place_bodies(self, entity: Entity) -> None:
        b = entity.box
        if entity.id == self.robot.held or (entity.kind is PhysicalKind.DOOR and entity.is_open):
            self._reset(self._main[entity.id], (b.x, b.y, PARK_Z), 0.0)
        else:
            self._reset(self._main[entity.id], (b.x, b.y, b.z), b.yaw)
        if entity.id in self._closure:
            body, (lx, ly, lz) = self._closure[entity.id]
            c, s = math.cos(b.yaw), math.sin(b.yaw)
            z = b.z + lz if entity.is_open is False else PARK_Z
            self._reset(body, (b.x + c * lx - s * ly, b.y + s * lx + c * ly, z), b.yaw)

    def move(self, entity_id: str, box: Box) -> None:
        """Put an entity's box somewhere else (bodies follow; so does what a person holds)."""
        entity = self.entities[entity_id]
        entity.box = box
        self._place_bodies(entity)
        if entity_id in self.person_holding:
            self._carry(entity_id)

    def refresh(self, entity_id: str) -> None:
        """Re-place the bodies of an entity after its state changed."""
        self._place_bodies(self.entities[entity_id])

    def hold(self, entity_id: str, held_yaw: float) -> None:
        """The robot grasps the entity: it moves with the gripper and leaves the ray world."""
        self.robot.held = entity_id
        self.robot.held_yaw = held_yaw
        self.update_held()

    def release(self, box: Box) -> str | None:
        """The robot lets go of what it holds, which ends up in ``box``."""
        held = self.robot.held
        self.robot.held = None
        if held is not None:
            self.move(held, box)
        return held

    def holder_of(self, entity_id: str) -> str | None:
        """The person who holds the entity, or None."""
        for person, held in self.person_holding.items():
            if entity_id in held:
                return person
        return None

    def held_by(self, person_id: str) -> list[str]:
        """What the person holds, in the order they got it."""
        return list(self.person_holding.get(person_id, ()))

    def give(self, person_id: str) -> str | None:
        """The robot hands what it holds to the person, who holds it in front of them, beside
        what they hold already."""
        held = self.robot.held
        if held is not None:
            self.hand_to(person_id, held)
        return held

    def hand_to(self, person_id: str, entity_id: str) -> None:
        """The person holds the entity now (whoever held it before lets go)."""
        self.let_go(entity_id)
        self.person_holding.setdefault(person_id, []).append(entity_id)
        self._carry(person_id)

    def let_go(self, entity_id: str) -> None:
        """Whoever holds the entity stops holding it (it stays where it is; what else a person
        holds closes up)."""
        if self.robot.held == entity_id:
            self.robot.held = None
            self._place_bodies(self.entities[entity_id])
        person = self.holder_of(entity_id)
        if person is not None:
            self.person_holding[person].remove(entity_id)
            if self.person_holding[person]:
                self._carry(person)
            else:
                del self.person_holding[person]

    def _carry(self, person_id: str) -> None:
        held = [self.entities[i] for i in self.person_holding[person_id]]
        boxes = hand_layout(self.entities[person_id].box, [e.box for e in held])
        for entity, box in zip(held, boxes, strict=True):
            entity.box = box
            self._place_bodies(entity)

    def update_held(self) -> None:
        held = self.robot.held
        if held is not None:
            entity = self.entities[held]
            entity.box = self.robot.hand_box(entity.box)
            self._place_bodies(entity)

    # ------------------------------------------------------------------ queries

    @contextmanager
    def looking_from(self, x: float, y: float, yaw: float) -> Iterator[None]:
        """The robot put at a pose for a question (what it would see from there), then put
        back where it was."""
        robot = self.robot
        saved = (robot.x, robot.y, robot.yaw)
        robot.x, robot.y, robot.yaw = x, y, yaw
        self.update_held()
        try:
            yield
        finally:
            robot.x, robot.y, robot.yaw = saved
            self.update_held()

    def room_of(self, entity_id: str) -> str | None:
        if entity_id == self.robot.held:
            return self.robot_room()
        person = self.holder_of(entity_id)
        if person is not None:
            return self.room_of(person)
        box = self.entities[entity_id].box
        return self.spec.room_at(box.x, box.y)

    def rooms_of(self, entity_id: str) -> tuple[str, ...]:
        """The regions an entity is in: both sides of its doorway for a door, else the one."""
        entity = self.entities[entity_id]
        if entity.kind is PhysicalKind.DOOR:
            found = self._door_sides(entity)
            if found:
                return found
        room = self.room_of(entity_id)
        return (room,) if room is not None else ()

    def _door_sides(self, door: Entity) -> tuple[str, ...]:
        box, step = door.box, door.box.length / 2 + DOOR_SIDE
        dx, dy = math.cos(box.yaw) * step, math.sin(box.yaw) * step
        sides = (self.spec.room_at(box.x - dx, box.y - dy),
                 self.spec.room_at(box.x + dx, box.y + dy))
        return tuple(dict.fromkeys(r for r in sides if r is not None))

    def robot_room(self) -> str | None:
        return self.spec.room_at(self.robot.x, self.robot.y)

    def robot_collides(self, x: float, y: float, ignore: frozenset[str] = frozenset()) -> bool:
        """Whether the robot's cylinder at (x, y) would collide with anything but ``ignore``."""
        r, h = self.robot.radius, self.robot.height
        lo, hi = (x - r, y - r, 0.0), (x + r, y + r, h)
        skip = ignore | {self.robot.held}
        candidates = [self._main[e.id] for e in self.entities.values()
                      if e.id not in skip and _aabb_hit(e.box, lo, hi)]
        candidates += [self._closure[i][0] for i, e in self.entities.items()
                       if i in self._closure and e.is_open is False and i not in ignore
                       and _aabb_hit(e.box, lo, hi)]
        candidates += [body for body, box in self._walls if _aabb_hit(box, lo, hi)]
        self._reset(self._probe, (x, y, h / 2 + 0.001), 0.0)
        try:
            for body in candidates:
                points = self._call("getClosestPoints", self._probe, body, 0.0)
                if any(point[8] < -COLLISION_SLOP for point in points):
                    return True
            return False
        finally:
            self._reset(self._probe, (0.0, 0.0, PARK_Z), 0.0)

    def cast(self, starts: list[_Vec], ends: list[_Vec]) -> list[RayHit]:
        """The first thing each ray hits (rays cast since nothing moved are not cast again)."""
        return self.rays.cast(starts, ends, self._cast)

    def _cast(self, starts: list[_Vec], ends: list[_Vec]) -> list[RayHit]:
        """Cast rays (in batches pybullet takes); report the first thing each one hits."""
        hits: list[RayHit] = []
        owners = self._owner
        for begin in range(0, len(starts), RAY_BATCH):
            results = self._call("rayTestBatch", starts[begin:begin + RAY_BATCH],
                                 ends[begin:begin + RAY_BATCH], numThreads=1)
            hits += [RayHit(owners.get(body) if body >= 0 else None, float(fraction),
                            tuple(position))
                     for body, _link, fraction, position, _normal in results]
        return hits

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self._p.disconnect(physicsClientId=self._cid)


def _clamped(half: _Vec) -> _Vec:
    return (max(half[0], MIN_HALF), max(half[1], MIN_HALF), max(half[2], MIN_HALF))


def _aabb_hit(box: Box, lo: _Vec, hi: _Vec) -> bool:
    (x0, y0, z0), (x1, y1, z1) = box.aabb()
    return x0 < hi[0] and lo[0] < x1 and y0 < hi[1] and lo[1] < y1 and z0 < hi[2] and lo[2] < z1
