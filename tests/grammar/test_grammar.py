"""The construction grammar: what each construction means, and how rejected input is reported."""

from __future__ import annotations

import pytest

from rosie_cli.errors import ParseError, UnknownWordError
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import (
    Command,
    Determiner,
    Done,
    GoalDescription,
    GoalPredicate,
    NounPhrase,
    RelationPhrase,
    YesNo,
)
from rosie_cli.grammar.parser import SentenceParser


@pytest.fixture(scope="module")
def parser() -> SentenceParser:
    return SentenceParser(Lexicon.load().with_names({"mary": "mary"}))


def the(head: str, *adjectives: str, text: str = "") -> NounPhrase:
    words = " ".join(("the", *adjectives, head))
    return NounPhrase(Determiner.THE, head=head, adjectives=adjectives, text=text or words)


@pytest.mark.parametrize(("sentence", "verb", "obj", "destination"), [
    ("Move the fork onto the table.", "move", the("fork"), RelationPhrase("on", the("table"))),
    ("Put the mug into the pantry.", "put-down", the("mug"), RelationPhrase("in", the("pantry"))),
    ("Pick up the green mug.", "pick-up", the("mug", "green"), None),
    ("Pick the green mug up.", "pick-up", the("mug", "green"), None),
    ("Open the fridge.", "open", the("fridge"), None),
    ("Close the drawer.", "close", the("drawer"), None),
    ("Turn on the lightswitch.", "turn-on", the("lightswitch"), None),
    ("Turn off the light switch.", "turn-off", the("lightswitch", text="the light switch"),
     None),
    ("Discard the white cup.", "discard", the("cup", "white"), None),
    ("Store the soda.", "store", the("soda"), None),
    ("please store the soda", "store", the("soda"), None),
])
def test_commands(parser: SentenceParser, sentence: str, verb: str, obj: NounPhrase,
                  destination: RelationPhrase | None) -> None:
    message = parser.parse(sentence)
    assert message == Command(verb, obj, destination, text=sentence)


def test_goal_description_with_only_and_two_predicates(parser: SentenceParser) -> None:
    text = "The only goal is that the soda is in the fridge and the fridge is closed."
    message = parser.parse(text)
    assert message == GoalDescription((
        GoalPredicate("in", the("soda"), the("fridge")),
        GoalPredicate("closed", the("fridge")),
    ), only=True, text=text)


def test_goal_without_only_and_switch_state(parser: SentenceParser) -> None:
    message = parser.parse("The goal is that the light switch is on.")
    assert isinstance(message, GoalDescription) and not message.only
    assert message.predicates[0].name == "activated"


def test_negated_state_goal(parser: SentenceParser) -> None:
    message = parser.parse("The goal is that the fridge is not open.")
    assert isinstance(message, GoalDescription)
    assert message.predicates[0].negated and message.predicates[0].name == "open"


@pytest.mark.parametrize("text", ["You are done.", "you're done", "Done."])
def test_done(parser: SentenceParser, text: str) -> None:
    assert isinstance(parser.parse(text), Done)


def test_yes_no(parser: SentenceParser) -> None:
    assert parser.parse("Yes.") == YesNo(True, text="Yes.")
    assert parser.parse("no") == YesNo(False, text="no")


def test_pronoun_and_proper_name(parser: SentenceParser) -> None:
    message = parser.parse("Move it onto the table.")
    assert isinstance(message, Command) and message.object is not None
    assert message.object.determiner is Determiner.IT
    message = parser.parse("Discard Mary.")
    assert isinstance(message, Command) and message.object is not None
    assert message.object.name == "mary"


def test_a_relation_phrase_attaches_to_the_verb_first(parser: SentenceParser) -> None:
    readings = parser.readings("Put the mug on the table into the pantry.")
    first = readings[0]
    assert isinstance(first, Command)
    assert first.destination == RelationPhrase("in", the("pantry"))
    assert first.object is not None and first.object.restriction == \
        RelationPhrase("on", the("table"))


def test_pick_up_with_a_relation_has_a_restriction_reading(parser: SentenceParser) -> None:
    readings = parser.readings("Pick up the mug on the table.")
    restricted = [m for m in readings if isinstance(m, Command) and m.destination is None]
    assert restricted and restricted[0].object is not None
    assert restricted[0].object.restriction == RelationPhrase("on", the("table"))


def test_unknown_word_is_marked_with_a_suggestion(parser: SentenceParser) -> None:
    with pytest.raises(UnknownWordError) as caught:
        parser.parse("Move the fork ontoo the table.")
    error = caught.value
    assert error.word == "ontoo"
    assert error.text[error.span.start:error.span.end] == "ontoo"  # type: ignore[union-attr]
    assert '"onto"' in error.hint
    assert error.marked().splitlines()[1] == " " * 14 + "^" * 5


def test_grammar_error_points_at_the_word(parser: SentenceParser) -> None:
    with pytest.raises(ParseError) as caught:
        parser.parse("Move the fork the table.")
    error = caught.value
    assert error.span is not None
    assert error.text[error.span.start:error.span.end] == "the"
    assert error.span.start == 14
    assert error.examples


def test_sentence_ending_early(parser: SentenceParser) -> None:
    with pytest.raises(ParseError, match="ends before"):
        parser.parse("The goal is")


@pytest.mark.parametrize("text", ["", "   ", "Move the fork @ the table."])
def test_empty_and_unreadable_input(parser: SentenceParser, text: str) -> None:
    with pytest.raises(ParseError):
        parser.parse(text)


def test_unknown_phrasal_verb(parser: SentenceParser) -> None:
    with pytest.raises(ParseError, match='"move up"'):
        parser.parse("Move up the fork.")
