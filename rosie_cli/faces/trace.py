"""The plain-text trace, compatible with the original Rosie agent's test output.

``I:`` the instructor, ``R:`` the agent, ``> task(args)`` / ``< task(args)`` when a task starts
and ends, indented two spaces per level of the task stack; ``!`` experimenter actions; ``?``
input the agent did not understand. Lines starting ``#`` are informational (``###`` only with
--verbose) and are ignored when a trace is checked against a golden file.
"""

from __future__ import annotations

from rosie_cli.errors import InputError, RosieError
from rosie_cli.events import (
    AgentSaid,
    Anchored,
    Event,
    ExperimenterDid,
    ExperimenterFailed,
    InstructorSaid,
    Learned,
    Note,
    Rejected,
    Searched,
    TaskEnded,
    TaskStarted,
)


def line(event: Event, verbose: bool = False) -> str | None:
    """The trace line of an event, or None if it has none (at this verbosity)."""
    if isinstance(event, InstructorSaid):
        return f'I: "{event.text}"'
    if isinstance(event, AgentSaid):
        return f'R: "{event.text}"'
    if isinstance(event, TaskStarted):
        return f"{'  ' * event.depth}> {event.label}"
    if isinstance(event, TaskEnded):
        suffix = " (failed)" if event.failed else ""
        return f"{'  ' * event.depth}< {event.label}{suffix}"
    if isinstance(event, Note):
        return f"# {event.text}"
    if isinstance(event, ExperimenterDid):
        return f"! {event.command}"
    if isinstance(event, ExperimenterFailed):
        return f"! {event.command}: error: {event.message}"
    if isinstance(event, Rejected):
        return f"? {event.message}" + (f" {event.hint}" if event.hint else "")
    if not verbose:
        return None
    if isinstance(event, Learned):
        return f"### learned {event.kind} rule {event.name}"
    if isinstance(event, Anchored):
        return f"### {event.text}"
    if isinstance(event, Searched):
        plan = f": {', '.join(event.plan)}" if event.plan else ""
        return f"### searched in {event.task}: {event.outcome} after {event.expanded} " \
               f"states{plan}"
    return None


def lines(events: list[Event], verbose: bool = False) -> list[str]:
    out = []
    for event in events:
        text = line(event, verbose)
        if text is not None:
            out.append(text)
    return out


def rejected(error: RosieError, text: str = "") -> Rejected:
    """The event that shows an error the agent met in the instructor's input."""
    marked = error.marked() if isinstance(error, InputError) else ""
    return Rejected(text or getattr(error, "text", ""), error.message, marked, error.hint)


def significant(trace: list[str]) -> list[str]:
    """The lines a golden check compares (informational ``#`` lines removed)."""
    return [t for t in trace if not t.startswith("#")]
