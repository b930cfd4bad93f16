"""Start clauses (ch. 9.3, Table 9.2): "After thirty seconds, ...", "At 8:15, ...", "When the
fridge is open, ...". The clause becomes arguments of the task's operator
(tasks/execution/begin.py says what the task does with them before it begins), so it works
with any task, innate or learned, as a command or as a step of a task being taught."""

from __future__ import annotations

from rosie_cli.errors import DialogueError
from rosie_cli.grammar.messages import Command, StartKind
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import AFTER, AT, ONCE, START_ROLES, TIMES
from rosie_cli.tasks.innate.checks import Amount
from rosie_cli.tasks.innate.mental import seconds

EXAMPLES = ("After thirty seconds, scan.", "At 8:15, scan.",
            "When the fridge is open, close the fridge.")


def with_start(g: Grounder, command: Command, op: Op, bound: Bound) -> Op:
    """``op`` with the command's start clause and repetition as arguments (a referent added
    to ``bound``).
    Refuses a delay out of range or a condition about nothing."""
    if command.times > 1 and op.arg(TIMES) is None:  # "... three times" (ch. 9.5.1)
        op = Op(op.task, (*op.args, Arg(TIMES, str(command.times))))
    start = command.start
    if start is None or any(a.role in START_ROLES for a in op.args):
        return op
    if start.kind is StartKind.AFTER:
        assert start.delay is not None
        delay = seconds(str(start.delay)) if start.delay.unit.startswith(("second", "minute")) \
            else -1.0
        if not 0.0 <= delay <= Amount.DURATION.limit:
            raise DialogueError(f"I can start after up to {Amount.DURATION.limit / 60:g} minutes"
                                f" (seconds or minutes), not after {start.delay}.",
                                text=command.text, examples=EXAMPLES)
        return Op(op.task, (*op.args, Arg(AFTER, f"{delay:g} seconds")))
    if start.kind is StartKind.AT:
        assert start.clock is not None
        return Op(op.task, (*op.args, Arg(AT, start.clock)))
    assert start.condition is not None
    condition = start.condition
    if condition.always or condition.subject.head == "nothing":
        raise DialogueError("Start when what is so? Name something I can see.",
                            text=command.text, examples=EXAMPLES)
    index = bound.add(g.resolve(condition.subject))
    return Op(op.task, (*op.args, Arg(ONCE, f"#{index}", condition.name)))
