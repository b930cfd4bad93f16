"""Measuring regions (ch. 5.4.1): a block's weight and temperature are simulated properties that
only a measurement reveals, by resting the block on the scale or on the thermometer.

A world gives a thing hidden properties (``properties = { weight = "312" }``); perception reports
one only while the thing rests on a region of the category that measures it.
"""

from __future__ import annotations

from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import is_on
from rosie_cli.world.scene import Scene

#: which property the region of each category measures
MEASURED_BY = {"scale": "weight", "thermometer": "temperature"}


def measures(scene: Scene, entity: Entity) -> tuple[tuple[str, str], ...]:
    """What the measuring region the entity rests on shows of it (nothing elsewhere)."""
    if not any(p in entity.properties for p in MEASURED_BY.values()):
        return ()
    out: list[tuple[str, str]] = []
    for region in scene.entities.values():
        measured = MEASURED_BY.get(region.category)
        if measured is not None and measured in entity.properties and \
                is_on(entity.box, region.box):
            out.append((measured, entity.properties[measured]))
    return tuple(sorted(out))


#: regions that take a pile: a thing put on one that is taken goes on top of what is there (the
#: bins, fewer than the blocks, ch. 5.4.1)
PILE_REGIONS = frozenset({"bin"})


def pile_top(scene: Scene, region: Entity) -> Entity:
    """What is on top of the pile on the region (the region itself if nothing is)."""
    top, seen = region, {region.id}
    while True:
        above = next((e for i, e in sorted(scene.entities.items())
                      if i not in seen and i != scene.robot.held and is_on(e.box, top.box)),
                     None)
        if above is None:
            return top
        seen.add(above.id)
        top = above
