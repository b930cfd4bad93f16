"""Bottom-up anchoring: folding perceptual updates into the belief world (ch. 5.2).

Each update compares what perception reports now with what the agent believes:
- a percept with a known anchor updates that entity (pose, state words) and confirms it;
- a new percept anchors to a described-but-unanchored entity whose description it matches
  ("Fetch a stapler" before the stapler was seen), or creates a new entity;
- a believed entity not perceived now stays believed where it was last seen (object
  permanence), unless the place it should be is in plain view, in which case it is no longer
  there: its location becomes unknown and it is no longer confirmed.
Spatial relations and reachability are then recomputed from the believed boxes, the way SVS
filters compute them (ch. 5.2.2), never from the simulator's ground truth.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

from rosie_cli.memory.discrepancy import (
    EXACT,
    AnchorChannel,
    AnchoringConstants,
    AnchoringLevel,
    Discrepancies,
    Repair,
    RepairEvent,
)
from rosie_cli.memory.facts import SELF, Fact
from rosie_cli.memory.ontology import Affordance, Ontology
from rosie_cli.memory.rooms import RoomContext
from rosie_cli.memory.vocabulary import (
    BLOCKS,
    CONTAINS,
    IMAGINED,
    MEASURED,
    MENTAL_MODIFIERS,
    MIND_MARKS,
    PART_OF,
    SpatialRelation,
    StateWord,
)
from rosie_cli.memory.working import BeliefEntity, EntityKind, Origin, WorkingMemory
from rosie_cli.world import broadphase, geometry
from rosie_cli.world.types import Box, Percept, PerceptFrame, RobotState

Sight = Callable[[Box], float]
InView = Callable[[Box], bool]


@dataclass
class AnchorReport:
    """What one update changed: newly anchored handles, handles found missing, and the
    discrepancies repaired."""

    new: list[str] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    repairs: list[RepairEvent] = field(default_factory=list)


class Anchoring:
    def __init__(self, memory: WorkingMemory, ontology: Ontology,
                 rooms: RoomContext | None = None,
                 level: AnchoringLevel = AnchoringLevel.SEGMENTATION,
                 constants: AnchoringConstants = EXACT,
                 channel: AnchorChannel | None = None) -> None:
        self.memory = memory
        self.ontology = ontology
        self.rooms = rooms
        self.robot: RobotState | None = None
        self.level = level
        self.constants = constants
        self.discrepancies = Discrepancies(memory, level, constants, channel)
        #: repairs made, by kind (for the benches)
        self.repairs: Counter[str] = Counter()
        #: what each thing was last found in or on, and the boxes that decided it
        self._support_cache: dict[str, tuple[_SupportKey, Fact | None]] = {}
        #: the last ``_supports``: what decided it (every placed thing's handle, box, kind
        #: and receptacle affordance, and what is held), and what it found
        self._supports_memo: tuple[object, list[Fact]] = ((), [])

    def update(self, frame: PerceptFrame, line_of_sight: Sight, in_view: InView) -> AnchorReport:
        report = AnchorReport()
        self.robot = frame.robot
        reconciled = self.discrepancies.reconcile(frame.time_s, frame.percepts)
        report.repairs = reconciled.repairs
        if self.rooms is not None:
            self.rooms.enter(frame.robot.waypoint, frame.time_s)
        seen: set[str] = set()
        moved: dict[str, tuple[Box, Box]] = {}
        # who holds what, read once: each percept changes only the facts about its own thing
        holding: dict[str, list[Fact]] = {}
        for f in self.memory.named("holding"):
            holding.setdefault(f.args[1], []).append(f)
        for percept in sorted(reconciled.percepts, key=lambda p: p.id):
            entity = self._anchor(percept, report)
            before = entity.box
            self._refresh(entity, percept, frame.time_s, holding.get(entity.handle, []))
            seen.add(entity.handle)
            if before is not None and entity.box is not None and before != entity.box:
                moved[entity.handle] = (before, entity.box)
        self._carry_contents(moved, seen)
        self._parts(frame.percepts)
        for entity in self.memory.physical():
            if entity.handle not in seen and entity.handle not in reconciled.kept:
                self._unseen(entity, line_of_sight, in_view, report)
        if self.level < AnchoringLevel.PERMANENCE:
            self._forget_lost(report.missing)
        self._proprioception(frame.robot)
        self.recompute_spatial()
        self.repairs.update(r.kind.value for r in report.repairs)
        return report

    # ---- anchors ------------------------------------------------------------------------
    def _anchor(self, percept: Percept, report: AnchorReport) -> BeliefEntity:
        known = self.memory.by_anchor(percept.id)
        if known is not None:
            return known
        words = self.percept_words(percept)
        for candidate in self.memory.entities():
            if candidate.anchor is None and candidate.origin is not Origin.PERCEIVED and \
                    candidate.physical and self._describes(candidate, words, percept):
                self.memory.anchor(candidate.handle, percept.id)
                for word in words:
                    self.memory.add_fact(Fact(word, (candidate.handle,)))
                report.new.append(candidate.handle)
                return candidate
        kind = EntityKind.PERSON if self.ontology.is_a(percept.category, "person") \
            else EntityKind.OBJECT
        entity = self.memory.new_entity(kind, Origin.PERCEIVED, words, anchor=percept.id)
        if percept.name:
            self.memory.add_fact(Fact("name", (entity.handle, percept.name)))
        report.new.append(entity.handle)
        return entity

    def percept_words(self, percept: Percept) -> list[str]:
        """Unary predicates a percept gives: categories, affordances, colour, shape, modifiers."""
        words = [*self.ontology.lineage(percept.category),
                 *self.ontology.affordances(percept.category)]
        words += [w for w in (percept.color, percept.shape) if w]
        words += sorted(percept.modifiers)
        return words

    def _describes(self, entity: BeliefEntity, words: list[str], percept: Percept) -> bool:
        if self.memory.has(IMAGINED, entity.handle):
            return False
        wanted = self.memory.properties(entity.handle) - _STATE_WORDS - MIND_MARKS - \
            MENTAL_MODIFIERS
        name = self.memory.name_of(entity.handle)
        if name is not None and name != percept.name:
            return False
        return bool(wanted) and wanted <= set(words) | set(percept.states)

    # ---- per-entity updates -------------------------------------------------------------
    def _refresh(self, entity: BeliefEntity, percept: Percept, time_s: float,
                 held: list[Fact]) -> None:
        if entity.box is not None and entity.box != percept.box:
            self._moved(entity.handle)
        entity.box = percept.box
        entity.told = None
        entity.room = percept.room or (self.robot.waypoint if self.robot else None)
        entity.last_seen_s = time_s
        for word in percept.states:
            self.memory.set_state(word, entity.handle)
        self.memory.set_state(_VISIBLE, entity.handle)
        self.memory.set_state(_CONFIRMED, entity.handle)
        self._held_by(entity, percept, held)
        self._contents(entity, percept)
        self._measures(entity, percept)

    def _carry_contents(self, moved: dict[str, tuple[Box, Box]], seen: set[str]) -> None:
        """What is believed in a container that moved moved with it (a drawer slid shut with
        the fork in it): unless seen elsewhere now, it is believed where the container took
        it."""
        for f in self.memory.named(_IN):
            thing, holder = f.args
            if holder not in moved or thing in seen or thing not in self.memory:
                continue
            entity = self.memory.entity(thing)
            if entity.box is None:
                continue
            before, after = moved[holder]
            b = entity.box
            entity.box = b.moved_to(b.x + after.x - before.x, b.y + after.y - before.y,
                                    b.z + after.z - before.z)

    def _contents(self, entity: BeliefEntity, percept: Percept) -> None:
        """What a container is seen to hold: ``contains(e, water)``, the substance a constant;
        seen empty, it contains nothing."""
        for f in self.memory.named_first(CONTAINS, entity.handle):
            if f.args[1] != percept.contents:
                self.memory.remove_fact(f)
        if percept.contents is not None:
            self.memory.add_fact(Fact(CONTAINS, (entity.handle, percept.contents)))

    def _parts(self, percepts: tuple[Percept, ...]) -> None:
        """A percept that is part of another one seen (a cooler's button): ``part-of``."""
        for percept in percepts:
            part = self.memory.by_anchor(percept.id)
            whole = self.memory.by_anchor(percept.part_of) if percept.part_of else None
            if part is not None and whole is not None:
                self.memory.add_fact(Fact(PART_OF, (part.handle, whole.handle)))

    def _moved(self, handle: str) -> None:
        """It is not where it was: what was known to be in the way there is not any more."""
        for f in self.memory.named(BLOCKS):
            if handle in f.args:
                self.memory.remove_fact(f)

    def _held_by(self, entity: BeliefEntity, percept: Percept, held: list[Fact]) -> None:
        """Someone seen holding it holds it; seen otherwise, nobody does (``held``: the
        ``holding`` facts about it)."""
        holder = self.memory.by_anchor(percept.held_by) if percept.held_by else None
        for f in held:
            if f.args[1] == entity.handle and (holder is None or f.args[0] != holder.handle):
                self.memory.remove_fact(f)
        if holder is not None:
            self.memory.add_fact(Fact("holding", (holder.handle, entity.handle)))

    def _unseen(self, entity: BeliefEntity, line_of_sight: Sight, in_view: InView,
                report: AnchorReport) -> None:
        """Not perceived now: still believed where it was, unless that place is in plain view
        (then it is not there any more: where it is becomes unknown)."""
        self.memory.set_state(_NOT_VISIBLE, entity.handle)
        if entity.box is None:
            if not self.memory.has(_CONFIRMED, entity.handle):
                self.memory.set_state(_NOT_CONFIRMED, entity.handle)
            return
        if self.level < AnchoringLevel.PERMANENCE:
            self._forget_measures(entity.handle)  # what it knew came with the percept
        elif not (in_view(entity.box) and
                  line_of_sight(entity.box) >= self.constants.visible_missing):
            if self.constants.c_new > 0 and entity.anchor is not None:
                report.repairs.append(RepairEvent(Repair.KEPT, entity.handle, None))
            return
        entity.box = None
        entity.told = None
        entity.room = None
        self.memory.set_state(_NOT_CONFIRMED, entity.handle)
        for f in self.memory.named("holding"):  # not in their hands any more either
            if f.args[1] == entity.handle:
                self.memory.remove_fact(f)
        report.missing.append(entity.handle)

    def _forget_lost(self, lost: list[str]) -> None:
        """Without object permanence (A1, A2) the belief world is what perception reports: what
        it no longer reports is gone from it, unless a task is using it."""
        if not lost:
            return
        used = self.rooms.keep() if self.rooms is not None else set()
        for handle in lost:
            if handle not in used and handle in self.memory:
                self.memory.remove_entity(handle)

    def _forget_measures(self, handle: str) -> None:
        for name in MEASURED:
            for f in self.memory.named_first(name, handle):
                self.memory.remove_fact(f)

    def _measures(self, entity: BeliefEntity, percept: Percept) -> None:
        """What a measuring region shows of it: ``weight(e, 312)``, kept until measured
        again."""
        for name, value in percept.measures:
            for f in self.memory.named_first(name, entity.handle):
                self.memory.remove_fact(f)
            self.memory.add_fact(Fact(name, (entity.handle, value)))

    def _proprioception(self, robot: RobotState) -> None:
        held = self.memory.by_anchor(robot.grabbed) if robot.grabbed else None
        word = StateWord.HOLDING_OBJECT if held else StateWord.NOT_HOLDING_OBJECT
        self.memory.set_state(word.value, SELF)
        for entity in self.memory.physical():
            if self.memory.has(_GRABBABLE, entity.handle):
                self.memory.set_state(_GRABBED if held is entity else _NOT_GRABBED,
                                      entity.handle)

    # ---- spatial filters ----------------------------------------------------------------
    def recompute_spatial(self) -> None:
        """Relations and reachability from believed boxes (SVS-style filters)."""
        placed = [e for e in self.memory.physical() if e.box is not None]
        held = {e.handle for e in placed if self.memory.has(_GRABBED, e.handle)}
        relations = self._supports(placed, held)
        relations += [e.told for e in self.memory.physical() if e.box is None and e.told]
        relations += [Fact(_ON, f.args)  # a part is on its whole
                      for f in self.memory.named(PART_OF)]
        relations += self._room_relations()
        self.memory.set_relations(relations)

        for e in self.memory.physical():
            box = e.box or self._holder_box(e)
            reach = box is not None and self.robot is not None and \
                (e.handle in held or geometry.is_reachable(self.robot, box))
            self.memory.set_state(_REACHABLE if reach else _NOT_REACHABLE, e.handle)

    def _holder_box(self, entity: BeliefEntity) -> Box | None:
        """Where something known only to be in or on another thing is: that thing's box."""
        if entity.told is None or entity.told.args[1] not in self.memory:
            return None
        return self.memory.entity(entity.told.args[1]).box

    def _room_relations(self) -> list[Fact]:
        """``in(e, room)`` for every physical entity believed in a known room."""
        if self.rooms is None:
            return []
        out = []
        for e in self.memory.physical():
            if self.memory.has(_GRABBED, e.handle):
                continue  # what the robot holds is with it, not in a place
            where = self.rooms.location(e.room)
            if where is not None:
                out.append(Fact(_IN, (e.handle, where)))
        return out

    def _supports(self, placed: list[BeliefEntity], held: set[str]) -> list[Fact]:
        """What each placed thing is in or on (in the order of ``placed``): the broad phase
        gives the few it may be over; the narrow tests are made again only for a thing whose
        box, or the box, kind or receptacle affordance of one of those, changed."""
        decided = ([(e.handle, e.box, e.kind, self._receptacle(e)) for e in placed], held)
        if decided == self._supports_memo[0]:  # nothing that decides it changed
            return list(self._supports_memo[1])
        relations: list[Fact] = []
        cache: dict[str, tuple[_SupportKey, Fact | None]] = {}
        under = broadphase.centres_over([e.box for e in placed if e.box is not None])
        for a, indices in zip(placed, under, strict=True):
            if a.handle in held or a.kind is EntityKind.PERSON:
                continue
            over = [placed[i] for i in indices]
            key = (a.box, tuple(decided[0][i] for i in indices))
            known = self._support_cache.get(a.handle)
            relation = known[1] if known is not None and known[0] == key \
                else self._support(a, over)
            cache[a.handle] = (key, relation)
            if relation is not None:
                relations.append(relation)
        self._support_cache = cache
        self._supports_memo = (decided, list(relations))
        return relations

    def _receptacle(self, entity: BeliefEntity) -> bool:
        return self.memory.has(_RECEPTACLE, entity.handle)

    def _support(self, a: BeliefEntity, placed: list[BeliefEntity]) -> Fact | None:
        """``in`` or ``on`` the first of ``placed`` (those its centre may be over, in order)
        that holds it, if any."""
        assert a.box is not None
        for b in placed:
            if b is a or b.box is None or b.kind is EntityKind.PERSON:
                continue
            if self._receptacle(b) and geometry.is_in(a.box, b.box):
                return Fact(_IN, (a.handle, b.handle))
        under = [b for b in placed
                 if b is not a and b.box is not None and geometry.is_on(a.box, b.box)]
        if not under:
            return None
        # the one it rests on directly: the highest top (a pad on the table, not the table)
        best = max(under, key=lambda b: b.box.top if b.box is not None else 0.0)
        return Fact(_ON, (a.handle, best.handle))


_STATE_WORDS = frozenset(w.value for w in StateWord)
# the words an update sets for every thing, as plain strings (an enum's value is looked up
# each time it is asked for)
_VISIBLE, _NOT_VISIBLE = StateWord.VISIBLE.value, StateWord.NOT_VISIBLE.value
_CONFIRMED, _NOT_CONFIRMED = StateWord.CONFIRMED.value, StateWord.NOT_CONFIRMED.value
_GRABBED, _NOT_GRABBED = StateWord.GRABBED.value, StateWord.NOT_GRABBED.value
_REACHABLE, _NOT_REACHABLE = StateWord.REACHABLE.value, StateWord.NOT_REACHABLE.value
_GRABBABLE, _RECEPTACLE = Affordance.GRABBABLE.value, Affordance.RECEPTACLE.value
_IN, _ON = SpatialRelation.IN.value, SpatialRelation.ON.value

#: what decides what a thing is in or on: its box, and the handle, box, kind and receptacle
#: affordance of each thing its centre is over
_SupportKey = tuple[Box | None, tuple[tuple[str, Box | None, EntityKind, bool], ...]]
