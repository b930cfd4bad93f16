"""Perception at scale (issue 14): a perceptual update, and a short script, against the number
of objects in a generated kitchen (``rosie_cli.world.generate``).

``perception_scale()`` gives ``[{"n", "perception_ms", "moved_ms", "believed", "script_s",
"decision_ms"}]``: for each
size, the median wall time (ms) of a perceptual update (the camera's frame and anchoring, as
``Body.perceive`` counts it) after the robot has looked once around, each update made after a
turn of ``TURN_DEG`` (in place: after eight turns the camera looks along rays it has cast
before, and no body moved, so their hits are known), the same after the robot has moved
(``moved_ms``: each update after a turn of ``MOVE_TURN_DEG`` and a drive of ``MOVE_M``, so
every update is from a pose the camera has never had), how many things it then
believes in, and the wall time (s) of ``SCRIPT`` (move taught once, then six moves) with the
mean time (ms) of one of its decisions.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

from rosie_cli.faces.script import ScriptRunner, parse_script
from rosie_cli.session import Session, SessionConfig
from rosie_cli.world.generate import SIZES, kitchen_world
from rosie_cli.world.types import MotorCommand

UPDATES = 24
"""Perceptual updates timed per size."""

TURN_DEG = 45.0
"""How far the robot turns before each timed update."""

MOVE_TURN_DEG = 37.0
"""How far the robot turns before each timed update after a move (not a divisor of 360, so
no heading comes back)."""

MOVE_M = 0.15
"""How far it then drives (as far as it is free)."""

SCRIPT = """\
Move the fork onto the table.
The only goal is that the fork is on the table.
Move the mug onto the table.
Move the apple onto the counter.
Move the soda into the sink.
Move the fork into the garbage.
Move the mug into the fridge.
Move the apple into the pantry.
"""


def perception_ms(world: Path, seed: int = 0, updates: int = UPDATES,
                  moving: bool = False) -> tuple[float, int]:
    """(median ms of a perceptual update, things believed) in that world, after one look
    around; each update after a turn in place, or (``moving``) after a turn and a drive."""
    session = Session(SessionConfig(world=str(world), seed=seed))
    try:
        body = session.agent.body
        body.look_around()
        robot = session.sim.robot
        times = []
        for _ in range(updates):  # each from another heading: what is in view changes
            if moving:
                robot.execute(MotorCommand.TURN, degrees=MOVE_TURN_DEG)
                robot.execute(MotorCommand.DRIVE, distance=MOVE_M)
            else:
                robot.execute(MotorCommand.TURN, degrees=TURN_DEG)
            spent = body.perception_s
            body.perceive()
            times.append(body.perception_s - spent)
        believed = sum(1 for e in session.agent.memory.physical() if e.box is not None)
        return statistics.median(times) * 1000, believed
    finally:
        session.close()


def script_s(world: Path, seed: int = 0) -> tuple[float, list[str]]:
    """Wall time (s) of ``SCRIPT`` in that world, from loading it, and the trace."""
    elapsed, trace, _ = scripted(world, seed)
    return elapsed, trace


def scripted(world: Path, seed: int = 0) -> tuple[float, list[str], float]:
    """``SCRIPT`` in that world: wall time (s) from loading it, the trace, and the mean wall
    time (ms) of a decision (choosing subtasks) in it."""
    began = time.perf_counter()
    session = Session(SessionConfig(world=str(world), seed=seed))
    try:
        trace = ScriptRunner(session).run(parse_script(SCRIPT))
        stats = session.agent.runtime.decision_stats
        mean = stats.total_s / stats.decisions * 1000 if stats.decisions else 0.0
        return time.perf_counter() - began, trace, mean
    finally:
        session.close()


def perception_scale(sizes: tuple[int, ...] = SIZES, seed: int = 0,
                     with_script: bool = True) -> list[dict[str, float | int]]:
    """One row per size: ``n``, ``perception_ms``, ``moved_ms``, ``believed`` and
    (``with_script``) ``script_s`` and ``decision_ms``."""
    rows: list[dict[str, float | int]] = []
    with tempfile.TemporaryDirectory() as folder:
        for n in sizes:
            world = Path(folder) / f"kitchen-{n}.world"
            world.write_text(kitchen_world(n, seed), encoding="utf-8")
            ms, believed = perception_ms(world, seed)
            moved, _ = perception_ms(world, seed, moving=True)
            row: dict[str, float | int] = {"n": n, "perception_ms": round(ms, 2),
                                           "moved_ms": round(moved, 2), "believed": believed}
            if with_script:
                elapsed, _, decision = scripted(world, seed)
                row["script_s"] = round(elapsed, 2)
                row["decision_ms"] = round(decision, 3)
            rows.append(row)
    return rows
