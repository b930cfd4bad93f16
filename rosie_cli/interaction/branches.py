"""Conditional goals and steps at a decision point: branches of the goal graph (ch. 9.4.3).

When the agent asks for the next goal or subtask, "If the fork is a utensil, then the only goal
is that the fork is in the drawer.", "If the fridge is closed, then [first] open the fridge." and
"If you are in the lobby, then finish the task." add a node (or the terminal) whose incoming
edge carries the conditions (tasks/branches.py says how the branch merges back). The agent then
does what the branch says if its conditions hold now; if not, it takes note and goes on.

"Otherwise, ..." (beyond the dissertation, 9.7) is the else branch of the conditional just
taught there: a step, a goal, "you are done", or another conditional (an else-if chain).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.messages import (
    CURRENT,
    BlockStart,
    Command,
    Conditional,
    ConditionalEnd,
    ConditionalGoal,
    Done,
    GoalDescription,
    ListStart,
    Otherwise,
)
from rosie_cli.interaction import templates
from rosie_cli.interaction.destination import source_relation
from rosie_cli.interaction.discourse import Satisfaction
from rosie_cli.interaction.grounding import Bound, Grounder
from rosie_cli.interaction.pupil import Pupil
from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.schema import Op
from rosie_cli.tasks import branches, conditions, teach
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.tcn import TERMINAL, GoalMode, TaskConceptNetwork

Commit = Callable[[], None]
#: the facts of a goal description and how they are to hold
GoalFacts = Callable[[GoalDescription, Bound], tuple[list[Fact], GoalMode]]
Kinds = Callable[[Op, str, list[Fact]], tuple[Fact, ...]]
SubtaskOp = Callable[[Command, Bound], Op]
EXAMPLES = ("Otherwise, close the fridge.", "Otherwise, you are done.",
            "Otherwise, if the cup is a mug, then move the cup into the sink.")
Branch = Conditional | ConditionalGoal | ConditionalEnd
Words = dict[str, tuple[str, ...]]


class Branches:
    def __init__(self, agent: Pupil, g: Grounder, goal_facts: GoalFacts, kinds: Kinds,
                 subtask_op: SubtaskOp) -> None:
        self.agent = agent
        self.g = g
        self._goal_facts = goal_facts
        self._kinds = kinds
        self._subtask_op = subtask_op

    # ---- a conditional at the decision point the task is at ---------------------------
    def branch(self, message: Branch, segment: TaskSegment) -> Commit:
        return self._branch(message, segment, segment.goal, now=True, look=True)

    def at(self, message: Branch, segment: TaskSegment, decision: str, now: bool) -> Commit:
        """A conditional at ``decision`` (in a block: where its next step goes)."""
        return self._branch(message, segment, decision, now)

    def step(self, message: Command | GoalDescription, segment: TaskSegment, after: str,
             bound: Bound, words: Words | None) -> Callable[[tuple[Fact, ...], bool], None]:
        """A step or goal of a block's branch after ``after`` (it does not rejoin by itself;
        ``words``: the descriptions of the things its condition is about)."""
        if isinstance(message, GoalDescription):
            return self._goal(message, segment, after, bound, [], rejoin=False, words=words)
        return self._step(message, segment, after, bound, rejoin=False, extra=words)

    def _branch(self, message: Branch, segment: TaskSegment, decision: str,
                now: bool, look: bool = False) -> Commit:
        """A branch from ``decision``; ``now``: the agent is on the way it leaves from, so it
        takes the branch at once if its conditions hold (``look``: unless they are about what
        is in a room it has not looked around: then it looks, and decides as it will each
        time; a block's branch is judged at once, as its steps come next)."""
        bound = Bound()
        conditions = [f for c in message.conditions for f in self.g.condition(c, bound)]
        if isinstance(message, ConditionalEnd):
            act = self._end(segment, decision, bound)
        elif isinstance(message, ConditionalGoal):
            act = self._goal(message.goal, segment, decision, bound, conditions)
        else:
            act = self._step(message.command, segment, decision, bound, rejoin=not message.first)

        def commit() -> None:
            when = tuple(self.g.materialize_fact(f, bound) for f in conditions)
            # about what is in a room the task has not looked around yet: the agent looks
            # first, then takes the edge as it will each time (tasks/execution/goals.py look_first)
            taken = now and not (look and self._look_first(segment, when)) and \
                holds(when, self.agent.memory.state())
            act(when, taken)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            if not taken:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return commit

    def _look_first(self, segment: TaskSegment, when: tuple[Fact, ...]) -> bool:
        """Whether a condition is about things in a room that the task has not looked around
        yet (a thing other than the task's arguments, or any thing there; not where the robot
        is)."""
        memory, own = self.agent.memory, set(segment.op.entities())
        about = {a for f in when if f.name != CURRENT for a in f.args if a not in own}
        return any(is_var(a) or (a in memory and memory.entity(a).physical) for a in about) \
            and self.agent.executor.goals.unlooked(segment)

    def _end(self, segment: TaskSegment, decision: str,
             bound: Bound) -> Callable[[tuple[Fact, ...], bool], None]:
        tcn = self.agent.tcns[segment.task]

        def end(when: tuple[Fact, ...], holds: bool) -> None:
            teach.learn_conditional_end(tcn, decision, segment.op, when, self.g.words(bound))
            if holds:
                self.agent.executor.finish(segment)
        return end

    def _goal(self, goal: GoalDescription, segment: TaskSegment, decision: str, bound: Bound,
              conditions: list[Fact], rejoin: bool = True, words: Words | None = None
              ) -> Callable[[tuple[Fact, ...], bool], None]:
        tcn = self.agent.tcns[segment.task]
        predicates, mode = self._goal_facts(goal, bound)

        def learn(when: tuple[Fact, ...], holds: bool) -> None:
            facts = [self.g.materialize_fact(f, bound) for f in predicates]
            kinds = self._kinds(segment.op, decision, facts) if when else ()
            node = teach.learn_goal(tcn, decision, segment.op, facts,
                                    {**(words or {}), **self.g.words(bound)},
                                    goal.only, (*when, *kinds), mode)
            if when and rejoin and not goal.only:
                branches.join(tcn, decision, node)
            self.g.mention(bound)
            if holds:
                self.agent.executor.select_goal(segment, node)
        return learn

    def _step(self, command: Command, segment: TaskSegment, decision: str, bound: Bound,
              rejoin: bool, extra: Words | None = None
              ) -> Callable[[tuple[Fact, ...], bool], None]:
        tcn = self.agent.tcns[segment.task]
        sub = self._subtask_op(command, bound)

        def learn(when: tuple[Fact, ...], holds: bool) -> None:
            ground = self.g.materialize(sub, bound)
            self.g.ensure_tcn(command.verb, ground)
            where, words = source_constraint(self.g, command, ground, bound)
            words = {**(extra or {}), **words}
            node, step = teach.learn_procedural_goal(tcn, decision, segment.op, ground, words,
                                                     when, where)
            if when and rejoin:
                branches.join(tcn, decision, node)
            self.g.mention(bound)
            self.agent.compile_subtask(tcn, step, ground)
            if holds:
                self.agent.executor.select_goal(segment, node, ground)
                self.agent.executor.instructed_subtask(segment, ground)
        return learn

    def to_do(self, message: ListStart, segment: TaskSegment) -> Commit:
        """A to-do list on a branch from the current goal ("If you are in the motorpool, then
        complete the following tasks.", ch. 10.2.5): it merges back through a join node; its
        tasks come next, done as they come when the condition holds now."""
        tcn = self.agent.tcns[segment.task]
        bound, decision = Bound(), segment.goal
        conditions = [f for c in message.conditions for f in self.g.condition(c, bound)]

        def commit() -> None:
            when = tuple(self.g.materialize_fact(f, bound) for f in conditions)
            node = teach.learn_list(tcn, decision, segment.op, when, self.g.words(bound))
            branches.join(tcn, decision, node)
            self.g.mention(bound)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            self.agent.executor.open_list(segment, node, holds(when, self.agent.memory.state()))
        return commit

    def next_step(self, command: Command, segment: TaskSegment) -> Commit:
        """The next step of the task, with no condition: learned after the current goal, and
        done now."""
        act = self._step(command, segment, segment.goal, Bound(), rejoin=False)

        def commit() -> None:
            act((), True)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
        return commit

    # ---- the else branch ----------------------------------------------------------------
    def otherwise(self, message: Otherwise, segment: TaskSegment, at: str | None = None
                  ) -> Commit:
        """The else branch of the conditional taught last where the next step goes (``at``:
        in a block, its branch's last node; else the task's current goal)."""
        tcn = self.agent.tcns[segment.task]
        at = segment.goal if at is None else at
        here = segment.goal == at
        decision = branches.decision_of(tcn, at)
        now = decision is not None and here and segment.previous == decision
        if decision is None and self._open(tcn, at):
            decision, now = at, here
        if decision is None:
            raise DialogueError("Otherwise than what? I have no conditional step or goal "
                                "here to give another way to.", text=message.text,
                                examples=("If the fridge is closed, then open the fridge.",
                                          *EXAMPLES[:2]))
        then = message.then
        if isinstance(then, Conditional | ConditionalGoal | ConditionalEnd):
            return self._branch(then, segment, decision, now)
        assert not isinstance(then, BlockStart)  # the else of a block: interaction/blocks.py
        default = branches.default_edge(tcn, decision)
        if default is not None and default != branches.join_at(tcn, decision):
            raise DialogueError("That conditional has its otherwise already.",
                                text=message.text, examples=EXAMPLES[2:])
        return self._else(then, segment, decision, now)

    @staticmethod
    def _open(tcn: TaskConceptNetwork, node: str) -> bool:
        """``node`` is a decision point whose branches all have conditions."""
        edges = tcn.successors(node) if node in tcn.graph else []
        return bool(edges) and branches.default_edge(tcn, node) is None and \
            branches.join_at(tcn, node) is None

    def _else(self, then: Command | GoalDescription | Done, segment: TaskSegment, decision: str,
              now: bool) -> Commit:
        tcn = self.agent.tcns[segment.task]
        rules = self.agent.rules
        if isinstance(then, Done):
            def end() -> None:
                branches.otherwise(tcn, rules, decision, TERMINAL)
                self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
                if now:
                    self.agent.executor.finish(segment)
                else:
                    self.agent.events.emit(AgentSaid(templates.NOTED))
            return end
        bound = Bound()
        act = self._goal(then, segment, decision, bound, []) if isinstance(then, GoalDescription) \
            else self._step(then, segment, decision, bound, rejoin=False)

        def learn() -> None:
            before = {t for t, _ in tcn.successors(decision)}
            act((), now)
            node = next(t for t, _ in tcn.successors(decision) if t not in before)
            merge = not (isinstance(then, GoalDescription) and then.only)
            branches.otherwise(tcn, rules, decision, node, merge)
            self.agent.discourse.satisfy(Satisfaction.LEARNING_EVENT)
            if not now:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return learn


def holds(condition: tuple[Fact, ...], state: State) -> bool:
    """Whether a condition holds now (a ``not`` fact: that it does not hold; over ``?any``,
    that nothing fits it): tasks/conditions.py."""
    held, negated = conditions.split(condition)
    return next(match(Condition(held, negated), state), None) is not None


def source_constraint(g: Grounder, command: Command, ground: Op, bound: Bound
                      ) -> tuple[tuple[Fact, ...], dict[str, tuple[str, ...]]]:
    """A step's "from X" ("Move a plate from the table into the sink."): which thing is meant
    (on or in X when the step is chosen), no argument of the task; and the words of the
    message's entities with X's."""
    words = g.words(bound)
    thing = ground.arg("arg1")
    if command.source is None or thing is None:
        return (), words
    target = g.resolve(command.source.target)
    index = bound.add(target)
    g.create(bound)  # one seen on an earlier visit is restored, as every referent is
    handle = bound.handles[index]
    words.setdefault(handle, target.words)
    return (Fact(source_relation(replace(target, handle=handle), g.agent.memory),
                 (thing.value, handle)),), words
