"""Teaching branches of several steps that rejoin (beyond the dissertation, 9.7, Fig. 9.12).

"If the fridge is closed, then do the following tasks." opens a block at the decision point
(tasks/branches.py :class:`Block`); the steps that follow chain in its branch, the first on the
edge with the condition; "Otherwise." (``Otherwise, do the following tasks.``) begins the else
branch, "Otherwise, if ..., then do the following tasks." another conditioned one; "End of if."
joins them. A branch the task is on (its condition held when its first step came) is done as
it is taught, and its steps after the first take the ordinary way (interaction/interpret.py).
A branch the task is not on is learned only: each step goes after the branch's last node, and
the agent says "Okay.". A construct that is not a plain step (a conditional, a nested block)
as a branch's first step goes after an empty goal node on the branch's edge.

Here each sentence is checked (and refused with nothing changed) before it is committed.
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import (
    BlockEnd,
    BlockStart,
    Command,
    Conditional,
    ConditionalEnd,
    ConditionalGoal,
    Done,
    GoalDescription,
    Message,
    Otherwise,
    RepeatEnd,
)
from rosie_cli.interaction import templates
from rosie_cli.interaction.branches import Branches, GoalFacts, Kinds, SubtaskOp, holds
from rosie_cli.interaction.discourse import Satisfaction
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.tasks import branches, loops, teach
from rosie_cli.tasks.branches import Block
from rosie_cli.tasks.execution.stack import TaskSegment

Commit = Callable[[], None]
Branching = Conditional | ConditionalGoal | ConditionalEnd
#: what the agent takes only while it learns a task (the idle agent says so)
TEACHING = ConditionalGoal | ConditionalEnd | Otherwise | BlockStart | BlockEnd
EXAMPLES = ("If the fridge is closed, then do the following tasks.", "Open the fridge.",
            "Otherwise.", "Close the fridge.", "End of if.")


class Blocks:
    """The branching sentences at a decision point: blocks here, single conditionals and
    their else branches in :class:`Branches`, where the next step goes."""

    def __init__(self, agent: Pupil, g: Grounder, goal_facts: GoalFacts, kinds: Kinds,
                 subtask_op: SubtaskOp) -> None:
        self.agent = agent
        self.g = g
        self.single = Branches(agent, g, goal_facts, kinds, subtask_op)

    def takes(self, message: Message, segment: TaskSegment) -> bool:
        if isinstance(message, Branching | Otherwise | BlockStart | BlockEnd):
            return True
        block = segment.blocks[-1] if segment.blocks else None
        if block is None:
            return False
        if isinstance(message, RepeatEnd):  # refused if the loop began before the block
            return len(loops.open_loops(self.agent.tcns[segment.task])) <= block.loops
        ends = isinstance(message, Done) or \
            isinstance(message, GoalDescription) and message.only
        return ends or block.last is None or not block.follows

    def interpret(self, message: Message, segment: TaskSegment) -> Commit:
        if isinstance(message, BlockStart):
            return self._open(message, segment)
        if isinstance(message, Otherwise) and isinstance(message.then, BlockStart):
            return self._else(message.then, segment, message.text)
        if isinstance(message, BlockEnd):
            return self._close(message, segment)
        if not segment.blocks:
            if isinstance(message, Otherwise):
                return self.single.otherwise(message, segment)
            assert isinstance(message, Branching)
            return self.single.branch(message, segment)
        return self._in_block(message, segment, segment.blocks[-1])

    # ---- opening, the else, closing -----------------------------------------------------
    def _open(self, message: BlockStart, segment: TaskSegment) -> Commit:
        bound = Bound()
        conditions = [f for c in message.conditions for f in self.g.condition(c, bound)]
        open_loops = len(loops.open_loops(self.agent.tcns[segment.task]))

        def begin() -> None:
            at = self._position(segment)
            when = tuple(self.g.materialize_fact(f, bound) for f in conditions)
            block = Block(at, when, self.g.words(bound), loops=open_loops)
            self.g.mention(bound)
            segment.blocks.append(block)
            self._said(segment, block)
        return begin

    def _else(self, then: BlockStart, segment: TaskSegment, text: str) -> Commit:
        block = self._current(segment, text, "Otherwise than what? I am not being taught "
                              "the steps of an if.")
        if block.otherwise:
            raise DialogueError("That if has its otherwise already: end it first.",
                                text=text, examples=("End of if.",))
        bound = Bound()
        conditions = [f for c in then.conditions for f in self.g.condition(c, bound)]

        def switch() -> None:
            block.ends.append(self._last(segment, block))
            block.when = tuple(self.g.materialize_fact(f, bound) for f in conditions)
            block.words = self.g.words(bound)
            block.otherwise = not conditions
            block.last, block.follows = None, False
            self.g.mention(bound)
            self._said(segment, block)
        return switch

    def _close(self, message: BlockEnd, segment: TaskSegment) -> Commit:
        block = self._current(segment, message.text, "There is no if to end: I am not being "
                              "taught the steps of one.")
        tcn = self.agent.tcns[segment.task]

        def close() -> None:
            join = branches.close(tcn, block, self._last(segment, block))
            segment.blocks.pop()
            outer = segment.blocks[-1] if segment.blocks else None
            if outer is not None and not outer.follows:
                outer.last = join
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
        return close

    def _current(self, segment: TaskSegment, text: str, none: str) -> Block:
        """The innermost block, whose branch being taught has a step, and no loop begun in
        it is still being taught."""
        if not segment.blocks:
            raise DialogueError(none, text=text, examples=EXAMPLES)
        block = segment.blocks[-1]
        if block.last is None:
            raise DialogueError("That branch has no steps yet: tell me what to do in it "
                                "first.", text=text, examples=("Open the fridge.",))
        if len(loops.open_loops(self.agent.tcns[segment.task])) > block.loops:
            raise DialogueError("A loop begun in this branch is not closed yet: end it "
                                "first.", text=text, examples=("Repeat.", "End the loop."))
        return block

    # ---- the steps of a branch ----------------------------------------------------------
    def _in_block(self, message: Message, segment: TaskSegment, block: Block) -> Commit:
        text = getattr(message, "text", "")
        if isinstance(message, Done) or isinstance(message, GoalDescription) and message.only:
            raise DialogueError("The branches of an if rejoin: end it before the task's "
                                "end.", text=text, examples=("End of if.", "You are done.",
                                                           "If the fridge is open, then "
                                                           "finish the task."))
        if isinstance(message, RepeatEnd):
            raise DialogueError("An if begun in the loop is not ended yet: end it first.",
                                text=text, examples=("End of if.",))
        if isinstance(message, Branching | Otherwise):
            return self._conditional(message, segment, block)
        if isinstance(message, Command | GoalDescription):
            return self._step(message, segment, block)
        raise DialogueError("In a branch I am not taking now, or as a branch's first step, I "
                            "can only learn steps, goals and conditionals yet.", text=text,
                            examples=("Open the fridge.", "The goal is that the fridge is "
                                      "open.", "If the cup is on the table, then ..."))

    def _step(self, message: Command | GoalDescription, segment: TaskSegment,
              block: Block) -> Commit:
        """A step or goal of the branch: the first on the edge with its condition."""
        first = block.last is None
        at = block.decision if first else str(block.last)
        bound = Bound()
        act = self.single.step(message, segment, at, bound, block.words if first else None)

        def learn() -> None:
            when = block.when if first else ()
            taken = first and segment.goal == at and holds(when, self.agent.memory.state())
            before = {t for t, _ in self.agent.tcns[segment.task].successors(at)}
            act(when, taken)
            block.last = next(t for t, _ in self.agent.tcns[segment.task].successors(at)
                              if t not in before)
            block.follows = taken
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            if not taken:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return learn

    def _conditional(self, message: Branching | Otherwise, segment: TaskSegment,
                     block: Block) -> Commit:
        """A conditional step in a branch: its decision point is where the next step goes
        (the first step of a branch: an empty goal node on the branch's edge)."""
        at = branches.position(block, segment.goal)
        if at is None and isinstance(message, Otherwise):
            raise DialogueError("Otherwise than what? The branch has no conditional step "
                                "yet.", text=message.text, examples=EXAMPLES[2:])
        if at is None:  # checked now, learned after the entry node is made
            assert isinstance(message, Branching)
            self.single.at(message, segment, segment.goal, False)
        else:
            self._single(message, segment, at)

        def learn() -> None:
            where = self._position(segment)
            tcn = self.agent.tcns[segment.task]
            before = {t for t, _ in tcn.successors(where)}
            self._single(message, segment, where)()
            if not block.follows:
                block.last = branches.after_branch(tcn, where, before)
        return learn

    def _single(self, message: Branching | Otherwise, segment: TaskSegment, at: str) -> Commit:
        if isinstance(message, Otherwise):
            return self.single.otherwise(message, segment, at)
        return self.single.at(message, segment, at, segment.goal == at)

    # ---- where the next step goes ---------------------------------------------------------
    def _position(self, segment: TaskSegment) -> str:
        """Where the next step goes (committing): the task's current goal when no block is
        being taught; for a branch with no step yet, an empty goal node on its edge (the task
        goes there if it is on the branch)."""
        if not segment.blocks:
            return segment.goal
        block = segment.blocks[-1]
        at = branches.position(block, segment.goal)
        if at is not None:
            return at
        tcn = self.agent.tcns[segment.task]
        node = teach.learn_goal(tcn, block.decision, segment.op, [], block.words, False,
                                block.when)
        block.follows = segment.goal == block.decision and \
            holds(block.when, self.agent.memory.state())
        block.last = node
        if block.follows:
            self.agent.executor.select_goal(segment, node)
        return segment.goal if block.follows else node

    def _last(self, segment: TaskSegment, block: Block) -> str:
        return segment.goal if block.follows else str(block.last)

    def _said(self, segment: TaskSegment, block: Block) -> None:
        """A branch begins: learned only ("Okay.") unless the task takes it now."""
        self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
        if not (segment.goal == block.decision and holds(block.when,
                                                         self.agent.memory.state())):
            self.agent.events.emit(AgentSaid(templates.NOTED))
