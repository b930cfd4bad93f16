"""Discrepancy detectors and repairs (ch. 5.2.3-4), with constructed percept sequences."""

from __future__ import annotations

from dataclasses import dataclass, field

from rosie_cli.memory.anchoring import Anchoring
from rosie_cli.memory.discrepancy import NOISY, AnchoringLevel
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.ontology import default_ontology
from rosie_cli.memory.working import WorkingMemory
from rosie_cli.world.types import Box, Percept, PerceptFrame, RobotState, ViewVolume

ROBOT = RobotState(0.0, 0.0, 0.0, "wp01", None, 0.3, 0.9)
VIEW = ViewVolume(0.0, -1.6, 1.4, 1.57, 1.7, 1.4, 8.0, -0.6)
CUBE = Box(0.5, 0.0, 0.43, 0.0, 0.06, 0.06, 0.06)


@dataclass
class Channel:
    """Records what the agent tells the perception layer."""

    calls: list[tuple[str, tuple[object, ...]]] = field(default_factory=list)

    def move_anchor(self, percept_id: str, box: Box) -> None:
        self.calls.append(("move", (percept_id,)))

    def change_anchor_id(self, new: str, old: str) -> None:
        self.calls.append(("change", (new, old)))

    def merge_anchors(self, keep: str, others: tuple[str, ...]) -> None:
        self.calls.append(("merge", (keep, others)))


def block(pid: str, box: Box = CUBE, color: str = "red") -> Percept:
    return Percept(pid, "block", box, color=color, shape="cube")


def anchoring(level: AnchoringLevel) -> tuple[Anchoring, Channel]:
    channel = Channel()
    memory = WorkingMemory(default_ontology())
    return Anchoring(memory, default_ontology(), None, level, NOISY, channel), channel


def update(a: Anchoring, t: float, *percepts: Percept, seen: float = 1.0) -> None:
    a.update(PerceptFrame(t, ROBOT, VIEW, tuple(percepts)), lambda box: seen, lambda box: True)


def handles(a: Anchoring) -> list[str]:
    return [e.handle for e in a.memory.physical() if e.box is not None]


def test_a_new_object_is_believed_only_after_c_new() -> None:
    a, _ = anchoring(AnchoringLevel.PERMANENCE)
    update(a, 0.0, block("p1"))
    assert handles(a) == [] and a.repairs["E1"] == 1
    update(a, 0.5, block("p1"))
    assert handles(a) == []
    update(a, 1.0, block("p1"))
    assert len(handles(a)) == 1


def test_a_false_percept_that_is_gone_before_c_new_is_never_believed() -> None:
    a, _ = anchoring(AnchoringLevel.SEGMENTATION)
    update(a, 0.0, block("p1"))
    update(a, 0.6)
    update(a, 1.2, block("p1", CUBE.moved_to(0.2, 0.2, 0.43)))
    assert handles(a) == []


def test_perception_only_believes_at_once_and_forgets_what_it_no_longer_sees() -> None:
    a, _ = anchoring(AnchoringLevel.PERCEPTION)
    update(a, 0.0, block("p1"))
    (handle,) = handles(a)
    a.memory.add_fact(Fact("weight", (handle, "312")))
    update(a, 1.0, seen=0.0)  # hidden: without object permanence, gone
    assert handle not in a.memory


def test_a_hidden_object_is_kept_with_object_permanence() -> None:
    a, _ = anchoring(AnchoringLevel.PERMANENCE)
    update(a, 0.0, block("p1"))
    update(a, 1.0, block("p1"))
    (handle,) = handles(a)
    update(a, 2.0, seen=0.5)  # occlusion 0.5 > c_occlusion 0.2
    assert handles(a) == [handle] and a.repairs["E2"] == 1
    update(a, 3.0, seen=1.0)  # in plain view and not there: missing
    assert handles(a) == []


def test_a_new_percept_where_a_missing_object_was_is_that_object() -> None:
    a, channel = anchoring(AnchoringLevel.PERMANENCE)
    update(a, 0.0, block("p1"))
    update(a, 1.0, block("p1"))
    (handle,) = handles(a)
    a.memory.add_fact(Fact("weight", (handle, "312")))
    update(a, 2.0, block("p9", CUBE.moved_to(0.51, 0.0, 0.43)))
    assert handles(a) == [handle]
    assert ("change", ("p9", "p1")) in channel.calls
    assert Fact("weight", (handle, "312")) in a.memory.state()  # what it measured, kept


