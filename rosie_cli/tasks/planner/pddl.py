"""A planning problem of the agent written as PDDL (STRIPS), so that any planner can solve it.

The agent's action models are rules over a belief state with negated conjunctions, effects
for every match of a condition, variables in the predicate's place and ``^executed`` history
facts; plain STRIPS has none of these. So the problem is grounded here with the agent's own
matcher, as a classical planner's grounding would: the states reachable from the start within
the search's depth are enumerated (goal states are not expanded), and every step seen there
becomes a parameterless action whose precondition is what its proposal and model matched
(each conjunction tested absent: one of its atoms that was false there, as a negative
precondition), and whose effect is what the step changed. Negative preconditions are compiled
away into complement predicates (``not-p``) kept in step with ``p``. A goal with imagined
arguments ("the desired drink") holds for any entity that fits: one goal action per way it can
hold, so a plan has one step more than the agent's (``Pddl.goal_steps``). A negative goal
(avoid: one match fewer than at the start) is not a STRIPS goal and is refused.

Pure: a problem in, strings out. Names are cleaned for PDDL and made unique in sorted order,
and everything is written sorted, so two exports of one problem are identical.
"""

from __future__ import annotations

import re
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.errors import ExportError
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.tasks.planner.problem import Grounding, Outcome, Problem, Result, Step
from rosie_cli.tasks.tcn import GoalMode

#: Reachable states past which a problem is too large to write down.
MAX_STATES = 20_000
GOAL_REACHED = "goal-reached"
_RESERVED = frozenset({"and", "not", "or", "either", "object", "define", "domain", "problem",
                       "exists", "forall", "when", "imply", "increase", "decrease"})


class Requirement(StrEnum):
    STRIPS = ":strips"


@dataclass(frozen=True, order=True)
class Action:
    """A ground action: the op's string, what must hold, what must not, what it changes."""

    op: str
    pre: tuple[Fact, ...]
    neg: tuple[Fact, ...]
    add: tuple[Fact, ...]
    delete: tuple[Fact, ...]


@dataclass(frozen=True)
class Ground:
    """A planning problem grounded: start, actions, and the goal's alternatives (any one of
    them, each a conjunction), with how many states were enumerated to find the actions."""

    start: frozenset[Fact]
    actions: tuple[Action, ...]
    goals: tuple[tuple[Fact, ...], ...]
    states: int
    depth: int
    #: whether no state was left unexpanded at the depth bound (else there may be more)
    complete: bool
    #: expanded states where the actions do otherwise than the agent's models (should be 0)
    differing: int = 0


@dataclass(frozen=True)
class Pddl:
    domain: str
    problem: str
    #: the PDDL name of every action, with the op it stands for (goal actions: none)
    ops: dict[str, str]
    #: steps a PDDL plan has beyond the agent's (a last step that reaches the goal)
    goal_steps: int
    ground: Ground


def export(problem: Problem, name: str, depth: int | None = None,
           max_states: int = MAX_STATES) -> Pddl:
    """The domain and problem files' text of ``problem`` (``name`` names them), grounded in
    the states reachable within ``depth`` steps (default: the search's depth bound)."""
    return render(ground(problem, depth, max_states), name)


def searched_depth(result: Result, problem: Problem) -> int:
    """The depth a search went to: its plan's length, the depth at which it ran out of
    states; the problem's bound when it was stopped (over budget)."""
    bound = problem.grounding.max_depth if problem.grounding is not None else 10
    return result.depth if result.outcome in (Outcome.FOUND, Outcome.EXHAUSTED) else bound


def ground(problem: Problem, depth: int | None = None, max_states: int = MAX_STATES) -> Ground:
    grounding = problem.grounding
    if grounding is None:
        raise ExportError("this planning problem was made without what it takes to write it "
                          "down")
    if grounding.mode is GoalMode.AVOID:
        raise ExportError("the last planning problem has a negative goal (something must not "
                          "hold), which PDDL's STRIPS goals cannot say")
    bound = grounding.max_depth if depth is None else depth
    seen, expanded, complete = _explore(problem, grounding, bound, max_states)
    universe = State(f for s in seen for f in s.facts)
    instances: dict[tuple[Fact, ...], list[tuple[Fact, ...]]] = {}
    actions = sorted({_action(s, step, universe, instances)
                      for s, steps in expanded.items() for step in steps})
    return Ground(problem.start.facts, tuple(actions), _goals(problem, grounding, universe),
                  len(seen), bound, complete, _differing(expanded, actions))


