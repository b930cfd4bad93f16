"""The spatial relations with a broad phase and a cache are those of testing every pair.

Random layouts (stacks, things in receptacles, pads on tables, overlapping footprints, equal
tops, turned boxes, people and held things) are related by ``Anchoring.recompute_spatial``
and by the pairwise computation it replaced; then boxes move, entities come and go and a
receptacle affordance changes, and both are compared again (the cache must follow).
"""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from rosie_cli.memory.anchoring import Anchoring
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.ontology import Affordance, default_ontology
from rosie_cli.memory.vocabulary import SpatialRelation, StateWord
from rosie_cli.memory.working import BeliefEntity, EntityKind, Origin, WorkingMemory
from rosie_cli.world import broadphase, geometry
from rosie_cli.world.types import Box, RobotState

ROBOT = RobotState(0.0, 0.0, 0.0, "wp01", None, 0.3, 0.9)
RECEPTACLE = Affordance.RECEPTACLE.value
GRABBED = StateWord.GRABBED.value
SPATIAL = {r.value for r in SpatialRelation}

coord = st.integers(-8, 8).map(lambda k: k * 0.25)
yaw = st.sampled_from([0.0, math.pi / 2, math.pi / 4, -math.pi, 1.2345])
size = st.sampled_from([0.02, 0.1, 0.3, 0.8, 1.6])


@st.composite
def furniture(draw: st.DrawFn) -> Box:
    height = draw(st.sampled_from([0.5, 0.75, 0.75, 1.0]))
    return Box(draw(coord), draw(coord), height / 2, draw(yaw), draw(size), draw(size), height)


@st.composite
def placed_on(draw: st.DrawFn, under: Box, inside: bool) -> Box:
    """A box on (or in) ``under``, its centre near (or over) the footprint; maybe off a hair."""
    height = draw(st.sampled_from([0.02, 0.1, 0.2]))
    base = under.bottom + draw(st.sampled_from([0.0, 0.03, 0.1])) if inside else \
        under.top + draw(st.sampled_from([0.0, 0.0, 0.03, -0.03, 0.05]))
    dx, dy = draw(st.sampled_from([0.0, 0.1, -0.2, 0.4])), draw(st.sampled_from([0.0, 0.15, -0.3]))
    return Box(under.x + dx, under.y + dy, base + height / 2, draw(yaw), draw(size),
               draw(size), height)


@st.composite
def layouts(draw: st.DrawFn) -> list[tuple[Box, bool, EntityKind, bool]]:
    """(box, receptacle, kind, held) of each entity: furniture, then things on or in what
    came before (stacks and pads), a few people, some held."""
    boxes = draw(st.lists(furniture(), min_size=1, max_size=6))
    for _ in range(draw(st.integers(0, 14))):
        inside = draw(st.booleans())
        boxes.append(draw(placed_on(draw(st.sampled_from(boxes)), inside)))
    out = []
    for box in boxes:
        kind = EntityKind.PERSON if draw(st.integers(0, 9)) == 0 else EntityKind.OBJECT
        out.append((box, draw(st.booleans()), kind, draw(st.integers(0, 9)) == 0))
    return out


def believe(memory: WorkingMemory, box: Box | None, receptacle: bool, kind: EntityKind,
            held: bool) -> BeliefEntity:
    entity = memory.new_entity(kind, Origin.PERCEIVED, ["thing"])
    entity.box = box
    if receptacle:
        memory.add_fact(Fact(RECEPTACLE, (entity.handle,)))
    memory.set_state(GRABBED if held else StateWord.NOT_GRABBED.value, entity.handle)
    return entity


def pairwise(memory: WorkingMemory) -> set[Fact]:
    """The support relation as it was computed before: every pair tested, in handle order."""
    placed = [e for e in memory.physical() if e.box is not None]
    out = set()
    for a in placed:
        if memory.has(GRABBED, a.handle) or a.kind is EntityKind.PERSON:
            continue
        assert a.box is not None
        inside = [b for b in placed if b is not a and b.box is not None
                  and b.kind is not EntityKind.PERSON and memory.has(RECEPTACLE, b.handle)
                  and geometry.is_in(a.box, b.box)]
        if inside:
            out.add(Fact(SpatialRelation.IN.value, (a.handle, inside[0].handle)))
            continue
        under = [b for b in placed if b is not a and b.box is not None
                 and geometry.is_on(a.box, b.box)]
        if under:
            best = max(under, key=lambda b: b.box.top if b.box is not None else 0.0)
            out.add(Fact(SpatialRelation.ON.value, (a.handle, best.handle)))
    return out


