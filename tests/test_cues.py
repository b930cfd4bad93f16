"""The experimenter's changes cued on what the agent does (rosie_cli/cues.py): made the moment
a task with that label starts (or ends), once, while the agent goes on; it learns of them only
by perception."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.errors import ExperimenterError
from rosie_cli.events import ExperimenterDid, ExperimenterFailed, TaskEnded, TaskStarted
from rosie_cli.faces.script import ScriptRunner, parse_script
from rosie_cli.session import Session, SessionConfig

GO = "go-to-location1(to1(messhall))"


@pytest.fixture
def barracks() -> Iterator[Session]:
    made = Session(SessionConfig(world="barracks"))
    yield made
    made.close()


def test_a_change_is_made_when_its_task_starts_and_only_once(barracks: Session) -> None:
    barracks.experiment(f"when {GO}: place plate1 on table3")
    barracks.experiment(f"after {GO}: move sentry2 messhall")
    events = barracks.say("Go to the messhall.")
    kinds = [(type(e).__name__, getattr(e, "label", getattr(e, "command", ""))) for e in events
             if isinstance(e, TaskStarted | TaskEnded | ExperimenterDid)]
    assert kinds[:2] == [("TaskStarted", GO), ("ExperimenterDid", "place plate1 on table3")]
    assert kinds[-2:] == [("TaskEnded", GO), ("ExperimenterDid", "move sentry2 messhall")]
    assert barracks.cues.pending == []
    again = barracks.say("Go to the messhall.")
    assert not any(isinstance(e, ExperimenterDid) for e in again)  # once


def test_the_agent_learns_of_a_change_only_by_perception(barracks: Session) -> None:
    """Moved as the robot drives away, the plate is not believed where it went."""
    barracks.say("Go to the messhall.")
    barracks.say("Scan.")
    barracks.experiment("when go-to-location1(to1(motorpool)): place plate1 on counter1")
    barracks.say("Go to the motorpool.")
    assert "on(plate1,counter1)" in barracks.sim.facts()
    state = barracks.agent.memory.state()
    plates = {f.args[0] for f in state if f.name == "plate"}
    counters = {f.args[0] for f in state if f.name == "counter"}
    assert not any(f.name == "on" and f.args[0] in plates and f.args[1] in counters
                   for f in state)


def test_a_change_that_fails_when_it_comes_is_said_and_the_task_goes_on(
        barracks: Session) -> None:
    barracks.experiment("when scan1(): place unicorn1 on table3")
    events = barracks.say("Scan.")
    assert any(isinstance(e, ExperimenterFailed) for e in events) and not barracks.waiting
    assert any(isinstance(e, TaskEnded) and not e.failed for e in events)


@pytest.mark.parametrize("line", ["when : move co1 messhall", "when scan1()",
                                  "after scan1(): "])
def test_a_cue_without_its_label_or_change(barracks: Session, line: str) -> None:
    with pytest.raises(ExperimenterError, match="LABEL: COMMAND"):
        barracks.experiment(line)
    assert barracks.cues.pending == []


def test_a_script_says_which_cued_changes_never_came(barracks: Session) -> None:
    lines = parse_script("!when fly1(): move co1 messhall\nScan.\n")
    trace = ScriptRunner(barracks).run(lines)
    assert trace[-1] == "# the cued change never came: when fly1(): move co1 messhall"


def test_cues_with_one_label_come_one_each_time(barracks: Session) -> None:
    barracks.experiment("when scan1(): place plate1 on table3; move sentry2 messhall")
    barracks.experiment("when scan1(): place plate1 on counter1")
    first = [e.command for e in barracks.say("Scan.") if isinstance(e, ExperimenterDid)]
    second = [e.command for e in barracks.say("Scan.") if isinstance(e, ExperimenterDid)]
    assert first == ["place plate1 on table3", "move sentry2 messhall"]
    assert second == ["place plate1 on counter1"]
