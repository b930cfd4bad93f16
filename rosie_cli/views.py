"""Read-only views of the agent's state for the faces: beliefs, tasks, the task stack, counts."""

from __future__ import annotations

from dataclasses import dataclass

from rosie_cli.agent import Agent
from rosie_cli.interaction.discourse import Purpose
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.memory.vocabulary import SpatialRelation
from rosie_cli.tasks.tcn import NodeKind, TaskConceptNetwork


@dataclass(frozen=True)
class BeliefRow:
    handle: str
    description: str
    anchor: str
    properties: tuple[str, ...]
    relations: tuple[str, ...]


@dataclass(frozen=True)
class TaskRow:
    handle: str
    word: str
    innate: bool
    goals: int
    subtasks: int
    rules: int


@dataclass(frozen=True)
class StackRow:
    depth: int
    label: str
    goal: str
    desired: tuple[str, ...]
    plan: tuple[str, ...]


def beliefs(agent: Agent) -> list[BeliefRow]:
    rows = []
    spatial = {r.value for r in SpatialRelation}
    for entity in agent.memory.entities():
        handle = entity.handle
        props = tuple(sorted(agent.memory.properties(handle)))
        relations = tuple(
            f"{f.name}({agent.describer.entity(f.args[1])})"
            for f in agent.memory.relations_of(handle)
            if f.name in spatial and f.args[0] == handle)
        rows.append(BeliefRow(handle, agent.describer.entity(handle), entity.anchor or "",
                              props, relations))
    return rows


def tasks(agent: Agent) -> list[TaskRow]:
    counts: dict[str, int] = {}
    for rule in agent.rules.learned():
        owner = rule.task or (rule.op.task if rule.op else "")
        counts[owner] = counts.get(owner, 0) + 1
    rows = []
    for handle in sorted(agent.tcns):
        tcn = agent.tcns[handle]
        rows.append(TaskRow(handle, tcn.word, tcn.innate,
                            sum(1 for _ in tcn.nodes_of(NodeKind.GOAL)),
                            sum(1 for _ in tcn.nodes_of(NodeKind.SUBTASK)),
                            counts.get(handle, 0)))
    return rows


def find_tcn(agent: Agent, name: str) -> TaskConceptNetwork | None:
    """A TCN by handle (``move1``) or word (``move``)."""
    key = name.strip().lower()
    if key in agent.tcns:
        return agent.tcns[key]
    return next((t for t in agent.tcns.values() if t.word == key), None)


def stack(agent: Agent) -> list[StackRow]:
    rows = []
    for segment in agent.executor.stack:
        rows.append(StackRow(segment.depth, agent.describer.op(segment.op), segment.goal_handle,
                             tuple(str(d) for d in segment.desired),
                             tuple(agent.describer.op(o) for o in segment.plan)))
    return rows


def answer_from(agent: Agent) -> str | None:
    """Whose answer the agent waits for when its ask task asked someone ("Bob"); None when it
    waits on the instructor, or on nothing."""
    waiting = agent.discourse.waiting
    if waiting is None or waiting.purpose is not Purpose.GET_ANSWER or waiting.task is None:
        return None
    person = waiting.task.arg("arg2")
    name = agent.memory.name_of(person.value) if person is not None and \
        person.value in agent.memory else None
    return name.capitalize() if name else None


@dataclass(frozen=True)
class EdgeRow:
    head: str
    label: str
    tail: str
    learned: bool


def edges(agent: Agent) -> list[EdgeRow]:
    """Semantic memory: what was remembered permanently, then what came with the map."""
    def node(key: str) -> str:
        return key.partition(":")[2] or key
    return [EdgeRow(node(e.head), e.label, node(e.tail), learned)
            for learned, found in ((True, agent.edges.all()), (False, agent.edges.given()))
            for e in found]


def learned_counts(agent: Agent) -> dict[str, int]:
    """Counts of learned knowledge by kind: tasks, goals, and rules of each kind."""
    learned_tasks = [t for t in agent.tcns.values() if not t.innate]
    out = {"tasks": len(learned_tasks),
           "goals": sum(sum(1 for _ in t.nodes_of(NodeKind.GOAL)) for t in learned_tasks)}
    for kind in RuleKind:
        out[f"rules.{kind.value}"] = 0
    for rule in agent.rules.learned():
        out[f"rules.{rule.kind.value}"] += 1
    out["rules"] = len(agent.rules.learned())
    return out


@dataclass(frozen=True)
class KnownWords:
    """What the agent believes and knows, by what a person would call it: for completion and
    for example sentences that fit the world (never the simulator's truth)."""

    #: descriptions of the believed objects ("gray fork"), by what they afford
    grabbable: tuple[str, ...]
    surfaces: tuple[str, ...]
    receptacles: tuple[str, ...]
    openable: tuple[str, ...]
    #: the names of the people the agent believes in, and of the rooms of its map
    people: tuple[str, ...]
    rooms: tuple[str, ...]

    def things(self) -> tuple[str, ...]:
        """Every believed object's description, each once."""
        return tuple(dict.fromkeys(self.grabbable + self.surfaces + self.receptacles
                                   + self.openable))


def known_words(agent: Agent) -> KnownWords:
    by: dict[str, list[str]] = {k: [] for k in ("grabbable", "surface", "receptacle",
                                                "openable", "person")}
    for entity in agent.memory.entities():
        if entity.handle == "robot":
            continue
        properties = agent.memory.properties(entity.handle)
        for kind, found in by.items():
            if kind in properties:
                found.append(agent.describer.entity(entity.handle))
    rooms = sorted({p.name for p in agent.building.places.values() if p.name}) \
        if agent.building is not None else []
    once = {kind: tuple(dict.fromkeys(found)) for kind, found in by.items()}
    return KnownWords(grabbable=once["grabbable"], surfaces=once["surface"],
                      receptacles=once["receptacle"], openable=once["openable"],
                      people=once["person"], rooms=tuple(rooms))
