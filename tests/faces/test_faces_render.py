"""render.py: events styled like their trace lines, errors marked, tables and the TCN view."""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

import pytest
from rich.console import Console, RenderableType
from rich.text import Text

from rosie_cli.errors import InputError, UsageError
from rosie_cli.events import AgentSaid, Event, ExperimenterDid, QuestionKind, TaskEnded, TaskStarted
from rosie_cli.faces import trace
from rosie_cli.faces.render import (
    MAX_EXAMPLES,
    THEME,
    StyleName,
    beliefs_table,
    error_text,
    event_text,
    render_error,
    render_events,
    stack_table,
    tasks_table,
    tcn_view,
)
from rosie_cli.session import Session

if TYPE_CHECKING:
    from conftest import Recorder

MOVE = "Move the fork onto the table."
MOVE_GOAL = "The only goal is that the fork is on the table."


def teach_move(session: Session) -> list[Event]:
    return session.say(MOVE) + session.say(MOVE_GOAL)


def teach_discard(session: Session) -> None:
    for line in ("Discard the blue cup.", "The goal is that the cup is in the garbage.",
                 "You are done."):
        session.say(line)


def test_theme_defines_every_style_name() -> None:
    for name in StyleName:
        assert name.value in THEME.styles, name


def test_events_render_as_their_trace_lines(session: Session, recorder: Recorder) -> None:
    events = teach_move(session)
    render_events(recorder.console, events)
    assert recorder.lines() == trace.lines(events)
    assert 'R: "I\'m ready for a new task."' in recorder.lines()


def test_verbose_lines_only_when_asked(session: Session, recorder: Recorder,
                                       new_recorder: type[Recorder]) -> None:
    events = teach_move(session)
    render_events(recorder.console, events)
    assert not any(line.startswith("###") for line in recorder.lines())
    loud = new_recorder()
    render_events(loud.console, events, verbose=True)
    assert loud.lines() == trace.lines(events, verbose=True)
    assert any(line.startswith("### learned") for line in loud.lines())


def test_speakers_and_tasks_are_styled_apart(session: Session) -> None:
    events = session.say(MOVE)
    styles = {type(e).__name__: str(event_text(e).style) for e in events}  # type: ignore[union-attr]
    assert styles == {"InstructorSaid": StyleName.INSTRUCTOR, "TaskStarted": StyleName.TASK,
                      "AgentSaid": StyleName.AGENT_QUESTION}
    statement = event_text(AgentSaid("I'm ready for a new task."))
    question = event_text(AgentSaid("What next?", QuestionKind.NEXT_SUBTASK))
    assert statement is not None and question is not None
    assert statement.style != question.style
    failed = event_text(TaskEnded(1, "pick-up1(gray fork)", failed=True))
    assert failed is not None and failed.style == StyleName.TASK_FAILED
    assert failed.plain == "  < pick-up1(gray fork) (failed)"
    started = event_text(TaskStarted(2, "approach1(table)"))
    assert started is not None and started.plain == "    > approach1(table)"


def test_experimenter_line_shows_what_happened() -> None:
    text = event_text(ExperimenterDid("place fork1 on counter1", "placed fork1 on counter1"))
    assert text is not None
    assert text.plain == "! place fork1 on counter1  (placed fork1 on counter1)"


def test_error_marks_the_offending_word(session: Session, recorder: Recorder) -> None:
    with pytest.raises(InputError) as caught:
        session.say("Move the zork onto the table.")
    error = caught.value
    render_error(recorder.console, error)
    lines = recorder.lines()
    assert lines[0] == 'I don\'t know the word "zork".'
    assert lines[1] == "  Move the zork onto the table."
    assert lines[2] == "           ^^^^"
    assert error.hint and error.hint in recorder.text
    assert all(example in recorder.text for example in error.examples[:MAX_EXAMPLES])
    marked = [span for span in error_text(error).spans if span.style == StyleName.ERROR_MARK]
    words = [error_text(error).plain[s.start:s.end] for s in marked]
    assert "zork" in words


def test_error_shows_at_most_three_examples(recorder: Recorder) -> None:
    examples = tuple(f"Open the fridge {n}." for n in range(5))
    render_error(recorder.console, InputError("no", text="x y", examples=examples))
    assert [ex for ex in examples if ex in recorder.text] == list(examples[:MAX_EXAMPLES])
    assert recorder.lines()[1] == "  x y"


def test_error_without_input_is_message_and_hint(recorder: Recorder) -> None:
    render_error(recorder.console, UsageError("no knowledge file", hint="give one"))
    assert recorder.lines() == ["no knowledge file", "give one"]


def _plain(renderable: RenderableType) -> str:
    console = Console(file=io.StringIO(), width=80)
    console.print(renderable)
    assert isinstance(console.file, io.StringIO)
    return console.file.getvalue()


def test_beliefs_table(session: Session) -> None:
    out = _plain(beliefs_table(session.beliefs()))
    for column in ("entity", "description", "where", "state"):
        assert column in out
    assert "gray fork" in out and "e5 fork1" in out and "on(table)" in out


def test_beliefs_table_fits_80_columns_and_shows_states_not_categories(
        session: Session) -> None:
    out = _plain(beliefs_table(session.beliefs()))
    lines = out.splitlines()
    assert max(len(line.rstrip()) for line in lines) <= 80
    assert "not-grabbed" in out and "utensil" not in out and "grabbable" not in out
    # a row takes at most three lines (the states wrap at word boundaries, never mid-word)
    assert len(lines) <= 4 + 3 * len(session.beliefs())
    assert "not-reach\n" not in out


def test_tasks_table_shows_learned_tasks(session: Session) -> None:
    teach_move(session)
    out = _plain(tasks_table(session.tasks()))
    move = next(line for line in out.splitlines() if "move1" in line)
    assert "learned" in move
    assert "innate" in next(line for line in out.splitlines() if "pick-up1" in line)


def test_stack_table_while_the_agent_waits(session: Session) -> None:
    session.say(MOVE)
    out = _plain(stack_table(session.stack()))
    assert "move1(gray fork, on1(table))" in out and "move1start" in out


def test_tcn_view_of_a_learned_task(session: Session) -> None:
    teach_move(session)
    lines = [line.rstrip() for line in _plain(tcn_view(session.tcn("move"))).splitlines()]
    assert lines[0] == "move1  (learned task 'move')"
    assert "  $1  an object, explicit (arg1)" in lines
    assert "  $2  a relation, explicit (arg2)" in lines
    assert "  goal1 (move1goal1): achieve: $2($1, $3)" in lines
    graph = lines[lines.index("goal graph"):lines.index("subtasks")]
    assert graph.index("  start") < graph.index("    next -> goal1") < graph.index(
        "    next -> terminal") < graph.index("  terminal")


def test_tcn_view_shows_implicit_slot_default(session: Session) -> None:
    teach_discard(session)
    out = _plain(tcn_view(session.tcn("discard1")))
    assert "$2  an object, implicit, default 'garbage'" in out
    assert "achieve: in($1, $2)" in out


def test_tcn_view_shows_conditions_and_subtasks(session: Session) -> None:
    put_down = _plain(tcn_view(session.tcn("put-down")))
    assert "next -> goal1 if ^arg2(?r,?d)" in put_down
    assert "next -> goal2 if not ^arg2(?r,?d)" in put_down
    face = _plain(tcn_view(session.tcn("face")))
    assert "execute subtask1: !face($1)" in face and "subtask1: !face($1)  (of goal1)" in face


def test_event_text_is_rich_text(session: Session) -> None:
    assert all(isinstance(event_text(e), Text) for e in session.say(MOVE))
