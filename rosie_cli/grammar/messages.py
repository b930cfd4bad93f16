"""Messages: the meaning of one instructor sentence, as frozen data.

The transformer builds these from a parse; nothing here knows the world. Referring
expressions stay unresolved (:class:`NounPhrase`); the interaction layer resolves them.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.grammar.asking import DropStep, Forget, GoalCorrection, Question, Undo
from rosie_cli.grammar.phrases import (
    ANY_OBJECT,
    CONTAINS,
    CURRENT,
    EXISTS,
    NOTHING,
    ClockTime,
    Command,
    Determiner,
    GoalPredicate,
    Measure,
    NounPhrase,
    RelationPhrase,
    Start,
    StartKind,
)

#: re-exported: the phrases, and the questions and corrections (asking.py)
__all__ = [
    "DropStep",
    "Forget",
    "GoalCorrection",
    "Question",
    "Undo",
    "ANY_OBJECT",
    "CONTAINS",
    "CURRENT",
    "ClockTime",
    "Command",
    "Determiner",
    "EXISTS",
    "GoalPredicate",
    "Measure",
    "NOTHING",
    "NounPhrase",
    "RelationPhrase",
    "Start",
    "StartKind",
]


@dataclass(frozen=True)
class GoalDescription:
    """``The [only] goal is that ...``: a conjunction of predicates."""

    predicates: tuple[GoalPredicate, ...]
    only: bool = False
    text: str = ""

    @property
    def maintain(self) -> bool:
        """A maintenance goal: one of its clauses says "always"."""
        return any(p.always for p in self.predicates)


@dataclass(frozen=True)
class Conditional:
    """``If <condition> then <command>``: a subtask to do when the condition holds (ch. 8)."""

    condition: GoalPredicate
    command: Command
    text: str = ""
    #: more conditions, all to hold ("If the fridge is closed and the cup is on the table")
    also: tuple[GoalPredicate, ...] = ()
    #: "then first ...": at a decision point, a permanent split, not a branch that rejoins
    first: bool = False

    @property
    def conditions(self) -> tuple[GoalPredicate, ...]:
        return (self.condition, *self.also)


@dataclass(frozen=True)
class ConditionalGoal:
    """``If <conditions>, then the [only] goal is that ...``: a goal of the task for when the
    conditions hold, a branch of its goal graph (ch. 9.4.3)."""

    conditions: tuple[GoalPredicate, ...]
    goal: GoalDescription
    text: str = ""


@dataclass(frozen=True)
class ConditionalEnd:
    """``If a sentry is present, then finish the task.``: the task ends there when the
    conditions hold (ch. 9.4.3)."""

    conditions: tuple[GoalPredicate, ...]
    text: str = ""


@dataclass(frozen=True)
class BlockStart:
    """``If <conditions>, then do the following tasks.``: the steps that follow, until ``End of
    if.``, are one branch of the goal graph that rejoins (beyond the dissertation, 9.7, Fig.
    9.12). With no conditions (``Otherwise.``, ``Otherwise, do the following tasks.``, only
    after an ``Otherwise``), the else branch of the block being taught."""

    conditions: tuple[GoalPredicate, ...] = ()
    text: str = ""


@dataclass(frozen=True)
class BlockEnd:
    """``End of if.`` (``That is the end of the if.``, ``End the branch.``): the innermost
    block being taught is closed; its branches merge."""

    text: str = ""


@dataclass(frozen=True)
class Otherwise:
    """``Otherwise, <step | conditional | goal | done | block>``: the else branch of the last
    conditional taught at this decision point (9.7), or of the block being taught."""

    then: (Command | Conditional | ConditionalGoal | ConditionalEnd | GoalDescription | Done
           | BlockStart)
    text: str = ""


@dataclass(frozen=True)
class Answer:
    """An answer to a question the agent asked someone (Table B.4): a quoted sentence or a
    noun phrase (``A water.``, ``Officer Mercer.``); yes and no are :class:`YesNo`."""

    quote: str | None = None
    np: NounPhrase | None = None
    text: str = ""


@dataclass(frozen=True)
class Placement:
    """``On.``, ``Into the box.``: which relation is meant, the answer to "Should I put it on
    or in the stove?"; ``target`` when the answer names the destination again."""

    relation: str
    target: NounPhrase | None = None
    text: str = ""


