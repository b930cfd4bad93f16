"""The phrases of a message: noun phrases, measures, start clauses, commands and goal
predicates, as frozen data (the parts :mod:`rosie_cli.grammar.messages` builds sentences of)."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum


class Determiner(StrEnum):
    """The form of a referring expression, which fixes its cognitive status (Table 5.3)."""

    THE = "the"  # uniquely identifiable
    A = "a"  # type identifiable
    IT = "it"  # in focus
    THIS = "this"  # activated
    NAME = "name"  # a proper name ("Mary")
    NO = "no"  # a negative quantifier: nothing that fits the description (8.1.3)
    #: a substance named by a bare mass noun ("contains water"): a constant, not an entity
    SUBSTANCE = "substance"


@dataclass(frozen=True)
class RelationPhrase:
    """A relation to another referent: ``onto the table`` is ``RelationPhrase("on", the table)``."""

    relation: str
    target: NounPhrase


@dataclass(frozen=True)
class NounPhrase:
    """A referring expression: determiner, adjectives, head noun, optional restrictive relation.

    ``adjectives`` are canonical property words (``green``, ``closed``, ``preferred``);
    ``head`` is a category word (``mug``) or None for ``it`` and proper names.
    """

    determiner: Determiner
    head: str | None = None
    adjectives: tuple[str, ...] = ()
    name: str | None = None
    restriction: RelationPhrase | None = None
    text: str = ""
    #: the owner in ``the storage location of the ketchup`` (an edge of semantic memory)
    of: NounPhrase | None = None
    #: ``the heaviest block``: the canonical superlative word (``heaviest``), the one the rest
    #: of the description fits with the most or the least of a property
    #: (``Lexicon.superlatives`` says which); only with the determiner ``the``
    superlative: str | None = None

    def describe(self) -> str:
        words = (self.determiner.value, self.superlative or "", *self.adjectives,
                 self.head or self.name or "")
        return self.text or " ".join(w for w in words if w)


@dataclass(frozen=True)
class Measure:
    """A quantity: ``two meters`` is ``Measure(2.0, "meters")``."""

    value: float
    unit: str

    def __str__(self) -> str:
        unit = self.unit[:-1] if self.value == 1 and self.unit.endswith("s") else self.unit
        return f"{self.value:g} {unit}"


class StartKind(StrEnum):
    AFTER = "after"
    AT = "at"
    WHEN = "when"


@dataclass(frozen=True)
class Start:
    """When a task begins (ch. 9.3): after a delay, at a time of day (``"8:15"``, 24-hour), or
    when a condition is perceived."""

    kind: StartKind
    delay: Measure | None = None
    clock: str | None = None
    condition: GoalPredicate | None = None


@dataclass(frozen=True)
class ClockTime:
    """A time of day, 24-hour ``HH:MM`` ("until 8:15 pm" is ``20:15``)."""

    clock: str


@dataclass(frozen=True)
class Command:
    """An imperative: ``verb`` is the canonical task word (``move``, ``pick-up``, ``turn-on``).

    ``concept`` is a direction word (``left``, ``north``, ``forward``), ``measure`` a quantity,
    ``until`` an end clause ("until the mug is visible"). ``quote`` is a quoted sentence, one
    value ("Say \"The meeting is at 1:00.\" to Alice."); ``recipient`` the person asked or told
    ("Ask Alice ..."); ``alias`` the second description of remember ("... as the starting
    location"), ``permanently`` for long-term remember; ``when`` the cue of an episodic recall
    ("... when Alice was visible").
    """

    verb: str
    object: NounPhrase | None = None
    destination: RelationPhrase | None = None
    text: str = ""
    concept: str | None = None
    measure: Measure | None = None
    until: GoalPredicate | None = None
    quote: str | None = None
    recipient: NounPhrase | None = None
    alias: NounPhrase | None = None
    permanently: bool = False
    when: GoalPredicate | None = None
    #: "Observe Bob for three minutes.": how long the task goes on (simulated time)
    duration: Measure | None = None
    #: "Keep the door closed.": the state the object is to be in (its relation in the task)
    state: str | None = None
    #: "After thirty seconds, ...": when the task begins
    start: Start | None = None
    #: "... three times": how often the whole task is done (its arguments the same)
    times: int = 1
    #: "Fill the mug with water.": the substance (a mass noun, a constant: not an entity)
    substance: str | None = None
    #: "Follow Bob until 15:45.": the time of day the task ends (24-hour ``HH:MM``)
    end_clock: str | None = None
    #: "Move a plate from the table into the sink.": where the object is (it says which one
    #: is meant; no argument of the task)
    source: RelationPhrase | None = None


#: "nothing is on the table": the word, and the category the quantifier ranges over.
NOTHING = "nothing"
ANY_OBJECT = "object"

#: The predicate of "the mug contains water" (the belief fact of perception, memory.vocabulary).
CONTAINS = "contains"

#: The predicate of "there is a NP": something fitting the description is in mind.
EXISTS = "exists"
#: The predicate of "you are in the kitchen": the room the robot is in (the belief's own fact).
CURRENT = "current"


@dataclass(frozen=True)
class GoalPredicate:
    """One conjunct of a goal: ``name(subject[, object])``; ``object`` None for a property.
    A subject with the determiner ``no`` ("no forks are in the sink") quantifies: nothing
    that fits its description stands in the relation (a negative goal, 8.1.3)."""

    name: str
    subject: NounPhrase
    object: NounPhrase | None = None
    negated: bool = False
    #: "the door is always closed": to be kept, not only achieved (ch. 8.1.2)
    always: bool = False
