"""Explanations: why a subtask, taken in a remembered state, leads to the goal (ch. 6.4, 7.4.3).

:func:`simulate` replays a subtask with its action model in the episode's state, then goes on
with what the policy already learned prefers (or, failing that, with the subtask actually done
next), until the goal holds. Every application records which facts it depended on. Then
:func:`backtrace` walks back from the facts that satisfy the goal: a fact present in the start
state is *support*; a fact added by a step pulls in what that step depended on (its model's
conditions, and for every step but the first, the conditions of the rule that proposed it).
The support is all a learned rule needs to test, which is why learned rules transfer.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.schema import Op, Why
from rosie_cli.tasks.planner.operators import Modelled, OperatorSpace, Proposed

Chooser = Callable[[State, list[Proposed], int], Proposed | None]


@dataclass(frozen=True)
class Step:
    op: Op
    modelled: Modelled
    proposal: Proposed | None  # None for the first step (the candidate being explained)


@dataclass
class Explanation:
    steps: list[Step]
    support: list[Fact] = field(default_factory=list)
    absent: list[tuple[Fact, ...]] = field(default_factory=list)
    literal: set[str] = field(default_factory=set)
    #: the steps whose effects the goal was reached through (0: the subtask explained)
    used: set[int] = field(default_factory=set)

    @property
    def through_first(self) -> bool:
        """Whether the goal was reached through what the first step did: if not, the
        simulation reached it whatever that step was, and that explains nothing about it."""
        return 0 in self.used


def simulate(space: OperatorSpace, start: State, first: Op, goal: Sequence[Fact],
             choose: Chooser, max_steps: int, include_first_proposal: bool = False,
             holds: Callable[[State], bool] | None = None,
             tasks: Collection[str] | None = None) -> list[Step] | None:
    """Steps from ``start`` beginning with ``first`` until ``goal`` holds (or ``holds`` says
    it does), or None. ``tasks``: the tasks ``choose`` can choose subtasks of (None: any),
    the only ones whose proposals are matched."""
    if holds is None:
        def holds(state: State) -> bool:
            return all(g in state for g in goal)
    state = start
    steps: list[Step] = []
    first_proposal = _proposal_of(space, start, first) if include_first_proposal else None
    if include_first_proposal and first_proposal is None:
        return None
    modelled = space.model(state, first)
    if modelled is None:
        return None
    steps.append(Step(first, modelled, first_proposal))
    state = modelled.application.state
    while not holds(state):
        if len(steps) >= max_steps:
            return None
        candidates = [p for p in space.proposals(state, tasks) if space.has_model(p.op)]
        chosen = choose(state, candidates, len(steps))
        if chosen is None:
            return None
        modelled = space.model(state, chosen.op)
        if modelled is None or modelled.application.state == state:
            return None
        steps.append(Step(chosen.op, modelled, chosen))
        state = modelled.application.state
    return steps


def _proposal_of(space: OperatorSpace, state: State, op: Op) -> Proposed | None:
    return next((p for p in space.proposals(state, (op.task,)) if p.op == op), None)


def backtrace(start: State, steps: list[Step], goal: Sequence[Fact],
              goal_context: dict[Fact, Fact], deleted: Sequence[Fact] = ()) -> Explanation:
    """The support in ``start`` of the goal facts reached by ``steps``.

    A fact a step needed comes from the last earlier step that added it, or else from the
    start state. ``goal_context`` maps each goal fact to the context fact that stated it
    (``^goal(...)``), which joins the support: the learned rule must test that this is the goal.
    ``deleted``: facts of the start state the goal needed gone (a negative goal, 8.1.3); each is
    support, and so is what the step that deleted it depended on.
    """
    explanation = Explanation(steps)
    adders: dict[Fact, list[int]] = {}
    for index, step in enumerate(steps):
        for f in step.modelled.application.added:
            adders.setdefault(f, []).append(index)
    end = len(steps)
    pending: list[tuple[Fact, int]] = []
    for g in goal:
        pending.append((g, end))
        if g in goal_context:
            pending.append((goal_context[g], end))
    done_steps: set[int] = set()
    _deletions(steps, deleted, explanation, done_steps, pending)
    seen: set[tuple[Fact, int]] = set()
    while pending:
        item = pending.pop()
        if item in seen:
            continue
        seen.add(item)
        f, before = item
        origin = max((i for i in adders.get(f, ()) if i < before), default=None)
        if origin is None:
            if f in start and f not in explanation.support:
                explanation.support.append(f)
            continue
        explanation.literal.update(_effect_constants(steps[origin], f))
        why = steps[origin].modelled.application.added[f]
        _through(steps, origin, why, explanation, done_steps, pending)
    explanation.support.sort()
    return explanation


def _deletions(steps: list[Step], deleted: Sequence[Fact], explanation: Explanation,
               done_steps: set[int], pending: list[tuple[Fact, int]]) -> None:
    """Each start fact the goal needed gone is support, and so is what the step that deleted
    it depended on (a negative goal)."""
    for f in deleted:
        origin = next((i for i, s in enumerate(steps) if f in s.modelled.application.deleted),
                      None)
        pending.append((f, 0))
        if origin is not None:
            why = steps[origin].modelled.application.deleted[f]
            _through(steps, origin, why, explanation, done_steps, pending)


def _through(steps: list[Step], origin: int, why: Why, explanation: Explanation,
             done: set[int], pending: list[tuple[Fact, int]]) -> None:
    """A fact the goal needed came from (or was taken away by) step ``origin``: what the step
    needed for that, and, once per step, what the step itself needed."""
    explanation.used.add(origin)
    pending.extend((p, origin) for p in why.present)
    explanation.absent.extend(why.absent)
    if origin not in done:
        done.add(origin)
        pending.extend((p, origin) for p in _step_dependencies(steps[origin], explanation))


def _effect_constants(step: Step, added: Fact) -> set[str]:
    """Constants the step's model put into a fact it added (the press of the cooler's button
    makes a mug contain *water*): the learned rule must keep them, not make them variables."""
    out: set[str] = set()
    for effect in step.modelled.rule.effects:
        for template in effect.add:
            if template.name == added.name and len(template.args) == len(added.args):
                out.update(t for t, a in zip(template.args, added.args, strict=True)
                           if not is_var(t) and t == a)
    return out


def _step_dependencies(step: Step, explanation: Explanation) -> list[Fact]:
    why = step.modelled.why
    if step.proposal is not None:
        why = why + step.proposal.why
        explanation.literal.update(_constants_matched(step.proposal.rule.op, step.op))
    explanation.absent.extend(why.absent)
    return list(why.present)


def _constants_matched(template: Op | None, ground: Op) -> set[str]:
    """Relation names a rule's template fixed as constants (so they must stay constants)."""
    if template is None:
        return set()
    return {t.relation for t, g in zip(template.args, ground.args, strict=False)
            if t.relation and not is_var(t.relation) and t.relation == g.relation}


def why_of_goal_context(context: list[Fact]) -> dict[Fact, Fact]:
    """Map each ``^goal(name, args...)`` context fact to the goal fact it states."""
    out: dict[Fact, Fact] = {}
    for c in context:
        if c.name == "^goal" and c.args:
            out[Fact(c.args[0], c.args[1:])] = c
    return out


__all__ = ["Explanation", "Step", "Why", "backtrace", "simulate", "why_of_goal_context"]
