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


class RayHit(NamedTuple):
    """First thing a ray hit: an entity id, ``WALL_ID``, or ``None`` (nothing before the end)."""

    entity: str | None
    fraction: float
    position: _Vec


class RayMemo:
    """Ray hits by (start, end), for as long as no body of the ray world moves."""

    def __init__(self) -> None:
        self._hits: dict[tuple[_Vec, _Vec], RayHit] = {}

    def __len__(self) -> int:
        return len(self._hits)

    def forget(self) -> None:
        """A body was created or moved: every hit may have changed."""
        self._hits.clear()

    def cast(self, starts: list[_Vec], ends: list[_Vec],
             test: Callable[[list[_Vec], list[_Vec]], list[RayHit]]) -> list[RayHit]:
        """The hit of each ray, ``test`` casting (once each) only those not known."""
        keys = list(zip(starts, ends, strict=True))
        hits = self._hits
        missing = [key for key in dict.fromkeys(keys) if key not in hits]
        if missing:
            if len(hits) + len(missing) > LIMIT:
                hits.clear()
            found = test([start for start, _ in missing], [end for _, end in missing])
            hits.update(zip(missing, found, strict=True))
        return [hits[key] for key in keys]
