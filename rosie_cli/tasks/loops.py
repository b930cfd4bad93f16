"""Loops in the goal graph (ch. 9.5.1-9.5.2, 9.7; Fig. 9.7, 9.8, 9.12), as data.

"Repeat the following tasks three times." adds two goal nodes with nothing to achieve after
the current one: a repeat node R (``loop="repeat"``) and its loop exit X (``loop="exit"``),
and the edge R -> X. The steps taught next are the body, the first after R, until "Repeat."
links the last body node back to R. How the loop ends is on the edges:

- a count loop: R -> X holds ``^loop(R,N)``, "the loop counter equals N";
- an until loop: R -> X holds the until clause's predicates;
- a while loop: R -> (first body node) holds the while clause's predicates (the repeat node
  keeps them as ``body`` until that node is taught), R -> X is the default;
- a for-each loop: R -> X holds ``^loop-done(R)``; the body's goal binds "it" by
  ``^each(R,$n)``, the current one of the things that fit when the loop began. R keeps the
  description (``each``: conditions over the slot ``thing``, an implicit argument that is
  never anchored to a new entity; ``phrase``: the instructor's words); the things that fit it
  are fixed in ``TaskSegment.loop_items`` when the task comes to R from outside the loop,
  in the order of their handles, each taken once.

The counter is kept per task instance (``TaskSegment.loops``), per repeat node, incremented
each time the task goes from R into the body and dropped when it leaves by X; rules see it as
the context fact ``^loop(R,n)``. A repeat node still being taught is ``open``: the agent asks
for its body instead of choosing an edge.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from enum import StrEnum
from typing import TYPE_CHECKING

from rosie_cli.memory.facts import Fact, parse_fact
from rosie_cli.memory.schema import Op

if TYPE_CHECKING:
    from rosie_cli.tasks.tcn import TaskConceptNetwork

#: The context fact of a loop counter: ``^loop(goal3,2)``.
COUNTER = "^loop"
#: The context fact of a for-each loop's current thing: ``^each(goal3,e7)``.
CURRENT = "^each"
#: The context fact of a for-each loop that has been through all its things.
FINISHED = "^loop-done"


class LoopRole(StrEnum):
    """What a goal node is to a loop (its ``loop`` attribute)."""

    REPEAT = "repeat"
    EXIT = "exit"


class LoopKind(StrEnum):
    COUNT = "count"
    UNTIL = "until"
    WHILE = "while"
    EACH = "each"


def role(tcn: TaskConceptNetwork, node: str) -> LoopRole | None:
    value = tcn.graph.nodes[node].get("loop") if node in tcn.graph else None
    return LoopRole(value) if value else None


def kind(tcn: TaskConceptNetwork, repeat: str) -> LoopKind:
    return LoopKind(tcn.graph.nodes[repeat]["loop_kind"])


def exit_of(tcn: TaskConceptNetwork, repeat: str) -> str:
    return str(tcn.graph.nodes[repeat]["exit"])


def is_open(tcn: TaskConceptNetwork, node: str) -> bool:
    """A repeat node whose loop is still being taught (no "Repeat." yet)."""
    return role(tcn, node) is LoopRole.REPEAT and bool(tcn.graph.nodes[node].get("open"))


def open_loops(tcn: TaskConceptNetwork) -> list[str]:
    """The repeat nodes still being taught, innermost (the last begun) last."""
    nodes = [n for n in tcn.graph.nodes if is_open(tcn, n)]
    return sorted(nodes, key=lambda n: int(tcn.graph.nodes[n].get("begun", 0)))


def add_loop(tcn: TaskConceptNetwork, after: str, loop: LoopKind, count: int = 0,
             conditions: Iterable[str] = (), thing: str = "", phrase: str = ""
             ) -> tuple[str, str]:
    """A repeat node after ``after`` and its exit; returns both. ``conditions``: the until or
    while predicates (strings over slots, ``not ...`` for what must not hold), or the
    description of the things a for-each loop goes through (over its slot ``thing``; in
    words, ``phrase``)."""
    terms = list(conditions)
    repeat = tcn.add_goal(after)
    if loop is LoopKind.COUNT:
        leave: list[str] | None = [f"{COUNTER}({repeat},{count})"]
    elif loop is LoopKind.UNTIL:
        leave = terms
    elif loop is LoopKind.EACH:
        leave = [f"{FINISHED}({repeat})"]
    else:
        leave = None
    exit_ = tcn.add_goal(repeat, condition=leave)
    data: dict[str, object] = dict(loop=LoopRole.REPEAT.value, loop_kind=loop.value,
                                   exit=exit_, open=True, begun=len(open_loops(tcn)))
    if loop is LoopKind.COUNT:
        data["count"] = count
    if loop is LoopKind.WHILE:
        data["body"] = terms  # the condition of the edge into the first body node
    if loop is LoopKind.EACH:
        data.update(each=terms, thing=thing, phrase=phrase)
    tcn.set_node(repeat, **data)
    tcn.set_node(exit_, loop=LoopRole.EXIT.value, repeat=repeat)
    return repeat, exit_


def body_condition(tcn: TaskConceptNetwork, after: str, node: str) -> list[str] | None:
    """The condition of a new edge ``after -> node``: from a while loop's repeat node into its
    first body node, the while predicates (None otherwise)."""
    if role(tcn, after) is not LoopRole.REPEAT or node == exit_of(tcn, after):
        return None
    body = tcn.graph.nodes[after].get("body")
    return list(body) if body else None


def body(tcn: TaskConceptNetwork, repeat: str) -> list[str]:
    """The body of a loop: the nodes from R's first successor that is not its exit back to
    R, following the edges into the loop."""
    exit_ = exit_of(tcn, repeat)
    out: list[str] = []
    frontier = [t for t, _ in tcn.successors(repeat) if t != exit_]
    while frontier:
        node = frontier.pop(0)
        if node == repeat or node in out:
            continue
        out.append(node)
        frontier += [t for t, _ in tcn.successors(node)]
    return out


def description(tcn: TaskConceptNetwork, repeat: str) -> tuple[str, list[Fact]]:
    """A for-each loop's thing (its slot) and what it must be: ``$3``, ``plate($3)``,
    ``on($3,$1)``."""
    data = tcn.graph.nodes[repeat]
    return str(data["thing"]), [parse_fact(t) for t in data.get("each", [])]


def things(tcn: TaskConceptNetwork) -> frozenset[str]:
    """The slots for-each loops go through (never anchored to a new entity)."""
    return frozenset(str(d["thing"]) for _, d in tcn.graph.nodes(data=True) if d.get("thing"))


def innermost_each(tcn: TaskConceptNetwork) -> str | None:
    """The innermost for-each loop still being taught: its steps' "it" is its thing."""
    open_ = [n for n in open_loops(tcn) if kind(tcn, n) is LoopKind.EACH]
    return open_[-1] if open_ else None


