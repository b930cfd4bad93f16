"""Choosing the next subtask (Algorithm 1, line 14): policy, then plan, then search.

Innate policies (perform the motor command once its preconditions hold) come first, then
learned policy rules; if nothing is preferred, the rest of a plan found earlier is followed while
its next step is still proposed; otherwise the planner searches over action models. When that
fails too, there is no choice and the agent must ask.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from enum import StrEnum

from rosie_cli.events import AgentSaid, Searched
from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import IMAGINED, OUTCOMES, is_context
from rosie_cli.tasks.ends import clause_entities
from rosie_cli.tasks.execution.runtime import Runtime
from rosie_cli.tasks.execution.stack import TaskSegment
from rosie_cli.tasks.goaltest import (
    GoalTest,
    description_words,
    goal_entities,
    goal_holds,
    goal_test,
)
from rosie_cli.tasks.innate import BY_HANDLE
from rosie_cli.tasks.innate.base import EXECUTED, Family, executed_fact
from rosie_cli.tasks.planner import Grounding, Outcome, Problem, run_search
from rosie_cli.tasks.planner.expansion import Expansion
from rosie_cli.tasks.planner.ground_proposals import ground_proposals
from rosie_cli.tasks.planner.ground_relevance import ground_relevance
from rosie_cli.tasks.planner.ground_within import GroundLookAhead
from rosie_cli.tasks.planner.history import context_rules, history_tested, tasks_of
from rosie_cli.tasks.planner.operators import OperatorSpace, Proposed, project, relevant_entities
from rosie_cli.tasks.planner.reachable import (
    LookAhead,
    relaxed_look_ahead,
    relaxed_steps,
    relaxed_within,
)
from rosie_cli.tasks.planner.relevance import relevance
from rosie_cli.tasks.tcn import GoalMode


class How(StrEnum):
    INNATE = "innate"
    POLICY = "policy"
    PLAN = "plan"
    SEARCH = "search"
    INSTRUCTED = "instructed"
    PROCEDURE = "procedure"
    #: a step of a procedural goal or to-do list (the goal is to have done it), possible now
    STEP = "step"


@dataclass(frozen=True)
class Choice:
    op: Op
    how: How
    #: the policy that preferred it (an innate strategy or one learned)
    rule: str | None = None


class Decider:
    def __init__(self, runtime: Runtime) -> None:
        self.rt = runtime

    def space(self, segment: TaskSegment) -> OperatorSpace:
        return OperatorSpace(self.rt.rules, segment.task, segment.goal_handle,
                             (*segment.outer, segment.op), self.rt.config.match_every_proposal)

    def choose(self, segment: TaskSegment) -> Choice | None:
        began = time.perf_counter()
        try:
            return self._choose(segment)
        finally:
            self.rt.decision_stats.record(time.perf_counter() - began)

    def _choose(self, segment: TaskSegment) -> Choice | None:
        state = self.rt.state_with(segment.context())
        space = self.space(segment)
        limit = self.rt.config.max_failures
        circle = segment.done_from.get(self.rt.memory.state(), set())
        candidates = [c for c in space.proposals(state, _deciding(segment, space))
                      if segment.failures.get(c.op, 0) < limit and c.op not in circle]
        instructed = segment.instructed
        step = _step(segment, state, candidates)
        if step is not None and instructed is None:
            return Choice(step, How.STEP)
        if instructed is not None and any(c.op == instructed for c in candidates):
            return Choice(instructed, How.INSTRUCTED)
        preferred = space.preferred(state, candidates)
        if preferred:
            chosen, rule = max(preferred, key=lambda pr: (
                pr[1].innate, pr[1].priority, self._finishes(segment, space, state, pr[0].op),
                -segment.executed.count(pr[0].op)))
            self.rt.rules.note_fired(rule)
            return Choice(chosen.op, How.INNATE if rule.innate else How.POLICY, rule.name)
        ops = {c.op for c in candidates}
        if segment.plan and segment.plan[0] in ops:
            return Choice(segment.plan.pop(0), How.PLAN)
        segment.plan.clear()
        plan = self.search(segment, space, state)
        if plan:
            segment.plan = list(plan[1:])
            return Choice(plan[0], How.SEARCH)
        if instructed is not None and segment.failures.get(instructed, 0) < limit:
            return Choice(instructed, How.INSTRUCTED)
        return None

    def _finishes(self, segment: TaskSegment, space: OperatorSpace, state: State,
                  op: Op) -> bool:
        """Whether doing ``op`` reaches the goal, as its action model predicts: of learned
        steps that apply at once, the one that finishes comes first (then one not done yet
        under this goal: a policy that still holds after its step was done would do it
        again)."""
        modelled = space.model(state, op)
        return modelled is not None and goal_holds(segment.desired, modelled.application.state,
                                                   segment.mode)

    def _imaginable(self, state: State, seeds: set[str]) -> bool:
        """Whether something could come to fit each imagined argument of the goal: each word
        of its description holds of something already, or some action model can make it
        hold. If not ("the starting location" before anything was remembered as one), no
        search can succeed, and the agent does not spend one finding that out."""
        added = {f.name for r in self.rt.rules.of_kind(RuleKind.ACTION_MODEL)
                 for e in r.effects for f in e.add}
        for handle in seeds:
            if Fact(IMAGINED, (handle,)) not in state:
                continue
            for word in description_words(state, handle):
                held = any(f.args[0] != handle for f in state.named(word) if len(f.args) == 1)
                if not held and word not in added:
                    return False
        return True

    def search(self, segment: TaskSegment, space: OperatorSpace, state: State) -> tuple[Op, ...]:
        """A plan from here; if there is none with what is in mind, one with what was seen
        elsewhere that could be an imagined argument (the drinks in the kitchen, for the
        desired drink), which is brought back to mind for it (and put out of mind if there
        is still none)."""
        seeds = goal_entities(segment.desired, state, segment.mode) | set(segment.op.entities())
        if not self._imaginable(state, seeds):
            return ()
        plan, outcome = self._search(segment, space, state, seeds)
        if outcome is not Outcome.EXHAUSTED or self.rt.mind is None:
            return plan
        recalled: list[str] = []
        for handle in sorted(h for h in seeds if Fact(IMAGINED, (h,)) in state):
            words = frozenset(description_words(state, handle, mental=False))
            if words:
                recalled += self.rt.mind.rooms.recollect(words)
        if not recalled:
            return ()
        plan, outcome = self._search(segment, space, self.rt.state_with(segment.context()),
                                     seeds)
        if outcome is not Outcome.FOUND:
            self.rt.mind.rooms.forget(recalled)
        return plan

    def _search(self, segment: TaskSegment, space: OperatorSpace, state: State,
                seeds: set[str]) -> tuple[tuple[Op, ...], Outcome]:
        seeds = seeds | _fitting_imagined(state, seeds) | _thoughts(state) | \
            _regressed(self.rt.rules.of_kind(RuleKind.ACTION_MODEL), segment.desired, state) | \
            clause_entities(space.proposal_rules(), segment.desired, state)
        handles = self.rt.entity_handles()
        focus = relevant_entities(state, (s for s in seeds if s in handles))
        start = project(state, focus, handles)
        failed = {op for op, n in segment.failures.items() if n >= self.rt.config.max_failures}
        circle = segment.done_from.get(self.rt.memory.state(), set())
        test = goal_test(segment.desired, start, segment.mode)
        holds = test.progress(start)
        depth, deleting = self.rt.config.limits.max_depth, segment.mode is GoalMode.AVOID
        began = time.perf_counter()
        reached = relaxed_look_ahead(space, start, holds, depth, deleting=deleting)
        if reached.steps is None:
            return (), Outcome.EXHAUSTED  # no plan can do it: no search needed to know
        problem = _problem(segment, space, (start, reached), test, (failed, circle), depth,
                           self.rt.interrupted)
        problem = replace(problem, prepared_s=time.perf_counter() - began)
        result = run_search(self.rt.config.search, problem, self.rt.config.limits)
        self.rt.last_search = (segment.task, problem, result)
        self.rt.search_stats.record(result.expanded, result.elapsed_s)
        if result.outcome is Outcome.TIMEOUT and self.rt.voice is not None:
            self.rt.events.emit(AgentSaid(self.rt.voice.searched_too_long(result.elapsed_s,
                                                                          result.expanded)))
        plan = tuple(self.rt.label(o) for o in result.plan)
        self.rt.events.emit(Searched(segment.task, result.outcome.value, result.expanded,
                                     result.elapsed_s, plan))
        return (result.plan if result.outcome is Outcome.FOUND else ()), result.outcome


def _deciding(segment: TaskSegment, space: OperatorSpace) -> frozenset[str]:
    """The tasks whose proposals can make the decision without a search: those a policy of
    the goal prefers, the steps the goal is to have done, the task instructed, the plan's
    next step. A search matches every proposal in its own states, so the decision needs no
    other proposal in this one (a learned task proposed for every pair of things, in every
    context, is matched only where it can be chosen)."""
    tasks = set(space.policy_tasks())
    tasks.update(d.args[0] for d in segment.desired if d.name == EXECUTED and d.args)
    if segment.instructed is not None:
        tasks.add(segment.instructed.task)
    if segment.plan:
        tasks.add(segment.plan[0].task)
    return frozenset(tasks)


def _within(space: OperatorSpace, ahead: GroundLookAhead, holds: Callable[[State], bool],
            deleting: bool, task_after: Callable[[str], int | None]
            ) -> Callable[[State, int], bool]:
    """``Problem.within``: by the relaxed look-ahead from the state, each round with only the
    tasks a shortest plan can have there (``task_after``, as ``Relevance.task_after``); over
    the search's ground proposals and models (``ahead``) where it is exact."""

    def within(state: State, steps: int) -> bool:
        found = ahead.within(state, holds, steps, task_after, deleting)
        if found is None:
            return relaxed_within(space, state, holds, steps, task_after, deleting=deleting)
        return found
    return within


