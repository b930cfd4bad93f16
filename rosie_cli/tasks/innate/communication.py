"""Innate communicative tasks (ch. 7.3.4, Appendix B.4): say, describe, ask.

A quoted sentence is one value held by a message entity (``message(e)``, ``sentence(e, s)``).
say has the proposal rule of Appendix B.4 (a message with a sentence, a person who has not
heard it) and a model (+heard); said to no one, the sentence goes to the instructor. describe
generates a sentence from what the agent believes of an entity; it has no proposal rule, as
considering describing everything in the room would make search hopeless. ask says a question
and waits for the answer, which becomes an entity with ``answered`` (Table B.4): what the answer
will be is not in working memory, so ask has no innate model; one is learned from experience.
"""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, State, fact
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.memory.semantic import NAME_KEY
from rosie_cli.memory.vocabulary import MENTAL_MODIFIERS, MIND_MARKS, SAYS
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.tasks.innate.hooks import MotorCall, MotorContext
from rosie_cli.world.types import MotorCommand

MSG, PERSON = "?m", "?p"
SENTENCE = SAYS
MESSAGE = "message"
QUESTION = "question"
HEARD = "heard"
ANSWERED = "answered"
ASK_PRIMITIVE = "!ask"

_TO = Arg("arg2", PERSON, "to")
_PERSON_SEEN = (fact("person", PERSON), fact(S.CONFIRMED.value, PERSON))
_PERSON_HERE = (fact(S.VISIBLE.value, PERSON),)


def quoted(sentence: str) -> str:
    """A quoted sentence as a word of a description (a slot's default keeps it)."""
    return f'"{sentence}"'


def is_quoted(word: str) -> bool:
    return len(word) >= 2 and word[0] == word[-1] == '"'


def description_fact(word: str, entity: str) -> Fact:
    """The fact a description word states of an entity: a quoted sentence is what it says;
    ``name:lab`` that it is named so."""
    if is_quoted(word):
        return Fact(SENTENCE, (entity, word[1:-1]))
    if word.startswith(NAME_KEY):
        return Fact("name", (entity, word[len(NAME_KEY):]))
    return Fact(word, (entity,))


def sentence_of(state: State, handle: str) -> str | None:
    """The sentence a message entity holds."""
    return next((f.args[1] for f in state.named_first(SENTENCE, handle)), None)


def _person(op: Op, ctx: MotorContext) -> tuple[bool, str | None]:
    """Whether the addressee is known, and their anchor (None: the instructor)."""
    to = op.arg("arg2")
    if to is None:
        return True, None
    anchor = ctx.anchor(to.value)
    return anchor is not None, anchor


def _say(op: Op, ctx: MotorContext) -> MotorCall | str:
    text = sentence_of(ctx.state, op.args[0].value) if ctx.state is not None else None
    if text is None:
        return "there is no sentence to say"
    known, person = _person(op, ctx)
    if not known:
        return "I have not seen who to say it to"
    return MotorCall(MotorCommand.SAY, target=person, text=text)


def _describe(op: Op, ctx: MotorContext) -> MotorCall | str:
    text = ctx.describe(op.args[0].value) if ctx.describe is not None else None
    if not text:
        return "I have nothing to say about it"
    known, person = _person(op, ctx)
    if not known:
        return "I have not seen who to describe it to"
    return MotorCall(MotorCommand.SAY, target=person, text=text)


def question_of(state: State, handle: str, describe: str) -> str:
    """What ask says: a question's sentence, or a confirmation of an entity ("Soda?"), by
    what it is: what the agent thinks of it (preferred, recalled) is not for the person."""
    sentence = sentence_of(state, handle)
    if sentence is not None:
        return sentence
    words = [w for w in describe.split() if w not in MENTAL_MODIFIERS | MIND_MARKS] or \
        describe.split()
    spoken = " ".join(words)
    return f"{spoken[:1].upper()}{spoken[1:]}?"


def _ask(op: Op, ctx: MotorContext) -> MotorCall | str:
    handle = op.args[0].value
    described = ctx.describe_short(handle) if ctx.describe_short is not None else handle
    text = question_of(ctx.state, handle, described) if ctx.state is not None else None
    if text is None:
        return "there is no question to ask"
    known, person = _person(op, ctx)
    if not known:
        return "I have not seen who to ask"
    return MotorCall(MotorCommand.SAY, target=person, text=text)


SAY = InnateTask(
    "say", Family.COMMUNICATION,
    (
        Variant(Op("say1", (Arg("arg1", MSG),)), (fact(MESSAGE, MSG),), proposed=False),
        Variant(Op("say1", (Arg("arg1", MSG), _TO)),
                (fact(MESSAGE, MSG), fact(SENTENCE, MSG, "?s"), *_PERSON_SEEN), _PERSON_HERE,
                _PERSON_HERE, normal_negated=((fact(HEARD, MSG, PERSON),),)),
    ),
    (GoalSpec(executes_motor=True),),
    (Effect(add=(fact(HEARD, MSG, PERSON),)),),
    MotorCommand.SAY,
    motor_mapping=_say,
)

DESCRIBE = InnateTask(
    "describe", Family.COMMUNICATION,
    (
        Variant(Op("describe1", (Arg("arg1", "?o"),)), ()),
        Variant(Op("describe1", (Arg("arg1", "?o"), Arg("arg2", PERSON, "to"))), (),
                motor=_PERSON_HERE),
    ),
    (GoalSpec(executes_motor=True),),
    motor=MotorCommand.SAY,
    modelled=False,
    motor_mapping=_describe,
)

ASK = InnateTask(
    "ask", Family.COMMUNICATION,
    (
        Variant(Op("ask1", (Arg("arg1", MSG),)), ()),
        Variant(Op("ask1", (Arg("arg1", MSG), Arg("arg2", PERSON))), (), motor=_PERSON_HERE),
    ),
    (GoalSpec(executes_motor=True),),
    motor=MotorCommand.SAY,
    modelled=False,
    motor_mapping=_ask,
)

TASKS = (SAY, DESCRIBE, ASK)
