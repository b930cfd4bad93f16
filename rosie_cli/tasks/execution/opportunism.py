"""Opportunistic tasks at a decision point (ch. 9.4.4): the first task an opportunistic rule
proposes now, for a situation not seized before and a task not already being done. What the
task is about besides the situation (its ``?d`` variables: "a fire-alarm") is what fits the
rule's description of it in mind, or a new thing of that description."""

from __future__ import annotations

from collections.abc import Set

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import match_all
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Op
from rosie_cli.memory.working import EntityKind, Origin
from rosie_cli.tasks.execution.runtime import Runtime

#: the variables of what an opportunistic task is about besides its situation
OPPORTUNITY_THING = "?d"


def opportunity(rt: Runtime, seized: Set[Op], doing: Set[Op]) -> tuple[Op, Op] | None:
    """The situation seized (the op with its things still described) and the op to start."""
    rules = rt.rules.of_kind(RuleKind.OPPORTUNISTIC)
    if not rules:
        return None
    state = rt.memory.state()
    busy = {op.task for op in doing}
    for rule in rules:
        assert rule.op is not None
        for bindings in rule.matches(state):
            situation = rule.op.substitute(bindings)
            if situation in seized or situation.task in busy or \
                    situation.variables() - _things(rule):
                continue
            rt.rules.note_fired(rule)
            return situation, situation.substitute(_anchored(rt, rule))
    return None


def _things(rule: Rule) -> set[str]:
    return {a for f in rule.desired for a in f.args if a.startswith(OPPORTUNITY_THING)}


def _anchored(rt: Runtime, rule: Rule) -> dict[str, str]:
    """Each thing the task is about: the first in mind that fits its description, else a new
    one (not seen yet)."""
    out: dict[str, str] = {}
    for var in sorted(_things(rule)):
        facts = [f for f in rule.desired if var in f.args]
        found = next(match_all(facts, rt.memory.state()), None)
        if found is not None:
            out[var] = found[var]
            continue
        entity = rt.memory.new_entity(EntityKind.OBJECT, Origin.DESCRIBED)
        for f in facts:
            rt.memory.add_fact(Fact(f.name, tuple(entity.handle if a == var else a
                                                  for a in f.args)))
        rt.memory.unseen_states(entity.handle)
        out[var] = entity.handle
    return out
