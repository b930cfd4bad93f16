"""The TOML side of native world files: parsing that cannot recurse out of bounds, the line of
each table's header (tomllib gives none), and values quoted short in messages."""

from __future__ import annotations

import re
import reprlib
import tomllib
from dataclasses import replace
from typing import Any

from rosie_cli.errors import WorldFileError
from rosie_cli.world.spec import WorldSpec

_LINE = re.compile(r"line (\d+)")
_HEADER = re.compile(r"^[ \t]*\[(\[?)[ \t]*([A-Za-z_-]+)[ \t]*\]\]?[ \t]*(#.*)?$", re.MULTILINE)
_SHOWN = reprlib.Repr()
_SHOWN.maxlevel, _SHOWN.maxlist, _SHOWN.maxstring, _SHOWN.maxother = 3, 6, 60, 60


def shown(value: Any) -> str:
    """A value as an error message quotes it: cut short, however long or deep it is."""
    return _SHOWN.repr(value)


def read_toml(text: str, path: str) -> dict[str, Any]:
    """The TOML document; a syntax error, or nesting too deep to parse, is a WorldFileError."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        found = _LINE.search(str(exc))
        line = int(found.group(1)) if found else len(text.rstrip().splitlines()) or None
        raise WorldFileError(f"not valid TOML: {exc}", path=path, line=line) from exc
    except (RecursionError, MemoryError) as exc:
        raise WorldFileError("not a world file: its arrays or tables are nested too deeply "
                             "(or it is too big) to read", path=path) from exc


_WHERE = re.compile(r"^([A-Za-z_-]+)(?:\[(\d+)\])?")


class TableLines:
    """The line of each table's header (``[robot]``, the N-th ``[[objects]]``), where the
    headers tell it: an array written inline (``objects = [...]``) has none, so its lines
    stay unknown."""

    def __init__(self, text: str, data: dict[str, Any]) -> None:
        self._lines: dict[str, list[int]] = {}
        for found in _HEADER.finditer(text):
            number = text.count("\n", 0, found.start()) + 1
            self._lines.setdefault(found.group(2), []).append(number)
        self._data = data

    def of(self, key: str) -> list[int | None]:
        """The header line of each table of the array ``key``, in order."""
        value = self._data.get(key)
        count = len(value) if isinstance(value, list) else 0
        found = self._lines.get(key, [])
        return list(found) if len(found) == count else [None] * count

    def line(self, where: str) -> int | None:
        """The header line of the table a key path (``objects[3].size``, ``robot.at``) is in."""
        found = _WHERE.match(where)
        if found is None:
            return None
        key, index = found.group(1), found.group(2)
        if index is None:
            single = self._lines.get(key, [])
            return single[0] if len(single) == 1 and isinstance(self._data.get(key), dict) \
                else None
        lines = self.of(key)
        return lines[int(index)] if int(index) < len(lines) else None


def with_lines(spec: WorldSpec, lines: TableLines, data: dict[str, Any]) -> WorldSpec:
    """The spec with the line of each part's table header, where the headers tell it."""
    walls_at: list[int | None] = []
    for line, table in zip(lines.of("walls"), data.get("walls") or [], strict=True):
        segments = len(table["chain"]) - 1 if "chain" in table else 1
        walls_at += [line] * segments
    return replace(
        spec,
        robot=replace(spec.robot, line=lines.line("robot")),
        rooms=tuple(replace(r, line=n) for r, n in zip(spec.rooms, lines.of("rooms"),
                                                       strict=True)),
        edges=tuple(replace(e, line=n) for e, n in zip(spec.edges, lines.of("edges"),
                                                       strict=True)),
        walls=tuple(replace(w, line=n) for w, n in zip(spec.walls, walls_at, strict=True)),
        objects=tuple(replace(o, line=n) for o, n in zip(spec.objects, lines.of("objects"),
                                                         strict=True)),
    )
