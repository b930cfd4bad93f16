"""The lexicon: words by class, with their canonical meanings, loaded from ``lexicon.toml``.

Some entries are generated from the data rather than listed: number words from twenty-one to
ninety-nine from the tens and the units (``twenty-five``, ``twenty five``), plural nouns from
the nouns (``forks``), and the possessives of the world's proper names (``mary's``).
"""

from __future__ import annotations

import hashlib
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from importlib import resources
from types import MappingProxyType
from typing import Any


class WordClass(StrEnum):
    """Open word classes; each becomes one terminal of the grammar."""

    DET = "determiners"
    PRONOUN = "pronouns"
    NOUN = "nouns"
    #: nouns that can stand without a determiner, as a kind: the mass nouns of the lexicon
    #: ("Remember juice as ...") and the plurals generated from the nouns ("Store forks.")
    KIND = "kinds"
    COLOR = "colors"
    MODIFIER = "modifiers"
    #: "the heaviest block" (only after "the"); what each means is :attr:`Lexicon.superlatives`
    SUPERLATIVE = "superlatives"
    STATE = "states"
    SWITCH_STATE = "switch_states"
    RELATION = "relations"
    DIRECTION = "directions"
    PARTICLE = "particles"
    TURN_DIRECTION = "turn_directions"
    CARDINAL = "cardinals"
    MOTION = "motions"
    NUMBER = "numbers"
    UNIT = "units"
    VERB = "verbs"
    #: "going", "picking" -> the verb (go, pick): "Why are you going to the kitchen?"
    #: (generated from the verbs)
    GERUND = "gerunds"
    NAME = "names"
    #: a proper name's possessive, ``mary's`` -> mary (generated from the names)
    OWNER = "owners"

    @property
    def terminal(self) -> str:
        return self.name


class Table(StrEnum):
    """Tables of multi-word meanings that are not word classes."""

    #: verb + particle -> task ("pick up" -> pick-up)
    PHRASAL = "phrasal_verbs"
    #: a verb directly followed by this word means another task ("drive to" -> go-to-location)
    SENSES = "verb_senses"
    #: a verb that, with a quoted sentence, means this task ("tell" + "..." -> say)
    QUOTE_VERBS = "quote_verbs"
    #: verbs whose first object is the person asked, not a destination ("Ask Mary the drink.")
    RECIPIENT_VERBS = "recipient_verbs"
    #: number words beyond those read ("hundred"): not words of the lexicon, but the parser
    #: says to write the number in digits
    LARGE_NUMBERS = "large_numbers"
    #: the nouns of substances and other kinds named without a determiner ("with water",
    #: "contains milk"): a constant in a goal or an argument, not an entity
    MASS_NOUNS = "mass_nouns"
    #: a superlative's canonical word -> "PROPERTY max" or "PROPERTY min" (see
    #: :attr:`Lexicon.superlatives`)
    SUPERLATIVE_MEANINGS = "superlative_meanings"


#: the ends of a property a superlative picks: the most of it, the least
EXTREMES = ("max", "min")

# Word classes that become grammar terminals (pronouns are literal words in the grammar).
TERMINAL_CLASSES = tuple(c for c in WordClass if c is not WordClass.PRONOUN)


