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
    #: the knowledge as last loaded or saved (to tell whether quitting loses any)
    saved: str = ""
    #: whether example sentences were shown after an error (they are, once a session)
    examples_shown: bool = False

    def mark_saved(self) -> None:
        self.saved = self.session.knowledge().to_json()

    def unsaved(self) -> bool:
        return self.session.knowledge().to_json() != self.saved
