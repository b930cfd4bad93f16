"""What a session's events show, for the tests: the tasks started, what the agent said."""

from __future__ import annotations

from rosie_cli.events import AgentSaid, Event, TaskStarted


def started(events: list[Event]) -> list[str]:
    """The labels of the tasks started, in order."""
    return [e.label for e in events if isinstance(e, TaskStarted)]


def said(events: list[Event]) -> list[str]:
    """What the agent said, in order."""
    return [e.text for e in events if isinstance(e, AgentSaid)]
