"""Questions to the agent and corrections of what it learned, as frozen data (the
explanations and recoveries the dissertation leaves out of its scope, ch. 4 D7-D9, 11.1).

"What is the goal of store?", "Why did you open the fridge?", "Where is the fork?" ask; they
change nothing. "Forget store.", "Undo.", "The goal of store is not that ...", "Replace the
goal of store with ...", "Do not close the fridge." correct what was learned.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.grammar.phrases import Command, GoalPredicate, NounPhrase


class Asked(StrEnum):
    """What a question asks about."""

    #: "What is the goal of store?": the goal graph of a task, in words
    GOAL = "goal"
    #: "What are the steps of inspect?": the same, its steps first
    STEPS = "steps"
    #: "How do you store a soda?": the goal graph for these arguments
    HOW = "how"
    #: "Why did you open the fridge?": the decision that chose a task done
    WHY = "why"
    #: "Why are you going to the kitchen?": a task on the stack and the ones it serves
    WHY_NOW = "why-now"
    #: "What are you doing?": the task stack
    DOING = "doing"
    #: "What do you know about Mary?": what is believed and remembered of a thing
    ABOUT = "about"
    #: "Where is the fork?": where a thing is believed to be, and when it was last seen
    WHERE = "where"


@dataclass(frozen=True)
class Question:
    """A question about what the agent knows or does; ``verb`` the task asked about (goal,
    steps, why-now), ``command`` the task described (how, why), ``about`` the things named."""

    asked: Asked
    verb: str = ""
    command: Command | None = None
    about: tuple[NounPhrase, ...] = ()
    text: str = ""


@dataclass(frozen=True)
class Forget:
    """``Forget move.``: forget a learned task and every rule learned from it (once the
    instructor confirms)."""

    verb: str
    text: str = ""
    #: the instructor said yes when asked
    confirmed: bool = False


@dataclass(frozen=True)
class Undo:
    """``Undo.``: know again what was known before the last instruction that taught
    something."""

    text: str = ""


@dataclass(frozen=True)
class GoalCorrection:
    """``The goal of store is not that the soda is in the fridge.``: these predicates are no
    part of the task's goal; with ``replace`` (``Replace the goal of store with ...``, ``The goal
    of store is now that ...``) they are its whole goal."""

    verb: str
    predicates: tuple[GoalPredicate, ...]
    replace: bool = False
    text: str = ""


@dataclass(frozen=True)
class DropStep:
    """``Do not close the fridge.``: a step taught for a task is no step of it any more."""

    command: Command
    text: str = ""
