"""Superlative noun phrases (ch. 5.4: "Find the heaviest block.") and the tabletop's nouns
(ch. 5.4.1: the goal, the scale, the thermometer, the bins): what each command reads as, what
a superlative means (the lexicon's data), and that "goal" as a noun leaves "The goal is that
..." as it was."""

from __future__ import annotations

import pytest

from rosie_cli.errors import ParseError
from rosie_cli.grammar.lexicon import Lexicon, WordClass
from rosie_cli.grammar.messages import (
    Command,
    Determiner,
    GoalDescription,
    GoalPredicate,
    NounPhrase,
    RelationPhrase,
    Statement,
)
from rosie_cli.grammar.parser import SentenceParser
from rosie_cli.memory.ontology import default_ontology


@pytest.fixture(scope="module")
def parser() -> SentenceParser:
    return SentenceParser(Lexicon.load())


def the(head: str, *adjectives: str, superlative: str | None = None, text: str = ""
        ) -> NounPhrase:
    words = " ".join(w for w in ("the", superlative, *adjectives, head) if w)
    return NounPhrase(Determiner.THE, head=head, adjectives=adjectives, text=text or words,
                      superlative=superlative)


@pytest.mark.parametrize(("sentence", "verb", "obj", "destination"), [
    ("Find the heaviest block.", "find", the("block", superlative="heaviest"), None),
    ("Find the lightest block.", "find", the("block", superlative="lightest"), None),
    ("Put the coldest block on the goal.", "put-down", the("block", superlative="coldest"),
     RelationPhrase("on", the("goal"))),
    ("Put the warmest block on the goal.", "put-down", the("block", superlative="warmest"),
     RelationPhrase("on", the("goal"))),
    ("Move the heaviest block onto the scale.", "move", the("block", superlative="heaviest"),
     RelationPhrase("on", the("scale"))),
    ("Pick up the red block.", "pick-up", the("block", "red"), None),
    ("Put the red block on the scale.", "put-down", the("block", "red"),
     RelationPhrase("on", the("scale"))),
    ("Put the blue block in the bin.", "put-down", the("block", "blue"),
     RelationPhrase("in", the("bin"))),
    ("Move the lightest block onto the thermometer.", "move",
     the("block", superlative="lightest"), RelationPhrase("on", the("thermometer"))),
])
def test_tabletop_commands(parser: SentenceParser, sentence: str, verb: str, obj: NounPhrase,
                           destination: RelationPhrase | None) -> None:
    """The preferred reading: the relation phrase is the destination, as for any command."""
    assert parser.parse(sentence) == Command(verb, obj, destination, text=sentence)


def test_superlative_with_adjectives_and_tail(parser: SentenceParser) -> None:
    """A synonym reads as its canonical word; adjectives and a restriction as usual."""
    message = parser.parse("The hottest red block on the table is in the bin.")
    assert isinstance(message, Statement)
    assert message.predicate == GoalPredicate("in", NounPhrase(
        Determiner.THE, head="block", adjectives=("red",), superlative="warmest",
        restriction=RelationPhrase("on", the("table")),
        text="The hottest red block on the table"), the("bin"))


def test_describe_includes_the_superlative() -> None:
    assert the("block", "red", superlative="coldest", text="").describe() == \
        "the coldest red block"
    np = NounPhrase(Determiner.THE, head="block", adjectives=("red",), superlative="coldest")
    assert np.describe() == "the coldest red block"


@pytest.mark.parametrize("sentence", [
    "A heaviest block.", "Find a heaviest block.", "Put an coldest block on the goal.",
    "Find this heaviest block.",
])
def test_superlative_only_after_the(parser: SentenceParser, sentence: str) -> None:
    with pytest.raises(ParseError, match="from \"(heaviest|coldest)\" on") as caught:
        parser.parse(sentence)
    span = caught.value.span
    assert span is not None and sentence[span.start:span.end] in ("heaviest", "coldest")


def test_a_superlative_is_no_adjective(parser: SentenceParser) -> None:
    with pytest.raises(ParseError):
        parser.parse("Find the red heaviest block.")


def test_goal_description_reads_as_before(parser: SentenceParser) -> None:
    """"goal" is a noun now ("on the goal"), and the goal description still has one
    reading."""
    text = "The goal is that the fork is on the table."
    assert parser.readings(text) == [GoalDescription(
        (GoalPredicate("on", the("fork"), the("table")),), only=False, text=text)]
    only = "The only goal is that the fork is on the table."
    assert parser.readings(only) == [GoalDescription(
        (GoalPredicate("on", the("fork"), the("table")),), only=True, text=only)]


def test_a_goal_description_about_the_goal(parser: SentenceParser) -> None:
    text = "The goal is that the heaviest block is on the goal."
    assert parser.readings(text) == [GoalDescription(
        (GoalPredicate("on", the("block", superlative="heaviest"), the("goal")),),
        text=text)]


def test_superlative_meanings() -> None:
    lexicon = Lexicon.load()
    assert dict(lexicon.superlatives) == {
        "heaviest": ("weight", "max"), "lightest": ("weight", "min"),
        "coldest": ("temperature", "min"), "warmest": ("temperature", "max")}
    assert lexicon.meaning(WordClass.SUPERLATIVE, "hottest") == "warmest"
    assert set(lexicon.classes[WordClass.SUPERLATIVE].values()) <= set(lexicon.superlatives)


def test_a_superlative_with_no_meaning_is_an_error() -> None:
    with pytest.raises(ValueError, match="no meaning"):
        Lexicon.from_toml('[superlatives]\nheaviest = "heaviest"\n')
    with pytest.raises(ValueError, match="PROPERTY max"):
        Lexicon.from_toml('[superlative_meanings]\nheaviest = "weight most"\n')


def test_bins_are_a_kind(parser: SentenceParser) -> None:
    message = parser.parse("Store bins.")
    assert isinstance(message, Command) and message.object is not None
    assert message.object.head == "bin" and message.object.determiner is Determiner.A


@pytest.mark.parametrize("word", ["goal", "scale", "thermometer", "bin"])
def test_tabletop_regions_in_the_ontology(word: str) -> None:
    ontology = default_ontology()
    assert ontology.lineage(word) == (word, "region", "object", "entity")
    assert "surface" in ontology.affordances(word)
    assert "grabbable" not in ontology.affordances(word)
    assert Lexicon.load().meaning(WordClass.NOUN, word) == word
