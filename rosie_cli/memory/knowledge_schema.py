"""The schema of a knowledge file: every field checked, with its path in the message.

A knowledge file is read whole into plain JSON values and then checked here, field by field,
before anything is built from it; the first field that is wrong raises
:class:`KnowledgeFileError` naming it (``tasks[3].graph: expected a table, got a string``).
Closed vocabularies come from the code's Enums (rule kinds, agent variants, node and slot
kinds). Graph nodes may carry attributes this version does not know (they are kept as they
are); every other table is closed, since an unknown field would be dropped on the next save.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from enum import StrEnum
from typing import Any, TypeVar

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.matcher import Condition
from rosie_cli.memory.procedural import Rule, RuleKind
from rosie_cli.memory.schema import Arg, Effect, Op
from rosie_cli.memory.semantic import Edge
from rosie_cli.memory.vocabulary import SAYS
from rosie_cli.tasks.loops import LoopKind, LoopRole
from rosie_cli.tasks.tcn import START, TASK, TERMINAL, NodeKind, SlotType

T = TypeVar("T")
E = TypeVar("E", bound=StrEnum)

#: A word taught as a verb: one lowercase word, as the parser finds it (grammar/parser.py WORD)
VERB_WORD = re.compile(r"[a-z][a-z0-9'-]*")


class EdgeKind(StrEnum):
    """The kinds of edges of a Task Concept Network (tasks/tcn.py, its module docstring)."""

    ARG = "arg"
    NEXT = "next"
    SUBTASK = "subtask"


#: The node that must carry each of these kinds, and the only one that may
FIXED_NODES = {NodeKind.TASK: TASK, NodeKind.START: START, NodeKind.TERMINAL: TERMINAL}
#: Rule kinds whose action is an operator, and the one whose action is a next goal
OP_KINDS = frozenset({RuleKind.SUBTASK_PROPOSAL, RuleKind.POLICY, RuleKind.TASK_PROPOSAL,
                      RuleKind.ACTION_MODEL, RuleKind.OPPORTUNISTIC})


def describe(value: object) -> str:
    """What a JSON value is, for a person: ``a string``, ``true``, ``a table``..."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    names = {str: "a string", int: "a whole number", float: "a number", list: "a list",
             dict: "a table"}
    return names.get(type(value), type(value).__name__)


def at(where: str, key: str | int) -> str:
    """The path of a field: ``tasks[3]`` + ``graph`` -> ``tasks[3].graph``."""
    if isinstance(key, int):
        return f"{where}[{key}]"
    return f"{where}.{key}" if where else key


#: From format version 4 a message's sentence is ``says(m, "...")``; before, ``sentence(m,
#: "...")``, which clashed with the category fact of the noun "sentence".
SAYS_VERSION = 4
LEGACY_SAYS = "sentence"


class Reader:
    """Checks JSON values against what they must be; every failure names the file and the
    path of the field."""

    def __init__(self, source: str) -> None:
        self.source = source
        #: the file's format version (older ones are read as what they meant)
        self.version = 0

    def fail(self, where: str, problem: str) -> KnowledgeFileError:
        return KnowledgeFileError(f"{where}: {problem}" if where else problem,
                                  path=self.source)

    def expected(self, where: str, what: str, value: object) -> KnowledgeFileError:
        return self.fail(where, f"expected {what}, got {describe(value)}")

    def table(self, value: object, where: str, required: Iterable[str] = (),
              optional: Iterable[str] | None = ()) -> dict[str, Any]:
        """A table with these keys; ``optional=None``: any other keys too."""
        if not isinstance(value, dict):
            raise self.expected(where, "a table", value)
        for key in required:
            if key not in value:
                raise self.fail(where, f"the field {key!r} is missing")
        if optional is not None:
            known = {*required, *optional}
            unknown = sorted(str(k) for k in value if k not in known)
            if unknown:
                raise self.fail(at(where, unknown[0]), "a field this version does not know "
                                f"(it knows {', '.join(sorted(known))})")
        return value

    def list_of(self, value: object, where: str, item: Callable[[object, str], T]) -> list[T]:
        if not isinstance(value, list):
            raise self.expected(where, "a list", value)
        return [item(v, at(where, i)) for i, v in enumerate(value)]

    def string(self, value: object, where: str) -> str:
        if not isinstance(value, str):
            raise self.expected(where, "a string", value)
        return value

    def maybe_string(self, value: object, where: str) -> str | None:
        if value is not None and not isinstance(value, str):
            raise self.expected(where, "a string or null", value)
        return value

    def strings(self, value: object, where: str) -> list[str]:
        return self.list_of(value, where, self.string)

    def boolean(self, value: object, where: str) -> bool:
        if not isinstance(value, bool):
            raise self.expected(where, "true or false", value)
        return value

    def word(self, value: object, where: str) -> str:
        text = self.string(value, where)
        if not VERB_WORD.fullmatch(text):
            raise self.fail(where, f"expected one lowercase word, got {text!r}")
        return text

    def choice(self, value: object, where: str, enum: type[E]) -> E:
        names = [e.value for e in enum]
        if not isinstance(value, str) or value not in names:
            shown = repr(value) if isinstance(value, str) else describe(value)
            raise self.fail(where, f"expected one of {', '.join(names)}, got {shown}")
        return enum(value)


