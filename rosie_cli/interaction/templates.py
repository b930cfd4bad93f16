"""The agent's words: utterance templates and descriptions of entities and tasks."""

from __future__ import annotations

from collections.abc import Iterable

from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import AFTER, AT, IMAGINED, MEASURED, ONCE, SAYS, TIMES
from rosie_cli.memory.working import EntityKind, WorkingMemory
from rosie_cli.tasks.ends import UNTIL_OBJECT, UNTIL_TIME
from rosie_cli.tasks.innate.checks import Amount
from rosie_cli.world.types import Failure


def _a(description: str) -> str:
    return f"an {description}" if description[:1] in "aeiou" else f"a {description}"


def _place(name: str) -> str:
    """``kitchen`` -> ``the kitchen``; ``alice's office`` -> ``Alice's office``."""
    owner, _, rest = name.partition("'s ")
    return f"{owner.capitalize()}'s {rest}" if rest else f"the {name}"


def task_word(handle: str) -> str:
    """``move1`` -> ``move``; ``!pick-up`` -> ``pick-up``."""
    return handle.lstrip("!").rstrip("0123456789") or handle


def next_goal_question(task: str) -> str:
    return f"What is the next goal or subtask of {task_word(task)}?"


def otherwise_question(task: str, taught: list[str]) -> str:
    """At a decision point with a branch for each condition taught and no else, none of
    them holding: ``I know what to do for store if the blue soda is a utensil. What should I
    do otherwise?``"""
    return f"I know what to do for {task_word(task)} if {' or if '.join(taught)}. What " \
           "should I do otherwise?"


LIST_ITEM_QUESTION = 'Give me another task or say "You are done."'


def next_subtask_question(task: str) -> str:
    return f"What do I do next for {task_word(task)}?"


def find_help_question(description: str, named: bool = False) -> str:
    what = description.capitalize() if named else f"the {description}"
    return f"I can't find {what}, can you help?"


def new_verb_question(word: str) -> str:
    return f'I don\'t know the word "{word}". Is it a new task?'


def relation_question(target: str) -> str:
    """``Should I put it on or in the stove?``"""
    return f"Should I put it on or in {target}?"


PERMANENT_QUESTION = "Should I remember that permanently?"
READY = "I'm ready for a new task."
NOTED = "Okay."
STOPPED = "I stopped."


def rule_count(n: int) -> str:
    """"1 rule", "8 rules"."""
    return f"{n} rule" if n == 1 else f"{n} rules"


def forget_question(word: str, rules: int) -> str:
    return f"Should I forget {word}, and the {rule_count(rules)} I learned for it?"


def forgot(word: str, rules: int) -> str:
    return f"I forgot {word} ({rule_count(rules)})."


def undone(what: str, stopped: bool) -> str:
    also = " The task I was doing stopped." if stopped else ""
    return f"I undid what I learned last: {what}.{also}"


def not_kept(words: list[str]) -> str:
    """Tasks stopped before anything was taught for them are not kept."""
    return f"Nothing was taught for {' or '.join(words)} yet, so I don't keep it."


def gave_up(task: str, why: str | None = None) -> str:
    """Giving up on a task that did not end; ``why``: a loop that did not exit (ch. 9.5)."""
    return f"I gave up on {task_word(task)}: {why or 'it took too many steps'}."


#: Why a motor command failed, as the agent says it.
FAILURE_REASONS: dict[Failure, str] = {
    Failure.UNKNOWN_TARGET: "I don't know where that is",
    Failure.NOTHING_THERE: "nothing is there",
    Failure.NOT_VISIBLE: "I can't see it",
    Failure.NOT_REACHABLE: "it is out of my reach",
    Failure.HAND_FULL: "my hand is full",
    Failure.NOT_HOLDING: "I'm not holding it",
    Failure.NOT_GRABBABLE: "it can't be picked up",
    Failure.NOT_OPENABLE: "it can't be opened or closed",
    Failure.NOT_ACTIVATABLE: "it can't be turned on or off",
    Failure.NOT_LOCKABLE: "it can't be locked or unlocked",
    Failure.NOT_PRESSABLE: "it can't be pressed",
    Failure.NOT_FILLABLE: "it can't hold a liquid",
    Failure.EMPTY: "there is nothing in it to pour",
    Failure.ALREADY: "it already is",
    Failure.CLOSED: "it is closed",
    Failure.NO_ROOM: "there is no room",
    Failure.NO_PATH: "something is in the way",
    Failure.BAD_DESTINATION: "I can't put it there",
    Failure.NOT_A_PERSON: "that is not a person",
    Failure.NOT_HEARD: "nobody was there to hear it",
    Failure.NEVER_HAPPENED: "it did not happen in ten minutes",
    Failure.ONLY_DESCRIBED: "I don't know which one that is yet",
    Failure.UNFIT_AMOUNT: "that is not a direction or an amount I can do",
}