def _explore(problem: Problem, grounding: Grounding, bound: int, max_states: int) -> tuple[
        set[State], dict[State, list[Step]], bool]:
    """Breadth-first, every state reachable within the depth bound, and the steps of every
    state expanded (not a goal, nor at the bound)."""
    seen = {problem.start}
    frontier: deque[tuple[State, int]] = deque([(problem.start, 0)])
    expanded: dict[State, list[Step]] = {}
    complete = True
    while frontier:
        state, depth = frontier.popleft()
        if problem.satisfied(state):
            continue
        if depth >= bound:
            complete = False
            continue
        expanded[state] = [s for s in grounding.steps(state) if s.child != state]
        for step in expanded[state]:
            if step.child not in seen:
                seen.add(step.child)
                frontier.append((step.child, depth + 1))
                if len(seen) > max_states:
                    raise ExportError(f"the last planning problem reaches more than "
                                      f"{max_states} states: too large to write down")
    return seen, expanded, complete


def _differing(expanded: dict[State, list[Step]], actions: list[Action]) -> int:
    """In how many expanded states the actions that apply lead elsewhere than the agent's
    steps do (0: the export is the agent's own transitions on every state it enumerated)."""
    out = 0
    for state, steps in expanded.items():
        facts = state.facts
        mine = {(facts - frozenset(a.delete)) | frozenset(a.add) for a in actions
                if all(f in facts for f in a.pre) and not any(f in facts for f in a.neg)}
        if mine - {facts} != {step.child.facts for step in steps}:
            out += 1
    return out


def _action(state: State, step: Step, universe: State,
            instances: dict[tuple[Fact, ...], list[tuple[Fact, ...]]]) -> Action:
    """The action of a step seen in ``state``: every instance of a conjunction it depends on
    keeps its truth (true: all its atoms are preconditions; false: one atom false here, the
    first, is a negative one), so the action does the same wherever it applies."""
    pre: set[Fact] = set(step.needs)
    neg: set[Fact] = set()
    for conj in step.absent:
        found = instances.get(conj)
        if found is None:
            found = instances[conj] = [tuple(f.substitute(b) for f in conj)
                                       for b in match(Condition(conj), universe)]
        for instance in found:
            false = sorted(f for f in instance if f not in state)
            if false:
                neg.add(false[0])
            else:
                pre.update(instance)
    return Action(str(step.op), tuple(sorted(pre)), tuple(sorted(neg)),
                  tuple(sorted(set(step.add))), tuple(sorted(set(step.delete))))


def _goals(problem: Problem, grounding: Grounding,
           universe: State) -> tuple[tuple[Fact, ...], ...]:
    if grounding.pattern is None:
        if any(not g.is_ground() for g in problem.goal):
            raise ExportError("the last planning problem's goal is not about particular "
                              "things, which PDDL's STRIPS goals cannot say")
        return (tuple(sorted(set(problem.goal))),)
    pattern = grounding.pattern
    return tuple(sorted({tuple(sorted({f.substitute(b) for f in pattern.positive}))
                         for b in match(pattern, universe)}))


def render(ground: Ground, name: str) -> Pddl:
    """The PDDL text of a grounded problem."""
    negated = sorted({f for a in ground.actions for f in a.neg})
    atoms = {*ground.start, *negated, *(f for g in ground.goals for f in g),
             *(f for a in ground.actions for f in (*a.pre, *a.add, *a.delete))}
    names = _Names(atoms, negated, ground.actions)
    domain_name = names.clean(name, "rosie")
    single = len(ground.goals) == 1
    ops = {names.action[a]: a.op for a in ground.actions}
    actions = [_render_action(names.action[a], a, names) for a in ground.actions]
    if not single:
        actions += [_render_goal_action(f"reach-goal-{i}", goal, names)
                    for i, goal in enumerate(ground.goals, start=1)]
    domain = _domain(domain_name, names, actions, ground)
    goal = _conj(names.atom(f) for f in ground.goals[0]) if single else f"({GOAL_REACHED})"
    init = sorted({names.atom(f) for f in ground.start} |
                  {names.atom(f, negative=True) for f in negated if f not in ground.start})
    problem = "\n".join([
        f"(define (problem {domain_name}-problem)",
        f"  (:domain {domain_name})",
        "  (:init", *(f"    {atom}" for atom in init), "  )",
        f"  (:goal {goal}))", ""])
    return Pddl(domain, problem, ops, 0 if single else 1, ground)


def _domain(name: str, names: _Names, actions: list[str], ground: Ground) -> str:
    header = [f"; the agent's planning problem {name}, grounded with its action models: "
              f"{ground.states} states reachable within {ground.depth} steps"
              + ("" if ground.complete else " (not expanded past that bound)"),
              f"; {len(ground.actions)} actions; goal: " + _goal_note(len(ground.goals)),
              "; in every state expanded the actions lead where the agent's models do"
              if not ground.differing else f"; in {ground.differing} states expanded the "
              "actions lead elsewhere than the agent's models"]
    lines = [*header, f"(define (domain {name})",
             f"  (:requirements {Requirement.STRIPS.value})"]
    if names.constants:
        lines += ["  (:constants", *_wrapped(sorted(names.constants.values()), "    "), "  )"]
    lines += ["  (:predicates", *(f"    {p}" for p in names.declarations()), "  )"]
    lines += [*actions, ")", ""]
    return "\n".join(lines)


