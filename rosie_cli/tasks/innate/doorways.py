"""Doors on the way (ch. 7.3.2): what the movement procedures know of doors.

A door is an entity the agent perceives (``door``, open or closed) where it believes it is. A
closed door on the passage the robot is to drive through is opened first (the open task, which
approaches it); driving through a door (``Drive through the door.``) goes to a point just before
it, on the robot's side, then to the point just past it on the other side.
"""

from __future__ import annotations

import math

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import StateWord
from rosie_cli.tasks.innate.hooks import ProcedureView, Step, point

DOOR = "door"
#: How far (m) from a doorway point a door may stand and still be that doorway's door.
DOOR_NEAR = 0.75
#: How far (m) before and past a door its legs go (more than the robot's radius).
DOOR_PASS = 0.6


def open_it(door: str) -> Op:
    return Op("open1", (Arg("arg1", door),))


def closed_door_at(view: ProcedureView, x: float, y: float) -> str | None:
    """A door the agent believes closed and standing at the doorway (x, y)."""
    for f in view.state.named(DOOR):
        handle = f.args[0]
        box = view.box(handle)
        if box is None or Fact(StateWord.CLOSED.value, (handle,)) not in view.state:
            continue
        if math.hypot(box.x - x, box.y - y) <= DOOR_NEAR:
            return handle
    return None


def opening_step(view: ProcedureView, door: str) -> Op | Step:
    """Open the door, unless that failed too often already."""
    step = open_it(door)
    return Step.FAILED if step in view.failed else step


def through_step(view: ProcedureView, door: str) -> Op | Step:
    """drive(through(door)): open it if it is closed, then drive to just before it and just
    past it."""
    box = view.box(door)
    if box is None or Fact(DOOR, (door,)) not in view.state:
        return Step.FAILED
    if Fact(StateWord.CLOSED.value, (door,)) in view.state:
        return opening_step(view, door)
    legs = [op for op in view.executed if op.task == "go-to-xy1"]
    if len(legs) >= 2:
        return Step.FINISHED
    nx, ny = math.cos(box.yaw), math.sin(box.yaw)
    robot = view.robot
    if legs:
        side = _side_of(legs[0].args[0].value, box.x, box.y, nx, ny)
        target = -side
    else:
        side = 1.0 if robot is None or (robot.x - box.x) * nx + (robot.y - box.y) * ny >= 0 \
            else -1.0
        target = side
    return Op("go-to-xy1", (Arg("arg1", point(box.x + nx * DOOR_PASS * target,
                                              box.y + ny * DOOR_PASS * target)),))


def _side_of(coordinate: str, x: float, y: float, nx: float, ny: float) -> float:
    px, py = (float(v) for v in coordinate.split(","))
    return 1.0 if (px - x) * nx + (py - y) * ny >= 0 else -1.0
