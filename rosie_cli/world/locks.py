"""Locking and unlocking a thing with a lock (the truck in the barracks, ch. 10.2.5).

A lockable thing has the property ``is-locked`` (``locked`` or ``not-locked``; the world file
gives it, the harness's ``!CMD set-pred truck1 is-locked1 locked2`` sets it); perception
reports it as the thing's state. The robot locks or unlocks it when it sees it within reach.
"""

from __future__ import annotations

from rosie_cli.world.driving import failed, succeeded
from rosie_cli.world.entities import LOCK_PROPERTY, LOCKED, NOT_LOCKED, Entity
from rosie_cli.world.types import CommandResult, Failure, MotorCommand

LOCK_S = 2.0
"""How long locking or unlocking takes (simulated seconds)."""


def lock(command: MotorCommand, entity: Entity, access: CommandResult | None
         ) -> CommandResult:
    """``LOCK`` or ``UNLOCK`` the entity; ``access``: the failure if it is not visible or
    not within reach now (None: it is)."""
    if not entity.lockable:
        return failed(command, Failure.NOT_LOCKABLE, f"{entity.id} has no lock")
    want = LOCKED if command is MotorCommand.LOCK else NOT_LOCKED
    if entity.properties[LOCK_PROPERTY] == want:
        return failed(command, Failure.ALREADY, f"{entity.id} is already {want}")
    if access is not None:
        return access
    entity.properties[LOCK_PROPERTY] = want
    return succeeded(command, LOCK_S, f"{command.value}ed {entity.id}")
