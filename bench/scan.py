"""Perception at scale: load a world of N objects and time one ``Scan.`` among them.

For each N a native world file is generated in a temporary folder: a row of square rooms
(open to each other, walled round), the N objects spread on a grid over every room, the robot
in the middle of the first room. Prints, per N, how long the Session took to load the world
and how long the agent took for ``Scan.`` (through the Session API), and how many objects are
in sight after it.

    python bench/scan.py [--sizes 100 1000 2000] [--rooms 4]
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

from rosie_cli.session import Session, SessionConfig

ROOM_SIZE = 12.0
CATEGORIES = ("block", "mug", "apple", "book", "box", "cup", "plate", "soda")
COLORS = ("red", "green", "blue", "yellow", "white", "black")
ROBOT_KEEP_CLEAR = 1.0


def _room_lines(index: int) -> list[str]:
    cx = ROOM_SIZE * (index + 0.5)
    return ["[[rooms]]", f'id = "wp{index + 1:02d}"', f"center = [{cx}, {ROOM_SIZE / 2}]",
            f"size = [{ROOM_SIZE}, {ROOM_SIZE}]", ""]


def _spots(count: int, rooms: int) -> list[tuple[float, float]]:
    """``count`` grid points spread evenly over the rooms, clear of the robot's start."""
    per_room = math.ceil(count / rooms)
    side = math.ceil(math.sqrt(per_room + 8))
    step = (ROOM_SIZE - 1.0) / side
    robot = (ROOM_SIZE / 2, ROOM_SIZE / 2)
    spots: list[tuple[float, float]] = []
    for room in range(rooms):
        grid = [(room * ROOM_SIZE + 0.5 + step * (i + 0.5), 0.5 + step * (j + 0.5))
                for i in range(side) for j in range(side)]
        free = [p for p in grid if math.dist(p, robot) > ROBOT_KEEP_CLEAR or room > 0]
        spots.extend(free[k * len(free) // per_room] for k in range(per_room))
    return spots[:count]


def world_text(count: int, rooms: int) -> str:
    """A native world file with ``count`` objects over ``rooms`` rooms."""
    length = ROOM_SIZE * rooms
    lines = ["format = 1", f'name = "scan-{count}"', "", "[robot]",
             f"at = [{ROOM_SIZE / 2}, {ROOM_SIZE / 2}]", "rot = 0", ""]
    for index in range(rooms):
        lines += _room_lines(index)
    for index in range(rooms - 1):
        lines += ["[[edges]]", f'rooms = ["wp{index + 1:02d}", "wp{index + 2:02d}"]',
                  'kind = "open"', ""]
    lines += ["[[walls]]", f"chain = [[0, 0], [0, {ROOM_SIZE}], [{length}, {ROOM_SIZE}], "
              f"[{length}, 0], [0, 0]]", ""]
    for index, (x, y) in enumerate(_spots(count, rooms)):
        category = CATEGORIES[index % len(CATEGORIES)]
        color = COLORS[(index // len(CATEGORIES)) % len(COLORS)]
        lines += ["[[objects]]", f'category = "{category}"', f'color = "{color}"',
                  f"at = [{x:.3f}, {y:.3f}, 0.0]", "size = [0.12, 0.12, 0.12]", ""]
    return "\n".join(lines)


def measure(count: int, rooms: int, folder: Path) -> tuple[float, float, int]:
    """(load seconds, scan seconds, objects in sight at the end) for one world."""
    path = folder / f"scan-{count}.world"
    path.write_text(world_text(count, rooms), encoding="utf-8")
    began = time.perf_counter()
    session = Session(SessionConfig(world=str(path)))
    loaded = time.perf_counter()
    session.say("Scan.")
    scanned = time.perf_counter()
    seen = len(session.sim.perception.visible_ids())
    session.sim.close()
    return loaded - began, scanned - loaded, seen


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 2000])
    parser.add_argument("--rooms", type=int, default=4)
    ns = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        for count in ns.sizes:
            load, scan, seen = measure(count, ns.rooms, Path(folder))
            print(f"N = {count:5d} objects over {ns.rooms} rooms: load {load * 1000:8.0f} ms, "
                  f"one Scan. {scan * 1000:8.0f} ms ({seen} in sight after it)", flush=True)


if __name__ == "__main__":
    main()
