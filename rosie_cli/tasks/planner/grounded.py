"""Action models ground once per op, in pyperplan's style: an op's model applies in a state
when its ground preconditions are a subset of the state's facts (and no negated conjunction
holds), and it changes the state by a fixed add and delete set.

This is exact where the op binds every variable of a model's positive conditions: then
:meth:`OperatorSpace.change` finds the same first model, with the same single match, and the
same change. What an effect with a ``when`` condition does depends on the state, so those
effects are matched in each state (under the op's bindings), the others ground once. For an
op whose model has variables of its own, :func:`ground_models` says None and the search asks
the matcher, as before.
"""

from __future__ import annotations

from dataclasses import dataclass

from rosie_cli.memory.facts import Fact, State, is_var
from rosie_cli.memory.matcher import Condition, holds
from rosie_cli.memory.procedural import Rule
from rosie_cli.memory.schema import Effect, Op, changes, unify_op
from rosie_cli.tasks.ends import plain
from rosie_cli.tasks.innate.base import executed_fact

#: What a step adds and deletes
Change = tuple[frozenset[Fact], frozenset[Fact]]
_EMPTY = State()


@dataclass(frozen=True)
class GroundModel:
    """One model of an op, ground by the op's arguments."""

    needs: frozenset[Fact]
    #: negated conjunctions under the op's bindings (ground ones are tested by membership)
    absent: tuple[tuple[Fact, ...], ...]
    #: the op's bindings, for a negated conjunction or a ``when`` with variables of its own
    bindings: tuple[tuple[str, str], ...]
    #: what the effects without a ``when`` condition (and the op's history fact) change
    fixed: Change
    #: the effects with a ``when`` condition, matched in each state
    dynamic: tuple[Effect, ...]

    def change(self, state: State) -> Change:
        if not self.dynamic:
            return self.fixed
        adds, deletes = changes(state, self.dynamic, dict(self.bindings))
        added = self.fixed[0] | adds
        return added, (self.fixed[1] | deletes) - added

    def applies(self, state: State) -> bool:
        if not self.needs <= state.facts:
            return False
        facts = state.facts
        for conj in self.absent:
            if all(not f.variables() for f in conj):
                if all(f in facts for f in conj):
                    return False
            elif holds(Condition(conj), state, dict(self.bindings)):
                return False
        return True


#: ground rules by op, what they were ground for and the identity of the rules (rules are
#: immutable; the entry keeps them, so an identity is not reused while it is here), across
#: searches
_CACHE: dict[tuple[Op, bool, tuple[int, ...]], tuple[list[Rule], list[GroundModel] | None]] = {}
_MOST = 20_000


def ground_models(models: list[Rule], op: Op) -> list[GroundModel] | None:
    """:func:`grounded` (the models of ``op``'s task, for the op without its end or start
    clause), remembered across searches while the models are the same rules."""
    return _remembered(models, op, True)


def ground_policies(policies: list[Rule], op: Op) -> list[GroundModel] | None:
    """The policies ground for ``op`` (``OperatorSpace.preferred`` matches them against the
    op itself): some policy prefers it in a state when one of these applies there."""
    return _remembered(policies, op, False)


def _remembered(rules: list[Rule], op: Op, modelled: bool) -> list[GroundModel] | None:
    key = (op, modelled, tuple(map(id, rules)))
    found = _CACHE.get(key)
    if found is None:
        if len(_CACHE) > _MOST:
            _CACHE.clear()
        found = _CACHE[key] = (list(rules), grounded(rules, op, plain(op) if modelled else op))
    return found[1]


def grounded(rules: list[Rule], op: Op, target: Op) -> list[GroundModel] | None:
    """The rules (``rules``: in order) ground by unifying their op with ``target``, leaving
    out those that can never apply to it; None if one cannot be ground exactly. What each
    changes is what the model does for ``op`` (with its history fact)."""
    out: list[GroundModel] = []
    for rule in rules:
        if rule.op is None:
            continue
        bindings = unify_op(rule.op, target)
        if bindings is None:
            continue
        condition = rule.condition
        if any(is_var(t) and t not in bindings
               for p in condition.positive for t in (p.name, *p.args)):
            return None
        if not all(bindings.get(a, a) != bindings.get(b, b) for a, b in condition.distinct):
            continue
        out.append(GroundModel(
            frozenset(p.substitute(bindings) for p in condition.positive),
            tuple(tuple(p.substitute(bindings) for p in conj) for conj in condition.negated),
            tuple(sorted(bindings.items())),
            changes(_EMPTY, [e for e in rule.effects if e.when is None], bindings,
                    (executed_fact(op),)),
            tuple(e for e in rule.effects if e.when is not None)))
    return out


def ground_change(models: list[GroundModel], state: State) -> Change | None:
    """What the first model that applies in ``state`` changes (None: none applies)."""
    for model in models:
        if model.applies(state):
            return model.change(state)
    return None
