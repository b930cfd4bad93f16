"""Large worlds, generated: a kitchen among many desks, shelves and cupboards (issue 14).

``kitchen_world(n, seed)`` is the text of a native world file (docs/world-format.md) with
exactly ``n`` objects in one square room. In its middle stands the kitchen of the movement
experiments (``moves-kitchen``: fridge, sink, counter, table, garbage and pantry, with a fork,
a mug, an apple and a soda, and for ``n`` of 12 or more a spoon and a cup), the robot at its
centre; around it, in 2.5 m cells taken nearest first, desks, shelves and open cupboards with
things of other categories on and in them: single things, stacks (a block on a box) and pads
(a ball on a plate on a desk). So the kitchen's own things keep unique descriptions ("the
fork", "the table") whatever ``n`` is. Colours, furniture kinds and what stands where come
from ``random.Random(seed)``: the same ``n`` and seed give the same text.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

CELL = 2.5
"""Side (m) of the cells the furniture stands in."""

CORE_SIDE = 3
"""The kitchen takes the middle 3 x 3 cells."""

SPOTS = ((-0.6, -0.22), (-0.2, -0.22), (0.2, -0.22), (0.6, -0.22),
         (-0.6, 0.22), (-0.2, 0.22), (0.2, 0.22), (0.6, 0.22))
"""Where things stand on a desk (offsets from its centre, m)."""

FURNITURE = {  # category: (size, base height, what stands on it at height)
    "desk": ((1.6, 0.8, 0.75), 0.0),
    "shelves": ((1.6, 0.8, 0.5), 0.0),
    "cupboard": ((1.6, 0.8, 0.9), 0.0),
}
THINGS = ("block", "book", "box", "plate", "ball", "bowl", "stapler", "bottle", "pencil")
COLORS = ("red", "green", "blue", "yellow", "white", "black", "orange", "purple")
WALL = 0.03
"""The cupboard's wall: what is in it stands on its inner floor."""

# (id, category, at, rot, size, extra lines) of the kitchen, around its centre (3, 3)
_Vec = tuple[float, float, float]
_KITCHEN: tuple[tuple[str, str, _Vec, int, _Vec, str], ...] = (
    ("fridge1", "fridge", (0.60, 0.52, 0.00), 90, (0.80, 1.00, 2.00), 'state = "closed"'),
    ("sink1", "sink", (1.95, 0.52, 0.50), 90, (0.80, 1.50, 0.50), ""),
    ("counter1", "counter", (4.05, 0.52, 0.91), 90, (0.80, 2.50, 0.10), ""),
    ("table1", "table", (1.00, 5.48, 0.00), 270, (0.80, 1.80, 1.00), ""),
    ("garbage1", "garbage", (3.40, 5.50, 0.02), 270, (0.60, 1.00, 0.40), ""),
    ("pantry1", "pantry", (5.48, 5.00, 0.00), 180, (0.80, 1.80, 2.00), 'state = "closed"'),
    ("mug1", "mug", (3.50, 0.55, 1.02), 0, (0.20, 0.20, 0.20), 'color = "green"'),
    ("fork1", "fork", (4.00, 0.55, 1.02), 0, (0.10, 0.20, 0.10), 'color = "gray"'),
    ("apple1", "apple", (0.80, 5.30, 1.01), 0, (0.20, 0.20, 0.20), 'color = "red"'),
    ("soda1", "soda", (1.20, 5.30, 1.01), 0, (0.20, 0.20, 0.40), 'color = "blue"'),
    ("spoon1", "spoon", (4.30, 0.55, 1.02), 0, (0.10, 0.20, 0.10), 'color = "gray"'),
    ("cup1", "cup", (1.55, 5.30, 1.01), 0, (0.20, 0.20, 0.20), 'color = "blue"'),
)
MIN_OBJECTS = 10
"""The kitchen without its spoon and cup."""

SIZES = (10, 50, 100, 200, 400)
"""The object counts of the scale bench."""


@dataclass(frozen=True)
class Thing:
    category: str
    at: tuple[float, float, float]
    size: tuple[float, float, float]
    rot: float = 0.0
    color: str | None = None
    state: str | None = None
    ident: str | None = None


def kitchen_world(n: int, seed: int = 0) -> str:
    """A native world file of exactly ``n`` objects (at least ``MIN_OBJECTS``)."""
    if n < MIN_OBJECTS:
        raise ValueError(f"a generated kitchen has at least {MIN_OBJECTS} objects, not {n}")
    rng = random.Random(seed)
    core = min(n, len(_KITCHEN))
    cells = _cells(n - core)
    side = CELL * cells
    offset = (side - 6.0) / 2
    things = [Thing(c, (x + offset, y + offset, z), size, rot, _color(extra), _state(extra), i)
              for i, c, (x, y, z), rot, size, extra in _KITCHEN[:core]]
    for cell in _filler_cells(cells):
        if len(things) >= n:
            break
        things += _furnish(cell, rng, n - len(things))
    return _text(n, seed, side, things)