@dataclass(frozen=True)
class Lexicon:
    """Words of each class mapped to meanings, plus the tables of multi-word meanings."""

    classes: Mapping[WordClass, Mapping[str, str]]
    tables: Mapping[Table, Mapping[str, str]]
    fingerprint: str = field(default="")

    @classmethod
    def load(cls) -> Lexicon:
        text = resources.files("rosie_cli.grammar").joinpath("lexicon.toml").read_text("utf-8")
        return cls.from_toml(text)

    @classmethod
    def from_toml(cls, text: str) -> Lexicon:
        data = tomllib.loads(text)
        classes = {c: dict(data.get(c.value, {})) for c in WordClass}
        classes[WordClass.NUMBER].update(_compound_numbers(data.get("numbers", {}),
                                                           data.get("number_words", {})))
        classes[WordClass.KIND] = {**_plurals(classes[WordClass.NOUN],
                                              data.get("irregular_plurals", {})),
                                   **data.get("mass_nouns", {})}
        classes[WordClass.GERUND] = gerunds(classes[WordClass.VERB])
        tables = {t: dict(data.get(t.value, {})) for t in Table}
        lexicon = cls.build(classes, tables)
        missing = set(classes[WordClass.SUPERLATIVE].values()) - set(lexicon.superlatives)
        if missing:
            raise ValueError(f"superlatives with no meaning: {sorted(missing)}")
        return lexicon

    @classmethod
    def build(cls, classes: Mapping[WordClass, Mapping[str, str]],
              tables: Mapping[Table, Mapping[str, str]]) -> Lexicon:
        frozen = {c: MappingProxyType(dict(classes.get(c, {}))) for c in WordClass}
        frozen_tables = {t: MappingProxyType(dict(tables.get(t, {}))) for t in Table}
        return cls(MappingProxyType(frozen), MappingProxyType(frozen_tables),
                   _fingerprint(frozen, frozen_tables))

    @property
    def phrasal_verbs(self) -> Mapping[str, str]:
        return self.tables[Table.PHRASAL]

    @property
    def superlatives(self) -> Mapping[str, tuple[str, str]]:
        """What each superlative means, by its canonical word: the property and which end of
        it (``"max"`` or ``"min"``): ``heaviest`` is ``("weight", "max")``."""
        out: dict[str, tuple[str, str]] = {}
        for word, meaning in self.tables[Table.SUPERLATIVE_MEANINGS].items():
            prop, _, extreme = meaning.partition(" ")
            if not prop or extreme not in EXTREMES:
                raise ValueError(f'superlative {word!r}: expected "PROPERTY max" or '
                                 f'"PROPERTY min", not {meaning!r}')
            out[word] = (prop, extreme)
        return MappingProxyType(out)

    def with_names(self, names: Mapping[str, str]) -> Lexicon:
        """A lexicon that also knows these proper names (word -> name handle), and their
        possessives (``mary's``)."""
        classes = dict(self.classes)
        merged = dict(classes[WordClass.NAME])
        merged.update({_normal(w): h for w, h in names.items()})
        classes[WordClass.NAME] = merged
        classes[WordClass.OWNER] = {f"{w}'s": h for w, h in merged.items()
                                    if not w.endswith("s") and "'" not in w}
        return Lexicon.build(classes, self.tables)

    def with_verbs(self, verbs: Mapping[str, str]) -> Lexicon:
        """A lexicon that also knows these verbs (word -> task word): words taught as verbs."""
        classes = dict(self.classes)
        classes[WordClass.VERB] = {**classes[WordClass.VERB],
                                   **{_normal(w): t for w, t in verbs.items()}}
        classes[WordClass.GERUND] = gerunds(classes[WordClass.VERB])
        return Lexicon.build(classes, self.tables)

    def meaning(self, word_class: WordClass, word: str) -> str:
        return self.classes[word_class][_normal(word)]

    def table(self, table: Table, key: str) -> str | None:
        return self.tables[table].get(_normal(key))

    def words(self) -> frozenset[str]:
        """Every single word that occurs in some entry (multi-word entries split)."""
        out: set[str] = set()
        tables = (m for t, m in self.tables.items() if t is not Table.LARGE_NUMBERS)
        for entries in (*self.classes.values(), *tables):
            for entry in entries:
                out.update(entry.split())
        return frozenset(out)

    def terminal_regex(self, word_class: WordClass) -> str:
        """A regular expression matching any entry of the class as whole words, the longest
        entry first; written as a tree of common prefixes, so that matching it at a position
        (the parser does, for every word class it expects there) is quick."""
        entries = self.classes[word_class]
        if not entries:
            return r"(?!x)x"
        trie: dict[str, Any] = {}
        for entry in entries:
            node = trie
            for unit in _units(entry):
                node = node.setdefault(unit, {})
            node[""] = {}
        return rf"{_trie_regex(trie)}(?![a-z0-9'-])"


