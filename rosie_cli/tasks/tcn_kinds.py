"""The vocabulary of task concept networks (tasks/tcn.py): the kinds of their nodes, how a
goal's predicates are to hold, argument slots, and the names of special nodes and terms."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

#: The quantified term of an AVOID goal ("no objects are on the table": ``on(?any, $1)``
#: and ``object(?any)``): any entity. A variable to the matcher, and one that no variablizer
#: ever names, so a learned rule that tests the goal keeps it apart from the things it binds.
#: node attribute of a join node: the decision point whose branches merge there (9.4.3)
JOIN_OF = "join_of"
ANY = "?any"

#: A subtask condition fact named ``not <name>`` must not hold ("if there is a preferred drink":
#: one that is more than a description, ``not imagined``).
NEGATED = "not "


class NodeKind(StrEnum):
    TASK = "task"
    SLOT = "slot"
    START = "start"
    GOAL = "goal"
    TERMINAL = "terminal"
    SUBTASK = "subtask"


class GoalMode(StrEnum):
    """How a goal node's predicates are to hold (ch. 8.1). Stored on the node as ``mode``
    unless it is the default, ACHIEVE."""

    #: satisfied when every predicate holds; then the next goal
    ACHIEVE = "achieve"
    #: "always" (8.1.2): kept; while it holds the agent waits, and acts when it stops
    #: holding; the task ends on "You are done.", an until clause or a duration
    MAINTAIN = "maintain"
    #: "no objects are on the table" (8.1.3): satisfied when none of its predicates hold
    AVOID = "avoid"


class SlotType(StrEnum):
    OBJECT = "object"
    RELATION = "relation"


START, TERMINAL, TASK = "start", "terminal", "task"


def is_slot(term: str) -> bool:
    return term.startswith("$")


@dataclass(frozen=True)
class Slot:
    id: str
    slot_type: SlotType
    role: str | None
    default: tuple[str, ...] = ()

    @property
    def implicit(self) -> bool:
        return self.role is None
