"""The category ontology (part of semantic memory): categories, supercategories, affordances."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum
from functools import cache
from importlib import resources

from rosie_cli.errors import FileProblem


class Affordance(StrEnum):
    """What an entity of a category affords; a closed vocabulary the agent's models test."""

    GRABBABLE = "grabbable"
    SURFACE = "surface"
    RECEPTACLE = "receptacle"
    OPENABLE = "openable"
    ALWAYS_OPEN = "always-open"
    ACTIVATABLE = "activatable"
    FILLABLE = "fillable"
    DISPENSER = "dispenser"
    POURABLE = "pourable"
    PRESSABLE = "pressable"
    DRAIN = "drain"
    LOCKABLE = "lockable"


@dataclass(frozen=True)
class Category:
    word: str
    parent: str | None
    affordances: tuple[str, ...]


class Ontology:
    """Categories by word. ``lineage("fork")`` is ``("fork", "utensil", ..., "entity")``."""

    def __init__(self, categories: dict[str, Category]) -> None:
        self._categories = categories
        self._lineage: dict[str, tuple[str, ...]] = {}

    @classmethod
    def from_text(cls, text: str, source: str = "ontology") -> Ontology:
        handles: dict[str, str] = {}
        rows: list[tuple[int, str, str, list[str]]] = []
        for number, raw in enumerate(text.splitlines(), start=1):
            line = raw.split("#", 1)[0].strip()
            if not line or line.startswith("template") or line in ("{", "}"):
                continue
            parts = line.split()
            if len(parts) < 3:
                raise FileProblem("expected HANDLE WORD SUPER AFFORDANCE*", path=source,
                                  line=number)
            handle, word, parent, *affordances = parts
            handles[handle] = word
            rows.append((number, word, parent, affordances))
        categories: dict[str, Category] = {}
        for number, word, parent, affordances in rows:
            if parent != "none1" and parent not in handles:
                raise FileProblem(f"unknown supercategory {parent!r}", path=source, line=number)
            categories[word] = Category(
                word, None if parent == "none1" else handles[parent],
                tuple(_word(a) for a in affordances),
            )
        return cls(categories)

    def __contains__(self, word: object) -> bool:
        return word in self._categories

    def words(self) -> list[str]:
        return sorted(self._categories)

    def lineage(self, word: str) -> tuple[str, ...]:
        """The category and all its supercategories, most specific first."""
        cached = self._lineage.get(word)
        if cached is not None:
            return cached
        chain: list[str] = []
        current: str | None = word
        while current is not None and current in self._categories and current not in chain:
            chain.append(current)
            current = self._categories[current].parent
        result = tuple(chain) if chain else (word,)
        self._lineage[word] = result
        return result

    def affordances(self, word: str) -> tuple[str, ...]:
        """Affordances of the category and of every supercategory, in lineage order."""
        out: list[str] = []
        for category in self.lineage(word):
            info = self._categories.get(category)
            for affordance in info.affordances if info else ():
                if affordance not in out:
                    out.append(affordance)
        return tuple(out)

    def kinds(self, words: Iterable[str]) -> tuple[str, ...]:
        """What a description's known words say a thing is: each one's lineage and
        affordances, once each, in order (words it does not know are left out)."""
        out: dict[str, None] = {}
        for word in words:
            if word in self:
                out.update(dict.fromkeys((*self.lineage(word), *self.affordances(word))))
        return tuple(out)

    def is_a(self, word: str, ancestor: str) -> bool:
        return ancestor in self.lineage(word)

    def most_specific(self, words: set[str] | frozenset[str]) -> str | None:
        """The one category among ``words`` that no other one in ``words`` specialises."""
        known = [w for w in words if w in self._categories]
        best = [w for w in known if not any(o != w and self.is_a(o, w) for o in known)]
        if not best:
            return None
        return max(best, key=lambda w: (len(self.lineage(w)), w))


def _word(handle: str) -> str:
    return handle[:-1] if handle.endswith("1") else handle


@cache
def default_ontology() -> Ontology:
    text = resources.files("rosie_cli.memory").joinpath("data/ontology.txt").read_text("utf-8")
    return Ontology.from_text(text, "rosie_cli/memory/data/ontology.txt")
