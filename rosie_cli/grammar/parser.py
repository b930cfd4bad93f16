"""Parsing one sentence into a message, with errors that point at the offending word."""

from __future__ import annotations

import difflib
import re

from lark import Lark, UnexpectedEOF, UnexpectedInput
from lark.exceptions import VisitError

from rosie_cli.errors import InputError, ParseError, Span, UnknownWordError
from rosie_cli.grammar.building import parser_of
from rosie_cli.grammar.lexicon import Lexicon, Table, WordClass
from rosie_cli.grammar.messages import Command, Message, NewVerb
from rosie_cli.grammar.readings import ranked
from rosie_cli.grammar.transformer import MessageBuilder

WORD = re.compile(r"[a-z0-9][a-z0-9'-]*(?:\.\d+)?")
NUMBER = re.compile(r"\d+(?:\.\d+)?")
ALLOWED = re.compile(r"""[a-z0-9'\s.,!?"_:-]""")
_CURLY_QUOTES = str.maketrans({"\u201c": '"', "\u201d": '"'})

COMMAND_EXAMPLES = ("Move the fork onto the table.", "Pick up the green mug.", "Open the fridge.")
GOAL_EXAMPLES = (
    "The goal is that the cup is in the garbage.",
    "The only goal is that the soda is in the fridge and the fridge is closed.",
)
ALL_EXAMPLES = (*COMMAND_EXAMPLES, *GOAL_EXAMPLES, "You are done.")
#: the longest sentence taken (the dissertation's longest instruction has 146 characters);
#: under it, no sentence takes more than a few tens of milliseconds to parse
MAX_CHARACTERS = 200
#: the nouns without a determiner one error names at most (the parse is tried again with
#: "the" before each); "the " shifts what follows by this many characters
MAX_MISSING_DETERMINERS = 4
DETERMINER_SHIFT = len("the ")


def _stand_ins(lexicon: Lexicon) -> list[str]:
    """Verbs that can stand in for an unknown word to see whether it is in a verb's place:
    single words of no other class, first word of no multi-word entry, each the only word of
    its meaning (so the reading shows where the verb came from)."""
    verbs = lexicon.classes[WordClass.VERB]
    meanings = [m for m in verbs.values()]
    others = {w for c, entries in lexicon.classes.items() if c is not WordClass.VERB
              for entry in entries for w in entry.split()}
    firsts = {k.split()[0] for m in lexicon.tables.values() for k in m}
    return sorted(w for w, m in verbs.items() if " " not in w and w not in others
                  and w not in firsts and meanings.count(m) == 1)


