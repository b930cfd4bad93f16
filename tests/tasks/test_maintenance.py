"""Maintenance goals (ch. 8.1.2): "always" makes a goal one to keep. While it holds the agent
waits for the instructor or the world; when the experimenter undoes it, the agent acts again
in the same turn (one perceptual update); it ends on "You are done.", on its until clause or
when its time is up. Tested in our own annex (other rooms, a closed door, other people) and
the office, with wordings of our own."""

from __future__ import annotations

import pytest

from rosie_cli.errors import DialogueError, InputError
from rosie_cli.events import TaskEnded
from rosie_cli.session import Session
from rosie_cli.tasks.tcn import TERMINAL, GoalMode, NodeKind
from tests.events import said, started


def test_a_door_kept_open_is_opened_again_until_the_lecture_is_over(annex: Session) -> None:
    annex.say("Watch the door until the lecture is over.")
    events = annex.say("The goal is that the door is always open.")
    assert "open1(door)" in started(events)
    assert said(events)[-1] == "I'll keep it so until the lecture is over."
    watch = annex.tcn("watch")
    goal = next(watch.nodes_of(NodeKind.GOAL))
    assert watch.mode(goal) is GoalMode.MAINTAIN
    events = annex.experiment("close door1")  # undone: it acts in the same turn
    assert "open1(door)" in started(events)
    assert annex.waiting
    events = annex.say("The lecture is over.")
    assert any(isinstance(e, TaskEnded) and e.label.startswith("watch1") for e in events)
    assert said(events)[-1] == "I'm ready for a new task."


def test_you_are_done_ends_it_and_is_learned_as_the_goals_end(annex: Session) -> None:
    annex.say("Keep the door open.")
    annex.say("The goal is that the door is always open.")
    events = annex.say("You are done.")
    assert said(events)[-1] == "I'm ready for a new task."
    keep = annex.tcn("keep")
    goal = next(keep.nodes_of(NodeKind.GOAL))
    assert [target for target, _ in keep.successors(goal)] == [TERMINAL]
    annex.experiment("close door1")  # nothing is kept now: the agent does nothing
    assert not annex.waiting
    events = annex.say("Keep the door open.")  # again: no question, kept until told
    assert "What is the next goal" not in " ".join(said(events))
    assert annex.waiting and said(events)[-1].startswith("I'll keep it so")


def test_a_goal_that_holds_is_kept_without_acting(annex: Session) -> None:
    annex.say("Keep the door closed.")
    events = annex.say("The goal is that the door is always closed.")
    assert started(events) == [] and annex.waiting
    events = annex.experiment("place mug1 on table1")  # nothing it keeps changed
    assert started(events) == [] and said(events) == []


def test_a_duration_ends_in_simulated_time(annex: Session) -> None:
    annex.say("Observe the door for two minutes.")
    annex.say("The only goal is that the door is always visible.")
    assert annex.waiting
    annex.experiment("wait 60")
    assert annex.waiting
    events = annex.experiment("wait 70")
    assert said(events)[-1] == "I'm ready for a new task." and not annex.waiting


def test_stop_while_keeping(annex: Session) -> None:
    annex.say("Keep the door closed.")
    annex.say("The goal is that the door is always closed.")
    events = annex.say("Stop.")
    assert said(events) == ["I stopped."] and not annex.waiting and annex.stack() == []


@pytest.mark.parametrize("sentence", [
    "Pick up the fork.",
    "The goal is that the fork is on the table.",
])
def test_other_instructions_while_keeping_are_refused(annex: Session, sentence: str) -> None:
    annex.say("Keep the door closed.")
    annex.say("The goal is that the door is always closed.")
    with pytest.raises(DialogueError, match="You are done"):
        annex.say(sentence)
    assert annex.waiting  # still keeping


@pytest.mark.parametrize("sentence", [
    "Scan until the fork is always visible.",
    "The fork is always on the table.",
])
def test_always_where_it_means_nothing(annex: Session, sentence: str) -> None:
    with pytest.raises(InputError):
        annex.say(sentence)


def test_a_told_event_is_only_of_an_event(annex: Session) -> None:
    with pytest.raises(DialogueError, match="event"):
        annex.say("The fork is over.")


def test_a_duration_out_of_range_is_refused(annex: Session) -> None:
    with pytest.raises(DialogueError, match="60 minutes"):
        annex.say("Observe the mug for 90 minutes.")


def test_follow_is_innate_and_goes_after_someone_who_moves(annex: Session) -> None:
    follow = annex.tcn("follow")
    (goal,) = follow.nodes_of(NodeKind.GOAL)
    assert follow.innate and follow.mode(goal) is GoalMode.MAINTAIN
    events = annex.say("Follow Dana.")
    assert annex.waiting and said(events)[-1].startswith("I'll keep it so")
    events = annex.experiment("move dana1 wp02")  # elsewhere in the hallway
    assert "approach1(dana)" in started(events)
    assert said(events)[-1].startswith("I'll keep it so")
    events = annex.say("You are done.")
    assert said(events)[-1] == "I'm ready for a new task."


def test_an_end_clause_it_was_not_taught_with_ends_a_taught_task(annex: Session) -> None:
    annex.say("Keep the door open.")
    annex.say("The goal is that the door is always open.")
    annex.say("You are done.")
    events = annex.say("Keep the door open until the lecture is over.")
    assert "What is the next goal" not in " ".join(said(events)) and annex.waiting
    assert said(events)[-1] == "I'll keep it so until the lecture is over."
    events = annex.say("The lecture is over.")
    assert said(events)[-1] == "I'm ready for a new task." and not annex.waiting
