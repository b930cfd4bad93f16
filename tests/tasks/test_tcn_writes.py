"""Copy on write for task networks (tasks/tcn_writes.py): a checkpoint shares the graphs, a
network changed after it copies its own once, and nothing writes a graph but the network's
methods marked ``writes``.

The guard (``test_only_the_network_writes_its_graph``) runs transcripts with every network's
graph frozen whenever no method of it is writing, and checks that no graph changed while
frozen: a structural write elsewhere (``tcn.graph.remove_edge``) raises there and the trace
differs; an attribute set or a stored list changed in place elsewhere changes a frozen graph.
``test_no_direct_writes_in_the_code`` reads the code for such writes, on paths no transcript
takes too.
"""

from __future__ import annotations

import ast
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import networkx as nx
import pytest

from rosie_cli.faces.script import check
from rosie_cli.memory.facts import Fact
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import TaskConceptNetwork
from rosie_cli.tasks.tcn_writes import WRITERS

from ..conftest import TRANSCRIPTS
from ..test_transcripts import run_script

ROOT = Path(__file__).resolve().parents[2] / "rosie_cli"

MOVE = ("Move the fork onto the table.", "The goal is that the fork is on the table.",
        "You are done.")
STORE_GOAL = "The only goal is that the soda is in the fridge and the fridge is closed."


def test_a_checkpoint_shares_and_a_write_copies_once() -> None:
    tcn = TaskConceptNetwork("move1", "move")
    tcn.add_goal("start", (Fact("on", ("$1", "$2")),))
    shared = tcn.shared()
    assert shared.graph is tcn.graph and nx.is_frozen(tcn.graph)
    before = shared.to_data()
    with pytest.raises(nx.NetworkXError):
        tcn.graph.remove_edge("start", "goal1")  # a write that bypasses the methods
    tcn.add_goal("goal1", (Fact("in", ("$1", "$2")),))
    copied = tcn.graph
    assert copied is not shared.graph and not nx.is_frozen(copied)
    tcn.add_next("goal2", "terminal")
    assert tcn.graph is copied  # once per checkpoint
    assert shared.to_data() == before
    assert tcn.copy().to_data() == tcn.to_data()


@pytest.fixture()
def session() -> Iterator[Session]:
    s = Session(SessionConfig())
    yield s
    s.close()


def test_restore_gives_the_old_graph_back_and_copies_only_what_changed(session: Session
                                                                      ) -> None:
    for line in MOVE:
        session.say(line)
    agent = session.agent
    for _ in range(2):  # a second checkpoint and restore work as the first
        session.say("Store the soda.")  # asks for the goal
        store = next(h for h, t in agent.tcns.items() if t.word == "store")
        graphs = {h: t.graph for h, t in agent.tcns.items()}
        before = agent.tcns[store].to_data()
        checkpoint = agent.checkpoint()
        session.say(STORE_GOAL)
        assert agent.tcns[store].to_data() != before
        assert checkpoint.tcns[store].graph is graphs[store]
        assert checkpoint.tcns[store].to_data() == before
        assert {h for h, t in agent.tcns.items() if t.graph is not graphs.get(h)} == {store}
        agent.restore(checkpoint)
        assert agent.tcns[store].to_data() == before
        assert all(agent.tcns[h].graph is g for h, g in graphs.items())
        agent.restore(checkpoint)  # again: the checkpoint is as it was
        assert agent.tcns[store].to_data() == before
    move = next(h for h, t in agent.tcns.items() if t.word == "move")
    kept = agent.tcns[move].graph
    for line in ("Store the soda.", STORE_GOAL, "Undo."):
        session.say(line)
    assert agent.tcns[move].graph is kept  # Undo shares the checkpoint's graph: no copy
    assert all(t.word != "store" for t in agent.tcns.values())  # untaught again: not kept


def _fingerprint(graph: nx.DiGraph) -> str:
    return repr((list(graph.nodes(data=True)), list(graph.edges(data=True))))


