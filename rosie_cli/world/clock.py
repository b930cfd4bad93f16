"""The simulated clock: seconds since the session started, and a time of day.

It never sleeps: motor commands and the experimenter advance it by the time things take.
"""

from __future__ import annotations

DAY_S = 24 * 3600.0


class SimClock:
    """Simulated time. ``now_s`` counts seconds since the start; the day starts at 08:00."""

    def __init__(self, hour: int = 8, minute: int = 0) -> None:
        self._now_s = 0.0
        self._day_offset_s = 0.0
        self.set_time(hour, minute)

    @property
    def now_s(self) -> float:
        """Simulated seconds since the session started."""
        return self._now_s

    def advance(self, seconds: float) -> None:
        """Let ``seconds`` (>= 0) of simulated time pass."""
        if seconds < 0:
            raise ValueError(f"cannot advance the clock by a negative time ({seconds} s)")
        self._now_s += seconds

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
