"""``:snapshot [FILE.png]``: the scene as a person would see it, in one PNG: on the left what
the robot's camera looks at, on the right the world from above (``world/camera.py``), each
400 x 300 pixels, so the file is 800 x 300. A face reading the simulator for the human; the
agent never sees it. The PNG is written with zlib and struct (no image library needed)."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

from rosie_cli.errors import FileProblem, UsageError
from rosie_cli.session import Session
from rosie_cli.world.camera import robot_view, top_view

DEFAULT_FILE = "snapshot.png"
_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_bytes(image: np.ndarray) -> bytes:
    """An RGB image (rows x columns x 3, uint8) as a PNG file's bytes (8-bit truecolour)."""
    height, width, _ = image.shape
    rows = np.concatenate([np.zeros((height, 1), dtype=np.uint8),  # filter 0 on each row
                           image.reshape(height, width * 3)], axis=1)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return _SIGNATURE + _chunk(b"IHDR", header) + \
        _chunk(b"IDAT", zlib.compress(rows.tobytes(), 6)) + _chunk(b"IEND", b"")


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + \
        struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def picture(session: Session) -> np.ndarray:
    """The robot's view beside the view from above."""
    scene = session.sim.scene
    return np.concatenate([robot_view(scene, session.sim.perception.view()),
                           top_view(scene)], axis=1)


def save_snapshot(session: Session, path: Path | None = None) -> Path:
    """Write the picture to ``path`` (default ``snapshot.png`` here); the file written. A
    folder that does not exist is an error (nothing is created but the file)."""
    target = path or Path(DEFAULT_FILE)
    if target.suffix.lower() != ".png":
        raise UsageError(f"a snapshot is a PNG file: {target} does not end in .png",
                         hint=":snapshot [FILE.png]")
    if not target.parent.is_dir():
        raise UsageError(f"the folder {target.parent} does not exist (rosie_cli does not "
                         f"create folders)", hint=":snapshot [FILE.png]")
    try:
        target.write_bytes(png_bytes(picture(session)))
    except OSError as error:
        raise FileProblem(f"cannot write the snapshot: {error.strerror or error}",
                          path=str(target)) from None
    return target
