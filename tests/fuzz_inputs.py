"""Fuzzed inputs for a session: sentences derived from the grammar (rosie.lark) and the lexicon,
mutated; random strings; and random experimenter lines. Every choice comes from one seeded
``random.Random``, so a seed names its inputs exactly (tests/test_fuzz.py, bench/fuzz.py).

A sentence is a random expansion of the grammar's rules from ``start``: each terminal of a word
class is a word of the lexicon (the world's names included), a closed-class terminal is sampled
from its regular expression, a quotation gets a random sentence inside, and digits are numbers
of every sort. Below a depth the expansion with the shallowest derivation is taken, so that
sentences stay short.
"""

from __future__ import annotations

import random
import re._parser as sre  # the parsed form of a terminal's regular expression
from collections.abc import Iterator
from dataclasses import dataclass
from enum import StrEnum
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

from lark import Lark
from lark.grammar import NonTerminal, Rule, Terminal

from rosie_cli.grammar.lexicon import TERMINAL_CLASSES, Lexicon
from rosie_cli.session import Session
from rosie_cli.world.experimenter_verbs import Verb
from rosie_cli.world.harness import CmdVerb

#: how deep an expansion may go before it takes the shallowest alternatives
DEPTH = 7
#: the most words of a grammar-derived sentence (longer ones are drawn again)
MAX_WORDS = 25
NUMBERS = ("0", "1", "2", "5", "10", "-5", "-0", "0.5", "3.", ".5", "1e5", "9" * 40,
           "9" * 400, "1" + "0" * 20, "٣", "²", "½", "1,000", "inf", "nan", "0x10", "1_000")
ODD_CHARACTERS = ("İ", "ß", "ǅ", "\u0307", "\u200b", "\u2028", "\x00", "\t", "\ufeff", "é",
                  "ﬁ", "Ⅻ", "🙂", '"', "“", "”", "'", "_", "\\", "(", ")", "{", "%", "#", "!",
                  "?", ".", ",", "-", ";", ":")
JUNK_WORDS = ("blorp", "the", "a", "it", "", "robot", "wp01", "wp99", "on", "in", "on1",
              "in1", "locked2", "is-open1", "open2", ".", "8:15", "kitchen", "me", "table1")


class Kind(StrEnum):
    """Where an input comes from."""

    CORPUS = "corpus"
    GRAMMAR = "grammar"
    MUTATED = "mutated"
    RANDOM = "random"
    EXPERIMENTER = "experimenter"


@dataclass(frozen=True)
class FuzzInput:
    kind: Kind
    text: str

    @property
    def is_experimenter(self) -> bool:
        return self.kind is Kind.EXPERIMENTER

    def __str__(self) -> str:
        return f"!{self.text}" if self.is_experimenter else self.text


