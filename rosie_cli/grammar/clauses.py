"""The goal-clause constructions of the grammar (ch. 6.3.2, 8.1): what must hold, be kept or
never hold ("the soda is in the fridge", "the door is always closed", "no objects are on the
table"). The base of the message builder (grammar/transformer.py): one method per rule."""

from __future__ import annotations

from typing import Any

from lark import Token, Transformer, v_args
from lark.tree import Meta

from rosie_cli.grammar.lexicon import WordClass
from rosie_cli.grammar.messages import (
    ANY_OBJECT,
    CONTAINS,
    NOTHING,
    Determiner,
    GoalDescription,
    GoalPredicate,
    NounPhrase,
)


@v_args(meta=True)
class ClauseBuilder(Transformer[Token, Any]):
    """The goal clauses; the builder gives the words (``_word``), the spans (``_text``) and
    the sentence."""

    sentence: str

    def _word(self, word_class: WordClass, token: Token) -> str:
        raise NotImplementedError

    def _text(self, meta: Meta) -> str:
        raise NotImplementedError

    def _substance(self, token: Token) -> str:
        raise NotImplementedError

    def goal_description(self, meta: Meta, children: list[Any]) -> GoalDescription:
        only = any(is_token(c, "ONLY") or is_token(c, "ENDING") for c in children)
        clauses = tuple(c for c in children if isinstance(c, GoalPredicate))
        return GoalDescription(clauses, only=only, text=self.sentence)

    def relation_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        negated = has_token(children, "NOT")
        subject, relation, target = clause_parts(children)
        if subject.head == NOTHING and subject.determiner is Determiner.THE and not negated:
            subject = NounPhrase(Determiner.NO, head=ANY_OBJECT, text=subject.text)  # nothing is
        return GoalPredicate(self._word(WordClass.RELATION, relation), subject, target, negated,
                             has_token(children, "ALWAYS"))

    def none_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        """``no forks are in the sink``, ``there is nothing in the box``, ``no doors are
        open``: the subject is a negative quantifier."""
        subject, word, *rest = [c for c in children if not is_token(c, "BE")]
        if is_token(subject, "NOTHING"):
            subject = NounPhrase(Determiner.NO, head=ANY_OBJECT, text=str(subject))
        if rest:
            return GoalPredicate(self._word(WordClass.RELATION, word), subject, rest[0])
        word_class = WordClass.STATE if word.type == "STATE" else WordClass.SWITCH_STATE
        return GoalPredicate(self._word(word_class, word), subject)

    def none(self, meta: Meta, children: list[Any]) -> NounPhrase:
        *adjectives, noun = children
        word_class = WordClass.KIND if noun.type == "KIND" else WordClass.NOUN
        return NounPhrase(Determiner.NO, head=self._word(word_class, noun),
                          adjectives=tuple(adjectives), text=self._text(meta))

    def state_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        negated = has_token(children, "NOT")
        subject, state = clause_parts(children)
        if subject.head == NOTHING and subject.determiner is Determiner.THE and not negated:
            subject = NounPhrase(Determiner.NO, head=ANY_OBJECT, text=subject.text)  # nothing is
        return GoalPredicate(self._word(WordClass.STATE, state), subject, None, negated,
                             has_token(children, "ALWAYS"))

    def switch_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        negated = has_token(children, "NOT")
        subject, state = clause_parts(children)
        return GoalPredicate(self._word(WordClass.SWITCH_STATE, state), subject, None, negated,
                             has_token(children, "ALWAYS"))

    def modifier_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        negated = has_token(children, "NOT")
        subject, word = clause_parts(children)
        return GoalPredicate(self._word(WordClass.MODIFIER, word), subject, None, negated,
                             has_token(children, "ALWAYS"))

    def answer_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        subject, word = clause_parts(children)
        return GoalPredicate("yes" if word.type == "YES" else "no", subject)

    def holding_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        negated = has_token(children, "NOT")
        person, obj = clause_parts(children)
        return GoalPredicate("holding", person, obj, negated,
                             has_token(children, "ALWAYS"))

    def contains_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        """``the mug contains water``: the substance is a constant, not a thing."""
        container, kind = clause_parts(children)
        substance = NounPhrase(Determiner.SUBSTANCE, head=self._substance(kind), text=str(kind))
        return GoalPredicate(CONTAINS, container, substance)

    def seen_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        """``you see the stapler``: the stapler is visible."""
        return GoalPredicate("visible", children[0])

    def heard_clause(self, meta: Meta, children: list[Any]) -> GoalPredicate:
        person, message = children
        return GoalPredicate("heard", message, person)  # heard(message, person), as in 7.3.4.1


def is_token(child: Any, token_type: str) -> bool:
    return isinstance(child, Token) and child.type == token_type


def clause_parts(children: list[Any]) -> list[Any]:
    """A clause's parts without its copula and negation."""
    return [c for c in children
            if not any(is_token(c, kind) for kind in ("NOT", "BE", "ALWAYS"))]


def has_token(children: list[Any], token_type: str) -> bool:
    return any(is_token(c, token_type) for c in children)
