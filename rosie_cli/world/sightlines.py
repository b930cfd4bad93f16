"""The rays of one perceptual update, from the camera to each candidate's sample points in
view, and whether each reaches its thing (``world/perception.py``): whether pybullet's first
hit along it is the thing, something a person it is holds, or nothing.

A ray is answered when it is first asked about: by the hit of the same ray cast since no body
moved (``world/rays.py``) or the verdict on it since then; else by the boxes it may meet
(``world/occluders.py``, which decide most rays as pybullet would, all those asked about at
once); else by casting it (with the others left). So what is seen is what casting every ray
would show.
"""

from __future__ import annotations

from itertools import groupby

import numpy as np

from rosie_cli.world.geometry import Point3
from rosie_cli.world.occluders import REACHES, UNDECIDED
from rosie_cli.world.rays import RayHit
from rosie_cli.world.scene import Scene

Rays = list[tuple[str, list[Point3]]]

#: Below this many rays asked about at once, or this many boxes in the ray world, pybullet
#: casts them for less than the occluders take to decide them (measured on generated
#: kitchens: about even at 100 objects and 250 boxes).
FEWEST_RAYS = 32
FEWEST_BOXES = 250


class Sightlines:
    """One frame's rays: for each owner (in order), its rays to its points."""

    def __init__(self, scene: Scene, camera: Point3, rays: Rays) -> None:
        self._scene = scene
        self._camera = camera
        self._first: list[int] = []
        self._ends: list[Point3] = []
        self._owners: list[str] = []
        for owner, points in rays:
            self._first.append(len(self._ends))
            self._ends += points
            self._owners += [owner] * len(points)
        #: each ray's answer; None until it is asked about
        self._reached: list[bool | None] = [None] * len(self._ends)
        self._holders: dict[str, str] = {}
        for person, held in scene.person_holding.items():
            for thing in held:
                self._holders.setdefault(thing, person)
        self._verdicts = scene.rays.verdicts_from(camera, self._holders)
        #: whether some ray may be known from before (those of this frame are answered)
        self._before = scene.rays.knows(camera) or bool(self._verdicts)

    def counts(self, spans: list[tuple[int, int, int]]) -> list[int]:
        """For each (owner's index, first, end), how many of that owner's rays from the
        first up to the end (not included) reach it."""
        wanted = [range(self._first[k] + a, self._first[k] + b) for k, a, b in spans]
        todo = [i for span in wanted for i in span if self._reached[i] is None]
        if self._before:
            todo = [i for i in todo if not self._known(i)]
        self._decide(todo)
        cast = [i for i in todo if self._reached[i] is None]
        hits = self._scene.cast([self._camera] * len(cast), [self._ends[i] for i in cast])
        for i, hit in zip(cast, hits, strict=True):
            self._reached[i] = self._reaches(hit, self._owners[i])
        return [sum(1 for i in span if self._reached[i]) for span in wanted]

    def _known(self, i: int) -> bool:
        """Answer the ray by its hit or verdict, if known."""
        end, owner = self._ends[i], self._owners[i]
        hit = self._scene.rays.get(self._camera, end)
        self._reached[i] = self._verdicts.get((end, owner)) if hit is None else \
            self._reaches(hit, owner)
        return self._reached[i] is not None

    def _decide(self, todo: list[int]) -> None:
        """Answer those rays the occluders decide (and keep the verdicts), in a world of
        enough boxes for that to cost less than casting them."""
        if len(todo) < FEWEST_RAYS or self._scene.occluders.boxes() < FEWEST_BOXES:
            return
        owners = [self._owners[i] for i in todo]
        ends = [self._ends[i] for i in todo]
        runs = [(owner, len(list(run))) for owner, run in groupby(owners)]
        decided = self._scene.occluders.decide(self._camera, ends, runs, self._holders)
        answered = np.flatnonzero(decided != UNDECIDED).tolist()
        reached = (decided == REACHES).tolist()
        for k in answered:
            self._reached[todo[k]] = reached[k]
        self._verdicts.update(zip([(ends[k], owners[k]) for k in answered],
                                  [reached[k] for k in answered], strict=True))

    def _reaches(self, hit: RayHit, owner: str) -> bool:
        """Whether a ray to a point of the owner that first hit that reached it."""
        return hit.entity is None or hit.entity == owner or \
            self._scene.holder_of(hit.entity) == owner
