"""The input line coloured as it is typed: each word by its kind (verb, noun, adjective, name,
relation, number, the grammar's own words), a quotation as one value, and a word no entry
knows marked before Enter is pressed. The kinds come from ``grammar/words.py`` (the grammar's
terminals and the lexicon); the styles from the semantic theme (``style.py``)."""

from __future__ import annotations

import re
from collections.abc import Callable

from prompt_toolkit.document import Document
from prompt_toolkit.formatted_text import StyleAndTextTuples
from prompt_toolkit.lexers import Lexer

from rosie_cli.faces.repl import meta
from rosie_cli.faces.repl.completer import EXPERIMENT_PREFIX
from rosie_cli.faces.repl.style import word_class
from rosie_cli.grammar.words import Vocabulary, WordKind, vocabulary
from rosie_cli.session import Session

#: a quotation (closed or not), or a word
_TOKEN = re.compile(r'"[^"]*"?|[A-Za-z0-9][A-Za-z0-9\'.-]*[A-Za-z0-9]|[A-Za-z0-9]')


def styled_words(words: Vocabulary, line: str) -> StyleAndTextTuples:
    """The line as (style, text) pieces; what is between the words is left unstyled."""
    if meta.is_meta(line) or line.lstrip().startswith(EXPERIMENT_PREFIX):
        return [(word_class(WordKind.CLOSED, meta=True), line)]
    out: StyleAndTextTuples = []
    at, first = 0, True
    for token in _TOKEN.finditer(line):
        if token.start() > at:
            out.append(("", line[at:token.start()]))
        text = token.group()
        if text.startswith('"'):
            kind = WordKind.QUOTE
        else:
            kind = words.kind(text.rstrip("."), first)
            first = first and kind is WordKind.CLOSED  # "Please", "Could you": still first
        out.append((word_class(kind), text))
        at = token.end()
    if at < len(line):
        out.append(("", line[at:]))
    return out


class SentenceLexer(Lexer):
    """Colours the line by the words the agent knows now (learned verbs included)."""

    def __init__(self, session: Session) -> None:
        self.session = session

    def lex_document(self, document: Document) -> Callable[[int], StyleAndTextTuples]:
        agent = self.session.agent
        lines = document.lines
        if not document.text.strip() or not agent.parser.ready:  # the prompt does not wait
            return lambda number: [("", lines[number])] if number < len(lines) else []
        words = vocabulary(agent.parser.grammar, agent.lexicon)

        def line(number: int) -> StyleAndTextTuples:
            return styled_words(words, lines[number]) if number < len(lines) else []
        return line
