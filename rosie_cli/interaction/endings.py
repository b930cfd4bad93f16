"""End clauses of a command (ch. 9.3, Table 9.2) as task arguments: "until the mug is visible",
"until the green mug contains water" (a relation: its second argument too), "until 15:45" (a
time of day on the robot's clock), "for three minutes". The executor ends any task by them
(tasks/ends.py), and a step taught with one keeps it like any other argument."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rosie_cli.errors import DialogueError
from rosie_cli.grammar.messages import NOTHING, Command
from rosie_cli.memory.schema import Arg
from rosie_cli.memory.vocabulary import FOR
from rosie_cli.tasks.ends import UNTIL, UNTIL_OBJECT, UNTIL_TIME

if TYPE_CHECKING:
    from rosie_cli.interaction.grounding import Bound, Grounder

EXAMPLES = ("Scan until the mug is visible.", "Follow Bob until 15:45.",
            "Press the button until the mug contains water.")


def end_args(g: Grounder, command: Command, bound: Bound) -> list[Arg]:
    """The end-clause arguments of ``command`` (referents as placeholders of ``bound``)."""
    args: list[Arg] = []
    until = command.until
    if until is not None:
        if until.subject.head == NOTHING:
            raise DialogueError("I can't go on until I see nothing: say what to look for.",
                                text=command.text,
                                examples=("Scan until you see the mug.",
                                          "Explore until the stapler is visible."))
        if until.always:
            raise DialogueError('"Always" says what to keep, not when to stop.',
                                text=command.text,
                                examples=("Monitor the door until the meeting is over.",))
        predicate = g.predicate(until, bound)
        args.append(Arg(UNTIL, predicate.args[0], predicate.name))
        args.extend(Arg(UNTIL_OBJECT, other) for other in predicate.args[1:])
    if command.end_clock is not None:
        args.append(Arg(UNTIL_TIME, command.end_clock))
    if command.duration is not None:  # how long the task goes on (simulated time)
        args.append(Arg(FOR, str(command.duration)))
    return args
