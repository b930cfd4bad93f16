"""Retrospective learning (ch. 6.4.3-6.4.5, 7.4.3), run when a goal is achieved or a task ends.

Policies are learned incrementally, from the last subtask back to the first, each explained
from the episode of the state it began in; subtasks chosen by an existing policy or by innate
knowledge need no new rule. When a learned one-goal task ends, its preconditions are learned by
explaining the whole task from its start state, and its goal becomes its action model.
"""

from __future__ import annotations

from rosie_cli.events import Note
from rosie_cli.tasks.compile import model_rule
from rosie_cli.tasks.decide import Decider
from rosie_cli.tasks.innate import is_primitive
from rosie_cli.tasks.learning import explain_subtask, explain_task, policy_rule, precondition_rule
from rosie_cli.tasks.runtime import Runtime
from rosie_cli.tasks.stack import TaskSegment
from rosie_cli.tasks.tcn import START


class Retrospection:
    def __init__(self, runtime: Runtime, decider: Decider) -> None:
        self.rt = runtime
        self.decider = decider

    def after_goal(self, segment: TaskSegment) -> None:
        """Learn a policy rule for each subtask done under the goal just achieved."""
        if segment.goal == START or not segment.desired:
            return
        space = self.decider.space(segment)
        entities = self.rt.entity_handles()
        limit = self.rt.config.max_explanation_steps
        for index in range(len(segment.episodes) - 1, -1, -1):
            episode = segment.episodes[index]
            if episode.op is None or episode.policy_chosen or is_primitive(episode.op.task):
                continue
            later = segment.executed[index + 1:]
            explanation = explain_subtask(space, episode, segment.desired, later, limit)
            if explanation is None:
                self.rt.events.emit(Note(
                    f"could not explain {self.rt.label(episode.op)} for {segment.task}"))
                continue
            self.rt.learn(policy_rule(segment.task, segment.goal_handle, episode, explanation,
                                      entities))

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
        explanation = explain_task(space, segment.start_state, segment.desired,
                                   segment.all_executed, self.rt.config.max_explanation_steps)
        if explanation is not None:
            self.rt.learn(precondition_rule(segment.op, explanation, self.rt.entity_handles()))
