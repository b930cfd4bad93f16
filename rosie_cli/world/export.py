"""Writing a loaded world in the native format (``docs/world-format.md``).

:func:`to_native` gives the TOML text of a :class:`WorldSpec`; loading that text gives an equal
world (every number is written so that it reads back to the very same float; only the
``source`` of the spec and the line numbers of a Rosie map are not kept). This is how the
built-in worlds derived from Rosie maps were made.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable, Iterator

from rosie_cli.world.catalogue import Catalogue, PhysicalKind, default_catalogue
from rosie_cli.world.spec import (
    DEFAULT_WALL_HEIGHT,
    DEFAULT_WALL_THICKNESS,
    EdgeKind,
    EdgeSpec,
    ObjectSpec,
    PerceptionSpec,
    RoomSpec,
    WallSpec,
    WorldSpec,
)

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")
_NUDGES = 16


def to_native(spec: WorldSpec, *, header: str = "", catalogue: Catalogue | None = None) -> str:
    """The native text of the world; ``header`` becomes comment lines at the top."""
    catalogue = catalogue or default_catalogue()
    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    if lines:
        lines.append("")
    lines += ["format = 1", f"name = {_string(spec.name)}", "", "[robot]",
              f"at = {_vector((spec.robot.x, spec.robot.y))}"]
    if spec.robot.yaw != 0.0:
        lines.append(f"rot = {_number(_degrees(spec.robot.yaw))}")
    lines += _perception(spec)
    for room in spec.rooms:
        lines += ["", *_room(room)]
    for edge in spec.edges:
        lines += ["", *_edge(edge)]
    for chain in _chains(spec.walls):
        lines += ["", *_walls(chain)]
    lines += _objects(spec, catalogue)
    return "\n".join(lines) + "\n"


def _perception(spec: WorldSpec) -> list[str]:
    """The ``[perception]`` table, when the world has one that is not the default."""
    p = spec.perception
    if p == PerceptionSpec():
        return []
    lines = ["", "[perception]", f"model = {_string(p.model.value)}"]
    if p.camera is not None:
        lines.append(f"camera = {{ at = {_vector(p.camera.at)}, look = {_vector(p.camera.look)} }}")
    if p.attend is not None:
        lines.append(f"attend = {_string(p.attend)}")
    return lines


def _objects(spec: WorldSpec, catalogue: Catalogue) -> list[str]:
    """The objects in order, with a comment line wherever the next one is in another region."""
    lines: list[str] = []
    region: str | None = ""
    for obj in spec.objects:
        here = spec.room_at(obj.box.x, obj.box.y)
        if here != region:
            room = spec.room(here) if here is not None else None
            label = "outside every region" if room is None else \
                f"{room.id} {room.name}" if room.name else room.id
            lines += ["", f"# ---- {label}"]
            region = here
        lines += ["", *_object(obj, catalogue)]
    return lines


# ---------------------------------------------------------------- values


def _string(text: str) -> str:
    return json.dumps(text)


def _number(value: float) -> str:
    return repr(float(value))


def _vector(values: tuple[float, ...]) -> str:
    return "[" + ", ".join(_number(v) for v in values) + "]"


def _candidates(guess: float) -> Iterator[float]:
    """Readable roundings of ``guess`` first, then the floats next to it."""
    for digits in range(13):
        yield round(guess, digits)
    up = down = guess
    yield guess
    for _ in range(_NUDGES):
        up, down = math.nextafter(up, math.inf), math.nextafter(down, -math.inf)
        yield up
        yield down


def _inverse(read: Callable[[float], float], target: float, guess: float) -> float:
    """A value that the loader's ``read`` turns into exactly ``target`` (else ``guess``)."""
    for candidate in _candidates(guess):
        if read(candidate) == target:
            return candidate
    return guess


def _degrees(radians: float) -> float:
    """Degrees that the loader converts back to exactly these radians."""
    return _inverse(math.radians, radians, math.degrees(radians))


