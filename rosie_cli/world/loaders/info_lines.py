"""Line-by-line parser of ``.info`` maps into raw records (no ids, no scale applied yet).

Every line that cannot be understood raises :class:`WorldFileError` with the line number and
what was expected there.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from rosie_cli.errors import WorldFileError
from rosie_cli.world.spec import ObjectState, concept_word, waypoint_id

_SIZE_FIELDS = ("X", "Y", "Z", "ROT", "LEN", "WID", "HGT")


@dataclass(frozen=True)
class RegionRecord:
    number: int
    cx: float
    cy: float
    w: float
    h: float
    line: int = 0


@dataclass(frozen=True)
class EdgeRecord:
    a: int
    b: int
    door: tuple[float, float, float] | None = None
    width: float | None = None
    is_open: bool = True
    #: a ``door`` line: the doorway has a door (open only if the line says so)
    leaf: bool = False
    line: int = 0


@dataclass(frozen=True)
class ObjectRecord:
    """One object line; ``size`` is None for people (no size columns)."""

    category: str
    name: str | None
    x: float
    y: float
    z: float
    rot: float
    size: tuple[float, float, float] | None
    rgb: tuple[int, int, int] | None
    predicates: tuple[str, ...]
    line: int
    person: bool = False
    z_is_centre: bool = False
    state: ObjectState | None = None
    properties: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True)
class WallRecord:
    """One wall segment (a ``wall`` line, or one segment of a ``wallchain``)."""

    x1: float
    y1: float
    x2: float
    y2: float
    line: int


@dataclass
class ParsedInfo:
    scale: float = 1.0
    robot: tuple[float, float, float] | None = None
    robot_line: int | None = None
    regions: list[RegionRecord] = field(default_factory=list)
    edges: list[EdgeRecord] = field(default_factory=list)
    walls: list[WallRecord] = field(default_factory=list)
    objects: list[ObjectRecord] = field(default_factory=list)
    names: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class _Line:
    tokens: list[str]
    number: int
    path: str

    def error(self, message: str) -> WorldFileError:
        return WorldFileError(message, path=self.path, line=self.number)

    def num(self, index: int, what: str) -> float:
        if index >= len(self.tokens):
            raise self.error(f"expected a number for {what} after {' '.join(self.tokens)!r}")
        token = self.tokens[index]
        value = _number(token)
        if value is None:
            raise self.error(f"expected a number for {what}, got {token!r}")
        return value

    def integer(self, index: int, what: str) -> int:
        value = self.num(index, what)
        if value != int(value):
            raise self.error(f"expected a whole number for {what}, got {self.tokens[index]!r}")
        return int(value)

    def exactly(self, count: int, usage: str) -> None:
        if len(self.tokens) - 1 != count:
            raise self.error(
                f"expected {usage} ({count} values after {self.tokens[0]!r}), "
                f"got {len(self.tokens) - 1}"
            )


def _number(token: str) -> float | None:
    try:
        value = float(token)
    except ValueError:
        return None
    return value if value == value and abs(value) != float("inf") else None


def _is_int(token: str) -> bool:
    value = _number(token)
    return value is not None and value == int(value) and value >= 0


def parse_lines(text: str, *, path: str) -> ParsedInfo:
    """Parse the whole file into records (a file with nothing to build is an error)."""
    parsed = ParsedInfo()
    lines = _meaningful_lines(text, path)
    if not lines:
        raise WorldFileError("an empty map: no region, wall, robot or object lines (each line "
                             "of a .info map is described in docs/world-format.md)", path=path)
    index = 0
    while index < len(lines):
        line = lines[index]
        index += 1
        keyword = line.tokens[0].lower()
        if keyword == "wallchain":
            index = _wallchain(line, lines, index, parsed)
            continue
        handler = _STRUCTURE.get(keyword)
        if handler is not None:
            handler(line, parsed)
        else:
            parsed.objects.append(_object_line(line))
    if not (parsed.regions or parsed.walls or parsed.objects):
        raise WorldFileError("an empty map: no region, wall or object lines, nothing to build",
                             path=path, line=lines[0].number)
    return parsed


def _meaningful_lines(text: str, path: str) -> list[_Line]:
    lines: list[_Line] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        content = raw.split("#", 1)[0].strip()
        if content:
            lines.append(_Line(content.split(), number, path))
    return lines


def _scale(line: _Line, parsed: ParsedInfo) -> None:
    line.exactly(1, "scale S")
    value = line.num(1, "the scale S")
    if value <= 0:
        raise line.error(f"expected a positive scale, got {line.tokens[1]!r}")
    parsed.scale = value


def _robot(line: _Line, parsed: ParsedInfo) -> None:
    line.exactly(3, "robot X Y YAW")
    parsed.robot = (line.num(1, "X"), line.num(2, "Y"), line.num(3, "YAW (radians)"))
    parsed.robot_line = line.number


def _region(line: _Line, parsed: ParsedInfo) -> None:
    line.exactly(6, "region ID CX CY Y W H")
    number = line.integer(1, "the region ID")
    values = [line.num(i, what) for i, what in ((2, "CX"), (3, "CY"), (5, "W"), (6, "H"))]
    line.num(4, "the unused Y")
    cx, cy, w, h = values
    parsed.regions.append(RegionRecord(number, cx, cy, w, h, line.number))


def _wall(line: _Line, parsed: ParsedInfo) -> None:
    line.exactly(4, "wall X1 Y1 X2 Y2")
    x1, y1, x2, y2 = (line.num(i, name) for i, name in enumerate(("X1", "Y1", "X2", "Y2"), 1))
    parsed.walls.append(WallRecord(x1, y1, x2, y2, line.number))


def _wallchain(line: _Line, lines: list[_Line], index: int, parsed: ParsedInfo) -> int:
    line.exactly(1, "wallchain N")
    count = line.integer(1, "the number of segments N")
    points: list[tuple[float, float, int]] = []
    for _ in range(count + 1):
        if index >= len(lines):
            raise line.error(f"expected {count + 1} lines 'X Y' after 'wallchain {count}'")
        point = lines[index]
        if len(point.tokens) != 2:
            raise point.error(f"expected a wallchain point 'X Y', got {' '.join(point.tokens)!r}")
        points.append((point.num(0, "X"), point.num(1, "Y"), point.number))
        index += 1
    for (x1, y1, number), (x2, y2, _) in zip(points, points[1:], strict=False):
        parsed.walls.append(WallRecord(x1, y1, x2, y2, number))
    return index


def _door_tail(line: _Line, start: int, is_open: bool = True
               ) -> tuple[tuple[float, float, float], float | None, bool]:
    door = (line.num(start, "the door X"), line.num(start + 1, "the door Y"),
            line.num(start + 2, "the door YAW (radians)"))
    width: float | None = None
    for token in line.tokens[start + 3:]:
        lowered = token.lower()
        if lowered in ("open", "closed"):
            is_open = lowered == "open"
        elif width is None and _number(token) is not None:
            width = _number(token)
        else:
            raise line.error(f"expected an optional WIDTH and 'open' after the door, got {token!r}")
    return door, width, is_open


def _edge(line: _Line, parsed: ParsedInfo) -> None:
    usage = "'edge A B open' or 'edge A B door X Y YAW'"
    if len(line.tokens) < 4:
        raise line.error(f"expected {usage}")
    a, b = line.integer(1, "region A"), line.integer(2, "region B")
    kind = line.tokens[3].lower()
    if kind == "open" and len(line.tokens) == 4:
        parsed.edges.append(EdgeRecord(a, b, line=line.number))
    elif kind == "door":
        door, width, is_open = _door_tail(line, 4)
        parsed.edges.append(EdgeRecord(a, b, door, width, is_open, line=line.number))
    else:
        raise line.error(f"expected {usage}, got {' '.join(line.tokens)!r}")


def _door(line: _Line, parsed: ParsedInfo) -> None:
    if len(line.tokens) < 7 or line.tokens[3].lower() != "door":
        raise line.error("expected 'door A B door X Y YAW [WIDTH] [open]'")
    a, b = line.integer(1, "region A"), line.integer(2, "region B")
    door, width, is_open = _door_tail(line, 4, is_open=False)
    parsed.edges.append(EdgeRecord(a, b, door, width, is_open, leaf=True, line=line.number))


def _name(line: _Line, parsed: ParsedInfo) -> None:
    waypoint, words = parse_name_line(line.tokens, path=line.path, line=line.number)
    parsed.names[waypoint] = words


def parse_name_line(tokens: list[str], *, path: str, line: int) -> tuple[str, str]:
    """``name wpNN WORDS...`` -> (waypoint id, room name)."""
    usage = "expected 'name wpNN WORDS...'"
    if len(tokens) < 3 or tokens[0].lower() != "name":
        raise WorldFileError(usage, path=path, line=line)
    label = tokens[1].lower()
    if not (label.startswith("wp") and label[2:].isdigit()):
        raise WorldFileError(f"{usage}, got waypoint {tokens[1]!r}", path=path, line=line)
    return waypoint_id(int(label[2:])), " ".join(tokens[2:])


_STRUCTURE: dict[str, Callable[[_Line, ParsedInfo], None]] = {
    "scale": _scale,
    "robot": _robot,
    "region": _region,
    "wall": _wall,
    "edge": _edge,
    "door": _door,
    "name": _name,
}


# ---------------------------------------------------------------- object lines


def _tail(line: _Line, start: int) -> tuple[tuple[int, int, int] | None, tuple[str, ...]]:
    """``[R G B] NPREDS PRED...`` starting at token ``start``."""
    rest = line.tokens[start:]
    if not rest:
        raise line.error("expected NPREDS (the number of predicates) after the size")
    if _is_int(rest[0]) and len(rest) == 1 + int(float(rest[0])):
        return None, tuple(rest[1:])
    if len(rest) >= 4 and all(_number(t) is not None for t in rest[:3]) and _is_int(rest[3]):
        count = int(float(rest[3]))
        if len(rest) == 4 + count:
            return _rgb(rest[:3]), tuple(rest[4:])
        raise line.error(f"expected {count} predicates after the count {count}, "
                         f"found {len(rest) - 4}")
    if _is_int(rest[0]):
        count = int(float(rest[0]))
        raise line.error(f"expected {count} predicates after the count {count}, "
                         f"found {len(rest) - 1}")
    raise line.error(f"expected [R G B] NPREDS PRED..., got {' '.join(rest)!r}")


def _rgb(tokens: list[str]) -> tuple[int, int, int]:
    r, g, b = (int(round(float(t))) for t in tokens)
    return (r, g, b)


def _box_tail(line: _Line, start: int) -> tuple[tuple[int, int, int] | None, tuple[str, ...]]:
    """BoxObject: ``[NPREDS KEY VALUE...] [R G B]`` or the usual tail."""
    rest = line.tokens[start:]
    if not rest:
        return None, ()
    if len(rest) == 3 and all(_number(t) is not None for t in rest):
        return _rgb(rest), ()
    if _is_int(rest[0]):
        count, words = int(float(rest[0])), rest[1:]
        if len(words) in (2 * count, 2 * count + 3) and count > 0:
            pairs = tuple(f"{words[2 * i]}={words[2 * i + 1]}" for i in range(count))
            colour = words[2 * count:]
            if any(_number(t) is None for t in colour):
                raise line.error(f"expected R G B numbers after the predicates, got "
                                 f"{' '.join(colour)!r}")
            return (_rgb(colour) if colour else None), pairs
        if len(words) == count + 3 and all(_number(t) is not None for t in words[count:]):
            return _rgb(words[count:]), tuple(words[:count])
    return _tail(line, start)


def _size_numbers(line: _Line, start: int) -> list[float]:
    values = [line.num(start + i, name) for i, name in enumerate(_SIZE_FIELDS)]
    for index in (4, 5, 6):
        if values[index] < 0:
            raise line.error(f"expected a size >= 0 for {_SIZE_FIELDS[index]}, "
                             f"got {line.tokens[start + index]!r}")
    return values


def _sized_object(
    line: _Line,
    category: str,
    name: str | None,
    start: int,
    *,
    box_object: bool = False,
    state: ObjectState | None = None,
    properties: tuple[tuple[str, str], ...] = (),
) -> ObjectRecord:
    x, y, z, rot, length, width, height = _size_numbers(line, start)
    rgb, preds = _box_tail(line, start + 7) if box_object else _tail(line, start + 7)
    return ObjectRecord(
        category, name, x, y, z, rot, (length, width, height), rgb, preds, line.number,
        z_is_centre=box_object, state=state, properties=properties,
    )


def _object_line(line: _Line) -> ObjectRecord:
    keyword = line.tokens[0]
    lowered = keyword.lower()
    if _number(keyword) is not None:
        raise line.error(f"expected a keyword or a category at the start of the line, "
                         f"got {keyword!r}")
    if lowered == "simobject":
        name = _word(line, 1, "the object NAME")
        return _sized_object(line, concept_word(name.lower()), name, 2)
    if lowered == "boxobject":
        anonymous = len(line.tokens) > 1 and _number(line.tokens[1]) is not None
        start = 1 if anonymous else 2
        return _sized_object(line, "box", None, start, box_object=True)
    if lowered == "person":
        return _person(line)
    if lowered == "lightswitch":
        return _light_switch(line)
    if lowered in ("cooler", "button"):
        word = _word(line, 1, "the cooler mode" if lowered == "cooler" else "the button target")
        prop = ("mode", word) if lowered == "cooler" else ("controls", word)
        return _sized_object(line, lowered, None, 2, properties=(prop,))
    return _sized_object(line, lowered, None, 1)


def _word(line: _Line, index: int, what: str) -> str:
    if index >= len(line.tokens) or _number(line.tokens[index]) is not None:
        raise line.error(f"expected {what} after {line.tokens[0]!r}")
    return line.tokens[index]


def _person(line: _Line) -> ObjectRecord:
    category = concept_word(_word(line, 1, "the person's CATEGORY").lower())
    x, y = line.num(2, "X"), line.num(3, "Y")
    z, rot = line.num(4, "Z"), line.num(5, "ROT")
    rgb, preds = _tail(line, 6)
    return ObjectRecord(category, None, x, y, z, rot, None, rgb, preds, line.number, person=True)


def _light_switch(line: _Line) -> ObjectRecord:
    setting = _word(line, 1, "'on' or 'off'").lower()
    if setting not in ("on", "off"):
        raise line.error(f"expected 'on' or 'off' after 'LightSwitch', got {line.tokens[1]!r}")
    region = _word(line, 2, "the waypoint wpNN it controls")
    state = ObjectState.ACTIVATED if setting == "on" else ObjectState.NOT_ACTIVATED
    return _sized_object(line, "lightswitch", None, 3, state=state,
                         properties=(("controls", region.lower()),))
