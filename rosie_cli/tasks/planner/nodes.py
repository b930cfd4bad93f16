"""What a search finds of each state it reaches (one record of it, :class:`Node`), and how
a step of each op is predicted (:class:`Kind`): the data of ``tasks/planner/expansion.py``."""

from __future__ import annotations

from collections.abc import Hashable
from enum import Enum

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.planner.dependencies import Changed

#: What a step adds and deletes (None: no model applies)
Change = tuple[frozenset[Fact], frozenset[Fact]] | None
#: The key of the start (how its facts differ from its own)
NONE: frozenset[Fact] = frozenset()


class Kind(Enum):
    """How a step of an op is predicted."""

    #: not at all: the op failed too often, or its steps change nothing that matters
    SKIPPED = "skipped"
    #: by its models, ground for the search
    GROUND = "ground"
    #: by its until clause (``space.predict``)
    CLAUSE = "clause"


class Node:
    """What a search found of one state (each part once it is asked for)."""

    __slots__ = ("state", "origin", "delta", "key", "alike", "ops", "applicable", "changes",
                 "changed", "preferred", "covered")

    def __init__(self, state: State) -> None:
        self.state = state
        #: the state's record it was first reached from, and the facts gone from that one's
        #: and new in it
        self.origin: Node | None = None
        self.delta: tuple[frozenset[Fact], frozenset[Fact]] = (NONE, NONE)
        self.key: Hashable | None = None
        self.alike: Hashable | None = None
        self.ops: list[Op] | None = None
        #: the ground proposal instances that apply in it
        self.applicable: frozenset[int] | None = None
        #: what each op proposed in it changes
        self.changes: dict[Op, Change] = {}
        self.changed: Changed | None = None
        self.preferred: dict[Op, bool] = {}
        #: whether the ground proposals (and policies) are exact in it
        self.covered: bool | None = None


__all__ = ["NONE", "Change", "Kind", "Node"]
