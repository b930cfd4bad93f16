"""``:graph TASK``: a task's goal graph drawn as a text diagram (ch. 8, after Figs. 8.1-8.9).

Boxes are the nodes (start and terminal with a double border, a goal with what it asks, in the
words of :mod:`rosie_cli.faces.dump`), arrows the ``next`` edges with their conditions. A node
with several successors forks: side by side when the branches fit, else one under another on a
rail. The branches meet again at the node every path from the fork goes through (its immediate
post-dominator), drawn once below them. An edge to a node already drawn is a reference instead
(``back to goal1`` when it closes a loop), so every node is drawn once and a cycle ends the
drawing rather than hanging it. Everything fits the console's width: long content wraps inside
its box.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import networkx as nx
from rich import box
from rich.console import Console, ConsoleOptions, RenderResult
from rich.panel import Panel
from rich.text import Text

from rosie_cli.faces import dump
from rosie_cli.faces.render import StyleName
from rosie_cli.tasks.tcn import START, NodeKind, Slot, SlotType, TaskConceptNetwork

#: Column of a block's arrows, counted from the block's left edge.
AXIS = 2
#: Spaces between branches drawn side by side.
GAP = 2
#: Branches are drawn side by side when there are at most this many...
MAX_COLUMNS = 3
#: ... and each gets at least this many columns; else one under another.
MIN_COLUMN = 24
#: Columns a branch drawn on the rail is indented by.
RAIL = AXIS + 4
#: The virtual end after every node that has no successor (for post-dominators).
_SINK = "\0end"
#: A box is never narrower than this, however deep the branches nest.
MIN_BOX = 12
#: Forks nest this deep at most; the branches of a deeper one are drawn further down.
MAX_DEPTH = 4


@dataclass
class Block:
    """Lines of the diagram; ``flows``: the last line is the axis, going on below (into the
    node where branches meet)."""

    lines: list[Text]
    flows: bool = False


class GoalGraph:
    """The diagram of ``tcn``'s goal graph, laid out at the width it is printed at."""

    def __init__(self, tcn: TaskConceptNetwork) -> None:
        self.tcn = tcn

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        width = options.max_width
        yield from _heading(self.tcn, console, width)
        if not dump.has_goals(self.tcn):
            yield Text(f"{self.tcn.handle} has {dump.NO_GOALS}: its first goal or step has not "
                       "been taught.", style=StyleName.NOTE)
            return
        for line in _Drawing(self.tcn, console, options).draw(width):
            line.no_wrap = True
            yield line


def goal_graph(tcn: TaskConceptNetwork) -> GoalGraph:
    return GoalGraph(tcn)


# ---- heading --------------------------------------------------------------------------------
def _heading(tcn: TaskConceptNetwork, console: Console, width: int) -> list[Text]:
    kind = "innate" if tcn.innate else "learned"
    title = Text.assemble((tcn.handle, StyleName.META_TITLE),
                          f"  goal graph of the {kind} task {tcn.word!r}")
    slots = [_slot_words(s) for s in tcn.slots()]
    legend = Text("slots: " + "; ".join(slots), style=StyleName.VERBOSE) if slots else None
    return [title, *(legend.wrap(console, width) if legend else [])]


def _slot_words(slot: Slot) -> str:
    what = "relation" if slot.slot_type is SlotType.RELATION else "object"
    if slot.implicit:
        return f"{slot.id} {' '.join(slot.default) or what} (implicit)"
    return f"{slot.id} {what} ({slot.role})"


