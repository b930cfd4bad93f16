"""Words the grammar reads beyond the dissertation's: number words, bare mass and plural
nouns, past participles as states, "until you see", "there is", yes and no said otherwise,
possessives, proper names made of lexicon words, and words no entry knows in a verb's place."""

from __future__ import annotations

import pytest

from rosie_cli.errors import UnknownWordError
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import (
    EXISTS,
    Answer,
    Command,
    Conditional,
    Determiner,
    GoalDescription,
    Measure,
    NewVerb,
    NounPhrase,
    Placement,
    Statement,
    YesNo,
)
from rosie_cli.grammar.parser import SentenceParser


@pytest.fixture(scope="module")
def parser() -> SentenceParser:
    names = {"mary": "mary", "dana": "dana", "alice": "alice", "storage room": "storage room",
             "living room": "living room", "kitchen": "kitchen", "pepper": "pepper"}
    return SentenceParser(Lexicon.load().with_names(names))


@pytest.mark.parametrize(("text", "value"), [
    ("Turn left by twenty-five degrees.", 25.0),
    ("Turn left by twenty five degrees.", 25.0),
    ("Drive forward thirty-three meters.", 33.0),
    ("Wait for forty-five seconds.", 45.0),
    ("Wait for ninety-nine seconds.", 99.0),
    ("Turn right by ninety degrees.", 90.0),
    ("Wait for zero seconds.", 0.0),
    ("Wait for seventeen seconds.", 17.0),
    ("Drive forward a meter.", 1.0),
])
def test_number_words_up_to_ninety_nine(parser: SentenceParser, text: str,
                                        value: float) -> None:
    message = parser.parse(text)
    assert isinstance(message, Command) and message.measure is not None
    assert message.measure.value == value


def test_a_number_word_above_ninety_nine_says_to_use_digits(parser: SentenceParser) -> None:
    with pytest.raises(UnknownWordError) as caught:
        parser.parse("Turn left by one hundred degrees.")
    assert caught.value.word == "hundred" and "digits" in caught.value.hint
    assert parser.parse("Turn left by 120 degrees.") == Command(
        "turn", concept="left", measure=Measure(120.0, "degrees"),
        text="Turn left by 120 degrees.")


def test_bare_mass_and_plural_nouns_are_the_kind(parser: SentenceParser) -> None:
    remember = parser.parse("Permanently remember juice as the preferred drink of Dana.")
    assert isinstance(remember, Command) and remember.object is not None
    assert remember.object.determiner is Determiner.A and remember.object.head == "juice"
    assert remember.alias is not None and remember.alias.of is not None
    assert remember.alias.of.name == "dana"
    store = parser.parse("Store forks.")
    assert isinstance(store, Command) and store.object is not None
    assert (store.object.determiner, store.object.head) == (Determiner.A, "fork")
    knives = parser.parse("Discard knives.")
    assert isinstance(knives, Command) and knives.object is not None
    assert knives.object.head == "knife"
    juice = parser.parse("Orange juice.")
    assert isinstance(juice, Answer) and juice.np is not None
    assert (juice.np.determiner, juice.np.adjectives, juice.np.head) == \
        (Determiner.A, ("orange",), "juice")


@pytest.mark.parametrize(("text", "name"), [
    ("The goal is that the fridge is opened.", "open"),
    ("The goal is that the fridge is shut.", "closed"),
    ("The goal is that the microwave is turned off.", "not-activated"),
    ("The goal is that the light switch is switched on.", "activated"),
    ("The goal is that the light switch is turned on.", "activated"),
])
def test_past_participles_are_states(parser: SentenceParser, text: str, name: str) -> None:
    message = parser.parse(text)
    assert isinstance(message, GoalDescription)
    assert message.predicates[0].name == name


def test_a_participle_as_an_adjective(parser: SentenceParser) -> None:
    message = parser.parse("Close the opened drawer.")
    assert isinstance(message, Command) and message.object is not None
    assert message.object.adjectives == ("open",)


@pytest.mark.parametrize("text", ["Explore until you see the stapler.",
                                  "Explore until you can see the stapler.",
                                  "Explore until the stapler is visible."])
def test_until_you_see(parser: SentenceParser, text: str) -> None:
    message = parser.parse(text)
    assert isinstance(message, Command) and message.until is not None
    assert message.until.name == "visible" and message.until.subject.head == "stapler"


def test_if_there_is(parser: SentenceParser) -> None:
    message = parser.parse("If there is a preferred drink then ask Mary the preferred drink.")
    assert isinstance(message, Conditional)
    assert message.condition.name == EXISTS
    assert message.condition.subject.adjectives == ("preferred",)
    assert message.command.verb == "ask"


@pytest.mark.parametrize(("text", "value"), [
    ("Yep.", True), ("Yeah.", True), ("Sure.", True), ("Okay.", True), ("Yes, please.", True),
    ("Nope.", False), ("Nah.", False), ("No thanks.", False), ("No, thank you.", False),
])
def test_yes_and_no_said_otherwise(parser: SentenceParser, text: str, value: bool) -> None:
    assert parser.parse(text) == YesNo(value, text=text)


