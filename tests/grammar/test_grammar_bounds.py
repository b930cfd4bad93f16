"""Bounded parsing: a sentence past the length limit is refused at once, and a highly
ambiguous one under it keeps only its best readings, found without enumerating them all (the
phrase "on the fork of the fork" seven times took 17 s, eight times 253 s)."""

from __future__ import annotations

import time

import pytest
from lark.visitors import CollapseAmbiguities

from rosie_cli.errors import ParseError
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.parser import MAX_CHARACTERS, SentenceParser
from rosie_cli.grammar.readings import MAX_READINGS, _Best, count_readings, reading_cost


@pytest.fixture(scope="module")
def parser() -> SentenceParser:
    return SentenceParser(Lexicon.load())


def chain(n: int) -> str:
    return "Move the fork on the fork of the fork" + " on the fork of the fork" * (n - 1) + \
        " on the table."


def test_a_sentence_past_the_limit_is_refused_with_the_limit_named(
        parser: SentenceParser) -> None:
    sentence = chain(8)
    assert len(sentence) > MAX_CHARACTERS
    began = time.perf_counter()
    with pytest.raises(ParseError) as raised:
        parser.readings(sentence)
    assert time.perf_counter() - began < 0.1
    assert f"up to {MAX_CHARACTERS}" in raised.value.message
    assert raised.value.span is not None and raised.value.span.start == MAX_CHARACTERS


def test_a_very_long_sentence_is_refused_without_parsing(parser: SentenceParser) -> None:
    with pytest.raises(ParseError):
        parser.readings("Move the fork" + " on the table" * 150 + ".")


def test_the_most_ambiguous_sentence_under_the_limit_keeps_its_best_readings(
        parser: SentenceParser) -> None:
    sentence = chain(7)
    assert len(sentence) <= MAX_CHARACTERS
    began = time.perf_counter()
    readings = parser.readings(sentence)
    assert time.perf_counter() - began < 2.0  # 17 s when every reading was built
    assert 1 <= len(readings) <= MAX_READINGS
    assert readings[0].destination is not None  # the verb's destination is preferred


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_the_best_readings_are_those_a_full_enumeration_ranks_first(
        parser: SentenceParser, n: int) -> None:
    tree = parser._lark.parse(chain(n).lower())
    every = sorted(CollapseAmbiguities().transform(tree), key=reading_cost)
    assert count_readings(tree) == len(every)
    best = _Best(MAX_READINGS).of(tree, 0)
    assert [cost for cost, _, _ in best] == [reading_cost(t) for t in every[:MAX_READINGS]]
    assert all(reading_cost(reading) == cost for cost, _, reading in best)
