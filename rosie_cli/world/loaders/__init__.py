"""World-file loaders: the native TOML format and the original Rosie ``.info`` maps."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from rosie_cli.errors import WorldFileError
from rosie_cli.world.building import with_default_region
from rosie_cli.world.catalogue import Catalogue, default_catalogue
from rosie_cli.world.loaders.checks import check_world
from rosie_cli.world.loaders.info import load_info
from rosie_cli.world.loaders.native import load_native, parse_native
from rosie_cli.world.spec import WorldSpec

DEFAULT_WORLD = "kitchen"
WORLD_SUFFIX = ".world"

__all__ = [
    "DEFAULT_WORLD",
    "builtin_worlds",
    "load_info",
    "load_native",
    "load_world_spec",
    "parse_native",
]


def builtin_worlds() -> list[str]:
    """Names of the worlds shipped in the package (``kitchen``...)."""
    data = resources.files("rosie_cli.world").joinpath("data")
    names = [entry.name[: -len(WORLD_SUFFIX)] for entry in data.iterdir()
             if entry.name.endswith(WORLD_SUFFIX)]
    return sorted(names)


def _builtin(name: str, catalogue: Catalogue | None) -> WorldSpec:
    entry = resources.files("rosie_cli.world").joinpath("data", name + WORLD_SUFFIX)
    if not entry.is_file():
        known = ", ".join(builtin_worlds()) or "none"
        raise WorldFileError(
            f"no built-in world called {name!r} (built-in worlds: {known}; "
            "or give the path of a world file)",
            path=name,
        )
    text = entry.read_text(encoding="utf-8")
    return parse_native(text, path=f"<built-in world {name}>", name=name, catalogue=catalogue)


def load_world_spec(
    source: str | Path | None = None, catalogue: Catalogue | None = None
) -> WorldSpec:
    """Load a world description and check it whole (:mod:`rosie_cli.world.loaders.checks`).

    ``None`` -> the built-in default world ``kitchen``; a name without ``/`` and without a
    suffix -> the built-in world of that name; otherwise a path: ``.info`` -> the original
    Rosie format (with the optional ``.names`` sidecar beside it), anything else -> native.
    Raises WorldFileError.
    """
    spec = _load(source, catalogue)
    check_world(with_default_region(spec), catalogue or default_catalogue())
    return spec


def _load(
    source: str | Path | None = None, catalogue: Catalogue | None = None
) -> WorldSpec:
    if source is None:
        return _builtin(DEFAULT_WORLD, catalogue)
    text = str(source)
    if not isinstance(source, Path) and "/" not in text and "\\" not in text \
            and not Path(text).suffix:
        return _builtin(text, catalogue)
    path = Path(text).expanduser()
    if path.is_dir():
        raise WorldFileError("is a folder, not a world file", path=str(path))
    if not path.exists():
        raise WorldFileError("world file not found", path=str(path))
    if path.suffix.lower() == ".info":
        return load_info(path, catalogue)
    return load_native(path, catalogue)
