"""Changing rooms (ch. 5.3.1): the agent tracks only what is around it and what its tasks use.

On leaving a room it takes a snapshot of the room (episodic memory), then forgets the room's
entities except those its current task uses; on entering a room it rebuilds what it saw there
from the most recent snapshot. Nothing rebuilt or kept is *confirmed* until seen again: confirmed
means seen in the current room since entering it.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.memory.episodic import EpisodicMemory, RememberedEntity, RoomSnapshot
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.ontology import Ontology
from rosie_cli.memory.semantic import NAME_KEY, Building
from rosie_cli.memory.vocabulary import IMAGINED, MENTAL_MODIFIERS, OUTCOMES, StateWord
from rosie_cli.memory.working import BeliefEntity, EntityKind, Origin, WorkingMemory

CURRENT = "current"
WAYPOINT = "waypoint"

#: Perceptual state words that are not remembered (they are about the moment).
_MOMENTARY = frozenset({StateWord.VISIBLE.value, StateWord.NOT_VISIBLE.value,
                        StateWord.CONFIRMED.value, StateWord.NOT_CONFIRMED.value,
                        StateWord.REACHABLE.value, StateWord.NOT_REACHABLE.value})

#: What the agent's tasks thought of a thing (desired, recalled, imagined): it ends with the
#: task, so a thing brought back from a snapshot does not bring it back.
_THOUGHTS = MENTAL_MODIFIERS | OUTCOMES | {IMAGINED}


def _fits(remembered: RememberedEntity, words: frozenset[str]) -> bool:
    """Whether a remembered entity has every description word (``name:co``: that name)."""
    unary = {f.name for f in remembered.facts if len(f.args) == 1}
    names = {f.args[1] for f in remembered.facts if f.name == "name" and len(f.args) == 2}
    return all(w[len(NAME_KEY):] in names if w.startswith(NAME_KEY) else w in unary
               for w in words)


class RoomContext:
    def __init__(self, memory: WorkingMemory, episodic: EpisodicMemory,
                 keep: Callable[[], set[str]]) -> None:
        self.memory = memory
        self.episodic = episodic
        self.keep = keep
        self.current: str | None = None
        #: how many times the robot has come into a region (a visit to a room is one of them)
        self.visits = 0
        self._locations: dict[str, str] = {}

    def learn_map(self, building: Building, ontology: Ontology) -> None:
        """A location entity for every region of the building (long-term knowledge)."""
        for waypoint in sorted(building.places):
            place = building.places[waypoint]
            words = list(ontology.lineage(place.kind))
            last = (place.name or "").split()[-1:] or [""]
            if last[0] in ontology and ontology.is_a(last[0], "location"):
                words = list(dict.fromkeys([*ontology.lineage(last[0]), *words]))
            entity = self.memory.new_entity(EntityKind.LOCATION, Origin.KNOWN, words)
            self.memory.add_fact(Fact(WAYPOINT, (entity.handle, waypoint)))
            if place.name:
                self.memory.add_fact(Fact("name", (entity.handle, place.name)))
            self._locations[waypoint] = entity.handle

    def location(self, waypoint: str | None) -> str | None:
        """The handle of the location entity of a waypoint."""
        return self._locations.get(waypoint) if waypoint is not None else None

    def waypoint_of(self, handle: str) -> str | None:
        return next((w for w, h in self._locations.items() if h == handle), None)

    def enter(self, waypoint: str | None, time_s: float) -> None:
        """The robot is in the region of ``waypoint`` now."""
        if waypoint == self.current:
            return
        if self.current is not None:
            self._leave(self.current, time_s)
        self.current = waypoint
        self.visits += 1
        for f in self.memory.state().named(CURRENT):
            self.memory.remove_fact(f)
        here = self.location(waypoint)
        if here is not None:
            self.memory.add_fact(Fact(CURRENT, (here,)))
        if waypoint is not None:
            self._arrive(waypoint)

    def _leave(self, waypoint: str, time_s: float) -> None:
        inside = [e for e in self.memory.physical() if e.room == waypoint]
        held = {f.args[0] for f in self.memory.state().named(StateWord.GRABBED.value)}
        # what the robot holds goes with it: it is not left in the room's snapshot
        self.episodic.store(RoomSnapshot(waypoint, time_s, tuple(
            self._remember(e) for e in inside if e.handle not in held)))
        kept = self.keep()
        for entity in inside:
            if entity.handle in kept:
                self.memory.set_state(StateWord.NOT_CONFIRMED.value, entity.handle)
                self.memory.set_state(StateWord.NOT_VISIBLE.value, entity.handle)
            else:
                self.memory.remove_entity(entity.handle)
        for entity in self.memory.physical():
            self.memory.set_state(StateWord.NOT_CONFIRMED.value, entity.handle)

    def _remember(self, entity: BeliefEntity) -> RememberedEntity:
        facts = tuple(f for f in self.memory.facts()
                      if f.args[:1] == (entity.handle,) and f.name not in _MOMENTARY
                      and (len(f.args) == 1 or f.name == "name"))
        return RememberedEntity(entity.handle, entity.kind.value, entity.origin.value,
                                entity.anchor, entity.box, facts)

    def restore(self, remembered: RememberedEntity, waypoint: str) -> BeliefEntity:
        """Bring an entity back from an episode into working memory (not confirmed)."""
        entity = self.memory.restore_entity(
            remembered.handle, EntityKind(remembered.kind), Origin(remembered.origin),
            remembered.anchor, remembered.box, waypoint)
        for f in remembered.facts:
            if f.name not in _THOUGHTS:  # what a task thought of it then is not so now
                self.memory.add_fact(f)
        self.memory.set_state(StateWord.NOT_CONFIRMED.value, entity.handle)
        self.memory.set_state(StateWord.NOT_VISIBLE.value, entity.handle)
        return entity

    def recollect(self, words: frozenset[str], limit: int | None = None) -> list[str]:
        """Bring back into mind what fits ``words`` and was last seen in another room (the
        latest snapshot of each room, the most recent first; nothing in mind already; at most
        ``limit`` of them), so that a plan can be about it: a drink in the kitchen, seen from
        Bob's office; the fridge, when a juice's storage location is recalled."""
        latest = {s.waypoint: s for s in self.episodic.snapshots}
        seen: set[str] = set()
        out: list[str] = []
        for snapshot in sorted(latest.values(), key=lambda s: s.time_s, reverse=True):
            for remembered in snapshot.entities:
                if remembered.handle in seen or remembered.handle in self.memory or (
                        remembered.anchor and self.memory.by_anchor(remembered.anchor)):
                    continue
                seen.add(remembered.handle)
                if snapshot.waypoint != self.current and _fits(remembered, words):
                    entity = self.restore(remembered, snapshot.waypoint)
                    place = self.location(snapshot.waypoint)
                    if place is not None:
                        self.memory.add_fact(Fact("in", (entity.handle, place)))
                    out.append(entity.handle)
                    if limit is not None and len(out) >= limit:
                        return out
        return out

    def forget(self, handles: list[str]) -> None:
        """Put out of mind again what :meth:`recollect` brought back (the plan was not about
        it after all)."""
        for handle in handles:
            if handle in self.memory:
                self.memory.remove_entity(handle)

    def _arrive(self, waypoint: str) -> None:
        snapshot = self.episodic.latest(waypoint)
        if snapshot is None:
            return
        for remembered in snapshot.entities:
            if remembered.handle in self.memory or (
                    remembered.anchor and self.memory.by_anchor(remembered.anchor)):
                continue
            if self._seen_since(remembered, snapshot):
                continue  # it was seen in another room after this one was left
            self.restore(remembered, waypoint)

    def _seen_since(self, remembered: RememberedEntity, snapshot: RoomSnapshot) -> bool:
        """Whether a later snapshot of another room has the entity."""
        for later in self.episodic.snapshots:
            if later.time_s <= snapshot.time_s or later.waypoint == snapshot.waypoint:
                continue
            if any(e.handle == remembered.handle or (e.anchor and e.anchor == remembered.anchor)
                   for e in later.entities):
                return True
        return False