# ---------------------------------------------------------------- tables


def _room(room: RoomSpec) -> list[str]:
    lines = ["[[rooms]]", f"id = {_string(room.id)}"]
    if room.name is not None:
        lines.append(f"name = {_string(room.name)}")
    return lines + [f"center = {_vector((room.x, room.y))}",
                    f"size = {_vector((room.width, room.height))}"]


def _edge(edge: EdgeSpec) -> list[str]:
    lines = ["[[edges]]", f"rooms = [{_string(edge.a)}, {_string(edge.b)}]",
             f"kind = {_string(edge.kind.value)}"]
    if edge.kind is EdgeKind.OPEN:
        return lines
    lines.append(f"at = {_vector((edge.x or 0.0, edge.y or 0.0))}")
    if edge.yaw != 0.0:
        lines.append(f"rot = {_number(_degrees(edge.yaw))}")
    if edge.width is not None:
        lines.append(f"width = {_number(edge.width)}")
    if not edge.is_open:
        lines.append("open = false")
    return lines


def _chains(walls: tuple[WallSpec, ...]) -> list[list[WallSpec]]:
    """Runs of walls that continue one another (end = next start, same thickness and height)."""
    chains: list[list[WallSpec]] = []
    for wall in walls:
        last = chains[-1][-1] if chains else None
        if last is not None and (last.x2, last.y2) == (wall.x1, wall.y1) \
                and (last.thickness, last.height) == (wall.thickness, wall.height):
            chains[-1].append(wall)
        else:
            chains.append([wall])
    return chains


def _walls(chain: list[WallSpec]) -> list[str]:
    lines = ["[[walls]]"]
    if len(chain) == 1:
        wall = chain[0]
        lines += [f"from = {_vector((wall.x1, wall.y1))}", f"to = {_vector((wall.x2, wall.y2))}"]
    else:
        points = [(chain[0].x1, chain[0].y1)] + [(w.x2, w.y2) for w in chain]
        lines.append("chain = [" + ", ".join(_vector(p) for p in points) + "]")
    if chain[0].thickness != DEFAULT_WALL_THICKNESS:
        lines.append(f"thickness = {_number(chain[0].thickness)}")
    if chain[0].height != DEFAULT_WALL_HEIGHT:
        lines.append(f"height = {_number(chain[0].height)}")
    return lines


def _object(obj: ObjectSpec, catalogue: Catalogue) -> list[str]:
    info = catalogue.info(obj.category, person=obj.person)
    box = obj.box
    base = _inverse(lambda b: b + box.height / 2, box.z, box.z - box.height / 2)
    lines = ["[[objects]]", f"id = {_string(obj.id)}", f"category = {_string(obj.category)}",
             f"at = {_vector((box.x, box.y, base))}"]
    if box.yaw != 0.0:
        lines.append(f"rot = {_number(_degrees(box.yaw))}")
    lines.append(f"size = {_vector((box.length, box.width, box.height))}")
    words = (("color", obj.color), ("shape", obj.shape if obj.shape != info.shape else None),
             ("state", obj.state.value if obj.state else None), ("name", obj.name))
    lines += [f"{key} = {_string(value)}" for key, value in words if value is not None]
    if obj.modifiers:
        lines.append("modifiers = [" + ", ".join(_string(m) for m in obj.modifiers) + "]")
    if obj.grabbable is not None:
        lines.append(f"grabbable = {'true' if obj.grabbable else 'false'}")
    if obj.person and catalogue.info(obj.category).kind is not PhysicalKind.PERSON:
        lines.append("person = true")
    if obj.rgb is not None:
        lines.append("rgb = [" + ", ".join(str(v) for v in obj.rgb) + "]")
    if obj.properties:
        pairs = ", ".join(f"{_key(k)} = {_string(v)}" for k, v in obj.properties)
        lines.append(f"properties = {{ {pairs} }}")
    return lines


def _key(word: str) -> str:
    return word if _BARE_KEY.match(word) else _string(word)
