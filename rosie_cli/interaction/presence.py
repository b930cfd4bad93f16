"""Presence in a condition ("if a sentry is present", "if an extinguisher is not present",
ch. 10): believed in the room the robot is in, not only in view now. ``X is present`` is
``in(X, ?here) and current(?here)``; ``an X is not present`` is that nothing of that kind is
there (tasks/conditions.py: a negated conjunction over ``?any``). The agent looks around a room
once before it decides on such a condition (tasks/execution/goals.py ``look_first``)."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from rosie_cli.grammar.messages import CURRENT, Determiner, GoalPredicate, NounPhrase
from rosie_cli.interaction.destination import IN
from rosie_cli.interaction.reference import Referent
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.working import EntityKind, WorkingMemory
from rosie_cli.tasks.conditions import HERE
from rosie_cli.tasks.innate.communication import description_fact
from rosie_cli.tasks.tcn import ANY, NEGATED

if TYPE_CHECKING:
    from rosie_cli.interaction.grounding import Bound


PRESENT = "present"
#: the category of whoever makes a room not empty
PERSON = "person"


def is_room(target: Referent, memory: WorkingMemory) -> bool:
    """Whether a referent is a location (a room, a hallway)."""
    return target.handle is not None and target.handle in memory and \
        memory.entity(target.handle).kind is EntityKind.LOCATION


def nobody_in(room: NounPhrase, slot: Callable[[], str]) -> list[Fact]:
    """"If the current location is empty" (ch. 10.2.1: "if the room is empty (no people are
    present)"): no person is in the room; "the current location" is wherever the robot is
    when the task decides (``?here``), another room is that room (``slot``)."""
    where = [Fact(CURRENT, (HERE,))] if CURRENT in room.adjectives else []
    place = HERE if where else slot()
    facts = [Fact(IN, (ANY, place)), *where, description_fact(PERSON, ANY)]
    return [Fact(NEGATED + f.name, f.args) for f in facts]


def present(p: GoalPredicate, bound: Bound, resolve: Callable[[NounPhrase], Referent]
            ) -> list[Fact]:
    """The facts of a presence condition (``bound``: the message's referents)."""
    where = [Fact(CURRENT, (HERE,))]
    if p.negated and p.subject.determiner is Determiner.A:  # none of the kind is here
        words = [*p.subject.adjectives, *([p.subject.head] if p.subject.head else [])]
        kind = [description_fact(w, ANY) for w in words]
        return [Fact(NEGATED + f.name, f.args) for f in (Fact(IN, (ANY, HERE)), *where, *kind)]
    subject = bound.ref(resolve(p.subject))
    facts = [Fact(IN, (subject, HERE)), *where]
    return [Fact(NEGATED + f.name, f.args) for f in facts] if p.negated else facts
