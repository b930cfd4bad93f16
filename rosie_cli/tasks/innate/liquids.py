"""Innate tasks with liquids (ch. 8.4.2): press (a button) and pour (from a held container
into another, or into the sink).

Pour's action model: the target contains what the source contains (unless the target is a
drain: the sink), and an ordinary source is emptied (a dispenser, the milk carton, keeps its
contents). Press has the goal of pressing; what the water cooler's button does (a container
standing in the cooler comes to contain water) is in its model only for the ``button-model``
agent (agent 1 of Fig. 8.6): the normal agent can press a button but can neither plan with
that nor explain it.
"""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.ontology import Affordance
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.memory.vocabulary import CONTAINS, PART_OF
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import AgentVariant, Family, GoalSpec, InnateTask, Variant
from rosie_cli.world.types import MotorCommand

OBJ, DEST, SUBSTANCE, COOLER, CUP = "?o", "?d", "?s", "?k", "?c"
WATER = "water"
SEEN_REACHABLE_O = (fact(S.VISIBLE.value, OBJ), fact(S.REACHABLE.value, OBJ))
SEEN_REACHABLE_D = (fact(S.VISIBLE.value, DEST), fact(S.REACHABLE.value, DEST))

PRESS_PRE = (fact(Affordance.PRESSABLE.value, OBJ), fact(S.CONFIRMED.value, OBJ))
#: The button of a water cooler fills what stands in the cooler with water (agent 1 only).
BUTTON_MODEL = Effect(
    add=(fact(CONTAINS, CUP, WATER),),
    when=Condition((fact(PART_OF, OBJ, COOLER), fact("watercooler", COOLER),
                    fact("in", CUP, COOLER), fact(Affordance.FILLABLE.value, CUP))),
)
PRESS = InnateTask(
    "press", Family.MANIPULATION,
    (Variant(Op("press1", (Arg("arg1", OBJ),)), PRESS_PRE, SEEN_REACHABLE_O,
             PRESS_PRE + SEEN_REACHABLE_O),),
    (GoalSpec(executes_motor=True),),
    (),
    MotorCommand.PRESS,
    variant_effects=((AgentVariant.BUTTON_MODEL, (BUTTON_MODEL,)),),
)


def _pour_variant(target: str) -> Variant:
    """Pouring the held source that holds something into a target that can take it."""
    pre: tuple[Fact, ...] = (fact(S.GRABBED.value, OBJ), fact(CONTAINS, OBJ, SUBSTANCE),
                             fact(target, DEST), fact(S.CONFIRMED.value, DEST))
    return Variant(Op("pour1", (Arg("arg1", OBJ), Arg("arg2", DEST, "in"))), pre,
                   SEEN_REACHABLE_D, pre + SEEN_REACHABLE_D)


_HOLDS = fact(CONTAINS, OBJ, SUBSTANCE)
POUR = InnateTask(
    "pour", Family.MANIPULATION,
    (_pour_variant(Affordance.FILLABLE.value), _pour_variant(Affordance.DRAIN.value)),
    (GoalSpec(executes_motor=True),),
    (
        Effect(add=(fact(CONTAINS, DEST, SUBSTANCE),),
               when=Condition((_HOLDS,), ((fact(Affordance.DRAIN.value, DEST),),))),
        Effect(delete=(_HOLDS,),
               when=Condition((_HOLDS,), ((fact(Affordance.DISPENSER.value, OBJ),),))),
    ),
    MotorCommand.POUR,
)

TASKS = (PRESS, POUR)
