"""The Lark parser of a lexicon: the grammar file and the lexicon's terminals, built once per
distinct lexicon in a process, when first needed or in a background thread (an Earley parser
cannot be saved and loaded)."""

from __future__ import annotations

import re
import threading
from importlib import resources

from lark import Lark

from rosie_cli.grammar.lexicon import TERMINAL_CLASSES, Lexicon


def _grammar_text() -> str:
    return resources.files("rosie_cli.grammar").joinpath("rosie.lark").read_text("utf-8")


def _terminal_block(lexicon: Lexicon) -> str:
    lines = [f"{c.terminal}: /{lexicon.terminal_regex(c)}/" for c in TERMINAL_CLASSES]
    return "\n".join(lines) + "\n"


class GrammarBuild:
    """The Lark parser of one lexicon. An Earley parser cannot be saved and loaded, and
    building one takes a few tenths of a second, so it is built when first needed, or
    before in a background thread (:meth:`start`: the REPL's prompt shows while it builds,
    and the first parse waits for it). A build that failed raises its error at the parse
    that needed it."""

    def __init__(self, text: str) -> None:
        self._text = text
        self._starting = threading.Lock()
        self._building = threading.Lock()
        self._thread: threading.Thread | None = None
        self._lark: Lark | None = None
        self._error: Exception | None = None

    def start(self) -> None:
        """Build in a background thread (if not built or building already)."""
        with self._starting:
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, name="rosie-grammar",
                                                daemon=True)
                self._thread.start()

    def _run(self) -> None:
        with self._building:
            if self._lark is not None or self._error is not None:
                return
            try:
                self._lark = Lark(self._text, parser="earley", lexer="dynamic",
                                  ambiguity="explicit", propagate_positions=True)
            except Exception as error:  # kept for the parse that needs it
                self._error = error

    def built(self) -> bool:
        return self._lark is not None

    def failed(self) -> bool:
        return self._error is not None

    def result(self) -> Lark:
        """The parser, built here if no thread builds it, else when the thread is done."""
        self._run()
        if self._lark is None:
            assert self._error is not None
            raise self._error
        return self._lark


#: the parser of each distinct lexicon in this process (by fingerprint), built or building,
#: with the words it knows
_PARSERS: dict[str, tuple[GrammarBuild, frozenset[str]]] = {}
_PARSERS_LOCK = threading.Lock()


def parser_of(lexicon: Lexicon) -> tuple[GrammarBuild, frozenset[str]]:
    """The Lark parser for this lexicon (built once per distinct lexicon in a process; a
    build that failed is tried again by the next parser of the lexicon)."""
    with _PARSERS_LOCK:
        cached = _PARSERS.get(lexicon.fingerprint)
        if cached is None or cached[0].failed():
            grammar = _grammar_text()
            literals = frozenset(re.findall(r'"([a-z\']+)"', grammar))
            cached = (GrammarBuild(grammar + "\n" + _terminal_block(lexicon)),
                      literals | lexicon.words())
            _PARSERS[lexicon.fingerprint] = cached
        return cached
