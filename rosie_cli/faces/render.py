"""Rich rendering for the interactive face: one Console with semantic styles, the events of a
session styled like their trace lines, errors with the offending word marked, and tables.

The wording of every event comes from :mod:`rosie_cli.faces.trace`; this module only styles it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from enum import StrEnum
from typing import IO

from rich import box
from rich.console import Console, Group, RenderableType
from rich.padding import Padding
from rich.table import Table
from rich.text import Text
from rich.theme import Theme

from rosie_cli.errors import FileProblem, InputError, RosieError
from rosie_cli.events import (
    AgentSaid,
    Anchored,
    Event,
    ExperimenterDid,
    ExperimenterFailed,
    InstructorSaid,
    Learned,
    Note,
    Rejected,
    Searched,
    TaskEnded,
    TaskStarted,
)
from rosie_cli.faces import dump, trace
from rosie_cli.memory.ontology import Affordance, default_ontology
from rosie_cli.tasks.tcn import START, NodeKind, Slot, SlotType, TaskConceptNetwork
from rosie_cli.views import BeliefRow, EdgeRow, StackRow, TaskRow

MAX_EXAMPLES = 3


class StyleName(StrEnum):
    """The semantic style names of the theme (what a piece of text *is*, not how it looks)."""

    INSTRUCTOR = "instructor"
    AGENT = "agent"
    AGENT_QUESTION = "agent.question"
    TASK = "task"
    TASK_FAILED = "task.failed"
    NOTE = "note"
    VERBOSE = "verbose"
    EXPERIMENTER = "experimenter"
    ERROR = "error"
    ERROR_MARK = "error.mark"
    HINT = "hint"
    EXAMPLE = "example"
    META_TITLE = "meta.title"
    META_KEY = "meta.key"
    BANNER = "banner"
    GRAPH_BOX = "graph.box"
    GRAPH_EDGE = "graph.edge"
    GRAPH_CONDITION = "graph.condition"
    GRAPH_MODE = "graph.mode"
    DIFF_REMOVED = "diff.removed"
    DIFF_ADDED = "diff.added"
    DIFF_HUNK = "diff.hunk"
    #: the words of the input line, by kind (``grammar/words.py``: ``WordKind``)
    WORD_VERB = "word.verb"
    WORD_NOUN = "word.noun"
    WORD_ADJECTIVE = "word.adjective"
    WORD_NAME = "word.name"
    WORD_RELATION = "word.relation"
    WORD_NUMBER = "word.number"
    WORD_CLOSED = "word.closed"
    WORD_QUOTE = "word.quote"
    WORD_UNKNOWN = "word.unknown"
    WORD_META = "word.meta"


THEME = Theme({
    StyleName.INSTRUCTOR: "bold cyan",
    StyleName.AGENT: "green",
    StyleName.AGENT_QUESTION: "bold yellow",
    StyleName.TASK: "blue",
    StyleName.TASK_FAILED: "bold red",
    StyleName.NOTE: "italic",
    StyleName.VERBOSE: "dim",
    StyleName.EXPERIMENTER: "magenta",
    StyleName.ERROR: "bold red",
    StyleName.ERROR_MARK: "bold red underline",
    StyleName.HINT: "yellow",
    StyleName.EXAMPLE: "cyan",
    StyleName.META_TITLE: "bold",
    StyleName.META_KEY: "bold cyan",
    StyleName.BANNER: "bold",
    StyleName.GRAPH_BOX: "blue",
    StyleName.GRAPH_EDGE: "blue",
    StyleName.GRAPH_CONDITION: "yellow",
    StyleName.GRAPH_MODE: "bold green",
    StyleName.DIFF_REMOVED: "red",
    StyleName.DIFF_ADDED: "green",
    StyleName.DIFF_HUNK: "cyan",
    StyleName.WORD_VERB: "bold blue",
    StyleName.WORD_NOUN: "green",
    StyleName.WORD_ADJECTIVE: "yellow",
    StyleName.WORD_NAME: "magenta",
    StyleName.WORD_RELATION: "cyan",
    StyleName.WORD_NUMBER: "bright_blue",
    StyleName.WORD_CLOSED: "default",
    StyleName.WORD_QUOTE: "italic green",
    StyleName.WORD_UNKNOWN: "bold red underline",
    StyleName.WORD_META: "bold cyan",
})


def make_console(file: IO[str] | None = None, *, width: int | None = None,
                 color: bool = True) -> Console:
    """The one Console the interactive face prints through (styles from :data:`THEME`)."""
    return Console(file=file, width=width, theme=THEME, highlight=False,
                   color_system="auto" if color else None, no_color=not color)


def styled_diff(lines: Iterable[str]) -> Text:
    """A unified diff with what the golden file has and this run has not (and the other way
    round) in the theme's diff styles."""
    def styled(line: str) -> Text:
        style = StyleName.DIFF_HUNK if line.startswith("@@") else \
            StyleName.DIFF_REMOVED if line.startswith("-") else \
            StyleName.DIFF_ADDED if line.startswith("+") else ""
        return Text(line, style=style)

    return Text("\n").join(styled(line) for line in lines)


