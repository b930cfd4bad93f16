"""Reference resolution by the Givenness Hierarchy (ch. 5.3.2, Table 5.3).

``it`` looks in the dialogue; ``the NP`` in the dialogue, then what is visible, then all of
working memory, then long-term memory (the rooms of the building are always in mind; an object
seen on an earlier visit to another room is remembered from that room's episode), and otherwise
denotes a new entity; ``a NP`` denotes a
new entity, anchored to an existing one if one fits. An ambiguous ``the NP`` picks one candidate
with the session's seeded generator, and says which. Resolution does not change anything: a new
entity is only described here, and created when the message is accepted.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field

from rosie_cli.errors import ReferenceError_
from rosie_cli.grammar.messages import Determiner, NounPhrase
from rosie_cli.memory.episodic import EpisodicMemory, RememberedEntity, RoomSnapshot
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.vocabulary import CONTAINS, IMAGINED, StateWord
from rosie_cli.memory.working import WorkingMemory


@dataclass(frozen=True)
class Referent:
    """What a noun phrase refers to: an entity handle (or None for a new entity) and the words
    of the description used (the default description, should it become an implicit slot)."""

    handle: str | None
    words: tuple[str, ...] = ()
    name: str | None = None
    phrase: str = ""
    note: str | None = None
    #: an entity remembered from an earlier visit: restored into working memory on commit
    remembered: tuple[RoomSnapshot, RememberedEntity] | None = None
    #: a new message holding this quoted sentence
    sentence: str | None = None
    #: only a description of what a condition asks for ("if there is a preferred drink"):
    #: never made an entity (it would make the condition true by itself)
    hypothetical: bool = False

    @property
    def is_new(self) -> bool:
        return self.handle is None


@dataclass
class Dialogue:
    """Entities mentioned in the dialogue of the current task, most recent last."""

    mentioned: list[str] = field(default_factory=list)

    def mention(self, handle: str) -> None:
        if handle in self.mentioned:
            self.mentioned.remove(handle)
        self.mentioned.append(handle)

    def clear(self) -> None:
        self.mentioned.clear()


class Resolver:
    def __init__(self, memory: WorkingMemory, dialogue: Dialogue, rng: random.Random,
                 describe: Callable[[str], str], episodic: EpisodicMemory | None = None) -> None:
        self.memory = memory
        self.dialogue = dialogue
        self.rng = rng
        self.describe = describe
        self.episodic = episodic

    def resolve(self, np: NounPhrase, other_than: str | None = None) -> Referent:
        """``other_than``: an entity the phrase cannot mean (the first description of
        "Remember the answer as the message" is not the second)."""
        state = self.memory.state()
        if np.determiner is Determiner.IT:
            return self._pronoun(np, state)
        matches = [h for h in self._matching(np, state) if h != other_than]
        if np.determiner is Determiner.A:
            return self._indefinite(np, matches, state)
        for candidates in self._tiers(matches, state):
            if candidates:
                return self._pick(np, candidates, self._words(np))
        return self._remembered(np) or Referent(None, self._words(np), np.name, np.text)

    def in_mind(self, np: NounPhrase) -> Referent:
        """Something in mind that fits the description and is more than a description
        (``there is a preferred drink``), else a hypothetical referent; nothing is created and
        no random choice is made (the dialogue first, then what is visible, then the rest)."""
        state = self.memory.state()
        fitting = [h for h in self._matching(np, state) if Fact(IMAGINED, (h,)) not in state]
        for candidates in self._tiers(fitting, state):
            if candidates:
                return Referent(candidates[0], self._words(np), phrase=np.text)
        return Referent(None, self._words(np), np.name, np.text, hypothetical=True)

    def _pronoun(self, np: NounPhrase, state: State) -> Referent:
        for handle in reversed(self.dialogue.mentioned):
            if handle in self.memory and self.memory.entity(handle).physical:
                return Referent(handle, phrase=np.text)  # words: none (a pronoun)
        raise ReferenceError_(f'I don\'t know what "{np.text or "it"}" refers to.',
                              hint="Name the object instead, e.g. \"the green mug\".")

    def _indefinite(self, np: NounPhrase, matches: list[str], state: State) -> Referent:
        visible = [h for h in matches if Fact(StateWord.VISIBLE.value, (h,)) in state]
        pool = visible or matches
        if pool:
            return Referent(self.rng.choice(pool), self._words(np), phrase=np.text)
        return self._remembered(np) or Referent(None, self._words(np), np.name, np.text)

    def _remembered(self, np: NounPhrase) -> Referent | None:
        """One seen on an earlier visit to another room (the long-term tier)."""
        if self.episodic is None or np.restriction is not None:
            return None
        found = self.episodic.remembered(self._words(np), np.name,
                                         {e.handle for e in self.memory.entities()})
        if found is None:
            return None
        return Referent(None, self._words(np), np.name, np.text, remembered=found)

    def _tiers(self, matches: list[str], state: State) -> list[list[str]]:
        dialogue = [h for h in reversed(self.dialogue.mentioned) if h in matches][:1]
        visible = [h for h in matches if Fact(StateWord.VISIBLE.value, (h,)) in state]
        return [dialogue, visible, matches]

    def _pick(self, np: NounPhrase, candidates: list[str], words: tuple[str, ...]) -> Referent:
        if len(candidates) == 1:
            return Referent(candidates[0], words, phrase=np.text)
        chosen = self.rng.choice(candidates)
        named = [self.describe(h) for h in [chosen, *(c for c in candidates if c != chosen)]]
        options = " or ".join(f"the {d}" for d in named)
        note = f'"{np.text}" could be {options}; I took the {named[0]}.'
        return Referent(chosen, words, phrase=np.text, note=note)

    def _matching(self, np: NounPhrase, state: State) -> list[str]:
        words = self._words(np)
        pools = [{f.args[0] for f in state.named(w) if len(f.args) == 1} for w in words]
        if np.head and words and not pools[-1]:  # "the milk": the thing that holds it
            pools[-1] = {f.args[0] for f in state.named(CONTAINS) if f.args[1] == np.head}
        if np.name:
            pools.append({f.args[0] for f in state.named("name") if f.args[1:] == (np.name,)})
        if not pools:
            return []
        found = set.intersection(*pools)
        if np.restriction is not None:
            target = self.resolve(np.restriction.target)
            relation = np.restriction.relation
            found = {h for h in found if target.handle is not None and
                     Fact(relation, (h, target.handle)) in state}
        return sorted(found, key=_handle_order)

    @staticmethod
    def _words(np: NounPhrase) -> tuple[str, ...]:
        head = (np.head,) if np.head else ()
        return tuple(dict.fromkeys((*np.adjectives, *head)))


def _handle_order(handle: str) -> tuple[int, str]:
    digits = handle[1:]
    return (int(digits), handle) if digits.isdigit() else (10**9, handle)
