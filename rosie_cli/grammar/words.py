"""The words of the grammar by kind, for the faces: what class each word is (to colour the input
line) and which words can come next at a point of a sentence (to complete it).

Nothing here is a list of words: the closed-class words are read from the grammar's terminals
(the literals and the regular expressions of ``rosie.lark``: "goal", "only", "that", "steps"),
the open classes from the lexicon. No world access.
"""

from __future__ import annotations

import re
import re._parser as sre  # the regular expressions of lark's terminals, read as trees
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING, Any

from rosie_cli.grammar.lexicon import TERMINAL_CLASSES, Lexicon, WordClass

if TYPE_CHECKING:
    from lark import Lark


class WordKind(StrEnum):
    """What a word of the input is, as the input line shows it."""

    VERB = "verb"
    NOUN = "noun"
    ADJECTIVE = "adjective"
    NAME = "name"
    RELATION = "relation"
    NUMBER = "number"
    #: the grammar's own words ("the", "goal", "only", "that", "if"): the closed classes
    CLOSED = "closed"
    #: a quoted sentence (one value, not words)
    QUOTE = "quote"
    UNKNOWN = "unknown"


KIND_OF_CLASS: Mapping[WordClass, WordKind] = {
    WordClass.VERB: WordKind.VERB, WordClass.GERUND: WordKind.VERB,
    WordClass.NOUN: WordKind.NOUN, WordClass.KIND: WordKind.NOUN,
    WordClass.COLOR: WordKind.ADJECTIVE, WordClass.MODIFIER: WordKind.ADJECTIVE,
    WordClass.SUPERLATIVE: WordKind.ADJECTIVE, WordClass.STATE: WordKind.ADJECTIVE,
    WordClass.SWITCH_STATE: WordKind.ADJECTIVE,
    WordClass.NAME: WordKind.NAME, WordClass.OWNER: WordKind.NAME,
    WordClass.RELATION: WordKind.RELATION, WordClass.DIRECTION: WordKind.RELATION,
    WordClass.PARTICLE: WordKind.RELATION, WordClass.TURN_DIRECTION: WordKind.RELATION,
    WordClass.CARDINAL: WordKind.RELATION, WordClass.MOTION: WordKind.RELATION,
    WordClass.NUMBER: WordKind.NUMBER, WordClass.UNIT: WordKind.NUMBER,
    WordClass.DET: WordKind.CLOSED, WordClass.PRONOUN: WordKind.CLOSED,
}
#: which kind a word of several kinds is shown as (after the sentence's first word)
PREFERENCE = (WordKind.NOUN, WordKind.NAME, WordKind.ADJECTIVE, WordKind.NUMBER,
              WordKind.RELATION, WordKind.CLOSED, WordKind.VERB)
_LEXICON_TERMINALS = {c.terminal: c for c in TERMINAL_CLASSES}
#: a character no terminal reads: put after a prefix, the parse stops there and says what
#: it expected
_STOP = "\x07"
WORD = re.compile(r"[A-Za-z0-9][A-Za-z0-9'-]*")


@dataclass(frozen=True)
class Vocabulary:
    """The words of one grammar and lexicon: the kinds of each, and the words each terminal
    can begin with."""

    kinds: Mapping[str, tuple[WordKind, ...]]
    #: terminal name -> the words it can begin with (closed-class terminals only)
    closed: Mapping[str, frozenset[str]]
    lexicon: Lexicon

    def kind(self, word: str, first: bool = False) -> WordKind:
        """The kind a word is shown as (a verb first in a sentence, if it can be one)."""
        kinds = self.kinds.get(word.lower())
        if kinds is None:
            return WordKind.NUMBER if word.replace(".", "").isdigit() else WordKind.UNKNOWN
        if first and WordKind.VERB in kinds:
            return WordKind.VERB
        return next(k for k in PREFERENCE if k in kinds)

    def words_of(self, terminal: str) -> frozenset[str]:
        """The words a terminal can begin with (a lexicon class: each entry's first word)."""
        word_class = _LEXICON_TERMINALS.get(terminal)
        if word_class is None:
            return self.closed.get(terminal, frozenset())
        return frozenset(entry.split()[0] for entry in self.lexicon.classes[word_class])


