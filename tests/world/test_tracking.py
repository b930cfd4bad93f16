"""Noisy perception (ch. 5.2): the tracker's ids and errors, the tabletop worlds, and the
anchoring experiment's agents in the easiest domain."""

from __future__ import annotations

from rosie_cli.faces.anchoring import LIMIT, run_once
from rosie_cli.session import Session, SessionConfig
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.spec import PerceptionModel
from rosie_cli.world.types import MotorCommand


def blocks(sim: Simulation) -> dict[str, str]:
    """Colour -> percept id of the blocks seen now."""
    return {p.color or "?": p.id for p in sim.perception.frame().percepts
            if p.category == "block"}


def test_noisy_percepts_have_the_trackers_ids_and_the_arm_reaches_by_them() -> None:
    with Simulation.load("tabletop-d1") as sim:
        seen = blocks(sim)
        assert seen["red"].startswith("p") and sim.perception.world_id(seen["red"]) == "block1"
        assert sim.robot.execute(MotorCommand.PICK_UP, seen["red"]).ok
        assert sim.perception.frame().robot.grabbed == seen["red"]


def test_a_block_carried_by_the_arm_gets_a_new_id_unless_the_agent_says_where_it_put_it() -> None:
    for told in (False, True):
        with Simulation.load("tabletop-d1") as sim:
            red = blocks(sim)["red"]
            sim.robot.execute(MotorCommand.PICK_UP, red)
            sim.perception.frame()
            if told:
                scale = sim.scene.entities["scale1"].box
                held = sim.scene.entities["block1"].box
                sim.perception.move_anchor(red, held.moved_to(scale.x, scale.y,
                                                              scale.top + held.height / 2))
            scale_id = sim.perception.percept_id("scale1")
            assert sim.robot.execute(MotorCommand.PUT_DOWN, red, relation="on",
                                     destination=scale_id).ok
            assert (blocks(sim)["red"] == red) is told


def test_the_same_seed_gives_the_same_errors_and_exact_perception_has_none() -> None:
    def errors(seed: int) -> dict[str, int]:
        with Simulation.load("tabletop-d4", seed=seed) as sim:
            for _ in range(10):
                sim.perception.frame()
            assert sim.tracker is not None
            return dict(sim.tracker.errors)
    assert errors(3) == errors(3) and errors(3)
    with Simulation.load("tabletop-d4", perception=PerceptionModel.EXACT) as sim:
        assert sim.tracker is None
        assert {p.id for p in sim.perception.frame().percepts} >= {"block4", "block5", "bin1"}


def test_a_measure_shows_only_on_its_region() -> None:
    with Simulation.load("tabletop-d1", perception=PerceptionModel.EXACT) as sim:
        assert all(not p.measures for p in sim.perception.frame().percepts)
        sim.robot.execute(MotorCommand.PICK_UP, "block1")
        sim.robot.execute(MotorCommand.PUT_DOWN, "block1", relation="on", destination="scale1")
        (red,) = [p for p in sim.perception.frame().percepts if p.id == "block1"]
        assert red.measures == (("weight", "312"),)


def test_superlative_requests_in_words_put_the_extreme_block_on_the_goal() -> None:
    config = SessionConfig(world="tabletop-d1", perception=PerceptionModel.EXACT)
    session = Session(config)
    try:
        session.say("Find the heaviest block.")
        assert "on(block3,goal1)" in session.sim.facts()  # 455, the heaviest
        session.say("Put the coldest block on the goal.")
        assert "on(block6,goal1)" in session.sim.facts()  # 4.3 degrees
    finally:
        session.close()


def test_without_action_knowledge_the_second_request_fails_in_d1_and_with_it_succeeds() -> None:
    assert run_once("A1", "D1", 0, 0).second > LIMIT
    for agent in ("A2", "A3", "A4"):
        assert run_once(agent, "D1", 0, 0).second <= 3, agent
