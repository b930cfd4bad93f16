"""Tasks begun and abandoned before anything was taught (issue: an abandoned task with nothing
taught is not kept): a new verb's task whose goal graph is still empty, with no rule learned
from it and no other task using it as a step, is forgotten when the person stops it."""

from __future__ import annotations

from collections.abc import Iterable

from rosie_cli.memory.procedural import Rule, RuleStore
from rosie_cli.tasks.tcn import NodeKind, TaskConceptNetwork


def untaught(handles: Iterable[str], tcns: dict[str, TaskConceptNetwork],
             rules: RuleStore) -> list[str]:
    """Those of the tasks with nothing taught: learned (not innate), no goal in the graph, no
    learned rule about them, and not a step of another task."""
    out = []
    for handle in dict.fromkeys(handles):
        tcn = tcns.get(handle)
        if tcn is None or tcn.innate or next(tcn.nodes_of(NodeKind.GOAL), None) is not None:
            continue
        if rules_about(rules, handle):
            continue
        if any(op.task == handle for other in tcns.values() if other is not tcn
               for _, op in other.subtasks()):
            continue
        out.append(handle)
    return out


def rules_about(rules: RuleStore, handle: str) -> list[Rule]:
    """The learned rules of a task (in it, or proposing it)."""
    return [r for r in rules.learned()
            if handle in (r.task, r.op.task if r.op is not None else None)]


def taught_tasks(tcns: dict[str, TaskConceptNetwork]) -> dict[str, TaskConceptNetwork]:
    """The learned tasks something was taught for (a new task's empty network is not yet
    knowledge: stopped, it is not kept)."""
    return {h: t for h, t in tcns.items()
            if not t.innate and t.has_goal()}
