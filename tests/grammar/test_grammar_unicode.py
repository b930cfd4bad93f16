"""Any text at all, in any script, is either read or refused with an InputError that marks a
character of the text itself (the parser lowers case without changing the text's length)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rosie_cli.errors import InputError, ParseError
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.parser import SentenceParser

#: words the grammar knows, so that arbitrary text often reaches the parser itself
_WORDS = ["pick", "up", "the", "fork", "move", "onto", "table", "turn", "wait", "for", "ten",
          "seconds", '"', ".", " ", "drive", "forward", "5", "meters", "if", "then", "is",
          "İ", "ß", "\u0307", "\u2028", "\u01c4", "\u212a", "²", "\x00", "_", "'s"]


@pytest.fixture(scope="module")
def parser() -> SentenceParser:
    return SentenceParser(Lexicon.load().with_names({"alice": "alice"}))


def test_a_capital_whose_lower_case_is_longer_is_refused_as_a_character(
        parser: SentenceParser) -> None:
    with pytest.raises(ParseError) as raised:
        parser.readings("Pick up the İfork.")
    assert "'İ'" in raised.value.message
    assert raised.value.span is not None and raised.value.span.start == 12


def test_a_capital_whose_lower_case_is_longer_is_read_inside_a_quotation(
        parser: SentenceParser) -> None:
    (reading, *_) = parser.readings('Say "İstanbul İzmir." to Alice.')
    assert "İstanbul İzmir." in repr(reading)


def test_a_lone_capital_dotted_i_is_refused(parser: SentenceParser) -> None:
    with pytest.raises(ParseError, match="character"):
        parser.readings("İ")


@settings(max_examples=600, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.one_of(st.text(max_size=6), st.sampled_from(_WORDS)), max_size=12))
def test_any_text_is_read_or_refused_with_an_input_error(parser: SentenceParser,
                                                        pieces: list[str]) -> None:
    text = " ".join(pieces)
    try:
        readings = parser.readings(text)
    except InputError as error:
        if error.span is not None:  # the mark is inside the text it marks
            assert 0 <= error.span.start <= error.span.end <= max(len(error.text), 1)
        return
    assert readings
