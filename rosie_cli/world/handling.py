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
    circle_hits_box,
    footprint_corners,
    grown,
    is_in,
    is_on,
    overlaps,
    to_local,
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


#: How far behind a basin's front edge things go first (m): as deep as someone standing in front
#: still reaches, so a basin fills from the back and what is in it stays in sight.
BASIN_DEPTH = 0.45
#: How far behind a basin's near rim things are hidden from someone standing in front (m).
RIM_SHADOW = 0.2


def placement_area(dest: Entity, relation: Relation) -> Area:
    """Where things go ON the destination's top or IN its inner volume."""
    if relation is Relation.ON:
        return Area(grown(dest.box, -SURFACE_MARGIN), dest.box.top, overhang=True)
    inner = dest.inner_volume()
    if dest.kind is PhysicalKind.BASIN:
        # an open basin: things stand on its floor and may stick out above the rim
        return Area(inner, inner.bottom)
    return Area(inner, inner.bottom, max_top=inner.top)


def deep_in_reach(dest: Entity) -> tuple[float, float]:
    """Where things go first in an open basin: as far back as can be reached from in front of
    it (so the front row stays free for later), never beyond its back."""
    b = dest.box
    inward = max(b.length / 2 - BASIN_DEPTH, -b.length / 2)
    return (b.x + math.cos(b.yaw) * inward, b.y + math.sin(b.yaw) * inward)


def front_of(dest: Entity) -> tuple[float, float]:
    """The middle of a destination's front edge (the side its heading points to)."""
    b = dest.box
    return (b.x + math.cos(b.yaw) * b.length / 2, b.y + math.sin(b.yaw) * b.length / 2)


def find_spot(
    scene: Scene,
    obj: Entity,
    dest: Entity,
    relation: Relation,
    toward: tuple[float, float] | None = None,
    accept: Callable[[Box], bool] | None = None,
    hidden_ok: bool = True,
) -> Box | None:
    """A free spot for ``obj`` on/in ``dest``, nearest to ``toward`` (default: its centre).

    The object is tried aligned with the destination, then as it is turned now. In an open
    basin, spots in sight from its front come first; hidden ones only if ``hidden_ok``.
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
    if relation is Relation.IN and dest.kind is PhysicalKind.BASIN:
        # out of sight behind the near rim or another thing in it only if there is no room
        # elsewhere
        contents = [e.box for i, e in scene.entities.items()
                    if i not in exclude and i != scene.robot.held and is_in(e.box, dest.box)]
        in_sight = _not_hiding(dest, contents, _out_of_rim_shadow(dest, check))
        seen = _best_spot(obj, dest, area, blocking, target, in_sight)
        if seen is not None or not hidden_ok:
            return seen
    return _best_spot(obj, dest, area, blocking, target, check)


def _best_spot(obj: Entity, dest: Entity, area: Area, blocking: list[Box],
               target: tuple[float, float],
               check: Callable[[Box], bool] | None) -> Box | None:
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


def _not_hiding(basin: Entity, contents: list[Box],
                accept: Callable[[Box], bool]) -> Callable[[Box], bool]:
    """In a basin seen from its front: neither hiding something already in it nor hidden by
    it (a thing in front at least as tall as the thing behind it, side by side in the view)."""
    frame = basin.box

    def extent(b: Box) -> tuple[float, float, float]:
        points = [to_local(x, y, frame) for x, y in footprint_corners(b)]
        return (max(p[0] for p in points), min(p[1] for p in points),
                max(p[1] for p in points))

    def hides(front: Box, back: Box) -> bool:
        return front.top >= back.top - 1e-9

    def ok(spot: Box) -> bool:
        along, low, high = extent(spot)
        for other in contents:
            o_along, o_low, o_high = extent(other)
            if low >= o_high or o_low >= high:
                continue  # side by side
            front, back = (spot, other) if along > o_along else (other, spot)
            if hides(front, back):
                return False
        return accept(spot)
    return ok


def _out_of_rim_shadow(basin: Entity,
                       accept: Callable[[Box], bool] | None) -> Callable[[Box], bool]:
    """In an open basin, not right behind the near rim, where someone standing in front cannot
    see it (unless it sticks out above the rim)."""
    b = basin.box
    c, s = math.cos(b.yaw), math.sin(b.yaw)

    def ok(spot: Box) -> bool:
        from_front = b.length / 2 - ((spot.x - b.x) * c + (spot.y - b.y) * s)
        visible = spot.top > b.top or from_front - max(spot.half_extents_xy()) >= RIM_SHADOW
        return visible and (accept is None or accept(spot))
    return ok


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
