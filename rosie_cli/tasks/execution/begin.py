"""What a task does before it begins: its start clause (ch. 9.3, Table 9.2), carried as
arguments of its operator (``after``, ``at``, ``once``) like any other, so a step of a learned
task keeps it: a wait of so long, until that time of day on the robot's clock, or until the
condition is seen to hold (``BEGIN_WHEN_TASK``, which the executor waits on, looking)."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import AFTER, AT, EVENT, ONCE, TIMES
from rosie_cli.memory.working import WorkingMemory
from rosie_cli.tasks.execution.stack import BEGIN_WHEN_TASK
from rosie_cli.tasks.innate.mental import seconds

DAY_S = 24 * 3600.0
#: the primitive that waits
WAIT_PRIMITIVE = "!wait"


def begin_of(op: Op, time_of_day_s: float) -> Op | None:
    """The wait before ``op`` begins, ``time_of_day_s`` being the time now; None when it has no
    start clause."""
    after, at, when = op.arg(AFTER), op.arg(AT), op.arg(ONCE)
    if after is not None:
        return wait(seconds(after.value))
    if at is not None:
        hours, minutes = (int(p) for p in at.value.split(":"))
        return wait((hours * 3600.0 + minutes * 60.0 - time_of_day_s) % DAY_S)
    if when is not None:
        return Op(BEGIN_WHEN_TASK, (Arg("until", when.value, when.relation),))
    return None


def wait(delay: float) -> Op:
    return Op(WAIT_PRIMITIVE, (Arg("arg1", f"{delay:g} seconds"),))


def not_yet(memory: WorkingMemory, op: Op) -> None:
    """A task that waits for an event ("until the meeting is over", "when dinner is finished")
    means it has not happened yet: what was told of an earlier one no longer holds."""
    for role in ("until", ONCE):
        arg = op.arg(role)
        if arg is not None and arg.value in memory and memory.has(EVENT, arg.value):
            memory.remove_fact(Fact(arg.relation, (arg.value,)))


def repetitions(op: Op) -> int:
    """How many times the whole task is to be done ("... three times")."""
    times = op.arg(TIMES)
    return int(times.value) if times is not None and times.value.isdigit() else 1
