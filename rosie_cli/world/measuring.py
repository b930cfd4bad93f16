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
