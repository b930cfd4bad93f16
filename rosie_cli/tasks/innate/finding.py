"""The innate find task (ch. 7.3.3, Table B.3): make an entity *confirmed* when the agent does
not know where it is.

find has a proposal and a model (+confirmed), so the planner can use it. Inside, its strategies
are innate subtask proposals preferred in this order: short-term memory (go to the room it is
in; find the surface or receptacle it is on or in; open that receptacle, or go and look into it
or at the surface), a local scan, long-term
memory (recall: its rules are added by the mental tasks when they exist, at the same priority),
asking the instructor for help, and exploring the building; a person, who moves about, is
looked for around the building before the instructor is asked (beyond Table B.3). A scan, a
request for help and an exploration are each done at most once per find (and, for scan and
help, once per room).
"""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.schema import Arg, Effect, Op, becomes
from rosie_cli.memory.vocabulary import IMAGINED
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import (
    Family,
    GoalSpec,
    InnateTask,
    Strategy,
    Variant,
    executed_fact,
)
from rosie_cli.tasks.innate.hooks import MotorCall, MotorContext
from rosie_cli.world.types import MotorCommand

OBJ = "?o"
ARG = fact("^arg1", OBJ)
ASK_HELP = "!ask-help"

#: Strategy priorities, highest first (Table B.3: P1 .. P5; a person is looked for around the
#: building before the instructor is asked, between P4 and P3).
SHORT_TERM, LOCAL, LONG_TERM, INTERACT, GLOBAL = 10, 8, 6, 4, 2
PERSON_SEARCH = INTERACT + 1

UNTIL_VISIBLE = (Arg("until", OBJ, S.VISIBLE.value),)
SCAN_FOR_IT = Op("scan1", UNTIL_VISIBLE)
EXPLORE_FOR_IT = Op("explore1", UNTIL_VISIBLE)
HELP = Op(ASK_HELP, (Arg("arg1", OBJ),))
RECALL_WHERE = Op("recall1", (Arg("arg1", OBJ),))
PEEK = "!peek"
LOOK_AGAIN = Op(PEEK, (Arg("arg1", OBJ), Arg("arg2", "?r", "in")))
LOOK_AGAIN_ON = Op(PEEK, (Arg("arg1", OBJ), Arg("arg2", "?r", "on")))


def _once(op: Op) -> tuple[tuple[Fact, ...], ...]:
    return ((executed_fact(op),),)


def _strategy(op: Op, priority: int, *facts: Fact,
              negated: tuple[tuple[Fact, ...], ...] = ()) -> Strategy:
    return Strategy(op, Condition((ARG, *facts), negated), priority)


STRATEGIES = (
    _strategy(Op("go-to-location1", (Arg("arg2", "?l", "to"),)), SHORT_TERM,
              fact("in", OBJ, "?l"), fact("location", "?l"),
              negated=((fact("current", "?l"),),)),
    _strategy(Op("find1", (Arg("arg1", "?s"),)), SHORT_TERM,
              fact("on", OBJ, "?s"), fact(S.NOT_CONFIRMED.value, "?s")),
    _strategy(Op("find1", (Arg("arg1", "?r"),)), SHORT_TERM,
              fact("in", OBJ, "?r"), fact("receptacle", "?r"), fact(S.NOT_CONFIRMED.value, "?r")),
    _strategy(Op("open1", (Arg("arg1", "?r"),)), SHORT_TERM,
              fact("in", OBJ, "?r"), fact("receptacle", "?r"), fact(S.CLOSED.value, "?r"),
              fact(S.CONFIRMED.value, "?r")),
    # go and look into the receptacle, or at the surface, it is said to be in or on
    _strategy(Op("approach1", (Arg("arg1", "?r"),)), SHORT_TERM,
              fact("in", OBJ, "?r"), fact("receptacle", "?r"), fact(S.CONFIRMED.value, "?r"),
              fact(S.NOT_REACHABLE.value, "?r"), negated=((fact(S.CLOSED.value, "?r"),),)),
    _strategy(Op("approach1", (Arg("arg1", "?s"),)), SHORT_TERM,
              fact("on", OBJ, "?s"), fact(S.CONFIRMED.value, "?s"),
              fact(S.NOT_REACHABLE.value, "?s")),
    # standing at it and still not seeing the thing: look from another side, once
    _strategy(LOOK_AGAIN, SHORT_TERM - 1, fact("in", OBJ, "?r"), fact("receptacle", "?r"),
              fact(S.REACHABLE.value, "?r"),
              negated=((fact(S.CLOSED.value, "?r"),), *_once(LOOK_AGAIN))),
    _strategy(LOOK_AGAIN_ON, SHORT_TERM - 1, fact("on", OBJ, "?r"),
              fact(S.REACHABLE.value, "?r"), negated=_once(LOOK_AGAIN_ON)),
    _strategy(SCAN_FOR_IT, LOCAL, negated=_once(SCAN_FOR_IT)),
    _strategy(RECALL_WHERE, LONG_TERM,
              negated=(*_once(RECALL_WHERE), (fact("in", OBJ, "?l"), fact("location", "?l")))),
    # a person moves about: not where last seen, nor in their office, they are looked for
    # around the building before the instructor is asked (ch. 10.3: the CO moved to the
    # messhall, found with no help)
    _strategy(EXPLORE_FOR_IT, PERSON_SEARCH, fact("person", OBJ), negated=_once(EXPLORE_FOR_IT)),
    _strategy(HELP, INTERACT, negated=_once(HELP)),
    _strategy(EXPLORE_FOR_IT, GLOBAL, negated=_once(EXPLORE_FOR_IT)),
)

