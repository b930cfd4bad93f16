"""Constructions of the communicative and mental tasks (ch. 7.3.4-7.3.5): quoted sentences,
recipients, remember ... as ..., of-phrases, when and if clauses, answers."""

from __future__ import annotations

import pytest

from rosie_cli.errors import ParseError
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import Answer, Command, Conditional, Determiner, YesNo
from rosie_cli.grammar.parser import SentenceParser


@pytest.fixture(scope="module")
def parser() -> SentenceParser:
    return SentenceParser(Lexicon.load().with_names({"alice": "alice", "mary": "mary",
                                                     "mercer": "mercer"}))


def test_a_quoted_sentence_is_one_value_kept_as_typed(parser: SentenceParser) -> None:
    message = parser.parse('Say "The meeting is at 1:00." to Alice.')
    assert isinstance(message, Command)
    assert message.verb == "say" and message.quote == "The meeting is at 1:00."
    assert message.destination is not None and message.destination.target.name == "alice"
    # the words inside are not checked against the lexicon
    assert parser.parse('Say "zyxxy qwerty!"').quote == "zyxxy qwerty!"  # type: ignore[union-attr]


def test_an_unclosed_quote_is_reported_where_it_starts(parser: SentenceParser) -> None:
    with pytest.raises(ParseError) as caught:
        parser.parse('Say "unclosed.')
    assert caught.value.span is not None and caught.value.span.start == 4


def test_ask_a_person_a_question_or_to_confirm(parser: SentenceParser) -> None:
    question = parser.parse('Ask Alice "What drink would you like?".')
    assert isinstance(question, Command) and question.recipient is not None
    assert question.recipient.name == "alice" and question.quote == "What drink would you like?"
    confirm = parser.parse("Ask Mary the preferred drink.")
    assert isinstance(confirm, Command) and confirm.object is not None
    assert confirm.object.adjectives == ("preferred",) and confirm.quote is None


def test_remember_and_recall(parser: SentenceParser) -> None:
    short = parser.parse("Remember the current location as the starting location.")
    assert isinstance(short, Command) and not short.permanently
    assert short.alias is not None and short.alias.adjectives == ("starting",)
    long = parser.parse("Permanently remember the fridge as the storage location of a soda.")
    assert isinstance(long, Command) and long.permanently
    assert long.alias is not None and long.alias.of is not None
    assert long.alias.of.head == "soda" and long.alias.of.determiner is Determiner.A
    cued = parser.parse("Recall the current location when Alice was visible.")
    assert isinstance(cued, Command) and cued.when is not None
    assert cued.when.name == "visible" and cued.when.subject.name == "alice"


def test_conditions_and_answers(parser: SentenceParser) -> None:
    yes = parser.parse("If the answer is yes, then remember the preferred drink as the "
                       "desired drink.")
    assert isinstance(yes, Conditional) and yes.condition.name == "yes"
    assert yes.command.verb == "remember"
    nothing = parser.parse('If nothing was recalled then ask Alice "What drink?".')
    assert isinstance(nothing, Conditional)
    assert (nothing.condition.name, nothing.condition.subject.head) == ("recalled", "nothing")
    assert parser.parse("No.") == YesNo(False, text="No.")
    water = parser.parse("A water.")
    assert isinstance(water, Answer) and water.np is not None and water.np.head == "water"
    officer = parser.parse("Officer Mercer.")
    assert isinstance(officer, Answer) and officer.np is not None
    assert officer.np.name == "mercer"


def test_a_ditransitive_needs_a_person_first(parser: SentenceParser) -> None:
    with pytest.raises(ParseError):
        parser.parse("Move the fork the table.")
