"""Compiling the declarative TCN into rules (ch. 6.4.1, 6.4.2, 6.4.5).

The first time the agent needs a learned goal, next-goal edge or subtask, it interprets the TCN
deliberately; the result is compiled into a rule that does the same next time. Slots become
variables: explicit ones are tied to the task's arguments (``^arg1(?o)``), implicit ones keep
their default description (``garbage(?i1)``) and are bound by top-down anchoring.
"""

from __future__ import annotations

from typing import Any

from rosie_cli.memory.facts import Fact, parse_fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.memory.vocabulary import OUTCOMES
from rosie_cli.tasks import conditions
from rosie_cli.tasks.innate.base import executed_fact
from rosie_cli.tasks.innate.communication import description_fact
from rosie_cli.tasks.tcn import (
    ANY,
    NEGATED,
    START,
    TERMINAL,
    GoalMode,
    NodeKind,
    SlotType,
    TaskConceptNetwork,
    is_slot,
)


class SlotVariables:
    """Variable names for a TCN's slots, and the conditions that bind them."""

    def __init__(self, tcn: TaskConceptNetwork) -> None:
        self.tcn = tcn
        self.var: dict[str, str] = {}
        implicit = 0
        for slot in tcn.slots():
            if slot.role == "arg1" and slot.slot_type is SlotType.RELATION:
                self.var[slot.id] = "?a"  # the state of "Keep the door closed."
            elif slot.role == "arg1":
                self.var[slot.id] = "?o"
            elif slot.role is not None:
                self.var[slot.id] = "?r" if slot.slot_type is SlotType.RELATION else "?d"
            else:
                implicit += 1
                self.var[slot.id] = f"?i{implicit}"

    def term(self, term: str) -> str:
        return self.var.get(term, term) if is_slot(term) else term

    def fact(self, f: Fact) -> Fact:
        return Fact(self.term(f.name), tuple(self.term(a) for a in f.args))

    def op(self, template: Op) -> Op:
        return Op(template.task, tuple(Arg(a.role, self.term(a.value), self.term(a.relation))
                                       for a in template.args))

    def binding(self, terms: set[str]) -> tuple[Fact, ...]:
        """Conditions that bind the slots among ``terms``: task arguments and defaults."""
        out: list[Fact] = []
        slots = {s.id: s for s in self.tcn.slots()}
        roles_done: set[str] = set()
        for term in sorted(terms):
            slot = slots.get(term)
            if slot is None:
                continue
            if slot.role is None:
                out += [description_fact(word, self.var[slot.id]) for word in slot.default]
            elif slot.role not in roles_done:
                roles_done.add(slot.role)
                out.append(self._arg_fact(slot.role))
        return tuple(out)

    def _arg_fact(self, role: str) -> Fact:
        terms = [self.var[s.id] for s in self.tcn.slots() if s.role == role]
        return Fact("^" + role, tuple(terms))


def goal_rule(tcn: TaskConceptNetwork, goal: str) -> Rule:
    """The goal-elaboration rule of a goal node."""
    sv = SlotVariables(tcn)
    predicates = tcn.predicates(goal)
    desired = [sv.fact(p) for p in predicates]
    terms = {t for p in predicates for t in (p.name, *p.args)}
    for node in tcn.steps(goal):
        template = tcn.subtask(node)
        desired.append(executed_fact(sv.op(template)))
        terms |= {t for a in template.args for t in (a.value, a.relation)}
    where = tcn.where(goal)  # which things its steps are about ("from the table")
    terms |= {t for f in where for t in f.args}
    return Rule(RuleKind.GOAL_ELABORATION, f"elaborate*{tcn.goal_handle(goal)}*1",
                Condition(sv.binding(terms) + tuple(sv.fact(f) for f in where)),
                task=tcn.handle, goal=tcn.goal_handle(goal),
                desired=tuple(desired))


def next_goal_rules(tcn: TaskConceptNetwork, node: str) -> list[Rule]:
    """One select-next-goal rule per ``next`` edge leaving ``node``."""
    rules = []
    sv = SlotVariables(tcn)
    for target, condition in tcn.successors(node):
        facts, negated = edge_condition(condition)
        terms = {t for f in facts for t in f.args} | \
            {t for conj in negated for f in conj for t in f.args}
        when = Condition(sv.binding(terms) + tuple(sv.fact(f) for f in facts),
                         tuple(tuple(sv.fact(f) for f in conj) for conj in negated))
        rules.append(Rule(RuleKind.SELECT_NEXT_GOAL,
                          f"select*{tcn.goal_handle(node)}*{tcn.goal_handle(target)}*1",
                          when, task=tcn.handle, goal=tcn.goal_handle(node),
                          next_goal=tcn.goal_handle(target)))
    return rules