def _problem(segment: TaskSegment, space: OperatorSpace, states: tuple[State, LookAhead],
             test: GoalTest, barred: tuple[set[Op], set[Op]], depth: int,
             interrupted: Callable[[], bool]) -> Problem:
    """The planning problem of reaching the segment's goal from the start (``states``: it and
    the relaxed look-ahead of ``depth`` rounds, with its state and what the proposals match
    there; ``barred``: the ops that failed too
    often, and those that would go round in a circle at the start), with what can matter to
    it (the ground relevance analysis)."""
    (start, reached), (failed, circle) = states, barred
    goal = (*segment.desired, *(test.pattern.positive if test.pattern else ()))
    holds, deleting = test.progress(start), segment.mode is GoalMode.AVOID
    history = history_tested(context_rules(space), goal)
    by_name = relevance(space, goal, tasks_of(history))
    ground = ground_proposals(space, start, reached)
    relevant = ground_relevance(space, _goal_patterns(goal, test), ground, reached.models)
    expansion = Expansion(space, start, failed, circle, history, relevant.matters, ground,
                          None if circle else (lambda op: relevant.after(op) is None))
    expansion.prepare()
    return Problem(
        start, segment.desired, expansion.successors, expansion.prefer, holds, _think_first,
        interrupted, grounding=Grounding(expansion.steps, test.mode, test.pattern, depth),
        key=expansion.key, alike=expansion.alike,
        estimate=lambda s: relaxed_steps(space, s, holds, depth, deleting=deleting),
        # with an op barred where the search starts, a step that changes nothing may be
        # what lifts the bar: every op is tried
        within=_within(space, GroundLookAhead(space, ground, reached.models), holds, deleting,
                       (lambda task: 0)
                       if by_name is None or circle else by_name.task_after),
        after=(lambda op: 0) if circle else relevant.after)


