"""Branches of the goal graph (ch. 9.4.3, Fig. 9.2-9.5, Table 9.6; beyond it, 9.7): conditional
goals and steps given at a decision point put their conditions on the edge into a new node; a
temporary branch merges back through a join node, "first" splits for good, "only" ends the task;
"Otherwise, ..." fills the else branch, "Otherwise, if ..." chains another branch."""

from __future__ import annotations

import pytest

from rosie_cli.errors import InputError
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.branches import decision_of
from rosie_cli.tasks.tcn import START, TERMINAL, TaskConceptNetwork
from tests.events import said, started


def edges(tcn: TaskConceptNetwork, node: str) -> list[tuple[str, bool]]:
    """Where ``node`` leads, and whether the edge has a condition."""
    return [(target, bool(condition)) for target, condition in tcn.successors(node)]


def new_task(session: Session, line: str) -> None:
    if said(session.say(line))[-1].endswith("Is it a new task?"):
        session.say("Yes.")
    assert session.waiting  # "What is the next goal or subtask of ...?"


def test_store_with_three_branches(kitchen: Session) -> None:
    kitchen.say("Store the fork.")
    kitchen.say("If the fork is a utensil, then the only goal is that the fork is in the drawer.")
    kitchen.say("Store the soda.")
    assert kitchen.waiting  # the utensil edge does not fit a soda: a new branch
    kitchen.say("If the soda is a drink, then the only goal is that the soda is in the fridge.")
    kitchen.say("Store the apple.")
    kitchen.say("The only goal is that the apple is in the pantry.")
    store = kitchen.tcn("store")
    assert edges(store, START) == [("goal1", True), ("goal2", True), ("goal3", False)]
    assert all(edges(store, goal) == [(TERMINAL, False)] for goal in ("goal1", "goal2", "goal3"))
    assert [c for _, c in store.successors(START)][:2] == [["utensil($1)"], ["drink($1)"]]
    # a conditioned edge is preferred over the default one, with no question
    events = kitchen.say("Store the spoon.")
    assert not kitchen.waiting and "put-down1(gray spoon, in1(drawer))" in started(events)
    events = kitchen.say("Store the ketchup.")
    assert not kitchen.waiting and "put-down1(red ketchup, in1(pantry))" in started(events)


def test_a_temporary_branch_merges_back(kitchen: Session) -> None:
    new_task(kitchen, "Prepare the kitchen.")
    events = kitchen.say("If the fridge is closed, then open the fridge.")
    assert "open1(fridge)" in started(events)
    kitchen.say("Pick up the soda.")
    kitchen.say("You are done.")
    prepare = kitchen.tcn("prepare")
    (branch, _), (join, _) = edges(prepare, START)
    assert edges(prepare, START) == [(branch, True), (join, False)]
    assert edges(prepare, branch) == [(join, False)] and decision_of(prepare, join) == START
    assert prepare.steps(branch) and not prepare.steps(join)
    kitchen.experiment("place soda1 on table1")
    events = kitchen.say("Prepare the kitchen.")  # the fridge is open: the else branch
    assert not kitchen.waiting
    assert "open1(fridge)" not in started(events) and "pick-up1(blue soda)" in started(events)
    kitchen.experiment("close fridge1")
    kitchen.experiment("place soda1 on table1")
    kitchen.say("Scan.")  # the agent knows the fridge is closed only when it sees it
    events = kitchen.say("Prepare the kitchen.")
    assert "open1(fridge)" in started(events) and not kitchen.waiting


def test_a_condition_that_does_not_hold_is_noted_and_the_task_goes_on(kitchen: Session) -> None:
    new_task(kitchen, "Prepare the kitchen.")
    events = kitchen.say("If the fridge is open, then close the fridge.")
    assert "close1(fridge)" not in started(events)
    assert said(events)[:2] == ["Okay.", "What is the next goal or subtask of prepare?"]


def test_first_makes_a_permanent_split(kitchen: Session) -> None:
    new_task(kitchen, "Prepare the kitchen.")
    kitchen.say("If the fridge is closed, then first open the fridge.")
    kitchen.say("Pick up the soda.")
    kitchen.say("You are done.")
    prepare = kitchen.tcn("prepare")
    assert edges(prepare, START) == [("goal1", True)]  # no else branch, no join
    assert edges(prepare, "goal1") == [("goal2", False)]
    kitchen.experiment("place soda1 on table1")
    kitchen.say("Prepare the kitchen.")  # open: no way on from the start
    assert kitchen.waiting
    events = kitchen.say("Otherwise, pick up the soda.")
    assert "pick-up1(blue soda)" in started(events)
    assert edges(prepare, START) == [("goal1", True), ("goal3", False)]