@dataclass(frozen=True)
class NewVerb:
    """A command whose verb is a word no lexicon entry knows, and not a typo of one
    ("Guide Alice."): the agent may learn it as the verb of a new task."""

    word: str
    start: int
    end: int
    text: str = ""


@dataclass(frozen=True)
class Statement:
    """A fact told to the agent: "The stapler is in the copy room." """

    predicate: GoalPredicate
    text: str = ""


@dataclass(frozen=True)
class Unknown:
    """``Unknown.``: the instructor does not know either."""

    text: str = ""


@dataclass(frozen=True)
class Done:
    """``You are done.``"""

    text: str = ""


@dataclass(frozen=True)
class YesNo:
    """``Yes.`` / ``No.``"""

    value: bool
    text: str = ""


@dataclass(frozen=True)
class Opportunistic:
    """``Whenever <conditions>, <command>``: a task to do at any decision point of any task
    when the conditions hold, interrupting it (ch. 9.4.4)."""

    conditions: tuple[GoalPredicate, ...]
    command: Command
    text: str = ""


@dataclass(frozen=True)
class ListStart:
    """``Complete the following tasks.``: the tasks that follow, until the end of the list, are
    one goal, done in any order (ch. 8.2.1). With conditions (``If you are in the motorpool,
    then complete the following tasks.``, ch. 10.2.5): a to-do list on a branch."""

    conditions: tuple[GoalPredicate, ...] = ()
    text: str = ""


@dataclass(frozen=True)
class ListEnd:
    """``End of list.``"""

    text: str = ""


class Control(StrEnum):
    INTERRUPT = "interrupt"
    CONTINUE = "continue"


@dataclass(frozen=True)
class TaskControl:
    """``Interrupt check.`` / ``Continue check.``: stop at the task's next decision point and
    ask for steps to insert there, or choose the next goal from the graph again (ch. 9.4.5)."""

    control: Control
    verb: str
    text: str = ""


class RepeatKind(StrEnum):
    """How a repeat block ends (ch. 9.5): after so many times, when its clause comes to hold,
    or as soon as its clause stops holding."""

    COUNT = "count"
    UNTIL = "until"
    WHILE = "while"
    #: once for each thing a description fits when the loop begins (``each``)
    EACH = "each"


@dataclass(frozen=True)
class RepeatStart:
    """``Repeat the following tasks three times.`` (``until ...``, ``while ...``): the steps
    that follow, until ``Repeat.``, are a loop of the task being taught (ch. 9.5.1-9.5.2).
    "The table is clear" is read as "no objects are on the table"."""

    kind: RepeatKind
    count: int = 0
    conditions: tuple[GoalPredicate, ...] = ()
    text: str = ""
    #: the things a for-each block goes through ("Do the following tasks for each plate on
    #: the table."): a description, no one referent
    each: NounPhrase | None = None


@dataclass(frozen=True)
class RepeatEnd:
    """``Repeat.`` (``End the loop.``): the innermost loop being taught is closed."""

    text: str = ""


@dataclass(frozen=True)
class ForEach:
    """``For each plate on the table, move it into the sink.``: the command once for each
    thing the description fits when the loop starts; ``it`` is the current one (ch. 9.7)."""

    each: NounPhrase
    command: Command
    text: str = ""


Message = (Command | Conditional | GoalDescription | Statement | Done | YesNo | Unknown
           | Answer | Placement | NewVerb | ListStart | ListEnd | Opportunistic
           | ConditionalGoal | ConditionalEnd | Otherwise | TaskControl
           | RepeatStart | RepeatEnd | ForEach | BlockStart | BlockEnd | Forget | Undo | Question
           | GoalCorrection | DropStep)
