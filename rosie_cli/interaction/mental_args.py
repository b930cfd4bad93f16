"""The arguments of the mental tasks (ch. 7.4): ``Remember A as B`` (two descriptions of one
thing; permanently, an edge from its owner) and ``Recall the L of X`` / ``Recall the Q when C``
(semantic and episodic recall)."""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from rosie_cli.errors import DialogueError
from rosie_cli.grammar.messages import Command, NounPhrase
from rosie_cli.interaction import templates
from rosie_cli.interaction.clarify import Doubt, Unclear
from rosie_cli.interaction.reference import Referent
from rosie_cli.memory.schema import Arg
from rosie_cli.memory.working import Origin
from rosie_cli.tasks.innate.mental import PERMANENTLY

if TYPE_CHECKING:
    from rosie_cli.interaction.grounding import Bound, Grounder


def edge_label(np: NounPhrase) -> str:
    """The label of a semantic edge a description names: ``the storage location of ...`` is
    ``storage location`` (its modifiers, sorted, then its head)."""
    return " ".join([*sorted(np.adjectives), *([np.head] if np.head else [])])


def remember_args(g: Grounder, command: Command, bound: Bound) -> list[Arg]:
    """``Remember A as B``: two descriptions of one thing; permanently, ``B`` is the label
    of an edge from its owner (``the storage location of a soda``)."""
    if command.object is None or command.alias is None:
        raise DialogueError("What should I remember, and as what?", text=command.text,
                            examples=("Remember the current location as the starting "
                                      "location.",))
    if not command.permanently and command.alias.of is not None:
        raise Unclear(Doubt.PERMANENCE, templates.PERMANENT_QUESTION)
    thing = g.resolve(command.object)
    first = Arg("arg1", bound.ref(thing))
    if not command.permanently:
        alias = g.agent.resolver.resolve(command.alias, other_than=thing.handle)
        return [first, Arg("arg2", bound.ref(alias))]
    owner = command.alias.of
    if owner is None:
        raise DialogueError("Permanently remember it as what of what?", text=command.text,
                            examples=("Permanently remember the fridge as the storage "
                                      "location of a soda.",))
    return [first, Arg("arg2", edge_label(command.alias)),
            Arg("arg3", bound.ref(g.resolve(owner))),
            Arg("mode", PERMANENTLY)]


def recall_args(g: Grounder, command: Command, bound: Bound) -> list[Arg]:
    """``Recall the L of X`` (semantic) or ``Recall the Q when C`` (episodic)."""
    query = command.object
    if query is None or (query.of is None and command.when is None):
        raise DialogueError("Recall what? Say what of what, or when.", text=command.text,
                            examples=("Recall the storage location of the ketchup.",
                                      "Recall the current location when Alice was "
                                      "visible."))
    if command.when is not None:
        cue = bound.ref(g.resolve(command.when.subject))
        return [Arg("arg1", bound.ref(g.resolve(query))),
                Arg("when", cue, command.when.name)]
    assert query.of is not None
    asked = g.resolve(replace(query, of=None))
    if asked.handle is not None and not _only_described(g, asked.handle):
        # "the office of Charlie" asks which thing it is: a description, not the main
        # office that happens to be an office too
        asked = Referent(None, asked.words, phrase=asked.phrase)
    return [Arg("arg1", bound.ref(asked)),
            Arg("arg2", bound.ref(g.resolve(query.of)))]


def _only_described(g: Grounder, handle: str) -> bool:
    entity = g.agent.memory.entity(handle)
    return entity.anchor is None and entity.origin in (Origin.DESCRIBED, Origin.IMPLICIT)