def current(repeat: str, thing: str) -> str:
    """The where-constraint of a body step about the loop's current thing."""
    return f"{CURRENT}({repeat},{thing})"


def add_step(tcn: TaskConceptNetwork, after: str, template: Op, where: Iterable[str] = ()
             ) -> tuple[str, str]:
    """A procedural goal after ``after`` doing ``template`` (over slots); ``where``: which
    things it is about when chosen (``^each(goal2,$3)``). Returns (goal, subtask)."""
    node = tcn.add_goal(after)
    constraint = tuple(where)
    if constraint:
        tcn.set_where(node, constraint)
    subtask = tcn.add_subtask(node, template)
    tcn.add_steps(node, (subtask,))
    return node, subtask


def starts(tcn: TaskConceptNetwork, loops: dict[str, int], target: str) -> bool:
    """Whether going to ``target`` begins a for-each loop (from outside it: no round yet)."""
    return role(tcn, target) is LoopRole.REPEAT and kind(tcn, target) is LoopKind.EACH \
        and target not in loops


def close(tcn: TaskConceptNetwork, last: str, repeat: str) -> None:
    """"Repeat.": the last body node leads back to the repeat node."""
    tcn.add_next(last, repeat)
    tcn.drop_node_data(repeat, "open", "begun")


def context(loops: dict[str, int], items: dict[str, list[str]]) -> Iterator[Fact]:
    """The context facts of a task instance's loops: counters, current things, the end."""
    for repeat, count in sorted(loops.items()):
        yield Fact(COUNTER, (repeat, str(count)))
    for repeat, things in sorted(items.items()):
        if 0 < loops.get(repeat, 0) <= len(things):
            yield Fact(CURRENT, (repeat, things[loops[repeat] - 1]))
        if loops.get(repeat, 0) >= len(things):
            yield Fact(FINISHED, (repeat,))


def entered(tcn: TaskConceptNetwork, loops: dict[str, int], items: dict[str, list[str]],
            source: str, target: str) -> int:
    """The task goes from ``source`` to ``target``: from a repeat node into its body, one
    more round (returned); out by its exit, the loop is over (its counter goes)."""
    if role(tcn, source) is not LoopRole.REPEAT:
        return 0
    if target == exit_of(tcn, source):
        loops.pop(source, None)
        items.pop(source, None)
        return 0
    loops[source] = loops.get(source, 0) + 1
    return loops[source]


def loop_limit(looping: list[str], looped: str | None, max_decisions: int,
               max_rounds: int) -> str | None:
    """Why the agent gave up, when a loop did not exit: task ``looped``'s loop went round
    ``max_rounds`` (max_loop_rounds) times, or the instruction took ``max_decisions`` steps
    while the tasks ``looping`` were going round theirs."""
    if looped is not None:
        return f"the loop of {_word(looped)} did not exit after {max_rounds} rounds " \
               "(max_loop_rounds)"
    if not looping:
        return None
    return f"the loop of {_word(looping[-1])} did not exit within {max_decisions} steps " \
           "(max_decisions)"


def _word(task: str) -> str:
    return task.rstrip("0123456789")
