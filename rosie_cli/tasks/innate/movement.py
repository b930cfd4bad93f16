"""Innate movement tasks (Table B.2, ch. 7.3.2).

As in Rosie, most have no proposal rule or action model: the agent cannot predict precisely how
"turn right" changes what it believes, so they are not used in planning (a procedure may still
contain them). The exceptions are approach (goal: reachable; not proposed while it is known
that something open is in the way of every place to stand, so that planning closes it first)
and go-to-location (goal: the location is the current one), which the planner can use.
go-to-location goes to the location's waypoint; go-to-waypoint finds the way with A* over the
waypoint graph and goes one edge at a time with go-to-next-waypoint, which drives through the
doorway (if any: opening the door there first when it is closed) and on to the next waypoint
with go-to-xy, which plans the way around what is in it.
"""

from __future__ import annotations

import math

from rosie_cli.memory.facts import fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.schema import Arg, Effect, Op, becomes
from rosie_cli.memory.semantic import Building
from rosie_cli.memory.vocabulary import BLOCKS
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Strategy, Variant
from rosie_cli.tasks.innate.doorways import closed_door_at, opening_step
from rosie_cli.tasks.innate.hooks import (
    MotorCall,
    MotorContext,
    Procedure,
    ProcedureView,
    Step,
    coordinate,
    point,
)
from rosie_cli.tasks.tcn import GoalMode
from rosie_cli.world.types import MotorCommand

#: Within this distance (m) of a waypoint, the robot counts as being at it.
NEAR = 0.5

OBJ = "?o"
LOC, WP = "?l", "?w"
IN_CLOSED = (fact("in", OBJ, "?c"), fact(S.CLOSED.value, "?c"))
HERE = (fact("in", OBJ, "?here"), fact("current", "?here"))

_PRE = (fact(S.CONFIRMED.value, OBJ), fact(S.NOT_REACHABLE.value, OBJ))
#: not while something open is in the way of every place to stand (close it first)
_UNBLOCKED = ((fact(BLOCKS, "?x", OBJ), fact(S.OPEN.value, "?x")),)

APPROACH = InnateTask(
    "approach", Family.MOVEMENT,
    (Variant(Op("approach1", (Arg("arg1", OBJ),)), _PRE, (), (fact(S.CONFIRMED.value, OBJ),),
             motor_negated=_UNBLOCKED, normal_negated=_UNBLOCKED),),
    (GoalSpec((fact(S.REACHABLE.value, OBJ),)),),
    (
        becomes(S.REACHABLE.value, OBJ),
        Effect(add=(fact(S.VISIBLE.value, OBJ),), delete=(fact(S.NOT_VISIBLE.value, OBJ),),
               when=Condition((), (IN_CLOSED,))),
        Effect(add=(fact(S.NOT_REACHABLE.value, "?x"),), delete=(fact(S.REACHABLE.value, "?x"),),
               when=Condition((fact(S.REACHABLE.value, "?x"),), distinct=(("?x", OBJ),))),
    ),
    MotorCommand.MOVE_TO,
)

# ---- going places ------------------------------------------------------------------------
_TO = Op("go-to-location1", (Arg("arg2", LOC, "to"),))
_LEAVE = (
    Effect(add=(fact("current", LOC),)),
    Effect(delete=(fact("current", "?x"),),
           when=Condition((fact("current", "?x"),), distinct=(("?x", LOC),))),
    # what is left behind is no longer confirmed (confirmed: seen in the current room)
    Effect(add=(fact(S.NOT_CONFIRMED.value, "?x"),), delete=(fact(S.CONFIRMED.value, "?x"),),
           when=Condition((fact(S.CONFIRMED.value, "?x"), fact("object", "?x")),
                          ((fact(S.GRABBED.value, "?x"),),))),
)

GO_TO_LOCATION = InnateTask(
    "go-to-location", Family.MOVEMENT,
    (Variant(_TO, (fact("location", LOC), fact("waypoint", LOC, WP)),
             normal_negated=((fact("current", LOC),),)),),
    (GoalSpec((fact("current", LOC),)),),
    _LEAVE,
    strategies=(Strategy(Op("go-to-waypoint1", (Arg("arg1", WP),)),
                         Condition((fact("^arg2", "to", LOC), fact("waypoint", LOC, WP))), 1),),
)


