"""The REPL loop: read a line, hand it to the session (or a meta-command, or the
experimenter), render what happened, go on. Errors are caught here, per line, and shown."""

from __future__ import annotations

import os
from pathlib import Path

from prompt_toolkit import PromptSession
from prompt_toolkit.formatted_text import StyleAndTextTuples
from prompt_toolkit.history import FileHistory, History, InMemoryHistory
from prompt_toolkit.input import Input
from prompt_toolkit.output import Output
from rich.console import Console
from rich.text import Text

from rosie_cli.errors import InputError, RosieError
from rosie_cli.faces.interrupt import interruptible
from rosie_cli.faces.render import StyleName, render_error, render_events, render_note
from rosie_cli.faces.repl import meta, style
from rosie_cli.faces.repl.completer import EXPERIMENT_PREFIX, make_completer
from rosie_cli.faces.repl.examples import fitted_examples
from rosie_cli.faces.repl.keys import make_key_bindings
from rosie_cli.faces.repl.lexer import SentenceLexer
from rosie_cli.faces.repl.state import ReplState
from rosie_cli.faces.repl.toolbar import make_toolbar
from rosie_cli.session import Session

PROMPT = "you> "
APP_DIR = "rosie_cli"


def default_history_path() -> Path:
    """``$XDG_DATA_HOME/rosie_cli/history`` (default ``~/.local/share/rosie_cli/history``)."""
    data_home = Path(os.environ.get("XDG_DATA_HOME") or "")
    base = data_home if data_home.is_absolute() else Path.home() / ".local" / "share"
    return base / APP_DIR / "history"


def open_history(path: Path | None, state: ReplState) -> History:
    """A file history at ``path`` (or the default); in memory if it cannot be created."""
    target = path or default_history_path()
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        with target.open("a", encoding="utf-8"):  # can we write it?
            pass
    except OSError as exc:
        render_note(state.console, f"Cannot keep the input history in {target} "
                                   f"({exc.strerror or exc}); it is kept in memory only.")
        return InMemoryHistory()
    return FileHistory(str(target))


def banner(session: Session) -> Text:
    return Text.assemble(
        ("rosie_cli", StyleName.BANNER),
        f": teach the robot in English. World {session.sim.spec.name}, "
        f"{session.config.agent.variant.value} agent. Type :help.",
    )


def handle_line(state: ReplState, line: str) -> meta.Outcome:
    """Do one line the person typed; RosieError is shown and the REPL goes on."""
    session = state.session
    try:
        if meta.is_meta(line):
            return meta.dispatch(state, line)
        if line.startswith(EXPERIMENT_PREFIX):
            events = session.experiment(line[len(EXPERIMENT_PREFIX):])
        else:
            with interruptible(session) as pressed:
                events = session.say(line)
            if pressed.is_set():
                _clean_line(state)
        render_events(state.console, events, state.verbose)
    except RosieError as error:
        render_events(state.console, session.pending(), state.verbose)
        render_error(state.console, error, _examples(state, error))
    except Exception as error:  # a bug of the REPL's own (the session reports its own)
        render_note(state.console, f"Internal error in the REPL ({type(error).__name__}: "
                                   f"{error}); this is a bug in rosie_cli. The session goes on.")
    return meta.Outcome.CONTINUE


def _clean_line(state: ReplState) -> None:
    """After Ctrl-C while the agent worked: the terminal echoed ``^C`` where the next line
    starts; go back to the line's start and erase it."""
    if state.console.is_terminal:
        state.console.file.write("\r\x1b[K")


def _examples(state: ReplState, error: RosieError) -> tuple[str, ...] | None:
    """The examples to show after an error in what was said: fitted to the world and the
    question, and only the first time (None: the error's own, for other errors)."""
    if not isinstance(error, InputError):
        return None
    if state.examples_shown:
        return ()
    examples = fitted_examples(state.session) or error.examples
    state.examples_shown = bool(examples)
    return examples


def _prompt_message(state: ReplState) -> StyleAndTextTuples:
    waiting = state.session.waiting
    return [(style.PROMPT_WAITING if waiting else style.PROMPT, PROMPT)]


def loaded_note(session: Session, path: Path) -> str:
    known = session.knowledge()
    tasks, rules = len(known.tasks), len(known.rules)
    return (f"Loaded {tasks} task{'s' * (tasks != 1)} and {rules} rule{'s' * (rules != 1)} "
            f"from {path}; quitting saves to it.")


def _may_quit(state: ReplState, prompt: PromptSession[str]) -> bool:
    """Quitting with learning not saved anywhere asks where to save it (Enter: nowhere;
    Ctrl-C: go on teaching)."""
    if state.knowledge is not None or not state.unsaved():
        return True
    render_note(state.console, "What the agent learned is not saved (:save FILE saves it).")
    while True:
        try:
            answer = prompt.prompt("Save to file (Enter: quit without saving): ").strip()
        except KeyboardInterrupt:
            return False
        except EOFError:
            return True
        if not answer:
            return True
        try:
            meta.save_to(state, Path(answer).expanduser())
            return True
        except RosieError as error:
            render_error(state.console, error)


def _finish(state: ReplState) -> int:
    """On quitting: save to the knowledge file if one was given. The exit status."""
    if state.knowledge is None:
        return 0
    try:
        target = state.session.save(state.knowledge)
    except RosieError as error:
        render_error(state.console, error)
        return 1
    render_note(state.console, f"Saved what the agent learned to {target}.")
    return 0


def run_repl(session: Session, console: Console, *, knowledge: Path | None,
             history_path: Path | None, input: Input | None = None,
             output: Output | None = None) -> int:
    """Run the interactive loop until Ctrl-D or ``:quit``; the exit status (0: fine)."""
    state = ReplState(session, console, knowledge)
    state.mark_saved()
    console.print(banner(session))
    if knowledge is not None and knowledge.exists():
        render_note(console, loaded_note(session, knowledge))
    render_events(console, session.pending(), state.verbose)
    prompt: PromptSession[str] = PromptSession(
        lambda: _prompt_message(state), multiline=False, history=open_history(history_path, state),
        completer=make_completer(session), complete_while_typing=False,
        lexer=SentenceLexer(session),
        key_bindings=make_key_bindings(state), bottom_toolbar=make_toolbar(state),
        style=style.make_style(), input=input, output=output)
    session.build_grammar_in_background()
    while True:
        try:
            line = prompt.prompt().strip()
        except KeyboardInterrupt:
            continue
        except EOFError:
            if _may_quit(state, prompt):
                break
            continue
        try:
            if line and handle_line(state, line) is meta.Outcome.QUIT and \
                    _may_quit(state, prompt):
                break
        except KeyboardInterrupt:  # Ctrl-C outside the agent's work (e.g. while printing)
            render_note(console, "Interrupted.")
    return _finish(state)
