"""faces/graph.py: the goal graph drawn as boxes and arrows, into an 80-column console."""

from __future__ import annotations

import pytest
from conftest import Recorder
from goal_graphs import (
    MOVE_PROCEDURE,
    SERVE_TEACHING,
    every_kind,
    ladder,
    loop_without_exit,
    many_branches,
    teach,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from rosie_cli.faces.graph import MAX_DEPTH, goal_graph
from rosie_cli.memory.facts import Fact
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import START, TERMINAL, TaskConceptNetwork


def drawn(recorder: Recorder, tcn: TaskConceptNetwork) -> list[str]:
    recorder.console.print(goal_graph(tcn))
    lines = recorder.lines()
    assert all(len(line) <= 80 for line in lines), max(lines, key=len)
    return lines


def box(lines: list[str], title: str) -> list[str]:
    """The lines of the box whose top border starts with ``title``, inside its borders."""
    top = next(i for i, line in enumerate(lines) if f"╭─ {title} " in line)
    left = lines[top].index(f"╭─ {title} ")
    right = lines[top].index("╮", left)
    bottom = next(i for i in range(top, len(lines)) if lines[i][left:left + 1] == "╰")
    return [line[left + 1:right].strip() for line in lines[top + 1:bottom]]


def test_every_kind_of_goal_in_its_box(recorder: Recorder) -> None:
    lines = drawn(recorder, every_kind())
    assert lines[0] == "guide1  goal graph of the learned task 'guide'"
    assert lines[1] == "slots: $1 object (arg1); $2 drawer (implicit); $3 answer (implicit)"
    assert lines[2:5] == ["╔═══════╗", "║ start ║", "╚═══════╝"]
    assert box(lines, "goal1 · achieve") == ["in($1, $2)", "and closed($2)"]
    assert box(lines, "goal2 · maintain") == ["closed($1)"]
    assert box(lines, "goal3 · execute subtask1") == ["pick-up1($1)"]
    assert box(lines, "goal4 · all of, any order") == ["• open1($1)", "• press1($2)"]
    assert box(lines, "goal5 · avoid") == ["no ?any with on(every object, $2)"]
    assert box(lines, "goal6 · execute in order") == ["1. say1($3)", "2. go-to1($2)"]
    assert "║ terminal ║" in lines


def test_the_nodes_follow_the_edges_and_each_is_drawn_once(recorder: Recorder) -> None:
    lines = drawn(recorder, every_kind())
    order = [next(i for i, line in enumerate(lines) if name in line)
             for name in ("║ start ║", "goal1 ·", "goal2 ·", "goal4 ·", "goal5 ·",
                          "║ terminal ║", "not reached from start:", "goal6 ·")]
    assert order == sorted(order)
    for name in ("goal1 ·", "goal2 ·", "goal3 ·", "goal4 ·", "goal5 ·", "goal6 ·",
                 "║ terminal ║"):
        assert sum(name in line for line in lines) == 1, name


def test_a_fork_side_by_side_meets_again(recorder: Recorder) -> None:
    lines = drawn(recorder, every_kind())
    fork = next(i for i, line in enumerate(lines) if "if answered($3)" in line)
    assert lines[fork - 1].startswith("  ├──") and lines[fork - 1].endswith("╮")
    assert lines[fork].split() == ["│", "if", "answered($3)", "│", "if", "not", "answered($3)"]
    assert lines[fork + 1].split() == ["▼", "▼"]
    assert "goal2 · maintain" in lines[fork + 2] and "goal3 · execute" in lines[fork + 2]
    meet = next(i for i in range(fork, len(lines)) if lines[i].startswith("  ├──"))
    assert lines[meet].endswith("╯") and set(lines[meet][3:-1]) == {"─"}
    assert lines[meet + 1] == "  ▼" and "goal4 · all of, any order" in lines[meet + 2]


def test_a_loop_is_drawn_as_a_back_edge(recorder: Recorder) -> None:
    lines = drawn(recorder, every_kind())
    back = next(i for i, line in enumerate(lines) if "back to goal1" in line)
    assert lines[back - 1].split()[:4] == ["│", "if", "not", "done($1)"]
    assert lines[back].startswith("  ╰─▶ back to goal1")


def test_a_loop_with_no_way_out_ends_the_drawing(recorder: Recorder) -> None:
    lines = drawn(recorder, loop_without_exit())
    assert lines[-1].split() == ["╰─▶", "back", "to", "goal1", "╰─▶", "back", "to", "goal2"]
    assert "if busy(wp2)" in lines[-2]
    assert sum("goal2 ·" in line for line in lines) == 1


@pytest.mark.parametrize("count", [4, 5])
def test_many_branches_go_one_under_another(recorder: Recorder, count: int) -> None:
    lines = drawn(recorder, many_branches(count))
    heads = [line for line in lines if "─▶ goal" in line]
    assert heads == [f"  ├─▶ goal{i} if colour($1, colour{i})" for i in range(1, count + 1)]
    assert lines[-5:] == ["  │", "  ▼", "╔══════════╗", "║ terminal ║", "╚══════════╝"]
    assert box(lines, "goal1 · achieve") == ["in($1, bin1)"]


def test_three_branches_still_side_by_side(recorder: Recorder) -> None:
    lines = drawn(recorder, many_branches(3))
    assert any(line.count("╭─ goal") == 3 for line in lines)


def test_forks_nested_too_deep_are_drawn_further_down(recorder: Recorder) -> None:
    lines = drawn(recorder, ladder(MAX_DEPTH + 3))
    assert any("goal6 (drawn" in line for line in lines)
    continued = lines.index("goal6, continued:")
    assert any("goal6 · achieve" in line for line in lines[continued:])
    assert any("back to start" in line for line in lines[continued:])
    assert sum("goal6 ·" in line for line in lines) == 1


def test_long_content_wraps_inside_its_box(recorder: Recorder) -> None:
    tcn = TaskConceptNetwork("tidy1", "tidy")
    long = Fact("arranged-neatly-by-size-and-colour", tuple(f"$arg{i}" for i in range(12)))
    tcn.add_next(tcn.add_goal(START, (long, long)), TERMINAL)
    lines = drawn(recorder, tcn)
    inside = box(lines, "goal1 · achieve")
    assert len(inside) > 2
    top = next(i for i, line in enumerate(lines) if "goal1 ·" in line)
    assert all(line.startswith("│") and line.endswith("│")
               for line in lines[top + 1:top + 1 + len(inside)])


def test_a_narrow_console_still_fits(new_recorder: type[Recorder]) -> None:
    narrow = new_recorder()
    narrow.console.width = 40
    narrow.console.print(goal_graph(every_kind()))
    assert max(len(line) for line in narrow.lines()) <= 40
    assert "back to goal1" in narrow.text and "goal5 · avoid" in narrow.text


def test_an_empty_goal_graph(session: Session, recorder: Recorder) -> None:
    session.say("Move the fork onto the table.")  # waiting for its first goal
    lines = drawn(recorder, session.tcn("move"))
    assert lines[-1] == ("move1 has no goals yet: its first goal or step has not been "
                         "taught.")
    assert not any("╔" in line for line in lines)


def test_a_taught_procedure(session: Session, recorder: Recorder) -> None:
    teach(session, MOVE_PROCEDURE)
    lines = drawn(recorder, session.tcn("move"))
    assert box(lines, "goal1 · execute subtask1") == ["pick-up1($1)"]
    assert box(lines, "goal2 · execute subtask2") == ["put-down1($1, $2($3))"]


def test_a_taught_goal_its_condition_and_its_subtasks(recorder: Recorder) -> None:
    office = Session(SessionConfig(world="office"))
    try:
        teach(office, SERVE_TEACHING)
        lines = drawn(recorder, office.tcn("serve"))
    finally:
        office.close()
    assert lines[lines.index("╚═══════╝") + 1] == "  │ if person($1)"
    assert box(lines, "goal1 · achieve") == ["holding($1, $2)",
                                             "subtasks: subtask1, subtask2, subtask3"]
    assert box(lines, "goal2 · execute subtask4") == [
        "remember1($2, preferred drink, $1, permanently)"]


def test_an_innate_fork(session: Session, recorder: Recorder) -> None:
    lines = drawn(recorder, session.tcn("put-down"))
    assert any(line.split() == ["│", "if", "^arg2(?r,?d)", "│", "if", "not", "^arg2(?r,?d)"]
               for line in lines)
    assert box(lines, "goal2 · achieve") == ["not-grabbed($1)"]


@settings(max_examples=150, deadline=None)
@given(st.integers(1, 10).flatmap(lambda n: st.tuples(
    st.just(n), st.lists(st.tuples(st.integers(0, n), st.integers(1, n + 1), st.booleans()),
                         max_size=3 * n))))
def test_any_graph_is_drawn_once_and_fits(shape: tuple[int, list[tuple[int, int, bool]]]) -> None:
    """Random goal graphs, loops and all: the drawing ends, fits 80 columns and shows every
    node once (0 is start, n + 1 terminal)."""
    count, edges = shape
    tcn = TaskConceptNetwork("any1", "any")
    goals = [tcn.add_goal(START, (Fact("p", (str(i),)),)) for i in range(1, count + 1)]
    tcn.graph.remove_edges_from([(START, g) for g in goals[1:]])
    names = [START, *goals, TERMINAL]
    for source, target, conditioned in edges:
        if names[source] != TERMINAL:
            tcn.add_next(names[source], names[target], [f"c{source}_{target}"] * conditioned)
    recorder = Recorder()
    lines = drawn(recorder, tcn)
    for goal in goals:  # its box's title: the name, then its kind where there is room
        assert sum(f"╭─ {goal} " in line for line in lines) == 1, goal
    assert sum("║ start ║" in line for line in lines) == 1
    assert sum("║ terminal ║" in line for line in lines) == (TERMINAL in tcn.graph)