def vocabulary(lark: Lark, lexicon: Lexicon) -> Vocabulary:
    """The vocabulary of a parser (cached by lexicon: computed once per lexicon)."""
    key = (id(lark), lexicon.fingerprint)
    if key not in _CACHE:
        if len(_CACHE) >= _CACHED:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[key] = _vocabulary(lark, lexicon)
    return _CACHE[key]


_CACHE: dict[tuple[int, str], Vocabulary] = {}
_CACHED = 8


def _vocabulary(lark: Lark, lexicon: Lexicon) -> Vocabulary:
    kinds: dict[str, list[WordKind]] = {}
    for word_class, entries in lexicon.classes.items():
        for entry in entries:
            for word in entry.split():
                kinds.setdefault(word, []).append(KIND_OF_CLASS[word_class])
    closed: dict[str, frozenset[str]] = {}
    for terminal in lark.terminals:
        if terminal.name in _LEXICON_TERMINALS or terminal.name.startswith("__IGNORE"):
            continue
        regex = terminal.pattern.to_regexp()
        closed[terminal.name] = frozenset(w for w in _heads(list(sre.parse(regex))) if w)
        for word in re.findall(r"[a-z][a-z']*", re.sub(r"\\.|\[[^]]*\]|\(\?[:!=]", " ", regex)):
            kinds.setdefault(word, []).append(WordKind.CLOSED)
    return Vocabulary({w: tuple(dict.fromkeys(k)) for w, k in kinds.items()}, closed, lexicon)


def _heads(items: list[Any], acc: str = "") -> Iterator[str]:
    """The words a regular expression (as parsed by ``re``) can begin with: its letters up to
    the first character that is not one (a separator, a digit class, the end)."""
    if not items:
        yield acc
        return
    (op, av), rest = items[0], items[1:]
    if op is sre.LITERAL and _letter(av):
        yield from _heads(rest, acc + chr(av))
    elif op is sre.IN and all(o is sre.LITERAL and _letter(a) for o, a in av):
        for _, code in av:
            yield from _heads(rest, acc + chr(code))
    elif op is sre.SUBPATTERN:
        yield from _heads(list(av[3]) + rest, acc)
    elif op is sre.BRANCH:
        for branch in av[1]:
            yield from _heads(list(branch) + rest, acc)
    elif op in (sre.MAX_REPEAT, sre.MIN_REPEAT):
        if av[0] == 0:
            yield from _heads(rest, acc)
        yield from _heads(list(av[2]) + rest, acc)
    elif op in (sre.ASSERT, sre.ASSERT_NOT, sre.AT):
        yield from _heads(rest, acc)
    else:
        yield acc


def _letter(code: int) -> bool:
    ch = chr(code)
    return ch.isalpha() or ch in "'-"


def expected_terminals(lark: Lark, prefix: str) -> frozenset[str] | None:
    """The terminals the grammar takes after ``prefix`` (lower case: the parser's text); None
    if the prefix does not begin any sentence."""
    from lark import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput  # not at start-up

    try:
        lark.parse(prefix + _STOP)
    except UnexpectedCharacters as error:
        if (error.pos_in_stream or 0) < len(prefix.rstrip()):
            return None
        return frozenset(error.allowed or ())
    except UnexpectedEOF as error:
        return frozenset(error.expected or ())
    except UnexpectedInput:
        return None
    return frozenset()


def next_words(lark: Lark, lexicon: Lexicon, prefix: str
               ) -> tuple[frozenset[str], dict[str, frozenset[str]]] | None:
    """What can come after ``prefix``: the terminals expected and, by terminal, the words
    each can begin with; None if the prefix does not begin any sentence."""
    expected = expected_terminals(lark, prefix)
    if expected is None:
        return None
    words = vocabulary(lark, lexicon)
    return expected, {t: words.words_of(t) for t in expected}


def classes_of(terminals: Sequence[str] | frozenset[str]) -> frozenset[WordClass]:
    """The lexicon classes among terminals."""
    return frozenset(_LEXICON_TERMINALS[t] for t in terminals if t in _LEXICON_TERMINALS)
