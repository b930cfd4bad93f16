"""The numbers an experimenter's line reads, and their ranges: written in ASCII digits
(``float`` would take ``inf``, ``nan``, ``1_0`` and other scripts' digits; ``str.isdigit``
takes ``²``), finite, and within what a world can hold."""

from __future__ import annotations

import re

#: how far from the origin a position may be, in metres, on each axis (1 km)
POSITION_LIMIT_M = 1000.0
#: the longest the experimenter can let time pass in one line (a day)
WAIT_LIMIT_S = 86400.0
HOURS, MINUTES = 24, 60

_DECIMAL = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]{1,3})?")
_CLOCK = re.compile(r"[0-9]{1,2}")


def decimal(word: str, low: float, high: float) -> float | None:
    """The number ``word`` writes if it is one in ``[low, high]``, else None."""
    if not _DECIMAL.fullmatch(word):
        return None
    value = float(word)
    return value if low <= value <= high else None


def position(word: str) -> float | None:
    """A coordinate within :data:`POSITION_LIMIT_M` of the origin, or None."""
    return decimal(word, -POSITION_LIMIT_M, POSITION_LIMIT_M)


def clock_part(word: str, below: int) -> int | None:
    """An hour (``below`` 24) or a minute (60) of a time of day, or None."""
    return int(word) if _CLOCK.fullmatch(word) and int(word) < below else None
