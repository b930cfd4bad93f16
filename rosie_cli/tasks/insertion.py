"""Inserting steps into a learned goal graph at a decision point (ch. 9.4.5, Fig. 9.6).

When a task is interrupted ("Interrupt check."), what the instructor gives at its next decision
point becomes a goal node directly after the current one: current -> new -> what used to follow.
A conditional step ("If you are in the kitchen, then open the fridge.") is a node whose incoming
edge carries the condition, and the current node keeps its way on to what followed, for when the
condition does not hold. The select-next-goal rules compiled from edges that are gone are
forgotten; those of the new edges are compiled from the graph the next time they are needed.
"""

from __future__ import annotations

from collections.abc import Mapping

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.procedural import RuleKind, RuleStore
from rosie_cli.memory.schema import Op
from rosie_cli.tasks import conditions
from rosie_cli.tasks.tcn import JOIN_OF, TaskConceptNetwork
from rosie_cli.tasks.teach import SlotMapper


def insert_after(tcn: TaskConceptNetwork, rules: RuleStore, node: str, new: str) -> None:
    """Rewire the graph so that ``new`` (just added after ``node``) comes between ``node``
    and its old successors, and forget the rules of the edges that went."""
    gone = {tcn.goal_handle(target) for target in tcn.insert_after(node, new)}
    for rule in list(rules.get(RuleKind.SELECT_NEXT_GOAL, tcn.handle, tcn.goal_handle(node))):
        if rule.next_goal in gone:
            rules.remove(rule.name)


def rejoin_of(tcn: TaskConceptNetwork, node: str) -> str:
    """Where a conditional step inserted at ``node`` goes: after the join where ``node``, a
    branch itself, merges back (so the step does not hang on that branch: in the messhall,
    "store the condiment" is done whether or not there was a plate to move), else after
    ``node``."""
    after = tcn.successors(node)
    if len(after) == 1 and not after[0][1]:
        target = after[0][0]
        decision = tcn.graph.nodes[target].get(JOIN_OF) if target in tcn.graph else None
        if decision is not None and decision != node:
            return target
    return node


def learn_conditional_step(tcn: TaskConceptNetwork, after: str, op: Op, sub: Op,
                           condition: tuple[Fact, ...], words: Mapping[str, tuple[str, ...]],
                           places: frozenset[str] = frozenset()) -> tuple[str, str]:
    """A procedural goal doing ``sub``, reached from ``after`` when ``condition`` holds;
    returns (goal, subtask). ``places``: the places the condition says the robot is in ("if
    you are in the kitchen"); each stays that place (a slot described by its name), even when
    it is the task's argument: a step for the kitchen is not a step for every room checked."""
    mapper = SlotMapper(tcn, op, words)
    template = mapper.op(sub)
    for place in places:
        mapper.slot_of.pop(place, None)
    when = conditions.strings(mapper.fact(c, relation=False) for c in condition) or None
    node = tcn.add_goal(after, condition=when)
    subtask = tcn.add_subtask(node, template)
    tcn.add_steps(node, (subtask,))
    return node, subtask
