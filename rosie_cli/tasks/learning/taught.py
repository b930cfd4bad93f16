"""The proposal rule of a subtask the instructor gave (ch. 6.4.2): compiled from the TCN, with
the preconditions of the task proposal that fits the step as it was given."""

from __future__ import annotations

from dataclasses import replace

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind, RuleStore
from rosie_cli.memory.schema import Op, unify_op
from rosie_cli.memory.working import Origin, WorkingMemory
from rosie_cli.tasks.innate import BY_HANDLE
from rosie_cli.tasks.innate.base import Family, executed_fact
from rosie_cli.tasks.learning.compile import subtask_rule
from rosie_cli.tasks.tcn import TaskConceptNetwork

#: how the agent knows of a thing it has not perceived
UNSEEN = frozenset({Origin.IMPLICIT, Origin.DESCRIBED})


def subtask_proposal(tcn: TaskConceptNetwork, node: str, ground: Op, rules: RuleStore,
                     memory: WorkingMemory, once: bool = False) -> Rule:
    """The proposal rule of the step ``node`` of ``tcn``, given as ``ground``. A mental or
    communicative task is always possible, so it is proposed once per task (ch. 7.4.1); so
    is a task of a to-do list (``once``: done, it is not proposed again)."""
    rule = subtask_rule(tcn, node, _matching_proposal(ground, rules, memory))
    innate = BY_HANDLE.get(ground.task)
    talks = innate is not None and innate.family in (Family.MENTAL, Family.COMMUNICATION)
    if (once or talks) and rule.op is not None:
        done = ((executed_fact(rule.op),),)
        variables = sorted({a.value for a in rule.op.args if a.value.startswith("?")})
        apart = tuple((a, b) for i, a in enumerate(variables) for b in variables[i + 1:])
        rule = replace(rule, condition=Condition(rule.condition.positive,
                                                 rule.condition.negated + done,
                                                 rule.condition.distinct + apart))
    return rule


def _matching_proposal(ground: Op, rules: RuleStore, memory: WorkingMemory) -> Rule | None:
    """The task proposal that fits the subtask: one that matches now, else the one of which
    the most conditions hold (so its preconditions are kept even when they do not hold yet,
    and the agent can plan to meet them next time), but for what it could not know of a
    thing it has not seen (the alarm's state, when "Turn on the alarm." is taught with no
    alarm seen yet: the step's own task found it)."""
    state = memory.state()
    best: tuple[int, Rule, Condition] | None = None
    for rule in rules.get(RuleKind.TASK_PROPOSAL, ground.task):  # only they unify
        bindings = unify_op(rule.op, ground) if rule.op is not None else None
        if bindings is None:
            continue
        if next(rule.matches(state, ground), None) is not None:
            return rule
        facts = [(p, p.substitute(bindings)) for p in rule.condition.positive]
        held = sum(1 for _, f in facts if f in state)
        kept = tuple(p for p, f in facts if f in state or not _unseen(f, memory))
        if best is None or held > best[0]:
            best = (held, rule, replace(rule.condition, positive=kept))
    return replace(best[1], condition=best[2]) if best else None


def _unseen(f: Fact, memory: WorkingMemory) -> bool:
    """Whether a fact is about a thing the agent has not perceived (only described)."""
    return any(a in memory and memory.entity(a).origin in UNSEEN for a in f.args)


__all__ = ["UNSEEN", "subtask_proposal"]
