"""Innate manipulation tasks (Table B.1): pick-up, put-down, open, close, turn-on, turn-off.

Proposal conditions are those of the 'normal' agent: the objects involved need only be
confirmed; the motor command that performs the task needs them visible and reachable, so inside
the task the agent plans (approach, view, open) to meet them. The 'strict' agent's proposals
also require visible and reachable (ch. 7.5).

What a person holds is theirs. The robot takes it only when told to: the motor command picks up
from a person's hands (they then no longer hold it), and an instructed ``Pick up the apple.``
plans up to it like any pick-up; but planning proposes picking up something a person holds
only when the task it plans for is about that very thing, i.e. the thing is that task's own
argument or its goal names it (``OWN_THING``: a pick-up variant with ``holding(?p, ?o)`` and
that context fact). The plain variant keeps ``not holding(?p, ?o)``, so a plan for another goal
(serving Bob) never takes Mary's drink from her, and a description that only fits her drink
(an imagined "desired drink") is not that thing. Taking it deletes ``holding(?p, ?o)`` in the
action model.
"""

from __future__ import annotations

from rosie_cli.memory.facts import SELF, Fact, fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.schema import Arg, Effect, Op, becomes
from rosie_cli.memory.vocabulary import ContextPredicate
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.world.types import MotorCommand

OBJ, REL, DEST = "?o", "?r", "?d"
HAND_FREE = fact(S.NOT_HOLDING_OBJECT.value, SELF)
SEEN_REACHABLE_O = (fact(S.VISIBLE.value, OBJ), fact(S.REACHABLE.value, OBJ))
SEEN_REACHABLE_D = (fact(S.VISIBLE.value, DEST), fact(S.REACHABLE.value, DEST))


def _one(task: str) -> Op:
    return Op(task, (Arg("arg1", OBJ),))


def _relations_of(entity: str) -> tuple[Effect, ...]:
    """Picking something up takes it off or out of what held it; it is with the robot now,
    not in a place."""
    return tuple(Effect(delete=(fact(rel, entity, "?y"),),
                        when=Condition((fact(rel, entity, "?y"),))) for rel in ("on", "in"))


#: Putting something down puts it in the room the robot is in.
_IN_THIS_ROOM = Effect(add=(fact("in", OBJ, "?here"),),
                       when=Condition((fact("current", "?here"),)))


PICK_UP_PRE = (fact("grabbable", OBJ), fact(S.NOT_GRABBED.value, OBJ), fact(S.CONFIRMED.value, OBJ),
               HAND_FREE)
HOLDER = "?p"
HELD = fact("holding", HOLDER, OBJ)
#: what someone else holds is theirs: planning does not take it from them on its own
NOT_HELD = ((HELD,),)
#: ... unless the task being planned for is about that very thing: it is the task's own
#: argument, or its goal names it (``Give the apple to Bob.`` while Mary holds the apple; a
#: taught task whose goal is that the apple is on the table). A plan for any other goal
#: (serving Bob a drink) never snatches Mary's.
OWN_THING = (
    (fact(ContextPredicate.ARG1.value, OBJ),),
    (fact(ContextPredicate.GOAL.value, "?g", OBJ),),
    (fact(ContextPredicate.GOAL.value, "?g", OBJ, "?y"),),
    (fact(ContextPredicate.GOAL.value, "?g", "?y", OBJ),),
)


def _pick_up_variant(*extra: Fact, negated: tuple[tuple[Fact, ...], ...] = ()) -> Variant:
    pre = PICK_UP_PRE + extra
    return Variant(_one("pick-up1"), pre, SEEN_REACHABLE_O, PICK_UP_PRE + SEEN_REACHABLE_O,
                   normal_negated=negated)


#: Taking back from someone: it is no longer theirs.
_NOT_THEIRS = Effect(delete=(HELD,), when=Condition((HELD,)))
PICK_UP = InnateTask(
    "pick-up", Family.MANIPULATION,
    (_pick_up_variant(negated=NOT_HELD),
     *(_pick_up_variant(HELD, *own) for own in OWN_THING)),
    (GoalSpec((fact(S.GRABBED.value, OBJ),)),),
    (becomes(S.GRABBED.value, OBJ), becomes(S.HOLDING_OBJECT.value, SELF), *_relations_of(OBJ),
     _NOT_THEIRS),
    MotorCommand.PICK_UP,
)

def _put_variant(relation: str, *destination: str) -> Variant:
    pre = (fact(S.GRABBED.value, OBJ), *(fact(w, DEST) for w in destination),
           fact(S.CONFIRMED.value, DEST))
    return Variant(Op("put-down1", (Arg("arg1", OBJ), Arg("arg2", DEST, relation))), pre,
                   SEEN_REACHABLE_D, pre + SEEN_REACHABLE_D)


