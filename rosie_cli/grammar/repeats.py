"""The loop constructions of the grammar (ch. 9.5, 9.7): "Repeat the following tasks three
times." ... "Repeat.", "For each plate on the table, move it into the sink.", and a command
with where its object comes from ("Move a plate from the table into the sink."). A base of the
message builder (grammar/transformer.py): one method per rule."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from lark import Token, v_args
from lark.tree import Meta

from rosie_cli.grammar.clauses import ClauseBuilder
from rosie_cli.grammar.lexicon import WordClass
from rosie_cli.grammar.messages import (
    ANY_OBJECT,
    Command,
    Determiner,
    ForEach,
    GoalPredicate,
    NounPhrase,
    RelationPhrase,
    RepeatEnd,
    RepeatKind,
    RepeatStart,
)

#: The relation of the source of a command ("from the table").
FROM = "from"
#: "the table is clear": nothing is on it; "the sink is empty": nothing is in it.
_CLEARED = {"clear": "on", "empty": "in"}


class _Clauses:
    """The clauses of an until or while clause, before they are folded into the repeat."""

    def __init__(self, kind: RepeatKind, clauses: tuple[GoalPredicate, ...]) -> None:
        self.kind = kind
        self.clauses = clauses


@v_args(meta=True)
class RepeatBuilder(ClauseBuilder):
    def repeat_start(self, meta: Meta, children: list[Any]) -> RepeatStart:
        how = children[-1]
        if isinstance(how, NounPhrase):  # "Repeat the following tasks for each plate ..."
            return RepeatStart(RepeatKind.EACH, each=how, text=self.sentence)
        if isinstance(how, _Clauses):
            return RepeatStart(how.kind, conditions=how.clauses, text=self.sentence)
        return RepeatStart(RepeatKind.COUNT, count=int(how), text=self.sentence)

    def loop_until(self, meta: Meta, children: list[Any]) -> _Clauses:
        return _Clauses(RepeatKind.UNTIL, _predicates(children))

    def loop_while(self, meta: Meta, children: list[Any]) -> _Clauses:
        return _Clauses(RepeatKind.WHILE, _predicates(children))

    def cleared(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        """``the table is clear``: no objects are on the table (a negative quantifier)."""
        target = next(c for c in children if isinstance(c, NounPhrase))
        word = str(children[-1]).lower()
        nothing = NounPhrase(Determiner.NO, head=ANY_OBJECT, text=f"{word}")
        return GoalPredicate(_CLEARED[word], nothing, target)

    def repeat_end(self, meta: Meta, children: list[Any]) -> RepeatEnd:
        return RepeatEnd(text=self.sentence)

    def for_each(self, meta: Meta, children: list[Any]) -> ForEach:
        each = next(c for c in children if isinstance(c, NounPhrase))
        return ForEach(each, replace(children[-1], text=self.sentence), text=self.sentence)

    def each_start(self, meta: Meta, children: list[Any]) -> RepeatStart:
        """``Do the following tasks for each plate on the table.``: a for-each block."""
        each = next(c for c in children if isinstance(c, NounPhrase))
        return RepeatStart(RepeatKind.EACH, each=each, text=self.sentence)

    def each(self, meta: Meta, children: list[Any]) -> NounPhrase:
        """``plate on the table`` after "for each": a description of the things in mind."""
        noun = next(c for c in children if isinstance(c, Token) and c.type == "NOUN")
        restriction = next((c for c in children if isinstance(c, RelationPhrase)), None)
        return NounPhrase(Determiner.A, head=self._word(WordClass.NOUN, noun),
                          adjectives=tuple(c for c in children if isinstance(c, str)
                                           and not isinstance(c, Token)),
                          restriction=restriction, text=self._text(meta))

    def source(self, meta: Meta, children: list[Any]) -> RelationPhrase:
        return RelationPhrase(FROM, children[0])

    def source_action(self, meta: Meta, children: list[Any]) -> Command:
        """``Move a plate from the table into the sink.``: where the object is, and where it
        is to go."""
        verb, obj, source, destination = children
        return Command(self._verb(verb), obj, destination, source=source)

    def _verb(self, token: Any, particle: Any = None, after: str | None = None) -> str:
        raise NotImplementedError


def _predicates(children: list[Any]) -> tuple[GoalPredicate, ...]:
    return tuple(c for c in children if isinstance(c, GoalPredicate))