def test_otherwise_fills_the_else_branch(kitchen: Session) -> None:
    new_task(kitchen, "Check the fridge.")
    kitchen.say("If the fridge is open, then close the fridge.")  # it is closed: noted
    events = kitchen.say("Otherwise, open the fridge.")  # the way the task came: done now
    assert "open1(fridge)" in started(events)
    kitchen.say("You are done.")
    check = kitchen.tcn("check")
    join = next(n for n in check.graph if decision_of(check, n) == START)
    assert edges(check, START) == [("goal1", True), ("goal3", False)]
    assert edges(check, "goal1") == [(join, False)] == edges(check, "goal3")
    events = kitchen.say("Check the fridge.")  # open now: the conditioned branch
    assert "close1(fridge)" in started(events) and "open1(fridge)" not in started(events)
    events = kitchen.say("Check the fridge.")  # closed: the else branch
    assert "open1(fridge)" in started(events) and not kitchen.waiting


def test_an_else_if_chain(kitchen: Session) -> None:
    new_task(kitchen, "Check the kitchen.")
    kitchen.say("If the fridge is open, then close the fridge.")
    events = kitchen.say("Otherwise, if the drawer is closed, then open the drawer.")
    assert "open1(drawer)" in started(events)
    kitchen.say("You are done.")
    check = kitchen.tcn("check")
    targets = edges(check, START)
    assert sorted(c for _, c in targets) == [False, True, True]  # two branches, the default
    join = next(t for t, c in targets if not c)
    assert decision_of(check, join) == START
    assert all(edges(check, t) == [(join, False)] for t, c in targets if c)
    kitchen.experiment("open fridge1")
    kitchen.say("Scan.")
    events = kitchen.say("Check the kitchen.")  # both hold: the first branch
    assert "close1(fridge)" in started(events) and "open1(drawer)" not in started(events)


def test_a_conditional_end_finishes_the_task(kitchen: Session) -> None:
    new_task(kitchen, "Check the fridge.")
    events = kitchen.say("If the fridge is open, then finish the task.")
    assert said(events)[0] == "Okay." and kitchen.waiting
    kitchen.say("Open the fridge.")
    kitchen.say("You are done.")
    check = kitchen.tcn("check")
    assert edges(check, START) == [("goal1", False), (TERMINAL, True)]
    events = kitchen.say("Check the fridge.")  # open now: it ends at once
    assert started(events) == ["check1(fridge)"] and not kitchen.waiting


def test_knowledge_with_branches_is_saved_and_read(kitchen: Session, tmp_path) -> None:
    new_task(kitchen, "Check the fridge.")
    kitchen.say("If the fridge is open, then close the fridge.")
    kitchen.say("Otherwise, open the fridge.")
    kitchen.say("You are done.")
    path = kitchen.save(tmp_path / "k.json")
    again = Session(SessionConfig(knowledge=path))
    try:
        check = again.tcn("check")
        assert edges(check, START) == edges(kitchen.tcn("check"), START)
        events = again.say("Check the fridge.")
        assert "open1(fridge)" in started(events) and not again.waiting
    finally:
        again.close()


@pytest.mark.parametrize("line", ["Otherwise, scan.", "Otherwise, you are done."])
def test_otherwise_with_no_conditional(kitchen: Session, line: str) -> None:
    new_task(kitchen, "Check the fridge.")
    with pytest.raises(InputError, match="Otherwise than what"):
        kitchen.say(line)
    assert kitchen.waiting  # still asking; nothing learned
    assert kitchen.tcn("check").successors(START) == []


@pytest.mark.parametrize("line", [
    "If the fork is a utensil, then the only goal is that the fork is in the drawer.",
    "Otherwise, scan.", "If the fridge is open, then finish the task."])
def test_branches_when_no_task_is_being_learned(kitchen: Session, line: str) -> None:
    with pytest.raises(InputError, match="not learning a task"):
        kitchen.say(line)


def test_a_negated_category_and_emptiness_as_conditions(kitchen: Session) -> None:
    """Table 9.4: negation ("if the fork is not a utensil") and emptiness ("if the table is
    empty": nothing at all is on it) are tested as they are believed."""
    kitchen.say("Scan.")  # the agent sees what is on the table
    new_task(kitchen, "Inspect the kitchen.")
    events = kitchen.say("If the fork is not a utensil, then pick up the fork.")
    assert "pick-up1(gray fork)" not in started(events) and said(events)[0] == "Okay."
    events = kitchen.say("If the table is empty, then pick up the fork.")
    assert "pick-up1(gray fork)" not in started(events)  # the apple, the cup... are on it
    events = kitchen.say("If nothing is in the sink, then pick up the fork.")
    assert "pick-up1(gray fork)" in started(events)
    inspect = kitchen.tcn("inspect")
    conditions = [d["condition"] for _, _, d in inspect.graph.edges(data=True)
                  if d.get("condition")]  # each at the join the last one left
    assert ["not utensil($2)"] in conditions
    assert any(c[0].startswith("not on(?any,") for c in conditions)
    with pytest.raises(InputError, match="nothing at all"):
        kitchen.say("If no forks are on the table, then scan.")
