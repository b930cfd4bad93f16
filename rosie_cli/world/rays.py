"""The hits of rays cast since the ray world last changed, so that a ray cast again (the
robot turning in place looks along the same rays from the same camera; a line-of-sight
query after a frame) costs a look-up instead of a pybullet ray test.

A ray's hit depends only on its ends and on the bodies in the ray world; the scene forgets
every hit whenever it creates or moves a body (:meth:`RayMemo.forget`), so a hit from the
memo is the one pybullet would report now.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

_Vec = tuple[float, float, float]

#: The most hits kept; past it the memo starts again (a robot driving among still things
#: would otherwise keep every camera position's rays).
LIMIT = 1 << 15


#: The most starts whose verdicts are kept (a start is a camera's pose: each has a frame's
#: verdicts, some hundreds).
POSES = 64


class RayHit(NamedTuple):
    """First thing a ray hit: an entity id, ``WALL_ID``, or ``None`` (nothing before the end)."""

    entity: str | None
    fraction: float
    position: _Vec


class RayMemo:
    """Ray hits by (start, end), for as long as no body of the ray world moves; and verdicts
    on rays not cast (whether a ray to a point of a thing reaches it), by start, end and
    thing, for as long as that and who holds what stay the same."""

    def __init__(self) -> None:
        self._hits: dict[tuple[_Vec, _Vec], RayHit] = {}
        self._starts: set[_Vec] = set()
        self._verdicts: dict[_Vec, dict[tuple[_Vec, str], bool]] = {}
        self._holders: dict[str, str] = {}

    def __len__(self) -> int:
        return len(self._hits)

    def knows(self, start: _Vec) -> bool:
        """Whether some ray from that start was cast since nothing moved."""
        return start in self._starts

    def get(self, start: _Vec, end: _Vec) -> RayHit | None:
        """The hit of that ray if it was cast since nothing moved."""
        return self._hits.get((start, end))

    def verdicts_from(self, start: _Vec, holders: dict[str, str]) -> dict[tuple[_Vec, str], bool]:
        """Whether a ray from that start to an end, a point of a thing, reaches it, by end
        and thing (to be added to), while ``holders`` (who holds what: thing -> person) is
        as it is now."""
        if holders != self._holders or len(self._verdicts) >= POSES:
            self._verdicts.clear()
            self._holders = dict(holders)
        return self._verdicts.setdefault(start, {})

    def forget(self) -> None:
        """A body was created or moved: every hit may have changed."""
        self._hits.clear()
        self._starts.clear()
        self._verdicts.clear()

    def cast(self, starts: list[_Vec], ends: list[_Vec],
             test: Callable[[list[_Vec], list[_Vec]], list[RayHit]]) -> list[RayHit]:
        """The hit of each ray, ``test`` casting (once each) only those not known."""
        keys = list(zip(starts, ends, strict=True))
        hits = self._hits
        missing = [key for key in dict.fromkeys(keys) if key not in hits]
        if missing:
            if len(hits) + len(missing) > LIMIT:
                hits.clear()
                self._starts.clear()
            found = test([start for start, _ in missing], [end for _, end in missing])
            hits.update(zip(missing, found, strict=True))
            self._starts.update(start for start, _ in missing)
        return [hits[key] for key in keys]
