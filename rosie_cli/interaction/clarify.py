"""Clarification questions: when the instructor's sentence can be taken more than one way, the
agent asks which is meant instead of guessing, and takes the sentence once it is answered.

Three doubts arise: a destination ``to`` whose target affords both on and in ("Should I put
it on or in the stove?"), ``Remember X as the L of Y`` without "permanently" (an edge of
semantic memory, or a description for now?), and a word no entry knows in a verb's place
("I don't know the word "guide". Is it a new task?"). The question is a discourse segment
above whatever the agent was waiting for; its answer completes the sentence, which is then
interpreted where it was said. ``Stop.`` drops the question.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from enum import StrEnum

from rosie_cli.errors import DialogueError, InputError
from rosie_cli.events import AgentSaid, QuestionKind, Rejected
from rosie_cli.grammar.messages import (
    Command,
    Conditional,
    Determiner,
    Forget,
    Message,
    NewVerb,
    Placement,
    RelationPhrase,
    YesNo,
)
from rosie_cli.interaction import templates
from rosie_cli.interaction.discourse import Purpose, Satisfaction, Segment
from rosie_cli.interaction.pupil import Pupil

Commit = Callable[[], None]
#: interprets a message where it was said (the question it answers, or none)
Interpret = Callable[[Message, Segment | None], Commit]


class Doubt(StrEnum):
    RELATION = "relation"
    PERMANENCE = "permanence"
    NEW_VERB = "new-verb"
    #: a yes-or-no confirmation before something that cannot be taken back by asking
    CONFIRM = "confirm"


class Unclear(Exception):  # noqa: N818 (a signal within the interaction layer, not an error)
    """Raised while a message is resolved and checked: it cannot be taken in without asking
    the instructor which is meant. Nothing has changed; the interpreter asks instead."""

    def __init__(self, doubt: Doubt, question: str, options: tuple[str, ...] = ()) -> None:
        super().__init__(question)
        self.doubt = doubt
        self.question = question
        self.options = options


@dataclass(frozen=True)
class Clarification:
    """A question about a sentence: the doubt, what was asked, and the sentence's message."""

    doubt: Doubt
    question: str
    message: Message
    options: tuple[str, ...] = ()


class Clarifier:
    """Asks clarification questions and takes their answers."""

    def __init__(self, agent: Pupil, interpret: Interpret,
                 hear: Callable[[list[Message]], Commit]) -> None:
        self.agent = agent
        self._interpret = interpret
        self._hear = hear

    def ask(self, unclear: Unclear, message: Message, waiting: Segment | None) -> Commit:
        clarification = Clarification(unclear.doubt, unclear.question, message,
                                       unclear.options)
        return self._asking(clarification, waiting)

    def new_verb(self, message: NewVerb, waiting: Segment | None) -> Commit:
        """A word no entry knows as the verb of a command: is it a new task?"""
        question = templates.new_verb_question(message.word)
        return self._asking(Clarification(Doubt.NEW_VERB, question, message), waiting)

    def _asking(self, clarification: Clarification, waiting: Segment | None) -> Commit:
        def ask() -> None:
            self.agent.discourse.push(Segment(
                Purpose.CLARIFY, Satisfaction.LEARNING_EVENT,
                waiting.task if waiting is not None else None,
                waiting.depth if waiting is not None else None,
                clarification=clarification))
            self.agent.events.emit(AgentSaid(clarification.question,
                                             QuestionKind.CLARIFICATION))
        return ask

    # ---- answers ------------------------------------------------------------------------
    def answer(self, message: Message, segment: Segment) -> Commit:
        clarification = segment.clarification
        assert clarification is not None
        if isinstance(message, Command) and message.verb == "stop" and message.object is None:
            return self._dropped(stop=True)
        if clarification.doubt is Doubt.NEW_VERB:
            return self._new_verb_answer(message, clarification)
        if clarification.doubt is Doubt.CONFIRM:
            return self._confirm_answer(message, clarification)
        completed = settle(clarification, message)
        inner = self._interpret(completed, self.agent.discourse.beneath())

        def answered() -> None:
            self.agent.discourse.pop()
            inner()
        return answered

    def _new_verb_answer(self, message: Message, clarification: Clarification) -> Commit:
        said = clarification.message
        assert isinstance(said, NewVerb)
        if not isinstance(message, YesNo):
            raise DialogueError(f'I asked whether "{said.word}" is a new task.',
                                text=getattr(message, "text", ""), examples=("Yes.", "No."))
        if not message.value:
            return self._dropped()

        def learn() -> None:
            self.agent.discourse.pop()
            self.agent.learn_verbs([said.word])
            self._hear_again(said.text)
        return learn

    def _confirm_answer(self, message: Message, clarification: Clarification) -> Commit:
        if not isinstance(message, YesNo):
            raise DialogueError(clarification.question, text=getattr(message, "text", ""),
                                examples=("Yes.", "No."))
        if not message.value:
            return self._dropped()
        said = clarification.message
        assert isinstance(said, Forget)  # the one message asked to confirm
        inner = self._interpret(replace(said, confirmed=True), self.agent.discourse.beneath())

        def confirmed() -> None:
            self.agent.discourse.pop()
            inner()
        return confirmed

    def _hear_again(self, text: str) -> None:
        """The sentence with the word it taught, heard again as a new sentence: what it
        cannot take in is reported (and nothing more changes)."""
        try:
            self._hear(self.agent.parser.readings(text))()
        except InputError as error:
            self.agent.events.emit(Rejected(text, error.message, error.marked(), error.hint))

    def _dropped(self, stop: bool = False) -> Commit:
        def drop() -> None:
            self.agent.discourse.pop()
            if stop and len(self.agent.executor.stack):
                self.agent.stop()
            else:
                self.agent.events.emit(AgentSaid(templates.NOTED))
        return drop


def settle(clarification: Clarification, answer: Message) -> Message:
    """The sentence in doubt with the answer's choice (or an error if it is no answer)."""
    said = clarification.message
    if clarification.doubt is Doubt.RELATION:
        if isinstance(answer, Placement) and answer.relation in clarification.options:
            relation = answer.relation
            return _with_command(said, lambda c: _placed(c, relation, answer))
        raise DialogueError(clarification.question, text=getattr(answer, "text", ""),
                            hint="Say which, e.g. \"On.\" or \"Into the stove.\"",
                            examples=("On.", "In."))
    if isinstance(answer, YesNo):
        return _with_command(said, lambda c: _permanently(c, answer.value))
    raise DialogueError(clarification.question, text=getattr(answer, "text", ""),
                        examples=("Yes.", "No."))


def _with_command(message: Message, change: Callable[[Command], Command]) -> Message:
    if isinstance(message, Conditional):
        return replace(message, command=change(message.command))
    assert isinstance(message, Command)
    return change(message)


def _placed(command: Command, relation: str, answer: Placement) -> Command:
    """The destination with the relation chosen; "it" in the answer is what was asked about
    ("On top of it."), another noun phrase a destination named anew ("Into the box.")."""
    assert command.destination is not None
    target = answer.target
    if target is None or target.determiner is Determiner.IT:
        target = command.destination.target
    return replace(command, destination=RelationPhrase(relation, target))


def _permanently(command: Command, permanently: bool) -> Command:
    """Yes: an edge of semantic memory; no: a description for now, as the sentence says
    (without the owner: what something is "of" is long-term knowledge only)."""
    if permanently:
        return replace(command, permanently=True)
    assert command.alias is not None
    return replace(command, alias=replace(command.alias, of=None))
