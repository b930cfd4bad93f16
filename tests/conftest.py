"""Shared fixtures: a real session on the default world, paths to transcripts and shared maps."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.session import Session, SessionConfig

ROOT = Path(__file__).resolve().parents[1]
TRANSCRIPTS = ROOT / "transcripts"
#: worlds of our own that transcripts run in (transcripts/annex/ in tests/worlds/annex.world)
TEST_WORLDS = ROOT / "tests" / "worlds"
SHARED_MAPS = ROOT.parent / "shared" / "rosie-maps"


@pytest.fixture
def session() -> Iterator[Session]:
    s = Session(SessionConfig(seed=0))
    yield s
    s.close()


def shared_maps() -> Path:
    """The original Rosie maps (developers' machines and CI only)."""
    if not SHARED_MAPS.is_dir():
        pytest.skip("../shared/rosie-maps is not on this machine (it is not shipped to users)")
    return SHARED_MAPS