#: What a steering or waiting command cannot take, what it takes, and examples.
AMOUNT_WORDS: dict[Amount, tuple[str, str, tuple[str, ...]]] = {
    Amount.DISTANCE: ("drive that", "I drive forward or backward by up to 100 meters, or "
                      "through a door", ("Drive forward 2 meters.", "Drive through the door.")),
    Amount.TURN: ("turn that", "I turn left, right or around, or by up to 360 degrees",
                  ("Turn left.", "Turn right 45 degrees.")),
    Amount.HEADING: ("orient that", "I orient north, south, east or west", ("Orient north.",)),
    Amount.DURATION: ("wait for that", "I wait for up to 60 minutes (3600 seconds), or until "
                      "something happens", ("Wait for ten seconds.",
                                            "Wait until Alice is visible.")),
}


def unfit_amount(amount: Amount) -> tuple[str, tuple[str, ...]]:
    """``I can't turn that: I turn left, right or around, or by up to 360 degrees.``, with
    examples."""
    doing, words, examples = AMOUNT_WORDS[amount]
    return f"I can't {doing}: {words}.", examples


class Describer:
    """Descriptions of believed entities and task operators, as the trace shows them."""

    def __init__(self, memory: WorkingMemory, colors: Iterable[str],
                 modifiers: Iterable[str] = ()) -> None:
        self.memory = memory
        self.colors = frozenset(colors)
        self.modifiers = frozenset(modifiers) - {"current", "grabbed", "recalled"}
        #: how each entity was last described, for one that has since been forgotten (or
        #: become one with another) and is still named in a note
        self._last: dict[str, str] = {}

    def entity(self, handle: str) -> str:
        """A message by its sentence; a description not (yet) of anything seen with its
        modifiers ("preferred drink", "answered soda"); else colour and category, or a name."""
        if handle not in self.memory:
            return self._last.get(handle, handle)
        text = self._entity(handle)
        self._last[handle] = text
        return text

    def _entity(self, handle: str) -> str:
        state = self.memory.state()
        sentence = next((f.args[1] for f in state.named_first(SAYS, handle)), None)
        if sentence is not None:
            return sentence
        base = self.memory.describe(handle, self.colors)
        entity = self.memory.entity(handle)
        if entity.anchor is not None or entity.kind is EntityKind.LOCATION or \
                self.memory.name_of(handle):
            return base
        words = sorted(self.memory.properties(handle) & self.modifiers)
        return " ".join([*words, base])

    def sentence(self, handle: str) -> str:
        """An English description of what the agent believes of an entity (describe)."""
        memory = self.memory
        if handle not in memory:
            return ""
        entity = memory.entity(handle)
        name = memory.name_of(handle)
        if entity.kind is EntityKind.LOCATION:
            where = _place(name) if name else self.entity(handle)
            return f"This is {where}." if memory.has("current", handle) else f"It is {where}."
        if memory.has(IMAGINED, handle):  # nothing is it yet
            return f"I only know it as the {self.entity(handle)}."
        what = name.capitalize() if name else _a(self.entity(handle))
        parts = [f"It is {what}"]
        if memory.has("grabbed", handle):
            parts.append("and I am holding it")
        support = [f for f in memory.relations_of(handle)
                   if f.args[0] == handle and f.name in ("on", "in") and f.args[1] in memory]
        # what it rests on or in before the room it is in
        support.sort(key=lambda f: memory.entity(f.args[1]).kind is EntityKind.LOCATION)
        if support:
            parts.append(f"{support[0].name} the {self.entity(support[0].args[1])}")
        state = memory.state()
        measured = [f"{f.name} {f.args[1]}" for name in MEASURED
                    for f in state.named_first(name, handle)]
        return " ".join(parts) + (f" ({', '.join(measured)})" if measured else "") + "."

    def op(self, op: Op) -> str:
        parts = []
        for arg in op.args:
            described = self.entity(arg.value)
            if arg.role in ("until", "when", ONCE):
                other = op.arg(UNTIL_OBJECT) if arg.role == "until" else None
                also = f", {self.entity(other.value)}" if other is not None else ""
                parts.append(f"{arg.role}1({arg.relation}({described}{also}))")
            elif arg.role == UNTIL_TIME:
                parts.append(f"until1({arg.value})")
            elif arg.role == UNTIL_OBJECT:
                continue
            elif arg.role in (AFTER, AT, TIMES):  # "after1(30 seconds)", "times1(3)"
                parts.append(f"{arg.role}1({described})")
            else:
                parts.append(f"{arg.relation}1({described})" if arg.relation else described)
        return f"{op.task}({', '.join(parts)})"
