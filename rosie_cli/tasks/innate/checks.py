"""What the arguments of an innate task must be before it starts (bad input is answered, not
planned around): one gives to, asks, or talks to a person; one asks about, waits for or looks
for a thing known as more than a description ("the relieving officer" before anyone is
remembered as one); one drives, turns, orients or waits by a direction or an amount it can
do, never by a thing ("Turn the fork."), and by a number in a sane range; one presses a
button, locks or unlocks a thing with a lock, and pours from a container into a container
or the sink ("Pour the table into the cup." is answered).

The amounts are checked twice: when the command is interpreted (the instructor is told the
range, nothing changed) and before the task starts (a step of a learned task)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import FOR, IMAGINED
from rosie_cli.tasks.innate.mental import seconds
from rosie_cli.tasks.innate.steering import CARDINAL_YAW, TURN_DEGREES
from rosie_cli.world.types import Failure

PERSON = "person"


@dataclass(frozen=True)
class ArgCheck:
    role: str
    failure: Failure
    #: a word the argument must have
    needs: str | None = None
    #: a word it may have instead (poured into a container, or into the sink: a drain)
    instead: str | None = None
    #: whether it must be more than a description (not imagined)
    known: bool = False


_TO_A_PERSON = ArgCheck("arg2", Failure.NOT_A_PERSON, needs=PERSON)
_KNOWN = ArgCheck("arg1", Failure.ONLY_DESCRIBED, known=True)

CHECKS: dict[str, tuple[ArgCheck, ...]] = {
    "give1": (_TO_A_PERSON, _KNOWN),
    "ask1": (_TO_A_PERSON, _KNOWN),
    "say1": (_TO_A_PERSON,),
    "describe1": (_TO_A_PERSON,),
    "wait1": (ArgCheck("until", Failure.ONLY_DESCRIBED, known=True),),
    "find1": (_KNOWN,),
    "press1": (ArgCheck("arg1", Failure.NOT_PRESSABLE, needs="pressable"),),
    "lock1": (ArgCheck("arg1", Failure.NOT_LOCKABLE, needs="lockable"),),
    "unlock1": (ArgCheck("arg1", Failure.NOT_LOCKABLE, needs="lockable"),),
    "pour1": (ArgCheck("arg1", Failure.NOT_FILLABLE, needs="fillable"),
              ArgCheck("arg2", Failure.NOT_FILLABLE, needs="fillable", instead="drain")),
}


class Amount(Enum):
    """What the constant argument of a steering or waiting task is: the value says it (the
    largest amount, its unit); the agent's words for each are in interaction/templates.py."""

    DISTANCE = (100.0, "meters")  # drive forward or backward
    TURN = (360.0, "degrees")  # left, right, around, and by how much
    HEADING = (0.0, "")  # north, south, east, west
    DURATION = (3600.0, "seconds")  # wait for

    @property
    def limit(self) -> float:
        return self.value[0]


#: The task whose first argument is an amount (a constant, never an entity).
AMOUNTS: dict[str, Amount] = {
    "drive1": Amount.DISTANCE, "turn1": Amount.TURN, "orient1": Amount.HEADING,
    "wait1": Amount.DURATION,
}
_UNITS = {Amount.DISTANCE: ("meter", "meters"), Amount.TURN: ("degree", "degrees"),
          Amount.DURATION: ("second", "seconds", "minute", "minutes")}


def unfit_amount(op: Op) -> Amount | None:
    """The amount ``op``'s first argument should be and is not (a thing, a word of another
    amount, a unit of another, a number out of range or not finite), or None if it fits."""
    duration = op.arg(FOR)
    if duration is not None and not _fits(Amount.DURATION, duration.value.split()):
        return Amount.DURATION
    amount = AMOUNTS.get(op.task)
    arg = op.arg("arg1")
    if amount is None or arg is None:
        return None
    return None if _fits(amount, arg.value.split()) else amount


def _fits(amount: Amount, words: list[str]) -> bool:
    if amount is Amount.HEADING:
        return len(words) == 1 and words[0] in CARDINAL_YAW
    if amount is Amount.TURN and words and words[0] in TURN_DEGREES:
        words = words[1:]
        if not words:
            return True
    if len(words) != 2 or words[1] not in _UNITS[amount]:
        return False
    try:
        number = float(words[0])
    except ValueError:
        return False
    size = seconds(" ".join(words)) if amount is Amount.DURATION else abs(number)
    return math.isfinite(number) and 0.0 <= size <= amount.limit


def failed_check(op: Op, state: State) -> Failure | None:
    """Why ``op`` cannot start with these arguments, or None if it can."""
    if unfit_amount(op) is not None:
        return Failure.UNFIT_AMOUNT
    for check in CHECKS.get(op.task, ()):
        arg = op.arg(check.role)
        if arg is None:
            continue
        if check.needs is not None and Fact(check.needs, (arg.value,)) not in state and \
                (check.instead is None or Fact(check.instead, (arg.value,)) not in state):
            return check.failure
        if check.known and Fact(IMAGINED, (arg.value,)) in state:
            return check.failure
    return None
