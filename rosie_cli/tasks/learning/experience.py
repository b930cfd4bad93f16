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
from rosie_cli.memory.vocabulary import SAYS, StateWord, is_context

#: What perception changes on its own: not something the subtask did.
_PERCEPTUAL = frozenset({StateWord.VISIBLE.value, StateWord.NOT_VISIBLE.value,
                         StateWord.REACHABLE.value, StateWord.NOT_REACHABLE.value,
                         StateWord.CONFIRMED.value, StateWord.NOT_CONFIRMED.value, "current"})
#: The facts a description of an argument is made of, beyond its modifiers and category.
_QUOTED = frozenset({SAYS})
#: Tasks whose outcome depends on what was asked or recalled: their models are specific to it.
_DEPENDS_ON_THE_QUESTION = frozenset({"ask1", "recall1"})
#: What marks an entity as the result of the subtask (Table B.4 and B.5).
_RESULT_MARKS = frozenset({"answered", "recalled"})


def experienced_model(op: Op, before: State, after: State, ontology: Ontology,
                      modifiers: frozenset[str],
                      descriptions: tuple[tuple[str, ...], ...] = ()) -> Rule | None:
    """A model of ``op`` that adds what it added between ``before`` and ``after`` (perhaps
    nothing working memory shows: remembering permanently changes semantic memory).

    Only what the subtask itself brought about is kept: the entities it got (an answer, what
    was recalled) with what is believed of them, the relations it made between its arguments
    (heard) and the modifiers it gave them (desired). What came into view while it went about
    it (asking someone finds them first, and the room they are in comes back to mind) is
    perception's doing, not its own.
    ``descriptions`` are the task's own descriptions (``preferred drink``): a use is specific to
    the words the task says, not to the thing that happened to fit them."""
    known = _entities(before)
    names = {a.value: f"?a{i}" for i, a in enumerate(op.args, start=1) if a.value in known}
    results = {f.args[0] for f in after if f.name in _RESULT_MARKS and len(f.args) == 1
               and f not in before and f.args[0] not in names}
    added = sorted(f for f in after if f not in before
                   and _by_the_subtask(f, names, results, modifiers)
                   and (f.name not in _PERCEPTUAL or f.args[0] not in known))
    template = Op(op.task, tuple(Arg(a.role, names.get(a.value, a.value), a.relation)
                                 for a in op.args))
    condition: list[Fact] = []
    if op.task in _DEPENDS_ON_THE_QUESTION:
        for handle, var in names.items():
            condition += [_rename(f, handle, var) for f in
                          _description(before, handle, ontology, modifiers, descriptions)]
    effects = (Effect(add=tuple(_rename_all(f, names) for f in added)),)
    return Rule(RuleKind.ACTION_MODEL, f"model*{op.task}*1", Condition(tuple(condition)),
                op=template, effects=effects)


def _by_the_subtask(f: Fact, args: dict[str, str], results: set[str],
                    modifiers: frozenset[str]) -> bool:
    """About what it got; or a relation between its arguments; or a modifier given to one of
    them (remembering something as the desired drink makes it desired)."""
    if is_context(f.name) or not f.args:
        return False
    if f.args[0] in results:
        return True
    if len(f.args) == 1:
        return f.args[0] in args and f.name in modifiers and f.name not in _RESULT_MARKS
    return all(a in args for a in f.args)


def _entities(state: State) -> set[str]:
    return {f.args[0] for f in state if len(f.args) >= 1 and not is_context(f.name)}


def _description(state: State, handle: str, ontology: Ontology, modifiers: frozenset[str],
                 descriptions: tuple[tuple[str, ...], ...]) -> list[Fact]:
    """What makes this use specific: the argument's modifiers with its category (``storage
    location``), and the sentence a message holds. The category is the one the task's own
    description gives with those modifiers (``drink`` for the preferred drink, even when it
    is a soda), else the most specific one."""
    props = {f.name for f in state if f.args == (handle,)}
    words = sorted(props & modifiers)
    out = [Fact(w, (handle,)) for w in words]
    said = [d[-1] for d in descriptions if d[-1] in props and set(d[:-1]) & set(words)]
    category = said[0] if said else ontology.most_specific(props)
    if words and category is not None:
        out.append(Fact(category, (handle,)))
    out += [f for f in state if f.name in _QUOTED and f.args[:1] == (handle,)]
    return out


def _rename(f: Fact, handle: str, var: str) -> Fact:
    return Fact(f.name, tuple(var if a == handle else a for a in f.args))


def _rename_all(f: Fact, names: dict[str, str]) -> Fact:
    return Fact(f.name, tuple(names.get(a, a) for a in f.args))