# ---- events ---------------------------------------------------------------------------------
def event_style(event: Event) -> StyleName | None:
    """The style of an event's trace line (None: unstyled)."""
    if isinstance(event, InstructorSaid):
        return StyleName.INSTRUCTOR
    if isinstance(event, AgentSaid):
        return StyleName.AGENT if event.question is None else StyleName.AGENT_QUESTION
    if isinstance(event, TaskStarted):
        return StyleName.TASK
    if isinstance(event, TaskEnded):
        return StyleName.TASK_FAILED if event.failed else StyleName.TASK
    if isinstance(event, Note):
        return StyleName.NOTE
    if isinstance(event, ExperimenterDid):
        return StyleName.EXPERIMENTER
    if isinstance(event, ExperimenterFailed | Rejected):
        return StyleName.ERROR
    if isinstance(event, Learned | Searched | Anchored):
        return StyleName.VERBOSE
    return None


def event_text(event: Event, verbose: bool = False) -> Text | None:
    """The trace line of an event (wording from :func:`trace.line`), styled; None if hidden."""
    line = trace.line(event, verbose)
    if line is None:
        return None
    style = event_style(event)
    text = Text(line, style=style or "")
    if isinstance(event, InstructorSaid | AgentSaid):
        text.stylize("dim", 0, 2)  # the speaker's tag ("I:", "R:") recedes behind the words
    if isinstance(event, ExperimenterDid) and event.result:
        text.append(f"  ({event.result})", style=StyleName.VERBOSE)
    return text


def render_events(console: Console, events: Iterable[Event], verbose: bool = False) -> None:
    """Print each event like its trace line, styled (``###`` lines only when ``verbose``)."""
    for event in events:
        text = event_text(event, verbose)
        if text is not None:
            console.print(text, soft_wrap=True)  # one event, one line: the terminal wraps it


def render_note(console: Console, text: str) -> None:
    """A line of the face's own (not an event): saved files, toggles, fallbacks."""
    console.print(Text(text, style=StyleName.NOTE), soft_wrap=True)


# ---- errors ---------------------------------------------------------------------------------
def error_text(error: RosieError, examples: tuple[str, ...] | None = None) -> Text:
    """The message, the input with the offending part(s) marked, the hint, the input
    corrected (if the error has it) and a few examples (``examples``: instead of the
    error's own, e.g. fitted to the world; ``()``: none)."""
    message = error.located() if isinstance(error, FileProblem) else error.message
    out = Text()
    out.append(message, style=StyleName.ERROR)
    if isinstance(error, InputError) and error.text:
        out.append("\n")
        out.append_text(_marked_input(error))
    if error.hint:
        out.append("\n")
        out.append(error.hint, style=StyleName.HINT)
    corrections = error.corrections if isinstance(error, InputError) else ()
    _examples(out, "You could say:", corrections)
    shown = error.examples if examples is None else examples
    _examples(out, "You could say, for example:", shown[:MAX_EXAMPLES])
    return out


def _examples(out: Text, title: str, examples: Sequence[str]) -> None:
    if not examples:
        return
    out.append(f"\n{title}", style=StyleName.HINT)
    for example in examples:
        out.append("\n  ")
        out.append(example, style=StyleName.EXAMPLE)


def _marked_input(error: InputError) -> Text:
    """``error.marked()`` with the marked span also underlined in the input line."""
    first, _, carets = error.marked().partition("\n")
    text = Text("  " + first)
    for span in error.spans():
        text.stylize(StyleName.ERROR_MARK, 2 + span.start, 2 + span.end)
    if carets:
        text.append("\n  " + carets, style=StyleName.ERROR_MARK)
    return text


def render_error(console: Console, error: RosieError,
                 examples: tuple[str, ...] | None = None) -> None:
    console.print(error_text(error, examples))


# ---- tables ---------------------------------------------------------------------------------
def _table(title: str, columns: Sequence[str]) -> Table:
    """A table whose styles live in its Text, so any Console can print it (unknown style
    names in Text are ignored; in a Table's own style fields they would be an error)."""
    table = Table(title=Text(title, style=StyleName.META_TITLE), title_justify="left")
    for column in columns:
        table.add_column(Text(column, style=StyleName.META_KEY), overflow="fold")
    return table


