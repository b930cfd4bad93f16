"""What every part of task execution shares: memories, body, events, configuration, stats."""

from __future__ import annotations

import random
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Protocol

from rosie_cli.events import EventLog, Learned
from rosie_cli.memory.discrepancy import AnchoringLevel
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.procedural import Rule, RuleStore
from rosie_cli.memory.schema import Op
from rosie_cli.memory.semantic import Building
from rosie_cli.memory.working import WorkingMemory
from rosie_cli.tasks.execution.body import Body
from rosie_cli.tasks.execution.mind import Mind
from rosie_cli.tasks.innate.base import AgentVariant
from rosie_cli.tasks.planner import Limits, Problem, Result
from rosie_cli.tasks.tcn import TaskConceptNetwork


@dataclass(frozen=True)
class AgentConfig:
    variant: AgentVariant = AgentVariant.NORMAL
    search: str = "iddfs"
    limits: Limits = field(default_factory=Limits)
    #: Decisions one instruction may take before the agent gives up (a task that never ends).
    max_decisions: int = 2000
    #: Times a loop of a goal graph may go round before the agent gives up on it (ch. 9.5).
    max_loop_rounds: int = 100
    #: How often a subtask may fail in one task before the agent stops trying it.
    max_failures: int = 2
    #: How often one primitive may be done under one goal before it counts as not working.
    max_repeats: int = 3
    #: Steps an explanation may simulate.
    max_explanation_steps: int = 12
    #: Match every proposal rule at every decision and step of an explanation, not only
    #: those of the tasks that can be chosen there (the plain full match, for comparison:
    #: the same choices, slower with every task learned).
    match_every_proposal: bool = False

    @property
    def anchoring(self) -> AnchoringLevel:
        """What it knows about anchoring (Table 5.4): A1-A3 less than every other agent."""
        return _ANCHORING.get(self.variant, AnchoringLevel.SEGMENTATION)

    @property
    def procedural_subgoals(self) -> bool:
        """Whether a subtask that cannot be explained becomes a procedural subgoal (8.4.2)."""
        return self.variant is not AgentVariant.NO_SUBGOALS


_ANCHORING = {AgentVariant.A1: AnchoringLevel.PERCEPTION, AgentVariant.A2: AnchoringLevel.ACTIONS,
              AgentVariant.A3: AnchoringLevel.PERMANENCE}


@dataclass
class SearchStats:
    searches: int = 0
    expanded: int = 0
    total_s: float = 0.0
    longest_s: float = 0.0

    def record(self, expanded: int, elapsed_s: float) -> None:
        self.searches += 1
        self.expanded += expanded
        self.total_s += elapsed_s
        self.longest_s = max(self.longest_s, elapsed_s)


@dataclass
class DecisionStats:
    """Wall time of choosing subtasks (Algorithm 1, line 14): what matching rules costs."""

    decisions: int = 0
    total_s: float = 0.0

    def record(self, elapsed_s: float) -> None:
        self.decisions += 1
        self.total_s += elapsed_s


class Voice(Protocol):
    """The agent's words for what happens while it works (the interaction layer gives them)."""

    def obstructed(self, blocker: str, target: str) -> str:
        """That something open is in the way of every place to stand beside the target."""
        ...

    def searched_too_long(self, seconds: float, states: int) -> str:
        """That a search reached the wall-clock safety limit (not its state budget)."""
        ...


@dataclass
class Runtime:
    memory: WorkingMemory
    rules: RuleStore
    tcns: dict[str, TaskConceptNetwork]
    body: Body
    events: EventLog
    label: Callable[[Op], str]
    config: AgentConfig
    rng: random.Random
    building: Building | None = None
    search_stats: SearchStats = field(default_factory=SearchStats)
    decision_stats: DecisionStats = field(default_factory=DecisionStats)
    mind: Mind | None = None
    #: the lexicon's modifier words (what makes a description specific)
    modifiers: frozenset[str] = frozenset()
    voice: Voice | None = None
    #: whether the person asked to stop (Ctrl-C); long computations check it
    interrupted: Callable[[], bool] = field(default=lambda: False)
    #: learned tasks to stop at their next decision point, asking for steps to insert there
    #: ("Interrupt check.", ch. 9.4.5), until "Continue check."
    interrupts: set[str] = field(default_factory=set)
    #: the last planning problem searched (the task's handle, the problem, what the search
    #: found), for export
    last_search: tuple[str, Problem, Result] | None = None

    def state_with(self, context: Iterable[Fact]) -> State:
        """The belief state plus a task context (indexed from the belief state's index, kept
        while the beliefs stay the same: decisions follow each other in one world)."""
        base = self.memory.state()
        extra = tuple(context)
        return base.indexed().changed(add=extra) if extra else base

    def learn(self, rule: Rule) -> Rule | None:
        """Add a learned rule (unless an equal one exists) and report it."""
        added = self.rules.add(rule)
        if added is not None:
            self.events.emit(Learned(added.kind.value, added.name))
        return added

    def entity_handles(self) -> frozenset[str]:
        return frozenset(e.handle for e in self.memory.entities())
