"""Messages: the meaning of one instructor sentence, as frozen data.

The transformer builds these from a parse; nothing here knows the world. Referring
expressions stay unresolved (:class:`NounPhrase`); the interaction layer resolves them.
"""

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


@dataclass(frozen=True)
class GoalDescription:
    """``The [only] goal is that ...``: a conjunction of predicates."""

    predicates: tuple[GoalPredicate, ...]
    only: bool = False
    text: str = ""

    @property
    def maintain(self) -> bool:
        """A maintenance goal: one of its clauses says "always"."""
        return any(p.always for p in self.predicates)


@dataclass(frozen=True)
class Conditional:
    """``If <condition> then <command>``: a subtask to do when the condition holds (ch. 8)."""

    condition: GoalPredicate
    command: Command
    text: str = ""
    #: more conditions, all to hold ("If the fridge is closed and the cup is on the table")
    also: tuple[GoalPredicate, ...] = ()
    #: "then first ...": at a decision point, a permanent split, not a branch that rejoins
    first: bool = False

    @property
    def conditions(self) -> tuple[GoalPredicate, ...]:
        return (self.condition, *self.also)


@dataclass(frozen=True)
class ConditionalGoal:
    """``If <conditions>, then the [only] goal is that ...``: a goal of the task for when the
    conditions hold, a branch of its goal graph (ch. 9.4.3)."""

    conditions: tuple[GoalPredicate, ...]
    goal: GoalDescription
    text: str = ""


@dataclass(frozen=True)
class ConditionalEnd:
    """``If a sentry is present, then finish the task.``: the task ends there when the
    conditions hold (ch. 9.4.3)."""

    conditions: tuple[GoalPredicate, ...]
    text: str = ""


@dataclass(frozen=True)
class BlockStart:
    """``If <conditions>, then do the following tasks.``: the steps that follow, until ``End of
    if.``, are one branch of the goal graph that rejoins (beyond the dissertation, 9.7, Fig.
    9.12). With no conditions (``Otherwise.``, ``Otherwise, do the following tasks.``, only
    after an ``Otherwise``), the else branch of the block being taught."""

    conditions: tuple[GoalPredicate, ...] = ()
    text: str = ""


@dataclass(frozen=True)
class BlockEnd:
    """``End of if.`` (``That is the end of the if.``, ``End the branch.``): the innermost
    block being taught is closed; its branches merge."""

    text: str = ""


@dataclass(frozen=True)
class Otherwise:
    """``Otherwise, <step | conditional | goal | done | block>``: the else branch of the last
    conditional taught at this decision point (9.7), or of the block being taught."""

    then: (Command | Conditional | ConditionalGoal | ConditionalEnd | GoalDescription | Done
           | BlockStart)
    text: str = ""


@dataclass(frozen=True)
class Answer:
    """An answer to a question the agent asked someone (Table B.4): a quoted sentence or a
    noun phrase (``A water.``, ``Officer Mercer.``); yes and no are :class:`YesNo`."""

    quote: str | None = None
    np: NounPhrase | None = None
    text: str = ""


@dataclass(frozen=True)
class Placement:
    """``On.``, ``Into the box.``: which relation is meant, the answer to "Should I put it on
    or in the stove?"; ``target`` when the answer names the destination again."""

    relation: str
    target: NounPhrase | None = None
    text: str = ""


@dataclass(frozen=True)
class NewVerb:
    """A command whose verb is a word no lexicon entry knows, and not a typo of one
    ("Guide Alice."): the agent may learn it as the verb of a new task."""

    word: str
    start: int
    end: int
    text: str = ""


@dataclass(frozen=True)
class Statement:
    """A fact told to the agent: "The stapler is in the copy room." """

    predicate: GoalPredicate
    text: str = ""


@dataclass(frozen=True)
class Unknown:
    """``Unknown.``: the instructor does not know either."""

    text: str = ""


@dataclass(frozen=True)
class Done:
    """``You are done.``"""

    text: str = ""


@dataclass(frozen=True)
class YesNo:
    """``Yes.`` / ``No.``"""

    value: bool
    text: str = ""


@dataclass(frozen=True)
class Opportunistic:
    """``Whenever <conditions>, <command>``: a task to do at any decision point of any task
    when the conditions hold, interrupting it (ch. 9.4.4)."""

    conditions: tuple[GoalPredicate, ...]
    command: Command
    text: str = ""


@dataclass(frozen=True)
class ListStart:
    """``Complete the following tasks.``: the tasks that follow, until the end of the list, are
    one goal, done in any order (ch. 8.2.1). With conditions (``If you are in the motorpool,
    then complete the following tasks.``, ch. 10.2.5): a to-do list on a branch."""

    conditions: tuple[GoalPredicate, ...] = ()
    text: str = ""


@dataclass(frozen=True)
class ListEnd:
    """``End of list.``"""

    text: str = ""


class Control(StrEnum):
    INTERRUPT = "interrupt"
    CONTINUE = "continue"


@dataclass(frozen=True)
class TaskControl:
    """``Interrupt check.`` / ``Continue check.``: stop at the task's next decision point and
    ask for steps to insert there, or choose the next goal from the graph again (ch. 9.4.5)."""

    control: Control
    verb: str
    text: str = ""


@dataclass(frozen=True)
class Forget:
    """``Forget move.``: forget a learned task and every rule learned from it (once the
    instructor confirms)."""

    verb: str
    text: str = ""
    #: the instructor said yes when asked
    confirmed: bool = False


@dataclass(frozen=True)
class Undo:
    """``Undo.``: know again what was known before the last instruction that taught
    something."""

    text: str = ""


class RepeatKind(StrEnum):
    """How a repeat block ends (ch. 9.5): after so many times, when its clause comes to hold,
    or as soon as its clause stops holding."""

    COUNT = "count"
    UNTIL = "until"
    WHILE = "while"
    #: once for each thing a description fits when the loop begins (``each``)
    EACH = "each"


@dataclass(frozen=True)
class RepeatStart:
    """``Repeat the following tasks three times.`` (``until ...``, ``while ...``): the steps
    that follow, until ``Repeat.``, are a loop of the task being taught (ch. 9.5.1-9.5.2).
    "The table is clear" is read as "no objects are on the table"."""

    kind: RepeatKind
    count: int = 0
    conditions: tuple[GoalPredicate, ...] = ()
    text: str = ""
    #: the things a for-each block goes through ("Do the following tasks for each plate on
    #: the table."): a description, no one referent
    each: NounPhrase | None = None


@dataclass(frozen=True)
class RepeatEnd:
    """``Repeat.`` (``End the loop.``): the innermost loop being taught is closed."""

    text: str = ""


@dataclass(frozen=True)
class ForEach:
    """``For each plate on the table, move it into the sink.``: the command once for each
    thing the description fits when the loop starts; ``it`` is the current one (ch. 9.7)."""

    each: NounPhrase
    command: Command
    text: str = ""


Message = (Command | Conditional | GoalDescription | Statement | Done | YesNo | Unknown
           | Answer | Placement | NewVerb | ListStart | ListEnd | Opportunistic
           | ConditionalGoal | ConditionalEnd | Otherwise | TaskControl
           | RepeatStart | RepeatEnd | ForEach | BlockStart | BlockEnd | Forget | Undo)
