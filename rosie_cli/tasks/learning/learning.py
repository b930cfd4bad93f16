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

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from rosie_cli.memory.facts import SELF, Fact, State
from rosie_cli.memory.matcher import Condition, match_all
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import ContextPredicate, is_context
from rosie_cli.tasks.ends import END_ROLES
from rosie_cli.tasks.goaltest import GoalTest, avoided, goal_as_it_fits
from rosie_cli.tasks.learning.explain import Explanation, Step, backtrace, simulate
from rosie_cli.tasks.planner.operators import OperatorSpace, Proposed
from rosie_cli.tasks.sources import source_fact
from rosie_cli.tasks.tcn import GoalMode


@dataclass(frozen=True)
class Episode:
    """A remembered decision: the state (world + task context) and the subtask chosen."""

    state: State
    op: Op | None
    policy_chosen: bool = False


class Variablizer:
    """Consistent renaming of entity handles (and free relation names) to variables.

    ``seeds`` names the arguments of a task first (``?o``, ``?r``, ``?d`` by role), so rules
    read the same way as the task: any other entity becomes ``?x``, ``?x2``...
    """

    def __init__(self, entities: frozenset[str], seeds: Sequence[Arg], free_relations: set[str],
                 literal: set[str]) -> None:
        self.entities = entities
        self.names: dict[str, str] = {}
        self.relations = free_relations - literal
        for a in seeds:
            if a.value in literal:  # a constant the explanation fixed ("with water")
                continue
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
        if symbol not in self.names and symbol != SELF and (
                symbol in self.entities or symbol in self.relations):
            self._name(symbol, "?r" if symbol in self.relations else "?x")
        return self.names.get(symbol, symbol)

    def fact(self, f: Fact) -> Fact:
        """World facts keep their predicate name; arguments (and the relation named inside a
        context fact) are renamed."""
        return Fact(f.name, tuple(self.term(a) for a in f.args))

    def op(self, op: Op) -> Op:
        return Op(op.task, tuple(Arg(a.role, self.term(a.value),
                                     self.term(a.relation) if a.relation else "")
                                 for a in op.args))


def _context_args(state: State) -> list[Arg]:
    """The task's own arguments, read back from its context facts."""
    out = []
    for f in state.named(ContextPredicate.ARG1.value):
        out.append(Arg("arg1", f.args[0]))
    for f in state.named(ContextPredicate.ARG2.value):
        out.append(Arg("arg2", f.args[-1], f.args[0] if len(f.args) == 2 else ""))
    return out


def explain_subtask(space: OperatorSpace, episode: Episode, goal: Sequence[Fact],
                    later: Sequence[Op], max_steps: int,
                    test: GoalTest | None = None) -> Explanation | None:
    """Explain the episode's subtask: simulate it, then follow the policy (or what was done).
    With ``test``, the goal as it was chosen: an imagined argument may turn out to be another
    entity on the simulated path than it was in the experience (ch. 7.4.3)."""
    assert episode.op is not None
    view = goal_as_it_fits if test is not None else None
    holds = test.holds if test is not None else None
    steps = simulate(space, episode.state, episode.op, goal,
                     _chooser(space, later, view, holds or _holding(goal)), max_steps,
                     holds=holds, tasks=_choosable(space, later))
    if steps is None:
        return None
    return _trace(episode.state, steps, goal, test)


def _trace(start: State, steps: list[Step], goal: Sequence[Fact],
           test: GoalTest | None) -> Explanation:
    """Backtrace from the goal as ``test`` says it was reached: the facts that hold at the end,
    or (a negative goal, 8.1.3) the things the steps cleared away, through the deletions."""
    end = steps[-1].modelled.application.state
    if test is None:
        return backtrace(start, steps, goal, _goal_context(start))
    if test.mode is GoalMode.AVOID:
        cleared = _first_cleared(steps, avoided(test.facts, start, end))
        deleted = [f for f in cleared if f not in end]
        return backtrace(start, steps, [*test.facts, *cleared], _goal_context(start), deleted)
    return backtrace(start, steps, test.witness(end), _goal_context(start))


def _first_cleared(steps: list[Step], cleared: list[tuple[Fact, ...]]) -> tuple[Fact, ...]:
    """Of the things the steps cleared away, the one cleared first: what this subtask helped
    to clear next (one at a time, as the search plans it), so the rule is about one thing and
    not about how many there were."""
    def when(instance: tuple[Fact, ...]) -> int:
        return min((i for i, s in enumerate(steps) for f in instance
                    if f in s.modelled.application.deleted), default=len(steps))
    return min(cleared, key=when, default=())


