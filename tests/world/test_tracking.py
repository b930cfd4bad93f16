"""Noisy perception (ch. 5.2): the tracker's ids and errors, the tabletop worlds, and the
anchoring experiment's agents in the easiest domain."""

from __future__ import annotations

import os
import subprocess
import sys

from rosie_cli.faces import trace
from rosie_cli.faces.anchoring import LIMIT, run_once
from rosie_cli.session import Session, SessionConfig
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.spec import PerceptionModel
from rosie_cli.world.tracking import NoiseRates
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
        said = [trace.line(e, False) for e in session.say("Find the heaviest block.")]
        assert "on(block3,goal1)" in session.sim.facts()  # 455, the heaviest
        assert 'R: "It is a green block on the goal (weight 455)."' in said  # which one
        session.say("Put the coldest block on the goal.")
        assert "on(block6,goal1)" in session.sim.facts()  # 4.3 degrees
    finally:
        session.close()


def test_without_action_knowledge_the_second_request_fails_in_d1_and_with_it_succeeds() -> None:
    assert run_once("A1", "D1", 0, 0).second > LIMIT
    assert run_once("A2", "D1", 0, 0).second <= LIMIT
    for agent in ("A3", "A4"):
        assert run_once(agent, "D1", 0, 0).second <= 3, agent


def test_stacks_are_segmented_well_at_first_sight() -> None:
    """E4 and E5 happen only to things seen whole for a while (ch. 5.2.4: the agent can
    correct them only if at one point they were not)."""
    for seed in range(6):
        with Simulation.load("tabletop-d4", seed=seed) as sim:
            for _ in range(NoiseRates().settle_updates):
                sim.perception.frame()
            assert sim.tracker is not None
            assert sim.tracker.errors["E4"] == sim.tracker.errors["E5"] == 0


def test_a_grasped_thing_keeps_its_id_though_its_track_was_given_up() -> None:
    with Simulation.load("tabletop-d3") as sim:
        away = [p for p in sim.scene.entities.values() if p.category == "block"
                and sim.perception.in_view(p.box) is False]
        assert away  # on a bin not in view
        sim.perception.frame()
        thing = away[0].id
        sim.perception.attend_to(thing)
        (pid,) = [p.id for p in sim.perception.frame().percepts
                  if sim.perception.world_id(p.id) == thing]
        other = next(e.id for e in sim.scene.entities.values()
                     if e.category == "bin" and sim.perception._attendable_under(
                         sim.scene.entities[thing].box) != e.id)
        sim.perception.attend_to(other)
        for _ in range(3):
            sim.perception.frame()  # out of view: its track is given up
        assert sim.perception.percept_id(thing) is None
        assert sim.robot.execute(MotorCommand.PICK_UP, pid).ok
        assert sim.perception.frame().robot.grabbed == pid


def test_in_d2_only_object_permanence_satisfies_the_second_request() -> None:
    """Fig. 5.5 in the domain with three bins (seed 0, first run): A1 and A2 fail; A3 and A4
    succeed in a few moves."""
    assert run_once("A1", "D2", 0, 0).second > LIMIT
    assert run_once("A2", "D2", 0, 0).second > LIMIT
    for agent in ("A3", "A4"):
        assert run_once(agent, "D2", 0, 0).second <= 5, agent


def test_a_run_is_the_same_whatever_the_hash_seed() -> None:
    """Same world, seed and agent: the same run, in any process (no order of a set or of a
    state's facts decides anything)."""
    code = ("from rosie_cli.faces.anchoring import run_once; "
            "r = run_once('A3', 'D3', 1, 0); print(r.first, r.second, r.updates, "
            "sorted(r.errors.items()), sorted(r.repairs.items()))")

    def run(hash_seed: str) -> str:
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                              text=True, check=True, timeout=120)
        return done.stdout

    assert run("1") == run("2")
