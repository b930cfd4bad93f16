"""Closed vocabularies of predicate names the agent's own machinery relies on."""

from __future__ import annotations

from enum import StrEnum


class StateWord(StrEnum):
    """Unary state predicates; each has a complement and exactly one of a pair holds."""

    OPEN = "open"
    CLOSED = "closed"
    GRABBED = "grabbed"
    NOT_GRABBED = "not-grabbed"
    ACTIVATED = "activated"
    NOT_ACTIVATED = "not-activated"
    VISIBLE = "visible"
    NOT_VISIBLE = "not-visible"
    REACHABLE = "reachable"
    NOT_REACHABLE = "not-reachable"
    CONFIRMED = "confirmed"
    NOT_CONFIRMED = "not-confirmed"
    HOLDING_OBJECT = "holding-object"
    NOT_HOLDING_OBJECT = "not-holding-object"
    LOCKED = "locked"
    NOT_LOCKED = "not-locked"


_PAIRS = (
    (StateWord.OPEN, StateWord.CLOSED),
    (StateWord.GRABBED, StateWord.NOT_GRABBED),
    (StateWord.ACTIVATED, StateWord.NOT_ACTIVATED),
    (StateWord.VISIBLE, StateWord.NOT_VISIBLE),
    (StateWord.REACHABLE, StateWord.NOT_REACHABLE),
    (StateWord.CONFIRMED, StateWord.NOT_CONFIRMED),
    (StateWord.HOLDING_OBJECT, StateWord.NOT_HOLDING_OBJECT),
    (StateWord.LOCKED, StateWord.NOT_LOCKED),
)

COMPLEMENT: dict[str, str] = {}
for _a, _b in _PAIRS:
    COMPLEMENT[_a.value] = _b.value
    COMPLEMENT[_b.value] = _a.value


class SpatialRelation(StrEnum):
    """Binary relations computed from (believed) geometry."""

    ON = "on"
    IN = "in"


class ContextPredicate(StrEnum):
    """Predicates that describe the current task context, never the world. A rule's conditions
    test them like world facts: ``^arg1(e3)``, ``^arg2(on, e7)``, ``^goal(on, e3, e7)``."""

    ARG1 = "^arg1"
    ARG2 = "^arg2"
    GOAL = "^goal"


def is_context(name: str) -> bool:
    return name.startswith("^")


#: Marks the agent's mind puts on a thing it thought about (it recalled it, it is the answer):
#: perception never reports them, so they do not stop a percept from matching.
MIND_MARKS = frozenset({"recalled", "answered", "answer"})
#: Words of what a mental or communicative subtask brings about (an answer, what was recalled,
#: that nothing was): a task's description of one is not a thing until the subtask is done.
OUTCOMES = MIND_MARKS | {"nothing"}
#: Words that describe a thing by what someone thinks of it ("the desired drink"): no percept
#: can show that, so such a description anchors only by remembering (ch. 7.3.5).
MENTAL_MODIFIERS = frozenset({"desired", "preferred", "starting", "storage", "relieving",
                              "current", "other"})
#: Failure knowledge (ch. 7.2.2): ``blocks(x, y)``, the open x is in the way of every place to
#: stand beside y (an open drawer under the counter); closing x would make room.
BLOCKS = "blocks"
#: What a container holds: ``contains(e3, water)``; the substance is a constant (a concept
#: word, like a colour), not an entity. Perception reports it; pour and the cooler's button
#: bring it about (ch. 8.4.2).
CONTAINS = "contains"
#: A part of another thing: ``part-of(e4, e2)``, the button of the water cooler (perceived);
#: a part is on what it is part of ("the blue button on the watercooler").
PART_OF = "part-of"
#: The value fact of a message: ``says(m3, "I will be late.")``, the quoted sentence it holds.
#: Category words make facts of one argument named after the word (``sentence(e5)`` for "the
#: sentence"), so this name is one no noun, adjective, ontology word or catalogue category is
#: (tests/test_input_crashes.py checks it).
SAYS = "says"
#: The fact that an entity exists only as such a description so far: perception cannot anchor
#: it and looking cannot find it; it becomes a thing when remembered as one.
IMAGINED = "imagined"

#: The argument role of how long a task goes on ("Observe Bob for three minutes."): its value
#: is a duration (``3 minutes``), simulated time from when the task started.
FOR = "for"
#: The argument roles of start clauses (ch. 9.3, Table 9.2): ``after`` (a delay, ``30
#: seconds``), ``at`` (a time of day, ``8:15``), ``once`` (an entity and the state it is to be
#: seen in: "when the fridge is open"; ``when`` is recall's cue). Like end clauses, modifiers
#: of any task, not arguments it was taught with.
AFTER, AT, ONCE = "after", "at", "once"
START_ROLES = frozenset({AFTER, AT, ONCE})
#: The argument role of a fixed repetition ("... three times", ch. 9.5.1): how many times the
#: whole task is done, its arguments the same.
TIMES = "times"
#: The category of what happens rather than is (a meeting): perception cannot see it; what
#: the instructor tells of it ("The meeting is over.") is what the agent believes.
EVENT = "event"

#: the properties only a measurement reveals (ch. 5.4.1): ``weight(e, "312")``
MEASURED = ("weight", "temperature")
