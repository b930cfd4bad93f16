"""Procedural memory: rules as data, indexed by the context they apply in.

A rule's *context* is the task (and goal) it belongs to, so a decision only looks at the few
rules of the current task and goal; task proposals and action models are indexed by the task
they propose or model. Rules are named stably (``policy*move1*move1goal1*pick-up1*1``) and
deduplicated by a canonical form, so the same learning never adds a rule twice and two dumps of
the same knowledge are identical.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field, replace
from enum import StrEnum

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.schema import Effect, Op, unify_op


class RuleKind(StrEnum):
    GOAL_ELABORATION = "goal-elaboration"
    SELECT_NEXT_GOAL = "select-next-goal"
    SUBTASK_PROPOSAL = "subtask-proposal"
    POLICY = "policy"
    TASK_PROPOSAL = "task-proposal"
    ACTION_MODEL = "action-model"
    #: "Whenever you see a fire, then raise a fire-alarm." (ch. 9.4.4): at any decision point
    OPPORTUNISTIC = "opportunistic"


#: Kinds indexed by the task they propose or model rather than by the task they run in.
GLOBAL_KINDS = frozenset({RuleKind.TASK_PROPOSAL, RuleKind.ACTION_MODEL})


@dataclass(frozen=True)
class Rule:
    """IF ``condition`` (in the context ``task``/``goal``) THEN the kind's action.

    - goal-elaboration: the current goal is ``desired``;
    - select-next-goal: the next goal is ``next_goal``;
    - subtask-proposal / task-proposal: propose ``op``;
    - policy: prefer the proposed candidate that unifies with ``op``;
    - action-model: applying ``op`` (in simulation) has ``effects``.
    """

    kind: RuleKind
    name: str
    condition: Condition = field(default_factory=Condition)
    task: str | None = None
    goal: str | None = None
    op: Op | None = None
    desired: tuple[Fact, ...] = ()
    next_goal: str | None = None
    effects: tuple[Effect, ...] = ()
    innate: bool = False
    #: Among preferred candidates, higher priorities are chosen first (innate strategies).
    priority: int = 0

    @property
    def index_key(self) -> tuple[RuleKind, str | None, str | None]:
        if self.kind in GLOBAL_KINDS:
            return (self.kind, self.op.task if self.op else None, None)
        return (self.kind, self.task, self.goal)

    def matches(self, state: State, op: Op | None = None) -> Iterator[dict[str, str]]:
        """Bindings under which the rule fires; for policies and models, for candidate ``op``."""
        start: dict[str, str] = {}
        if op is not None:
            if self.op is None:
                return
            unified = unify_op(self.op, op)
            if unified is None:
                return
            start = unified
        yield from match(self.condition, state, start)


@dataclass
class RuleStore:
    """All rules, innate and learned, with firing counts."""

    _rules: dict[str, Rule] = field(default_factory=dict)
    _index: dict[tuple[RuleKind, str | None, str | None], list[Rule]] = field(
        default_factory=dict)
    _canonical: dict[str, str] = field(default_factory=dict)
    _by_kind: dict[RuleKind, list[Rule]] = field(default_factory=dict)
    fired: dict[str, int] = field(default_factory=dict)

    def add(self, rule: Rule) -> Rule | None:
        """Add a rule; returns it under its final name, or None if an equal rule exists."""
        key = canonical(rule)
        if key in self._canonical:
            return None
        if rule.name in self._rules:
            rule = replace(rule, name=self.fresh_name(rule.name.rsplit("*", 1)[0]))
        self._rules[rule.name] = rule
        self._canonical[key] = rule.name
        self._index.setdefault(rule.index_key, []).append(rule)
        self._by_kind.setdefault(rule.kind, []).append(rule)
        return rule

    def remove(self, name: str) -> None:
        """Forget a rule (its goal graph changed: a goal was inserted before another)."""
        rule = self._rules.pop(name, None)
        if rule is None:
            return
        self._canonical = {k: v for k, v in self._canonical.items() if v != name}
        self._index[rule.index_key] = [r for r in self._index[rule.index_key] if r is not rule]
        self._by_kind[rule.kind] = [r for r in self._by_kind[rule.kind] if r is not rule]

    def fresh_name(self, stem: str) -> str:
        number = 1
        while f"{stem}*{number}" in self._rules:
            number += 1
        return f"{stem}*{number}"

    def get(self, kind: RuleKind, task: str | None, goal: str | None = None) -> list[Rule]:
        return self._index.get((kind, task, goal), [])

    def of_kind(self, kind: RuleKind) -> list[Rule]:
        """Every rule of a kind, in the order added."""
        return self._by_kind.get(kind, [])

    def note_fired(self, rule: Rule) -> None:
        self.fired[rule.name] = self.fired.get(rule.name, 0) + 1

    def __iter__(self) -> Iterator[Rule]:
        return iter(sorted(self._rules.values(), key=lambda r: r.name))

    def __len__(self) -> int:
        return len(self._rules)

    def snapshot(self) -> RuleStore:
        """A copy to go back to (rules are frozen, so copying the indexes is enough)."""
        return RuleStore(dict(self._rules), {k: list(v) for k, v in self._index.items()},
                         dict(self._canonical), {k: list(v) for k, v in self._by_kind.items()},
                         dict(self.fired))

    def restore(self, snapshot: RuleStore) -> None:
        """Go back to what ``snapshot`` held, in place (others keep this store)."""
        self._rules, self._canonical = dict(snapshot._rules), dict(snapshot._canonical)
        self._index = {k: list(v) for k, v in snapshot._index.items()}
        self._by_kind = {k: list(v) for k, v in snapshot._by_kind.items()}
        self.fired = dict(snapshot.fired)

    def learned(self) -> list[Rule]:
        return [r for r in self if not r.innate]

    def extend(self, rules: Iterable[Rule]) -> None:
        for rule in rules:
            self.add(rule)


def canonical(rule: Rule) -> str:
    """A rule's form with its variables renamed in a fixed order (ignores the name).

    Conditions are ordered by their shape (variables blanked), then variables are numbered in
    order of first appearance; two rules that differ only in variable names get one form.
    """
    order: dict[str, str] = {}

    def rename(term: str) -> str:
        return order.setdefault(term, f"?v{len(order)}") if is_var(term) else term

    def render(p: Fact) -> str:
        return str(Fact(rename(p.name), tuple(rename(a) for a in p.args)))

    parts: list[str] = [rule.kind.value, str(rule.task), str(rule.goal), str(rule.next_goal)]
    if rule.op is not None:
        parts.append(rule.op.task + "(" + ",".join(
            f"{a.role}={rename(a.relation)}:{rename(a.value)}" for a in rule.op.args) + ")")
    parts.extend(render(p) for p in sorted(rule.condition.positive, key=_shape))
    for conj in sorted(rule.condition.negated, key=lambda c: [_shape(p) for p in c]):
        parts.append("-{" + " ".join(render(p) for p in conj) + "}")
    parts.extend(f"{rename(a)}!={rename(b)}" for a, b in rule.condition.distinct)
    parts.extend(render(d) for d in rule.desired)
    for e in rule.effects:
        parts.append("+" + " ".join(render(f) for f in e.add))
        parts.append("-" + " ".join(render(f) for f in e.delete))
        if e.when is not None:
            parts.append("@" + " ".join(render(f) for f in e.when.positive))
    return "|".join(parts)


def _shape(p: Fact) -> str:
    return str(Fact("?" if is_var(p.name) else p.name,
                    tuple("?" if is_var(a) else a for a in p.args)))