def _goal_patterns(goal: tuple[Fact, ...], test: GoalTest) -> tuple[Fact, ...]:
    """What the goal test reads: the goal's facts and its pattern's, absence tests too."""
    if test.pattern is None:
        return goal
    return (*goal, *(f for conj in test.pattern.negated for f in conj))


def _fitting_imagined(state: State, seeds: set[str]) -> set[str]:
    """Entities that could turn out to be an imagined argument (any drink, for "the desired
    drink"): the plan may well be about one of them."""
    out: set[str] = set()
    for handle in seeds:
        if Fact(IMAGINED, (handle,)) not in state:
            continue
        words = description_words(state, handle, mental=False)
        if words:
            pools = [{f.args[0] for f in state.named(w) if len(f.args) == 1} for w in words]
            out |= set.intersection(*pools)
    return out


def _thoughts(state: State) -> set[str]:
    """What the mind has come up with (an answer, what was recalled, that nothing was): a
    plan may well depend on it ("if the answer is yes, then remember ...")."""
    return {f.args[0] for f in state if f.name in OUTCOMES and len(f.args) == 1}


def _think_first(op: Op) -> int:
    """Thinking and asking before acting: of equally good plans, the one that settles what
    to do (recall, ask, remember) before doing it."""
    return _thinking(op.task)