class SentenceParser:
    """Turns one instructor sentence into a :data:`Message`, or raises an :class:`InputError`."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        self._build, self._known = parser_of(lexicon)
        self._stand_ins = _stand_ins(lexicon)

    @property
    def grammar(self) -> Lark:
        """The Lark parser itself (read-only use: what the faces complete and colour; waits
        for the build)."""
        return self._lark

    @property
    def ready(self) -> bool:
        """Whether the Lark parser is built (using it now does not wait)."""
        return self._build.built()

    def build_in_background(self) -> None:
        """Start building the Lark parser in a background thread, so that the first
        sentence finds it built (or waits for less)."""
        self._build.start()

    @property
    def _lark(self) -> Lark:
        """The Lark parser, once built (waiting for the background build if need be)."""
        return self._build.result()

    def parse(self, text: str) -> Message:
        """The preferred reading of the sentence."""
        return self.readings(text)[0]

    def readings(self, text: str) -> list[Message]:
        """Every reading of the sentence, preferred first (at least one, or an error). A
        command whose verb is a word no entry knows, and not a typo of one, is one
        :class:`NewVerb` reading."""
        sentence = text.strip().translate(_CURLY_QUOTES)
        _check_length(sentence)
        quotes = _quote_spans(sentence)
        lowered = _masked(_lowered(sentence), quotes)
        self._check_characters(sentence, lowered)
        unknown = self._unknown_word(sentence, lowered)
        if unknown is not None:
            new = self._new_verb(sentence, lowered, unknown)
            if new is None:
                raise unknown
            return [new]
        return self._parsed(sentence, lowered)

    def _parsed(self, sentence: str, lowered: str) -> list[Message]:
        try:
            tree = self._lark.parse(lowered)
        except UnexpectedInput as error:
            raise self._grammar_error(sentence, lowered, error) from None
        messages: list[Message] = []
        problems: list[InputError] = []
        for reading in ranked(tree):
            try:
                message = MessageBuilder(self.lexicon, sentence).build(reading)
            except VisitError as error:
                if not isinstance(error.orig_exc, InputError):
                    raise
                problems.append(error.orig_exc)
                continue
            if message not in messages:
                messages.append(message)
        if not messages:
            raise problems[0]
        return messages

    def _check_characters(self, sentence: str, lowered: str) -> None:
        """Every character outside a quotation is one the grammar reads. ``lowered`` is the
        sentence in :func:`_lowered` case, masked: it has the sentence's length, so an index
        into one is the same character in the other."""
        if not sentence:
            raise ParseError("There is nothing to understand in an empty line.", text=sentence)
        for i, ch in enumerate(lowered):
            if not ALLOWED.match(ch):
                shown = sentence[i] if i < len(sentence) else ch
                raise ParseError(
                    f"I can't read the character {shown!r} here.",
                    text=sentence, span=Span(i, i + 1), examples=ALL_EXAMPLES[:2],
                )

    def _unknown_word(self, sentence: str, lowered: str) -> UnknownWordError | None:
        """The error for the words no entry knows, every one of them (each with the known
        words it is close to), or None."""
        found = [m for m in WORD.finditer(lowered) if not self._is_known(m.group())]
        if not found:
            return None
        examples = _examples_for(lowered, self.lexicon)
        spans = [Span(m.start(), m.end()) for m in found]
        if len(found) == 1:
            return unknown_word_error(sentence, spans[0], found[0].group(),
                                      self._unknown_hint(found[0].group()), examples)
        shown = [sentence[span.start:span.end] for span in spans]
        return UnknownWordError(f"I don't know the words {_and_list(shown)}.",
                                hint=self._unknown_hints(shown), text=sentence, span=spans[0],
                                others=tuple(spans[1:]), word=found[0].group(),
                                examples=examples)

    def _is_known(self, word: str) -> bool:
        return word in self._known or NUMBER.fullmatch(word) is not None \
            or _contracted(word, self._known)

    def _unknown_hint(self, word: str) -> str:
        """What to say of one unknown word: the known words it may be a typo of, or how to
        write a number too large for number words."""
        large = self.lexicon.table(Table.LARGE_NUMBERS, word)
        if large is not None:
            return f"I read number words up to ninety-nine; write larger numbers in " \
                   f"digits, e.g. {large}."
        close = self._close(word)
        return f"Did you mean {_or_list(close)}?" if close else ""

    def _unknown_hints(self, shown: list[str]) -> str:
        """The hint for several unknown words: each one's likely typo, by the word."""
        guesses = [f'{_or_list(close)} for "{word}"' for word in shown
                   if (close := self._close(word.lower()))]
        hint = f"Did you mean {', '.join(guesses)}?" if guesses else ""
        if any(self.lexicon.table(Table.LARGE_NUMBERS, w) is not None for w in shown):
            hint = f"{hint} I read number words up to ninety-nine; write larger numbers " \
                   f"in digits.".strip()
        return hint

    def _close(self, word: str) -> list[str]:
        """The known words an unknown word may be a typo of."""
        return [c for c in difflib.get_close_matches(word, sorted(self._known), n=3,
                                                     cutoff=0.75)
                if not _renumbered(c, word)]

    def _typo_of_verb(self, word: str) -> bool:
        """Whether the unknown word is close to a verb (or a phrasal verb's first word): then
        it is a typo ("Moev the fork."), not a new verb. A close word of another class does
        not block the new verb ("Ensure ..." is not "sure")."""
        verbs = set(self.lexicon.classes[WordClass.VERB])
        verbs |= {phrase.split()[0] for phrase in self.lexicon.phrasal_verbs}
        verbs |= {phrase.split()[0] for phrase in verbs}
        return any(c in verbs for c in self._close(word))

    def _new_verb(self, sentence: str, lowered: str, unknown: UnknownWordError
                  ) -> NewVerb | None:
        """The unknown word as the verb of a command: with a known verb in its place, the
        sentence reads as a command of that verb (and every other word is known). Only a
        command: a conditional step is said while a task is taught, when an unknown word is
        only that (see interaction/interpret.py)."""
        span = unknown.span
        stand_in = next((v for v in self._stand_ins if v not in lowered), None)
        if span is None or stand_in is None or self.lexicon.table(
                Table.LARGE_NUMBERS, unknown.word) is not None:
            return None
        if self._typo_of_verb(unknown.word):
            return None
        replaced = lowered[:span.start] + stand_in + lowered[span.end:]
        if self._unknown_word(replaced, replaced) is not None:
            return None
        meaning = self.lexicon.meaning(WordClass.VERB, stand_in)
        try:
            readings = self._parsed(replaced, replaced)
        except InputError:
            return None
        if not any(isinstance(r, Command) and r.verb == meaning for r in readings):
            return None
        return NewVerb(unknown.word, span.start, span.end, text=sentence)

    def _grammar_error(self, sentence: str, lowered: str, error: UnexpectedInput
                       ) -> ParseError:
        examples = _examples_for(sentence.lower(), self.lexicon)
        if isinstance(error, UnexpectedEOF) or _at_end(sentence, error):
            end = len(sentence)
            return ParseError(
                "The sentence ends before I could understand it.",
                text=sentence, span=Span(max(0, end - 1), end), examples=examples,
            )
        start = getattr(error, "pos_in_stream", None)
        span = _word_span(sentence, int(start) if start is not None and start >= 0 else 0)
        missing = self._missing_determiners(sentence, lowered, span)
        if missing is not None:
            return missing
        word = sentence[span.start:span.end]
        return ParseError(
            f'I don\'t understand the sentence from "{word}" on.',
            text=sentence, span=span, examples=examples,
        )

    def _missing_determiners(self, sentence: str, lowered: str, span: Span
                             ) -> ParseError | None:
        """Nouns said without a determiner ("Move fork onto table."): the error names every
        one the parse stops at, with "the" put before each, and the sentence so corrected
        if it then reads; None if the word the parse stopped at is no such noun."""
        spans: list[Span] = []
        fixed, at = lowered, span
        for _ in range(MAX_MISSING_DETERMINERS):
            if not self._bare_noun(fixed[at.start:at.end]) or \
                    (spans and at.start - DETERMINER_SHIFT * len(spans) <= spans[-1].start):
                break
            shift = DETERMINER_SHIFT * len(spans)
            spans.append(Span(at.start - shift, at.end - shift))
            fixed = fixed[:at.start] + "the " + fixed[at.start:]
            try:
                self._lark.parse(fixed)
            except UnexpectedInput as again:
                pos = getattr(again, "pos_in_stream", None)
                if isinstance(again, UnexpectedEOF) or pos is None or _at_end(fixed, again):
                    break
                at = _word_span(fixed, int(pos))
                continue
            return _determiner_error(sentence, spans, corrected=True)
        return _determiner_error(sentence, spans, corrected=False) if spans else None

    def _bare_noun(self, word: str) -> bool:
        """A noun that needs a determiner (the first word of a noun entry, not a kind)."""
        kinds = self.lexicon.classes[WordClass.KIND]
        return word not in kinds and any(
            entry.split()[0] == word for entry in self.lexicon.classes[WordClass.NOUN])


