"""The catalogue of physical kinds: what a category is made of and what can be done with it.

The data lives in ``data/catalogue.toml``; this module reads it once and answers lookups.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from enum import StrEnum
from functools import lru_cache
from importlib import resources
from typing import Any

from rosie_cli.errors import WorldFileError


class PhysicalKind(StrEnum):
    """How the simulator builds an entity (see the comments in ``data/catalogue.toml``)."""

    SURFACE = "surface"
    RECEPTACLE = "receptacle"
    DRAWER = "drawer"
    BASIN = "basin"
    ACTIVATABLE = "activatable"
    OBJECT = "object"
    PERSON = "person"
    OBSTACLE = "obstacle"
    DOOR = "door"


HOLLOW_KINDS = frozenset({PhysicalKind.RECEPTACLE, PhysicalKind.DRAWER, PhysicalKind.BASIN})
FURNITURE_KINDS = HOLLOW_KINDS | {PhysicalKind.SURFACE}
MOVABLE_KINDS = frozenset({PhysicalKind.OBJECT, PhysicalKind.OBSTACLE, PhysicalKind.ACTIVATABLE})


@dataclass(frozen=True)
class CategoryInfo:
    """The physical properties of one category."""

    category: str
    kind: PhysicalKind
    surface: bool = False
    grabbable: bool = False
    activatable: bool = False
    door: bool = False
    wall: float = 0.03
    shelf: float = 0.0
    depth: float | None = None
    slide: float = 0.0
    size: tuple[float, float, float] | None = None
    shape: str | None = None
    timer: float | None = None
    #: it can hold a liquid (water, milk): a mug, a cup, a carton; poured into a drain
    #: (``drain``: the sink) a liquid is gone
    fillable: bool = False
    drain: bool = False
    #: it can be pressed (a button)
    pressable: bool = False
    #: the state it starts in when a Rosie map (``.info``) says nothing (see ``info_state``
    #: in ``data/catalogue.toml``); None: the loaders' default (closed, off)
    info_state: str | None = None

    @property
    def receptacle(self) -> bool:
        """Things can be put IN it."""
        return self.kind in HOLLOW_KINDS

    @property
    def openable(self) -> bool:
        """It can be opened and closed (a receptacle with a door, a drawer, a door)."""
        return (self.receptacle and self.door) or self.kind is PhysicalKind.DOOR

    @property
    def furniture(self) -> bool:
        return self.kind in FURNITURE_KINDS


_PROPERTY_TYPES: dict[str, type] = {
    "surface": bool,
    "grabbable": bool,
    "activatable": bool,
    "door": bool,
    "wall": float,
    "shelf": float,
    "depth": float,
    "slide": float,
    "size": list,
    "shape": str,
    "timer": float,
    "fillable": bool,
    "drain": bool,
    "pressable": bool,
    "info_state": str,
}

#: The state words ``info_state`` may give: what an openable thing, an activatable thing
#: can start as.
OPENABLE_STATES = frozenset({"open", "closed"})
ACTIVATABLE_STATES = frozenset({"activated", "not-activated"})


def _bad(message: str) -> WorldFileError:
    return WorldFileError(message, path="rosie_cli/world/data/catalogue.toml")


def _properties(table: dict[str, Any], where: str) -> dict[str, Any]:
    props: dict[str, Any] = {}
    for key, value in table.items():
        if key == "kind":
            continue
        wanted = _PROPERTY_TYPES.get(key)
        if wanted is None:
            raise _bad(f"{where}: unknown property {key!r}")
        if wanted is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, wanted):
            raise _bad(f"{where}.{key}: expected {wanted.__name__}, got {value!r}")
        if isinstance(value, list):
            value = tuple(float(v) for v in value)
        if key == "timer" and not value > 0:
            raise _bad(f"{where}.timer: expected a number of seconds > 0, got {value!r}")
        if key == "info_state" and value not in OPENABLE_STATES | ACTIVATABLE_STATES:
            raise _bad(f"{where}.info_state: expected one of "
                       f"{', '.join(sorted(OPENABLE_STATES | ACTIVATABLE_STATES))}, got {value!r}")
        props[key] = value
    return props


class Catalogue:
    """Category word -> :class:`CategoryInfo`; unknown categories are plain obstacles."""

    def __init__(self, data: dict[str, Any]) -> None:
        kinds = data.get("kinds", {})
        self._kind_props: dict[PhysicalKind, dict[str, Any]] = {
            kind: _properties(kinds.get(kind.value, {}), f"kinds.{kind.value}")
            for kind in PhysicalKind
        }
        self._aliases: dict[str, str] = dict(data.get("aliases", {}))
        self._infos: dict[str, CategoryInfo] = {}
        for word, table in data.get("categories", {}).items():
            try:
                kind = PhysicalKind(table.get("kind", "obstacle"))
            except ValueError as exc:
                raise _bad(f"categories.{word}.kind: unknown kind {table.get('kind')!r}") from exc
            self._infos[word] = self._make(word, kind, _properties(table, f"categories.{word}"))

    def _make(self, word: str, kind: PhysicalKind, own: dict[str, Any]) -> CategoryInfo:
        props = {**self._kind_props[kind], **own}
        if props.get("timer") is not None and not props.get("activatable"):
            raise _bad(f"categories.{word}.timer: only an activatable thing can have a timer")
        info = CategoryInfo(category=word, kind=kind, **props)
        state = info.info_state
        if state is not None and not ((state in OPENABLE_STATES and info.openable) or
                                      (state in ACTIVATABLE_STATES and info.activatable)):
            raise _bad(f"categories.{word}.info_state: a {word} cannot be {state}")
        return info

    def canonical(self, word: str) -> str:
        """The catalogue's word for a category (aliases resolved, lower case)."""
        lowered = word.lower()
        return self._aliases.get(lowered, lowered)

    def info(self, word: str, *, person: bool = False) -> CategoryInfo:
        """Properties of a category; ``person=True`` forces the person kind."""
        category = self.canonical(word)
        known = self._infos.get(category)
        if person and (known is None or known.kind is not PhysicalKind.PERSON):
            return self._make(category, PhysicalKind.PERSON, {})
        if known is not None:
            return known
        return self._make(category, PhysicalKind.OBSTACLE, {})

    def known(self, word: str) -> bool:
        return self.canonical(word) in self._infos

    def categories(self) -> list[str]:
        return sorted(self._infos)


@lru_cache(maxsize=1)
def default_catalogue() -> Catalogue:
    """The catalogue shipped in the package (read once per process)."""
    text = resources.files("rosie_cli.world").joinpath("data/catalogue.toml").read_text("utf-8")
    try:
        return Catalogue(tomllib.loads(text))
    except tomllib.TOMLDecodeError as exc:
        raise _bad(f"the catalogue is not valid TOML: {exc}") from exc
