"""Discrepancies between the perceptual and the belief world, and their repair (ch. 5.2.3-4).

Each update, before it is folded into the belief world, is compared with it (Table 5.2): a
percept with no anchor is a new object, an anchored belief object with no percept is missing,
one whose percept is much larger or smaller has grown or shrunk. What the agent makes of each
depends on what it knows (Table 5.4, agents A1-A4):

- E1 (A3+): a new object is believed only once it has been seen for ``c_new`` seconds;
- E2 (A3+): a missing object hidden (occlusion above ``c_occlusion``) or out of view is kept
  (in :class:`~rosie_cli.memory.anchoring.Anchoring`, by ``visible_missing``);
- E3 (A3+): a new percept overlapping a missing object by more than ``c_overlap``, with no
  conflicting properties, is that object: the perception layer is told (change-anchor-id);
- E4 (A4): a missing object inside another percept's volume, larger than the one thing that
  percept should be, is not missing (merged percepts);
- E5 (A4): a new percept inside a belief object's volume, and smaller than it, is part of it:
  the perception layer is told (merge-anchors); and a belief object does not change size
  (grown or shrunk percepts keep the belief's volume).

The constants are the environment's (ch. 5.2.3): an exact perception needs no wait for new
objects (``c_new`` = 0) and keeps today's line-of-sight test for missing ones.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from enum import IntEnum, StrEnum
from typing import Protocol

from rosie_cli.memory.working import BeliefEntity, WorkingMemory
from rosie_cli.world.broadphase import aabbs_meeting
from rosie_cli.world.geometry import overlap_fraction
from rosie_cli.world.types import Box, Percept


class AnchoringLevel(IntEnum):
    """What the agent knows about anchoring (Table 5.4); each includes those before it."""

    PERCEPTION = 1  # A1: the belief world is what perception reports
    ACTIONS = 2  # A2: + it tells perception where it put what it moved
    PERMANENCE = 3  # A3: + object permanence (E1, E2, E3)
    SEGMENTATION = 4  # A4: + segmentation reasoning (E4, E5)


@dataclass(frozen=True)
class AnchoringConstants:
    """The environment's thresholds (ch. 5.2.3-4)."""

    c_new: float = 0.0
    c_overlap: float = 0.5
    #: the line of sight (fraction of rays) above which a missing object's place counts as
    #: seen: 1 - c_occlusion
    visible_missing: float = 0.3
    c_grown: float = 1.2
    c_shrunk: float = 0.8


EXACT = AnchoringConstants()
NOISY = AnchoringConstants(c_new=1.0, visible_missing=0.8)


class Repair(StrEnum):
    """What the agent made of a discrepancy (each counted, and shown with ``:verbose``)."""

    HELD_BACK = "E1"  # a new object not yet believed
    KEPT = "E2"  # a missing object kept: hidden or out of view
    REIDENTIFIED = "E3"  # a new percept is a missing object
    MERGED = "E4"  # a missing object is inside another percept
    FRAGMENT = "E5"  # a new percept is part of a belief object
    SIZE = "size"  # a belief object keeps its size
    PLACED = "placed"  # perception told where the agent put something


@dataclass(frozen=True)
class RepairEvent:
    kind: Repair
    handle: str | None
    percept: str | None

    def text(self) -> str:
        who = self.handle or self.percept or "?"
        words = {
            Repair.HELD_BACK: f"new percept {self.percept} not believed yet",
            Repair.KEPT: f"{who} kept though not seen (hidden or out of view)",
            Repair.REIDENTIFIED: f"percept {self.percept} is {self.handle} (change-anchor-id)",
            Repair.MERGED: f"{who} is inside percept {self.percept}: not missing",
            Repair.FRAGMENT: f"percept {self.percept} is part of {self.handle} (merge-anchors)",
            Repair.SIZE: f"{who} keeps its size (percept {self.percept} grew or shrank)",
            Repair.PLACED: f"told perception where {who} was put (move-anchor)",
        }
        return f"anchoring {self.kind.value}: {words[self.kind]}"


