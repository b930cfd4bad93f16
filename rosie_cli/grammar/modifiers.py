"""The modifier constructions of the grammar (ch. 9.3-9.5): start and end clauses by the clock
("At 8:15, ...", "until 15:45"), after a delay or when something is so; a fixed repetition
("... three times"); conditions ("If the cup is a utensil, then ...") and what they may lead
to: a step, a goal, the end of the task, the else branch; opportunistic tasks ("Whenever you
see ..."). A base of the message builder (grammar/transformer.py): one method per rule."""

from __future__ import annotations

from typing import Any

from lark import v_args
from lark.tree import Meta

from rosie_cli.errors import ParseError
from rosie_cli.grammar.clauses import ClauseBuilder, has_token, is_token
from rosie_cli.grammar.lexicon import WordClass
from rosie_cli.grammar.messages import (
    CURRENT,
    EXISTS,
    ClockTime,
    Conditional,
    ConditionalEnd,
    ConditionalGoal,
    GoalPredicate,
    Opportunistic,
    Otherwise,
    Start,
    StartKind,
)

#: how many times a task may be done at most ("... three times")
MAX_TIMES = 100


@v_args(meta=True)
class ModifierBuilder(ClauseBuilder):
    def times(self, meta: Meta, children: list[Any]) -> int:
        """``three times``, ``for 3 times``, ``twice``: a whole number from 1 to 100."""
        (number,) = children
        if number.type == "TWICE":
            return 2
        value = str(number) if number.type == "DIGITS" else self._word(WordClass.NUMBER, number)
        count = float(value)
        if not count.is_integer() or not 1 <= count <= MAX_TIMES:
            raise ParseError(f"I can do a task from 1 to {MAX_TIMES} times, not {value}.",
                             text=self.sentence, examples=("Turn left four times.",))
        return int(count)

    def after_start(self, meta: Meta, children: list[Any]) -> Start:
        return Start(StartKind.AFTER, delay=children[0])

    def at_start(self, meta: Meta, children: list[Any]) -> Start:
        """``At 8:15``, ``at 8:15 pm``: a time of day, read as 24-hour ``HH:MM``."""
        clock = self._clock(str(children[0]), ("At 8:15, scan.", "At 15:45, scan."))
        return Start(StartKind.AT, clock=clock)

    def until_time(self, meta: Meta, children: list[Any]) -> ClockTime:
        """``until 15:45``, ``till 5:30 pm``: the time of day the task ends."""
        return ClockTime(self._clock(str(children[0]), ("Follow Bob until 15:45.",
                                                        "Scan until 8:20 am.")))

    def _clock(self, text: str, examples: tuple[str, ...]) -> str:
        """``8:15 pm`` -> ``20:15``; hours to 23 (to 12 with am or pm), minutes to 59."""
        clock, _, half = text.partition(" ")
        hours, minutes = (int(p) for p in clock.split(":"))
        if hours > 23 or minutes > 59 or (half and not 1 <= hours <= 12):
            raise ParseError(f"{text} is not a time of day.", text=self.sentence,
                             examples=examples)
        if half == "pm" and hours < 12:
            hours += 12
        elif half == "am" and hours == 12:
            hours = 0
        return f"{hours:02d}:{minutes:02d}"

    def when_start(self, meta: Meta, children: list[Any]) -> Start:
        return Start(StartKind.WHEN, condition=children[0])

    def conditional(self, meta: Meta, children: list[Any]) -> Conditional:
        *conditions, command = [c for c in children if not is_token(c, "FIRST")]
        return Conditional(conditions[0], command, text=self.sentence,
                           also=tuple(conditions[1:]), first=has_token(children, "FIRST"))

    def conditional_goal(self, meta: Meta, children: list[Any]) -> ConditionalGoal:
        *conditions, goal = [c for c in children if not is_token(c, "THEN")]
        return ConditionalGoal(tuple(conditions), goal, text=self.sentence)

    def conditional_end(self, meta: Meta, children: list[Any]) -> ConditionalEnd:
        conditions = [c for c in children if isinstance(c, GoalPredicate)]
        return ConditionalEnd(tuple(conditions), text=self.sentence)

    def otherwise(self, meta: Meta, children: list[Any]) -> Otherwise:
        return Otherwise(children[-1], text=self.sentence)

    def opportunistic(self, meta: Meta, children: list[Any]) -> Opportunistic:
        *conditions, command = children
        return Opportunistic(tuple(conditions), command, text=self.sentence)

    def category(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        """``the cup is a utensil``, ``the drink is water``: what kind of thing it is."""
        negated = has_token(children, "NOT")
        subject, word = [c for c in children
                         if not (is_token(c, "NOT") or is_token(c, "BE") or
                                 is_token(c, "ALWAYS"))]
        word_class = WordClass.KIND if word.type == WordClass.KIND.terminal else WordClass.NOUN
        return GoalPredicate(self._word(word_class, word), subject, None, negated)

    def location(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        """``you are in the kitchen``: the room the robot is in is that one."""
        return GoalPredicate(CURRENT, children[0])

    def existence(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        return GoalPredicate(EXISTS, children[0])
