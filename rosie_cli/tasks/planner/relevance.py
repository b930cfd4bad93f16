"""Which facts can matter to reaching a goal (a classical planner's relevance analysis, over
the action models as written, by predicate name).

The goal's predicates are relevant; so, for every task some model of which adds or deletes a
relevant predicate (every task whose history is tested: each step adds its ``^executed`` fact), are
the predicates its models and proposals test. A step of any other task changes only what
cannot matter, so two states alike in their relevant facts have the same shortest plan to the
goal (a plan from one, its irrelevant steps left out, is a plan from the other): a search may
prune one reached no shallower than the other. Proposals are matched as written, so an op
whose end clause names its own predicate (``until``), or a pattern over any predicate
(``?r(...)``), makes every fact relevant (None).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

from rosie_cli.memory.facts import Fact, is_var
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.ends import UNTIL
from rosie_cli.tasks.innate.base import EXECUTED
from rosie_cli.tasks.planner.operators import OperatorSpace


@dataclass(frozen=True)
class Relevance:
    """What can matter to reaching a goal: which facts (``matters``), and for each op that
    can, the fewest steps that follow it in a shortest plan (``after``: 0, it changes what
    the goal tests; n, what an op of n - 1 tests; None: it is in no shortest plan).

    In a shortest plan every step changes something the goal or a later step tests (else the
    plan without it is shorter), so a step ``n`` from the end has ``after`` at most
    ``n - 1``: a search with ``n`` steps left need not try any other; and two states alike
    in the facts that matter have the same shortest plans."""

    matters: Callable[[Fact], bool]
    after: Callable[[Op], int | None]
    #: ``after`` of a task's steps, where it does not depend on their arguments (by name)
    task_after: Callable[[str], int | None] = lambda task: 0


def relevance(space: OperatorSpace, goal: Iterable[Fact],
              history: frozenset[str] | None = None) -> Relevance | None:
    """By predicate name, over the action models as written (None: anything may matter);
    ``history``: the tasks whose history facts are tested (None: every task's)."""
    found = _remembered(space, frozenset(f.name for f in goal), history)
    if found is None:
        return None
    layers, names = found
    return Relevance(lambda f: f.name in names, lambda op: layers.get(op.task), layers.get)


_Analysis = tuple[dict[str, int], frozenset[str]] | None
#: analyses by the rules they were made of (their identities: the entry keeps the rules, so
#: an identity is not reused while it is here), the goal's names and the tested history
_CACHE: dict[tuple[tuple[int, ...], frozenset[str], frozenset[str] | None],
             tuple[list[Rule], _Analysis]] = {}
_MOST = 2_000


def _remembered(space: OperatorSpace, names: frozenset[str],
                history: frozenset[str] | None) -> _Analysis:
    """``_analysis``, remembered while the space's proposal rules and models are the same
    (a context's searches ask it again and again, with rules unchanged)."""
    rules = [*space.proposal_rules(), *space.rules.of_kind(RuleKind.ACTION_MODEL)]
    key = (tuple(map(id, rules)), names, history)
    found = _CACHE.get(key)
    if found is None:
        if len(_CACHE) > _MOST:
            _CACHE.clear()
        found = _CACHE[key] = (rules, _analysis(space, names, history))
    return found[1]


def _analysis(space: OperatorSpace, goal: frozenset[str], history: frozenset[str] | None
              ) -> _Analysis:
    """The relevant tasks by layer (steps after), and the relevant predicates (from the
    goal's names); layer by layer: a layer's tasks change what the goal or an earlier layer
    tests."""
    proposing: dict[str, list[Rule]] = {}
    for rule in space.proposal_rules():
        assert rule.op is not None
        if any(a.role == UNTIL for a in rule.op.args):
            return None
        proposing.setdefault(rule.op.task, []).append(rule)
    names = set(goal)
    layers: dict[str, int] = {}
    while True:
        added: dict[str, set[str]] = {}
        for task in sorted(t for t in proposing if t not in layers):
            models = space.models(task)
            tested_history = EXECUTED in names and (history is None or task in history)
            if not (tested_history or _changes(models, names)):
                continue
            tested = _tested([*models, *proposing[task]])
            if tested is None:
                return None
            added[task] = tested
        if not added:
            break
        layer = max(layers.values(), default=-1) + 1
        for task, tested in added.items():
            layers[task] = layer
            names |= tested
    if any(is_var(n) for n in names):
        return None
    return layers, frozenset(names)


def _changes(models: list[Rule], names: set[str]) -> bool:
    return any(is_var(f.name) or f.name in names
               for m in models for e in m.effects for f in (*e.add, *e.delete))


def _tested(rules: list[Rule]) -> set[str] | None:
    out: set[str] = set()
    for rule in rules:
        conditions: list[Condition] = [rule.condition,
                                       *(e.when for e in rule.effects if e.when is not None)]
        for c in conditions:
            for p in (*c.positive, *(f for conj in c.negated for f in conj)):
                if is_var(p.name):
                    return None
                out.add(p.name)
    return out
