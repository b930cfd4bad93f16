"""What the REPL keeps between lines: the session, the console and the person's settings."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rich.console import Console

from rosie_cli.session import Session


@dataclass
class ReplState:
    session: Session
    console: Console
    knowledge: Path | None = None
    verbose: bool = False
