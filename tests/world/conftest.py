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