class _Freezer:
    """Every network's graph frozen whenever none of its methods is writing (each write then
    copies it), and what each frozen graph was, to check that none changed."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch) -> None:
        self.depth = 0
        self.touched: list[TaskConceptNetwork] = []
        self.frozen: list[tuple[nx.DiGraph, str]] = []
        for name in ("__init__", *WRITERS):
            monkeypatch.setattr(TaskConceptNetwork, name,
                                self._wrap(getattr(TaskConceptNetwork, name)))

    def _wrap(self, method: Callable[..., Any]) -> Callable[..., Any]:
        def wrapped(tcn: TaskConceptNetwork, *args: Any, **kwargs: Any) -> Any:
            self.depth += 1
            try:
                return method(tcn, *args, **kwargs)
            finally:
                self.depth -= 1
                self.touched.append(tcn)
                if self.depth == 0:
                    self._freeze()
        return wrapped

    def _freeze(self) -> None:
        for tcn in self.touched:
            if not nx.is_frozen(tcn.graph):
                self.frozen.append((nx.freeze(tcn.graph), _fingerprint(tcn.graph)))
        self.touched.clear()

    def changed(self) -> list[str]:
        return [_fingerprint(g) for g, seen in self.frozen if _fingerprint(g) != seen]


GUARDED = ("branches", "branch-blocks", "corrections", "goal-corrections", "squaredance",
           "store-branches", "modifiers-kitchen/for-each")


@pytest.mark.parametrize("name", GUARDED)
def test_only_the_network_writes_its_graph(name: str, monkeypatch: pytest.MonkeyPatch
                                           ) -> None:
    freezer = _Freezer(monkeypatch)
    script = TRANSCRIPTS / f"{name}.script"
    trace, _ = run_script(script)
    assert check(trace, script.with_suffix(".trace")) == []
    assert len(freezer.frozen) > 10
    assert freezer.changed() == []


#: What changes a graph or the data of its nodes and edges (networkx's and a dict's or list's).
_MUTATORS = frozenset({
    "add_node", "add_nodes_from", "remove_node", "remove_nodes_from", "add_edge",
    "add_edges_from", "add_weighted_edges_from", "remove_edge", "remove_edges_from", "clear",
    "clear_edges", "update", "pop", "popitem", "setdefault", "append", "extend", "insert",
    "remove", "sort", "reverse"})
#: networkx's functions that change the graph given them.
_NX_WRITERS = frozenset({"set_node_attributes", "set_edge_attributes", "relabel_nodes"})
#: Calls that give what a graph holds (its views, the data of a node, a value stored).
_VIEWS = frozenset({"get", "nodes", "edges", "adj", "succ", "pred", "get_edge_data"})
#: Modules whose ``.graph`` is not a task network's (or is: the network itself).
_OWN_GRAPHS = frozenset({"tasks/tcn.py", "world/navigation.py", "memory/semantic.py"})


def _in_graph(expr: ast.expr, names: set[str]) -> bool:
    """Whether ``expr`` is what a graph holds: ``x.graph``, ``x.graph.nodes[n]``,
    ``x.graph.nodes[n].get("steps")``..., or a name bound to one of those."""
    while True:
        if isinstance(expr, ast.Attribute) and expr.attr == "graph":
            return True
        if isinstance(expr, ast.Name):
            return expr.id in names
        if isinstance(expr, ast.Call) and isinstance(expr.func, ast.Attribute) \
                and expr.func.attr in _VIEWS:
            expr = expr.func.value
        elif isinstance(expr, (ast.Attribute, ast.Subscript)):
            expr = expr.value
        else:
            return False


def _writes_in(scope: ast.AST) -> set[int]:
    names: set[str] = set()
    for node in ast.walk(scope):
        if isinstance(node, ast.Assign) and _in_graph(node.value, set()):
            names |= {t.id for t in node.targets if isinstance(t, ast.Name)}
    lines = set()
    for node in ast.walk(scope):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and (
                node.func.attr in _MUTATORS and _in_graph(node.func.value, names)
                or node.func.attr in _NX_WRITERS
                and any(_in_graph(a, names) for a in node.args)):
            lines.add(node.lineno)
        if not isinstance(node, (ast.Assign, ast.Delete, ast.AugAssign)):
            continue
        targets = [node.target] if isinstance(node, ast.AugAssign) else node.targets
        if any(isinstance(t, ast.Subscript) and _in_graph(t.value, names) for t in targets):
            lines.add(node.lineno)
    return lines


def direct_writes(tree: ast.AST) -> list[int]:
    """Lines that write through ``.graph`` (or a name bound to what it holds, in the same
    function) with no method of the network: ``x.graph.remove_edge(...)``,
    ``x.graph.nodes[n][k] = v``, ``data = x.graph.nodes[n]`` then ``data.update(...)``."""
    functions = [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef,
                                                              ast.AsyncFunctionDef))]
    top = ast.Module([n for n in getattr(tree, "body", []) if n not in functions], [])
    return sorted(set().union(*(_writes_in(scope) for scope in (top, *functions))))


def test_no_direct_writes_in_the_code() -> None:
    found = {}
    for path in sorted(ROOT.rglob("*.py")):
        if str(path.relative_to(ROOT)) not in _OWN_GRAPHS:
            lines = direct_writes(ast.parse(path.read_text(encoding="utf-8")))
            if lines:
                found[str(path.relative_to(ROOT))] = lines
    assert found == {}


@pytest.mark.parametrize("code", [
    "tcn.graph.remove_edge(a, b)", "tcn.graph.nodes[n]['where'] = w",
    "self.tcn.graph.nodes[n].update(loop=1)", "data = tcn.graph.nodes[n]\ndata['x'] = 1",
    "data = tcn.graph.nodes[n]\ndata.pop('open')", "tcn.graph.nodes[n]['steps'].append(s)",
    "tcn.graph.nodes[n].get('steps').append(s)", "nx.set_node_attributes(tcn.graph, v)",
    "del tcn.graph.nodes[n]['x']", "tcn.graph.nodes[n]['count'] += 1"])
def test_the_code_check_finds_direct_writes(code: str) -> None:
    assert direct_writes(ast.parse(code))


@pytest.mark.parametrize("code", [
    "out.append(tcn.graph.nodes[n]['x'])", "data = tcn.graph.nodes[n]\nx = data.get('count')",
    "tcn.set_steps(goal, steps)", "nodes = [n for n in tcn.graph.nodes]\nnodes.sort()"])
def test_the_code_check_lets_reads_be(code: str) -> None:
    assert direct_writes(ast.parse(code)) == []