PUT_DOWN = InnateTask(
    "put-down", Family.MANIPULATION,
    (
        _put_variant("on", "surface"),
        _put_variant("in", "receptacle", S.OPEN.value),
        _put_variant("in", "receptacle", "always-open"),
        Variant(_one("put-down1"), (fact(S.GRABBED.value, OBJ),), (),
                (fact(S.GRABBED.value, OBJ),)),
    ),
    (
        GoalSpec((fact(REL, OBJ, DEST),), Condition((fact("^arg2", REL, DEST),))),
        GoalSpec((fact(S.NOT_GRABBED.value, OBJ),), Condition((), ((fact("^arg2", REL, DEST),),))),
    ),
    (becomes(S.NOT_GRABBED.value, OBJ), becomes(S.NOT_HOLDING_OBJECT.value, SELF),
     Effect(add=(fact(REL, OBJ, DEST),)), _IN_THIS_ROOM),
    MotorCommand.PUT_DOWN,
)


def _state_change(word: str, before: str, after: str, affordance: str,
                  command: MotorCommand, hand_free: bool, *extra: Effect) -> InnateTask:
    hand: tuple[Fact, ...] = (HAND_FREE,) if hand_free else ()
    pre = (fact(affordance, OBJ), fact(before, OBJ), fact(S.CONFIRMED.value, OBJ), *hand)
    # A thing not seen yet ("Turn on the alarm." behind the robot) has no state in mind: its
    # finding is planned as making it confirmed, and its state is only seen once found. Within
    # the task, then, the command may be planned on a thing confirmed in an imagined state
    # whose state is not known (neither before nor after); perception gives the state before
    # the command runs. Not proposed as a task on its own.
    unknown = (fact(affordance, OBJ), fact(S.CONFIRMED.value, OBJ), *hand)
    return InnateTask(
        word, Family.MANIPULATION,
        (Variant(_one(f"{word}1"), pre, SEEN_REACHABLE_O, pre + SEEN_REACHABLE_O),
         Variant(_one(f"{word}1"), unknown, (), unknown + SEEN_REACHABLE_O,
                 motor_negated=((fact(before, OBJ),), (fact(after, OBJ),)), proposed=False)),
        (GoalSpec((fact(after, OBJ),)),),
        (becomes(after, OBJ), *extra),
        command,
    )


_INSIDE = Condition((fact("in", "?x", OBJ),))
OPEN = _state_change(
    "open", S.CLOSED.value, S.OPEN.value, "openable", MotorCommand.OPEN, True,
    Effect(add=(fact(S.VISIBLE.value, "?x"),), delete=(fact(S.NOT_VISIBLE.value, "?x"),),
           when=_INSIDE),
)
CLOSE = _state_change(
    "close", S.OPEN.value, S.CLOSED.value, "openable", MotorCommand.CLOSE, True,
    Effect(add=(fact(S.NOT_VISIBLE.value, "?x"),), delete=(fact(S.VISIBLE.value, "?x"),),
           when=_INSIDE),
)
TURN_ON = _state_change("turn-on", S.NOT_ACTIVATED.value, S.ACTIVATED.value, "activatable",
                        MotorCommand.TURN_ON, False)
TURN_OFF = _state_change("turn-off", S.ACTIVATED.value, S.NOT_ACTIVATED.value, "activatable",
                         MotorCommand.TURN_OFF, False)

PERSON = "?p"
SEEN_REACHABLE_P = (fact(S.VISIBLE.value, PERSON), fact(S.REACHABLE.value, PERSON))
GIVE_PRE = (fact(S.GRABBED.value, OBJ), fact("person", PERSON), fact(S.CONFIRMED.value, PERSON))
GIVE = InnateTask(
    "give", Family.MANIPULATION,
    (Variant(Op("give1", (Arg("arg1", OBJ), Arg("arg2", PERSON, "to"))), GIVE_PRE,
             SEEN_REACHABLE_P, GIVE_PRE + SEEN_REACHABLE_P),),
    (GoalSpec((fact("holding", PERSON, OBJ),)),),
    (becomes(S.NOT_GRABBED.value, OBJ), becomes(S.NOT_HOLDING_OBJECT.value, SELF),
     Effect(add=(fact("holding", PERSON, OBJ),))),
    MotorCommand.GIVE,
)

TASKS = (PICK_UP, PUT_DOWN, OPEN, CLOSE, TURN_ON, TURN_OFF, GIVE)
