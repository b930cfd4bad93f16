"""Fixtures for the task tests: our own annex (tests/worlds/annex.world) with the robot in its
hallway, beside the storage room's closed door, having looked around."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.session import Session, SessionConfig

ANNEX = str(Path(__file__).parent.parent / "worlds" / "annex.world")


@pytest.fixture
def annex() -> Iterator[Session]:
    made = Session(SessionConfig(world=ANNEX))
    made.experiment("move robot wp02")  # the hallway, where the storage room's door is
    made.say("Scan.")
    yield made
    made.close()


@pytest.fixture
def kitchen() -> Iterator[Session]:
    """A session in the default kitchen."""
    made = Session(SessionConfig())
    yield made
    made.close()