class Grammar:
    """The grammar's rules and terminals, for random expansion with one lexicon's words."""

    def __init__(self, lexicon: Lexicon) -> None:
        text = resources.files("rosie_cli.grammar").joinpath("rosie.lark").read_text("utf-8")
        block = "\n".join(f"{c.terminal}: /{lexicon.terminal_regex(c)}/"
                          for c in TERMINAL_CLASSES)
        lark = Lark(text + "\n" + block + "\n", parser="earley", lexer="dynamic")
        self.rules: dict[str, list[Rule]] = {}
        for rule in lark.rules:
            self.rules.setdefault(rule.origin.name, []).append(rule)
        self.patterns = {t.name: t.pattern for t in lark.terminals}
        self.words = {c.terminal: sorted(lexicon.classes[c]) for c in TERMINAL_CLASSES}
        self.height = self._heights()
        self._favourites: dict[str, list[str]] = {}

    def _heights(self) -> dict[str, int]:
        """The depth of the shallowest derivation of each rule name."""
        height: dict[str, int] = {}
        changed = True
        while changed:
            changed = False
            for name, rules in self.rules.items():
                for rule in rules:
                    inner = [height.get(s.name) for s in rule.expansion
                             if isinstance(s, NonTerminal)]
                    if any(h is None for h in inner):
                        continue
                    h = 1 + max((h for h in inner if h is not None), default=0)
                    if h < height.get(name, 1 << 30):
                        height[name], changed = h, True
        return height

    def sentence(self, rng: random.Random, favourites: dict[str, list[str]] | None = None
                 ) -> str:
        """A random sentence; a terminal with favourite words takes one of them half the time
        (the world's own categories, so that commands are about something there)."""
        self._favourites = favourites or {}
        for _ in range(20):
            words = self._expand("start", rng, 0)
            if 0 < len(words) <= MAX_WORDS:
                break
        text = " ".join(w for w in words if w)
        return text[:1].upper() + text[1:]

    def _expand(self, name: str, rng: random.Random, depth: int) -> list[str]:
        rules = self.rules[name]
        if depth >= DEPTH:
            best = min(self._rule_height(r) for r in rules)
            rules = [r for r in rules if self._rule_height(r) == best]
        if name == "sentence" and rng.random() < 0.5:  # commands most of all
            rules = [r for r in rules if r.expansion[0].name == "command"] or rules
        rule = rng.choice(rules)
        out: list[str] = []
        for symbol in rule.expansion:
            if isinstance(symbol, Terminal):
                out.append(self._terminal(symbol.name, rng))
            else:
                out.extend(self._expand(symbol.name, rng, depth + 1))
        return out

    def _rule_height(self, rule: Rule) -> int:
        return max((self.height.get(s.name, 1 << 30) for s in rule.expansion
                    if isinstance(s, NonTerminal)), default=0)

    def _terminal(self, name: str, rng: random.Random) -> str:
        favourite = self._favourites.get(name)
        if favourite and rng.random() < 0.5:
            return rng.choice(favourite)
        words = self.words.get(name)
        if words:
            return rng.choice(words)
        if name == "QUOTE":
            return '"' + random_text(rng, 12) + '"'
        if name == "DIGITS":
            return rng.choice(NUMBERS[:8]) if rng.random() < 0.7 else rng.choice(NUMBERS)
        pattern = self.patterns[name]
        if pattern.type == "str":
            return str(pattern.value)
        return _sample(sre.parse(pattern.to_regexp()), rng)


def _sample(parsed: Any, rng: random.Random) -> str:
    """A string a parsed regular expression matches (the few constructs terminals use)."""
    out: list[str] = []
    for op, arg in parsed:
        name = str(op)
        if name == "LITERAL":
            out.append(chr(arg))
        elif name == "SUBPATTERN":
            out.append(_sample(arg[-1], rng))
        elif name == "BRANCH":
            out.append(_sample(rng.choice(arg[1]), rng))
        elif name in ("MAX_REPEAT", "MIN_REPEAT"):
            low, high, item = arg
            out.extend(_sample(item, rng) for _ in range(rng.randint(low, min(high, low + 1))))
        elif name == "IN":
            out.append(" " if any(str(a) == "CATEGORY" for a, _ in arg) else
                       next((chr(v) for a, v in arg if str(a) == "LITERAL"), "a"))
        elif name == "CATEGORY":
            out.append(" " if "SPACE" in str(arg) else "7")
    return "".join(out)  # assertions (lookaheads) and anything else add nothing


def random_text(rng: random.Random, longest: int) -> str:
    pool = "abcdefghijklmnopqrstuvwxyz     ABC0123456789.,!?'\"-_" + "".join(ODD_CHARACTERS)
    text = "".join(rng.choice(pool) for _ in range(rng.randint(0, longest)))
    if rng.random() < 0.3:
        text += "".join(chr(rng.randint(0x80, 0x2FFFF)) for _ in range(rng.randint(1, 3)))
    return text.replace('"', "")


def mutated(sentence: str, rng: random.Random) -> str:
    """A sentence with a few of: a word dropped, two swapped, a phrase said twice, an odd
    character put in, a number made huge, negative or odd, a word's case changed."""
    words = sentence.split()
    for _ in range(rng.randint(1, 3)):
        if not words:
            break
        i, j = rng.randrange(len(words)), rng.randrange(len(words))
        roll = rng.randrange(7)
        if roll == 0 and len(words) > 1:
            del words[i]
        elif roll == 1:
            words[i], words[j] = words[j], words[i]
        elif roll == 2 and len(words) + 3 <= MAX_WORDS:
            lo, hi = min(i, j), max(i, j) + 1
            words[hi:hi] = words[lo:hi][:4]
        elif roll == 3:
            at = rng.randint(0, len(words[i]))
            words[i] = words[i][:at] + rng.choice(ODD_CHARACTERS) + words[i][at:]
        elif roll == 4:
            words.insert(i, rng.choice(NUMBERS))
        elif roll == 5:
            words[i] = rng.choice(NUMBERS) if any(c.isdigit() for c in words[i]) else \
                words[i].upper()
        else:
            words.insert(i, rng.choice(JUNK_WORDS))
    return " ".join(words)


