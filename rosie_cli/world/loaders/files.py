"""Reading a world file safely: regular files only, and never more than a few megabytes.

A FIFO would block the read forever and ``/dev/zero`` would never end, so the file is opened
without blocking and its kind is checked on the open descriptor (not on the name, which could
change between a check and the open) before anything is read; the read stops one byte past
the limit.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from rosie_cli.errors import WorldFileError

MAX_WORLD_BYTES = 4 * 1024 * 1024
"""The largest world file read (a world of 2,000 objects is about 250 kB)."""

_CHUNK = 1 << 16


def read_world_text(path: Path, *, limit: int = MAX_WORLD_BYTES) -> str:
    """The text of a world file (UTF-8). Raises WorldFileError for a missing, unreadable or
    oversized file, for anything but a regular file, and for text that is not UTF-8."""
    where = str(path)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError as exc:
        raise WorldFileError("world file not found", path=where) from exc
    except OSError as exc:
        raise WorldFileError(f"cannot read the world file: {exc.strerror or exc}",
                             path=where) from exc
    try:
        data = _read_regular(fd, where, limit)
    finally:
        os.close(fd)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise WorldFileError(f"not UTF-8 text (byte {exc.start} cannot be read): a world "
                             "file is text", path=where) from exc


def _read_regular(fd: int, where: str, limit: int) -> bytes:
    try:
        info = os.fstat(fd)
    except OSError as exc:
        raise WorldFileError(f"cannot read the world file: {exc.strerror or exc}",
                             path=where) from exc
    if stat.S_ISDIR(info.st_mode):
        raise WorldFileError("is a folder, not a world file", path=where)
    if not stat.S_ISREG(info.st_mode):
        raise WorldFileError("is not a regular file (a device, a pipe or a socket): give the "
                             "path of a world file", path=where)
    if info.st_size > limit:
        raise WorldFileError(f"too large for a world file ({info.st_size:,} bytes; at most "
                             f"{limit:,})", path=where)
    chunks: list[bytes] = []
    size = 0
    while size <= limit:
        try:
            chunk = os.read(fd, min(_CHUNK, limit + 1 - size))
        except OSError as exc:
            raise WorldFileError(f"cannot read the world file: {exc.strerror or exc}",
                                 path=where) from exc
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
    if size > limit:
        raise WorldFileError(f"too large for a world file (more than {limit:,} bytes)",
                             path=where)
    return b"".join(chunks)
