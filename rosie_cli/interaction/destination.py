"""What a destination ``to`` means: "Move the fork to the table." is onto it.

A task that takes ``to`` (going to a place, giving or saying to someone) keeps it, and so does
a target that is a person or a place ("Deliver the stapler to Alice."). Otherwise ``to`` means
``on`` or ``in`` by what the agent believes the target affords (its categories' affordances in
the ontology, ch. 5.1): a surface ``on``, a receptacle ``in``. A target that affords both is
truly ambiguous (a stove: on it, or in the oven?), so the agent asks; one that affords neither
is not a place to put something, and the agent says so.
"""

from __future__ import annotations

from rosie_cli.errors import DialogueError
from rosie_cli.grammar.messages import Command
from rosie_cli.interaction.reference import Referent
from rosie_cli.memory.ontology import Affordance, Ontology
from rosie_cli.memory.working import WorkingMemory
from rosie_cli.tasks.innate import BY_WORD

TO = "to"
#: what a person or a place is believed to be: ``to`` them is ``to``
_PLACES = frozenset({"person", "location"})
ON, IN = "on", "in"


def takes_to(verb: str) -> bool:
    """Whether the task of this verb is innate and takes ``to`` (go, give, say, describe)."""
    innate = BY_WORD.get(verb)
    return innate is not None and any(a.relation == TO for v in innate.variants
                                      for a in v.op.args)


def meant_relation(command: Command, target: Referent, memory: WorkingMemory,
                   ontology: Ontology) -> str | None:
    """``on``, ``in`` or ``to`` for a destination ``to``; None when the target affords both
    (the agent asks). Raises :class:`DialogueError` when it affords neither."""
    if takes_to(command.verb):
        return TO
    kinds = _believed(target, memory, ontology)
    if kinds & _PLACES:
        return TO
    surface, receptacle = Affordance.SURFACE.value in kinds, Affordance.RECEPTACLE.value in kinds
    if surface and receptacle:
        return None
    if surface or receptacle:
        return ON if surface else IN
    phrase = target.phrase or "that"
    raise DialogueError(f"I can't put something on or in {phrase}: it is neither a surface "
                        "nor a receptacle.", text=command.text,
                        hint='Say where, e.g. "Move the fork onto the table."',
                        examples=("Move the fork onto the table.", "Put the mug into the pantry."))


def _believed(target: Referent, memory: WorkingMemory, ontology: Ontology) -> set[str]:
    """What the agent believes the target is and affords: an entity in mind by its facts;
    one only described by the categories of its words (a name alone names a person)."""
    if target.handle is not None and target.handle in memory:
        return memory.properties(target.handle)
    words = [w for w in target.words if w in ontology]
    if not words:
        return {"person"} if target.name is not None else set(target.words)
    return set(ontology.kinds(words))


def source_relation(target: Referent, memory: WorkingMemory) -> str:
    """``on`` a surface, else ``in``: how a thing taken from ``target`` ("from the table") is
    there."""
    handle = target.handle
    kinds = memory.properties(handle) if handle and handle in memory else set()
    return ON if Affordance.SURFACE.value in kinds else IN