# ---- layout ---------------------------------------------------------------------------------
class _Drawing:
    def __init__(self, tcn: TaskConceptNetwork, console: Console,
                 options: ConsoleOptions) -> None:
        self.tcn, self.console, self.options = tcn, console, options
        self.flow = _next_graph(tcn)
        self.joins = _meeting_nodes(self.flow)
        self.drawn: set[str] = set()
        #: nodes whose drawing was put off (a fork nested too deep), in the order met
        self.later: list[str] = []
        self.depth = 0

    def draw(self, width: int) -> list[Text]:
        """From start; then what was put off, and the nodes start does not reach."""
        lines = self.chain(START, None, width).lines + self.put_off_nodes(width)
        for node in dump.goal_graph_nodes(self.tcn):
            if node not in self.drawn:
                lines += [Text(""), Text("not reached from start:", style=StyleName.VERBOSE)]
                lines += self.chain(node, None, width).lines + self.put_off_nodes(width)
        return lines

    def put_off_nodes(self, width: int) -> list[Text]:
        lines: list[Text] = []
        while self.later:
            node = self.later.pop(0)
            if node not in self.drawn:
                lines += [Text(""), Text(f"{node}, continued:", style=StyleName.VERBOSE)]
                lines += self.chain(node, None, width).lines
        return lines

    def chain(self, node: str, stop: str | None, width: int) -> Block:
        """``node`` and what follows it, up to ``stop`` (where the enclosing branches meet)."""
        lines: list[Text] = []
        while True:
            self.drawn.add(node)
            lines += self.box(node, width)
            successors = self.tcn.successors(node)
            if not successors:
                return Block(lines)
            if len(successors) == 1:
                target, condition = successors[0]
                edge, ends = self.edge(node, target, condition, stop, width)
                lines += edge.lines
                if ends:
                    return Block(lines, edge.flows)
                node = target
                continue
            join = self.joins.get(node)
            if join in self.drawn:  # they meet at a node drawn above: each branch says so
                join = None
            fork = self.fork(node, successors, join, width)
            lines += fork.lines
            if join is None or join in self.drawn:
                return Block(lines)
            if join == stop:
                return Block(lines, fork.flows)
            if not fork.flows:  # no branch reaches it from here: it is drawn further down
                self.later.append(join)
                return Block(lines)
            lines.append(_axis("▼"))
            node = join

    def edge(self, source: str, target: str, condition: Any, stop: str | None,
             width: int) -> tuple[Block, bool]:
        """The arrow of one edge and whether the chain ends with it (at ``stop``, or at a
        node drawn already)."""
        lines = self.label(condition, width)
        if target == stop:
            return Block(lines, flows=True), True
        if target in self.drawn:
            lines.append(_axis(f"╰─▶ {self.reference(source, target)}"))
            return Block(lines), True
        return Block([*lines, _axis("▼")]), False

    def label(self, condition: Any, width: int) -> list[Text]:
        words = dump.condition_words(condition).strip()
        if not words:
            return [_axis("│")]
        text = Text(words, style=StyleName.GRAPH_CONDITION)
        wrapped = text.wrap(self.console, max(width - AXIS - 2, MIN_BOX))
        return [Text.assemble(_axis("│ "), line) for line in wrapped]

    def reference(self, source: str, target: str) -> str:
        """``back to goal1`` (the edge closes a loop) or ``goal3 (drawn already)``: drawn above,
        or in a column to the left."""
        if nx.has_path(self.flow, target, source):
            return f"back to {target}"
        return f"{target} (drawn already)"

    # ---- forks ------------------------------------------------------------------------------
    def fork(self, node: str, successors: Sequence[tuple[str, Any]], join: str | None,
             width: int) -> Block:
        if self.depth >= MAX_DEPTH:
            return self.put_off(node, successors, join, width)
        count = len(successors)
        column = (width - GAP * (count - 1)) // count
        self.depth += 1
        try:
            if count <= MAX_COLUMNS and column >= MIN_COLUMN:
                return self.side_by_side(node, successors, join, column)
            return self.one_under_another(node, successors, join, width)
        finally:
            self.depth -= 1

    def branch(self, source: str, target: str, condition: Any, join: str | None,
               width: int) -> Block:
        arrow, ends = self.edge(source, target, condition, join, width)
        if ends:
            return arrow
        rest = self.chain(target, join, width)
        return Block(arrow.lines + rest.lines, rest.flows)

    def side_by_side(self, node: str, successors: Sequence[tuple[str, Any]],
                     join: str | None, column: int) -> Block:
        branches = [self.branch(node, t, c, join, column) for t, c in successors]
        xs = [i * (column + GAP) + AXIS for i in range(len(branches))]
        lines = [_axis("│"), _fork_line(xs)]
        for row in range(max(len(b.lines) for b in branches)):
            line = Text()
            for x, branch in zip(xs, branches, strict=True):
                line.append(" " * (x - AXIS - line.cell_len))
                if row < len(branch.lines):
                    line.append_text(branch.lines[row])
                elif branch.flows:
                    line.append_text(_axis("│"))
            lines.append(line)
        flows = [b.flows for b in branches]
        if any(flows):
            lines.append(_join_line(xs, flows))
        return Block(lines, any(flows))

    def one_under_another(self, node: str, successors: Sequence[tuple[str, Any]],
                          join: str | None, width: int) -> Block:
        """The branches on a rail: ``├─▶ goal2 if ...`` and the branch indented under it."""
        inner = max(width - RAIL, MIN_BOX)
        lines = [_axis("│")]
        for i, (target, condition) in enumerate(successors):
            last = join is None and i == len(successors) - 1
            name = self.reference(node, target) if target in self.drawn else target
            lines += self.rail_head(name, condition, last, width)
            if target in self.drawn or target == join:
                continue
            body = self.chain(target, join, inner)
            tail = [_axis(f"╰─▶ {join}")] if body.flows and join else []
            lines += [Text.assemble(_rail(last), line) for line in body.lines + tail]
        if join is not None:
            lines.append(_axis("│"))
        return Block(lines, join is not None)

    def put_off(self, node: str, successors: Sequence[tuple[str, Any]], join: str | None,
                width: int) -> Block:
        """A fork nested too deep: its branches as references, drawn further down."""
        lines = [_axis("│")]
        for i, (target, condition) in enumerate(successors):
            if target in self.drawn:
                name = self.reference(node, target)
            else:
                name = f"{target} (drawn below)"
                self.later.append(target)
            lines += self.rail_head(name, condition, i == len(successors) - 1, width)
        if join is not None and join not in self.drawn:
            self.later.append(join)
        return Block(lines)

    def rail_head(self, name: str, condition: Any, last: bool, width: int) -> list[Text]:
        """``├─▶ goal2 if answered($3)``, wrapped under itself."""
        head = Text(f"{name}{dump.condition_words(condition)}", style=StyleName.GRAPH_EDGE)
        parts = head.wrap(self.console, max(width - RAIL, MIN_BOX))
        return [Text.assemble(_axis("╰─▶ " if last else "├─▶ ") if n == 0 else _rail(last), part)
                for n, part in enumerate(parts)]

    # ---- boxes ------------------------------------------------------------------------------
    def box(self, node: str, width: int) -> list[Text]:
        panel = _panel(self.tcn, node, self.console)
        options = self.options.update(width=max(width, MIN_BOX), height=None)
        rendered = self.console.render_lines(panel, options, pad=False)
        lines = [Text.assemble(*((s.text, s.style or "") for s in line if not s.control))
                 for line in rendered]
        for line in lines:
            line.truncate(max(width, MIN_BOX))
        return lines


