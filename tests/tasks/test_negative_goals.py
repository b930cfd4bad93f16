"""Negative goals (ch. 8.1.3): "The goal is that no objects are on the table." is taught as an
AVOID goal node, planned for, and learned through the deletions its steps make, so the second
time the task runs with no search and no question. Real session, real kitchen world."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, Event, Searched, TaskStarted
from rosie_cli.faces.dump import tcn_text
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.goaltest import goal_holds
from rosie_cli.tasks.tcn import ANY, GoalMode, NodeKind

CLEAR = ("Clear the table.", "The only goal is that no objects are on the table.")


@pytest.fixture
def kitchen() -> Iterator[Session]:
    s = Session(SessionConfig(seed=0))
    yield s
    s.close()


def say_all(session: Session, *lines: str) -> list[Event]:
    events: list[Event] = []
    for line in lines:
        events += session.experiment(line[1:]) if line.startswith("!") else session.say(line)
    return events


def handle(session: Session, anchor: str) -> str:
    return next(e.handle for e in session.agent.memory.entities() if e.anchor == anchor)


def on(session: Session, surface: str) -> set[str]:
    """The world objects believed on a surface."""
    state = session.agent.memory.state()
    target = handle(session, surface)
    anchors = {e.handle: e.anchor for e in session.agent.memory.entities()}
    return {str(anchors[f.args[0]]) for f in state.named("on") if f.args[1] == target}


def searches(events: list[Event]) -> list[Searched]:
    return [e for e in events if isinstance(e, Searched)]


def questions(events: list[Event]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid) and e.text.endswith("?")]


def test_the_goal_node_is_an_avoid_goal_over_any_object(kitchen: Session) -> None:
    say_all(kitchen, *CLEAR)
    tcn = kitchen.tcn("clear")
    (goal,) = tcn.nodes_of(NodeKind.GOAL)
    assert tcn.mode(goal) is GoalMode.AVOID
    assert tcn.predicates(goal) == (Fact("object", (ANY,)), Fact("on", (ANY, "$1")))
    assert [t for t, _ in tcn.successors(goal)] == ["terminal"]
    assert on(kitchen, "table1") == set()
    assert "  goal1  avoid: no ?any with object(?any) and on(?any, $1)" in tcn_text(tcn)


def test_taught_once_it_clears_other_things_and_surfaces_without_search(
        kitchen: Session) -> None:
    first = say_all(kitchen, *CLEAR)
    assert searches(first), "the first time, the agent plans"
    policies = {r.name for r in kitchen.agent.rules.of_kind(RuleKind.POLICY)
                if r.task == "clear1"}
    assert policies == {"policy*clear1*clear1goal1*pick-up1*1",
                        "policy*clear1*clear1goal1*put-down1*1"}
    second = say_all(kitchen, "!place plate1 on table1", "!place mug1 on table1",
                     "Clear the table.")
    assert on(kitchen, "table1") == set()
    assert searches(second) == [] and questions(second) == []
    picked = [e.label for e in second if isinstance(e, TaskStarted) and "pick-up" in e.label]
    assert len(picked) == 2  # the plate and the mug, nothing else
    third = say_all(kitchen, "Clear the counter.")
    assert on(kitchen, "counter1") == set()
    assert searches(third) == [] and questions(third) == []


def test_a_category_restricts_what_must_not_be_there(kitchen: Session) -> None:
    say_all(kitchen, "!place fork1 in sink1", "Pick up the spoon.", "Put the spoon in the sink.",
            "Empty the sink.", "The only goal is that no forks are in the sink.")
    tcn = kitchen.tcn("empty")
    assert tcn.predicates("goal1") == (Fact("fork", (ANY,)), Fact("in", (ANY, "$1")))
    state = kitchen.agent.memory.state()
    sink = handle(kitchen, "sink1")
    inside = {f.args[0] for f in state.named("in") if f.args[1] == sink}
    assert handle(kitchen, "spoon1") in inside
    assert handle(kitchen, "fork1") not in inside


@pytest.mark.parametrize(("task", "goal", "category", "relation"), [
    ("Clear the table.", "The goal is that nothing is on the table.", "object", "on"),
    ("Empty the counter.", "The goal is that there are no objects on the counter.", "object",
     "on"),
    ("Clear the counter.", "Make sure that there is nothing on the counter.", "object", "on"),
    ("Empty the fridge.", "Make sure that no drinks are in the fridge.", "drink", "in"),
    ("Empty the garbage.", "The goal is that no red apple is in the garbage.", "apple", "in"),
])
def test_paraphrases_teach_the_same_kind_of_node(kitchen: Session, task: str, goal: str,
                                                 category: str, relation: str) -> None:
    say_all(kitchen, task)
    events = kitchen.say(goal)
    assert not [e for e in events if isinstance(e, AgentSaid) and "understand" in e.text]
    tcn = kitchen.tcn(task.split()[0].lower())
    assert tcn.mode("goal1") is GoalMode.AVOID
    predicates = tcn.predicates("goal1")
    assert Fact(category, (ANY,)) in predicates
    assert Fact(relation, (ANY, "$1")) in predicates


def test_a_negative_state_goal_closes_every_door_it_believes_open(kitchen: Session) -> None:
    say_all(kitchen, "!open fridge1", "!open cupboard1", "Clean the kitchen.",
            "The only goal is that no fridges are open.")
    state = kitchen.agent.memory.state()
    assert Fact("closed", (handle(kitchen, "fridge1"),)) in state
    assert Fact("open", (handle(kitchen, "cupboard1"),)) in state  # not a fridge


@pytest.mark.parametrize(("line", "words"), [
    ("The goal is that no objects.", "ends before"),
    ("The goal is that no objects are visible.", "up to what I see"),
    ("The goal is that no table is on the table.", "on itself"),
    ("The goal is that no objects are on the table and the fridge is closed.",
     "a goal of its own"),
    ("The goal is that no blorks are on the table.", "blorks"),
])
def test_misuse_gets_a_clear_message_and_the_session_goes_on(kitchen: Session, line: str,
                                                             words: str) -> None:
    kitchen.say("Clear the table.")
    with pytest.raises(InputError) as refused:
        kitchen.say(line)
    assert words in str(refused.value)
    events = kitchen.say(CLEAR[1])  # the question is still open
    assert on(kitchen, "table1") == set() and not questions(events)


def test_no_outside_a_goal_refers_to_nothing(kitchen: Session) -> None:
    for line in ("No objects are on the table.", "If nothing is on the table, pick up the mug."):
        with pytest.raises(InputError) as refused:
            kitchen.say(line)
        assert "refers to nothing" in str(refused.value) or "right now" in str(refused.value)
    assert on(kitchen, "table1")  # nothing was believed from it


def test_an_avoid_goal_holds_when_nothing_believed_matches() -> None:
    pattern = (Fact("object", (ANY,)), Fact("on", (ANY, "t")))
    seen = State({Fact("object", ("a",)), Fact("on", ("a", "t")), Fact("visible", ("a",))})
    out_of_sight = State({Fact("object", ("a",)), Fact("on", ("a", "t")),
                          Fact("not-visible", ("a",))})
    elsewhere = State({Fact("object", ("a",)), Fact("on", ("a", "c"))})
    assert not goal_holds(pattern, seen, GoalMode.AVOID)
    assert not goal_holds(pattern, out_of_sight, GoalMode.AVOID)  # believed, though unseen
    assert goal_holds(pattern, elsewhere, GoalMode.AVOID)
    assert not goal_holds(pattern, elsewhere)  # as an ACHIEVE goal it would not hold