# ---- facts, conditions, operators, rules ------------------------------------------------
def read_fact(r: Reader, value: object, where: str) -> Fact:
    if not isinstance(value, list) or not value or not all(isinstance(v, str) for v in value):
        raise r.expected(where, "a fact (a list of strings, the name first)", value)
    if r.version < SAYS_VERSION and value[0] == LEGACY_SAYS and len(value) == 3:
        return Fact(SAYS, tuple(value[1:]))  # a message's sentence, before version 4
    return Fact(value[0], tuple(value[1:]))


def read_facts(r: Reader, value: object, where: str) -> tuple[Fact, ...]:
    return tuple(r.list_of(value, where, lambda v, w: read_fact(r, v, w)))


def read_condition(r: Reader, value: object, where: str) -> Condition:
    data = r.table(value, where, (), ("positive", "negated", "distinct"))
    negated = r.list_of(data.get("negated", []), at(where, "negated"),
                        lambda v, w: read_facts(r, v, w))
    distinct = r.list_of(data.get("distinct", []), at(where, "distinct"),
                         lambda v, w: _pair(r, v, w))
    return Condition(read_facts(r, data.get("positive", []), at(where, "positive")),
                     tuple(negated), tuple(distinct))


def _pair(r: Reader, value: object, where: str) -> tuple[str, str]:
    if not isinstance(value, list) or len(value) != 2 or \
            not all(isinstance(v, str) for v in value):
        raise r.expected(where, "a pair of variables", value)
    return (value[0], value[1])


def _triple(r: Reader, value: object, where: str, what: str) -> tuple[str, str, str]:
    if not isinstance(value, list) or len(value) != 3 or \
            not all(isinstance(v, str) for v in value):
        raise r.expected(where, what, value)
    return (value[0], value[1], value[2])


def read_op(r: Reader, value: object, where: str) -> Op | None:
    if value is None:
        return None
    data = r.table(value, where, ("task", "args"))
    args = r.list_of(data["args"], at(where, "args"), lambda v, w: _triple(
        r, v, w, "an argument (role, relation, value)"))
    return Op(r.string(data["task"], at(where, "task")),
              tuple(Arg(role, value, relation) for role, relation, value in args))


def read_effect(r: Reader, value: object, where: str) -> Effect:
    data = r.table(value, where, ("add", "delete"), ("when",))
    when = data.get("when")
    return Effect(read_facts(r, data["add"], at(where, "add")),
                  read_facts(r, data["delete"], at(where, "delete")),
                  read_condition(r, when, at(where, "when")) if when is not None else None)


RULE_OPTIONAL = ("task", "goal", "op", "desired", "next_goal", "effects")


def read_rule(r: Reader, value: object, where: str) -> Rule:
    data = r.table(value, where, ("kind", "name", "condition"), RULE_OPTIONAL)
    kind = r.choice(data["kind"], at(where, "kind"), RuleKind)
    op = read_op(r, data.get("op"), at(where, "op"))
    next_goal = r.maybe_string(data.get("next_goal"), at(where, "next_goal"))
    if kind in OP_KINDS and op is None:
        raise r.fail(at(where, "op"), f"a {kind.value} rule needs an operator")
    if kind is RuleKind.SELECT_NEXT_GOAL and next_goal is None:
        raise r.fail(at(where, "next_goal"), "a select-next-goal rule needs a next goal")
    effects = r.list_of(data.get("effects", []), at(where, "effects"),
                        lambda v, w: read_effect(r, v, w))
    return Rule(kind, r.string(data["name"], at(where, "name")),
                read_condition(r, data["condition"], at(where, "condition")),
                task=r.maybe_string(data.get("task"), at(where, "task")),
                goal=r.maybe_string(data.get("goal"), at(where, "goal")), op=op,
                desired=read_facts(r, data.get("desired", []), at(where, "desired")),
                next_goal=next_goal, effects=tuple(effects))


