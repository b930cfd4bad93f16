"""What the arguments of an innate task must be before it starts (bad input is answered, not
planned around): one gives to, asks, or talks to a person; one asks about, waits for or looks
for a thing known as more than a description ("the relieving officer" before anyone is
remembered as one)."""

from __future__ import annotations

from dataclasses import dataclass

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import IMAGINED
from rosie_cli.world.types import Failure

PERSON = "person"


@dataclass(frozen=True)
class ArgCheck:
    role: str
    failure: Failure
    #: a word the argument must have
    needs: str | None = None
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
}


def failed_check(op: Op, state: State) -> Failure | None:
    """Why ``op`` cannot start with these arguments, or None if it can."""
    for check in CHECKS.get(op.task, ()):
        arg = op.arg(check.role)
        if arg is None:
            continue
        if check.needs is not None and Fact(check.needs, (arg.value,)) not in state:
            return check.failure
        if check.known and Fact(IMAGINED, (arg.value,)) in state:
            return check.failure
    return None
