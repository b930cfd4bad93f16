"""When a goal holds: its facts, or, where an argument is only imagined ("the desired drink"),
any entity that fits the description (ch. 7.6: the agent plans to give Alice whatever it will
remember as the desired drink); for a negative goal (AVOID, 8.1.3), when its pattern matches
nothing believed."""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import (
    COMPLEMENT,
    IMAGINED,
    MENTAL_MODIFIERS,
    MIND_MARKS,
    ContextPredicate,
)
from rosie_cli.tasks.tcn import START, GoalMode

if TYPE_CHECKING:
    from rosie_cli.tasks.execution.stack import TaskSegment
    from rosie_cli.tasks.planner.operators import Proposed


def goal_holds(desired: Sequence[Fact], state: State,
               mode: GoalMode = GoalMode.ACHIEVE) -> bool:
    """Whether a goal's elaborated facts hold as its mode says: each of them, or (AVOID) no
    believed entity at all in the quantified pattern."""
    if mode is GoalMode.AVOID:
        return next(match(Condition(tuple(desired)), state), None) is None
    return all(g in state for g in desired)


def avoided(desired: Sequence[Fact], start: State, end: State) -> list[tuple[Fact, ...]]:
    """The instances of an AVOID pattern that held in ``start`` and no longer hold in
    ``end``: what the steps between cleared away."""
    pattern = Condition(tuple(desired))
    out = []
    for bindings in match(pattern, start):
        instance = tuple(f.substitute(bindings) for f in desired)
        if not all(f in end for f in instance):
            out.append(instance)
    return out


def goal_entities(desired: Sequence[Fact], state: State,
                  mode: GoalMode = GoalMode.ACHIEVE) -> set[str]:
    """The entities a goal is about: its arguments, and (AVOID) everything its pattern matches
    now, the things a plan must move away."""
    out = {a for f in desired for a in f.args if not is_var(a)}
    if mode is GoalMode.AVOID:
        out |= {v for b in match(Condition(tuple(desired)), state) for v in b.values()}
    return out


@dataclass(frozen=True)
class GoalTest:
    facts: tuple[Fact, ...]
    pattern: Condition | None = None
    mode: GoalMode = GoalMode.ACHIEVE

    def holds(self, state: State) -> bool:
        if self.pattern is None:
            return goal_holds(self.facts, state, self.mode)
        return next(match(self.pattern, state), None) is not None

    def progress(self, start: State) -> Callable[[State], bool]:
        """What a search from ``start`` is to reach: the goal; for AVOID, one match of the
        pattern fewer than in ``start``: things are cleared away one at a time, so that each
        search is short (the whole table at once is a search over every order)."""
        if self.mode is GoalMode.ACHIEVE and self.pattern is None:
            return _all_of(self.facts)
        if self.mode is not GoalMode.AVOID or self.pattern is not None:
            return self.holds
        pattern = Condition(self.facts)
        before = sum(1 for _ in match(pattern, start))

        def fewer(state: State) -> bool:
            return sum(1 for _ in match(pattern, state)) < before
        return fewer

    def witness(self, state: State) -> tuple[Fact, ...]:
        """The facts that make the goal hold in ``state`` (with the entity that turned out to
        fit each imagined argument, and its description)."""
        if self.pattern is None:
            return self.facts
        found = next(match(self.pattern, state), None)
        if found is None:
            return self.facts
        return tuple(f.substitute(found) for f in self.pattern.positive)


def _all_of(facts: Sequence[Fact]) -> Callable[[State], bool]:
    """Whether every one of ``facts`` holds (one set inclusion: a search asks it of every
    state it reaches)."""
    needed = frozenset(facts)

    def holds(state: State) -> bool:
        return needed <= state.facts
    return holds


def goal_test(desired: Sequence[Fact], state: State,
              mode: GoalMode = GoalMode.ACHIEVE) -> GoalTest:
    """The test of ``desired`` in states like ``state``."""
    imagined = sorted({a for f in desired for a in f.args if Fact(IMAGINED, (a,)) in state})
    if not imagined or mode is not GoalMode.ACHIEVE:
        return GoalTest(tuple(desired), mode=mode)
    names = {h: f"?g{i}" for i, h in enumerate(imagined, start=1)}
    positive = [Fact(f.name, tuple(names.get(a, a) for a in f.args)) for f in desired]
    for handle, var in names.items():
        positive += [Fact(w, (var,)) for w in description_words(state, handle)]
    return GoalTest(tuple(desired), Condition(tuple(positive)))


def description_words(state: State, handle: str, mental: bool = True) -> list[str]:
    """The unary words that describe an entity (not its momentary states, nor the mind's
    marks); without ``mental``, not what someone thinks of it either ("desired")."""
    return [f.name for f in state if f.args == (handle,) and f.name not in COMPLEMENT
            and f.name not in MIND_MARKS and f.name != IMAGINED
            and (mental or f.name not in MENTAL_MODIFIERS)]


def goal_as_it_fits(state: State) -> State:
    """``state`` with each imagined argument of the goal (``^goal``) replaced by an entity that
    has come to fit its description (the soda, once remembered as the desired drink), so that
    policies about the goal apply on a simulated path as they would have in the experience."""
    goal = ContextPredicate.GOAL.value
    changed: dict[Fact, Fact] = {}
    for g in state.named(goal):
        args = tuple(_fitting(state, a) if Fact(IMAGINED, (a,)) in state else a
                     for a in g.args)
        if args != g.args:
            changed[g] = Fact(g.name, args)
    if not changed:
        return state
    return State((state.facts - changed.keys()) | frozenset(changed.values()))


def _fitting(state: State, handle: str) -> str:
    words = description_words(state, handle)
    pattern = Condition(tuple(Fact(w, ("?x",)) for w in words), ((Fact(IMAGINED, ("?x",)),),))
    found = next((b["?x"] for b in match(pattern, state) if b["?x"] != handle), None) \
        if words else None
    return found or handle


def unseen_evidence(segment: TaskSegment, state: State,
                    proposals: Callable[[State, Collection[str]], Iterable[Proposed]]
                    ) -> Op | None:
    """A goal that holds as soon as it is chosen, on the strength of beliefs about things
    that can be moved and are out of sight, is checked once: the agent looks at them (view)
    first, since someone may have moved them (``state``: with the task's context)."""
    if not segment.verify or segment.executed or segment.goal == START:
        return None
    segment.verify = False
    offered: set[Op] | None = None
    for entity in sorted({a for d in segment.desired for a in d.args}):
        look = Op("view1", (Arg("arg1", entity),))
        movable = Fact("grabbable", (entity,)) in state  # furniture stays put
        if not movable or Fact("not-visible", (entity,)) not in state or \
                look in {*segment.outer, segment.op}:
            continue
        if offered is None:
            offered = {p.op for p in proposals(state, (look.task,))}
        if look in offered:
            return look
    return None
