"""The REPL loop driven through prompt_toolkit's pipe input, with a real session."""

from __future__ import annotations

import signal
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from rosie_cli.errors import InputError
from rosie_cli.faces.interrupt import interruptible
from rosie_cli.faces.repl import meta, run_repl
from rosie_cli.faces.repl.app import default_history_path
from rosie_cli.faces.repl.completer import make_completer
from rosie_cli.session import Session, SessionConfig

if TYPE_CHECKING:
    from conftest import Recorder

ENTER, CTRL_C, CTRL_D = "\r", "\x03", "\x04"
MOVE = "Move the fork onto the table."
MOVE_GOAL = "The only goal is that the fork is on the table."
Drive = Callable[..., int]


@pytest.fixture
def drive(session: Session, recorder: Recorder, tmp_path: Path) -> Drive:
    """Type ``lines`` (each ended by Enter) and then Ctrl-D into ``run_repl`` (twice: the
    second answers the question whether to save what was learned, if it is asked)."""

    def _drive(*lines: str, knowledge: Path | None = None, history: Path | None = None,
               raw: str = "") -> int:
        keys = "".join(line + ENTER for line in lines) + raw + CTRL_D + CTRL_D
        with create_pipe_input() as pipe:
            pipe.send_text(keys)
            return run_repl(session, recorder.console, knowledge=knowledge,
                            history_path=history or tmp_path / "history", input=pipe,
                            output=DummyOutput())

    return _drive


def test_banner_then_teaching_a_task(drive: Drive, recorder: Recorder) -> None:
    assert drive(MOVE, MOVE_GOAL) == 0
    lines = recorder.lines()
    assert lines[0].startswith("rosie_cli") and "kitchen" in lines[0] and ":help" in lines[0]
    assert f'I: "{MOVE}"' in lines
    assert 'R: "What is the next goal or subtask of move?"' in lines
    ready = lines.index('R: "I\'m ready for a new task."')
    assert "not saved" in lines[ready + 1]  # Ctrl-D with what was learned not saved


def test_quitting_with_learning_not_saved_asks_where_to_save_it(
        session: Session, recorder: Recorder, tmp_path: Path) -> None:
    target = tmp_path / "taught.json"
    keys = MOVE + ENTER + MOVE_GOAL + ENTER + CTRL_D + str(target) + ENTER
    with create_pipe_input() as pipe:
        pipe.send_text(keys)
        assert run_repl(session, recorder.console, knowledge=None,
                        history_path=tmp_path / "history", input=pipe,
                        output=DummyOutput()) == 0
    assert "move" in target.read_text(encoding="utf-8")
    assert f"Saved what the agent learned to {target}." in recorder.text


def test_quitting_with_nothing_new_or_with_enter_saves_nothing(
        drive: Drive, recorder: Recorder, tmp_path: Path) -> None:
    assert drive(":world") == 0
    assert "not saved" not in recorder.text  # nothing was learned: no question
    assert drive(MOVE, MOVE_GOAL, raw=CTRL_D + ENTER) == 0  # asked; Enter: quit as it is
    assert "not saved" in recorder.text and "Saved what" not in recorder.text
    assert list(tmp_path.glob("*.json")) == []


def test_starting_with_a_knowledge_file_says_what_it_loaded(
        recorder: Recorder, tmp_path: Path) -> None:
    path = tmp_path / "k.json"
    first = Session(SessionConfig(knowledge=path))
    try:
        first.say(MOVE)
        first.say(MOVE_GOAL)
        first.save(path)
    finally:
        first.close()
    again = Session(SessionConfig(knowledge=path))
    try:
        with create_pipe_input() as pipe:
            pipe.send_text(CTRL_D)
            run_repl(again, recorder.console, knowledge=path,
                     history_path=tmp_path / "history", input=pipe, output=DummyOutput())
    finally:
        again.close()
    assert "Loaded 1 task and" in recorder.text and str(path) in recorder.text


def test_bad_input_is_shown_and_the_session_goes_on(drive: Drive, recorder: Recorder) -> None:
    assert drive("Blorp the zig.", MOVE) == 0
    lines = recorder.lines()
    said = lines.index('I: "Blorp the zig."')
    assert lines[said + 1] == 'I don\'t know the words "Blorp" and "zig".'  # every one
    assert lines[said + 3] == "  ^^^^^     ^^^"
    assert 'R: "What is the next goal or subtask of move?"' in lines