def policy_rule(task: str, goal_handle: str, episode: Episode, explanation: Explanation,
                entities: frozenset[str]) -> Rule:
    first = explanation.steps[0].op
    seeds = _context_args(episode.state)
    # an end clause's predicate is what the step brings about, not a relation to vary
    free = {a.relation for a in (*seeds, *first.args) if a.relation and a.role not in END_ROLES}
    v = Variablizer(entities, seeds, free, explanation.literal)
    op = v.op(first)
    positive = tuple(sorted({v.fact(f) for f in explanation.support}))
    negated = _negations(explanation, v, episode.state)
    return Rule(RuleKind.POLICY, f"policy*{task}*{goal_handle}*{first.task}*1",
                Condition(positive, negated), task=task, goal=goal_handle, op=op)


def explain_task(space: OperatorSpace, start: State, goal: Sequence[Fact],
                 executed: Sequence[Op], max_steps: int,
                 test: GoalTest | None = None) -> Explanation | None:
    """Explain a whole task from its start state, its first subtask's proposal included
    (``test``: a negative goal's, explained through what it cleared away)."""
    if not executed:
        return None
    steps = simulate(space, start, executed[0], goal, _chooser(space, executed[1:]),
                     max_steps, include_first_proposal=True,
                     holds=test.holds if test is not None else None,
                     tasks=_choosable(space, executed[1:]))
    if steps is None:
        return None
    return _trace(start, steps, goal, test)


def precondition_rule(task_op: Op, explanation: Explanation, entities: frozenset[str]) -> Rule:
    """A task-proposal rule: the support of the whole task, minus the task's own context and
    what starting it makes believed (a thing fetched "from the supply room" is in it)."""
    free = {a.relation for a in task_op.args if a.relation}
    v = Variablizer(entities, task_op.args, free, explanation.literal)
    op = v.op(task_op)
    started = source_fact(task_op)
    positive = tuple(sorted({v.fact(f) for f in explanation.support
                             if not is_context(f.name) and f != started}))
    negated = _negations(explanation, v)
    return Rule(RuleKind.TASK_PROPOSAL, f"propose*{task_op.task}*1",
                Condition(positive, negated), op=op)


def _negations(explanation: Explanation, v: Variablizer,
               start: State | None = None) -> tuple[tuple[Fact, ...], ...]:
    """The absence tests the explanation relied on, that held in the start state too (one
    that held only after an earlier step changed things is that step's doing)."""
    out: list[tuple[Fact, ...]] = []
    present = {a for f in start for a in f.args} if start is not None else None
    for conj in explanation.absent:
        if start is not None and next(match_all(conj, start), None) is not None:
            continue
        if present is not None and any(a in v.entities and a not in present
                                       for f in conj for a in f.args):
            continue  # about something a later step brings about: nothing to test now
        local = {t: f"?_{t[1:]}" for f in conj for t in f.variables()}
        renamed = tuple(v.fact(f.substitute(local)) for f in conj)
        if renamed not in out:
            out.append(renamed)
    return tuple(sorted(out))


def _goal_context(state: State) -> dict[Fact, Fact]:
    return {Fact(c.args[0], c.args[1:]): c for c in state.named(ContextPredicate.GOAL.value)}


def _holding(goal: Sequence[Fact]) -> Callable[[State], bool]:
    return lambda state: all(g in state for g in goal)


def _chooser(space: OperatorSpace, later: Sequence[Op],
             view: Callable[[State], State] | None = None,
             holds: Callable[[State], bool] | None = None):
    """Choose the next simulated step: what a policy prefers (in the state as ``view`` shows
    it to policies; of several, one whose model reaches the goal, as the executor does),
    else what was actually done."""
    def choose(state: State, candidates: list[Proposed], index: int) -> Proposed | None:
        preferred = space.preferred(view(state) if view is not None else state, candidates)
        if len(preferred) > 1 and holds is not None:
            finishing = [p for p, _ in preferred if _reaches(space, state, p.op, holds)]
            if finishing:
                return finishing[0]
        if preferred:
            return preferred[0][0]
        # what was done next, or, if the simulated state makes that unneeded or not
        # possible (the experience diverged from the models), what was done after it
        proposed = {c.op: c for c in candidates}
        done = [op for op in later[max(index - 1, 0):] if op not in chosen]
        found = next((proposed[op] for op in done if op in proposed), None)
        if found is not None:
            chosen.append(found.op)
        return found
    chosen: list[Op] = []
    return choose


def _choosable(space: OperatorSpace, later: Sequence[Op]) -> frozenset[str]:
    """The tasks :func:`_chooser` chooses subtasks of: what a policy prefers, what was done."""
    return space.policy_tasks() | {op.task for op in later}


def _reaches(space: OperatorSpace, state: State, op: Op, holds: Callable[[State], bool]) -> bool:
    modelled = space.model(state, op)
    return modelled is not None and holds(modelled.application.state)
