"""The lexicon: words by class, with their canonical meanings, loaded from ``lexicon.toml``."""

from __future__ import annotations

import hashlib
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from importlib import resources
from types import MappingProxyType


class WordClass(StrEnum):
    """Open word classes; each becomes one terminal of the grammar."""

    DET = "determiners"
    PRONOUN = "pronouns"
    NOUN = "nouns"
    COLOR = "colors"
    MODIFIER = "modifiers"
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
    NAME = "names"

    @property
    def terminal(self) -> str:
        return self.name


# Word classes that become grammar terminals (pronouns are literal words in the grammar).
TERMINAL_CLASSES = tuple(c for c in WordClass if c is not WordClass.PRONOUN)


@dataclass(frozen=True)
class Lexicon:
    """Words of each class mapped to meanings, plus phrasal verbs (``pick up`` -> pick-up)."""

    classes: Mapping[WordClass, Mapping[str, str]]
    phrasal_verbs: Mapping[str, str]
    fingerprint: str = field(default="")

    @classmethod
    def load(cls) -> Lexicon:
        text = resources.files("rosie_cli.grammar").joinpath("lexicon.toml").read_text("utf-8")
        return cls.from_toml(text)

    @classmethod
    def from_toml(cls, text: str) -> Lexicon:
        data = tomllib.loads(text)
        classes = {c: MappingProxyType(dict(data.get(c.value, {}))) for c in WordClass}
        phrasal = MappingProxyType(dict(data.get("phrasal_verbs", {})))
        return cls(MappingProxyType(classes), phrasal, _fingerprint(classes, phrasal))

    def with_names(self, names: Mapping[str, str]) -> Lexicon:
        """A lexicon that also knows these proper names (word -> name handle)."""
        classes = dict(self.classes)
        merged = dict(classes[WordClass.NAME])
        merged.update({w.lower(): h for w, h in names.items()})
        classes[WordClass.NAME] = MappingProxyType(merged)
        return Lexicon(MappingProxyType(classes), self.phrasal_verbs,
                       _fingerprint(classes, self.phrasal_verbs))

    def meaning(self, word_class: WordClass, word: str) -> str:
        return self.classes[word_class][_normal(word)]

    def words(self) -> frozenset[str]:
        """Every single word that occurs in some entry (multi-word entries split)."""
        out: set[str] = set()
        for entries in self.classes.values():
            for entry in entries:
                out.update(entry.split())
        for entry in self.phrasal_verbs:
            out.update(entry.split())
        return frozenset(out)

    def terminal_regex(self, word_class: WordClass) -> str:
        """A regular expression matching any entry of the class, longest entries first."""
        entries = sorted(self.classes[word_class], key=lambda w: (-len(w), w))
        if not entries:
            return r"(?!x)x"
        alternatives = "|".join(r"\s+".join(map(re.escape, e.split())) for e in entries)
        return rf"(?:{alternatives})(?![a-z0-9'-])"


def _normal(word: str) -> str:
    return " ".join(word.lower().split())


def _fingerprint(classes: Mapping[WordClass, Mapping[str, str]], phrasal: Mapping[str, str]) -> str:
    parts = [f"{c.value}:{sorted(m.items())}" for c, m in sorted(classes.items())]
    text = repr((parts, sorted(phrasal.items())))
    return hashlib.sha1(text.encode("utf-8")).hexdigest()