def test_pending_events_are_shown_at_start(session: Session, drive: Drive,
                                           recorder: Recorder) -> None:
    with pytest.raises(InputError):  # ("Blorp." alone would be asked about as a new verb)
        session.say("Blorp the zig.")
    drive()
    assert recorder.lines()[1] == 'I: "Blorp the zig."'


def test_empty_lines_are_ignored(session: Session, drive: Drive, recorder: Recorder) -> None:
    assert drive("", "   ", "") == 0
    assert len(recorder.lines()) == 1
    assert session.events.events == []


def test_experimenter_lines(drive: Drive, recorder: Recorder) -> None:
    drive("!place fork1 on counter1", "!place zz on counter1")
    assert "! place fork1 on counter1  (placed fork1 on counter1)" in recorder.lines()
    assert "no object 'zz' in this world" in recorder.text


def test_the_original_harness_lines(drive: Drive, recorder: Recorder, session: Session) -> None:
    drive("!CMD set-pred fridge1_37 is-open1 open2 .", "!CMD move . soda1 wp01",
          "!CMD set-time 8 15 .")
    assert "open(fridge1)" in session.sim.facts()
    assert "opened fridge1 (fridge1_37 is fridge1)" in recorder.text
    assert "a '.' ends a CMD line" in recorder.text
    assert session.sim.clock.time_of_day() == (8, 15)  # the session went on


def test_completion_of_experimenter_verbs(session: Session) -> None:
    completer = make_completer(session)

    def offered(text: str) -> set[str]:
        return {c.text for c in completer.get_completions(Document(text), CompleteEvent())}

    assert {"CMD", "close"} <= offered("!c")
    assert offered("!CMD set") == {"set-pred", "set-time"}
    assert "fork1" in offered("!CMD open fo")


def test_help_lists_every_command(drive: Drive, recorder: Recorder) -> None:
    drive(":help")
    assert ":graph TASK" in recorder.text
    for command in meta.COMMANDS.values():
        assert command.usage in recorder.text and command.summary in recorder.text


def test_world_tasks_stack_and_tcn(drive: Drive, recorder: Recorder) -> None:
    drive(":stack", MOVE, ":stack", MOVE_GOAL, ":world", ":tasks", ":tcn move")
    text = recorder.text
    assert "The task stack is empty." in text and "move1start" in text
    assert "Beliefs" in text and "gray fork" in text
    assert "Tasks" in text and "learned" in text
    assert "move1  (learned task 'move')" in text
    assert "goal1 (move1goal1): achieve: $2($1, $3)" in text


def test_graph_draws_the_goal_graph(drive: Drive, recorder: Recorder) -> None:
    drive(MOVE, MOVE_GOAL, ":graph move")
    lines = recorder.lines()
    title = lines.index("move1  goal graph of the learned task 'move'")
    assert lines[title + 2:title + 5] == ["╔═══════╗", "║ start ║", "╚═══════╝"]
    goal = next(i for i in range(title, len(lines)) if lines[i].startswith("╭─ goal1 · achieve"))
    assert lines[goal + 1].startswith("│ $2($1, $3)")
    assert lines[goal + 3:goal + 6] == ["  │", "  ▼", "╔══════════╗"]
    assert lines[goal + 6] == "║ terminal ║"


def test_graph_misuse_and_a_task_with_no_goals(drive: Drive, recorder: Recorder) -> None:
    drive(":graph", ":graph nosuch", ":graph move extra", MOVE, ":graph move",
          ":graph put-down")  # move is waiting for its first goal
    text = recorder.text
    assert text.count("usage: :graph TASK") == 2
    assert "I know no task called 'nosuch'." in text and "Tasks: " in text
    assert "move1 has no goals yet" in text
    assert "put-down1  goal graph of the innate task 'put-down'" in text  # it went on


def test_memory_shows_what_is_remembered_for_good(drive: Drive, recorder: Recorder) -> None:
    drive(":memory", "Permanently remember the fridge as the storage location of a soda.",
          ":memory")
    text = recorder.text
    assert "Nothing is in semantic memory yet" in text
    assert "Semantic memory" in text and "storage location" in text and "remembered" in text


