"""The fill experiment (ch. 8.4.2): liquids in the world, press and pour, the grammar of fill,
the fill kitchen as a Rosie map, and ``rosie bench fill`` (small)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import ExperimenterError, InputError, ParseError
from rosie_cli.events import Event, Learned, Note, TaskStarted
from rosie_cli.faces.fill import TESTS, Chooser, FillExperiment
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import Command, Determiner, GoalDescription
from rosie_cli.grammar.parser import SentenceParser as Parser
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.innate.base import AgentVariant
from rosie_cli.world.loaders.info import load_info
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Failure, MotorCommand
from tests.events import said

from .conftest import shared_maps

TRAINING = ("Fill the mug with water.", "The only goal is that the mug contains water.",
            "Pick up the mug.", "Put the mug into the watercooler.",
            "Press the blue button on the watercooler.")


@pytest.fixture
def sim() -> Iterator[Simulation]:
    s = Simulation.load("fill-kitchen")
    yield s
    s.close()


def fill_session(variant: AgentVariant = AgentVariant.NORMAL) -> Session:
    return Session(SessionConfig(world="fill-kitchen", agent=AgentConfig(variant=variant)))


# ---- the world ------------------------------------------------------------------------------
def test_press_fills_the_mug_in_the_cooler_not_one_beside_it(sim: Simulation) -> None:
    sim.experiment("place mug1 in watercooler1")
    sim.experiment("teleport mug2 3.2 4.9 0")  # on the floor beside the cooler
    assert sim.robot.execute(MotorCommand.MOVE_TO, "button1").ok
    result = sim.robot.execute(MotorCommand.PRESS, "button1")
    assert result.ok, result.detail
    facts = sim.facts()
    assert "contains(mug1,water)" in facts and "contains(mug2,water)" not in facts


def test_press_needs_a_button_within_reach(sim: Simulation) -> None:
    assert sim.robot.execute(MotorCommand.PRESS, "button1").failure in (
        Failure.NOT_REACHABLE, Failure.NOT_VISIBLE)
    sim.robot.execute(MotorCommand.MOVE_TO, "mug1")
    assert sim.robot.execute(MotorCommand.PRESS, "mug1").failure is Failure.NOT_PRESSABLE


def test_pour_a_dispenser_keeps_its_contents_a_mug_is_emptied(sim: Simulation) -> None:
    robot = sim.robot
    robot.execute(MotorCommand.MOVE_TO, "carton1")
    assert robot.execute(MotorCommand.POUR, "carton1", destination="mug1").failure is \
        Failure.NOT_HOLDING
    assert robot.execute(MotorCommand.PICK_UP, "carton1").ok
    assert robot.execute(MotorCommand.POUR, "carton1", destination="counter1").failure is \
        Failure.NOT_FILLABLE
    robot.execute(MotorCommand.MOVE_TO, "mug1")
    assert robot.execute(MotorCommand.POUR, "carton1", destination="mug1").ok
    assert {"contains(mug1,milk)", "contains(carton1,milk)"} <= set(sim.facts())
    robot.execute(MotorCommand.PUT_DOWN, "carton1")
    assert robot.execute(MotorCommand.PICK_UP, "mug1").ok
    robot.execute(MotorCommand.MOVE_TO, "sink1")
    assert robot.execute(MotorCommand.POUR, "mug1", destination="sink1").ok
    assert not any(f.startswith("contains(mug1") or f.startswith("contains(sink1")
                   for f in sim.facts())
    assert robot.execute(MotorCommand.POUR, "mug1", destination="sink1").failure is \
        Failure.EMPTY


def test_an_automatic_cooler_fills_what_is_put_in(sim: Simulation) -> None:
    sim.scene.entities["watercooler1"].properties["mode"] = "auto"
    sim.experiment("place cup1 in watercooler1")
    assert "contains(cup1,water)" in sim.facts()


def test_experimenter_fill_and_empty(sim: Simulation) -> None:
    assert sim.experiment("fill cup1 milk") == "filled cup1 with milk"
    assert "contains(cup1,milk)" in sim.facts()
    sim.experiment("empty cup1")
    assert not any(f.startswith("contains(cup1") for f in sim.facts())
    for bad in ("fill table1 water", "fill cup1", "fill cup1 2%", "empty"):
        with pytest.raises(ExperimenterError):
            sim.experiment(bad)


def test_perception_and_belief_contains() -> None:
    session = fill_session()
    try:
        session.experiment("fill mug1 water")
        session.say("Scan.")
        beliefs = {str(f) for f in session.agent.memory.state().named("contains")}
        carton = session.agent.memory.by_anchor("carton1")
        mug = session.agent.memory.by_anchor("mug1")
        assert carton is not None and mug is not None
        assert beliefs == {f"contains({carton.handle},milk)", f"contains({mug.handle},water)"}
        assert "water" not in session.agent.memory  # a constant, not an entity
        session.experiment("empty mug1")
        session.say("Scan.")
        assert f"contains({mug.handle},water)" not in \
            {str(f) for f in session.agent.memory.state().named("contains")}
    finally:
        session.close()


# ---- the innate tasks through a session -----------------------------------------------------
def test_press_and_pour_through_a_session() -> None:
    session = fill_session()
    try:
        session.say("Pick up the mug.")
        session.say("Put the mug into the watercooler.")
        events = session.say("Press the blue button on the watercooler.")
        assert any(isinstance(e, TaskStarted) and e.label == "press1(blue button)"
                   for e in events)
        assert "contains(mug1,water)" in session.sim.facts()
        session.say("Pick up the milk.")  # the carton: what holds milk
        assert "grabbed(carton1)" in session.sim.facts()
        session.say("Pour the milk into the cup.")
        assert {"contains(cup1,milk)", "contains(carton1,milk)"} <= set(session.sim.facts())
        assert "I couldn't press the white cup: it can't be pressed." in \
            said(session.say("Press the cup."))
        assert any("it can't hold a liquid" in t for t in
                   said(session.say("Pour the table into the cup.")))
    finally:
        session.close()


def train(session: Session) -> list[Event]:
    events: list[Event] = []
    for line in TRAINING:
        events += session.say(line)
    return events


@pytest.mark.parametrize(("variant", "explained"), [(AgentVariant.NORMAL, False),
                                                     (AgentVariant.BUTTON_MODEL, True)])
def test_only_the_button_model_explains_press(variant: AgentVariant, explained: bool) -> None:
    session = fill_session(variant)
    try:
        events = train(session)
        assert "contains(mug1,water)" in session.sim.facts()
        policies = {e.name for e in events if isinstance(e, Learned) and e.kind == "policy"}
        unexplained = [e.text for e in events if isinstance(e, Note)
                       and e.text.startswith("could not explain press1")]
        assert ("policy*fill1*fill1goal1*press1*1" in policies) is explained
        assert bool(unexplained) is not explained
    finally:
        session.close()


@pytest.mark.parametrize(("variant", "plans"), [(AgentVariant.NORMAL, False),
                                                (AgentVariant.BUTTON_MODEL, True)])
def test_planning_finds_press_only_with_the_button_model(variant: AgentVariant,
                                                          plans: bool) -> None:
    """The goal taught for a new task, the mug already in the cooler: with the model the
    agent plans to press the button; without it, it asks."""
    session = fill_session(variant)
    try:
        session.say("Pick up the mug.")
        session.say("Put the mug into the watercooler.")
        session.say("Fill the mug with water.")
        events = session.say("The only goal is that the mug contains water.")
        pressed = any(isinstance(e, TaskStarted) and e.label.startswith("press1")
                      for e in events)
        assert pressed is plans
        assert ("contains(mug1,water)" in session.sim.facts()) is plans
        assert session.waiting is not plans
    finally:
        session.close()


# ---- the grammar ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def parser() -> Parser:
    return Parser(Lexicon.load())


@pytest.mark.parametrize("text", ["Fill the mug with water.", "Please fill the green mug with "
                                  "water.", "Fill the cup with milk.", "Now fill it with milk."])
def test_fill_with_a_substance(parser: Parser, text: str) -> None:
    message = parser.parse(text)
    assert isinstance(message, Command) and message.verb == "fill"
    assert message.substance in ("water", "milk") and message.object is not None


@pytest.mark.parametrize("text", ["The only goal is that the mug contains water.",
                                  "The goal is that the mug is full of water.",
                                  "The goal is for the cup to contain milk.",
                                  "The only goal is that the cup is filled with milk."])
def test_contains_goal(parser: Parser, text: str) -> None:
    message = parser.parse(text)
    assert isinstance(message, GoalDescription)
    (p,) = message.predicates
    assert p.name == "contains" and p.object is not None
    assert p.object.determiner is Determiner.SUBSTANCE and p.object.head in ("water", "milk")


@pytest.mark.parametrize("text", ["Pour the milk into the cup.", "Pour the cup into the sink.",
                                  "Press the blue button.", "Push the blue button on the "
                                  "watercooler."])
def test_press_and_pour_parse(parser: Parser, text: str) -> None:
    message = parser.parse(text)
    assert isinstance(message, Command) and message.verb in ("pour", "press")


@pytest.mark.parametrize("text", ["Fill the mug with the table.", "Fill the mug with forks.",
                                  "The goal is that the mug contains the table."])
def test_bad_substances(parser: Parser, text: str) -> None:
    with pytest.raises(ParseError):
        parser.parse(text)


def test_bad_fill_input_through_a_session() -> None:
    session = fill_session()
    try:
        for text in ("Fill the mug with the table.", "Fill the mug with forks."):
            with pytest.raises(InputError):
                session.say(text)
        assert not session.waiting
    finally:
        session.close()


# ---- the map and the bench ------------------------------------------------------------------
def test_the_info_map_loads_as_the_built_in_world() -> None:
    spec = load_info(shared_maps() / "fill-kitchen.info")
    built_in = Simulation.load("fill-kitchen").spec
    by_id = {o.id: o for o in spec.objects}
    assert dict(by_id["watercooler1"].properties) == {"mode": "manual", "temp_id": "cooler1"}
    assert dict(by_id["button1"].properties) == {"controls": "cooler1"}
    assert dict(by_id["carton1"].properties) == {"contents": "milk", "dispenser": "true"}
    assert [(o.id, o.category, o.properties) for o in spec.objects] == \
        [(o.id, o.category, o.properties) for o in built_in.objects]


def test_the_info_map_fills_too(tmp_path: Path) -> None:
    sim = Simulation.load(shared_maps() / "fill-kitchen.info")
    try:
        sim.experiment("place cup1 in watercooler1")
        from rosie_cli.world import liquids
        liquids.press(sim.scene, sim.scene.entities["button1"])
        assert "contains(cup1,water)" in sim.facts()
    finally:
        sim.close()


def test_bench_fill_counts_for_one_agent() -> None:
    records = FillExperiment(AgentVariant.BUTTON_MODEL, 0).run(TESTS[:1])
    training, test1 = records
    # with the button's model it plans the whole task once it knows the goal (the cooler is
    # brought into the search by the model that adds the goal fact)
    assert (training.instructions, training.success) == (0, True)
    assert [how for _, how in training.decomposition][0] is Chooser.PLAN
    assert (test1.instructions, test1.success) == (0, True)
    assert {how for _, how in test1.decomposition} == {Chooser.POLICY}
    assert [task.split("(")[0] for task, _ in test1.decomposition] == ["pick-up1", "put-down1",
                                                                       "press1"]
    assert test1.decomposition[-1][0] == "press1(blue button)"


def test_bench_fill_agent_2_learns_the_water_steps_as_procedural_subgoals() -> None:
    """Fig. 8.7, agent 2: press and put-down cannot be explained without the button's model,
    so they become procedural subgoals; pick-up is explained by the put-down subgoal."""
    training, test1, test2 = FillExperiment(AgentVariant.NORMAL, 0).run(TESTS[:2])
    assert training.instructions == 3
    assert test1.instructions == test2.instructions == 0 and test1.success and test2.success
    assert [(task.split("(")[0], how) for task, how in test1.decomposition] == [
        ("pick-up1", Chooser.POLICY), ("put-down1", Chooser.PROCEDURAL),
        ("press1", Chooser.PROCEDURAL)]


def test_bench_fill_agent_3_is_told_the_water_steps_again() -> None:
    training, test1 = FillExperiment(AgentVariant.NO_SUBGOALS, 0).run(TESTS[:1])
    assert training.instructions == test1.instructions == 3


def test_bench_fill_agent_1_needs_no_help_after_training() -> None:
    """Fig. 8.6, agent 1: with the button's model every test is planned or done by policy;
    test 4 pours the carton into the cup, with no water detour."""
    records = FillExperiment(AgentVariant.BUTTON_MODEL, 0).run()
    assert [r.instructions for r in records[1:]] == [0, 0, 0, 0]
    assert all(r.success for r in records)
    assert [task.split("(")[0] for task, _ in records[4].decomposition] == ["pick-up1", "pour1"]
