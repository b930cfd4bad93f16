"""To-do lists (ch. 8.2.1): "Complete the following tasks." opens one goal node whose tasks,
given one by one, are done in any order; "End of list." (or "You are done.") closes it. Taught
in the annex with tasks of our own; the list runs again with no question."""

from __future__ import annotations

import pytest

from rosie_cli.errors import DialogueError
from rosie_cli.events import AgentSaid, Event, QuestionKind, TaskStarted
from rosie_cli.session import Session
from rosie_cli.tasks.tcn import NodeKind

LIST = ("Tidy the hallway.", "Complete the following tasks.", "Open the door.", "Scan.")




def said(events: list[Event]) -> list[AgentSaid]:
    return [e for e in events if isinstance(e, AgentSaid)]


def teach(session: Session) -> None:
    for line in LIST:
        session.say(line)
    session.say("End of list.")
    session.say("You are done.")


def test_a_list_is_one_composite_goal_of_its_tasks(annex: Session) -> None:
    events = annex.say("Tidy the hallway.")
    events = annex.say("Complete the following tasks.")
    assert [e.question for e in said(events)] == [QuestionKind.LIST_ITEM]
    events = annex.say("Open the door.")
    assert "open1(door)" in [e.label for e in events if isinstance(e, TaskStarted)]
    assert said(events)[-1].question is QuestionKind.LIST_ITEM
    annex.say("Scan.")
    events = annex.say("End of list.")
    assert said(events)[-1].question is QuestionKind.NEXT_GOAL_OR_SUBTASK
    annex.say("You are done.")
    tidy = annex.tcn("tidy")
    (goal,) = tidy.nodes_of(NodeKind.GOAL)
    assert tidy.composite(goal)
    assert [tidy.subtask(s).task for s in tidy.steps(goal)] == ["open1", "scan1"]


def test_taught_once_the_list_runs_again_without_a_question(annex: Session) -> None:
    teach(annex)
    annex.experiment("close door1")
    events = annex.say("Tidy the hallway.")
    labels = [e.label for e in events if isinstance(e, TaskStarted)]
    assert "open1(door)" in labels and "scan1()" in labels
    assert [e.question for e in said(events) if e.question] == []
    assert not annex.waiting


def test_an_empty_list_cannot_be_closed(annex: Session) -> None:
    annex.say("Tidy the hallway.")
    annex.say("Complete the following tasks.")
    with pytest.raises(DialogueError, match="no task yet"):
        annex.say("End of list.")
    assert annex.waiting  # still asking for the first task


@pytest.mark.parametrize("line", ["Complete the following tasks.", "End of list."])
def test_a_list_outside_a_task_is_refused(annex: Session, line: str) -> None:
    with pytest.raises(DialogueError, match="not learning a task"):
        annex.say(line)


def test_the_end_of_a_list_that_was_never_opened(annex: Session) -> None:
    annex.say("Tidy the hallway.")
    with pytest.raises(DialogueError):
        annex.say("End of list.")


def test_a_goal_is_not_a_task_of_the_list(annex: Session) -> None:
    annex.say("Tidy the hallway.")
    annex.say("Complete the following tasks.")
    with pytest.raises(DialogueError, match="next task of the list"):
        annex.say("The goal is that the door is open.")


@pytest.mark.parametrize("opening", ["Do the following tasks.", "Perform the following steps."])
def test_other_words_for_a_list(annex: Session, opening: str) -> None:
    annex.say("Tidy the hallway.")
    events = annex.say(opening)
    assert said(events)[-1].question is QuestionKind.LIST_ITEM