def edge_condition(condition: Any) -> tuple[tuple[Fact, ...], tuple[tuple[Fact, ...], ...]]:
    """A ``next`` edge's condition as facts that must hold and conjunctions that must not
    (stored as strings: ``utensil($1)``, ``not on($3, $2) and plate($3)``)."""
    held: list[Fact] = []
    negated: list[tuple[Fact, ...]] = []
    for part in condition or ():
        if not isinstance(part, str):
            continue
        if part.startswith(NEGATED):
            negated.append(tuple(parse_fact(p.strip())
                                 for p in part[len(NEGATED):].split(" and ")))
        else:
            held.append(parse_fact(part))
    return tuple(held), tuple(negated)


def subtask_rule(tcn: TaskConceptNetwork, node: str, preconditions: Rule | None) -> Rule:
    """A subtask-proposal rule for a subtask description; includes the subtask's own
    preconditions when one of its task proposals matched (ch. 6.4.2)."""
    sv = SlotVariables(tcn)
    template = tcn.subtask(node)
    op = sv.op(template)
    condition = tcn.subtask_condition(node)
    terms = {t for a in template.args for t in (a.value, a.relation)}
    terms |= {t for c in condition for t in c.args}
    held, groups = conditions.split(condition)
    positive = sv.binding(terms) + tuple(sv.fact(c) for c in held)
    negated: tuple[tuple[Fact, ...], ...] = tuple(tuple(sv.fact(c) for c in g) for g in groups)
    if preconditions is not None and preconditions.op is not None:
        renaming = _rename_to(preconditions.op, op)
        positive += tuple(p.substitute(renaming) for p in preconditions.condition.positive)
        negated += tuple(tuple(p.substitute(renaming) for p in c)
                         for c in preconditions.condition.negated)
    return Rule(RuleKind.SUBTASK_PROPOSAL, f"propose*{tcn.handle}*{op.task}*1",
                Condition(tuple(dict.fromkeys(positive)), negated), task=tcn.handle, op=op)


def _rename_to(source: Op, target: Op) -> dict[str, str]:
    out: dict[str, str] = {}
    for s, t in zip(source.args, target.args, strict=False):
        out[s.value] = t.value
        if s.relation:
            out[s.relation] = t.relation
    return out


def model_rule(tcn: TaskConceptNetwork) -> Rule | None:
    """The action model of a learned one-goal task: its goal, as postconditions (6.4.5)."""
    goals = [n for n in tcn.nodes_of(NodeKind.GOAL)]
    if len(goals) != 1 or not tcn.predicates(goals[0]) or tcn.steps(goals[0]):
        return None
    goal = goals[0]
    if [t for t, _ in tcn.successors(START)] != [goal] or \
            [t for t, _ in tcn.successors(goal)] != [TERMINAL]:
        return None
    sv = SlotVariables(tcn)
    template = Op(tcn.handle, tuple(
        Arg(role, sv.var[slots["value"]], sv.var.get(slots.get("relation", ""), ""))
        for role, slots in _roles(tcn).items()))
    # the implicit arguments it needs (not what it brings about itself: its answer)
    implicit = tuple(description_fact(w, sv.var[s.id]) for s in tcn.slots()
                     if s.implicit and not set(s.default) & OUTCOMES for w in s.default)
    effects = (_goal_effect(tcn, goal, sv),)
    return Rule(RuleKind.ACTION_MODEL, f"model*{tcn.handle}*1", Condition(implicit),
                op=template, effects=effects)


def _goal_effect(tcn: TaskConceptNetwork, goal: str, sv: SlotVariables) -> Effect:
    """What doing the task brings about: its goal facts; for a negative goal (8.1.3), that
    whatever matched its pattern no longer stands in the relation (its description stays)."""
    facts = tuple(sv.fact(p) for p in tcn.predicates(goal))
    if tcn.mode(goal) is not GoalMode.AVOID:
        return Effect(add=facts)
    relation = tuple(f for f in facts if f.args != (ANY,))
    return Effect(delete=relation, when=Condition(facts))


def _roles(tcn: TaskConceptNetwork) -> dict[str, dict[str, str]]:
    out: dict[str, dict[str, str]] = {}
    for (role, part), slot in sorted(tcn.role_slots().items()):
        out.setdefault(role, {})[part] = slot
    return out
