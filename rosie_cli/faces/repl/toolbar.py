"""The bottom toolbar: world, agent variant, whether the agent waits for an answer, simulated
time and how much has been learned."""

from __future__ import annotations

from collections.abc import Callable

from prompt_toolkit.application import get_app
from prompt_toolkit.formatted_text import StyleAndTextTuples

from rosie_cli import views
from rosie_cli.faces.repl.state import ReplState

DEFAULT_WIDTH = 80


def sim_time(seconds_of_day: float, now_s: float) -> str:
    """``08:03 (t=187s)``: the simulated time of day and seconds since the start."""
    minutes = int(seconds_of_day // 60)
    return f"{minutes // 60:02d}:{minutes % 60:02d} (t={now_s:.0f}s)"


def _count(number: int, noun: str) -> str:
    return f"{number} {noun}" if number == 1 else f"{number} {noun}s"


def toolbar_items(state: ReplState) -> list[tuple[int, StyleAndTextTuples]]:
    """The toolbar's items in the order shown, each with its rank (0: dropped last)."""
    session = state.session
    learned = views.learned_counts(session.agent)
    clock = session.sim.clock
    person = views.answer_from(session.agent)
    whose = f"{person}'s" if person else "your"
    waiting = ("class:bottom-toolbar.waiting", f"waiting for {whose} answer") \
        if session.waiting else ("class:bottom-toolbar.idle", "ready")
    items: list[tuple[int, StyleAndTextTuples]] = [
        (1, [("class:bottom-toolbar.key", " world "), ("", session.sim.spec.name)]),
        (4, [("class:bottom-toolbar.key", " agent "),
             ("", session.config.agent.variant.value)]),
        (0, [("", " "), waiting]),
        (3, [("class:bottom-toolbar.key", " time "),
             ("", sim_time(clock.seconds_of_day(), clock.now_s))]),
        (2, [("class:bottom-toolbar.key", " learned "),
             ("", f"{_count(learned['tasks'], 'task')}, {_count(learned['rules'], 'rule')}")]),
    ]
    if state.verbose:
        items.append((5, [("class:bottom-toolbar.key", " verbose")]))
    return items


def _width(parts: StyleAndTextTuples) -> int:
    return sum(len(text) for _, text, *_ in parts)


def toolbar_parts(state: ReplState, width: int | None = None) -> StyleAndTextTuples:
    """The toolbar for a terminal ``width`` columns wide (None: the terminal's): whole items
    are left out, the least needed first, so that no item is cut."""
    if width is None:
        width = _terminal_width()
    items = toolbar_items(state)
    while len(items) > 1 and sum(_width(p) + 1 for _, p in items) > width:
        items.remove(max(items, key=lambda item: item[0]))
    parts: StyleAndTextTuples = []
    for i, (_, item) in enumerate(items):
        parts += ([("", " ")] if i else []) + item
    return parts if _width(parts) <= width else []


def _terminal_width() -> int:
    try:
        return get_app().output.get_size().columns
    except Exception:  # no application running (a test, a dumb terminal): the usual width
        return DEFAULT_WIDTH


def make_toolbar(state: ReplState) -> Callable[[], StyleAndTextTuples]:
    """The toolbar callable for a PromptSession (recomputed at each redraw)."""
    return lambda: toolbar_parts(state)