def beliefs_table(rows: Iterable[BeliefRow]) -> Table:
    """``:world``: what the agent believes about each entity, compact enough for 80 columns:
    the handle and the object it is anchored to in one column, and of its properties only
    its states (not its categories, affordances, or what its description says)."""
    taxonomy = set(default_ontology().words()) | {a.value for a in Affordance} | {"confirmed"}
    table = Table(title=Text("Beliefs", style=StyleName.META_TITLE), title_justify="left",
                  box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1))
    for column in ("entity", "description", "where", "state"):
        table.add_column(Text(column, style=StyleName.META_KEY), overflow="fold")
    for row in rows:
        handle = f"{row.handle} {row.anchor}" if row.anchor else row.handle
        said = set(row.description.split())
        states = [p for p in row.properties if p not in taxonomy and p not in said]
        table.add_row(handle, row.description, ", ".join(row.relations), ", ".join(states))
    return table


def tasks_table(rows: Iterable[TaskRow]) -> Table:
    """``:tasks``: every task the agent knows, innate or learned."""
    table = _table("Tasks", ("handle", "word", "kind", "goals", "subtasks", "learned rules"))
    for row in rows:
        table.add_row(row.handle, row.word, "innate" if row.innate else "learned",
                      str(row.goals), str(row.subtasks), str(row.rules))
    return table


def stack_table(rows: Iterable[StackRow]) -> Table:
    """``:stack``: the task stack, outermost task first."""
    table = _table("Task stack", ("depth", "task", "goal", "desired", "plan"))
    for row in rows:
        table.add_row(str(row.depth), row.label, row.goal, ", ".join(row.desired),
                      ", ".join(row.plan))
    return table


def edges_table(rows: Iterable[EdgeRow]) -> Table:
    """``:memory``: semantic memory's edges (preferences, storage locations, offices)."""
    table = _table("Semantic memory", ("of", "what", "is", "from"))
    for row in rows:
        table.add_row(row.head, row.label, row.tail, "remembered" if row.learned else "the map")
    return table


# ---- the task concept network ---------------------------------------------------------------
def tcn_view(tcn: TaskConceptNetwork) -> RenderableType:
    """``:tcn TASK``: the task and its slots, the goal graph from start to terminal, the
    subtasks."""
    kind = "innate" if tcn.innate else "learned"
    title = Text.assemble((tcn.handle, StyleName.META_TITLE), f"  ({kind} task {tcn.word!r})")
    return Group(title, _section("slots", _slot_lines(tcn)),
                 _section("goal graph", _goal_lines(tcn)),
                 _section("subtasks", _subtask_lines(tcn)))


def _section(name: str, lines: Sequence[RenderableType]) -> Group:
    """A titled list; a line too long for the terminal wraps under its own indentation."""
    body = lines or [Text("(none)", style=StyleName.VERBOSE)]
    return Group(Text(name, style=StyleName.META_KEY), *(_indented(line) for line in body))


def _indented(line: RenderableType) -> Padding:
    return Padding(line, (0, 0, 0, 2), expand=False)


def _slot_lines(tcn: TaskConceptNetwork) -> list[Text]:
    return [Text.assemble((slot.id, StyleName.META_KEY), f"  {_slot_words(slot)}")
            for slot in tcn.slots()]


def _slot_words(slot: Slot) -> str:
    what = "a relation" if slot.slot_type is SlotType.RELATION else "an object"
    if not slot.implicit:
        return f"{what}, explicit ({slot.role})"
    default = f", default {' '.join(slot.default)!r}" if slot.default else ""
    return f"{what}, implicit{default}"


def _goal_order(tcn: TaskConceptNetwork) -> list[str]:
    """The goal graph's nodes breadth first from start (unreachable goals after them)."""
    order, frontier = [START], [START]
    while frontier:
        node = frontier.pop(0)
        for succ, _ in tcn.successors(node):
            if succ not in order:
                order.append(succ)
                frontier.append(succ)
    order += [g for g in tcn.nodes_of(NodeKind.GOAL) if g not in order]
    return order


def _goal_lines(tcn: TaskConceptNetwork) -> list[RenderableType]:
    """Each node of the goal graph in words, and under it its ``next`` edges."""
    lines: list[RenderableType] = []
    for node in _goal_order(tcn):
        line = Text(node, style=StyleName.META_KEY)
        if tcn.kind(node) is NodeKind.GOAL:
            line.append(f" ({tcn.goal_handle(node)})", style=StyleName.VERBOSE)
            line.append(": " + dump.goal_words(tcn, node))
        lines.append(line)
        lines += [_indented(Text(f"next -> {succ}{dump.condition_words(condition)}",
                                 style=StyleName.TASK))
                  for succ, condition in tcn.successors(node)]
    if not dump.has_goals(tcn):
        lines.append(Text(dump.NO_GOALS, style=StyleName.VERBOSE))
    return lines


def _subtask_lines(tcn: TaskConceptNetwork) -> list[Text]:
    lines = []
    for node, op in tcn.subtasks():
        condition = dump.condition_words(tcn.subtask_condition(node))
        line = Text.assemble((node, StyleName.META_KEY), f": {op}{condition}")
        owners = dump.subtask_owners(tcn, node)
        if owners:
            line.append(f"  (of {', '.join(owners)})", style=StyleName.VERBOSE)
        lines.append(line)
    return lines