def _panel(tcn: TaskConceptNetwork, node: str, console: Console) -> Panel:
    border = console.get_style(StyleName.GRAPH_BOX, default="none")
    if tcn.kind(node) is not NodeKind.GOAL:
        return Panel(Text(node, style=StyleName.META_KEY), box=box.DOUBLE, expand=False,
                     border_style=border)
    clauses = dump.goal_clauses(tcn, node)
    title = Text.assemble((node, StyleName.META_KEY), " · ",
                          (clauses[0].head, StyleName.GRAPH_MODE))
    body = Text()
    for i, clause in enumerate(clauses):
        if i:
            body.append(f"\n{clause.head}:", style=StyleName.GRAPH_MODE)
        for n, part in enumerate(clause.parts):
            body.append("\n" if body or n else "")
            body.append(_item(clause, n) + part)
    others = _helpers(tcn, node)
    if others:
        body.append(f"\nsubtasks: {', '.join(others)}", style=StyleName.VERBOSE)
    return Panel(body, title=title, title_align="left", box=box.ROUNDED, expand=False,
                 border_style=border)


def _item(clause: dump.Clause, n: int) -> str:
    """What precedes the n-th part of a clause in a box: ``and``, ``or``, ``1.``, ``•``."""
    if clause.joiner.strip() in ("and", "or"):
        return f"{clause.joiner.strip()} " if n else ""
    if clause.joiner.strip() == ", then":
        return f"{n + 1}. "
    return "• " if len(clause.parts) > 1 else ""


