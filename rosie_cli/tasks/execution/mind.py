"""The agent's mind: the primitives of remember and recall, and the answers it is given.

These act on memories, not on the world (ch. 7.3.5). Remembering short-term connects two
descriptions so that one entity carries both: the more concrete entity keeps its handle and the
other's facts, and every reference to the other is renamed. Remembering permanently stores an
edge in semantic memory between long-term instances where they exist (a named person or
place), categories otherwise (Appendix B.5). Recall copies an edge's tail into working memory
with ``recalled``, or adds ``{nothing, recalled}``; with a when clause it is cued retrieval of
the most recent moment that matches. What these add lasts until the instructed task ends
(messages, answers and recalled descriptions are about this task), except semantic edges.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from rosie_cli.memory.episodic import EpisodicMemory
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.ontology import Ontology
from rosie_cli.memory.rooms import RoomContext
from rosie_cli.memory.schema import Op
from rosie_cli.memory.semantic import CATEGORY_KEY, NAME_KEY, Edge, SemanticEdges
from rosie_cli.memory.vocabulary import COMPLEMENT, IMAGINED, MIND_MARKS
from rosie_cli.memory.working import EntityKind, Origin, WorkingMemory
from rosie_cli.tasks.goaltest import description_words
from rosie_cli.tasks.innate.mental import NOTHING, PERMANENTLY, RECALLED
from rosie_cli.world.types import Failure

#: Words of a description that are about the moment or the mind, not what the thing is.
ANSWERED = "answered"
OFFICE = "office"
STORAGE = "storage location"
MARKERS = MIND_MARKS | {"message", "current"}


@dataclass(frozen=True)
class Outcome:
    """What a mental primitive did."""

    ok: bool
    detail: str = ""
    failure: Failure | None = None
    #: what was in the way (an entity handle), when something was
    blocker: str | None = None
    #: something was in the way (the agent may not know what)
    obstructed: bool = False


@dataclass
class Transient:
    """What the current instructed task added to working memory that lasts only as long."""

    facts: set[Fact] = field(default_factory=set)
    entities: set[str] = field(default_factory=set)


class Mind:
    def __init__(self, memory: WorkingMemory, ontology: Ontology, edges: SemanticEdges,
                 episodic: EpisodicMemory, rooms: RoomContext, modifiers: frozenset[str],
                 rename: Callable[[str, str], None],
                 relocated: Callable[[], None] = lambda: None) -> None:
        self.memory = memory
        self.ontology = ontology
        self.edges = edges
        self.episodic = episodic
        self.rooms = rooms
        self.modifiers = modifiers
        self.rename = rename
        #: where something is believed to be changed (spatial relations are recomputed)
        self.relocated = relocated
        self.transient = Transient()

    # ---- entry --------------------------------------------------------------------------
    def perform(self, op: Op) -> Outcome:
        if op.task == "!remember":
            if op.arg("mode") is not None and op.arg("mode").value == PERMANENTLY:  # type: ignore[union-attr]
                return self._remember_permanently(op)
            return self._remember(op.args[0].value, op.args[1].value)
        if op.task == "!recall":
            if op.arg("when") is not None:
                return self._recall_episode(op)
            if op.arg("arg2") is None:
                return self._recall_where(op.args[0].value)
            return self._recall(op.args[0].value, op.args[1].value)
        return Outcome(False, f"I can't do {op.task} in my head")

    def forget_task(self, keep: frozenset[str] = frozenset()) -> None:
        """The instructed task ended: what it added to working memory goes (but not the
        entities in ``keep``, which the next instruction refers to)."""
        for f in self.transient.facts:
            self.memory.remove_fact(f)
        for handle in sorted(self.transient.entities - keep):
            if handle in self.memory:
                self.memory.remove_entity(handle)
        self.transient = Transient()

    def keep_for_task(self, handle: str) -> None:
        self.transient.entities.add(handle)

    def mark_answer(self, handle: str, words: tuple[str, ...]) -> None:
        """An answer someone gave: ``answered`` and ``answer``, with its words (yes, no)."""
        for word in (*words, "answer", ANSWERED):
            self._add(Fact(word, (handle,)))

    # ---- remember -----------------------------------------------------------------------
    def _remember(self, a: str, b: str) -> Outcome:
        if a == b:
            return Outcome(True, "already the same")
        keep, drop = self._concrete_first(a, b)
        if self._mergeable(drop):
            self._merge(keep, drop)
        elif self._places(a, b):  # a place remembered as another: what makes the other
            # that one moves ("the starting location" is one place at a time), not what it
            # is (the motorpool is no sentry-post for being remembered as the starting
            # location that was one)
            for word in self._description(b):
                if word not in self.ontology:
                    self._add(Fact(word, (a,)))
                    self.memory.remove_fact(Fact(word, (b,)))
        else:  # two things in the world: the second description's words go to the first
            for word in self._description(b):
                self._add(Fact(word, (a,)))
        return Outcome(True, f"remembered {a} as {b}")

    def _places(self, a: str, b: str) -> bool:
        return all(self.memory.entity(h).kind is EntityKind.LOCATION for h in (a, b))

    def _remember_permanently(self, op: Op) -> Outcome:
        tail, label, head = op.args[0].value, op.args[1].value, op.args[2].value
        edge = Edge(self._key(head), label, self._key(tail))
        self.edges.remember(edge)
        return Outcome(True, f"{edge.head} --{edge.label}--> {edge.tail}")

    # ---- recall -------------------------------------------------------------------------
    def _recall(self, query: str, owner: str) -> Outcome:
        tail = self.edges.recall(self._keys(owner), self.label(query))
        if tail is None:
            return self._recall_nothing()
        result = self._entity_of(tail)
        for word in self._description(query):
            self._add(Fact(word, (result,)))
        self._recalled(result)
        if self._mergeable(query) and query != result:
            self._merge(result, query)
        return Outcome(True, f"recalled {tail}")

    def _recall_episode(self, op: Op) -> Outcome:
        cue = op.arg("when")
        assert cue is not None
        moment = self.episodic.last_when(cue.value, cue.relation)
        if moment is None:
            return self._recall_nothing()
        query = op.args[0].value
        if self.memory.has("location", query):
            result = self.rooms.location(moment.location)
        else:
            result = moment.held
        if result is None or result not in self.memory:
            return self._recall_nothing()
        self._recalled(result)
        return Outcome(True, f"recalled {result}")

    def _recall_where(self, handle: str) -> Outcome:
        """Where something is, from long-term memory: a person's office, the storage location
        of its kind, else the place it was last seen."""
        keys = self._keys(handle)
        tail = self.edges.recall(keys, OFFICE) or self.edges.recall(keys, STORAGE)
        place = self._entity_of(tail) if tail is not None else None
        if place is None:
            moment = self.episodic.last_when(handle, "visible")
            place = self.rooms.location(moment.location) if moment is not None else None
        if place is None:
            place = self._last_seen_kind(handle)
        if place is None or place == handle:
            return Outcome(True, "nothing was recalled")
        entity = self.memory.entity(place)
        room = self.rooms.waypoint_of(place) or entity.room
        self.memory.tell(handle, Fact("in", (handle, place)), room)
        self.relocated()
        self._recalled(handle)
        return Outcome(True, f"recalled that {handle} is in {place}")

    def _last_seen_kind(self, handle: str) -> str | None:
        """The room where something that fits its description was seen last (a water, for
        "a water"; a blue mug, not any mug)."""
        words = tuple(sorted(description_words(self.memory.state(), handle, mental=False)))
        if self.memory.category(handle) is None or not words:
            return None
        found = self.episodic.remembered(words, None, {handle})
        return self.rooms.location(found[0].waypoint) if found is not None else None

    def _recall_nothing(self) -> Outcome:
        nothing = self.memory.new_entity(EntityKind.OBJECT, Origin.DESCRIBED, (NOTHING, RECALLED))
        self.keep_for_task(nothing.handle)
        return Outcome(True, "nothing was recalled")

    # ---- descriptions and keys ----------------------------------------------------------
    def label(self, handle: str) -> str:
        """The label of an edge, from the description of an entity: its modifiers, then its
        most specific category ("storage location", "preferred drink")."""
        props = self.memory.properties(handle)
        category = self.ontology.most_specific(props) or ""
        words = sorted((props & self.modifiers) - MARKERS)
        return " ".join([*words, category]).strip()

    def _description(self, handle: str) -> list[str]:
        """The words that say what a description entity is: modifiers and categories."""
        props = self.memory.properties(handle)
        category = self.ontology.most_specific(props)
        lineage = list(self.ontology.lineage(category)) if category else []
        return sorted((props & self.modifiers) - MARKERS) + lineage

    def _key(self, handle: str) -> str:
        name = self.memory.name_of(handle)
        if name is not None:
            return NAME_KEY + name
        return CATEGORY_KEY + (self.memory.category(handle) or "entity")

    def _keys(self, handle: str) -> list[str]:
        """Where to look for an edge of an entity: its instance, then its categories."""
        name = self.memory.name_of(handle)
        keys = [NAME_KEY + name] if name is not None else []
        category = self.memory.category(handle)
        if category is not None:
            keys += [CATEGORY_KEY + c for c in self.ontology.lineage(category)]
        return keys

    def _entity_of(self, key: str) -> str:
        """The working-memory entity a long-term node stands for (a new one if none)."""
        if key.startswith(NAME_KEY):
            name = key[len(NAME_KEY):]
            found = next((e.handle for e in self.memory.entities()
                          if self.memory.name_of(e.handle) == name), None)
            if found is not None:
                return found
            words: tuple[str, ...] = ("person",)
        else:
            category = key[len(CATEGORY_KEY):]
            found = self._best_of(category) or next(
                iter(self.rooms.recollect(frozenset({category}), limit=1)), None)
            if found is not None:
                return found
            # as for a description (ch. 5.1): with its supercategories and affordances
            words = (*self.ontology.lineage(category), *self.ontology.affordances(category)) \
                if category in self.ontology else (category,)
        entity = self.memory.new_entity(EntityKind.OBJECT, Origin.DESCRIBED, words)
        self.memory.unseen_states(entity.handle)
        return entity.handle

    def _best_of(self, category: str) -> str | None:
        """A believed entity of the category: one that was seen first, the earliest; not one
        that someone holds (Alice's water is not the water Bob prefers)."""
        held = {f.args[1] for f in self.memory.state().named("holding")}
        candidates = [e for e in self.memory.entities()
                      if self.memory.has(category, e.handle) and e.handle not in held]
        seen = [e for e in candidates if e.anchor is not None]
        pool = seen or candidates
        return pool[0].handle if pool else None

    # ---- merging ------------------------------------------------------------------------
    def _concrete_first(self, a: str, b: str) -> tuple[str, str]:
        """Which of two entities keeps its handle when they become one: the one in the world
        (seen, or a place or person the agent knows), else the first."""
        return (b, a) if self._concreteness(b) > self._concreteness(a) else (a, b)

    def _concreteness(self, handle: str) -> int:
        entity = self.memory.entity(handle)
        if entity.anchor is not None or entity.origin is Origin.KNOWN:
            return 2
        return 1 if entity.origin is Origin.PERCEIVED or self.memory.name_of(handle) else 0

    def _mergeable(self, handle: str) -> bool:
        """A description with nothing in the world behind it yet."""
        entity = self.memory.entity(handle)
        return entity.anchor is None and entity.origin in (Origin.DESCRIBED, Origin.IMPLICIT) \
            and entity.box is None and self.memory.name_of(handle) is None

    def _merge(self, keep: str, drop: str) -> None:
        for f in self.memory.facts():
            if drop not in f.args or f.name == IMAGINED:
                continue  # one that is a thing now is not only imagined
            renamed = Fact(f.name, tuple(keep if a == drop else a for a in f.args))
            conflict = len(f.args) == 1 and f.name in COMPLEMENT and \
                self.memory.has(COMPLEMENT[f.name], keep)
            if not conflict and renamed not in self.memory.state():
                self._add(renamed)
        if not self.memory.has(IMAGINED, drop):
            self.memory.remove_fact(Fact(IMAGINED, (keep,)))
        self.memory.remove_entity(drop)
        self.transient.entities.discard(drop)
        self.rename(drop, keep)

    def _recalled(self, handle: str) -> None:
        """The result of the latest recall is what "the recalled ..." means now."""
        for f in self.memory.state().named(RECALLED):
            if f.args != (handle,) and not self.memory.has(NOTHING, f.args[0]):
                self.memory.remove_fact(f)
        self._add(Fact(RECALLED, (handle,)))

    def _add(self, f: Fact) -> None:
        if f not in self.memory.state():
            self.memory.add_fact(f)
            self.transient.facts.add(f)
