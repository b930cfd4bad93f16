"""Opportunistic tasks at a decision point (ch. 9.4.4): the first task an opportunistic rule
proposes now, for a situation not seized before and a task not already being done."""

from __future__ import annotations

from collections.abc import Set

from rosie_cli.memory.procedural import RuleKind
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.runtime import Runtime


def opportunity(rt: Runtime, seized: Set[Op], doing: Set[Op]) -> Op | None:
    rules = rt.rules.of_kind(RuleKind.OPPORTUNISTIC)
    if not rules:
        return None
    state = rt.memory.state()
    for rule in rules:
        assert rule.op is not None
        for bindings in rule.matches(state):
            op = rule.op.substitute(bindings)
            if op.variables() or op in seized or op in doing:
                continue
            rt.rules.note_fired(rule)
            return op
    return None
