"""Which built-in world knows a word: the proper names of its rooms and things (``attic``,
``alice``), for ``rosie run`` to say "try --world office" when a script is run in the wrong
world."""

from __future__ import annotations

from collections.abc import Iterable

from rosie_cli.errors import RosieError
from rosie_cli.world.loaders import builtin_worlds, load_world_spec

_NAMES: dict[str, frozenset[str]] = {}


def world_names(world: str) -> frozenset[str]:
    """The words of the names of a built-in world's rooms and things (cached)."""
    if world not in _NAMES:
        try:
            spec = load_world_spec(world)
        except RosieError:
            return frozenset()
        named = [room.name for room in spec.rooms] + [obj.name for obj in spec.objects]
        _NAMES[world] = frozenset(w for name in named if name for w in name.lower().split())
    return _NAMES[world]


def worlds_knowing(words: Iterable[str], current: str) -> list[str]:
    """The built-in worlds other than ``current`` whose names have every one of the words,
    by name."""
    wanted = {w.lower() for w in words}
    if not wanted:
        return []
    return [w for w in builtin_worlds() if w != current and wanted <= world_names(w)]
