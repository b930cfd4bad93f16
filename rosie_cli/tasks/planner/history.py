"""Which history facts (``^executed``) a search keeps: the patterns some rule of its context
or its goal tests (the others are left out of a state's key, ``Expansion.key``, so two
orders of the same steps are one state), found once per rule."""

from __future__ import annotations

from collections.abc import Iterable

from rosie_cli.memory.facts import Fact, is_var
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.tasks.innate.base import EXECUTED
from rosie_cli.tasks.planner.operators import OperatorSpace


def history_tested(rules: Iterable[Rule], goal: Iterable[Fact]) -> tuple[Fact, ...] | None:
    """The history patterns some rule or goal fact tests, each once, in order (None: one tests
    the history of any task, or a fact of any name)."""
    out: dict[Fact, None] = {}
    own = _history_in(goal)
    if own is None:
        return None
    out.update(dict.fromkeys(own))
    for rule in rules:
        tested = _history_of(rule)
        if tested is None:
            return None
        out.update(dict.fromkeys(tested))
    return tuple(out)


#: each rule's history patterns, by identity (the entry keeps the rule, so its identity is not
#: reused while it is here), across searches
_HISTORY: dict[int, tuple[Rule, tuple[Fact, ...] | None]] = {}
_MOST_RULES = 20_000


def _history_of(rule: Rule) -> tuple[Fact, ...] | None:
    """``_history_in`` of the rule's patterns, found once per rule."""
    found = _HISTORY.get(id(rule))
    if found is None or found[0] is not rule:
        if len(_HISTORY) > _MOST_RULES:
            _HISTORY.clear()
        found = _HISTORY[id(rule)] = (rule, _history_in(_patterns(rule)))
    return found[1]


def _history_in(patterns: Iterable[Fact]) -> tuple[Fact, ...] | None:
    """The history patterns among ``patterns``, in order (None: one of any task's history,
    or a pattern of any name)."""
    out: list[Fact] = []
    for p in patterns:
        if is_var(p.name) or (p.name == EXECUTED and (not p.args or is_var(p.args[0]))):
            return None
        if p.name == EXECUTED:
            out.append(p)
    return tuple(out)


def tasks_of(history: tuple[Fact, ...] | None) -> frozenset[str] | None:
    """The tasks whose history the patterns test (None: every task's)."""
    return None if history is None else frozenset(p.args[0] for p in history)


def context_rules(space: OperatorSpace) -> list[Rule]:
    """Every rule a search in ``space`` tests states with: proposals, policies, models."""
    rules = space.rules
    policies = rules.get(RuleKind.POLICY, space.task, space.goal) if space.goal else []
    return [*space.proposal_rules(), *policies, *rules.of_kind(RuleKind.ACTION_MODEL)]


def _patterns(rule: Rule) -> Iterable[Fact]:
    conditions = [rule.condition, *(e.when for e in rule.effects if e.when is not None)]
    for c in conditions:
        yield from c.positive
        for conj in c.negated:
            yield from conj