def _helpers(tcn: TaskConceptNetwork, node: str) -> list[str]:
    """The subtasks learned for a goal other than the ones it executes."""
    steps = set(tcn.steps(node))
    return [s for s, _ in tcn.subtasks() if s not in steps and node in dump.subtask_owners(tcn, s)]


# ---- lines and connectors -------------------------------------------------------------------
def _axis(text: str) -> Text:
    return Text(" " * AXIS + text, style=StyleName.GRAPH_EDGE)


def _rail(last: bool) -> Text:
    """What a branch drawn on the rail is indented by: the rail, unless it was the last."""
    return Text(" " * AXIS + (" " if last else "│") + " " * (RAIL - AXIS - 1),
                style=StyleName.GRAPH_EDGE)


def _fork_line(xs: Sequence[int]) -> Text:
    """``├────┬────╮`` from the axis to each branch's axis."""
    chars = [" "] * (xs[-1] + 1)
    for x in range(xs[0], xs[-1]):
        chars[x] = "─"
    for x in xs[1:-1]:
        chars[x] = "┬"
    chars[xs[0]], chars[xs[-1]] = "├", "╮"
    return Text("".join(chars), style=StyleName.GRAPH_EDGE)


def _join_line(xs: Sequence[int], flows: Sequence[bool]) -> Text:
    """``├────┴────╯``: the branches that go on meet on the first one's axis."""
    last = max(x for x, f in zip(xs, flows, strict=True) if f)
    chars = [" "] * (last + 1)
    for x in range(xs[0], last):
        chars[x] = "─"
    for x, goes_on in zip(xs[1:], flows[1:], strict=True):
        if goes_on:
            chars[x] = "╯" if x == last else "┴"
    if last == xs[0]:
        chars[xs[0]] = "│"
    else:
        chars[xs[0]] = "├" if flows[0] else "╭"
    return Text("".join(chars), style=StyleName.GRAPH_EDGE)


# ---- the graph of next edges ----------------------------------------------------------------
def _next_graph(tcn: TaskConceptNetwork) -> nx.DiGraph:
    flow = nx.DiGraph()
    for node in dump.goal_graph_nodes(tcn):
        flow.add_node(node)
        flow.add_edges_from((node, target) for target, _ in tcn.successors(node))
    return flow


def _meeting_nodes(flow: nx.DiGraph) -> dict[str, str]:
    """Where the branches of each node meet again: its immediate post-dominator (none when
    they only meet at the end, or never, as in a loop with no way out)."""
    reverse = flow.reverse(copy=True)
    reverse.add_edges_from((_SINK, n) for n in flow.nodes if flow.out_degree(n) == 0)
    if _SINK not in reverse:
        return {}
    dominators = nx.immediate_dominators(reverse, _SINK)
    return {n: d for n, d in dominators.items() if n != _SINK and d != _SINK}
