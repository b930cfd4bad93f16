"""Interrupting a learned task to insert steps (ch. 9.4.5, Fig. 9.6; ch. 10.2.4).

"Interrupt check." asks the agent to stop at the next decision point of the check task (when it
would select the next goal from its goal graph, past its start) and ask for the next goal or
subtask, although the graph has one. What it is told there is inserted directly after the
current node (tasks/insertion.py), and it asks again after doing it, until "Continue check.":
then it selects the next goal from the graph again.

Execution is synchronous (a sentence runs the task until the agent needs the instructor), so
"Interrupt check." is taken
- when the agent is idle: a standing request for the next time check runs, which stops after
  its first goal (as if said while it did its first step);
- while the agent waits for the instructor (a question, a goal it keeps, a start clause it
  waits for): the question stays open, and check stops at its next decision point, whether it
  is being done now or is a step still to come (ch. 10.2.4: inspect, interrupted in the messhall
  while guard is being taught).
"""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import (
    CURRENT,
    Command,
    Conditional,
    Control,
    Done,
    GoalDescription,
    ListStart,
    Message,
    TaskControl,
)
from rosie_cli.interaction import templates
from rosie_cli.interaction.branches import holds
from rosie_cli.interaction.discourse import Purpose, Satisfaction, Segment
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.memory.schema import Op
from rosie_cli.tasks import teach
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.innate import BY_WORD
from rosie_cli.tasks.insertion import insert_after, learn_conditional_step, rejoin_of
from rosie_cli.tasks.tcn import NodeKind

Commit = Callable[[], None]
EXAMPLES = ("Interrupt check.", "Continue check.")
STEP_EXAMPLES = ("If you are in the kitchen, then open the fridge.", "Pick up the fork.",
                 "Continue check.")


class Aside:
    """A commit that leaves the question being waited on open: the agent does not go on."""

    def __init__(self, commit: Commit) -> None:
        self.commit = commit

    def __call__(self) -> None:
        self.commit()