def _determiner_error(sentence: str, spans: list[Span], corrected: bool) -> ParseError:
    """``A determiner is missing before "fork".``, each noun marked; with the sentence
    corrected when it reads so."""
    words = [sentence[s.start:s.end] for s in spans]
    fixed = sentence
    for span in reversed(spans):
        the = "The " if span.start == 0 else "the "
        noun = fixed[span.start:span.end]
        fixed = fixed[:span.start] + the + (noun.lower() if span.start == 0 else noun) + \
            fixed[span.end:]
    phrases = [f'"the {w.lower() if s.start == 0 else w}"' for w, s in zip(words, spans)]
    return ParseError(
        f"A determiner is missing before {_and_list(words)}.",
        hint=f"Did you mean {' and '.join(phrases)}?", text=sentence, span=spans[0],
        others=tuple(spans[1:]), corrections=(fixed,) if corrected else (),
        examples=COMMAND_EXAMPLES)


def _check_length(sentence: str) -> None:
    if len(sentence) > MAX_CHARACTERS:
        raise ParseError(
            f"That sentence is too long for me ({len(sentence)} characters; I take up to "
            f"{MAX_CHARACTERS}). Please say it in shorter sentences, one step at a time.",
            text=sentence[:MAX_CHARACTERS + 40], examples=ALL_EXAMPLES[:2],
            span=Span(MAX_CHARACTERS, min(len(sentence), MAX_CHARACTERS + 40)))


