"""Reader of rosie_cli's native world format (TOML, described in ``docs/world-format.md``).

Every problem is reported as :class:`WorldFileError` naming the key path
(``objects[3].size``) and the line: of the TOML syntax error, or of the header (``[[objects]]``,
``[robot]``...) of the table at fault, when the file has one. What the file says as a whole
(sizes, the robot's place...) is checked afterwards by :mod:`rosie_cli.world.loaders.checks`.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

from rosie_cli.errors import WorldFileError
from rosie_cli.world.catalogue import Catalogue, PhysicalKind, default_catalogue
from rosie_cli.world.loaders.files import read_world_text
from rosie_cli.world.loaders.toml_text import TableLines, read_toml, shown, with_lines
from rosie_cli.world.spec import (
    DEFAULT_WALL_HEIGHT,
    DEFAULT_WALL_THICKNESS,
    CameraSpec,
    EdgeKind,
    EdgeSpec,
    ObjectSpec,
    ObjectState,
    PerceptionModel,
    PerceptionSpec,
    RobotSpec,
    RoomSpec,
    WallSpec,
    WorldSpec,
)
from rosie_cli.world.types import Box

FORMAT_VERSION = 1
_TOP_KEYS = {"format", "name", "robot", "rooms", "edges", "walls", "objects", "perception"}
_PERCEPTION_KEYS = {"model", "camera", "attend"}
_CAMERA_KEYS = {"at", "look"}
_ROBOT_KEYS = {"at", "rot"}
_ROOM_KEYS = {"id", "name", "center", "size"}
_EDGE_KEYS = {"rooms", "kind", "at", "rot", "width", "open"}
_WALL_KEYS = {"from", "to", "chain", "thickness", "height"}
_OBJECT_KEYS = {
    "id", "category", "at", "rot", "size", "color", "shape", "state", "name",
    "modifiers", "grabbable", "person", "properties", "rgb",
}
_STATES = {
    "open": ObjectState.OPEN,
    "closed": ObjectState.CLOSED,
    "activated": ObjectState.ACTIVATED,
    "on": ObjectState.ACTIVATED,
    "not-activated": ObjectState.NOT_ACTIVATED,
    "off": ObjectState.NOT_ACTIVATED,
}
_ID = re.compile(r"^[a-z][a-z0-9_-]*$")


class _Reader:
    """Typed access to TOML values, with errors that name the key path."""

    def __init__(self, path: str, lines: TableLines) -> None:
        self.path = path
        self.lines = lines

    def error(self, where: str, message: str) -> WorldFileError:
        return WorldFileError(f"{where}: {message}", path=self.path,
                              line=self.lines.line(where))

    def table(self, value: Any, where: str, allowed: set[str]) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.error(where, f"expected a table, got {shown(value)}")
        unknown = sorted(set(value) - allowed)
        if unknown:
            expected = ", ".join(sorted(allowed))
            raise self.error(f"{where}.{unknown[0]}", f"unknown key (expected one of {expected})")
        return value

    def tables(self, value: Any, where: str) -> list[Any]:
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.error(where, f"expected an array of tables ([[{where}]]), "
                                    f"got {shown(value)}")
        return value

    def number(self, value: Any, where: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(where, f"expected a number, got {shown(value)}")
        if not math.isfinite(value):
            raise self.error(where, f"expected a number, got {shown(value)}")
        return float(value)

    def vector(self, value: Any, where: str, sizes: tuple[int, ...], what: str) -> list[float]:
        if not isinstance(value, list) or len(value) not in sizes:
            count = " or ".join(str(n) for n in sizes)
            raise self.error(where, f"expected {count} numbers {what}, got {shown(value)}")
        return [self.number(v, f"{where}[{i}]") for i, v in enumerate(value)]

    def text(self, value: Any, where: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.error(where, f"expected a non-empty string, got {shown(value)}")
        return value.strip()

    def flag(self, value: Any, where: str) -> bool:
        if not isinstance(value, bool):
            raise self.error(where, f"expected true or false, got {shown(value)}")
        return value

    def positive(self, value: Any, where: str) -> float:
        number = self.number(value, where)
        if number <= 0:
            raise self.error(where, f"expected a positive number, got {shown(value)}")
        return number


def load_native(path: Path, catalogue: Catalogue | None = None) -> WorldSpec:
    """Load a native world file (a regular file of at most ``MAX_WORLD_BYTES``)."""
    text = read_world_text(path)
    return parse_native(text, path=str(path), name=path.stem, catalogue=catalogue)


def parse_native(
    text: str, *, path: str, name: str, catalogue: Catalogue | None = None
) -> WorldSpec:
    """Parse the text of a native world file."""
    data = read_toml(text, path)
    reader = _Reader(path, TableLines(text, data))
    reader.table(data, "world", _TOP_KEYS)
    version = data.get("format", FORMAT_VERSION)
    if version != FORMAT_VERSION:
        raise reader.error("format", f"unknown format version {shown(version)} (expected 1)")
    rooms = tuple(_room(reader, t, f"rooms[{i}]") for i, t in enumerate(reader.tables(
        data.get("rooms"), "rooms")))
    _unique(reader, [r.id for r in rooms], "rooms")
    room_ids = {r.id for r in rooms}
    edges = tuple(_edge(reader, t, f"edges[{i}]", room_ids) for i, t in enumerate(reader.tables(
        data.get("edges"), "edges")))
    walls: list[WallSpec] = []
    for i, table in enumerate(reader.tables(data.get("walls"), "walls")):
        walls.extend(_walls(reader, table, f"walls[{i}]"))
    objects = _objects(reader, reader.tables(data.get("objects"), "objects"),
                       catalogue or default_catalogue())
    world_name = reader.text(data["name"], "name") if "name" in data else name
    spec = WorldSpec(world_name, path, _robot(reader, data.get("robot")), rooms, edges,
                     tuple(walls), objects, _perception(reader, data.get("perception")))
    return with_lines(spec, reader.lines, data)


def _perception(reader: _Reader, value: Any) -> PerceptionSpec:
    """``[perception]``: its model (exact or noisy), a fixed camera, a category attended one
    at a time."""
    if value is None:
        return PerceptionSpec()
    table = reader.table(value, "perception", _PERCEPTION_KEYS)
    model = PerceptionModel.EXACT
    if "model" in table:
        word = reader.text(table["model"], "perception.model")
        if word not in {m.value for m in PerceptionModel}:
            raise reader.error("perception.model",
                               f"expected \"exact\" or \"noisy\", got {shown(word)}")
        model = PerceptionModel(word)
    camera = None
    if "camera" in table:
        cam = reader.table(table["camera"], "perception.camera", _CAMERA_KEYS)
        if "at" not in cam or "look" not in cam:
            raise reader.error("perception.camera", "a camera needs both `at` and `look`")
        at = reader.vector(cam["at"], "perception.camera.at", (3,), "[x, y, z]")
        look = reader.vector(cam["look"], "perception.camera.look", (3,), "[x, y, z]")
        if at == look:
            raise reader.error("perception.camera.look", "the camera must look somewhere "
                               "other than where it is")
        camera = CameraSpec((at[0], at[1], at[2]), (look[0], look[1], look[2]))
    attend = reader.text(table["attend"], "perception.attend") if "attend" in table else None
    return PerceptionSpec(model, camera, attend, reader.lines.line("perception"))


def _unique(reader: _Reader, ids: list[str], where: str) -> None:
    seen: set[str] = set()
    for index, ident in enumerate(ids):
        if ident in seen:
            raise reader.error(f"{where}[{index}].id", f"duplicate id {shown(ident)}")
        seen.add(ident)


def _robot(reader: _Reader, value: Any) -> RobotSpec:
    if value is None:
        raise reader.error("robot", "missing: give the robot's start pose ([robot] at, rot)")
    table = reader.table(value, "robot", _ROBOT_KEYS)
    if "at" not in table:
        raise reader.error("robot.at", "missing: expected [x, y]")
    x, y = reader.vector(table["at"], "robot.at", (2,), "[x, y]")
    yaw = math.radians(reader.number(table.get("rot", 0.0), "robot.rot"))
    return RobotSpec(x, y, yaw)


def _room(reader: _Reader, value: Any, where: str) -> RoomSpec:
    table = reader.table(value, where, _ROOM_KEYS)
    for key in ("id", "center", "size"):
        if key not in table:
            raise reader.error(f"{where}.{key}", "missing")
    ident = reader.text(table["id"], f"{where}.id")
    cx, cy = reader.vector(table["center"], f"{where}.center", (2,), "[x, y]")
    width, height = reader.vector(table["size"], f"{where}.size", (2,), "[width (x), height (y)]")
    if width <= 0 or height <= 0:
        raise reader.error(f"{where}.size", "expected positive sizes")
    name = reader.text(table["name"], f"{where}.name") if "name" in table else None
    return RoomSpec(ident, name, cx, cy, width, height)


def _edge(reader: _Reader, value: Any, where: str, room_ids: set[str]) -> EdgeSpec:
    table = reader.table(value, where, _EDGE_KEYS)
    rooms = table.get("rooms")
    if not isinstance(rooms, list) or len(rooms) != 2:
        raise reader.error(f"{where}.rooms", f"expected two room ids, got {shown(rooms)}")
    a, b = (reader.text(r, f"{where}.rooms[{i}]") for i, r in enumerate(rooms))
    for i, ident in enumerate((a, b)):
        if ident not in room_ids:
            raise reader.error(f"{where}.rooms[{i}]", f"no room with id {shown(ident)}")
    kind_word = table.get("kind", "door" if "at" in table else "open")
    try:
        kind = EdgeKind(kind_word)
    except ValueError as exc:
        message = f"expected 'open' or 'door', got {shown(kind_word)}"
        raise reader.error(f"{where}.kind", message) from exc
    if kind is EdgeKind.OPEN:
        return EdgeSpec(a, b, kind)
    if "at" not in table:
        raise reader.error(f"{where}.at", "missing: a door needs its position [x, y]")
    x, y = reader.vector(table["at"], f"{where}.at", (2,), "[x, y]")
    yaw = math.radians(reader.number(table.get("rot", 0.0), f"{where}.rot"))
    width = reader.positive(table["width"], f"{where}.width") if "width" in table else None
    is_open = reader.flag(table.get("open", True), f"{where}.open")
    return EdgeSpec(a, b, kind, x, y, yaw, width, is_open)


def _walls(reader: _Reader, value: Any, where: str) -> list[WallSpec]:
    table = reader.table(value, where, _WALL_KEYS)
    thickness = reader.positive(
        table.get("thickness", DEFAULT_WALL_THICKNESS), f"{where}.thickness"
    )
    height = reader.positive(table.get("height", DEFAULT_WALL_HEIGHT), f"{where}.height")
    if "chain" in table:
        if "from" in table or "to" in table:
            raise reader.error(where, "give either 'chain' or 'from' and 'to', not both")
        chain = table["chain"]
        if not isinstance(chain, list) or len(chain) < 2:
            raise reader.error(f"{where}.chain", "expected at least two points [[x, y], ...]")
        points = [reader.vector(p, f"{where}.chain[{i}]", (2,), "[x, y]") for i, p in
                  enumerate(chain)]
    else:
        for key in ("from", "to"):
            if key not in table:
                raise reader.error(f"{where}.{key}", "missing: expected [x, y] (or use 'chain')")
        points = [reader.vector(table[k], f"{where}.{k}", (2,), "[x, y]") for k in ("from", "to")]
    return [WallSpec(p[0], p[1], q[0], q[1], thickness, height)
            for p, q in zip(points, points[1:], strict=False)]


def _objects(reader: _Reader, tables: list[Any], catalogue: Catalogue) -> tuple[ObjectSpec, ...]:
    checked = [reader.table(t, f"objects[{i}]", _OBJECT_KEYS) for i, t in enumerate(tables)]
    explicit: list[str] = []
    for i, table in enumerate(checked):
        if "id" in table:
            ident = reader.text(table["id"], f"objects[{i}].id")
            if not _ID.match(ident):
                raise reader.error(f"objects[{i}].id",
                                   f"expected a lower-case word, got {shown(ident)}")
            if ident in explicit:
                raise reader.error(f"objects[{i}].id", f"duplicate id {shown(ident)}")
            explicit.append(ident)
    used = set(explicit)
    result = []
    for i, table in enumerate(checked):
        result.append(_object(reader, table, f"objects[{i}]", catalogue, used))
    return tuple(result)


def _next_id(base: str, used: set[str]) -> str:
    number = 1
    while f"{base}{number}" in used:
        number += 1
    used.add(f"{base}{number}")
    return f"{base}{number}"


def _object(
    reader: _Reader, table: dict[str, Any], where: str, catalogue: Catalogue, used: set[str]
) -> ObjectSpec:
    if "category" not in table:
        raise reader.error(f"{where}.category", "missing: every object needs a category")
    category = catalogue.canonical(reader.text(table["category"], f"{where}.category"))
    person = reader.flag(table.get("person", False), f"{where}.person")
    info = catalogue.info(category, person=person)
    person = info.kind is PhysicalKind.PERSON
    ident = table["id"].strip() if "id" in table else _next_id(category, used)
    state = _state(reader, table, where)
    if state in (ObjectState.OPEN, ObjectState.CLOSED) and not info.openable:
        raise reader.error(f"{where}.state", f"a {category} cannot be {state.value}")
    if state in (ObjectState.ACTIVATED, ObjectState.NOT_ACTIVATED) and not info.activatable:
        raise reader.error(f"{where}.state", f"a {category} cannot be turned on or off")
    return ObjectSpec(
        id=ident,
        category=category,
        box=_object_box(reader, table, where, info.size),
        color=_optional_word(reader, table, "color", where),
        shape=_optional_word(reader, table, "shape", where) or info.shape,
        name=_optional_word(reader, table, "name", where),
        modifiers=_modifiers(reader, table.get("modifiers", []), f"{where}.modifiers"),
        grabbable=reader.flag(table["grabbable"], f"{where}.grabbable")
        if "grabbable" in table else None,
        state=state,
        person=person,
        properties=_properties(reader, table.get("properties", {}), f"{where}.properties"),
        rgb=_rgb(reader, table.get("rgb"), f"{where}.rgb"),
    )


def _object_box(
    reader: _Reader, table: dict[str, Any], where: str, default: tuple[float, float, float] | None
) -> Box:
    if "at" not in table:
        raise reader.error(f"{where}.at", "missing: expected [x, y, z] (z = height of the base)")
    at = reader.vector(table["at"], f"{where}.at", (2, 3), "[x, y, z] (z = height of the base)")
    x, y, base = at[0], at[1], at[2] if len(at) == 3 else 0.0
    if "size" in table:
        length, width, height = reader.vector(table["size"], f"{where}.size", (3,),
                                              "[length, width, height]")
        if min(length, width, height) <= 0:
            raise reader.error(f"{where}.size", "expected positive sizes")
    elif default is not None:
        length, width, height = default
    else:
        raise reader.error(f"{where}.size", "missing: expected [length, width, height]")
    yaw = math.radians(reader.number(table.get("rot", 0.0), f"{where}.rot"))
    return Box(x, y, base + height / 2, yaw, length, width, height)


def _rgb(reader: _Reader, value: Any, where: str) -> tuple[int, int, int] | None:
    if value is None:
        return None
    numbers = value if isinstance(value, list) else None
    if numbers is None or len(numbers) != 3 or not all(
            isinstance(v, int) and not isinstance(v, bool) and 0 <= v <= 255 for v in numbers):
        raise reader.error(where, "expected three whole numbers 0-255 [r, g, b], "
                                  f"got {shown(value)}")
    return (numbers[0], numbers[1], numbers[2])


def _optional_word(reader: _Reader, table: dict[str, Any], key: str, where: str) -> str | None:
    if key not in table:
        return None
    return reader.text(table[key], f"{where}.{key}").lower()


def _modifiers(reader: _Reader, value: Any, where: str) -> tuple[str, ...]:
    if not isinstance(value, list):
        raise reader.error(where, f"expected a list of words, got {shown(value)}")
    return tuple(reader.text(v, f"{where}[{i}]").lower() for i, v in enumerate(value))


def _state(reader: _Reader, table: dict[str, Any], where: str) -> ObjectState | None:
    if "state" not in table:
        return None
    word = reader.text(table["state"], f"{where}.state").lower()
    if word not in _STATES:
        raise reader.error(f"{where}.state",
                           f"expected one of {', '.join(_STATES)}, got {shown(word)}")
    return _STATES[word]


def _properties(reader: _Reader, value: Any, where: str) -> tuple[tuple[str, str], ...]:
    if not isinstance(value, dict):
        raise reader.error(where, f"expected a table of words, got {shown(value)}")
    pairs = []
    for key, item in sorted(value.items()):
        if isinstance(item, dict | list):
            raise reader.error(f"{where}.{key}", f"expected a word or a number, got {shown(item)}")
        pairs.append((key, str(item).lower() if isinstance(item, bool) else str(item)))
    return tuple(pairs)
