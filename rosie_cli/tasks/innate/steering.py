"""Innate steering tasks (Table B.2): drive, turn, orient, stop. Each has the goal of executing
its motor command; none has a proposal rule or an action model, so the planner never uses them.
drive is a procedure: a distance is its motor command, done once; ``drive(through(door))``
drives through a door (``tasks/innate/doorways.py``).
"""

from __future__ import annotations

import math

from rosie_cli.memory.facts import fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.tasks.innate.doorways import through_step
from rosie_cli.tasks.innate.hooks import (
    MotorCall,
    MotorContext,
    MotorMapping,
    ProcedureView,
    Step,
    measure_value,
)
from rosie_cli.world.types import MotorCommand

#: Headings of the cardinal directions (north is +y).
CARDINAL_YAW = {"east": 0.0, "north": 90.0, "west": 180.0, "south": -90.0}
#: Turns of the relative directions, degrees counter-clockwise.
TURN_DEGREES = {"left": 90.0, "right": -90.0, "around": 180.0}


def _args(*roles: str) -> tuple[Arg, ...]:
    return tuple(Arg(role, f"?{role}") for role in roles)


def _command(word: str, command: MotorCommand, mapping: MotorMapping,
             *roles: str) -> InnateTask:
    op = Op(f"{word}1", _args(*roles))
    own = tuple(fact(f"^{role}", f"?{role}") for role in roles)
    return InnateTask(word, Family.MOVEMENT, (Variant(op, (), motor=own),),
                      (GoalSpec(executes_motor=True),), motor=command, modelled=False,
                      motor_mapping=mapping)


def _drive(op: Op, ctx: MotorContext) -> MotorCall | str:
    return MotorCall(MotorCommand.DRIVE, distance=measure_value(op.args[0].value))


def turn_degrees(text: str) -> float:
    """``left`` 90, ``right`` -90, ``around`` 180, ``right 45 degrees`` -45,
    ``30 degrees`` 30 (counter-clockwise)."""
    words = text.split()
    if words[0] in TURN_DEGREES:
        if len(words) == 1:
            return TURN_DEGREES[words[0]]
        sign = -1.0 if words[0] == "right" else 1.0
        return sign * measure_value(" ".join(words[1:]))
    return measure_value(text)


def _turn(op: Op, ctx: MotorContext) -> MotorCall | str:
    return MotorCall(MotorCommand.TURN, degrees=turn_degrees(op.args[0].value))


def _orient(op: Op, ctx: MotorContext) -> MotorCall | str:
    target = CARDINAL_YAW[op.args[0].value]
    delta = (target - math.degrees(ctx.robot.yaw) + 180.0) % 360.0 - 180.0
    return MotorCall(MotorCommand.TURN, degrees=delta)


def _stop(op: Op, ctx: MotorContext) -> MotorCall | str:
    return MotorCall(MotorCommand.STOP)


def _drive_step(view: ProcedureView) -> Op | Step | None:
    """drive a distance (its motor command, once), or drive through a door."""
    through = view.op.arg("arg2")
    if through is not None:
        return through_step(view, through.value)
    primitive = Op("!drive", view.op.args)
    return Step.FINISHED if primitive in view.executed else primitive


DRIVE = InnateTask(
    "drive", Family.MOVEMENT,
    (Variant(Op("drive1", (Arg("arg1", "?arg1"),)), ()),
     Variant(Op("drive1", (Arg("arg2", "?d", "through"),)), (), proposed=False)),
    (GoalSpec(procedural=True),), motor=MotorCommand.DRIVE, modelled=False,
    procedure=_drive_step, motor_mapping=_drive)
TURN = _command("turn", MotorCommand.TURN, _turn, "arg1")
ORIENT = _command("orient", MotorCommand.TURN, _orient, "arg1")
STOP = _command("stop", MotorCommand.STOP, _stop)

TASKS = (DRIVE, TURN, ORIENT, STOP)
