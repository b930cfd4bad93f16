"""Innate locking tasks (the guard demonstration, ch. 10.2.5: "Lock the vehicle."): lock and
unlock a thing with a lock. The thing must be lockable and confirmed; unlike turn-on and
turn-off, not in the other state: "Lock the vehicle." when it is locked is done at once (its
goal holds), so a step of a learned task that locks it does not unlock it first to lock it
again (ch. 10.3: the vehicle is locked in one round, unlocked in another). The motor command
needs it visible and within reach, so inside the task the agent plans (approach, view) to meet
that. The agent knows whether a thing
is locked only by perception (its ``locked`` or ``not-locked`` state).
"""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, fact
from rosie_cli.memory.ontology import Affordance
from rosie_cli.memory.schema import Arg, Op, becomes
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.world.types import MotorCommand

OBJ = "?o"
LOCKABLE = Affordance.LOCKABLE.value
SEEN_REACHABLE_O = (fact(S.VISIBLE.value, OBJ), fact(S.REACHABLE.value, OBJ))


def _locking(word: str, after: str, command: MotorCommand) -> InnateTask:
    pre: tuple[Fact, ...] = (fact(LOCKABLE, OBJ), fact(S.CONFIRMED.value, OBJ))
    return InnateTask(
        word, Family.MANIPULATION,
        (Variant(Op(f"{word}1", (Arg("arg1", OBJ),)), pre, SEEN_REACHABLE_O,
                 pre + SEEN_REACHABLE_O),),
        (GoalSpec((fact(after, OBJ),)),),
        (becomes(after, OBJ),),
        command,
    )


LOCK = _locking("lock", S.LOCKED.value, MotorCommand.LOCK)
UNLOCK = _locking("unlock", S.NOT_LOCKED.value, MotorCommand.UNLOCK)

TASKS = (LOCK, UNLOCK)