class Interrupts:
    def __init__(self, agent: Pupil, g: Grounder, next_goal: Callable[[Message], Commit],
                 subtask_op: Callable[[Command, Bound], Op]) -> None:
        self.agent = agent
        self.g = g
        self._next_goal = next_goal
        self._subtask_op = subtask_op

    @property
    def pending(self) -> set[str]:
        return self.agent.runtime.interrupts

    # ---- which messages are ours ----------------------------------------------------------
    def takes(self, message: Message, waiting: Segment | None) -> bool:
        return isinstance(message, TaskControl) or self.inserting(waiting) is not None

    def inserting(self, waiting: Segment | None) -> TaskSegment | None:
        """The interrupted task whose next goal the agent asks for, where the graph has one
        (so what comes is inserted), or None."""
        top = self.agent.executor.stack.top
        if waiting is None or waiting.purpose is not Purpose.LEARN_NEXT_GOAL or top is None \
                or top.task not in self.pending:
            return None
        return top if self.agent.tcns[top.task].successors(top.goal) else None

    def interpret(self, message: Message, waiting: Segment | None) -> Commit:
        if isinstance(message, TaskControl):
            return self._control(message, waiting)
        segment = self.inserting(waiting)
        assert segment is not None
        if isinstance(message, Conditional):
            return self._conditional(message, segment)
        if isinstance(message, ListStart) and message.conditions:
            return self._conditional_list(message, segment)
        word = self.agent.tcns[segment.task].word
        if isinstance(message, Done):
            raise DialogueError(f"I'm adding steps to {word} here, and what came next still "
                                f"follows; say \"Continue {word}.\" to go on with it.",
                                text=message.text, examples=(f"Continue {word}.",))
        if isinstance(message, GoalDescription) and message.only:
            raise DialogueError(f"A goal inserted into {word} leads on to what came next, so "
                                "it is not the only goal; leave out \"only\".",
                                text=message.text,
                                examples=("The goal is that the fridge is closed.",))
        return self._inserted(self._next_goal(message), segment)

    # ---- Interrupt / Continue ---------------------------------------------------------------
    def _control(self, message: TaskControl, waiting: Segment | None) -> Commit:
        if message.control is Control.CONTINUE:
            return self._continue(message, _handle(message.verb), waiting)
        task = self._task(message)

        def interrupt() -> None:  # now, or the next time it runs (a step still to come)
            self.pending.add(task)
            self.agent.events.emit(AgentSaid(templates.NOTED))
        return Aside(interrupt) if waiting is not None else interrupt

    def _continue(self, message: TaskControl, task: str, waiting: Segment | None) -> Commit:
        if task not in self.pending:
            raise DialogueError(f"I was not interrupted while doing {message.verb}: there is "
                                "nothing to continue.", text=message.text,
                                examples=(f"Interrupt {message.verb}.",))
        segment = self.inserting(waiting)
        if segment is not None and segment.task == task:
            def resume() -> None:
                self.pending.discard(task)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            return resume

        def cancel() -> None:
            self.pending.discard(task)
            self.agent.events.emit(AgentSaid(templates.NOTED))
        return Aside(cancel) if waiting is not None else cancel

    def _task(self, message: TaskControl) -> str:
        """The learned task the verb names; an innate or unknown one is refused."""
        word = message.verb
        if word in BY_WORD:
            raise DialogueError(f"I can't add steps to {word}: I know how to do it without "
                                "being taught. I can interrupt a task you taught me.",
                                text=message.text, examples=EXAMPLES)
        task = _handle(word)
        tcn = self.agent.tcns.get(task)
        if tcn is None or not any(tcn.nodes_of(NodeKind.GOAL)):
            raise DialogueError(f"I don't know how to {word} yet: teach me first, then "
                                "interrupt it to add steps.", text=message.text,
                                examples=(f"{word.capitalize()} the kitchen.", *EXAMPLES))
        return task

    # ---- what is inserted ---------------------------------------------------------------------
    def _inserted(self, commit: Commit, segment: TaskSegment) -> Commit:
        """The answer learned as usual (a goal node after the current one), then put between
        the current node and what followed it."""
        tcn = self.agent.tcns[segment.task]
        node = segment.goal
        before = {target for target, _ in tcn.successors(node)}

        def insert() -> None:
            commit()
            for new in [t for t, _ in tcn.successors(node) if t not in before]:
                insert_after(tcn, self.agent.rules, node, new)
        return insert

    def _conditional(self, message: Conditional, segment: TaskSegment) -> Commit:
        """A conditional step: the new node's incoming edge carries the condition; done now
        only when it holds."""
        tcn = self.agent.tcns[segment.task]
        command = message.command
        bound = Bound()
        sub = self._subtask_op(command, bound)
        condition = [f for c in message.conditions for f in self.g.condition(c, bound)]

        def learn() -> None:
            ground = self.g.materialize(sub, bound)
            when = tuple(self.g.materialize_fact(f, bound) for f in condition)
            self.g.ensure_tcn(command.verb, ground)
            places = frozenset(a for f in when if f.name == CURRENT for a in f.args)
            after = rejoin_of(tcn, segment.goal)
            node, step = learn_conditional_step(tcn, after, segment.op, ground, when,
                                                self.g.words(bound), places)
            insert_after(tcn, self.agent.rules, after, node)
            self.g.mention(bound)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            self.agent.compile_subtask(tcn, step, ground)
            if holds(when, self.agent.memory.state()):
                self.agent.executor.select_goal(segment, node)
                self.agent.executor.instructed_subtask(segment, ground)
            else:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return learn

    def _conditional_list(self, message: ListStart, segment: TaskSegment) -> Commit:
        """A to-do list on a branch ("If you are in the motorpool, then complete the following
        tasks.", ch. 10.2.5): one goal node whose incoming edge carries the condition; its
        tasks come next, done as they come when the condition holds."""
        tcn = self.agent.tcns[segment.task]
        bound = Bound()
        condition = [f for c in message.conditions for f in self.g.condition(c, bound)]

        def learn() -> None:
            when = tuple(self.g.materialize_fact(f, bound) for f in condition)
            places = frozenset(a for f in when if f.name == CURRENT for a in f.args)
            after = rejoin_of(tcn, segment.goal)
            node = teach.learn_list(tcn, after, segment.op, when, self.g.words(bound), places)
            insert_after(tcn, self.agent.rules, after, node)
            self.g.mention(bound)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            self.agent.executor.open_list(segment, node, holds(when, self.agent.memory.state()))
        return learn


def _handle(verb: str) -> str:
    """The handle of the task a verb names (innate ones have their own)."""
    innate = BY_WORD.get(verb)
    return innate.handle if innate is not None else f"{verb}1"


