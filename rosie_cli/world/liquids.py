"""Liquids: what a container holds, and the changes that fill or empty it (ch. 8.4.2).

A fillable thing (a mug, a cup, a carton: the catalogue's ``fillable``) holds one substance
(``water``, ``milk``) or nothing: its ``contents`` property. A water cooler (a ``watercooler``
with ``mode`` ``manual`` or ``auto``) fills what stands in it with water: a manual one when its
button (a ``button`` whose ``controls`` names the cooler's ``temp_id`` or id) is pressed, an
automatic one when a container is put in it. Pouring gives the target the source's contents; a
dispenser (``dispenser`` = ``true``: the milk carton) keeps its own, any other source is
emptied; what is poured into a drain (the sink) is gone.

Like :mod:`rosie_cli.world.handling`, these functions check nothing about the robot's abilities:
the controller checks visibility and reach first, the experimenter needs none.
"""

from __future__ import annotations

from rosie_cli.errors import ExperimenterError
from rosie_cli.world.entities import Entity
from rosie_cli.world.geometry import is_in
from rosie_cli.world.scene import Scene

CONTENTS = "contents"
DISPENSER = "dispenser"
MODE = "mode"
CONTROLS = "controls"
TEMP_ID = "temp_id"
WATER = "water"
COOLER = "watercooler"
MANUAL = "manual"
AUTO = "auto"
TRUE = "true"


def contents(entity: Entity) -> str | None:
    """The substance it holds, or None (empty, or not a container at all)."""
    return entity.properties.get(CONTENTS)


def is_dispenser(entity: Entity) -> bool:
    return entity.properties.get(DISPENSER) == TRUE


def fill(entity: Entity, substance: str) -> None:
    entity.properties[CONTENTS] = substance


def empty(entity: Entity) -> None:
    entity.properties.pop(CONTENTS, None)


def cooler_of(scene: Scene, button: Entity) -> Entity | None:
    """The water cooler a button belongs to (by the cooler's ``temp_id``, or its id)."""
    target = button.properties.get(CONTROLS)
    if target is None:
        return None
    for entity in scene.entities.values():
        if entity.category == COOLER and target in (entity.id, entity.properties.get(TEMP_ID)):
            return entity
    return None


def part_of(scene: Scene, entity: Entity) -> str | None:
    """The id of the thing it is a part of: a cooler's button, its cooler."""
    if not entity.info.pressable:
        return None
    cooler = cooler_of(scene, entity)
    return cooler.id if cooler is not None else None


def standing_in(scene: Scene, cooler: Entity) -> list[Entity]:
    """The fillable things standing in the cooler (not one held, not one beside it)."""
    return [e for e in scene.entities.values()
            if e.info.fillable and e.id != scene.robot.held and is_in(e.box, cooler.box)]


def press(scene: Scene, button: Entity) -> list[str]:
    """Press a button: a manual cooler's button fills what stands in the cooler with water.
    Returns the ids of what was filled."""
    cooler = cooler_of(scene, button)
    if cooler is None or cooler.properties.get(MODE, MANUAL) != MANUAL:
        return []
    filled = standing_in(scene, cooler)
    for entity in filled:
        fill(entity, WATER)
    return [e.id for e in filled]


def put_in(scene: Scene, entity: Entity, destination: Entity) -> None:
    """Something was put in ``destination``: an automatic cooler fills it with water."""
    if destination.category == COOLER and destination.properties.get(MODE) == AUTO \
            and entity.info.fillable:
        fill(entity, WATER)


def pour(source: Entity, target: Entity) -> str | None:
    """Pour what ``source`` holds into ``target``; the substance poured (None if empty)."""
    substance = contents(source)
    if substance is None:
        return None
    if not target.info.drain:
        fill(target, substance)
    if not is_dispenser(source):
        empty(source)
    return substance


def set_contents(entity: Entity, substance: str | None, line: str) -> str:
    """The experimenter fills (``substance``) or empties (None) a container; what was done.
    Raises ExperimenterError for a thing that holds no liquid, or a word that is no
    substance."""
    if not entity.info.fillable:
        raise ExperimenterError(f"{entity.id} is a {entity.category}: it cannot hold a liquid",
                                command=line)
    if substance is None:
        empty(entity)
        return f"emptied {entity.id}"
    if not substance.replace("-", "").isalpha():
        raise ExperimenterError(f"expected a substance word (water, milk), got {substance!r}",
                                hint="fill OBJ SUBSTANCE", command=line)
    fill(entity, substance)
    return f"filled {entity.id} with {substance}"
