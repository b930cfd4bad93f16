"""Noisy bottom-up perception (ch. 5.2): segmentation and tracking with their errors.

With a world's ``[perception] model = "noisy"`` (or ``--perception noisy``), what the camera sees
goes through a tracker, as a real perceptual system's would, before the agent gets it. The
tracker gives percepts ids of its own (``p7``), keeps an id while a thing stays where it was
(within ``track_distance`` between updates), and makes the errors of the dissertation's
taxonomy, each drawn from the session's seeded generator:

- E1 false percepts: a blob near a stack for one or two updates;
- E2 missing percepts: a thing mostly hidden (a lower block of a stack) is not reported;
- E3 misidentified percepts: a thing that reappears away from where its track was (carried by
  the arm, which hides it; hidden too long under a stack) gets a new id;
- E4 merged percepts: two stacked blocks of one colour segmented as one, their union;
- E5 fragmented percepts: a stacked block split in two, the smaller part under a new id.

The agent may tell it three things (ch. 5.2.2): ``move_anchor`` (a thing was put there),
``change_anchor_id`` (that percept is this anchor) and ``merge_anchors`` (those percepts are
one thing). How many errors of each kind it made is counted for the benches; the agent never
reads it.
"""

from __future__ import annotations

import math
import random
from collections import Counter
from dataclasses import dataclass, field, replace

from rosie_cli.world.broadphase import centres_over
from rosie_cli.world.geometry import is_on, union
from rosie_cli.world.types import Box, Percept

BLOCK = "block"


@dataclass(frozen=True)
class NoiseRates:
    """How often the tracker errs (per update), and how it tracks."""

    false_base: float = 0.02
    false_per_stack: float = 0.08
    false_second_update: float = 0.3
    #: seen less than this fraction of it, a thing is mostly hidden ...
    partial: float = 0.6
    #: ... and then not reported this often (E2)
    drop_partial: float = 0.5
    merge: float = 0.7
    fragment: float = 0.25
    fragment_stays: float = 0.6
    #: how far (m) a thing may move between updates and keep its track
    track_distance: float = 0.04
    #: within this (m) of where the agent said it put a thing, the track is kept
    told_distance: float = 0.08
    #: updates a lost track is kept before it is given up
    retain_updates: int = 1
    #: a thing is merged or split (E4, E5) only once it has been seen whole this many
    #: updates (ch. 5.2.4: the agent can correct either only if at one point it was not)
    settle_updates: int = 3


@dataclass
class Track:
    id: str
    world: str | None
    box: Box
    expected: Box | None = None
    lost: int = 0
    fragment: bool = False
    #: updates it has been reported whole
    seen: int = 0


@dataclass
class _Segment:
    """One thing (or part, or union, or nothing) as segmentation sees it."""

    percept: Percept
    box: Box
    world: str | None
    fragment: bool = False


