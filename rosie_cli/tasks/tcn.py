"""Task Concept Networks (ch. 6.3, Appendix A.3): one networkx graph per task.

Nodes (local ids) and their ``kind``:
- ``task``: the task itself (``handle`` ``move1``, ``word`` ``move``);
- ``$1``, ``$2``...: argument *slots*, the shared identity of an argument across the command,
  its goals and its subtasks (``slot_type`` object or relation; ``role`` arg1 / arg2 / None for
  an implicit argument, which keeps a ``default`` description such as ``("garbage",)``);
- ``start``, ``goal1``..., ``terminal``: the goal graph. A goal holds either ``predicates``
  (templates ``(name, args)`` whose terms are slots ``$n`` or constants) or ``steps``
  (subtask nodes to execute: a procedural goal);
  A goal with neither may be a loop's repeat or exit node (``loop``, tasks/loops.py); a
  goal's ``where`` (condition strings) says more about which things its steps are about
  ("a plate from the table": ``on($3,$2)``);
- ``subtask1``...: subtask descriptions (``task`` handle, ``args`` templates).
Edges: ``arg`` (task -> slot), ``next`` (goal -> goal, optional ``condition``), ``subtask``
(task or goal -> subtask). Handles shown to people follow Rosie: ``move1goal1``.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import networkx as nx

from rosie_cli.memory.facts import Fact, parse_fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.tasks import loops
from rosie_cli.tasks.tcn_kinds import (
    ANY,
    JOIN_OF,
    NEGATED,
    START,
    TASK,
    TERMINAL,
    GoalMode,
    NodeKind,
    Slot,
    SlotType,
    is_slot,
)
from rosie_cli.tasks.tcn_writes import share, writes

__all__ = ["ANY", "JOIN_OF", "NEGATED", "START", "TASK", "TERMINAL", "GoalMode", "NodeKind",
           "Slot", "SlotType", "TaskConceptNetwork", "is_slot"]

class TaskConceptNetwork:
    """One task's network: its graph is read freely, changed only by methods marked
    :func:`writes` (copy on write: a checkpoint shares it, frozen, until it changes)."""

    def __init__(self, handle: str, word: str, innate: bool = False,
                 graph: nx.DiGraph | None = None) -> None:
        self.handle = handle
        self.word = word
        if graph is None:
            graph = nx.DiGraph()
            graph.add_node(TASK, kind=NodeKind.TASK.value, handle=handle, word=word,
                           innate=innate)
            graph.add_node(START, kind=NodeKind.START.value)
        self.graph = graph

    @property
    def innate(self) -> bool:
        return bool(self.graph.nodes[TASK].get("innate", False))

    # ---- slots --------------------------------------------------------------------------
    @writes
    def add_slot(self, slot_type: SlotType, role: str | None,
                 default: tuple[str, ...] = ()) -> Slot:
        number = 1 + sum(1 for _ in self.slots())
        slot = Slot(f"${number}", slot_type, role, default)
        self.graph.add_node(slot.id, kind=NodeKind.SLOT.value, slot_type=slot_type.value,
                            role=role, default=list(default))
        self.graph.add_edge(TASK, slot.id, kind="arg")
        return slot

    def slots(self) -> Iterator[Slot]:
        for node, data in sorted(self.graph.nodes(data=True), key=lambda n: _node_key(n[0])):
            if data["kind"] == NodeKind.SLOT.value:
                yield Slot(node, SlotType(data["slot_type"]), data["role"],
                           tuple(data.get("default", ())))

    def slot(self, slot_id: str) -> Slot:
        return next(s for s in self.slots() if s.id == slot_id)

    def role_slots(self) -> dict[tuple[str, str], str]:
        """Slot of each (role, part): ``("arg2", "relation") -> "$2"``."""
        out = {}
        for s in self.slots():
            if s.role is not None:
                part = "relation" if s.slot_type is SlotType.RELATION else "value"
                out[(s.role, part)] = s.id
        return out

    def signature(self) -> tuple[str, ...]:
        return tuple(sorted({s.role for s in self.slots() if s.role}))

    def optional_roles(self) -> frozenset[str]:
        """Roles no goal or subtask uses (only where to look: "fetch a radio from the sentry
        post"), so a command may leave them out; none before the task has a goal."""
        goals = list(self.nodes_of(NodeKind.GOAL))
        if not goals:
            return frozenset()
        used: set[str] = set()
        for goal in goals:
            used.update(t for p in self.predicates(goal) for t in (p.name, *p.args))
        for _, _, data in self.graph.edges(data=True):
            if data.get("kind") == "next":
                used.update(_condition_terms(data.get("condition")))
        for node, template in self.subtasks():
            used.update(t for a in template.args for t in (a.value, a.relation))
            used.update(t for f in self.subtask_condition(node) for t in f.args)
        roles = {s.role: s.id for s in self.slots() if s.role is not None}
        needed = {s.role for s in self.slots() if s.role is not None and s.id in used}
        return frozenset(roles) - needed

    def bind(self, op: Op) -> dict[str, str]:
        """Slot -> value for the explicit arguments of a task operator."""
        slots = self.role_slots()
        out: dict[str, str] = {}
        for arg in op.args:
            if (arg.role, "value") in slots:
                out[slots[(arg.role, "value")]] = arg.value
            if arg.relation and (arg.role, "relation") in slots:
                out[slots[(arg.role, "relation")]] = arg.relation
        return out

    # ---- goal graph ---------------------------------------------------------------------
    @writes
    def add_goal(self, after: str, predicates: tuple[Fact, ...] = (),
                 steps: tuple[str, ...] = (), condition: Any = None,
                 mode: GoalMode = GoalMode.ACHIEVE, composite: bool = False) -> str:
        """A goal node after ``after``: predicates to hold (as ``mode`` says), or subtasks to
        do (``steps``: a procedural node; ``composite``: a to-do list, done in any order,
        8.2.1)."""
        number = self._next_number(NodeKind.GOAL)
        node = f"goal{number}"
        self.graph.add_node(node, kind=NodeKind.GOAL.value,
                            predicates=[[p.name, list(p.args)] for p in predicates],
                            steps=list(steps))
        if mode is not GoalMode.ACHIEVE:
            self.graph.nodes[node]["mode"] = mode.value
        if composite:
            self.graph.nodes[node]["composite"] = True
        self.add_next(after, node, condition)
        return node

    @writes
    def insert_before(self, goal: str, steps: tuple[str, ...]) -> tuple[str, list[str]]:
        """A procedural goal doing ``steps`` just before ``goal`` (ch. 8.4.2): every way into
        ``goal`` leads to it now, and it leads to ``goal``. Returns it and the nodes whose way
        into ``goal`` changed."""
        before = [(u, d) for u, _, d in self.graph.in_edges(goal, data=True)
                  if d.get("kind") == "next"]
        number = self._next_number(NodeKind.GOAL)
        node = f"goal{number}"
        self.graph.add_node(node, kind=NodeKind.GOAL.value, predicates=[], steps=list(steps))
        for source, data in before:
            self.graph.remove_edge(source, goal)
            self.graph.add_edge(source, node, **data)
        self.graph.add_edge(node, goal, kind="next", condition=None)
        return node, [source for source, _ in before]

    @writes
    def insert_after(self, node: str, new: str) -> list[str]:
        """Put goal ``new`` (already reached by a ``next`` edge from ``node``) between
        ``node`` and what followed it (ch. 9.4.5): the edges that left ``node`` leave ``new``
        now. When the edge into ``new`` has a condition, ``new`` is a branch that rejoins:
        where the condition does not hold the task goes on as before. When what followed was
        itself a choice (conditioned edges), the branch rejoins at a join node that makes
        that choice after it, so that the inserted step comes first and the choice still
        follows. Returns the nodes that ``node`` no longer leads to."""
        after = [(v, d) for _, v, d in self.graph.out_edges(node, data=True)
                 if d.get("kind") == "next" and v != new]
        branch = self.conditioned(node, new)
        if branch and any(d.get("condition") for _, d in after):
            join = self.add_goal(node)
            self.set_join(join, node)
            self.add_next(new, join)
            branch, new = False, join  # what followed follows the join now
        for target, data in after:
            if not branch:
                self.graph.remove_edge(node, target)
            if not self.graph.has_edge(new, target):
                self.graph.add_edge(new, target, **data)
        return [] if branch else [target for target, _ in after]

    def _next_number(self, kind: NodeKind) -> int:
        """The number of the next node of a kind: one past the highest (a node may have
        been removed, so not their count)."""
        return 1 + max((_node_key(n)[2] for n in self.nodes_of(kind)), default=0)

    @writes
    def remove_goal(self, goal: str) -> None:
        """Take a goal node out of the graph (a correction, "Do not close the fridge."): what
        led to it leads to what followed it, with the same conditions; its subtasks that no
        other goal has go too. A decision point (several ways on) is not removed."""
        after = self.successors(goal)
        if len(after) != 1:
            raise ValueError(f"{goal} is a decision point")
        target = after[0][0]
        for source, _, data in list(self.graph.in_edges(goal, data=True)):
            if data.get("kind") == "next" and not self.graph.has_edge(source, target):
                self.graph.add_edge(source, target, **data)
        owned = [v for _, v, d in self.graph.out_edges(goal, data=True)
                 if d.get("kind") == "subtask"]
        self.graph.remove_node(goal)
        for node in owned:
            if not any(d.get("kind") == "subtask" for _, _, d in
                       self.graph.in_edges(node, data=True)):
                self.graph.remove_node(node)

    @writes
    def set_predicates(self, goal: str, predicates: tuple[Fact, ...],
                       mode: GoalMode = GoalMode.ACHIEVE) -> None:
        """What a goal node asks, replaced (a correction of the goal)."""
        data = self.graph.nodes[goal]
        data["predicates"] = [[p.name, list(p.args)] for p in predicates]
        data.pop("mode", None)
        if mode is not GoalMode.ACHIEVE:
            data["mode"] = mode.value

    def mode(self, goal: str) -> GoalMode:
        return GoalMode(self.graph.nodes[goal].get("mode", GoalMode.ACHIEVE.value))

    def composite(self, goal: str) -> bool:
        """A to-do list ("Complete the following tasks."): its steps in any order."""
        return bool(self.graph.nodes[goal].get("composite", False))

    @writes
    def add_next(self, after: str, node: str, condition: Any = None) -> None:
        if node == TERMINAL and TERMINAL not in self.graph:
            self.graph.add_node(TERMINAL, kind=NodeKind.TERMINAL.value)
        if condition is None and self.graph.nodes[after].get("body"):  # a while loop's
            condition = loops.body_condition(self, after, node)  # way into its body
        self.graph.add_edge(after, node, kind="next", condition=condition)

    @writes
    def add_steps(self, goal: str, steps: tuple[str, ...]) -> None:
        data = self.graph.nodes[goal]
        data["steps"] = [*data.get("steps", []), *steps]

    @writes
    def set_steps(self, goal: str, steps: tuple[str, ...]) -> None:
        self.graph.nodes[goal]["steps"] = list(steps)

    @writes
    def set_where(self, goal: str, where: tuple[str, ...]) -> None:
        self.graph.nodes[goal]["where"] = list(where)

    @writes
    def set_join(self, node: str, decision: str) -> None:
        self.graph.nodes[node][JOIN_OF] = decision

    @writes
    def set_node(self, node: str, **values: Any) -> None:
        """Attributes set (a value stored is replaced, never changed in place: a checkpoint's
        graph may share it)."""
        self.graph.nodes[node].update(values)

    @writes
    def drop_node_data(self, node: str, *names: str) -> None:
        for name in names:
            self.graph.nodes[node].pop(name, None)

    @writes
    def remove_next(self, source: str, target: str) -> None:
        self.graph.remove_edge(source, target)

    def predicates(self, goal: str) -> tuple[Fact, ...]:
        data = self.graph.nodes[goal]
        return tuple(Fact(n, tuple(a)) for n, a in data.get("predicates", []))

    def where(self, goal: str) -> tuple[Fact, ...]:
        """What more its steps' things must be when the goal is chosen ("from the table")."""
        return tuple(parse_fact(w) for w in self.graph.nodes[goal].get("where", []))

    def steps(self, goal: str) -> tuple[str, ...]:
        return tuple(self.graph.nodes[goal].get("steps", []))

    def successors(self, node: str) -> list[tuple[str, Any]]:
        edges = [(v, d.get("condition")) for _, v, d in self.graph.out_edges(node, data=True)
                 if d.get("kind") == "next"]
        return sorted(edges, key=lambda e: _node_key(e[0]))

    def conditioned(self, source: str, target: str) -> bool:
        """Whether the ``next`` edge from ``source`` to ``target`` has a condition."""
        data = self.graph.get_edge_data(source, target) or {}
        return bool(data.get("condition"))

    def kind(self, node: str) -> NodeKind:
        return NodeKind(self.graph.nodes[node]["kind"])

    def nodes_of(self, kind: NodeKind) -> Iterator[str]:
        for node in sorted(self.graph.nodes, key=_node_key):
            if self.graph.nodes[node]["kind"] == kind.value:
                yield node

    def has_goal(self) -> bool:
        """Whether any goal node was taught (unsorted: cheaper than :meth:`nodes_of`)."""
        return any(d["kind"] == NodeKind.GOAL.value for _, d in self.graph.nodes(data=True))

    def goal_handle(self, node: str) -> str:
        return f"{self.handle}{node}"

    # ---- subtasks -----------------------------------------------------------------------
    @writes
    def add_subtask(self, owner: str, template: Op, condition: tuple[Fact, ...] = ()) -> str:
        """A subtask description under ``owner`` (``task`` or a goal); args use slot ids.
        ``condition``: when to do it ("If the answer is yes, then ..."), over slot ids; a fact
        named ``not <name>`` must not hold."""
        for node in self.nodes_of(NodeKind.SUBTASK):
            if self.subtask(node) == template and self.subtask_condition(node) == condition:
                if not self.graph.has_edge(owner, node):
                    self.graph.add_edge(owner, node, kind="subtask")
                return node
        number = self._next_number(NodeKind.SUBTASK)
        node = f"subtask{number}"
        self.graph.add_node(node, kind=NodeKind.SUBTASK.value, task=template.task,
                            args=[[a.role, a.relation, a.value] for a in template.args])
        if condition:
            self.graph.nodes[node]["condition"] = [[f.name, *f.args] for f in condition]
        self.graph.add_edge(owner, node, kind="subtask")
        return node

    def subtask_condition(self, node: str) -> tuple[Fact, ...]:
        data = self.graph.nodes[node].get("condition", [])
        return tuple(Fact(str(c[0]), tuple(str(a) for a in c[1:])) for c in data)

    def subtask(self, node: str) -> Op:
        data = self.graph.nodes[node]
        return Op(data["task"], tuple(Arg(r, v, rel) for r, rel, v in data["args"]))

    def subtasks(self) -> list[tuple[str, Op]]:
        return [(n, self.subtask(n)) for n in self.nodes_of(NodeKind.SUBTASK)]

    # ---- whole-graph views --------------------------------------------------------------
    def copy(self) -> TaskConceptNetwork:
        return TaskConceptNetwork(self.handle, self.word, graph=self.graph.copy())

    def shared(self) -> TaskConceptNetwork:
        """This network as it is now, for a checkpoint, in O(1): the same graph, frozen (once),
        so that the first write to it through either network copies it first."""
        return TaskConceptNetwork(self.handle, self.word, graph=share(self.graph))

    def to_data(self) -> dict[str, Any]:
        data: dict[str, Any] = nx.node_link_data(self.graph, edges="edges")
        data["nodes"] = sorted(data["nodes"], key=lambda n: _node_key(n["id"]))
        data["edges"] = sorted(data["edges"], key=lambda e: (_node_key(e["source"]),
                                                             _node_key(e["target"])))
        return {"handle": self.handle, "word": self.word, "graph": data}

    @classmethod
    def from_data(cls, data: dict[str, Any]) -> TaskConceptNetwork:
        graph = nx.node_link_graph(data["graph"], directed=True, edges="edges")
        return cls(data["handle"], data["word"], graph=graph)


def _node_key(node: str) -> tuple[int, str, int]:
    order = {TASK: 0, START: 2, TERMINAL: 4}
    if node in order:
        return (order[node], node, 0)
    stem = node.rstrip("0123456789")
    number = int(node[len(stem):] or 0)
    rank = {"$": 1, "goal": 3, "subtask": 5}.get(stem, 6)
    return (rank, stem, number)


def _condition_terms(condition: Any) -> set[str]:
    """The terms of a goal edge's condition (strings like ``person($2)``, or ``not ...``)."""
    terms: set[str] = set()
    for part in condition or ():
        if not isinstance(part, str):
            continue
        for text in part.removeprefix("not ").split(" and "):
            f = parse_fact(text.strip())
            terms.update((f.name, *f.args))
    return terms