def read_edge(r: Reader, value: object, where: str) -> Edge:
    head, label, tail = _triple(r, value, where, "an edge (head, label, tail)")
    return Edge(head, label, tail)


def unique(r: Reader, names: list[str], where: str, field: str) -> None:
    """Each name once: ``rules[7].name: 'x' is given twice (first at rules[2])``."""
    seen: dict[str, int] = {}
    for i, name in enumerate(names):
        if name in seen:
            raise r.fail(at(at(where, i), field),
                         f"{name!r} is given twice (first at {at(where, seen[name])})")
        seen[name] = i


# ---- rules as JSON (the inverse of read_rule) -------------------------------------------
def _fact_data(f: Fact) -> list[str]:
    return [f.name, *f.args]


def condition_data(c: Condition) -> dict[str, Any]:
    return {"positive": [_fact_data(f) for f in c.positive],
            "negated": [[_fact_data(f) for f in conj] for conj in c.negated],
            "distinct": [list(p) for p in c.distinct]}


def op_data(op: Op | None) -> dict[str, Any] | None:
    if op is None:
        return None
    return {"task": op.task, "args": [[a.role, a.relation, a.value] for a in op.args]}


def rule_to_data(rule: Rule) -> dict[str, Any]:
    return {
        "kind": rule.kind.value, "name": rule.name, "task": rule.task, "goal": rule.goal,
        "condition": condition_data(rule.condition), "op": op_data(rule.op),
        "desired": [_fact_data(f) for f in rule.desired], "next_goal": rule.next_goal,
        "effects": [{"add": [_fact_data(f) for f in e.add],
                     "delete": [_fact_data(f) for f in e.delete],
                     "when": condition_data(e.when) if e.when is not None else None}
                    for e in rule.effects],
    }


# ---- Task Concept Networks (tasks/tcn.py: node-link data of a networkx DiGraph) ----------
def read_task(r: Reader, value: object, where: str) -> dict[str, Any]:
    """A task entry ``{handle, word, graph}``, its graph checked node by node."""
    data = r.table(value, where, ("handle", "word", "graph"))
    handle = r.string(data["handle"], at(where, "handle"))
    word = r.string(data["word"], at(where, "word"))
    read_graph(r, data["graph"], at(where, "graph"), handle, word)
    return data


def read_graph(r: Reader, value: object, where: str, handle: str, word: str) -> None:
    data = r.table(value, where, ("nodes", "edges"), ("directed", "multigraph", "graph"))
    if data.get("directed", True) is not True:
        raise r.expected(at(where, "directed"), "true (a task's graph is directed)",
                         data["directed"])
    if data.get("multigraph", False) is not False:
        raise r.expected(at(where, "multigraph"), "false", data["multigraph"])
    r.table(data.get("graph", {}), at(where, "graph"), (), None)
    nodes = r.list_of(data["nodes"], at(where, "nodes"), lambda v, w: read_node(r, v, w))
    unique(r, [n for n, _ in nodes], at(where, "nodes"), "id")
    kinds = dict(nodes)
    for kind in (NodeKind.TASK, NodeKind.START):
        if FIXED_NODES[kind] not in kinds:
            raise r.fail(at(where, "nodes"), f"there is no {kind.value} node "
                         f"(id {FIXED_NODES[kind]!r})")
    for i, node in enumerate(data["nodes"]):
        _check_node_refs(r, node, at(at(where, "nodes"), i), kinds, (handle, word))
    r.list_of(data["edges"], at(where, "edges"), lambda v, w: read_link(r, v, w, kinds))


def read_node(r: Reader, value: object, where: str) -> tuple[str, NodeKind]:
    data = r.table(value, where, ("id", "kind"), None)
    node = r.string(data["id"], at(where, "id"))
    kind = r.choice(data["kind"], at(where, "kind"), NodeKind)
    fixed = FIXED_NODES.get(kind)
    if fixed is not None and node != fixed:
        raise r.fail(at(where, "id"), f"the {kind.value} node's id is {fixed!r}, not {node!r}")
    if fixed is None and node in FIXED_NODES.values():
        raise r.fail(at(where, "kind"), f"the node {node!r} cannot be a {kind.value} node")
    _NODE_CHECKS[kind](r, data, where)
    return node, kind


def _task_node(r: Reader, data: dict[str, Any], where: str) -> None:
    r.table(data, where, ("handle", "word"), None)
    r.string(data["handle"], at(where, "handle"))
    r.string(data["word"], at(where, "word"))
    r.boolean(data.get("innate", False), at(where, "innate"))