def unknown_word_error(sentence: str, span: Span, word: str, hint: str = "",
                       examples: tuple[str, ...] = ALL_EXAMPLES) -> UnknownWordError:
    """``I don't know the word "guide".``, the word marked."""
    return UnknownWordError(f'I don\'t know the word "{sentence[span.start:span.end]}".',
                            hint=hint, text=sentence, span=span, word=word, examples=examples)


def _renumbered(known: str, word: str) -> bool:
    """``test2`` beside ``test1``: the same stem with another number is another word (the
    instructor names tasks so), not a typo of it."""
    stem = known.rstrip("0123456789")
    return stem != known and stem == word.rstrip("0123456789")


def _contracted(word: str, known: frozenset[str]) -> bool:
    """``it's``: a known word with ``'s`` (the grammar decides whether it reads)."""
    return word.endswith("'s") and word[:-2] in known


def _quote_spans(sentence: str) -> list[Span]:
    """Where the quoted sentences are (quotes included); an unclosed quote is an error."""
    spans: list[Span] = []
    start: int | None = None
    for i, ch in enumerate(sentence):
        if ch != '"':
            continue
        if start is None:
            start = i
        else:
            spans.append(Span(start, i + 1))
            start = None
    if start is not None:
        raise ParseError("The quotation that starts here is not closed.", text=sentence,
                         span=Span(start, start + 1),
                         examples=('Say "The meeting is at 1:00." to Alice.',))
    return spans


def _lowered(sentence: str) -> str:
    """The sentence in lower case, character by character, of the same length: a character
    whose lower case is longer (``İ`` becomes ``i`` and a combining dot) stays as it is, for
    the character check to refuse outside a quotation (inside one it is the sentence's own)."""
    return "".join(low if len(low := ch.lower()) == 1 else ch for ch in sentence)


def _masked(lowered: str, quotes: list[Span]) -> str:
    """The sentence with each quotation's inside replaced by ``_`` (one value, not words);
    a ``_`` typed outside a quotation is left for the character check to refuse."""
    chars = list(lowered.replace("_", "\x00"))
    for span in quotes:
        chars[span.start + 1:span.end - 1] = "_" * (span.end - span.start - 2)
    return "".join(chars)


def _at_end(sentence: str, error: UnexpectedInput) -> bool:
    pos = getattr(error, "pos_in_stream", None)
    return pos is not None and sentence[int(pos):].strip(" .!?") == ""


def _word_span(sentence: str, pos: int) -> Span:
    """The whole word at ``pos`` (the parser may stop inside one: "fork" read as "for")."""
    pos = min(max(pos, 0), max(len(sentence) - 1, 0))
    while pos < len(sentence) and sentence[pos].isspace():
        pos += 1
    inside = pos < len(sentence) and _in_word(sentence[pos])
    while inside and pos > 0 and _in_word(sentence[pos - 1]):
        pos -= 1
    end = pos
    while end < len(sentence) and not sentence[end].isspace() and sentence[end] not in ".,!?":
        end += 1
    return Span(pos, max(end, pos + 1))


def _examples_for(lowered: str, lexicon: Lexicon) -> tuple[str, ...]:
    first = lowered.split()[0] if lowered.split() else ""
    if first == "the":
        return GOAL_EXAMPLES
    if first in lexicon.classes[WordClass.VERB]:
        return COMMAND_EXAMPLES
    return ALL_EXAMPLES


def _in_word(ch: str) -> bool:
    return not ch.isspace() and ch not in '.,!?"'


def _and_list(words: list[str]) -> str:
    """``"fork" and "table"``, ``"a", "b" and "c"``."""
    quoted = [f'"{w}"' for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]


def _or_list(words: list[str]) -> str:
    quoted = [f'"{w}"' for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " or " + quoted[-1]