@functools.cache
def _thinking(task: str) -> int:
    innate = BY_HANDLE.get(task)
    return 0 if innate is not None and innate.family in (Family.MENTAL, Family.COMMUNICATION) \
        else 1


def _step(segment: TaskSegment, state: State, candidates: list[Proposed]) -> Op | None:
    """The first step of the goal (a procedural goal, a to-do list: its desired facts are
    that subtasks were done) that is proposed now and not done yet; when none is possible,
    the usual decision makes one possible (planning within a procedure, ch. 8.4.1)."""
    for candidate in candidates:
        done = executed_fact(candidate.op)
        if done in segment.desired and done not in state:
            return candidate.op
    return None


def _regressed(models: list[Rule], goal: tuple[Fact, ...], state: State) -> set[str]:
    """Entities a model that adds a goal fact relates to the things it needs (one step of
    regression): the cooler whose button makes a mug contain water, when the goal is that the
    mug contains water and nothing in the goal names the cooler. Only relations are followed
    (``part-of(?b, ?c)``): a property (``grabbable(?x)``) would bring in everything."""
    out: set[str] = set()
    for rule in models:
        for effect in rule.effects:
            for template in effect.add:
                for g in goal:
                    bindings = _unify(template, g)
                    if bindings is None:
                        continue
                    needs = rule.condition.positive + (effect.when.positive if effect.when
                                                       else ())
                    for pattern in needs:
                        if len(pattern.args) == 2 and not is_context(pattern.name):
                            out |= _matched(pattern, bindings, state)
    return out


def _unify(template: Fact, fact: Fact) -> dict[str, str] | None:
    if template.name != fact.name or len(template.args) != len(fact.args):
        return None
    out: dict[str, str] = {}
    for t, a in zip(template.args, fact.args, strict=True):
        if is_var(t):
            if out.setdefault(t, a) != a:
                return None
        elif t != a:
            return None
    return out


def _matched(pattern: Fact, bindings: dict[str, str], state: State) -> set[str]:
    """The entities of the facts matching ``pattern`` (some of its variables bound)."""
    ground = pattern.substitute(bindings)
    out: set[str] = set()
    for f in state.named(ground.name):
        if all(is_var(p) or p == a for p, a in zip(ground.args, f.args, strict=True)):
            out.update(a for p, a in zip(ground.args, f.args, strict=True) if is_var(p))
    return out