def _units(entry: str) -> list[str]:
    """An entry as regex pieces: each character escaped, the spaces between words ``\\s+``."""
    out: list[str] = []
    for i, word in enumerate(entry.split()):
        if i:
            out.append(r"\s+")
        out += [re.escape(ch) for ch in word]
    return out


def _trie_regex(node: dict[str, Any]) -> str:
    """The regex of a prefix tree: longer continuations are tried before an entry ends."""
    branches = sorted((unit, child) for unit, child in node.items() if unit)
    ends = "" in node
    if not branches:
        return ""
    alternatives = [unit + _trie_regex(child) for unit, child in branches]
    body = alternatives[0] if len(alternatives) == 1 else f"(?:{'|'.join(alternatives)})"
    if ends:
        return f"(?:{body})?"
    return body


def _compound_numbers(numbers: Mapping[str, str], kinds: Mapping[str, list[str]]
                      ) -> dict[str, str]:
    """``twenty-five`` and ``twenty five`` (25) for every tens word and unit word."""
    out = {}
    for ten in kinds.get("tens", []):
        for unit in kinds.get("units", []):
            value = str(int(numbers[ten]) + int(numbers[unit]))
            out[f"{ten}-{unit}"] = out[f"{ten} {unit}"] = value
    return out


def _plurals(nouns: Mapping[str, str], irregular: Mapping[str, str]) -> dict[str, str]:
    """The plural of every noun entry (of its last word), unless that is a noun itself."""
    out = {}
    for entry, category in nouns.items():
        *first, last = entry.split()
        plural = " ".join([*first, irregular.get(last) or _plural(last)])
        if plural not in nouns:
            out[plural] = category
    return out


def _plural(word: str) -> str:
    if word.endswith(("s", "x", "z", "ch", "sh")):
        return word + "es"
    if word.endswith("y") and word[-2:-1] not in "aeiou":
        return word[:-1] + "ies"
    return word + "s"


def gerunds(verbs: Mapping[str, str]) -> dict[str, str]:
    """The -ing form of every one-word verb -> the verb ("storing" -> store), unless it is a
    verb itself."""
    return {gerund(v): v for v in verbs if " " not in v and gerund(v) not in verbs}


def gerund(verb: str) -> str:
    """``go`` -> going, ``store`` -> storing, ``tie`` -> tying, ``put`` -> putting (one short
    vowel before a final consonant doubles it), ``open`` -> opening."""
    if verb.endswith("ie"):
        return verb[:-2] + "ying"
    if verb.endswith("e") and not verb.endswith(("ee", "ye", "oe")) and len(verb) > 2:
        return verb[:-1] + "ing"
    vowels = "aeiou"
    groups = sum(1 for i, c in enumerate(verb) if c in vowels and (i == 0 or verb[i - 1]
                                                                  not in vowels))
    if groups == 1 and len(verb) >= 3 and verb[-1] not in vowels + "wxy" and \
            verb[-2] in vowels and verb[-3] not in vowels:
        return verb + verb[-1] + "ing"
    return verb + "ing"


def _normal(word: str) -> str:
    return " ".join(word.lower().split())


def _fingerprint(classes: Mapping[WordClass, Mapping[str, str]],
                 tables: Mapping[Table, Mapping[str, str]]) -> str:
    parts = [f"{c.value}:{sorted(m.items())}" for c, m in sorted(classes.items())]
    parts += [f"{t.value}:{sorted(m.items())}" for t, m in sorted(tables.items())]
    return hashlib.sha1(repr(parts).encode("utf-8")).hexdigest()