def relations(anchoring: Anchoring) -> set[Fact]:
    anchoring.recompute_spatial()
    return {f for f in anchoring.memory.facts() if f.name in SPATIAL}


@settings(max_examples=300, deadline=None)
@given(layouts(), st.data())
def test_relations_are_those_of_every_pair(layout: list[tuple[Box, bool, EntityKind, bool]],
                                           data: st.DataObject) -> None:
    memory = WorkingMemory(default_ontology())
    anchoring = Anchoring(memory, default_ontology())
    anchoring.robot = ROBOT
    entities = [believe(memory, *spec) for spec in layout]
    assert relations(anchoring) == pairwise(memory)
    for _ in range(3):  # changes: the cache must not keep what they undo
        for entity in entities:
            if entity.handle in memory and entity.box is not None and data.draw(st.booleans()):
                b = entity.box
                entity.box = b.moved_to(b.x + data.draw(st.sampled_from([0.0, 0.1, -0.25])),
                                        b.y, b.z + data.draw(st.sampled_from([0.0, 0.03])))
        victim = data.draw(st.sampled_from(entities))
        if victim.handle in memory and data.draw(st.booleans()):
            memory.remove_entity(victim.handle)
        flipped = data.draw(st.sampled_from(entities))
        if flipped.handle in memory:
            fact = Fact(RECEPTACLE, (flipped.handle,))
            (memory.remove_fact if memory.has(RECEPTACLE, flipped.handle)
             else memory.add_fact)(fact)
        if data.draw(st.booleans()):
            entities.append(believe(memory, data.draw(placed_on(
                data.draw(st.sampled_from([e.box for e in entities if e.box is not None]
                                          or [Box(0, 0, 0.5, 0, 1, 1, 1)])),
                data.draw(st.booleans()))), data.draw(st.booleans()), EntityKind.OBJECT, False))
        assert relations(anchoring) == pairwise(memory)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(coord, coord, yaw, size, size), min_size=1, max_size=40))
def test_the_grid_finds_what_every_pair_finds(shapes: list[tuple[float, ...]]) -> None:
    boxes = [Box(x, y, 0.5, w, length, width, 0.2) for x, y, w, length, width in shapes]
    boxes += [Box(0.0, 0.0, 0.5, 0.0, 500.0, 0.5, 0.2)]  # over too many cells for the grid
    expected = [[j for j, b in enumerate(boxes)
                 if abs(a.x - b.x) <= b.half_extents_xy()[0] + broadphase.SLACK
                 and abs(a.y - b.y) <= b.half_extents_xy()[1] + broadphase.SLACK]
                for a in boxes]
    assert broadphase.centres_over(boxes) == expected


@settings(max_examples=200, deadline=None)
@given(st.lists(furniture(), min_size=0, max_size=25), st.lists(furniture(), max_size=25))
def test_bounds_meeting_are_the_pairs_that_overlap(first: list[Box], second: list[Box]) -> None:
    expected = [[j for j, b in enumerate(second) if geometry.overlap_fraction(a, b) > 0]
                for a in first]
    found = broadphase.aabbs_meeting(first, second)
    assert [[j for j in js if geometry.overlap_fraction(first[i], second[j]) > 0]
            for i, js in enumerate(found)] == expected


@settings(max_examples=200, deadline=None)
@given(st.lists(furniture(), min_size=1, max_size=25), st.lists(furniture(), max_size=25))
def test_bounds_meeting_all_at_once_are_those_swept(first: list[Box], second: list[Box]) -> None:
    touching = [b.moved_to(b.x + b.length, b.y, b.z) for b in first[:3]]  # faces shared
    second = (second + touching + first[:2]) * (1 + 2048 // (len(first) * len(second) + 1))
    assert broadphase.aabbs_meeting(first, second) == broadphase._swept(first, second)
