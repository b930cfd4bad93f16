"""Fixtures for the face tests: a real session on the default world, and a console that
records into a string."""

from __future__ import annotations

import io
from collections.abc import Iterator

import pytest
from rich.console import Console

from rosie_cli.faces.render import make_console
from rosie_cli.session import Session, SessionConfig


@pytest.fixture
def session() -> Iterator[Session]:
    s = Session(SessionConfig(seed=0))
    yield s
    s.close()


class Recorder:
    """A real rich Console (80 columns, no colour) writing into a StringIO."""

    def __init__(self) -> None:
        self.buffer = io.StringIO()
        self.console: Console = make_console(self.buffer, width=80, color=False)

    @property
    def text(self) -> str:
        return self.buffer.getvalue()

    def lines(self) -> list[str]:
        return [line.rstrip() for line in self.text.splitlines()]


@pytest.fixture
def recorder() -> Recorder:
    return Recorder()


@pytest.fixture
def new_recorder() -> type[Recorder]:
    """The Recorder class, for tests that need more than one."""
    return Recorder
