"""Working memory: the belief world, a set of entities and the facts believed about them.

Entities have stable handles (``e1``, ``e2``... in order of first appearance); an entity seen by
perception carries the percept's id as its *anchor*, and a believed box (its last seen pose).
Entities created from language ("a stapler") have no anchor until perception confirms them.
The facts are the single source of truth for what the agent believes; the state snapshot used
for matching and planning is cached until the next change.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.memory.facts import SELF, Fact, State
from rosie_cli.memory.ontology import Ontology
from rosie_cli.memory.vocabulary import COMPLEMENT, SpatialRelation, StateWord
from rosie_cli.world.types import Box


class EntityKind(StrEnum):
    OBJECT = "object"
    PERSON = "person"
    LOCATION = "location"
    MESSAGE = "message"
    SELF = "self"


class Origin(StrEnum):
    """How the agent came to believe in an entity."""

    PERCEIVED = "perceived"
    DESCRIBED = "described"  # from a referring expression with nothing to anchor to
    IMPLICIT = "implicit"  # an implicit task argument's default description
    KNOWN = "known"  # long-term knowledge: the building's rooms


@dataclass
class BeliefEntity:
    handle: str
    kind: EntityKind
    origin: Origin
    anchor: str | None = None
    box: Box | None = None
    room: str | None = None
    last_seen_s: float | None = None
    #: a spatial relation the instructor told (until the entity is seen)
    told: Fact | None = None

    @property
    def physical(self) -> bool:
        return self.kind in (EntityKind.OBJECT, EntityKind.PERSON)


class WorkingMemory:
    """The belief world."""

    def __init__(self, ontology: Ontology) -> None:
        self.ontology = ontology
        self._entities: dict[str, BeliefEntity] = {}
        self._facts: set[Fact] = set()
        #: the facts by name, and by name and first argument (kept as facts come and go)
        self._by_name: dict[str, set[Fact]] = {}
        self._by_first: dict[tuple[str, str], set[Fact]] = {}
        self._by_anchor: dict[str, str] = {}
        self._counter = 0
        self._state: State | None = None
        #: the last state made, whose index the next one is made from
        self._last: State | None = None
        self._order: list[BeliefEntity] | None = None
        self._physical: list[BeliefEntity] = []
        self._entities[SELF] = BeliefEntity(SELF, EntityKind.SELF, Origin.PERCEIVED)
        self.add_fact(Fact(StateWord.NOT_HOLDING_OBJECT.value, (SELF,)))

    # ---- entities -----------------------------------------------------------------------
    def new_entity(self, kind: EntityKind, origin: Origin, words: Iterable[str] = (),
                   anchor: str | None = None) -> BeliefEntity:
        self._counter += 1
        entity = BeliefEntity(f"e{self._counter}", kind, origin, anchor=anchor)
        self._entities[entity.handle] = entity
        self._order = None
        if anchor is not None:
            self._by_anchor[anchor] = entity.handle
        for word in words:
            self.add_fact(Fact(word, (entity.handle,)))
        return entity

    def restore_entity(self, handle: str, kind: EntityKind, origin: Origin, anchor: str | None,
                       box: Box | None, room: str | None) -> BeliefEntity:
        """Bring back an entity remembered from an episode, under its old handle."""
        entity = BeliefEntity(handle, kind, origin, anchor=anchor, box=box, room=room)
        self._entities[handle] = entity
        self._order = None
        if anchor is not None:
            self._by_anchor[anchor] = handle
        self._state = None
        return entity

    def unseen_states(self, handle: str) -> None:
        """State words of an entity believed in but not seen: not confirmed, not visible,
        not reachable, and not grabbed if it could be."""
        for word in (StateWord.NOT_CONFIRMED, StateWord.NOT_VISIBLE, StateWord.NOT_REACHABLE):
            self.set_state(word.value, handle)
        if self.has("grabbable", handle):
            self.set_state(StateWord.NOT_GRABBED.value, handle)

    def anchor(self, handle: str, anchor: str) -> None:
        entity = self._entities[handle]
        entity.anchor = anchor
        entity.origin = Origin.PERCEIVED
        self._by_anchor[anchor] = handle

    def by_anchor(self, anchor: str) -> BeliefEntity | None:
        handle = self._by_anchor.get(anchor)
        return self._entities.get(handle) if handle else None

    def entity(self, handle: str) -> BeliefEntity:
        return self._entities[handle]

    def __contains__(self, handle: object) -> bool:
        return handle in self._entities

    def entities(self) -> Iterator[BeliefEntity]:
        return iter(self._ordered())

    def physical(self) -> list[BeliefEntity]:
        self._ordered()
        return list(self._physical)

    def _ordered(self) -> list[BeliefEntity]:
        """The entities in handle order, and the physical ones (kept until one comes or goes;
        an entity's kind never changes)."""
        if self._order is None or len(self._order) != len(self._entities):
            self._order = sorted(self._entities.values(), key=lambda e: _handle_key(e.handle))
            self._physical = [e for e in self._order if e.physical]
        return self._order

    def remove_entity(self, handle: str) -> None:
        entity = self._entities.pop(handle)
        self._order = None
        if entity.anchor:
            self._by_anchor.pop(entity.anchor, None)
        for f in [f for f in self._facts if handle in f.args]:
            self.remove_fact(f)
        self._state = None

    # ---- facts --------------------------------------------------------------------------
    def add_fact(self, f: Fact) -> None:
        if f not in self._facts:
            self._facts.add(f)
            self._by_name.setdefault(f.name, set()).add(f)
            if f.args:
                self._by_first.setdefault((f.name, f.args[0]), set()).add(f)
            self._state = None

    def remove_fact(self, f: Fact) -> None:
        if f in self._facts:
            self._facts.discard(f)
            self._by_name[f.name].discard(f)
            if f.args:
                self._by_first[(f.name, f.args[0])].discard(f)
            self._state = None

    def named(self, name: str) -> list[Fact]:
        """The facts of that name believed now (sorted), without building a state."""
        return sorted(self._by_name.get(name, ()))

    def named_first(self, name: str, first: str) -> list[Fact]:
        """The facts of that name whose first argument is ``first`` (sorted)."""
        return sorted(self._by_first.get((name, first), ()))

    def set_state(self, word: str, handle: str) -> None:
        """Believe ``word(handle)`` and not its complement (most often, as already)."""
        other = Fact(COMPLEMENT[word], (handle,))
        if other in self._facts:
            self.remove_fact(other)
        fact = Fact(word, (handle,))
        if fact not in self._facts:
            self.add_fact(fact)

    def has(self, word: str, handle: str) -> bool:
        return Fact(word, (handle,)) in self._facts

    def properties(self, handle: str) -> set[str]:
        return {f.name for f in self._facts if f.args == (handle,)}

    def set_relations(self, relations: Iterable[Fact]) -> None:
        """Replace every spatial relation fact with ``relations``."""
        spatial = {r.value for r in SpatialRelation}
        new = set(relations)
        old = {f for name in spatial for f in self._by_name.get(name, ())}
        for f in old - new:
            self.remove_fact(f)
        for f in new - old:
            self.add_fact(f)

    def relations_of(self, handle: str) -> list[Fact]:
        spatial = {r.value for r in SpatialRelation}
        return sorted(f for f in self._facts if f.name in spatial and handle in f.args)

    def facts(self) -> list[Fact]:
        return sorted(self._facts)

    def state(self) -> State:
        if self._state is None:
            self._state = self._from_last(frozenset(self._facts))
            self._last = self._state
        return self._state

    def _from_last(self, facts: frozenset[Fact]) -> State:
        """The state of ``facts``, indexed from the last state's index when that one was
        indexed (beliefs change a few facts at a time; reindexing them all is what costs)."""
        last = self._last
        if last is None or not last.is_indexed():
            return State(facts)
        new, gone = facts - last.facts, last.facts - facts
        if len(new) + len(gone) > len(facts) // 4:  # most of it changed: index it afresh
            return State(facts)
        return last.changed(add=new, delete=gone)

    # ---- descriptions -------------------------------------------------------------------
    def category(self, handle: str) -> str | None:
        return self.ontology.most_specific(self.properties(handle))

    def describe(self, handle: str, color_words: frozenset[str]) -> str:
        """The agent's own description: colour + most specific category, or a proper name."""
        if handle == SELF:
            return "me"
        props = self.properties(handle)
        name = self.name_of(handle)
        if name:
            return name
        if self._entities[handle].kind is EntityKind.LOCATION:
            return next((f.args[1] for f in self._facts
                         if f.name == "waypoint" and f.args[:1] == (handle,)), "somewhere")
        category = self.ontology.most_specific(props) or "thing"
        colors = sorted(props & color_words)
        return " ".join([*colors[:1], category])

    def tell(self, handle: str, relation: Fact, room: str | None) -> None:
        """The instructor said where the entity is: forget where it was seen, believe this."""
        entity = self._entities[handle]
        entity.box = None
        entity.told = relation if relation.args[1:] and relation.args[1] in self._entities \
            and self._entities[relation.args[1]].kind is not EntityKind.LOCATION else None
        entity.room = room
        self._state = None

    def lose(self, handle: str) -> None:
        """The entity is not where it was believed to be: where it is is unknown now."""
        entity = self._entities[handle]
        entity.box = None
        entity.told = None
        entity.room = None
        self.set_state(StateWord.NOT_CONFIRMED.value, handle)
        self._state = None

    def name_of(self, handle: str) -> str | None:
        for f in self._facts:
            if f.name == "name" and f.args[:1] == (handle,) and len(f.args) == 2:
                return f.args[1]
        return None


def _handle_key(handle: str) -> tuple[int, str]:
    digits = handle.lstrip("e")
    return (int(digits), handle) if handle.startswith("e") and digits.isdigit() else (-1, handle)
