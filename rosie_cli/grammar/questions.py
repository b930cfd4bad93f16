"""The question and correction constructions of the grammar: "What is the goal of store?",
"Why did you open the fridge?", "Forget store.", "The goal of store is not that ...", "Do not
close the fridge." A base of the message builder (grammar/transformer.py): one method per
rule."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from lark import Token, Transformer, v_args
from lark.tree import Meta

from rosie_cli.grammar.asking import (
    Asked,
    DropStep,
    Forget,
    GoalCorrection,
    Question,
    Undo,
)
from rosie_cli.grammar.lexicon import WordClass
from rosie_cli.grammar.phrases import Command, GoalPredicate, NounPhrase


def _token(children: list[Any], kind: str) -> Token | None:
    return next((c for c in children if isinstance(c, Token) and c.type == kind), None)


@v_args(meta=True)
class QuestionBuilder(Transformer[Token, Any]):
    """Questions and corrections; the builder gives the words (``_word``, ``_verb``) and the
    sentence."""

    sentence: str

    def _word(self, word_class: WordClass, token: Token) -> str:
        raise NotImplementedError

    def _verb(self, token: Token, particle: Token | None = None, after: str | None = None
              ) -> str:
        raise NotImplementedError

    def _task(self, children: list[Any]) -> str:
        """The task a question or correction names: its verb and particle."""
        verb = _token(children, "VERB")
        assert verb is not None
        return self._verb(verb, _token(children, "PARTICLE"))

    # ---- questions ----------------------------------------------------------------------
    def goal_question(self, meta: Meta, children: list[Any]) -> Question:
        return Question(Asked.GOAL, self._task(children), text=self.sentence)

    def steps_question(self, meta: Meta, children: list[Any]) -> Question:
        return Question(Asked.STEPS, self._task(children), text=self.sentence)

    def how_question(self, meta: Meta, children: list[Any]) -> Question:
        command = next(c for c in children if isinstance(c, Command))
        return Question(Asked.HOW, command.verb, replace(command, text=self.sentence),
                        text=self.sentence)

    def why_question(self, meta: Meta, children: list[Any]) -> Question:
        command = next(c for c in children if isinstance(c, Command))
        return Question(Asked.WHY, command.verb, replace(command, text=self.sentence),
                        text=self.sentence)

    def why_now_question(self, meta: Meta, children: list[Any]) -> Question:
        """``Why are you going to the kitchen?``: the gerund's verb and the things named."""
        gerund = _token(children, "GERUND")
        assert gerund is not None
        verb = Token("VERB", self._word(WordClass.GERUND, gerund), start_pos=gerund.start_pos)
        relation = _token(children, "RELATION") or _token(children, "DIRECTION")
        task = self._verb(verb, _token(children, "PARTICLE"),
                          after=str(relation).lower() if relation is not None else None)
        things = tuple(c for c in children if isinstance(c, NounPhrase))
        return Question(Asked.WHY_NOW, task, about=things, text=self.sentence)

    def doing_question(self, meta: Meta, children: list[Any]) -> Question:
        return Question(Asked.DOING, text=self.sentence)

    def about_question(self, meta: Meta, children: list[Any]) -> Question:
        things = tuple(c for c in children if isinstance(c, NounPhrase))
        return Question(Asked.ABOUT, about=things, text=self.sentence)

    def where_question(self, meta: Meta, children: list[Any]) -> Question:
        things = tuple(c for c in children if isinstance(c, NounPhrase))
        return Question(Asked.WHERE, about=things, text=self.sentence)

    # ---- corrections --------------------------------------------------------------------
    def forget(self, meta: Meta, children: list[Any]) -> Forget:
        return Forget(self._task(children), text=self.sentence)

    def undo(self, meta: Meta, children: list[Any]) -> Undo:
        return Undo(text=self.sentence)

    def goal_retraction(self, meta: Meta, children: list[Any]) -> GoalCorrection:
        return GoalCorrection(self._task(children), _predicates(children), text=self.sentence)

    def goal_replacement(self, meta: Meta, children: list[Any]) -> GoalCorrection:
        return GoalCorrection(self._task(children), _predicates(children), replace=True,
                              text=self.sentence)

    def drop_step(self, meta: Meta, children: list[Any]) -> DropStep:
        command = next(c for c in children if isinstance(c, Command))
        return DropStep(replace(command, text=self.sentence), text=self.sentence)


def _predicates(children: list[Any]) -> tuple[GoalPredicate, ...]:
    return tuple(c for c in children if isinstance(c, GoalPredicate))
