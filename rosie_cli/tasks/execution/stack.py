"""The task stack (ch. 6.2.2): one segment per task being executed, outermost first."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.schema import Op, goal_facts
from rosie_cli.tasks.branches import Block
from rosie_cli.tasks.goaltest import GoalTest
from rosie_cli.tasks.learning.learning import Episode
from rosie_cli.tasks.loops import context as loop_context
from rosie_cli.tasks.tcn import START, GoalMode
from rosie_cli.world.types import Failure


@dataclass(frozen=True)
class Problem:
    """Why a subtask of a task failed: the subtask (as the task knows it), why its innermost
    command failed, and what was in the way (an entity handle), when something was."""

    op: Op
    failure: Failure | None = None
    blocker: str | None = None
    #: something was in the way, whether or not the agent knows what
    obstructed: bool = False

    def of(self, op: Op) -> Problem:
        """The same cause, for the task that had ``op`` fail."""
        return Problem(op, self.failure, self.blocker, self.obstructed)


#: The pseudo-operator of a start clause's condition ("When the fridge is closed, ..."): not a
#: task; the executor waits, looking, until its until-argument holds.
BEGIN_WHEN_TASK = "begin-when"


@dataclass
class TaskSegment:
    """A task being executed: its operator, current goal and what happened under it."""

    op: Op
    depth: int
    goal: str = START
    desired: tuple[Fact, ...] = ()
    episodes: list[Episode] = field(default_factory=list)
    executed: list[Op] = field(default_factory=list)
    all_executed: list[Op] = field(default_factory=list)
    done: set[Fact] = field(default_factory=set)
    plan: list[Op] = field(default_factory=list)
    #: A subtask the instructor gave for the current goal and that is not done yet.
    instructed: Op | None = None
    #: The current goal seemed achieved when chosen, by beliefs about things not in view:
    #: look at them once before believing it.
    verify: bool = False
    failures: dict[Op, int] = field(default_factory=dict)
    start_state: State | None = None
    decisions: int = 0
    #: the tasks (ops) this one is a step of, outermost first
    outer: tuple[Op, ...] = ()
    #: how the task was shown when it started (its end is shown the same way)
    label: str = ""
    #: why its last motor command failed
    last_failure: Failure | None = None
    #: why the last subtask it tried failed (until one succeeds)
    problem: Problem | None = None
    #: the question (the ask primitive) waiting for its answer
    awaiting: Op | None = None
    #: the goal whose subtasks retrospective learning has explained
    learned_goal: str | None = None
    #: the operator as it was when the task started (its history keeps it so)
    started_as: Op | None = None
    #: the current goal as it was chosen (imagined arguments as descriptions)
    goal_test: GoalTest | None = None
    #: the world as it was when the subtask being done was chosen, and that subtask
    deciding: tuple[State, Op] | None = None
    #: subtasks done from a world state, by that state: back in it, doing one of them again
    #: would go round in a circle (put the spoon down to open the fridge, pick it up again...)
    done_from: dict[State, set[Op]] = field(default_factory=dict)
    #: simulated time when the task started (a duration, "for three minutes", counts from it)
    started_s: float = 0.0
    #: the instructor let a goal that is kept go ("You are done."): it may be left now
    released: bool = False
    #: the agent said it keeps its goal (again after it acted to restore it)
    keeping: bool = False
    #: the to-do list being taught (its goal node; the current goal, unless the list is on a
    #: branch not taken): more tasks may come until its end
    listing: str | None = None
    #: what to do before the task begins (its start clause, ch. 9.3): a wait, or
    #: ``BEGIN_WHEN_TASK(until(...))``, to wait until the condition is seen
    begin: Op | None = None
    #: this task is its parent's start clause: done, it is no step of the parent
    modifier: bool = False
    #: the agent said what it waits for before it begins
    said_waiting: bool = False
    #: how many more times the whole task is to be done ("... three times", ch. 9.5)
    again: int = 0
    #: the instances of the task to do after this one ("For each plate on the table, move it
    #: into the sink." as a command: one for each plate)
    then: tuple[Op, ...] = ()
    #: the goal node before the current one (which way the task came to a join node)
    previous: str = START
    #: the room (and which visit to it) the task last looked around in, to decide what is
    #: present there
    looked_in: tuple[str, int] | None = None
    #: the loop counter of each repeat node being gone round (ch. 9.5), and the things a
    #: for-each loop goes through (fixed when it begins)
    loops: dict[str, int] = field(default_factory=dict)
    loop_items: dict[str, list[str]] = field(default_factory=dict)
    #: the blocks of branches being taught ("If ..., then do the following tasks."), the
    #: innermost last (tasks/branches.py)
    blocks: list[Block] = field(default_factory=list)

    @property
    def task(self) -> str:
        return self.op.task

    @property
    def mode(self) -> GoalMode:
        """How the current goal is to hold (as chosen: ``goal_test``)."""
        return self.goal_test.mode if self.goal_test is not None else GoalMode.ACHIEVE

    @property
    def goal_handle(self) -> str:
        return f"{self.op.task}{self.goal}"

    def context(self) -> tuple[Fact, ...]:
        """Context facts rules match against: arguments, the current goal, what was done."""
        return (*self.op.context_facts(), *goal_facts(self.desired), *sorted(self.done),
                *loop_context(self.loops, self.loop_items))

    def context_of_task(self) -> tuple[Fact, ...]:
        """What a goal is elaborated from: the arguments and where its loops are."""
        return (*self.op.context_facts(), *loop_context(self.loops, self.loop_items))

    def rename(self, old: str, new: str) -> None:
        """Refer to entity ``new`` wherever this task referred to ``old``."""
        def op(o: Op) -> Op:
            return o.renamed({old: new})

        def fact(f: Fact) -> Fact:
            return Fact(f.name, tuple(new if a == old else a for a in f.args))
        self.op = op(self.op)
        self.desired = tuple(fact(f) for f in self.desired)
        self.plan = [op(o) for o in self.plan]
        self.done = {fact(f) for f in self.done}
        self.loop_items = {r: [new if h == old else h for h in hs]
                           for r, hs in self.loop_items.items()}
        self.outer = tuple(op(o) for o in self.outer)
        if self.instructed is not None:
            self.instructed = op(self.instructed)

    def new_goal(self, goal: str, desired: tuple[Fact, ...]) -> None:
        self.previous = self.goal
        self.goal = goal
        self.desired = desired
        self.episodes.clear()
        self.executed.clear()
        self.plan.clear()
        self.done.clear()
        self.instructed = None
        self.verify = True
        self.released = False
        self.keeping = False


class TaskStack:
    def __init__(self) -> None:
        self._segments: list[TaskSegment] = []

    def push(self, op: Op) -> TaskSegment:
        outer = tuple(s.op for s in self._segments)
        segment = TaskSegment(op, len(self._segments), outer=outer, started_as=op)
        self._segments.append(segment)
        return segment

    def pop(self) -> TaskSegment:
        return self._segments.pop()

    @property
    def top(self) -> TaskSegment | None:
        return self._segments[-1] if self._segments else None

    def __len__(self) -> int:
        return len(self._segments)

    def __iter__(self) -> Iterator[TaskSegment]:
        return iter(self._segments)

    def clear(self) -> list[TaskSegment]:
        popped = list(reversed(self._segments))
        self._segments.clear()
        return popped
