"""Procedural subgoals where explanation fails (ch. 8.4.2): a subtask the instructor gave that
retrospective learning cannot explain is inserted as a goal of its own before the goal it was
for, so the task does it again with no help; subtasks before it are explained by it. The agent
variant no-subgoals (agent 3) learns nothing of the kind."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.events import AgentSaid, Event
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.innate.base import AgentVariant
from rosie_cli.tasks.tcn import START, NodeKind
from tests.events import started

TEACH = ("Go to the main office.", "Scan.", "Go to the kitchen.", "Serve Alice.",
         "The goal is that Alice is holding the desired drink.",
         "Recall the preferred drink of Alice.", 'Ask Alice "What drink would you like?".',
         "A water.", "Remember the answered drink as the desired drink.", "You are done.")


def office(variant: AgentVariant) -> Session:
    return Session(SessionConfig(world="office", agent=AgentConfig(variant=variant)))


@pytest.fixture
def taught() -> Iterator[Session]:
    made = office(AgentVariant.NORMAL)
    for line in TEACH:
        made.say(line)
    yield made
    made.close()


def questions(events: list[Event]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid) and e.question is not None]


def test_the_recall_no_goal_needs_becomes_a_subgoal_before_the_goal(taught: Session) -> None:
    serve = taught.tcn("serve")
    (first,) = [t for t, _ in serve.successors(START)]
    assert serve.kind(first) is NodeKind.GOAL and not serve.predicates(first)
    (step,) = serve.steps(first)
    assert serve.subtask(step).task == "recall1"
    (then,) = [t for t, _ in serve.successors(first)]
    assert serve.predicates(then)  # the goal that Alice holds the desired drink


def test_serving_another_person_recalls_and_asks_with_no_help(taught: Session) -> None:
    taught.say("Go to the kitchen.")
    events = taught.say("Serve Charlie.")
    labels = started(events)
    assert labels[1:3] == ["recall1(preferred drink, charlie)",
                           "ask1(What drink would you like?, charlie)"]
    assert questions(events) == []  # nothing asked of the instructor
    assert "What drink would you like?" in [e.text for e in events if isinstance(e, AgentSaid)]


def test_agent_3_learns_no_subgoal() -> None:
    session = office(AgentVariant.NO_SUBGOALS)
    try:
        for line in TEACH:
            session.say(line)
        serve = session.tcn("serve")
        goals = list(serve.nodes_of(NodeKind.GOAL))
        assert len(goals) == 1 and serve.predicates(goals[0])
    finally:
        session.close()
