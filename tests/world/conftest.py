"""Shared fixtures for the world tests (real pybullet, no mocks)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from rosie_cli.world.simulation import Simulation

MAPS_DIR = Path(__file__).resolve().parents[2].parent / "shared" / "rosie-maps"


@pytest.fixture
def maps_dir() -> Path:
    """The shared Rosie maps (skips the test when they are not on this machine)."""
    if not MAPS_DIR.is_dir():
        pytest.skip(f"the shared Rosie maps are not here ({MAPS_DIR})")
    return MAPS_DIR


@pytest.fixture
def kitchen() -> Iterator[Simulation]:
    """A fresh default world."""
    sim = Simulation.load()
    yield sim
    sim.close()


@pytest.fixture
def world_file(tmp_path: Path) -> Callable[..., Path]:
    """Write a native world file and return its path."""

    def write(text: str, name: str = "test.world") -> Path:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return write


_SMALL_ROOM = """
format = 1
[robot]
at = [1.0, 1.0]
rot = 0
[[rooms]]
id = "wp01"
name = "lab"
center = [2.0, 2.0]
size = [4.0, 4.0]
[[walls]]
chain = [[0, 0], [0, 4], [4, 4], [4, 0], [0, 0]]
"""


@pytest.fixture
def small_room() -> str:
    """A native world: one 4 x 4 m room (wp01 "lab") with walls; the robot at (1, 1) facing east."""
    return _SMALL_ROOM


_TWO_ROOMS = """
format = 1
[robot]
at = [1.0, 1.0]
rot = 0
[[rooms]]
id = "wp01"
name = "lab"
center = [2.0, 2.0]
size = [4.0, 4.0]
[[rooms]]
id = "wp02"
name = "store"
center = [6.0, 2.0]
size = [4.0, 4.0]
[[edges]]
rooms = ["wp01", "wp02"]
at = [4.0, 2.0]
[[walls]]
chain = [[0, 0], [0, 4], [8, 4], [8, 0], [0, 0]]
[[walls]]
from = [4.0, 0.0]
to = [4.0, 1.5]
[[walls]]
from = [4.0, 2.5]
to = [4.0, 4.0]
[[objects]]
id = "table1"
category = "table"
at = [2.0, 3.0, 0.0]
size = [0.8, 0.8, 0.75]
[[objects]]
id = "cup1"
category = "cup"
at = [2.0, 3.0, 0.75]
size = [0.1, 0.1, 0.1]
[[objects]]
id = "bob1"
category = "person"
name = "bob"
at = [1.0, 2.5]
[[objects]]
id = "ball1"
category = "ball"
at = [6.5, 2.0, 0.0]
size = [0.3, 0.3, 0.3]
"""


@pytest.fixture
def two_rooms(world_file: Callable[..., Path]) -> Iterator[Simulation]:
    """Two 4 x 4 m rooms side by side, wp01 "lab" (x 0-4) and wp02 "store" (x 4-8), joined by
    a doorway at (4, 2) in the wall between them (gap y 1.5-2.5). In the lab: table1 at
    (2, 3) with cup1 on it, bob1 (a person) at (1, 2.5); in the store: ball1 at (6.5, 2). The
    robot at (1, 1) facing east."""
    sim = Simulation.load(str(world_file(_TWO_ROOMS, "two-rooms.world")))
    yield sim
    sim.close()