class AnchorChannel(Protocol):
    """The anchoring operations the perception layer supports (ch. 5.2.2)."""

    def move_anchor(self, percept_id: str, box: Box) -> None: ...

    def change_anchor_id(self, new: str, old: str) -> None: ...

    def merge_anchors(self, keep: str, others: tuple[str, ...]) -> None: ...


@dataclass
class Reconciled:
    """An update after discrepancy resolution: the percepts to fold in, the belief objects
    not missing after all, and what was done."""

    percepts: list[Percept]
    kept: set[str] = field(default_factory=set)
    repairs: list[RepairEvent] = field(default_factory=list)


class Discrepancies:
    def __init__(self, memory: WorkingMemory, level: AnchoringLevel,
                 constants: AnchoringConstants, channel: AnchorChannel | None) -> None:
        self.memory = memory
        self.level = level
        self.constants = constants
        self.channel = channel
        self._first_seen: dict[str, float] = {}
        #: the size each anchor's object was last seen to have, as one whole thing
        self._sizes: dict[str, tuple[float, float, float]] = {}

    def reconcile(self, now_s: float, percepts: Iterable[Percept]) -> Reconciled:
        percepts = list(percepts)
        if self.level < AnchoringLevel.PERMANENCE:
            return Reconciled(percepts)
        ids = {p.id for p in percepts}
        known = [p for p in percepts if self.memory.by_anchor(p.id) is not None]
        new = [p for p in percepts if self.memory.by_anchor(p.id) is None]
        placed = [e for e in self.memory.physical() if e.anchor is not None and e.box is not None]
        missing = [e for e in placed if e.anchor not in ids]
        out = Reconciled([])
        new = self._reidentified(missing, new, known, percepts, out)
        if self.level >= AnchoringLevel.SEGMENTATION:
            new = self._fragments(new, placed, out)
            known = [self._same_size(p, out) for p in known]
        out.percepts = known + self._held_back(now_s, new, out)
        return out

    # ---- E3 and E4: a missing object -----------------------------------------------
    def _reidentified(self, missing: list[BeliefEntity], new: list[Percept],
                      known: list[Percept], percepts: list[Percept],
                      out: Reconciled) -> list[Percept]:
        near = self._meeting(missing, percepts)
        for entity, close in zip(missing, near, strict=True):
            assert entity.box is not None and entity.anchor is not None
            nearby = {id(p) for p in close}
            fits = [(overlap_fraction(p.box, entity.box), p.id, p) for p in new
                    if id(p) in nearby]
            fits = [f for f in fits if f[0] > self.constants.c_overlap and
                    self._compatible(entity, f[2])]
            if fits:
                _, _, percept = max(fits)
                new = [p for p in new if p is not percept]
                if self.channel is not None:
                    self.channel.change_anchor_id(percept.id, entity.anchor)
                known.append(replace(percept, id=entity.anchor))
                out.repairs.append(RepairEvent(Repair.REIDENTIFIED, entity.handle, percept.id))
                continue
            if self.level >= AnchoringLevel.SEGMENTATION:
                inside = [p for p in close
                          if overlap_fraction(entity.box, p.box) > self.constants.c_overlap
                          and self._grown(p, entity.box) and self._compatible(entity, p)]
                if inside:
                    out.kept.add(entity.handle)
                    out.repairs.append(RepairEvent(Repair.MERGED, entity.handle, inside[0].id))
        return new

    def _meeting(self, missing: list[BeliefEntity],
                 percepts: list[Percept]) -> list[list[Percept]]:
        """For each missing object, the percepts (in order) that may overlap it by more than
        ``c_overlap``: those whose bounds meet its own (all of them, for a negative one)."""
        if self.constants.c_overlap < 0:
            return [percepts for _ in missing]
        boxes = [e.box for e in missing if e.box is not None]
        return [[percepts[j] for j in js]
                for js in aabbs_meeting(boxes, [p.box for p in percepts])]

    # ---- E5 and size constancy -----------------------------------------------------
    def _fragments(self, new: list[Percept], placed: list[BeliefEntity],
                   out: Reconciled) -> list[Percept]:
        rest = []
        boxed = [e for e in placed if e.box is not None]
        if self.constants.c_overlap < 0:
            near = [boxed for _ in new]
        else:  # only a thing whose bounds meet the percept's can hold it as a part
            near = [[boxed[j] for j in js] for js in aabbs_meeting(
                [p.box for p in new], [e.box for e in boxed if e.box is not None])]
        for percept, close in zip(new, near, strict=True):
            whole = [e for e in close if e.box is not None and self._part_of(percept, e.box)
                     and self._compatible(e, percept)]
            if not whole:
                rest.append(percept)
                continue
            entity = whole[0]
            assert entity.anchor is not None
            if self.channel is not None:
                self.channel.merge_anchors(entity.anchor, (percept.id,))
            out.repairs.append(RepairEvent(Repair.FRAGMENT, entity.handle, percept.id))
        return rest

    def _part_of(self, percept: Percept, whole: Box) -> bool:
        """Whether the percept is a smaller piece inside the volume."""
        c = self.constants
        return _volume(percept.box) < c.c_shrunk * _volume(whole) and \
            overlap_fraction(percept.box, whole) > c.c_overlap

    def _grown(self, percept: Percept, inside: Box) -> bool:
        """Whether the percept is larger than the one thing it should be (its anchor's belief,
        or the thing inside it): two things segmented as one, not another in the same place."""
        entity = self.memory.by_anchor(percept.id)
        own = _dimensions(inside)
        if entity is not None:
            own = self._sizes.get(percept.id) or \
                (_dimensions(entity.box) if entity.box is not None else own)
        return _volume(percept.box) > self.constants.c_grown * own[0] * own[1] * own[2]

    def _same_size(self, percept: Percept, out: Reconciled) -> Percept:
        """Things do not grow or shrink: a percept much larger or smaller than the thing it is
        the anchor of (as first seen, even when where it is now is not known: just put down)
        is a segmentation error. The belief keeps its size, where it is seen to be (its top
        is the top of the percept: a stack seen as one, or a fragment, is seen from above)."""
        entity = self.memory.by_anchor(percept.id)
        if entity is None:
            return percept
        b = percept.box
        size = self._sizes.get(percept.id) or \
            (_dimensions(entity.box) if entity.box is not None else None)
        if size is None:
            self._sizes[percept.id] = _dimensions(b)
            return percept
        ratio = _volume(b) / max(size[0] * size[1] * size[2], 1e-12)
        if self.constants.c_shrunk <= ratio <= self.constants.c_grown:
            self._sizes[percept.id] = _dimensions(b)
            return percept
        out.repairs.append(RepairEvent(Repair.SIZE, entity.handle, percept.id))
        length, width, height = size
        return replace(percept, box=Box(b.x, b.y, b.top - height / 2, b.yaw, length, width,
                                        height))

    # ---- E1: a new object ------------------------------------------------------------
    def _held_back(self, now_s: float, new: list[Percept], out: Reconciled) -> list[Percept]:
        ids = {p.id for p in new}
        for gone in [i for i in self._first_seen if i not in ids]:
            del self._first_seen[gone]
        accepted = []
        for percept in new:
            fresh = percept.id not in self._first_seen
            first = self._first_seen.setdefault(percept.id, now_s)
            if now_s - first >= self.constants.c_new:
                accepted.append(percept)
                self._sizes[percept.id] = _dimensions(percept.box)
                self._first_seen.pop(percept.id, None)
            elif fresh:
                out.repairs.append(RepairEvent(Repair.HELD_BACK, None, percept.id))
        return accepted

    def _compatible(self, entity: BeliefEntity, percept: Percept) -> bool:
        """No conflicting properties: the same category, colour, shape and name."""
        memory = self.memory
        if memory.category(entity.handle) != percept.category:
            return False
        if memory.name_of(entity.handle) not in (None, percept.name):
            return False
        for word in (percept.color, percept.shape):
            if word is not None and not memory.has(word, entity.handle):
                return False
        return True


def _volume(box: Box) -> float:
    return box.length * box.width * box.height


def _dimensions(box: Box) -> tuple[float, float, float]:
    return (box.length, box.width, box.height)