class Generator:
    """Inputs for sessions in one world: its object ids and rooms in experimenter lines."""

    def __init__(self, grammar: Grammar, ids: list[str], rooms: list[str],
                 categories: list[str]) -> None:
        self.grammar = grammar
        self.ids = ids or ["fork1"]
        self.rooms = rooms or ["wp01"]
        nouns = set(grammar.words["NOUN"])
        self.favourites = {"NOUN": sorted(set(categories) & nouns)}

    def inputs(self, rng: random.Random, n: int) -> Iterator[FuzzInput]:
        for _ in range(n):
            roll = rng.random()
            if roll < 0.15:
                yield FuzzInput(Kind.CORPUS, rng.choice(corpus()))
            elif roll < 0.25:
                yield FuzzInput(Kind.MUTATED, mutated(rng.choice(corpus()), rng))
            elif roll < 0.5:
                yield FuzzInput(Kind.GRAMMAR, self.grammar.sentence(rng, self.favourites))
            elif roll < 0.75:
                sentence = self.grammar.sentence(rng, self.favourites)
                yield FuzzInput(Kind.MUTATED, mutated(sentence, rng))
            elif roll < 0.85:
                yield FuzzInput(Kind.RANDOM, random_text(rng, 40))
            else:
                yield FuzzInput(Kind.EXPERIMENTER, self.experimenter_line(rng))

    def experimenter_line(self, rng: random.Random) -> str:
        """A native or CMD verb with random arguments: ids, rooms, numbers, junk."""
        harness = rng.random() < 0.3
        verb = rng.choice([v.value for v in CmdVerb] if harness else [v.value for v in Verb])
        if rng.random() < 0.05:
            verb = rng.choice(JUNK_WORDS) or "levitate"
        args = [self._argument(rng) for _ in range(rng.choice((0, 1, 2, 2, 3, 4, 4, 5)))]
        line = " ".join([verb, *args])
        return f"CMD {line} ." if harness and rng.random() < 0.8 else line

    def _argument(self, rng: random.Random) -> str:
        roll = rng.random()
        if roll < 0.35:
            word = rng.choice(self.ids)
            return f"{word}_{rng.randint(0, 20)}" if rng.random() < 0.15 else word
        if roll < 0.5:
            return rng.choice(self.rooms)
        if roll < 0.8:
            return rng.choice(NUMBERS)
        if roll < 0.9:
            return rng.choice(("on", "in", "robot", "on1", "in1", "is-open1", "closed2",
                               "activation1", "on2", "is-locked1", "locked2"))
        return rng.choice(JUNK_WORDS) or rng.choice(ODD_CHARACTERS)


ROOT = Path(__file__).resolve().parents[1]
TRANSCRIPTS = ROOT / "transcripts"
_GRAMMARS: dict[str, Grammar] = {}


def generator_for(session: Session) -> Generator:
    """Inputs for a session's world, with its names in the lexicon (grammars are cached)."""
    lexicon = session.agent.lexicon
    grammar = _GRAMMARS.get(lexicon.fingerprint)
    if grammar is None:
        grammar = _GRAMMARS.setdefault(lexicon.fingerprint, Grammar(lexicon))
    entities = session.sim.scene.entities
    rooms = [r.id for r in session.sim.spec.rooms] + \
        [r.name for r in session.sim.spec.rooms if r.name]
    return Generator(grammar, sorted(entities), rooms,
                     sorted({e.category for e in entities.values()}))


@cache
def corpus() -> tuple[str, ...]:
    """The instructor's lines of every transcript and of the words test (real sentences)."""
    scripts = sorted(TRANSCRIPTS.rglob("*.script")) + [ROOT / "tests" / "words" / "house.script"]
    lines = {line.strip() for path in scripts for line in path.read_text("utf-8").splitlines()}
    return tuple(sorted(t for t in lines if t and not t.startswith(("#", "!"))))


def apply(session: Session, item: FuzzInput) -> None:
    """Say or do the input (a RosieError is the agent's or the world's clear answer)."""
    if item.is_experimenter:
        session.experiment(item.text)
    else:
        session.say(item.text)
