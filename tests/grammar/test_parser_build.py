"""The Earley parser is built when first needed, or in a background thread while the REPL's
prompt shows (issue 14: start-up under a second); the first parse waits for it, and a build
that fails is an internal error at the session boundary, tried again by the next parser."""

from __future__ import annotations

import itertools
import sys
from collections.abc import Iterator
from contextlib import contextmanager

import pytest

from rosie_cli.errors import InternalError
from rosie_cli.grammar import building as parser_module
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import Command
from rosie_cli.grammar.parser import SentenceParser
from rosie_cli.session import Session

_FRESH = itertools.count()


@contextmanager
def _session() -> Iterator[Session]:
    session = Session()
    try:
        yield session
    finally:
        session.close()


def _fresh_lexicon() -> Lexicon:
    """A lexicon no parser of this process was built for (a name of its own)."""
    name = f"zorbl{next(_FRESH)}"
    return Lexicon.load().with_names({name: name})


def test_a_session_starts_without_the_grammar_and_parses_at_once() -> None:
    with _session() as session:
        assert session.agent._parser is None  # nothing of the grammar built at start-up
        session.build_grammar_in_background()
        events = session.say("Move the fork onto the table.")  # waits for the build
    assert any("next goal or subtask of move" in str(e) for e in events)


def test_the_first_parse_waits_for_the_background_build() -> None:
    parser = SentenceParser(_fresh_lexicon())
    parser.build_in_background()
    parser.build_in_background()  # once is enough: no second build
    assert isinstance(parser.parse("Pick up the green mug."), Command)
    assert parser._build._thread is not None


def test_without_a_background_build_the_first_parse_builds() -> None:
    parser = SentenceParser(_fresh_lexicon())
    assert isinstance(parser.parse("Open the fridge."), Command)
    assert parser._build._thread is None


def test_a_failed_build_is_an_internal_error_and_is_tried_again(
        monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(*args: object, **kwargs: object) -> None:
        raise RuntimeError("grammar broke")

    with _session() as session:
        session.agent.lexicon = _fresh_lexicon()
        session.agent._parser = None
        with monkeypatch.context() as patch:
            patch.setattr(parser_module, "Lark", broken)
            session.build_grammar_in_background()
            with pytest.raises(InternalError) as caught:
                session.say("Open the fridge.")
            assert "grammar broke" in caught.value.message
        session.agent._parser = None  # a new parser of that lexicon builds again, and works
        assert session.say("Open the fridge.")


def test_lark_is_not_imported_to_start_a_session() -> None:
    import subprocess

    code = ("import sys; from rosie_cli.session import Session; s = Session(); "
            "print('lark' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"
