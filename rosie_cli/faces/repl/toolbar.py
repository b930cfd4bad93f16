"""The bottom toolbar: world, agent variant, whether the agent waits for an answer, simulated
time and how much has been learned."""

from __future__ import annotations

from collections.abc import Callable

from prompt_toolkit.formatted_text import StyleAndTextTuples

from rosie_cli import views
from rosie_cli.faces.repl.state import ReplState


def sim_time(seconds_of_day: float, now_s: float) -> str:
    """``08:03 (t=187s)``: the simulated time of day and seconds since the start."""
    minutes = int(seconds_of_day // 60)
    return f"{minutes // 60:02d}:{minutes % 60:02d} (t={now_s:.0f}s)"


def _count(number: int, noun: str) -> str:
    return f"{number} {noun}" if number == 1 else f"{number} {noun}s"


def toolbar_parts(state: ReplState) -> StyleAndTextTuples:
    session = state.session
    learned = views.learned_counts(session.agent)
    clock = session.sim.clock
    person = views.answer_from(session.agent)
    whose = f"{person}'s" if person else "your"
    waiting = ("class:bottom-toolbar.waiting", f"waiting for {whose} answer") \
        if session.waiting else ("class:bottom-toolbar.idle", "ready")
    parts: StyleAndTextTuples = [
        ("class:bottom-toolbar.key", " world "), ("", session.sim.spec.name),
        ("class:bottom-toolbar.key", "  agent "), ("", session.config.agent.variant.value),
        ("", "  "), waiting,
        ("class:bottom-toolbar.key", "  time "), ("", sim_time(clock.seconds_of_day(),
                                                                 clock.now_s)),
        ("class:bottom-toolbar.key", "  learned "),
        ("", f"{_count(learned['tasks'], 'task')}, {_count(learned['rules'], 'rule')}"),
    ]
    if state.verbose:
        parts.append(("class:bottom-toolbar.key", "  verbose"))
    return parts


def make_toolbar(state: ReplState) -> Callable[[], StyleAndTextTuples]:
    """The toolbar callable for a PromptSession (recomputed at each redraw)."""
    return lambda: toolbar_parts(state)