def _goal_note(ways: int) -> str:
    if ways == 1:
        return "all of its facts"
    if ways == 0:
        return "nothing reachable fits it (goal-reached: no action makes it hold)"
    return f"any of {ways} ways it can hold (a last step, reach-goal-N)"


def _render_action(name: str, action: Action, names: _Names) -> str:
    pre = [names.atom(f) for f in action.pre] + [names.atom(f, negative=True)
                                                 for f in action.neg]
    add = [names.atom(f) for f in action.add]
    delete = [f"(not {names.atom(f)})" for f in action.delete]
    for f in action.add:
        if f in names.negated:
            delete.append(f"(not {names.atom(f, negative=True)})")
    for f in action.delete:
        if f in names.negated:
            add.append(names.atom(f, negative=True))
    return "\n".join([f"  (:action {name}", "    :parameters ()",
                      f"    :precondition {_conj(pre)}", f"    :effect {_conj(add + delete)})"])


def _render_goal_action(name: str, goal: tuple[Fact, ...], names: _Names) -> str:
    return "\n".join([f"  (:action {name}", "    :parameters ()",
                      f"    :precondition {_conj(names.atom(f) for f in goal)}",
                      f"    :effect ({GOAL_REACHED}))"])


def _conj(parts: Iterable[str]) -> str:
    return "(and " + " ".join(parts) + ")"


def _wrapped(words: list[str], indent: str, width: int = 96) -> list[str]:
    lines: list[str] = []
    line = ""
    for word in words:
        if line and len(indent) + len(line) + 1 + len(word) > width:
            lines.append(indent + line)
            line = ""
        line = f"{line} {word}" if line else word
    if line:
        lines.append(indent + line)
    return lines


class _Names:
    """PDDL names for every constant, predicate and action: cleaned, unique, given in sorted
    order of what they stand for (so the same problem always gets the same names)."""

    def __init__(self, atoms: set[Fact], negated: list[Fact],
                 actions: tuple[Action, ...]) -> None:
        self.negated = frozenset(negated)
        self.constants = _unique(sorted({a for f in atoms for a in f.args}), "c",
                                 empty="none")
        keys = {(f.name, len(f.args)) for f in atoms}
        negated_keys = {(f.name, len(f.args)) for f in negated}
        table = _unique([f"{n}/{k}" for n, k in sorted(keys)] +
                        [f"not-{n}/{k}" for n, k in sorted(negated_keys)], "p",
                        reserved={GOAL_REACHED}, strip_arity=True)
        self.predicate = {(n, k): table[f"{n}/{k}"] for n, k in keys}
        self.negative = {(n, k): table[f"not-{n}/{k}"] for n, k in negated_keys}
        self.arity = {table[f"{n}/{k}"]: k for n, k in keys}
        self.arity.update({table[f"not-{n}/{k}"]: k for n, k in negated_keys})
        counts: dict[str, int] = {}
        keyed: dict[str, Action] = {}
        for action in actions:
            counts[action.op] = counts.get(action.op, 0) + 1
            keyed[f"{action.op}#{counts[action.op]}"] = action
        named = _unique(sorted(keyed), "a", reserved={f"reach-goal-{i}" for i in
                                                       range(1, len(actions) + 2)})
        self.action = {keyed[k]: named[k] for k in keyed}
        self.clean = _clean

    def atom(self, fact: Fact, negative: bool = False) -> str:
        key = (fact.name, len(fact.args))
        name = self.negative[key] if negative else self.predicate[key]
        return "(" + " ".join([name, *(self.constants[a] for a in fact.args)]) + ")"

    def declarations(self) -> list[str]:
        out = [f"({GOAL_REACHED})"]
        for name, arity in sorted(self.arity.items()):
            out.append("(" + " ".join([name, *(f"?x{i}" for i in range(1, arity + 1))]) + ")")
        return sorted(out)


def _clean(text: str, fallback: str) -> str:
    out = re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")
    if not out:
        return fallback
    return out if out[0].isalpha() else f"{fallback}-{out}"


def _unique(originals: list[str], fallback: str, reserved: Iterable[str] = (),
            strip_arity: bool = False, empty: str = "") -> dict[str, str]:
    used = set(_RESERVED) | set(reserved)
    out: dict[str, str] = {}
    for original in originals:
        text = original.rsplit("/", 1)[0] if strip_arity else original
        base = _clean(text, fallback) if text or not empty else empty
        if base in _RESERVED:
            base = f"{fallback}-{base}"
        candidate, number = base, 2
        while candidate in used:
            candidate, number = f"{base}-{number}", number + 1
        used.add(candidate)
        out[original] = candidate
    return out