#: Once the robot is somewhere else, these strategies may be tried again.
RETRY_ELSEWHERE = frozenset({"scan1", ASK_HELP, PEEK})


def _peek_motor(op: Op, ctx: MotorContext) -> MotorCall | str:
    """Go round the receptacle (or surface) the thing is said to be in (on), to where one can
    see into it: the stand-off of the thing, placed at the receptacle."""
    thing, holder = op.args[0].value, op.args[1].value
    target, where = ctx.anchor(thing), ctx.box(holder)
    if target is None or where is None:
        return "it has not been seen"
    return MotorCall(MotorCommand.MOVE_TO, target=target, box=where)


#: Looking for something where it is said to be, from wherever it can be seen: a primitive of
#: find's (not a task to command).
PEEK_TASK = InnateTask(
    "peek", Family.PERCEPTION,
    (Variant(Op("peek1", (Arg("arg1", OBJ), Arg("arg2", "?r", "?rel"))), ()),),
    (GoalSpec(executes_motor=True),), motor=MotorCommand.MOVE_TO, modelled=False,
    motor_mapping=_peek_motor)

_MISSING = (fact(S.NOT_CONFIRMED.value, OBJ),)

#: Finding something believed to be in another room takes the robot there.
_THERE = Condition((fact("in", OBJ, "?l"), fact("location", "?l")),
                   ((fact("current", "?l"),),))
_GOES_THERE = (
    Effect(add=(fact("current", "?l"),), when=_THERE),
    Effect(delete=(fact("current", "?x"),),
           when=Condition((fact("current", "?x"), fact("in", OBJ, "?l"), fact("location", "?l")),
                          distinct=(("?x", "?l"),))),
    # what it leaves behind is no longer confirmed (confirmed: seen in the current room):
    # when it is known to be in another room, or it is a person not known to be here
    Effect(add=(fact(S.NOT_CONFIRMED.value, "?y"),), delete=(fact(S.CONFIRMED.value, "?y"),),
           when=Condition((fact(S.CONFIRMED.value, "?y"), fact("object", "?y"),
                           fact("in", OBJ, "?l"), fact("location", "?l")),
                          ((fact(S.GRABBED.value, "?y"),), (fact("current", "?l"),)),
                          distinct=(("?y", OBJ),))),
    Effect(add=(fact(S.NOT_CONFIRMED.value, "?y"),), delete=(fact(S.CONFIRMED.value, "?y"),),
           when=Condition((fact("person", OBJ), fact(S.CONFIRMED.value, "?y"),
                           fact("object", "?y")),
                          ((fact(S.GRABBED.value, "?y"),),
                           (fact("in", OBJ, "?h"), fact("current", "?h"))),
                          distinct=(("?y", OBJ),))),
)

#: Nothing described by what someone thinks of it ("the desired drink") can be found by
#: looking: it is known by remembering.
_NOT_MENTAL = ((fact(IMAGINED, OBJ),),)

FIND = InnateTask(
    "find", Family.PERCEPTION,
    (Variant(Op("find1", (Arg("arg1", OBJ),)), (*_MISSING, fact("object", OBJ)),
             normal_negated=_NOT_MENTAL),
     Variant(Op("find1", (Arg("arg1", OBJ),)), (*_MISSING, fact("person", OBJ)),
             normal_negated=_NOT_MENTAL)),
    (GoalSpec((fact(S.CONFIRMED.value, OBJ),)),),
    (becomes(S.CONFIRMED.value, OBJ), becomes(S.VISIBLE.value, OBJ), *_GOES_THERE),
    strategies=STRATEGIES,
)

TASKS = (FIND, PEEK_TASK)
