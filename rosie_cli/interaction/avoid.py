"""Negative goals (ch. 8.1.3): "The goal is that no objects are on the table."

The subject of the clause is a negative quantifier; the goal node (mode AVOID) holds the
pattern that must match nothing: the relation with the quantified term :data:`ANY` in the
subject's place, and the subject's description over the same term (``object(?any)``,
``on(?any, #1)``). Misuse is refused here, before anything is learned.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rosie_cli.errors import DialogueError
from rosie_cli.grammar.messages import Determiner, GoalDescription, GoalPredicate
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.vocabulary import StateWord
from rosie_cli.tasks.tcn import ANY

if TYPE_CHECKING:
    from rosie_cli.interaction.grounding import Bound, Grounder

#: What perception decides, not the agent's doing: nothing it can do makes no object visible.
PERCEIVED = frozenset(w.value for w in (StateWord.VISIBLE, StateWord.NOT_VISIBLE,
                                        StateWord.REACHABLE, StateWord.NOT_REACHABLE,
                                        StateWord.CONFIRMED, StateWord.NOT_CONFIRMED))
EXAMPLES = ("The goal is that no objects are on the table.",
            "The goal is that nothing is in the box.")


def is_negative(message: GoalDescription) -> bool:
    return any(quantified(p) for p in message.predicates)


def quantified(p: GoalPredicate) -> bool:
    return p.subject.determiner is Determiner.NO


def avoid_pattern(g: Grounder, message: GoalDescription, bound: Bound) -> list[Fact]:
    """The pattern of a negative goal, over referents in ``bound``; refuses what cannot be
    one."""
    if len(message.predicates) > 1:
        raise DialogueError("A goal that something must not be is a goal of its own: tell me "
                            "it alone, and the rest as the next goal.", text=message.text,
                            examples=EXAMPLES)
    (p,) = message.predicates
    subject = p.subject
    if p.name in PERCEIVED:
        raise DialogueError(f"Whether things are {p.name} is up to what I see, not "
                            "something I can undo: tell me where things must not be.",
                            text=message.text, examples=EXAMPLES)
    assert subject.head is not None
    description = [Fact(w, (ANY,)) for w in (subject.head, *subject.adjectives)]
    if p.object is None:
        return [*description, Fact(p.name, (ANY,))]
    target = g.resolve(p.object)
    if target.handle is not None and _its_own_kind(g, target.handle, subject.head):
        raise DialogueError(f"Nothing can be {p.name} itself: say what must not be {p.name} "
                            f"{p.object.text}, e.g. \"no objects\".", text=message.text,
                            examples=EXAMPLES)
    return [*description, Fact(p.name, (ANY, f"#{bound.add(target)}"))]


def _its_own_kind(g: Grounder, handle: str, word: str) -> bool:
    """``no table is on the table``: the description is of the very kind of the target."""
    ontology = g.agent.ontology
    words = {f.name for f in g.agent.memory.state() if f.args == (handle,)}
    return ontology.most_specific(words) == word
