"""Composition (ch. 8.4.3, Fig. 8.9): the guide transcript teaches one hierarchy in which a
procedure has a goal-based subtask (serve), a to-do list and a maintenance subtask (follow),
then runs it for Bob with no instructor question. The structure learned is asserted here; the
trace is the golden transcripts/guide/guide.trace."""

from __future__ import annotations

from rosie_cli.events import AgentSaid
from rosie_cli.faces.script import ScriptRunner, read_script
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import START, GoalMode, NodeKind, TaskConceptNetwork
from tests.conftest import TRANSCRIPTS


def chain(tcn: TaskConceptNetwork) -> list[str]:
    out, node = [], START
    while True:
        following = [t for t, _ in tcn.successors(node)]
        if not following or following[0] == "terminal":
            return out
        node = following[0]
        out.append(node)


def test_guide_composes_every_formulation_and_runs_again_without_help() -> None:
    session = Session(SessionConfig(world="guide"))
    try:
        lines = read_script(TRANSCRIPTS / "guide" / "guide.script")
        bob = next(i for i, line in enumerate(lines) if line.text == "Guide Bob.")
        ScriptRunner(session).run(lines[:bob])
        guide = session.tcn("guide")
        steps = [[guide.subtask(s).task for s in guide.steps(g)] for g in chain(guide)]
        assert steps == [["serve1"], ["say1"], ["go-to-location1"], ["say1"] * 3, ["say1"],
                         ["follow1"], ["say1"], ["go-to-location1"]]
        assert [guide.composite(g) for g in chain(guide)].count(True) == 1
        serve, follow = session.tcn("serve"), session.tcn("follow")
        assert serve.mode(chain(serve)[0]) is GoalMode.ACHIEVE and serve.predicates(
            chain(serve)[0])
        (kept,) = follow.nodes_of(NodeKind.GOAL)
        assert follow.mode(kept) is GoalMode.MAINTAIN
        events = []
        for line in lines[bob:]:
            events += session.experiment(line.text) if line.kind.value == "experimenter" \
                else session.say(line.text)
        asked = [e.text for e in events if isinstance(e, AgentSaid) and e.question]
        assert asked == []  # only Bob was asked what he would like
        assert "What drink would you like?" in [e.text for e in events
                                                if isinstance(e, AgentSaid)]
        assert not session.waiting
    finally:
        session.close()