def _toward(view: ProcedureView) -> Op | Step | None:
    """go-to-waypoint: one edge at a time along the A* path, until at the waypoint."""
    target = view.op.args[0].value
    here = view.current_waypoint()
    if view.building is None or here is None:
        return Step.FAILED
    if here == target:
        return Step.FINISHED
    path = view.building.path(here, target)
    if path is None or len(path) < 2:
        return Step.FAILED
    return Op("go-to-next-waypoint1", (Arg("arg1", path[1]),))


def _legs(view: ProcedureView, building: Building, here: str, target: str,
          done: set[str]) -> list[str]:
    """Where go-to-next-waypoint drives, in order: its own waypoint first if the robot was not
    there when it began (from the waypoint the way to the doorway is clear), the doorway if
    there is one, then the next waypoint."""
    start, end = building.places[here], building.places[target]
    door = building.door(here, target)
    legs = ([point(*door)] if door is not None else []) + [point(end.x, end.y)]
    first = point(start.x, start.y)
    robot = view.robot
    away = robot is not None and math.hypot(robot.x - start.x, robot.y - start.y) > NEAR
    if first in done or (not view.executed and away):
        legs.insert(0, first)
    return legs


def _next_edge(view: ProcedureView) -> Op | Step | None:
    """go-to-next-waypoint: drive leg by leg (opening a closed door on the way first); a leg
    that cannot be driven is skipped unless it is the last one."""
    target = view.op.args[0].value
    building, here = view.building, view.start_waypoint() or view.current_waypoint()
    if building is None or here is None or target not in building.places or \
            here not in building.places:
        return Step.FAILED
    done = {op.args[0].value for op in view.executed if op.task == "go-to-xy1"}
    legs = _legs(view, building, here, target, done)
    if legs[-1] in done:
        return Step.FINISHED
    doorway = building.door(here, target)
    door = closed_door_at(view, *doorway) if doorway is not None else None
    if door is not None:  # a closed door on the way: open it first
        return opening_step(view, door)
    failed = {op.args[0].value for op in view.failed if op.task == "go-to-xy1"}
    if legs[-1] in failed:
        return Step.FAILED
    for leg in legs:
        if leg not in done and leg not in failed:
            return Op("go-to-xy1", (Arg("arg1", leg),))
    return Step.FAILED


def _at_waypoint(name: str, procedure: Procedure) -> InnateTask:
    return InnateTask(
        name, Family.MOVEMENT,
        (Variant(Op(f"{name}1", (Arg("arg1", WP),)), ()),),
        (GoalSpec(procedural=True),),
        modelled=False, procedure=procedure,
    )


GO_TO_WAYPOINT = _at_waypoint("go-to-waypoint", _toward)
GO_TO_NEXT_WAYPOINT = _at_waypoint("go-to-next-waypoint", _next_edge)


def _xy_motor(op: Op, ctx: MotorContext) -> MotorCall | str:
    x, y = coordinate(op.args[0].value)
    return MotorCall(MotorCommand.GO_TO_XY, x=x, y=y)


GO_TO_XY = InnateTask(
    "go-to-xy", Family.MOVEMENT,
    (Variant(Op("go-to-xy1", (Arg("arg1", "?p"),)), (), motor=(fact("^arg1", "?p"),)),),
    (GoalSpec(executes_motor=True),),
    motor=MotorCommand.GO_TO_XY, modelled=False, motor_mapping=_xy_motor,
)

#: Follow someone (ch. 8.1.2, 8.4.3): keep them in sight and within reach while they move,
#: until told "You are done." (or the task's until clause or time); finding and approaching
#: them again is planned whenever they are not.
FOLLOW = InnateTask(
    "follow", Family.MOVEMENT,
    (Variant(Op("follow1", (Arg("arg1", OBJ),)), (fact("person", OBJ),)),),
    (GoalSpec((fact(S.VISIBLE.value, OBJ), fact(S.REACHABLE.value, OBJ)),
              mode=GoalMode.MAINTAIN),),
    modelled=False,
)

TASKS = (APPROACH, GO_TO_LOCATION, GO_TO_WAYPOINT, GO_TO_NEXT_WAYPOINT, GO_TO_XY, FOLLOW)
