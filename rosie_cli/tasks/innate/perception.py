"""Innate perceptual tasks for one room: view (make a known entity visible, B.3) and face.

view has a proposal and a model (+visible). Its primitive is facing the entity, which only makes
it visible when it is not inside a closed receptacle; otherwise the agent plans inside view, and
opening the receptacle (whose model makes its contents visible) is what it finds: not a special
case, the result of planning with open's action model. face is a command with no model: its goal
is to have executed the motor command.
"""

from __future__ import annotations

from rosie_cli.memory.facts import fact
from rosie_cli.memory.schema import Arg, Op, becomes
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.tasks.innate.movement import IN_CLOSED
from rosie_cli.world.types import MotorCommand

OBJ = "?o"
_SEEN = fact(S.CONFIRMED.value, OBJ)

VIEW = InnateTask(
    "view", Family.PERCEPTION,
    (Variant(Op("view1", (Arg("arg1", OBJ),)), (_SEEN, fact(S.NOT_VISIBLE.value, OBJ)), (),
             (_SEEN,), (IN_CLOSED,)),),
    (GoalSpec((fact(S.VISIBLE.value, OBJ),)),),
    (becomes(S.VISIBLE.value, OBJ),),
    MotorCommand.FACE,
)

FACE = InnateTask(
    "face", Family.PERCEPTION,
    (Variant(Op("face1", (Arg("arg1", OBJ),)), (_SEEN,), (), (_SEEN,)),),
    (GoalSpec(executes_motor=True),),
    (),
    MotorCommand.FACE,
    modelled=False,
)

TASKS = (VIEW, FACE)
