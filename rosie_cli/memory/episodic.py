"""Episodic memory: snapshots of rooms the robot has left, retrieved when it comes back.

Soar's episodic memory records working memory but not spatial memory; Rosie therefore copies
each object's pose into working memory before leaving a room, so the episode can rebuild the
room later (ch. 5.3.1). Here a snapshot holds, for each entity believed in the room, its handle,
anchor, box and facts; the most recent snapshot of a room is what the agent remembers of it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from rosie_cli.memory.facts import Fact
from rosie_cli.world.types import Box


@dataclass(frozen=True)
class RememberedEntity:
    handle: str
    kind: str
    origin: str
    anchor: str | None
    box: Box | None
    facts: tuple[Fact, ...]


@dataclass(frozen=True)
class RoomSnapshot:
    waypoint: str
    time_s: float
    entities: tuple[RememberedEntity, ...]


@dataclass(frozen=True)
class Moment:
    """What the agent perceived at one time: where it was, what it saw and what it held (the
    episodes cued retrieval searches: "the current location when Alice was visible")."""

    time_s: float
    location: str | None
    visible: frozenset[str]
    held: str | None = None


@dataclass
class EpisodicMemory:
    snapshots: list[RoomSnapshot] = field(default_factory=list)
    moments: list[Moment] = field(default_factory=list)

    def store(self, snapshot: RoomSnapshot) -> None:
        self.snapshots.append(snapshot)

    def record(self, moment: Moment) -> None:
        """Keep a moment unless nothing changed since the last one."""
        last = self.moments[-1] if self.moments else None
        if last is None or (last.location, last.visible, last.held) != \
                (moment.location, moment.visible, moment.held):
            self.moments.append(moment)

    def last_when(self, handle: str, word: str) -> Moment | None:
        """The most recent moment when ``word(handle)`` held (visible or held)."""
        for moment in reversed(self.moments):
            if (word == "visible" and handle in moment.visible) or \
                    (word == "grabbed" and moment.held == handle):
                return moment
        return None

    def remembered(self, words: tuple[str, ...], name: str | None,
                   exclude: set[str]) -> tuple[RoomSnapshot, RememberedEntity] | None:
        """The most recent memory of an entity that fits a description (and is not one of
        ``exclude``, the entities in mind now): cued retrieval, most recent match first."""
        seen: set[str] = set(exclude)
        for snapshot in reversed(self.snapshots):
            for entity in snapshot.entities:
                if entity.handle in seen:
                    continue
                seen.add(entity.handle)
                unary = {f.name for f in entity.facts if len(f.args) == 1}
                names = {f.args[1] for f in entity.facts if f.name == "name"}
                if set(words) <= unary and (name is None or name in names) and (words or name):
                    return snapshot, entity
        return None

    def latest(self, waypoint: str) -> RoomSnapshot | None:
        """The most recent snapshot of a room (cued retrieval, most recent match first)."""
        for snapshot in reversed(self.snapshots):
            if snapshot.waypoint == waypoint:
                return snapshot
        return None
