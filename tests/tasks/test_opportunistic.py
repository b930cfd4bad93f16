"""Opportunistic tasks (ch. 9.4.4): "Whenever you see a stapler, pick it up." is tried at every
decision point of any task, and when the world changes while the agent is idle; it
interrupts the current task, which then resumes, and it is done once for each thing."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, TaskEnded
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.session import Session, SessionConfig
from tests.events import started
from tests.tasks.conftest import ANNEX


@pytest.fixture
def annex() -> Iterator[Session]:  # the robot where the annex starts it (the study)
    made = Session(SessionConfig(world=ANNEX))
    yield made
    made.close()


def test_the_rule_is_about_any_such_thing(annex: Session) -> None:
    events = annex.say("Whenever you see a stapler, pick it up.")
    assert [e.text for e in events if isinstance(e, AgentSaid)] == ["Okay."]
    (rule,) = annex.agent.rules.of_kind(RuleKind.OPPORTUNISTIC)
    assert rule.op is not None and rule.op.task == "pick-up1"
    assert {f.name for f in rule.condition.positive} == {"stapler", "visible"}
    assert all(a.value.startswith("?") for a in rule.op.args)


def test_while_idle_what_appears_is_taken(annex: Session) -> None:
    annex.say("Whenever you see a stapler, pick it up.")
    events = annex.experiment("place stapler1 on table1")  # on the study's table, in view
    assert started(events)[0].startswith("pick-up1(")
    assert "grabbed(stapler1)" in annex.sim.facts() or "holding-object(robot)" in " ".join(
        annex.sim.facts())


def test_it_interrupts_a_task_which_then_resumes() -> None:
    kitchen = Session(SessionConfig())  # the apple is in sight from the start
    try:
        kitchen.say("Whenever you see an apple, pick it up.")
        events = kitchen.say("Scan.")
        assert started(events)[:2] == ["scan1()", "pick-up1(red apple)"]
        ended = [e.label for e in events if isinstance(e, TaskEnded)]
        assert ended[-1] == "scan1()"  # the interrupted task finished last
    finally:
        kitchen.close()


def test_once_for_each_thing(annex: Session) -> None:
    annex.say("Whenever you see a stapler, pick it up.")
    annex.experiment("place stapler1 on table1")
    annex.say("Put down the stapler.")
    events = annex.say("Scan.")
    assert not any(label.startswith("pick-up1(") for label in started(events))


def test_a_condition_about_nothing(annex: Session) -> None:
    with pytest.raises(InputError):
        annex.say("Whenever nothing is visible, scan.")


def test_a_task_not_taught_yet_cannot_be_done_whenever(annex: Session) -> None:
    with pytest.raises(InputError, match="teach me first"):
        annex.say("Whenever you see a stapler, clean it.")
    assert not annex.agent.rules.of_kind(RuleKind.OPPORTUNISTIC)
