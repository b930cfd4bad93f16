"""Retrospective learning (ch. 6.4.3-6.4.5, 7.4.3), run when a goal is achieved or a task ends.

Policies are learned incrementally, from the last subtask back to the first, each explained
from the episode of the state it began in; subtasks chosen by an existing policy or by innate
knowledge need no new rule. When a learned one-goal task ends, its preconditions are learned by
explaining the whole task from its start state, and its goal becomes its action model.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from rosie_cli.events import Note
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import SAYS, is_context
from rosie_cli.tasks.execution.decide import Decider
from rosie_cli.tasks.execution.runtime import Runtime
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.innate import BY_HANDLE, is_primitive
from rosie_cli.tasks.innate.base import Family, executed_fact
from rosie_cli.tasks.learning import subgoals
from rosie_cli.tasks.learning.compile import model_rule
from rosie_cli.tasks.learning.experience import experienced_model
from rosie_cli.tasks.learning.explain import Explanation
from rosie_cli.tasks.learning.learning import (
    Episode,
    explain_subtask,
    explain_task,
    policy_rule,
    precondition_rule,
)
from rosie_cli.tasks.learning.subgoals import subtask_node
from rosie_cli.tasks.planner.operators import OperatorSpace
from rosie_cli.tasks.tcn import START, GoalMode


@dataclass(frozen=True)
class _Target:
    """The goal subtasks are explained by: the goal reached, or a procedural subgoal inserted
    for a later subtask (``done``: that it was done; ``until``: the subtasks up to it)."""

    node: str
    handle: str
    until: int
    done: Fact | None = None


class Retrospection:
    def __init__(self, runtime: Runtime, decider: Decider) -> None:
        self.rt = runtime
        self.decider = decider

    def after_goal(self, segment: TaskSegment) -> None:
        """Learn a policy rule for each subtask done under the goal just achieved; a subtask
        the instructor gave that cannot be explained becomes a procedural subgoal before the
        goal, and explains the subtasks before it (ch. 8.4.2)."""
        if segment.goal == START or not segment.desired or segment.learned_goal == segment.goal:
            return
        segment.learned_goal = segment.goal  # once per goal reached, however often it is asked
        entities = self.rt.entity_handles() | _handles(segment) | self._waypoints()
        target = _Target(segment.goal, segment.goal_handle, len(segment.executed))
        for index in range(len(segment.episodes) - 1, -1, -1):
            episode = segment.episodes[index]
            if episode.op is None or episode.policy_chosen or is_primitive(episode.op.task):
                continue
            later = segment.executed[index + 1:target.until]
            space = self._space(segment, target.handle)
            explanation = self._explain_for(target, space, segment, episode, later)
            if explanation is None and self._learn_model(segment, index, space):
                explanation = self._explain_for(target, space, segment, episode, later)
            if explanation is not None:
                self.rt.learn(policy_rule(segment.task, target.handle, episode, explanation,
                                          entities))
                continue
            self.rt.events.emit(Note(
                f"could not explain {self.rt.label(episode.op)} for {segment.task}"))
            target = self._subgoal(segment, target, index) or target

    def _space(self, segment: TaskSegment, handle: str) -> OperatorSpace:
        return OperatorSpace(self.rt.rules, segment.task, handle, (*segment.outer, segment.op),
                             self.rt.config.match_every_proposal)

    def _explain_for(self, target: _Target, space: OperatorSpace, segment: TaskSegment,
                     episode: Episode, later: Sequence[Op]) -> Explanation | None:
        if target.done is None:  # the goal reached itself
            return self._explain(space, segment, episode, later)
        found = explain_subtask(space, episode, (target.done,), later,
                                self.rt.config.max_explanation_steps)
        return found if found is not None and found.through_first else None

    def _subgoal(self, segment: TaskSegment, target: _Target, index: int) -> _Target | None:
        """Insert a procedural subgoal for the subtask of episode ``index`` before the target
        goal, if the task is learned and the subtask is one of its own (not a step the target
        already is about); the new target for the subtasks before it."""
        op = segment.episodes[index].op
        tcn = self.rt.tcns.get(segment.task)
        if op is None or tcn is None or tcn.innate or not self.rt.config.procedural_subgoals:
            return None
        done = executed_fact(op)
        if done in segment.desired or done == target.done:
            return None
        step = subtask_node(tcn, op, segment.started_as or segment.op,
                            segment.episodes[index].state)
        if step is None or step in tcn.steps(target.node):
            return None  # it is a step of the goal itself (its entities merged since: recall)
        node = subgoals.insert(tcn, self.rt.rules, target.node, step)
        self.rt.events.emit(Note(f"learned the procedural subgoal {tcn.goal_handle(node)}: "
                                 f"{self.rt.label(op)}"))
        return _Target(node, tcn.goal_handle(node), index + 1, done)

    def _explain(self, space: OperatorSpace, segment: TaskSegment, episode: Episode,
                 later: Sequence[Op]) -> Explanation | None:
        """By the goal as it is now, else by the goal as it was chosen (its imagined
        arguments fitting whatever fits them on the simulated path)."""
        limit = self.rt.config.max_explanation_steps
        avoid = segment.goal_test if segment.mode is GoalMode.AVOID else None
        found = explain_subtask(space, episode, segment.desired, later, limit, avoid)
        if found is None and segment.goal_test is not None and segment.goal_test.pattern:
            found = explain_subtask(space, episode, segment.desired, later, limit,
                                    segment.goal_test)
        return found

    def _waypoints(self) -> frozenset[str]:
        """Waypoints are places, not constants: rules about one hold of any."""
        return frozenset(self.rt.building.places) if self.rt.building is not None else \
            frozenset()

    def _learn_model(self, segment: TaskSegment, index: int, space: OperatorSpace) -> bool:
        """A subtask without a model (ask, recall) gets one from what it did (ch. 7.4.2)."""
        episode = segment.episodes[index]
        assert episode.op is not None
        innate = BY_HANDLE.get(episode.op.task)
        if space.model(episode.state, episode.op) is not None or innate is None or \
                innate.family not in (Family.MENTAL, Family.COMMUNICATION):
            return False
        after = segment.episodes[index + 1].state if index + 1 < len(segment.episodes) else \
            self.rt.state_with(segment.context())
        tcn = self.rt.tcns.get(segment.task)
        descriptions = tuple(s.default for s in tcn.slots() if s.default) if tcn else ()
        model = experienced_model(episode.op, episode.state, after, self.rt.memory.ontology,
                                  self.rt.modifiers, descriptions)
        return model is not None and self.rt.learn(model) is not None

    def after_task(self, segment: TaskSegment) -> None:
        """Preconditions and action model of a learned one-goal task."""
        tcn = self.rt.tcns.get(segment.task)
        if tcn is None or tcn.innate or segment.start_state is None:
            return
        model = model_rule(tcn)
        if model is None:
            return
        self.rt.learn(model)
        space = self.decider.space(segment)
        avoid = segment.goal_test if segment.mode is GoalMode.AVOID else None
        explanation = explain_task(space, segment.start_state, segment.desired,
                                   segment.all_executed, self.rt.config.max_explanation_steps,
                                   avoid)
        if explanation is not None:
            self.rt.learn(precondition_rule(segment.op, explanation, self.rt.entity_handles()))


def _handles(segment: TaskSegment) -> frozenset[str]:
    """Entities the episodes knew, including ones that have since become one with another,
    and the sentences messages held (what a message says varies like what it is)."""
    out = {f.args[0] for e in segment.episodes for f in e.state
           if len(f.args) == 1 and not is_context(f.name)}
    out |= {f.args[1] for e in segment.episodes for f in e.state.named(SAYS)}
    return frozenset(out)
