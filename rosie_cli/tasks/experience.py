"""Action models learned from experience (ch. 7.4.2).

What recall retrieves and what someone answers are not in working memory, so ask and recall
have no innate action model, and without one a subtask cannot be simulated or explained. The
agent does not need a model that always predicts the right outcome, only one that gives a valid
result for this use: during retrospective learning it takes what the subtask actually added,
from the episodes before and after it, and learns a model specific to this use (the description
it recalled or the question it asked), adding the very entities it got. The incremental policy
learning of ch. 7.4.3 copes when a later use gets something else.
"""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.ontology import Ontology
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.memory.vocabulary import StateWord, is_context

#: What perception changes on its own: not something the subtask did.
_PERCEPTUAL = frozenset({StateWord.VISIBLE.value, StateWord.NOT_VISIBLE.value,
                         StateWord.REACHABLE.value, StateWord.NOT_REACHABLE.value,
                         StateWord.CONFIRMED.value, StateWord.NOT_CONFIRMED.value, "current"})
#: The facts a description of an argument is made of, beyond its modifiers and category.
_QUOTED = frozenset({"sentence"})
#: Tasks whose outcome depends on what was asked or recalled: their models are specific to it.
_DEPENDS_ON_THE_QUESTION = frozenset({"ask1", "recall1"})


def experienced_model(op: Op, before: State, after: State, ontology: Ontology,
                      modifiers: frozenset[str]) -> Rule | None:
    """A model of ``op`` that adds what it added between ``before`` and ``after`` (perhaps
    nothing working memory shows: remembering permanently changes semantic memory)."""
    added = sorted(f for f in after if f not in before and not is_context(f.name)
                   and f.name not in _PERCEPTUAL)
    names = {a.value: f"?a{i}" for i, a in enumerate(op.args, start=1)
             if a.value in _entities(before)}
    template = Op(op.task, tuple(Arg(a.role, names.get(a.value, a.value), a.relation)
                                 for a in op.args))
    condition: list[Fact] = []
    if op.task in _DEPENDS_ON_THE_QUESTION:
        for handle, var in names.items():
            condition += [_rename(f, handle, var)
                          for f in _description(before, handle, ontology, modifiers)]
    effects = (Effect(add=tuple(_rename_all(f, names) for f in added)),)
    return Rule(RuleKind.ACTION_MODEL, f"model*{op.task}*1", Condition(tuple(condition)),
                op=template, effects=effects)


def _entities(state: State) -> set[str]:
    return {f.args[0] for f in state if len(f.args) >= 1 and not is_context(f.name)}


def _description(state: State, handle: str, ontology: Ontology,
                 modifiers: frozenset[str]) -> list[Fact]:
    """What makes this use specific: the argument's modifiers with its category (``storage
    location``), and the sentence a message holds."""
    props = {f.name for f in state if f.args == (handle,)}
    words = sorted(props & modifiers)
    out = [Fact(w, (handle,)) for w in words]
    category = ontology.most_specific(props)
    if words and category is not None:
        out.append(Fact(category, (handle,)))
    out += [f for f in state if f.name in _QUOTED and f.args[:1] == (handle,)]
    return out


def _rename(f: Fact, handle: str, var: str) -> Fact:
    return Fact(f.name, tuple(var if a == handle else a for a in f.args))


def _rename_all(f: Fact, names: dict[str, str]) -> Fact:
    return Fact(f.name, tuple(names.get(a, a) for a in f.args))
