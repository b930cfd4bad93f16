"""Branches of several steps that rejoin (beyond the dissertation, 9.7, Fig. 9.12): "If C, then
do the following tasks." ... "Otherwise." ... "End of if."; else-if chains of blocks, nested
blocks, a branch not taken learned but not done, and the misuses."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import Event
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.branches import decision_of
from rosie_cli.tasks.tcn import START, TaskConceptNetwork
from tests.events import said, started


@pytest.fixture
def kitchen() -> Iterator[Session]:
    made = Session(SessionConfig())
    yield made
    made.close()


def done(events: list[Event]) -> list[str]:
    """The tasks started, but for the approaches and the put-downs on the way."""
    return [s for s in started(events) if not s.startswith(("approach", "put-down"))]


def edges(tcn: TaskConceptNetwork, node: str) -> list[tuple[str, bool]]:
    return [(target, bool(condition)) for target, condition in tcn.successors(node)]


def split(tcn: TaskConceptNetwork, node: str, *conditioned: bool) -> list[str]:
    """Where ``node`` leads, checking which edges have a condition."""
    assert [c for _, c in edges(tcn, node)] == list(conditioned)
    return [t for t, _ in edges(tcn, node)]


def chain(tcn: TaskConceptNetwork, node: str, steps: int) -> list[str]:
    """The nodes after ``node`` along single edges."""
    out = []
    for _ in range(steps):
        ((node, _),) = edges(tcn, node)
        out.append(node)
    return out


def new_task(session: Session, line: str) -> None:
    if said(session.say(line))[-1].endswith("Is it a new task?"):
        session.say("Yes.")
    assert session.waiting


def say_all(session: Session, lines: list[str]) -> list[Event]:
    events: list[Event] = []
    for line in lines:
        events += session.say(line)
    return events


def test_then_and_else_blocks_taken_then(kitchen: Session) -> None:
    new_task(kitchen, "Check the fridge.")
    events = say_all(kitchen, ["If the fridge is closed, then do the following tasks.",
                               "Open the fridge.", "Pick up the soda."])
    assert started(events)[0] == "open1(fridge)" and "pick-up1(blue soda)" in started(events)
    events = say_all(kitchen, ["Otherwise.", "Close the fridge.", "Pick up the fork."])
    assert not started(events) and said(events).count("Okay.") == 3  # learned, not done
    events = say_all(kitchen, ["End of if.", "You are done."])
    check = kitchen.tcn("check")
    then, other = split(check, START, True, False)
    then2, join = chain(check, then, 2)
    assert chain(check, other, 2) == [chain(check, other, 1)[0], join]
    assert decision_of(check, join) == START and not check.steps(join)
    assert [c for _, c in check.successors(START)][0] == ["closed($1)"]
    # the fridge is open now: the else block, with no question
    kitchen.experiment("place soda1 on table1")
    events = kitchen.say("Check the fridge.")
    assert not kitchen.waiting
    assert started(events)[1:] == ["close1(fridge)", "approach1(fridge)", "pick-up1(gray fork)",
                                   "approach1(gray fork)"]
    # closed: the then block
    kitchen.experiment("place fork1 on table1")
    kitchen.say("Scan.")
    events = kitchen.say("Check the fridge.")
    assert not kitchen.waiting and "open1(fridge)" in started(events)
    assert "pick-up1(blue soda)" in started(events) and "close1(fridge)" not in started(events)


def test_a_block_not_taken_is_learned_not_done(kitchen: Session) -> None:
    kitchen.experiment("open fridge1")
    kitchen.say("Scan.")
    new_task(kitchen, "Tidy the kitchen.")
    events = say_all(kitchen, ["If the fridge is closed, then do the following tasks.",
                               "Open the fridge.", "Pick up the soda."])
    assert not started(events) and said(events).count("Okay.") == 3
    kitchen.say("End of if.")  # no else block: the decision point leads to the join
    events = say_all(kitchen, ["Close the fridge.", "You are done."])
    assert "close1(fridge)" in started(events)
    tidy = kitchen.tcn("tidy")
    then, join = split(tidy, START, True, False)
    assert chain(tidy, then, 2)[1] == join and decision_of(tidy, join) == START
    (after,) = split(tidy, join, False)
    assert tidy.steps(after)
    events = kitchen.say("Tidy the kitchen.")  # the fridge is closed now: the block is done
    assert not kitchen.waiting  # (the task looks around before it decides about the fridge)
    assert done(events)[1:] == ["scan1()", "open1(fridge)", "pick-up1(blue soda)",
                                "close1(fridge)"]


def test_an_else_if_chain_of_blocks(kitchen: Session) -> None:
    new_task(kitchen, "Inspect the kitchen.")
    events = say_all(kitchen, ["If the drawer is open, then do the following steps.",
                               "Close the drawer.", "Pick up the fork.",
                               "Otherwise, if the cupboard is closed, then do the following "
                               "tasks.", "Open the cupboard.", "Pick up the fork."])
    assert started(events) == ["open1(cupboard)", "approach1(cupboard)", "pick-up1(gray fork)",
                               "approach1(gray fork)"]  # the first branch does not hold
    events = say_all(kitchen, ["Otherwise.", "Pick up the soda.", "That is the end of the if.",
                               "You are done."])
    assert "pick-up1(blue soda)" not in started(events)
    inspect = kitchen.tcn("inspect")
    first, second, other = split(inspect, START, True, True, False)
    join = chain(inspect, first, 2)[1]
    assert chain(inspect, second, 2)[1] == join and chain(inspect, other, 2)[0] == join
    assert decision_of(inspect, join) == START
    conditions = [c for _, c in inspect.successors(START)][:2]
    assert [c[0].split("(")[0] for c in conditions] == ["open", "closed"]
    events = kitchen.say("Inspect the kitchen.")  # drawer closed, cupboard open: the else
    assert not kitchen.waiting and "pick-up1(blue soda)" in started(events)
    assert "open1(cupboard)" not in started(events)


def test_nested_blocks(kitchen: Session) -> None:
    new_task(kitchen, "Prepare the kitchen.")
    events = say_all(kitchen, [
        "If the fridge is closed, then do the following tasks.", "Open the fridge.",
        "If the drawer is open, then do the following tasks.", "Close the drawer.",
        "End of if.",
        "If the cupboard is closed, then do the following tasks.", "Open the cupboard.",
        "Otherwise.", "Close the cupboard.", "End of if.",
        "Pick up the soda.", "End the branch.", "You are done."])
    assert done(events) == ["open1(fridge)", "open1(cupboard)", "pick-up1(blue soda)"]
    prepare = kitchen.tcn("prepare")
    opened, outer = split(prepare, START, True, False)
    assert decision_of(prepare, outer) == START
    drawer, inner = split(prepare, opened, True, False)  # the inner block, no else
    assert decision_of(prepare, inner) == opened and chain(prepare, drawer, 1) == [inner]
    cupboard, other = split(prepare, inner, True, False)
    second = chain(prepare, cupboard, 1)[0]
    assert decision_of(prepare, second) == inner and chain(prepare, other, 1) == [second]
    soda, end = chain(prepare, second, 2)
    assert end == outer and prepare.steps(soda)


def test_a_nested_block_first_in_a_branch_not_taken(kitchen: Session) -> None:
    """A block as the first step of a branch goes after an empty goal node on the branch's
    edge; inside a branch not taken, nothing is done."""
    kitchen.experiment("open fridge1")
    kitchen.say("Scan.")
    new_task(kitchen, "Clean the kitchen.")
    events = say_all(kitchen, [
        "If the fridge is closed, then do the following tasks.",
        "If the drawer is closed, then do the following tasks.", "Open the drawer.",
        "End of if.", "If the cupboard is closed, then open the cupboard.", "End of if."])
    assert started(events) == ["scan1()"]  # the block taught, it looks before it goes on
    arrange = kitchen.tcn("clean")
    entry, join = split(arrange, START, True, False)
    assert not arrange.steps(entry) and not arrange.predicates(entry)
    drawer, inner = split(arrange, entry, True, False)
    assert decision_of(arrange, inner) == entry
    cupboard, single = split(arrange, inner, True, False)
    assert decision_of(arrange, single) == inner and chain(arrange, single, 1) == [join]
    events = say_all(kitchen, ["Pick up the fork.", "You are done."])
    assert "pick-up1(gray fork)" in started(events)
    kitchen.experiment("close fridge1")
    kitchen.say("Scan.")
    events = kitchen.say("Clean the kitchen.")
    assert not kitchen.waiting
    assert [s for s in done(events) if not s.startswith("view")][1:] == [
        "scan1()", "open1(drawer)", "open1(cupboard)", "pick-up1(gray fork)"]


def test_a_loop_in_a_block_taken(kitchen: Session) -> None:
    new_task(kitchen, "Cook the kitchen.")
    events = say_all(kitchen, ["If the fridge is closed, then do the following tasks.",
                               "Open the fridge.", "Repeat the following tasks twice.",
                               "Turn left.", "Repeat.", "End of if.", "You are done."])
    assert started(events).count("turn1(left)") == 2 and not kitchen.waiting


@pytest.mark.parametrize(("lines", "match"), [
    (["End of if."], "no if to end"),
    (["Otherwise."], "Otherwise than what"),
    (["Otherwise, do the following tasks."], "Otherwise than what"),
    (["If the fridge is closed, then do the following tasks.", "End of if."], "no steps"),
    (["If the fridge is closed, then do the following tasks.", "Otherwise."], "no steps"),
    (["If the fridge is closed, then do the following tasks.", "Open the fridge.",
      "Otherwise.", "Scan.", "Otherwise."], "otherwise already"),
    (["If the fridge is closed, then do the following tasks.", "Open the fridge.",
      "You are done."], "rejoin"),
    (["If the fridge is closed, then do the following tasks.", "Open the fridge.",
      "Repeat the following tasks twice.", "Turn left.", "End of if."], "loop"),
    (["Repeat the following tasks twice.", "If the fridge is closed, then do the following "
      "tasks.", "Open the fridge.", "Repeat."], "not ended"),
])
def test_misuse_is_refused_with_nothing_changed(kitchen: Session, lines: list[str],
                                                match: str) -> None:
    new_task(kitchen, "Check the fridge.")
    say_all(kitchen, lines[:-1])
    before = kitchen.tcn("check").copy()
    with pytest.raises(InputError, match=match) as error:
        kitchen.say(lines[-1])
    assert error.value.examples  # what to say instead
    assert kitchen.waiting  # still asking, nothing learned
    assert sorted(kitchen.tcn("check").graph.edges) == sorted(before.graph.edges)


@pytest.mark.parametrize("line", ["End of if.", "If the fridge is closed, then do the "
                                  "following tasks.", "Otherwise."])
def test_blocks_when_no_task_is_being_learned(kitchen: Session, line: str) -> None:
    with pytest.raises(InputError, match="not learning a task"):
        kitchen.say(line)


def test_the_session_goes_on_after_a_misuse(kitchen: Session) -> None:
    new_task(kitchen, "Check the fridge.")
    kitchen.say("If the fridge is closed, then do the following tasks.")
    with pytest.raises(InputError):
        kitchen.say("End of if.")
    events = say_all(kitchen, ["Open the fridge.", "End of if.", "You are done."])
    assert "open1(fridge)" in started(events) and not kitchen.waiting


def test_a_block_is_kept_in_a_knowledge_file(kitchen: Session, tmp_path: Path) -> None:
    new_task(kitchen, "Check the fridge.")
    say_all(kitchen, ["If the fridge is open, then do the following tasks.", "Close the fridge.",
                      "Otherwise.", "Open the fridge.", "Pick up the soda.", "End of if.",
                      "You are done."])
    path = kitchen.save(tmp_path / "k.json")
    again = Session(SessionConfig(knowledge=path))
    try:
        assert edges(again.tcn("check"), START) == edges(kitchen.tcn("check"), START)
        again.experiment("open fridge1")
        again.say("Scan.")
        events = again.say("Check the fridge.")
        assert "close1(fridge)" in started(events) and not again.waiting
        assert "pick-up1(blue soda)" not in started(events)
    finally:
        again.close()
