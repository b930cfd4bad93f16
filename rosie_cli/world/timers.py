"""Switching activatable things on and off, and the timers of those that have one.

A category with a ``timer`` in the catalogue (the microwave: 30 s) switches itself off that long
after it was switched on, by the robot, by the experimenter or in the world file. The timer is
scheduled on the simulated clock, so it goes off at exactly its time, whatever the steps the
clock advances by; switching the thing off by hand cancels it.
"""

from __future__ import annotations

from collections.abc import Iterable

from rosie_cli.world.clock import SimClock
from rosie_cli.world.entities import Entity


def timer_key(entity_id: str) -> str:
    """The clock's key for the timer of one entity."""
    return f"timer:{entity_id}"


def switch(clock: SimClock, entity: Entity, on: bool, *, after: float = 0.0) -> None:
    """Turn an activatable entity on or off. ``after``: how long from now the switching is
    done (a motor command's duration), from which its timer runs."""
    entity.is_on = on
    key = timer_key(entity.id)
    clock.cancel(key)
    if on and entity.info.timer is not None:
        clock.schedule(key, clock.now_s + after + entity.info.timer, lambda: _expire(entity))


def start_timers(clock: SimClock, entities: Iterable[Entity]) -> None:
    """Start the timers of the things that are on now (a world as it is loaded)."""
    for entity in entities:
        if entity.is_on and entity.info.timer is not None:
            switch(clock, entity, True)


def _expire(entity: Entity) -> None:
    entity.is_on = False