def test_memory_shows_what_came_with_the_map(recorder: Recorder, tmp_path: Path) -> None:
    office = Session(SessionConfig(world="office"))
    try:
        keys = ":memory" + ENTER + CTRL_D
        with create_pipe_input() as pipe:
            pipe.send_text(keys)
            run_repl(office, recorder.console, knowledge=None,
                     history_path=tmp_path / "history", input=pipe,
                     output=DummyOutput())
    finally:
        office.close()
    text = recorder.text
    assert "alice" in text and "office" in text and "the map" in text


def test_meta_misuse_is_shown(drive: Drive, recorder: Recorder) -> None:
    drive(":tcn nosuch", ":tcn", ":save", ":frobnicate", ":", ":tasks")
    text = recorder.text
    assert "I know no task called 'nosuch'." in text
    assert "usage: :tcn TASK" in text
    assert "no knowledge file" in text
    assert "There is no meta-command :frobnicate." in text
    assert f"Known: {meta.known()}" in " ".join(text.split())  # the hint wraps at 80 columns
    assert "A meta-command needs a name." in text
    assert "pick-up1" in text  # and the session went on


def test_verbose_toggles_learning_lines(drive: Drive, recorder: Recorder) -> None:
    drive(":verbose", MOVE, MOVE_GOAL, ":verbose", "Move the apple onto the table.")
    lines = recorder.lines()
    off = lines.index("Verbose output (### learning and search lines) off.")
    assert any(line.startswith("### learned") for line in lines[:off])
    assert not any(line.startswith("###") for line in lines[off:])


def test_save_to_a_file(drive: Drive, recorder: Recorder, tmp_path: Path) -> None:
    target = tmp_path / "k.json"
    drive(MOVE, MOVE_GOAL, f":save {target}")
    assert target.is_file() and f"Saved what the agent learned to {target}." in recorder.text


def test_quit_saves_the_knowledge_file(drive: Drive, recorder: Recorder,
                                       tmp_path: Path) -> None:
    knowledge = tmp_path / "knowledge.json"
    assert drive(MOVE, MOVE_GOAL, ":quit", "Open the fridge.", knowledge=knowledge) == 0
    assert knowledge.is_file()
    assert recorder.lines()[-1] == f"Saved what the agent learned to {knowledge}."
    assert 'I: "Open the fridge."' not in recorder.lines()
    restored = Session(SessionConfig(knowledge=knowledge))
    try:
        assert any(row.word == "move" and not row.innate for row in restored.tasks())
    finally:
        restored.close()


def test_ctrl_c_clears_the_line(drive: Drive, recorder: Recorder) -> None:
    assert drive(raw="Move the" + CTRL_C + CTRL_C + ":tasks" + ENTER) == 0
    assert 'I: "Move the' not in recorder.text
    assert "Tasks" in recorder.text


def test_history_file(drive: Drive, tmp_path: Path) -> None:
    history = tmp_path / "deep" / "history"
    drive(":tasks", history=history)
    assert "+:tasks" in history.read_text(encoding="utf-8")


def test_history_falls_back_to_memory(drive: Drive, recorder: Recorder,
                                      tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a directory", encoding="utf-8")
    assert drive(":tasks", ":stack", history=blocker / "history") == 0
    assert recorder.text.count("kept in memory only") == 1
    assert "Tasks" in recorder.text


def test_default_history_path(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    assert default_history_path() == tmp_path / "data" / "rosie_cli" / "history"
    monkeypatch.setenv("XDG_DATA_HOME", "relative/is/ignored")
    monkeypatch.setenv("HOME", str(tmp_path))
    assert default_history_path() == tmp_path / ".local" / "share" / "rosie_cli" / "history"


def test_sigint_while_the_agent_works_stops_it(session: Session) -> None:
    session.say(MOVE)
    session.say(MOVE_GOAL)
    before = signal.getsignal(signal.SIGINT)
    with interruptible(session):
        signal.raise_signal(signal.SIGINT)  # no KeyboardInterrupt: the agent is asked to stop
        session.agent.hear("Move the apple onto the counter.")
    assert signal.getsignal(signal.SIGINT) is before
    assert [e.text for e in session.pending() if hasattr(e, "text")][-1] == "I stopped."


def test_why_says_why_the_last_subtask_was_chosen(drive: Drive, recorder: Recorder) -> None:
    drive(":why", MOVE, MOVE_GOAL, ":why")
    text = " ".join(recorder.text.split())
    assert "I have not decided anything yet." in text
    assert "I chose to approach the table to put down the gray fork onto the table" in text, text