def _slot_node(r: Reader, data: dict[str, Any], where: str) -> None:
    r.table(data, where, ("slot_type", "role"), None)
    r.choice(data["slot_type"], at(where, "slot_type"), SlotType)
    r.maybe_string(data["role"], at(where, "role"))
    r.strings(data.get("default", []), at(where, "default"))


def _goal_node(r: Reader, data: dict[str, Any], where: str) -> None:
    r.list_of(data.get("predicates", []), at(where, "predicates"),
              lambda v, w: _predicate(r, v, w))
    r.strings(data.get("steps", []), at(where, "steps"))
    r.maybe_string(data.get("join_of"), at(where, "join_of"))
    r.strings(data.get("where", []), at(where, "where"))
    _loop_fields(r, data, where)


def _loop_fields(r: Reader, data: dict[str, Any], where: str) -> None:
    """A loop's repeat or exit node (tasks/loops.py): its role, kind, count, conditions."""
    if "loop" not in data:
        return
    role = r.choice(data["loop"], at(where, "loop"), LoopRole)
    if role is LoopRole.EXIT:
        r.string(data.get("repeat"), at(where, "repeat"))
        return
    kind = r.choice(data.get("loop_kind"), at(where, "loop_kind"), LoopKind)
    r.string(data.get("exit"), at(where, "exit"))
    if kind is LoopKind.EACH:  # the description of the things it goes through
        r.strings(data.get("each", []), at(where, "each"))
        r.string(data.get("thing"), at(where, "thing"))
        r.maybe_string(data.get("phrase"), at(where, "phrase"))
    count = data.get("count", 1)
    if not isinstance(count, int) or isinstance(count, bool) or count < 1:
        raise r.expected(at(where, "count"), "a whole number of times, at least 1", count)
    r.strings(data.get("body", []), at(where, "body"))
    r.boolean(data.get("open", False), at(where, "open"))


def _predicate(r: Reader, value: object, where: str) -> None:
    if not isinstance(value, list) or len(value) != 2 or not isinstance(value[0], str):
        raise r.expected(where, "a predicate (a name and a list of terms)", value)
    r.strings(value[1], at(where, 1))


def _subtask_node(r: Reader, data: dict[str, Any], where: str) -> None:
    r.table(data, where, ("task", "args"), None)
    r.string(data["task"], at(where, "task"))
    r.list_of(data["args"], at(where, "args"), lambda v, w: _triple(
        r, v, w, "an argument (role, relation, value)"))
    read_facts(r, data.get("condition", []), at(where, "condition"))


def _no_fields(r: Reader, data: dict[str, Any], where: str) -> None:
    """Start and terminal nodes carry nothing but their id and kind."""


_NODE_CHECKS: dict[NodeKind, Callable[[Reader, dict[str, Any], str], None]] = {
    NodeKind.TASK: _task_node, NodeKind.SLOT: _slot_node, NodeKind.START: _no_fields,
    NodeKind.GOAL: _goal_node, NodeKind.TERMINAL: _no_fields, NodeKind.SUBTASK: _subtask_node,
}


def _check_node_refs(r: Reader, node: dict[str, Any], where: str, kinds: dict[str, NodeKind],
                     names: tuple[str, str]) -> None:
    """The task node names the task its entry names; a goal's steps are subtask nodes."""
    if node["kind"] == NodeKind.TASK.value:
        for field, expected in zip(("handle", "word"), names, strict=True):
            if node[field] != expected:
                raise r.fail(at(where, field), f"{node[field]!r} differs from the task's "
                             f"{field} {expected!r}")
    for field in ("exit", "repeat") if node["kind"] == "goal" else ():
        if field in node and kinds.get(node[field]) is not NodeKind.GOAL:
            raise r.fail(at(where, field), f"{node[field]!r} is not a goal node")
    for i, step in enumerate(node.get("steps", []) if node["kind"] == "goal" else []):
        if kinds.get(step) is not NodeKind.SUBTASK:
            raise r.fail(at(at(where, "steps"), i), f"{step!r} is not a subtask node")


def read_link(r: Reader, value: object, where: str, kinds: dict[str, NodeKind]) -> None:
    data = r.table(value, where, ("source", "target", "kind"), None)
    for end in ("source", "target"):
        node = r.string(data[end], at(where, end))
        if node not in kinds:
            raise r.fail(at(where, end), f"there is no node {node!r}")
    kind = r.choice(data["kind"], at(where, "kind"), EdgeKind)
    condition = data.get("condition")
    if kind is EdgeKind.NEXT and condition is not None:
        r.strings(condition, at(where, "condition"))