def test_a_possessive_is_an_of_phrase(parser: SentenceParser) -> None:
    message = parser.parse("Recall Mary's preferred drink.")
    assert isinstance(message, Command) and message.object is not None
    assert message.object.of == NounPhrase(Determiner.NAME, name="mary", text="Mary")


@pytest.mark.parametrize("text", ["Go to the storage room.", "Go to the living room."])
def test_a_name_made_of_lexicon_words_is_read_as_the_name(parser: SentenceParser,
                                                          text: str) -> None:
    message = parser.parse(text)
    assert isinstance(message, Command) and message.destination is not None
    target = message.destination.target
    assert target.determiner is Determiner.NAME and target.name in ("storage room",
                                                                    "living room")


def test_a_name_that_is_a_noun_is_read_as_the_name(parser: SentenceParser) -> None:
    message = parser.parse("Give the soda to Pepper.")
    assert isinstance(message, Command) and message.destination is not None
    assert message.destination.target == NounPhrase(Determiner.NAME, name="pepper",
                                                    text="Pepper")
    # and as an object too: the person, not a pepper (the condiment, as a kind)
    named = parser.parse("Describe Pepper.")
    assert isinstance(named, Command) and named.object is not None
    assert named.object.name == "pepper"
    bare = SentenceParser(Lexicon.load()).parse("Describe pepper.")  # nobody called so
    assert isinstance(bare, Command) and bare.object is not None
    assert (bare.object.determiner, bare.object.head) == (Determiner.A, "pepper")


def test_to_stays_to_in_the_grammar(parser: SentenceParser) -> None:
    """What a destination "to" means is decided by what the target affords, later."""
    message = parser.parse("Move the fork to the table.")
    assert isinstance(message, Command) and message.destination is not None
    assert message.destination.relation == "to"


@pytest.mark.parametrize(("text", "relation", "head"), [
    ("On.", "on", None), ("In.", "in", None), ("Into the box.", "in", "box"),
    ("On top of it.", "on", None), ("Inside.", "in", None),
])
def test_a_placement_answers_on_or_in(parser: SentenceParser, text: str, relation: str,
                                      head: str | None) -> None:
    message = parser.parse(text)
    assert isinstance(message, Placement) and message.relation == relation
    assert (message.target.head if message.target else None) == head


@pytest.mark.parametrize(("text", "word", "start"), [
    ("Polish the table.", "polish", 0), ("Escort Alice.", "escort", 0),
    ("Please polish the table.", "polish", 7), ("Polish.", "polish", 0),
])
def test_an_unknown_word_in_a_verb_place_may_be_a_new_verb(parser: SentenceParser, text: str,
                                                           word: str, start: int) -> None:
    message = parser.parse(text)
    assert isinstance(message, NewVerb) and message.word == word
    assert (message.start, message.end) == (start, start + len(word))


@pytest.mark.parametrize(("text", "hint"), [
    ("Moev the fork.", 'Did you mean "move"?'),  # a typo of a known verb
    ("Go to the attic.", ""),  # not in a verb's place
    ("Polish the zorp.", ""),  # another word no entry knows
    ("If there is a fork then polish the table.", ""),  # a step: said while teaching
])
def test_an_unknown_word_that_is_not_a_new_verb(parser: SentenceParser, text: str,
                                                hint: str) -> None:
    with pytest.raises(UnknownWordError) as caught:
        parser.parse(text)
    assert caught.value.hint == hint


def test_statements_with_contractions_and_located(parser: SentenceParser) -> None:
    for text in ("It's in the fridge.", "It is located in the fridge.",
                 "You can find it in the fridge."):
        message = parser.parse(text)
        assert isinstance(message, Statement), text
        assert (message.predicate.name, message.predicate.object.head) == ("in", "fridge")


def test_a_learned_verb_is_a_verb(parser: SentenceParser) -> None:
    taught = SentenceParser(parser.lexicon.with_verbs({"polish": "polish"}))
    message = taught.parse("Polish the table.")
    assert isinstance(message, Command) and message.verb == "polish"


def test_each_terminal_matches_its_entries_whole_and_longest_first() -> None:
    import re

    from rosie_cli.grammar.lexicon import WordClass

    lexicon = Lexicon.load().with_names({"mary": "mary", "storage room": "storage room"})
    for word_class in WordClass:
        regex = re.compile(lexicon.terminal_regex(word_class))
        for entry in lexicon.classes[word_class]:
            spaced = entry.replace(" ", "   ")
            match = regex.match(spaced + " x")
            assert match is not None and match.group() == spaced, (word_class, entry)
            assert regex.match(entry + "x") is None or \
                regex.match(entry + "x").group() != entry  # type: ignore[union-attr]
    relation = re.compile(lexicon.terminal_regex(WordClass.RELATION))
    assert relation.match("on top of the table").group() == "on top of"  # type: ignore
    assert relation.match("on the table").group() == "on"  # type: ignore[union-attr]
