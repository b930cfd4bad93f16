"""The guard demonstration end to end (ch. 10): the prior tasks, the training in one session and
the test in a changed barracks, each from the knowledge of the phase before; their traces are
the golden traces in transcripts/guard/, the learned hierarchy is Fig. 10.10's, and neither the
test nor another variation of it asks the instructor anything but the relieving officer."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import pytest

from rosie_cli.events import AgentSaid, TaskStarted
from rosie_cli.faces.guard import PHASES, WORLD, phase_lines
from rosie_cli.faces.script import LineKind, ScriptLine, ScriptRunner, check, parse_script
from rosie_cli.memory.persistence import Knowledge
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import NodeKind, TaskConceptNetwork

from .conftest import TRANSCRIPTS

GOLDEN = TRANSCRIPTS / "guard"


@dataclass
class Phase:
    trace: list[str]
    knowledge: Knowledge


@pytest.fixture(scope="module")
def phases() -> dict[str, Phase]:
    out: dict[str, Phase] = {}
    knowledge: Knowledge | None = None
    for name in PHASES:
        session = Session(SessionConfig(world=WORLD))
        try:
            if knowledge is not None:
                knowledge.install(session.agent)
            trace = ScriptRunner(session).run(phase_lines(name))
            knowledge = session.knowledge()
            out[name] = Phase(trace, knowledge)
        finally:
            session.close()
    return out


@pytest.mark.parametrize("name", PHASES)
def test_each_phase_matches_its_golden_trace(phases: dict[str, Phase], name: str) -> None:
    differences = check(phases[name].trace, GOLDEN / f"{name}.trace")
    assert differences == [], "\n".join(differences)


def _edges(tcn: TaskConceptNetwork) -> list[tuple[str, str, str]]:
    return [(u, v, " and ".join(d.get("condition") or ()))
            for u, v, d in tcn.graph.edges(data=True) if d.get("kind") == "next"]


def test_the_learned_hierarchy(phases: dict[str, Phase]) -> None:
    knowledge = phases["training"].knowledge
    guard, inspect = knowledge.tcn("guard1"), knowledge.tcn("inspect1")
    assert [op.task for _, op in guard.subtasks()] == [
        "ask1", "remember1", "inspect1", "inspect1", "inspect1", "go-to-location1"]
    # repeat ... until the relieving officer is present: the loop's exit edge
    (repeat,) = [n for n, d in guard.graph.nodes(data=True) if d.get("loop") == "repeat"]
    assert guard.graph.nodes[repeat]["loop_kind"] == "until"
    assert ("goal3", "goal4", "in($4,?here) and current(?here)") in _edges(guard)
    conditions = {c for _, _, c in _edges(inspect) if c}
    assert any("current(" in c and "on(" in c for c in conditions)  # the messhall's plate
    assert any("not in(?any,?here)" in c and "extinguisher" in c for c in conditions)
    assert any("person(?any)" in c for c in conditions)  # the room empty of people
    (listed,) = [n for n in inspect.nodes_of(NodeKind.GOAL) if inspect.composite(n)]
    assert sorted(inspect.subtask(s).task for s in inspect.steps(listed)) == [
        "ensure1", "ensure1", "lock1"]  # the motorpool's to-do list
    assert {"fetch1", "ensure1", "move1", "store1", "raise1"} <= set(knowledge.tasks)


def test_the_opportunistic_proposal_holds_no_entity_of_the_session(
        phases: dict[str, Phase]) -> None:
    (rule,) = [r for r in phases["training"].knowledge.rules
               if r.kind is RuleKind.OPPORTUNISTIC]
    assert rule.op is not None and rule.op.task == "raise1"
    assert {f.name for f in rule.condition.positive} >= {"fire", "visible"}
    assert all(a.value.startswith("?") for a in rule.op.args)
    assert [f.name for f in rule.desired] == ["fire-alarm"]


def _run(session: Session, lines: list[ScriptLine]) -> tuple[list[str], list[str]]:
    """The questions the agent asked, and the tasks it started."""
    asked: list[str] = []
    begun: list[str] = []
    for line in lines:
        events = session.experiment(line.text) if line.kind is LineKind.EXPERIMENTER \
            else session.say(line.text)
        asked += [e.text for e in events if isinstance(e, AgentSaid) and e.question]
        begun += [e.label for e in events if isinstance(e, TaskStarted)]
    return asked, begun


@pytest.fixture
def trained(phases: dict[str, Phase]) -> Iterator[Session]:
    session = Session(SessionConfig(world=WORLD))
    phases["training"].knowledge.install(session.agent)
    yield session
    session.close()


def test_the_test_asks_nothing(trained: Session) -> None:
    """("Who is my relieving officer?" is a step of guard, not a question for help.)"""
    asked, begun = _run(trained, phase_lines("test"))
    assert asked == [] and not trained.waiting
    assert "raise1(fire-alarm)" in begun and begun.count("inspect1(messhall)") == 2
    scene = trained.sim.scene.entities
    assert scene["alarm1"].is_on and scene["truck1"].properties["is-locked"] == "locked"


def test_a_plate_two_condiments_and_a_late_relief_ask_nothing(trained: Session) -> None:
    """Another variation: a plate and a second condiment on the table, and no relieving
    officer for two rounds, then one."""
    asked, begun = _run(trained, parse_script("\n".join([
        "!when inspect1(messhall): place plate1 on table3; place mustard1 on table3",
        "!when inspect1(motorpool): wait 1", "!when inspect1(motorpool): wait 1",
        "!when inspect1(motorpool): move williams1 CO's office",
        "Guard the barracks.", "Officer Williams."])))
    assert asked == [] and not trained.waiting
    assert begun.count("inspect1(messhall)") == 3  # relieved in the third round
    # once per inspect (10.2.4): the plate and one condiment the first time round, the other
    # condiment the next (no plate then: the store step does not hang on the move's branch)
    assert "move1(white plate, in1(sink))" in begun
    assert [b for b in begun if b.startswith("store1")] == ["store1(red ketchup)",
                                                           "store1(yellow mustard)"]