@dataclass
class Tracker:
    rng: random.Random
    rates: NoiseRates = field(default_factory=NoiseRates)
    #: errors made, by kind (E1-E5)
    errors: Counter[str] = field(default_factory=Counter)

    def __post_init__(self) -> None:
        self._tracks: dict[str, Track] = {}
        self._whole: dict[str, str] = {}  # world id -> the id of its (whole) track
        self._split: dict[str, str] = {}  # world id -> the id of its fragment's track
        self._false: dict[str, tuple[Percept, int]] = {}  # false track -> (percept, updates left)
        self._joined: set[str] = set()  # told they are one: not split again until moved
        self._count = 0
        self._retired: dict[str, Track] = {}
        #: where each thing was at the last update (the arm reaches for what is still there)
        self._boxes: dict[str, Box] = {}

    def _where(self, world: str, box: Box) -> bool:
        now = self._boxes.get(world)
        return now is not None and _near(now, box, self.rates.track_distance)

    # ---- what the arm's controller and the agent ask --------------------------------
    def world_of(self, track_id: str) -> str | None:
        """What a percept id is of: the arm reaching where the track was last seen finds the
        thing if it is still there."""
        track = self._tracks.get(track_id) or self._retired.get(track_id)
        if track is None or track.world is None:
            return None
        return track.world if track_id in self._tracks or \
            self._where(track.world, track.box) else None

    def track_of(self, world_id: str | None) -> str | None:
        return self._whole.get(world_id) if world_id is not None else None

    def grasped(self, track_id: str) -> None:
        """The arm grasped the thing that percept is of: what is in the gripper is tracked
        under that id (a track given up while the thing was out of view is taken up again)."""
        track = self._tracks.get(track_id) or self._retired.get(track_id)
        if track is None or track.world is None or track.fragment:
            return
        current = self._whole.get(track.world)
        if current is not None and current != track_id:
            return
        self._retired.pop(track_id, None)
        self._tracks[track_id] = track
        self._whole[track.world] = track_id
        track.lost = 0

    def move_anchor(self, track_id: str, box: Box) -> None:
        """The agent put that thing there: expect it there."""
        track = self._tracks.get(track_id)
        if track is not None:
            track.expected = box

    def change_anchor_id(self, new: str, old: str) -> None:
        """That percept is the anchor ``old`` (a tracking error corrected)."""
        track = self._tracks.pop(new, None)
        if track is None:
            return
        self._retired.pop(old, None)
        stale = self._tracks.pop(old, None)
        if stale is not None and stale.world is not None and self._whole.get(stale.world) == old:
            del self._whole[stale.world]
        track.id = old
        self._tracks[old] = track
        if track.world is not None and not track.fragment:
            self._whole[track.world] = old
        if new in self._false:
            blob, left = self._false.pop(new)
            self._false[old] = (replace(blob, id=old), left)

    def merge_anchors(self, keep: str, others: tuple[str, ...]) -> None:
        """Those percepts are parts of the anchor ``keep``."""
        for other in others:
            track = self._tracks.pop(other, None)
            self._false.pop(other, None)
            if track is None or track.world is None:
                continue
            if track.fragment:
                self._split.pop(track.world, None)
                self._joined.add(track.world)
            elif self._whole.get(track.world) == other:
                self._whole[track.world] = keep

    # ---- one update -------------------------------------------------------------------
    def update(self, now_s: float, percepts: tuple[Percept, ...], seen: dict[str, float],
               held: str | None) -> tuple[Percept, ...]:
        """The percepts of one update under the tracker's ids, with its errors."""
        by_id = {p.id: p for p in percepts}
        self._boxes.update((p.id, p.box) for p in percepts)
        below = self._below(percepts)
        stacked = {i for i, under in below.items() if _block(by_id.get(under))} | \
            {under for under in below.values() if _block(by_id.get(under))}
        if held is not None:
            self._joined.discard(held)
        segments = self._segment(percepts, seen, held, below, stacked)
        out = [self._tracked(s, held) for s in segments]
        out += self._false_percepts(percepts, stacked)
        self._age({s.world for s in segments if s.world is not None})
        return tuple(sorted(out, key=lambda p: p.id))

    def _below(self, percepts: tuple[Percept, ...]) -> dict[str, str]:
        """For each percept, the one it rests on (if any)."""
        out: dict[str, str] = {}
        under = centres_over([p.box for p in percepts])  # is_on needs the centre over it
        for a, indices in zip(percepts, under, strict=True):
            for b in (percepts[i] for i in indices):
                if a is not b and is_on(a.box, b.box):
                    out[a.id] = b.id
                    break
        return out

    def _segment(self, percepts: tuple[Percept, ...], seen: dict[str, float],
                 held: str | None, below: dict[str, str], stacked: set[str]) -> list[_Segment]:
        rates, rng = self.rates, self.rng
        by_id = {p.id: p for p in percepts}
        reported = [p for p in percepts if p.id == held or seen.get(p.id, 1.0) >= rates.partial
                    or not self._dropped(p)]
        merged: dict[str, str] = {}  # the lower of a merged pair -> the upper
        for p in reported:
            under = by_id.get(below.get(p.id, ""))
            if _block(p) and _block(under) and under is not None and p.color == under.color \
                    and held not in (p.id, under.id) and under.id not in merged \
                    and p.id not in merged and self._settled(p.id) \
                    and self._settled(under.id) and rng.random() < rates.merge:
                merged[under.id] = p.id
                self.errors["E4"] += 1
        segments: list[_Segment] = []
        lower_of = {upper: lower for lower, upper in merged.items()}
        for p in reported:
            if p.id in merged:
                continue
            if p.id in lower_of:
                box = union(p.box, by_id[lower_of[p.id]].box)
                segments.append(_Segment(p, box, p.id))
            elif self._splits(p, held, stacked):
                segments += self._fragments(p)
            else:
                segments.append(_Segment(p, p.box, p.id))
        return segments

    def _settled(self, world: str) -> bool:
        """Whether the thing has been seen whole long enough to be mis-segmented now."""
        track = self._tracks.get(self._whole.get(world, ""))
        return track is not None and track.seen >= self.rates.settle_updates

    def _dropped(self, p: Percept) -> bool:
        if self.rng.random() < self.rates.drop_partial:
            self.errors["E2"] += 1
            return True
        return False

    def _splits(self, p: Percept, held: str | None, stacked: set[str]) -> bool:
        """Whether a block in a stack is split this update (it tends to stay split)."""
        if not _block(p) or p.id == held or p.id not in stacked or p.id in self._joined \
                or not self._settled(p.id):
            self._split.pop(p.id, None)
            return False
        stays = self.rates.fragment_stays if p.id in self._split else self.rates.fragment
        if self.rng.random() < stays:
            return True
        self._split.pop(p.id, None)
        return False

    def _fragments(self, p: Percept) -> list[_Segment]:
        """A block split across its length: the larger part keeps its track."""
        b = p.box
        cut = 0.55 * b.length
        c, s = math.cos(b.yaw), math.sin(b.yaw)
        shift_a, shift_b = -(b.length - cut) / 2, cut / 2
        big = Box(b.x + c * shift_a, b.y + s * shift_a, b.z, b.yaw, cut, b.width, b.height)
        small = Box(b.x + c * shift_b, b.y + s * shift_b, b.z, b.yaw, b.length - cut, b.width,
                    b.height)
        if p.id not in self._split:
            self.errors["E5"] += 1
        return [_Segment(p, big, p.id), _Segment(p, small, p.id, fragment=True)]

    def _tracked(self, segment: _Segment, held: str | None) -> Percept:
        world = segment.world
        assert world is not None
        if segment.fragment:
            track_id = self._split.get(world)
            if track_id is None or track_id not in self._tracks:
                track_id = self._new(world, segment.box, fragment=True)
                self._split[world] = track_id
            self._tracks[track_id].box = segment.box
            return self._as(segment, track_id)
        track = self._tracks.get(self._whole.get(world, ""))
        if track is not None and world != held and not self._continues(track, segment.box):
            self.errors["E3"] += 1
            track = None
        if track is None:
            track = self._tracks[self._new(world, segment.box)]
            self._whole[world] = track.id
        track.box, track.expected, track.lost = segment.box, None, 0
        track.seen += 1
        return self._as(segment, track.id)

    def _continues(self, track: Track, box: Box) -> bool:
        """Whether the thing is where its track says it is (or where the agent said it put
        it)."""
        if _near(track.box, box, self.rates.track_distance):
            return True
        return track.expected is not None and _near(track.expected, box,
                                                    self.rates.told_distance)

    def _as(self, segment: _Segment, track_id: str) -> Percept:
        p = segment.percept
        return replace(p, id=track_id, box=segment.box, held_by=self.track_of(p.held_by),
                       part_of=self.track_of(p.part_of),
                       measures=() if segment.fragment else p.measures)

    def _new(self, world: str | None, box: Box, fragment: bool = False) -> str:
        self._count += 1
        track_id = f"p{self._count}"
        self._tracks[track_id] = Track(track_id, world, box, fragment=fragment)
        return track_id

    def _age(self, reported: set[str]) -> None:
        """Tracks of things not reported now are lost; after a while, given up."""
        for world, track_id in list(self._whole.items()):
            if world in reported:
                continue
            track = self._tracks[track_id]
            track.lost += 1
            if track.lost > self.rates.retain_updates:
                del self._whole[world]
        for world, track_id in list(self._split.items()):
            if world not in reported or track_id not in self._tracks:
                self._split.pop(world, None)
        live = set(self._whole.values()) | set(self._split.values()) | set(self._false)
        for track_id in [t for t in self._tracks if t not in live]:
            self._retired[track_id] = self._tracks.pop(track_id)

    def _false_percepts(self, percepts: tuple[Percept, ...], stacked: set[str]) -> list[Percept]:
        """E1: a blob near a stack (or anything seen) for one update or two."""
        out = []
        for track_id, (percept, left) in list(self._false.items()):
            if left <= 0:
                del self._false[track_id]
                continue
            self._false[track_id] = (percept, left - 1)
            out.append(replace(percept, id=track_id))
        rates, rng = self.rates, self.rng
        near = sorted(p for p in stacked) or sorted(p.id for p in percepts if _block(p))
        chance = rates.false_base + rates.false_per_stack * len(stacked) / 2
        if not near or rng.random() >= chance:
            return out
        self.errors["E1"] += 1
        chosen = rng.choice(near)
        anchor = next(p for p in percepts if p.id == chosen)
        side = 0.04 + 0.02 * rng.random()
        angle = rng.random() * 2 * math.pi
        box = Box(anchor.box.x + math.cos(angle) * 0.05, anchor.box.y + math.sin(angle) * 0.05,
                  anchor.box.top + side / 2, 0.0, side, side, side)
        track_id = self._new(None, box)
        left = 1 if rng.random() < rates.false_second_update else 0
        colors = sorted({p.color for p in percepts if _block(p) and p.color})
        blob = Percept(track_id, BLOCK, box, color=rng.choice(colors) if colors else None,
                       shape="cube")
        self._false[track_id] = (blob, left)
        out.append(blob)
        return out


def _block(p: Percept | None) -> bool:
    return p is not None and p.category == BLOCK


def _near(a: Box, b: Box, distance: float) -> bool:
    return math.dist((a.x, a.y, a.z), (b.x, b.y, b.z)) <= distance
