"""Ctrl-C while the agent works: SIGINT asks the session to stop (the agent checks at every
decision and inside its long computations, and says "I stopped."), instead of raising
KeyboardInterrupt through the core. The REPL and ``rosie run`` share it."""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType

from rosie_cli.session import Session


@contextmanager
def interruptible(session: Session) -> Iterator[threading.Event]:
    """While inside, SIGINT (Ctrl-C) asks the agent to stop; the event yielded tells whether
    it was pressed. Outside the main thread (where signals cannot be caught) it does
    nothing."""
    pressed = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield pressed
        return

    def _on_sigint(signum: int, frame: FrameType | None) -> None:
        pressed.set()
        session.interrupt()

    previous = signal.signal(signal.SIGINT, _on_sigint)
    try:
        yield pressed
    finally:
        signal.signal(signal.SIGINT, previous)
