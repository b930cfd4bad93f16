"""Physical changes shared by the robot and the experimenter: spots, opening, containers.

These functions check nothing about the robot's abilities (visibility, reach): the robot
controller does that before calling them; the experimenter does not need to.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import (
    IN_MARGIN,
    circle_hits_box,
    grown,
    is_in,
    is_on,
    overlaps,
)
from rosie_cli.world.placement import Area, free_spot, within
from rosie_cli.world.scene import Scene
from rosie_cli.world.types import Box, Relation

SURFACE_MARGIN = 0.02


def obstacles(scene: Scene, exclude: set[str]) -> list[Box]:
    """Boxes an object being placed must not overlap: other entities and the walls."""
    boxes = [e.box for i, e in scene.entities.items()
             if i not in exclude and i != scene.robot.held]
    return boxes + scene.wall_boxes


def placement_area(dest: Entity, relation: Relation) -> Area:
    """Where things go ON the destination's top or IN its inner volume."""
    if relation is Relation.ON:
        return Area(grown(dest.box, -SURFACE_MARGIN), dest.box.top, overhang=True)
    inner = dest.inner_volume()
    if dest.kind is PhysicalKind.BASIN:
        return Area(inner, inner.bottom, max_centre=dest.box.top - IN_MARGIN - 0.005)
    return Area(inner, inner.bottom, max_top=inner.top)


def find_spot(
    scene: Scene,
    obj: Entity,
    dest: Entity,
    relation: Relation,
    toward: tuple[float, float] | None = None,
    accept: Callable[[Box], bool] | None = None,
) -> Box | None:
    """A free spot for ``obj`` on/in ``dest``, nearest to ``toward`` (default: its centre).

    The object is tried aligned with the destination, then as it is turned now.
    """
    area = placement_area(dest, relation)
    target = toward if toward is not None else (area.box.x, area.box.y)
    exclude = {obj.id, dest.id}
    check = accept
    container = container_of(scene, dest) if relation is Relation.ON else None
    if container is not None:
        # on something inside a receptacle: stay inside the receptacle's inner volume
        exclude.add(container.id)
        check = _inside(container.inner_volume(), accept)
    blocking = obstacles(scene, exclude)
    best: Box | None = None
    yaws = [dest.box.yaw]
    if abs(math.sin(obj.box.yaw - dest.box.yaw)) > 1e-6:  # not the same footprint
        yaws.append(obj.box.yaw)
    for yaw in yaws:
        turned = Box(obj.box.x, obj.box.y, obj.box.z, yaw, obj.box.length, obj.box.width,
                     obj.box.height)
        spot = free_spot(turned, area, blocking, target, check)
        if spot is not None and (best is None or _distance(spot, target) < _distance(best, target)
                                 - 1e-9):
            best = spot
    return best


def _distance(box: Box, point: tuple[float, float]) -> float:
    return math.hypot(box.x - point[0], box.y - point[1])


def _inside(inner: Box, accept: Callable[[Box], bool] | None) -> Callable[[Box], bool]:
    def fits(box: Box) -> bool:
        inside = within(box, inner) and box.top <= inner.top + 1e-9
        return inside and (accept is None or accept(box))

    return fits


def container_of(scene: Scene, entity: Entity) -> Entity | None:
    """The smallest receptacle the entity is in, if any."""
    best: Entity | None = None
    for other in scene.entities.values():
        if other.id == entity.id or not other.info.receptacle:
            continue
        if is_in(entity.box, other.box):
            volume = other.box.length * other.box.width * other.box.height
            if best is None or volume < best.box.length * best.box.width * best.box.height:
                best = other
    return best


def supports_of(scene: Scene, entity: Entity, depth: int = 3) -> list[Entity]:
    """What the entity rests on, and what that rests on (nearest first)."""
    found: list[Entity] = []
    current = entity
    for _ in range(depth):
        below = [o for o in scene.entities.values() if o.id != current.id and o.id not in
                 {f.id for f in found} and o.kind is not PhysicalKind.PERSON
                 and o.id != entity.id and is_on(current.box, o.box)]
        if not below:
            break
        support = max(below, key=lambda o: (o.box.top, o.id))
        found.append(support)
        current = support
    return found


def slide_blocker(scene: Scene, drawer: Entity) -> str | None:
    """What would stop a closed drawer from sliding out: ``'robot'``, an entity id or None."""
    opened = drawer.open_box()
    robot = scene.robot
    if circle_hits_box(robot.x, robot.y, robot.radius, opened) and opened.bottom < robot.height:
        return "robot"
    inside = {e.id for e in scene.entities.values() if is_in(e.box, drawer.box)}
    for other in scene.entities.values():
        if other.id == drawer.id or other.id in inside or other.id == robot.held:
            continue
        if overlaps(grown(opened, -0.005), other.box):
            return other.id
    for wall in scene.wall_boxes:
        if overlaps(grown(opened, -0.005), wall):
            return "a wall"
    return None


def set_open(scene: Scene, entity: Entity, is_open: bool) -> None:
    """Open or close a receptacle; a drawer slides and carries its contents."""
    if entity.is_open is None or entity.is_open == is_open:
        return
    if entity.kind is PhysicalKind.DRAWER:
        contents = [e for e in scene.entities.values()
                    if e.id != entity.id and e.id != scene.robot.held and is_in(e.box, entity.box)]
        offset = entity.slide_offset() * (1.0 if is_open else -1.0)
        dx, dy = math.cos(entity.box.yaw) * offset, math.sin(entity.box.yaw) * offset
        entity.box = entity.box.moved_to(entity.box.x + dx, entity.box.y + dy, entity.box.z)
        for item in contents:
            scene.move(item.id, item.box.moved_to(item.box.x + dx, item.box.y + dy, item.box.z))
    entity.is_open = is_open
    scene.refresh(entity.id)
