"""Procedural subgoals where explanation fails (ch. 8.4.2).

When retrospective learning cannot explain a subtask the instructor gave (no action model of
the water cooler's button; an ask or recall whose use the goal does not show), the subtask is
not lost: a goal node whose goal is to have done it is inserted just before the goal being
explained, so the task does it again next time without help. Earlier subtasks are then
explained by that new goal (picking the mug up is explained by putting it into the cooler).
"""

from __future__ import annotations

from rosie_cli.memory.facts import State
from rosie_cli.memory.procedural import RuleKind, RuleStore
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.innate.communication import description_fact
from rosie_cli.tasks.tcn import TaskConceptNetwork, is_slot


def subtask_node(tcn: TaskConceptNetwork, op: Op, task: Op, state: State) -> str | None:
    """The subtask description of ``tcn`` that ``op`` is an instance of, for the task
    instance ``task``: explicit arguments bound by the task, implicit ones fitting their
    description, constants the same."""
    bound = tcn.bind(task)
    for node, template in tcn.subtasks():
        if template.task == op.task and len(template.args) == len(op.args) and \
                all(_fits(tcn, t.value, g.value, bound, state) and
                    _fits(tcn, t.relation, g.relation, bound, state)
                    for t, g in zip(template.args, op.args, strict=True)):
            return node
    return None


def _fits(tcn: TaskConceptNetwork, term: str, value: str, bound: dict[str, str],
          state: State) -> bool:
    if not is_slot(term):
        return term == value
    if term in bound:
        return bound[term] == value
    slot = tcn.slot(term)
    return bool(slot.default) and all(
        description_fact(word, "?x").substitute({"?x": value}) in state
        for word in slot.default)


def insert(tcn: TaskConceptNetwork, rules: RuleStore, before: str, step: str) -> str:
    """Insert a procedural goal doing ``step`` before the goal ``before``; the rules that
    chose ``before`` next are forgotten (the graph says what comes next now)."""
    node, sources = tcn.insert_before(before, (step,))
    target = tcn.goal_handle(before)
    for source in sources:
        for rule in list(rules.get(RuleKind.SELECT_NEXT_GOAL, tcn.handle,
                                   tcn.goal_handle(source))):
            if rule.next_goal == target:
                rules.remove(rule.name)
    return node

