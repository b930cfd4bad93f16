"""The rounds of the relaxed look-ahead, semi-naive (``reachable``): nothing is ever deleted
and only absence tests of static predicates are made, so whatever matched in one round
matches in every later one. A round matches only what a fact new in it takes part in
(``matcher.match_new``): the new matches of each proposal rule, the new matches of the models
of each op proposed so far, and the new instances of the conditional effects of the model
matches found before; each op's effects only grow.

What every proposal rule and every op's models match in the look-ahead's last state is kept,
every match once: the ground proposals of a search (``ground_proposals``) and its relevance
analysis (``ground_relevance``) are made of them, with no matching of their own.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from functools import lru_cache

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition, match, match_new
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Effect, Op, unify_op
from rosie_cli.tasks.ends import plain, until_fact
from rosie_cli.tasks.innate.base import EXECUTED, executed_fact
from rosie_cli.tasks.planner.operators import Changes, OperatorSpace

#: facts by name: what is new in a round
NewFacts = Mapping[str, Sequence[Fact]]
Matches = dict[frozenset[tuple[str, str]], dict[str, str]]
_Model = tuple[Condition, dict[str, str], list[Effect], list[tuple[Effect, Condition]]]


def by_name(facts: Iterable[Fact]) -> dict[str, list[Fact]]:
    out: dict[str, list[Fact]] = {}
    for f in facts:
        out.setdefault(f.name, []).append(f)
    return out


class Rounds:
    """The look-ahead's proposals and ops so far, from ``start``; :meth:`next` is one
    round."""

    def __init__(self, space: OperatorSpace, start: State) -> None:
        self.space, self.start, self.changed = space, start, space.changes
        self.rules = [(r, *_prepared(r, self.changed)[:2]) for r in space.proposal_rules()]
        #: every match so far of each proposal rule (as relaxed), each once, in order
        self.matches: list[Matches] = [{} for _ in self.rules]
        self.ops: dict[Op, _OpEffects] = {}
        self._fresh: list[_OpEffects] = []

    def next(self, state: State, new: NewFacts | None) -> tuple[set[Fact], set[Fact]]:
        """What ops add and delete in ``state`` that they did not before: ``new``, the facts
        it has that the state of the round before did not (None: the first round)."""
        self.match(state, new)
        added: set[Fact] = set()
        removed: set[Fact] = set()
        fresh, self._fresh = self._fresh, []
        for effects in fresh:
            adds, deletes = effects.first(state)
            added |= adds
            removed |= deletes
        if new is not None:
            names = set(new)
            first = {effects.op for effects in fresh}
            for op, effects in self.ops.items():
                if op not in first and _touches(effects.names, names):
                    adds, deletes = effects.grow(state, new)
                    added |= adds
                    removed |= deletes
        return added, removed

    def match(self, state: State, new: NewFacts | None) -> None:
        """Every proposal rule's matches in ``state`` (from those in the state before, with
        ``new`` the facts it has more), and the ops they propose."""
        names = None if new is None else set(new)
        for (rule, condition, tested), matches in zip(self.rules, self.matches, strict=True):
            if new is None:
                found = match(condition, state)
            elif _touches(tested, names):
                found = match_new(condition, state, new)
            else:
                continue
            for bindings in found:
                key = frozenset(bindings.items())
                if key not in matches:
                    matches[key] = bindings
                    self._propose(rule, bindings)

    def model_matches(self) -> dict[Op, list[tuple[Rule, dict[str, str]]]]:
        """Each op proposed so far with the matches of its models so far (as relaxed)."""
        return {op: [(effects.rules[i], bindings) for i, bindings in effects.matched]
                for op, effects in self.ops.items()}

    def proposal_matches(self) -> list[tuple[Rule, list[dict[str, str]]]]:
        """Each proposal rule with its matches so far."""
        return [(rule, list(matches.values()))
                for (rule, _, _), matches in zip(self.rules, self.matches, strict=True)]

    def _propose(self, rule: Rule, bindings: dict[str, str]) -> None:
        assert rule.op is not None
        op = rule.op.substitute(bindings)
        if op in self.ops or op.variables() or op in self.space.exclude or \
                done_already(rule.condition, bindings, self.start):
            return
        effects = self.ops[op] = _OpEffects(self.space, op, self.changed)
        self._fresh.append(effects)


class _OpEffects:
    """What one op's models add and delete in the look-ahead so far (and that it was done,
    once one applies), with the matches of its models."""

    def __init__(self, space: OperatorSpace, op: Op, changed: Changes | None) -> None:
        self.op = op
        #: each model that can apply to it: its condition (relaxed), its bindings by the op,
        #: its effects without a condition, and those with one (relaxed)
        self.models: list[_Model] = []
        #: the model rule of each
        self.rules: list[Rule] = []
        names: set[str] | None = set()
        target = plain(op)
        for model in space.models(op.task):
            assert model.op is not None
            condition, tested, plain_effects, whens = _prepared(model, changed)
            names = None if names is None or tested is None else names | tested
            start = unify_op(model.op, target)
            if start is not None:
                self.models.append((condition, start, plain_effects, whens))
                self.rules.append(model)
        self.names = names
        self.matched: list[tuple[int, dict[str, str]]] = []
        self._seen: set[tuple[int, frozenset[tuple[str, str]]]] = set()
        self.adds: set[Fact] = set()
        self.deletes: set[Fact] = set()
        self.clause = until_fact(op)  # an until predicate is a model of its subtask too

    def first(self, state: State) -> tuple[set[Fact], set[Fact]]:
        """What it adds and deletes in ``state``, the first round it is proposed."""
        for index, (condition, start, _, _) in enumerate(self.models):
            for bindings in match(condition, state, start):
                self._model_match(state, index, bindings)
        if self.clause is not None:
            self.adds.add(self.clause)
        if self.matched or self.clause is not None:
            self.adds.add(executed_fact(self.op))
        return set(self.adds), set(self.deletes)

    def grow(self, state: State, new: NewFacts) -> tuple[set[Fact], set[Fact]]:
        """What it adds and deletes in ``state`` that it did not in the round before."""
        before_adds, before_deletes = set(self.adds), set(self.deletes)
        old = list(self.matched)
        for index, (condition, start, _, _) in enumerate(self.models):
            for bindings in match_new(condition, state, new, start):
                self._model_match(state, index, bindings)
        for index, bindings in old:
            for effect, when in self.models[index][3]:
                for found in match_new(when, state, new, bindings):
                    self._effect(effect, found)
        if self.matched:
            self.adds.add(executed_fact(self.op))
        return self.adds - before_adds, self.deletes - before_deletes

    def _model_match(self, state: State, index: int, bindings: dict[str, str]) -> None:
        key = (index, frozenset(bindings.items()))
        if key in self._seen:
            return
        self._seen.add(key)
        self.matched.append((index, bindings))
        _, _, plain_effects, whens = self.models[index]
        for effect in plain_effects:
            self._effect(effect, bindings)
        for effect, when in whens:
            for found in match(when, state, bindings):
                self._effect(effect, found)

    def _effect(self, effect: Effect, bindings: dict[str, str]) -> None:
        self.adds.update(g for g in (f.substitute(bindings) for f in effect.add) if g.is_ground())
        self.deletes.update(g for g in (f.substitute(bindings) for f in effect.delete)
                            if g.is_ground())


def model_matches(space: OperatorSpace, op: Op, state: State
                  ) -> list[tuple[Rule, dict[str, str]]]:
    """Every match of ``op``'s models in ``state`` (as relaxed), each with its model, in
    model and match order."""
    out = []
    for model in space.models(op.task):
        assert model.op is not None
        first = unify_op(model.op, plain(op))
        if first is not None:
            out += [(model, b) for b in match(relaxed(model.condition, space.changes), state,
                                              first)]
    return out


#: What the look-ahead makes of a rule: its condition relaxed, the names its conditions
#: test (None: one by a variable), its effects without a condition and those with one
#: (relaxed)
_Prepared = tuple[Condition, set[str] | None, list[Effect], list[tuple[Effect, Condition]]]
#: by the identities of the rule and the changes (the entry keeps both, so an identity is not
#: reused while it is here), across look-aheads
_PREPARED: dict[tuple[int, int], tuple[Rule, Changes | None, _Prepared]] = {}
_MOST = 20_000


def _prepared(rule: Rule, changed: Changes | None) -> _Prepared:
    key = (id(rule), id(changed))
    found = _PREPARED.get(key)
    if found is None or found[0] is not rule or found[1] is not changed:
        if len(_PREPARED) > _MOST:
            _PREPARED.clear()
        names: set[str] | None = set()
        for c in (rule.condition, *(e.when for e in rule.effects if e.when)):
            more = names_of(c)
            names = None if names is None or more is None else names | more
        found = _PREPARED[key] = (rule, changed, (
            relaxed(rule.condition, changed), names,
            [e for e in rule.effects if e.when is None],
            [(e, relaxed(e.when, changed)) for e in rule.effects if e.when is not None]))
    return found[2]


@lru_cache(maxsize=8192)
def relaxed(condition: Condition, changed: Changes | None) -> Condition:
    """The condition without its absence tests, but those of static predicates only."""
    static = () if changed is None else tuple(
        conj for conj in condition.negated if all(changed.static(f) for f in conj))
    return Condition(condition.positive, static, condition.distinct)


def names_of(condition: Condition) -> set[str] | None:
    """The names a condition's positive patterns test (None: one by a variable)."""
    names = {f.name for f in condition.positive}
    return None if any(is_var(n) for n in names) else names


def _touches(names: set[str] | None, fresh: set[str] | None) -> bool:
    return fresh is None or names is None or not names.isdisjoint(fresh)


def done_already(condition: Condition, bindings: dict[str, str], start: State) -> bool:
    """Whether a "not done yet" test (``-{^executed(...)}``) of ``condition`` already fails
    in ``start``: then it always will (the proposal never matches again in the task
    instance)."""
    return any(all(f.name == EXECUTED for f in conj) and
               next(match(Condition(conj), start, bindings), None) is not None
               for conj in condition.negated)
