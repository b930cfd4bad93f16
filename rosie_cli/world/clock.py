"""The simulated clock: seconds since the session started, and a time of day.

It never sleeps: motor commands and the experimenter advance it by the time things take.
Things that happen by themselves at a set time (an appliance's timer) are scheduled on it:
``advance`` runs each due callback in order, with ``now_s`` at exactly the time it was due,
even when one advance jumps past several of them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

DAY_S = 24 * 3600.0


@dataclass(frozen=True)
class _Scheduled:
    at_s: float
    order: int
    callback: Callable[[], None]


class SimClock:
    """Simulated time. ``now_s`` counts seconds since the start; the day starts at 08:00."""

    def __init__(self, hour: int = 8, minute: int = 0) -> None:
        self._now_s = 0.0
        self._day_offset_s = 0.0
        self._scheduled: dict[str, _Scheduled] = {}
        self._order = 0
        self.set_time(hour, minute)

    @property
    def now_s(self) -> float:
        """Simulated seconds since the session started."""
        return self._now_s

    def advance(self, seconds: float) -> None:
        """Let ``seconds`` (>= 0) of simulated time pass, running the callbacks that fall due
        on the way (earliest first; at equal times in the order they were scheduled), each
        with ``now_s`` at its due time (or now, if that was already past)."""
        if not seconds >= 0:
            raise ValueError(f"cannot advance the clock by a negative time ({seconds} s)")
        end = self._now_s + seconds
        while True:
            due = [s for s in self._scheduled.items() if s[1].at_s <= end]
            if not due:
                break
            key, item = min(due, key=lambda s: (s[1].at_s, s[1].order))
            del self._scheduled[key]
            self._now_s = max(self._now_s, item.at_s)
            item.callback()
        self._now_s = end

    def schedule(self, key: str, at_s: float, callback: Callable[[], None]) -> None:
        """Run ``callback`` when the clock reaches ``at_s``; replaces what ``key`` had."""
        self._order += 1
        self._scheduled[key] = _Scheduled(at_s, self._order, callback)

    def cancel(self, key: str) -> None:
        """Forget what was scheduled under ``key`` (nothing if there is none)."""
        self._scheduled.pop(key, None)

    def scheduled_at(self, key: str) -> float | None:
        """When the callback scheduled under ``key`` is due, or None."""
        item = self._scheduled.get(key)
        return None if item is None else item.at_s

    def set_time(self, hour: int, minute: int) -> None:
        """Make the time of day ``hour:minute`` now (``now_s`` is unchanged)."""
        if not (0 <= hour < 24 and 0 <= minute < 60):
            raise ValueError(f"not a time of day: {hour}:{minute:02d}")
        target = hour * 3600.0 + minute * 60.0
        self._day_offset_s = (target - self._now_s) % DAY_S

    def seconds_of_day(self) -> float:
        """Seconds since midnight of the current simulated day."""
        return (self._day_offset_s + self._now_s) % DAY_S

    def time_of_day(self) -> tuple[int, int]:
        """The current time of day as ``(hour, minute)``."""
        total_minutes = int((self.seconds_of_day() + 1e-6) // 60) % (24 * 60)
        return (total_minutes // 60, total_minutes % 60)

    def __repr__(self) -> str:
        hour, minute = self.time_of_day()
        return f"SimClock(now_s={self._now_s:.1f}, time={hour:02d}:{minute:02d})"
