"""The brute-force oracle of what perception sees, for the tests of its faster ways
(test_inview.py: the vectorised view test; test_occluders.py: rays decided in numpy)."""

from __future__ import annotations

from rosie_cli.world.geometry import sample_points
from rosie_cli.world.perception import _ENOUGH_IN_VIEW, Perception, _needed
from rosie_cli.world.scene import Scene

Point = tuple[float, float, float]


def reaches(scene: Scene, camera: Point, ends: list[Point], owners: list[str]) -> list[bool]:
    """Every ray cast afresh: whether it reaches its owner."""
    hits = scene._cast([camera] * len(ends), ends)
    return [hit.entity is None or hit.entity == owner or scene.holder_of(hit.entity) == owner
            for hit, owner in zip(hits, owners, strict=True)]


def brute_force(perception: Perception, scene: Scene) -> dict[str, float]:
    """What is seen, and how much of it, as perception decided it before issue 14: every
    thing of the room, its sample points tested one by one, every ray cast afresh."""
    view = perception.view()
    camera = (view.x, view.y, view.z)
    room, held = scene.robot_room(), scene.robot.held
    out = {held: 1.0} if held is not None else {}
    for entity in scene.entities.values():
        if entity.id == held or room not in scene.rooms_of(entity.id) or \
                perception._attended_away(entity):
            continue
        samples = sample_points(entity.visual_box())
        points = [p for p in samples if view.contains(*p)]
        if not (view.contains(*samples[0]) or len(points) >= _ENOUGH_IN_VIEW):
            continue
        reached = sum(reaches(scene, camera, points, [entity.id] * len(points)))
        if reached >= _needed(len(points)):
            out[entity.id] = reached / len(points)
    return out
