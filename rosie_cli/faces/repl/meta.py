"""Meta-commands (``:help``, ``:world``...): a dispatcher table of small handlers.

Each handler gets the REPL state and the words after the command, prints through the console
and says whether the REPL goes on. Misuse raises :class:`UsageError`, shown like any error.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

from rich.table import Table
from rich.text import Text

from rosie_cli.errors import UsageError
from rosie_cli.faces import render
from rosie_cli.faces.graph import goal_graph
from rosie_cli.faces.render import StyleName, render_note
from rosie_cli.faces.repl.state import ReplState

PREFIX = ":"
#: the lines a table has besides its rows (title, header, rules)
PAGER_MARGIN = 5


class Outcome(Enum):
    CONTINUE = "continue"
    QUIT = "quit"


Handler = Callable[[ReplState, list[str]], Outcome]


@dataclass(frozen=True)
class MetaCommand:
    name: str
    usage: str
    summary: str
    handler: Handler
    min_args: int = 0
    max_args: int = 0


def _help(state: ReplState, args: list[str]) -> Outcome:
    table = Table.grid(padding=(0, 2))
    table.add_column(no_wrap=True)
    table.add_column()
    for key, summary in help_rows():
        table.add_row(Text(key, style=StyleName.META_KEY), summary)
    state.console.print(table)
    return Outcome.CONTINUE


def help_rows() -> list[tuple[str, str]]:
    """What :help lists: every meta-command, then the other kinds of input and keys."""
    rows = [(command.usage, command.summary) for command in COMMANDS.values()]
    return rows + [
        ("!CMD", "an experimenter's action on the world (e.g. !place fork1 on table1, or "
                 "the original harness's !CMD move soda1_12 wp03 .)"),
        ("anything else", "said to the agent (e.g. Move the fork onto the table.)"),
        ("Stop.", "said to the agent: give up the task it is doing, even while it asks what "
                  "to do next"),
        ("Forget move.", "said to the agent: forget a task it was taught, and its rules "
                         "(it asks first)"),
        ("Undo.", "said to the agent: know again what it knew before the last instruction "
                  "that taught it something"),
        ("What is the goal...?", "asked of the agent: a task's goal graph in words (What is "
                                  "the goal of store?, What are the steps of store?, How do "
                                  "you store a soda?)"),
        ("Why did you ...?", "asked of the agent: the goal it served and how it chose (Why "
                             "did you open the fridge?, Why are you going to the kitchen?, "
                             "What are you doing?)"),
        ("Where is the fork?", "asked of the agent: what it believes and when it saw it last "
                               "(also: What do you know about Mary?)"),
        ("The goal of X is not", "said to the agent: correct a goal (The goal of store is not "
                                 "that ..., Replace the goal of store with ..., Do not close "
                                 "the fridge.)"),
        ("Ctrl-C", "clear the line; while the agent works: ask it to stop"),
        ("Ctrl-D", "quit (on an empty line)"),
        ("F2", "toggle verbose (same as :verbose)"),
    ]


def _world(state: ReplState, args: list[str]) -> Outcome:
    """The beliefs in a compact table; through the pager when longer than the terminal."""
    rows = state.session.beliefs()
    table = render.beliefs_table(rows)
    console = state.console
    if console.is_terminal and len(rows) + PAGER_MARGIN > console.height:
        with console.pager(styles=True):
            console.print(table)
    else:
        console.print(table)
    return Outcome.CONTINUE


def _tasks(state: ReplState, args: list[str]) -> Outcome:
    state.console.print(render.tasks_table(state.session.tasks()))
    return Outcome.CONTINUE


def _tcn(state: ReplState, args: list[str]) -> Outcome:
    state.console.print(render.tcn_view(state.session.tcn(args[0])))
    return Outcome.CONTINUE


def _graph(state: ReplState, args: list[str]) -> Outcome:
    state.console.print(goal_graph(state.session.tcn(args[0])))
    return Outcome.CONTINUE


def _memory(state: ReplState, args: list[str]) -> Outcome:
    rows = state.session.edges()
    if not rows:
        render_note(state.console, "Nothing is in semantic memory yet (Permanently remember "
                    "the soda as the preferred drink of Mary.).")
    else:
        state.console.print(render.edges_table(rows))
    return Outcome.CONTINUE


def _stack(state: ReplState, args: list[str]) -> Outcome:
    rows = state.session.stack()
    if not rows:
        render_note(state.console, "The task stack is empty.")
    else:
        state.console.print(render.stack_table(rows))
    return Outcome.CONTINUE


def _save(state: ReplState, args: list[str]) -> Outcome:
    save_to(state, Path(args[0]).expanduser() if args else None)
    return Outcome.CONTINUE


def save_to(state: ReplState, path: Path | None) -> None:
    """Save the knowledge (to the session's knowledge file if ``path`` is None)."""
    target = state.session.save(path)
    state.mark_saved()
    render_note(state.console, f"Saved what the agent learned to {target}.")


def _why(state: ReplState, args: list[str]) -> Outcome:
    render_note(state.console, state.session.why())
    return Outcome.CONTINUE


def _verbose(state: ReplState, args: list[str]) -> Outcome:
    state.verbose = not state.verbose
    word = "on" if state.verbose else "off"
    render_note(state.console, f"Verbose output (### learning and search lines) {word}.")
    return Outcome.CONTINUE


def _pddl(state: ReplState, args: list[str]) -> Outcome:
    from rosie_cli.faces.export import summary, write_pddl

    pddl = state.session.pddl()
    written = write_pddl(pddl, Path(args[0]).expanduser() if args else None)
    render_note(state.console, summary(pddl, written))
    return Outcome.CONTINUE


def _snapshot(state: ReplState, args: list[str]) -> Outcome:
    from rosie_cli.faces.snapshot import save_snapshot

    written = save_snapshot(state.session, Path(args[0]).expanduser() if args else None)
    render_note(state.console, f"Saved a picture of the scene to {written} (left: what the "
                               f"robot looks at; right: the world from above).")
    return Outcome.CONTINUE


def _quit(state: ReplState, args: list[str]) -> Outcome:
    return Outcome.QUIT


COMMANDS: dict[str, MetaCommand] = {c.name: c for c in (
    MetaCommand("help", ":help", "list these commands", _help),
    MetaCommand("world", ":world", "what the agent believes about the world", _world),
    MetaCommand("tasks", ":tasks", "the tasks the agent knows", _tasks),
    MetaCommand("tcn", ":tcn TASK", "a task's concept network and goal graph", _tcn, 1, 1),
    MetaCommand("graph", ":graph TASK", "a task's goal graph drawn as boxes and arrows",
                _graph, 1, 1),
    MetaCommand("memory", ":memory", "what the agent remembers for good (semantic memory)",
                _memory),
    MetaCommand("stack", ":stack", "the task stack now", _stack),
    MetaCommand("save", ":save [FILE]", "save what was learned (to FILE or --knowledge)",
                _save, 0, 1),
    MetaCommand("pddl", ":pddl [DIR]", "write the last planning problem as PDDL (DIR or here)",
                _pddl, 0, 1),
    MetaCommand("snapshot", ":snapshot [FILE.png]", "a PNG of the robot's view and the "
                "world from above", _snapshot,
                0, 1),
    MetaCommand("why", ":why", "why the agent chose what it did last", _why),
    MetaCommand("verbose", ":verbose", "toggle the ### learning and search lines", _verbose),
    MetaCommand("quit", ":quit", "quit (saving to --knowledge if given)", _quit),
)}


def is_meta(line: str) -> bool:
    return line.startswith(PREFIX)


def known() -> str:
    return ", ".join(PREFIX + name for name in COMMANDS)


def lookup(name: str) -> MetaCommand:
    """The command called ``name``; UsageError (with a suggestion) if there is none."""
    command = COMMANDS.get(name.lower())
    if command is not None:
        return command
    close = difflib.get_close_matches(name.lower(), list(COMMANDS), n=1)
    guess = f"Did you mean {PREFIX}{close[0]}? " if close else ""
    raise UsageError(f"There is no meta-command {PREFIX}{name}.",
                     hint=f"{guess}Known: {known()}")


def dispatch(state: ReplState, line: str) -> Outcome:
    """Run the meta-command ``line`` (``:tcn move``). Raises UsageError for misuse."""
    words = line[len(PREFIX):].split()
    if not words:
        raise UsageError("A meta-command needs a name.", hint=f"Known: {known()}")
    command = lookup(words[0])
    args = words[1:]
    if not command.min_args <= len(args) <= command.max_args:
        raise UsageError(f"usage: {command.usage}", hint=command.summary)
    return command.handler(state, args)
