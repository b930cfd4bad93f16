"""Innate movement tasks. In a single room only approach is needed (Table B.2): drive up to an
entity so that it is reachable. It has a proposal and an action model, so the planner can use it;
its model also predicts the entity becomes visible (the robot faces it) unless it is inside a
closed receptacle, and that whatever else was reachable is no longer."""

from __future__ import annotations

from rosie_cli.memory.facts import fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.schema import Arg, Effect, Op, becomes
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.world.types import MotorCommand

OBJ = "?o"
IN_CLOSED = (fact("in", OBJ, "?c"), fact(S.CLOSED.value, "?c"))

_PRE = (fact(S.CONFIRMED.value, OBJ), fact(S.NOT_REACHABLE.value, OBJ))

APPROACH = InnateTask(
    "approach", Family.MOVEMENT,
    (Variant(Op("approach1", (Arg("arg1", OBJ),)), _PRE, (), (fact(S.CONFIRMED.value, OBJ),)),),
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

TASKS = (APPROACH,)
