"""Start clauses (ch. 9.3, Table 9.2): "After thirty seconds, ...", "At 8:15, ...", "When the
fridge is open, ...". The task begins with a wait: of so long, until that time of day on the
robot's clock, or until the condition is seen (the wait task, looking at what it names)."""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError
from rosie_cli.grammar.messages import Command, StartKind
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.tasks.innate.checks import Amount
from rosie_cli.tasks.innate.mental import seconds
from rosie_cli.tasks.stack import BEGIN_WHEN_TASK

DAY_S = 24 * 3600.0
#: the primitive that waits; a start clause's condition (the executor waits for it to be seen)
WAIT_PRIMITIVE, BEGIN_WHEN = "!wait", BEGIN_WHEN_TASK
EXAMPLES = ("After thirty seconds, scan.", "At 8:15, scan.",
            "When the fridge is open, close the fridge.")


def begin_op(g: Grounder, command: Command, bound: Bound,
             time_of_day_s: float) -> Callable[[Bound], Op] | None:
    """What the task does before it begins, once its referents are made (``bound``); None
    when it has no start clause. Refuses a delay out of range or a condition about nothing."""
    start = command.start
    if start is None:
        return None
    if start.kind is StartKind.AFTER:
        assert start.delay is not None
        delay = seconds(str(start.delay)) if start.delay.unit.startswith(("second", "minute")) \
            else -1.0
        if not 0.0 <= delay <= Amount.DURATION.limit:
            raise DialogueError(f"I can start after up to {Amount.DURATION.limit / 60:g} minutes"
                                f" (seconds or minutes), not after {start.delay}.",
                                text=command.text, examples=EXAMPLES)
        return lambda made: _wait(delay)
    if start.kind is StartKind.AT:
        assert start.clock is not None
        hours, minutes = (int(p) for p in start.clock.split(":"))
        delay = (hours * 3600.0 + minutes * 60.0 - time_of_day_s) % DAY_S
        return lambda made: _wait(delay)
    assert start.condition is not None
    condition = start.condition
    if condition.always or condition.subject.head == "nothing":
        raise DialogueError("Start when what is so? Name something I can see.",
                            text=command.text, examples=EXAMPLES)
    index = bound.add(g.resolve(condition.subject))
    return lambda made: Op(BEGIN_WHEN, (Arg("until", made.handles[index], condition.name),))


def _wait(delay: float) -> Op:
    return Op(WAIT_PRIMITIVE, (Arg("arg1", f"{delay:g} seconds"),))
