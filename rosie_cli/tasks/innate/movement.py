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

O = "?o"
IN_CLOSED = (fact("in", O, "?c"), fact(S.CLOSED.value, "?c"))

_PRE = (fact(S.CONFIRMED.value, O), fact(S.NOT_REACHABLE.value, O))

APPROACH = InnateTask(
    "approach", Family.MOVEMENT,
    (Variant(Op("approach1", (Arg("arg1", O),)), _PRE, (), (fact(S.CONFIRMED.value, O),)),),
    (GoalSpec((fact(S.REACHABLE.value, O),)),),
    (
        becomes(S.REACHABLE.value, O),
        Effect(add=(fact(S.VISIBLE.value, O),), delete=(fact(S.NOT_VISIBLE.value, O),),
               when=Condition((), (IN_CLOSED,))),
        Effect(add=(fact(S.NOT_REACHABLE.value, "?x"),), delete=(fact(S.REACHABLE.value, "?x"),),
               when=Condition((fact(S.REACHABLE.value, "?x"),), distinct=(("?x", O),))),
    ),
    MotorCommand.MOVE_TO,
)

TASKS = (APPROACH,)