def _color(extra: str) -> str | None:
    return extra.split('"')[1] if extra.startswith("color") else None


def _state(extra: str) -> str | None:
    return extra.split('"')[1] if extra.startswith("state") else None


def _cells_needed(filler: int) -> int:
    """Cells of furniture for ``filler`` objects: each holds its piece and at least a thing
    on each of its spots."""
    return math.ceil(filler / (1 + len(SPOTS)))


_CAPACITY = 12
"""The most things on (or in) one piece of furniture."""


def _cells(filler: int) -> int:
    """Cells along a side of the room: odd, the kitchen's 3 x 3 in the middle, room for the
    cells the filler needs."""
    k = CORE_SIDE
    while k * k - CORE_SIDE * CORE_SIDE < _cells_needed(filler):
        k += 2
    return k


def _filler_cells(k: int) -> list[tuple[float, float]]:
    """The centres of the cells round the kitchen, nearest the room's centre first."""
    low, high = (k - CORE_SIDE) // 2, (k + CORE_SIDE) // 2
    middle = k * CELL / 2
    centres = [((i + 0.5) * CELL, (j + 0.5) * CELL) for j in range(k) for i in range(k)
               if not (low <= i < high and low <= j < high)]
    return sorted(centres, key=lambda c: (round(math.dist(c, (middle, middle)), 6), c[1], c[0]))


def _furnish(cell: tuple[float, float], rng: random.Random, left: int) -> list[Thing]:
    """One piece of furniture in the cell, and what stands on (or in) it."""
    x, y = cell
    category = rng.choice(("desk", "desk", "shelves", "cupboard"))
    (length, width, height), base = FURNITURE[category]
    rot = rng.choice((0, 180))
    state = "open" if category == "cupboard" else None
    out = [Thing(category, (x, y, base), (length, width, height), rot, state=state)]
    floor = WALL if category == "cupboard" else height
    for dx, dy in SPOTS:
        if len(out) > _CAPACITY or len(out) >= left:
            break
        out += _stand(rng, (x + dx, y + dy, base + floor), min(left - len(out), 2))
    return out


def _stand(rng: random.Random, at: tuple[float, float, float], most: int) -> list[Thing]:
    """A thing at a spot, or (room allowing) a stack: a block on a box, a ball on a plate."""
    x, y, z = at
    color = rng.choice(COLORS)
    kind = rng.random()
    if most >= 2 and kind < 0.2:
        return [Thing("box", at, (0.3, 0.25, 0.1), color=color),
                Thing("block", (x, y, z + 0.1), (0.1, 0.1, 0.1), color=rng.choice(COLORS))]
    if most >= 2 and kind < 0.35:
        return [Thing("plate", at, (0.3, 0.3, 0.02), color=color),
                Thing("ball", (x + 0.02, y, z + 0.02), (0.1, 0.1, 0.1),
                      color=rng.choice(COLORS))]
    category = rng.choice(THINGS)
    return [Thing(category, at, (0.12, 0.12, rng.choice((0.08, 0.12, 0.2))), color=color)]


def _text(n: int, seed: int, side: float, things: list[Thing]) -> str:
    middle = side / 2
    lines = [f"# A generated kitchen of {n} objects (rosie_cli.world.generate, seed {seed}).",
             "format = 1", f'name = "kitchen-{n}"', "", "[robot]",
             f"at = [{middle}, {middle}]", "rot = -90", "",
             "[[rooms]]", 'id = "wp01"', 'name = "kitchen"', f"center = [{middle}, {middle}]",
             f"size = [{side}, {side}]", "", "[[walls]]",
             f"chain = [[0.0, 0.0], [0.0, {side}], [{side}, {side}], [{side}, 0.0], [0.0, 0.0]]",
             ""]
    for thing in things:
        lines += _object_lines(thing)
    return "\n".join(lines)


def _object_lines(thing: Thing) -> list[str]:
    x, y, z = thing.at
    length, width, height = thing.size
    lines = ["[[objects]]"]
    if thing.ident is not None:
        lines.append(f'id = "{thing.ident}"')
    lines += [f'category = "{thing.category}"', f"at = [{x:.3f}, {y:.3f}, {z:.3f}]",
              f"rot = {thing.rot:g}", f"size = [{length:g}, {width:g}, {height:g}]"]
    if thing.color is not None:
        lines.append(f'color = "{thing.color}"')
    if thing.state is not None:
        lines.append(f'state = "{thing.state}"')
    return [*lines, ""]