def test_a_new_percept_of_another_colour_is_not_the_missing_object() -> None:
    a, channel = anchoring(AnchoringLevel.PERMANENCE)
    update(a, 0.0, block("p1"))
    update(a, 1.0, block("p1"))
    update(a, 2.0, block("p9", color="blue"))
    assert not any(kind == "change" for kind, _ in channel.calls)


def merged_pair(a: Anchoring) -> tuple[str, str]:
    low, high = CUBE, CUBE.moved_to(0.5, 0.0, 0.49)
    for t in (0.0, 1.0):
        update(a, t, block("p1", low), block("p2", high))
    return a.memory.by_anchor("p1").handle, a.memory.by_anchor("p2").handle  # type: ignore


def test_a_missing_object_inside_a_merged_percept_is_not_missing_with_segmentation() -> None:
    union = Box(0.5, 0.0, 0.46, 0.0, 0.06, 0.06, 0.12)
    a, _ = anchoring(AnchoringLevel.SEGMENTATION)
    low, high = merged_pair(a)
    update(a, 2.0, block("p2", union))
    assert sorted(handles(a)) == sorted([low, high]) and a.repairs["E4"] == 1
    assert a.memory.entity(high).box.height == CUBE.height  # type: ignore[union-attr]
    b, _ = anchoring(AnchoringLevel.PERMANENCE)
    low, high = merged_pair(b)
    update(b, 2.0, block("p2", union))
    assert handles(b) == [high]


def test_a_fragment_inside_a_belief_object_is_merged_into_it() -> None:
    half = Box(0.515, 0.0, 0.43, 0.0, 0.03, 0.06, 0.06)
    a, channel = anchoring(AnchoringLevel.SEGMENTATION)
    update(a, 0.0, block("p1"))
    update(a, 1.0, block("p1"))
    (handle,) = handles(a)
    for t in (2.0, 3.0, 4.0):
        update(a, t, block("p1"), block("p5", half))
    assert handles(a) == [handle] and ("merge", ("p1", ("p5",))) in channel.calls
    b, _ = anchoring(AnchoringLevel.PERMANENCE)
    for t in (0.0, 1.0, 2.0, 3.0, 4.0):
        update(b, t, block("p1"), *((block("p5", half),) if t >= 2.0 else ()))
    assert len(handles(b)) == 2  # without segmentation reasoning: a second block


def test_another_block_of_the_same_size_in_the_same_place_does_not_hide_a_missing_one() -> None:
    """E4 needs a percept larger than the one thing it should be: a block of the same size
    where the missing one was is another block, and the missing one is gone."""
    a, _ = anchoring(AnchoringLevel.SEGMENTATION)
    update(a, 0.0, block("p1"))
    update(a, 1.0, block("p1"))
    (old,) = handles(a)
    update(a, 2.0, block("p7", color="blue"))  # not the same (another colour), not grown
    assert old not in handles(a) and a.repairs["E4"] == 0


def test_a_new_percept_as_large_as_a_belief_object_is_not_a_fragment_of_it() -> None:
    a, channel = anchoring(AnchoringLevel.SEGMENTATION)
    update(a, 0.0, block("p1"))
    update(a, 1.0, block("p1"))
    for t in (2.0, 3.0):
        update(a, t, block("p1"), block("p5", CUBE.moved_to(0.52, 0.0, 0.43)))
    assert not any(kind == "merge" for kind, _ in channel.calls)


def test_a_thing_keeps_the_size_it_was_seen_with_after_it_was_put_down() -> None:
    """Just put down, its place is known only by what it was put on; the first percept of it
    there is a stack seen as one: it keeps its size, at the top of that percept."""
    a, _ = anchoring(AnchoringLevel.SEGMENTATION)
    update(a, 0.0, block("p1"))
    update(a, 1.0, block("p1"))
    (handle,) = handles(a)
    a.memory.entity(handle).box = None  # told where it was put: the pose comes with a look
    update(a, 2.0, block("p1", Box(0.2, 0.3, 0.46, 0.0, 0.06, 0.06, 0.12)))
    box = a.memory.entity(handle).box
    assert box is not None and a.repairs["size"] == 1
    assert (box.x, box.y, box.height) == (0.2, 0.3, 0.06)
    assert abs(box.top - 0.52) < 1e-9
