"""Learning by explanation: turning explanations and TCN knowledge into rules (ch. 6.4, 7.4).

- Policy rules, retrospectively and incrementally: for each subtask done under a goal, last
  first, from the episode of the state it began in (so earlier subtasks can lean on the policy
  just learned for later ones, and a model that does not predict the whole experience still
  explains each step).
- Task preconditions and, from the goal, the action model of a learned one-goal task, so it can
  be a step in plans for other tasks.
Every rule is variablized: entity handles become variables, consistently; a relation name that
came from a task argument becomes a variable unless a rule in the explanation fixed it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from rosie_cli.memory.facts import SELF, Fact, State, is_var
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import ContextPredicate, is_context
from rosie_cli.tasks.explain import Explanation, Step, backtrace, simulate
from rosie_cli.tasks.operators import OperatorSpace, Proposed


@dataclass(frozen=True)
class Episode:
    """A remembered decision: the state (world + task context) and the subtask chosen."""

    state: State
    op: Op | None
    policy_chosen: bool = False


class Variablizer:
    """Consistent renaming of entity handles (and free relation names) to variables."""

    def __init__(self, entities: frozenset[str], op: Op, literal: set[str]) -> None:
        self.entities = entities
        self.literal = literal
        self.names: dict[str, str] = {}
        self.relations = {a.relation for a in op.args if a.relation} - literal
        for a in op.args:
            self._name(a.value, "?o" if a.role == "arg1" else "?d")
            if a.relation in self.relations:
                self._name(a.relation, "?r")

    def _name(self, symbol: str, preferred: str) -> None:
        if symbol in self.names or symbol == SELF:
            return
        taken = set(self.names.values())
        name, n = preferred, 1
        while name in taken:
            n += 1
            name = f"{preferred}{n}"
        self.names[symbol] = name

    def term(self, symbol: str) -> str:
        if symbol in self.names:
            return self.names[symbol]
        if symbol in self.entities and symbol != SELF:
            self._name(symbol, "?x")
            return self.names[symbol]
        return symbol

    def fact(self, f: Fact) -> Fact:
        args = tuple(self.term(a) if (a in self.entities or a in self.names) else a
                     for a in f.args)
        if is_context(f.name):
            return Fact(f.name, args)
        return Fact(f.name, tuple(self.term(a) if a in self.entities else a for a in f.args))

    def op(self, op: Op) -> Op:
        return Op(op.task, tuple(Arg(a.role, self.term(a.value),
                                     self.term(a.relation) if a.relation in self.names
                                     else a.relation) for a in op.args))


def explain_subtask(space: OperatorSpace, episode: Episode, goal: Sequence[Fact],
                    later: Sequence[Op], max_steps: int) -> Explanation | None:
    """Explain the episode's subtask: simulate it, then follow the policy (or what was done)."""
    assert episode.op is not None
    steps = simulate(space, episode.state, episode.op, goal, _chooser(space, later), max_steps)
    if steps is None:
        return None
    return backtrace(episode.state, steps, goal, _goal_context(episode.state))


def policy_rule(task: str, goal_handle: str, explanation: Explanation,
                entities: frozenset[str]) -> Rule:
    first = explanation.steps[0].op
    v = Variablizer(entities, first, explanation.literal)
    op = v.op(first)
    positive = tuple(sorted({v.fact(f) for f in explanation.support}))
    negated = _negations(explanation, v)
    return Rule(RuleKind.POLICY, f"policy*{task}*{goal_handle}*{first.task}*1",
                Condition(positive, negated), task=task, goal=goal_handle, op=op)


def explain_task(space: OperatorSpace, start: State, goal: Sequence[Fact],
                 executed: Sequence[Op], max_steps: int) -> Explanation | None:
    """Explain a whole task from its start state, its first subtask's proposal included."""
    if not executed:
        return None
    steps = simulate(space, start, executed[0], goal, _chooser(space, executed[1:]),
                     max_steps, include_first_proposal=True)
    if steps is None:
        return None
    return backtrace(start, steps, goal, _goal_context(start))


def precondition_rule(task_op: Op, explanation: Explanation, entities: frozenset[str]) -> Rule:
    """A task-proposal rule: the support of the whole task, minus the task's own context."""
    literal = explanation.literal | _relations_fixed_by(explanation.steps)
    v = Variablizer(entities, task_op, literal)
    op = v.op(task_op)
    positive = tuple(sorted({v.fact(f) for f in explanation.support if not is_context(f.name)}))
    negated = _negations(explanation, v)
    return Rule(RuleKind.TASK_PROPOSAL, f"propose*{task_op.task}*1",
                Condition(positive, negated), op=op)


def _relations_fixed_by(steps: Iterable[Step]) -> set[str]:
    """Relations that the proposal of the first step fixed (it is part of the explanation)."""
    out: set[str] = set()
    for step in steps:
        if step.proposal is not None and step.proposal.rule.op is not None:
            for t, g in zip(step.proposal.rule.op.args, step.op.args, strict=False):
                if t.relation and not is_var(t.relation) and t.relation == g.relation:
                    out.add(t.relation)
    return out


def _negations(explanation: Explanation, v: Variablizer) -> tuple[tuple[Fact, ...], ...]:
    out: list[tuple[Fact, ...]] = []
    for conj in explanation.absent:
        renamed = tuple(v.fact(f) for f in conj)
        if renamed not in out:
            out.append(renamed)
    return tuple(sorted(out))


def _goal_context(state: State) -> dict[Fact, Fact]:
    return {Fact(c.args[0], c.args[1:]): c for c in state.named(ContextPredicate.GOAL.value)}


def _chooser(space: OperatorSpace, later: Sequence[Op]):  # type: ignore[no-untyped-def]
    """Choose the next simulated step: what a policy prefers, else what was actually done."""
    def choose(state: State, candidates: list[Proposed], index: int) -> Proposed | None:
        preferred = space.preferred(state, candidates)
        if preferred:
            return preferred[0][0]
        wanted = later[index - 1] if 0 < index <= len(later) else None
        return next((c for c in candidates if c.op == wanted), None)
    return choose
