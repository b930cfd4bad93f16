"""People and time: GIVE, SAY, WAIT, and the timers of appliances (real pybullet, no mocks)."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import ExperimenterError, WorldFileError
from rosie_cli.world.catalogue import Catalogue, default_catalogue
from rosie_cli.world.clock import SimClock
from rosie_cli.world.geometry import footprint_distance, is_reachable, overlaps
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand, Relation

MOVE, FACE, PICK, PUT = (MotorCommand.MOVE_TO, MotorCommand.FACE, MotorCommand.PICK_UP,
                         MotorCommand.PUT_DOWN)
GIVE, SAY, WAIT = MotorCommand.GIVE, MotorCommand.SAY, MotorCommand.WAIT
ON, OFF = MotorCommand.TURN_ON, MotorCommand.TURN_OFF


@pytest.fixture
def office() -> Iterator[Simulation]:
    """The office building; the robot in the kitchen (wp01) with Mary the chef."""
    sim = Simulation.load("office")
    yield sim
    sim.close()


def failed(result: CommandResult, failure: Failure) -> bool:
    return not result.ok and result.failure is failure and result.duration_s == 0.0


def fetch(sim: Simulation, obj: str) -> None:
    assert sim.robot.execute(MOVE, obj).ok
    assert sim.robot.execute(PICK, obj).ok


def give_soda_to_mary(sim: Simulation) -> CommandResult:
    fetch(sim, "soda1")
    assert sim.robot.execute(MOVE, "mary1").ok
    return sim.robot.execute(GIVE, "soda1", destination="mary1")


def about(sim: Simulation, *ids: str) -> list[str]:
    return [f for f in sim.facts() if any(i in f for i in ids)]


# ---------------------------------------------------------------------- give


def test_give_hands_the_object_to_the_person(office: Simulation) -> None:
    before = office.clock.now_s
    result = give_soda_to_mary(office)
    assert result.ok and result.duration_s == 3.0, result.detail
    assert result.detail == "gave soda1 to mary1"
    assert office.clock.now_s > before
    assert office.robot.state().grabbed is None
    assert office.scene.person_holding == {"mary1": ["soda1"]}
    mary, soda = office.scene.entities["mary1"].box, office.scene.entities["soda1"].box
    assert soda.z == pytest.approx(1.0)
    assert (soda.x - mary.x, soda.y - mary.y) == pytest.approx((0.4, 0.0))  # Mary faces east
    assert about(office, "soda1") == ["at(soda1,wp01)", "holding(mary1,soda1)"]
    assert "grabbed(soda1)" not in office.facts()
    assert office.perception.is_visible("soda1")
    assert "soda1" in {p.id for p in office.perception.frame().percepts}
    assert office.facts() == sorted(office.facts())


def test_give_takes_three_seconds(office: Simulation) -> None:
    fetch(office, "soda1")
    assert office.robot.execute(MOVE, "mary1").ok
    before = office.clock.now_s
    assert office.robot.execute(GIVE, "soda1", destination="mary1").ok
    assert office.clock.now_s == pytest.approx(before + 3.0)


@pytest.mark.parametrize(("world", "person"), [("office", "mary1"), (None, "mary1")])
def test_move_to_a_person_gets_within_reach(world: str | None, person: str) -> None:
    with Simulation.load(world) as sim:
        assert sim.robot.execute(MOVE, person).ok
        state = sim.robot.state()
        box = sim.scene.entities[person].box
        assert footprint_distance(state.x, state.y, box) <= state.reach
        assert is_reachable(state, box) and sim.perception.is_visible(person)


def test_move_to_bob_gets_within_reach(two_rooms: Simulation) -> None:
    assert two_rooms.robot.execute(MOVE, "bob1").ok
    assert is_reachable(two_rooms.robot.state(), two_rooms.scene.entities["bob1"].box)


def test_give_failures(office: Simulation) -> None:
    robot = office.robot
    assert failed(robot.execute(GIVE, "soda1", destination="mary1"), Failure.NOT_HOLDING)
    fetch(office, "soda1")
    assert failed(robot.execute(GIVE, "soda1", destination="table1"), Failure.NOT_A_PERSON)
    assert failed(robot.execute(GIVE, "soda1", destination="ghost1"), Failure.UNKNOWN_TARGET)
    assert failed(robot.execute(GIVE, "apple1", destination="mary1"), Failure.NOT_HOLDING)
    result = robot.execute(GIVE, "soda1", destination="mary1")  # Mary is behind the robot
    assert failed(result, Failure.NOT_VISIBLE) and result.detail == "mary1 is not visible"
    assert failed(robot.execute(GIVE, "soda1", destination="alice1"), Failure.NOT_VISIBLE)
    assert robot.execute(FACE, "mary1").ok  # in sight now, but about 2 m away
    assert office.perception.is_visible("mary1")
    result = robot.execute(GIVE, "soda1", destination="mary1")
    assert failed(result, Failure.NOT_REACHABLE) and result.detail == "mary1 is out of reach"
    assert robot.state().grabbed == "soda1" and not office.scene.person_holding
    with pytest.raises(ValueError):
        robot.execute(GIVE, "soda1")
    with pytest.raises(ValueError):
        robot.execute(GIVE, destination="mary1")


def give_apple_too(sim: Simulation) -> CommandResult:
    fetch(sim, "apple1")
    assert sim.robot.execute(MOVE, "mary1").ok
    return sim.robot.execute(GIVE, "apple1", destination="mary1")


def test_a_person_holds_several_things_side_by_side(office: Simulation) -> None:
    assert give_soda_to_mary(office).ok
    result = give_apple_too(office)
    assert result.ok and result.detail == "gave apple1 to mary1"
    assert office.robot.state().grabbed is None
    assert office.scene.person_holding == {"mary1": ["soda1", "apple1"]}
    assert {"holding(mary1,soda1)", "holding(mary1,apple1)"} <= set(office.facts())
    mary = office.scene.entities["mary1"].box
    soda, apple = office.scene.entities["soda1"].box, office.scene.entities["apple1"].box
    assert soda.z == apple.z == pytest.approx(1.0)
    assert soda.x == apple.x == pytest.approx(mary.x + 0.4)  # in front of her (she faces east)
    assert soda.y - apple.y == pytest.approx(0.25)  # side by side, 5 cm apart
    assert (soda.y + apple.y) / 2 == pytest.approx(mary.y)  # the row centred on her
    assert not overlaps(soda, apple)
    assert office.robot.execute(FACE, "apple1").ok  # from beside her the soda hid it
    visible = office.perception.visible_ids()
    assert {"soda1", "apple1"} <= visible
    assert {p.id: p.held_by for p in office.perception.frame().percepts
            if p.id in ("soda1", "apple1")} == {"soda1": "mary1", "apple1": "mary1"}


def test_a_third_thing_and_what_is_left_close_up(office: Simulation) -> None:
    assert give_soda_to_mary(office).ok and give_apple_too(office).ok
    fetch(office, "fork1")
    assert office.robot.execute(MOVE, "mary1").ok
    assert office.robot.execute(GIVE, "fork1", destination="mary1").ok
    held = office.scene.held_by("mary1")
    assert held == ["soda1", "apple1", "fork1"]
    boxes = [office.scene.entities[i].box for i in held]
    assert all(not overlaps(a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:])
    office.experiment("place apple1 on table1")
    assert office.scene.held_by("mary1") == ["soda1", "fork1"]
    mary = office.scene.entities["mary1"].box
    soda, fork = office.scene.entities["soda1"].box, office.scene.entities["fork1"].box
    assert (soda.y + fork.y) / 2 == pytest.approx(mary.y)  # centred again
    assert "holding(mary1,apple1)" not in office.facts()


def test_the_robot_takes_what_a_person_holds(office: Simulation) -> None:
    assert give_soda_to_mary(office).ok and give_apple_too(office).ok
    result = office.robot.execute(PICK, "soda1")
    assert result.ok and result.detail == "picked up soda1 from mary1"
    assert office.robot.state().grabbed == "soda1"
    assert office.scene.held_by("mary1") == ["apple1"]
    facts = set(office.facts())
    assert "holding(mary1,soda1)" not in facts and "holding(mary1,apple1)" in facts
    assert "grabbed(soda1)" in facts
    held_by = {p.id: p.held_by for p in office.perception.frame().percepts}
    assert "soda1" in held_by and held_by["soda1"] is None


def test_taking_from_a_person_needs_sight_and_reach(office: Simulation) -> None:
    assert give_soda_to_mary(office).ok
    office.experiment("teleport robot 4.5 4.5 0")
    result = office.robot.execute(PICK, "soda1")
    assert not result.ok and result.failure in (Failure.NOT_VISIBLE, Failure.NOT_REACHABLE)
    assert office.scene.held_by("mary1") == ["soda1"]
    assert office.robot.execute(MOVE, "soda1").ok
    assert office.robot.execute(PICK, "soda1").ok
    assert not office.scene.person_holding


def test_nothing_goes_on_what_a_person_holds(kitchen: Simulation) -> None:
    kitchen.experiment("place plate1 on counter1")
    fetch(kitchen, "plate1")
    assert kitchen.robot.execute(MOVE, "mary1").ok
    assert kitchen.robot.execute(GIVE, "plate1", destination="mary1").ok
    fetch(kitchen, "fork1")
    assert kitchen.robot.execute(MOVE, "mary1").ok
    result = kitchen.robot.execute(PUT, "fork1", relation=Relation.ON, destination="plate1")
    assert failed(result, Failure.BAD_DESTINATION)
    assert result.detail == "mary1 is holding plate1"
    with pytest.raises(ExperimenterError, match="mary1 is holding plate1"):
        kitchen.experiment("place spoon1 on plate1")


def test_the_experimenter_takes_it_back(office: Simulation) -> None:
    assert give_soda_to_mary(office).ok
    assert office.experiment("place soda1 on table1") == "placed soda1 on table1"
    assert not office.scene.person_holding
    assert "holding(mary1,soda1)" not in office.facts()
    assert "on(soda1,table1)" in office.facts()
    soda = office.scene.entities["soda1"].box
    office.experiment("teleport mary1 3 2 0")  # she no longer carries it
    assert office.scene.entities["soda1"].box == soda


def test_teleporting_the_person_carries_what_they_hold(office: Simulation) -> None:
    assert give_soda_to_mary(office).ok
    assert office.experiment("teleport mary1 3 2 0") == "teleported mary1 to (3, 2, 0) in wp01"
    soda = office.scene.entities["soda1"].box
    assert (soda.x, soda.y, soda.z) == pytest.approx((3.4, 2.0, 1.0))
    assert "holding(mary1,soda1)" in office.facts()
    office.experiment("teleport mary1 12 9 0")  # into the copy room
    assert about(office, "soda1") == ["at(soda1,wp04)", "holding(mary1,soda1)"]
    assert not office.perception.is_visible("soda1")
    with pytest.raises(ExperimenterError, match="soda1 would be inside a wall"):
        office.experiment("teleport mary1 14.6 9 0")  # Mary fits, what she holds does not
    assert office.scene.entities["mary1"].box.x == pytest.approx(12.0)


def test_teleporting_the_object_takes_it_out_of_the_hand(office: Simulation) -> None:
    assert give_soda_to_mary(office).ok
    office.experiment("teleport soda1 3 3 0")
    assert not office.scene.person_holding
    assert about(office, "soda1") == ["at(soda1,wp01)"]


# ---------------------------------------------------------------------- say


def test_say_to_a_person_in_the_room(office: Simulation) -> None:
    text = "The meeting is at 1:00."
    result = office.robot.execute(SAY, "mary1", text=text)  # no need to see her
    assert result.ok and result.duration_s == pytest.approx(2.0)  # five words
    assert office.clock.now_s == pytest.approx(2.0)
    assert 'heard(mary1,"The meeting is at 1:00.")' in office.facts()
    office.robot.execute(SAY, "mary1", text="Hello.")
    assert office.heard("mary1") == [text, "Hello."]
    assert office.heard("alice1") == []


def test_say_to_a_person_elsewhere_is_not_heard(office: Simulation) -> None:
    result = office.robot.execute(SAY, "alice1", text="The meeting is at 1:00.")
    assert not result.ok and result.failure is Failure.NOT_HEARD
    assert result.detail == "alice1 is not here to hear it"
    assert result.duration_s == pytest.approx(2.0)  # the robot did say it
    assert not [f for f in office.facts() if f.startswith("heard(")]
    assert office.heard("alice1") == []


def test_say_to_the_instructor(office: Simulation) -> None:
    result = office.robot.execute(SAY, text="Hi.")
    assert result.ok and result.duration_s == 1.0  # at least a second
    assert not [f for f in office.facts() if f.startswith("heard(")]


def test_say_failures(office: Simulation) -> None:
    assert failed(office.robot.execute(SAY, "table1", text="Hi."), Failure.NOT_A_PERSON)
    assert failed(office.robot.execute(SAY, "ghost1", text="Hi."), Failure.UNKNOWN_TARGET)
    for text in (None, "  "):
        with pytest.raises(ValueError):
            office.robot.execute(SAY, "mary1", text=text)


def test_a_quote_in_what_is_heard_is_escaped(office: Simulation) -> None:
    text = 'Tell Bob "lunch is at 12:30" please.'
    assert office.robot.execute(SAY, "mary1", text=text).ok
    assert 'heard(mary1,"Tell Bob \\"lunch is at 12:30\\" please.")' in office.facts()
    assert office.heard("mary1") == [text]


# ---------------------------------------------------------------------- wait and timers


def test_wait_advances_the_clock(office: Simulation) -> None:
    result = office.robot.execute(WAIT, seconds=10)
    assert result.ok and result.duration_s == 10.0 and office.clock.now_s == 10.0
    assert office.robot.execute(WAIT, seconds=0).ok
    for bad in (None, -1.0, float("nan")):
        with pytest.raises(ValueError):
            office.robot.execute(WAIT, seconds=bad)
    assert office.clock.now_s == 10.0


def test_the_microwave_turns_itself_off(office: Simulation) -> None:
    assert office.robot.execute(MOVE, "microwave1").ok
    assert office.robot.execute(ON, "microwave1").ok
    assert "activated(microwave1)" in office.facts()
    office.robot.execute(WAIT, seconds=29)
    assert "activated(microwave1)" in office.facts()
    office.robot.execute(WAIT, seconds=1)  # 30 s after it was on
    assert "activated(microwave1)" not in office.facts()
    assert office.scene.entities["microwave1"].states() == frozenset({"closed", "not-activated"})


def test_a_long_wait_turns_it_off(office: Simulation) -> None:
    office.experiment("on microwave1")
    office.robot.execute(WAIT, seconds=100)
    assert "activated(microwave1)" not in office.facts()


def test_the_experimenter_starts_the_timer_and_wait_triggers_it(office: Simulation) -> None:
    assert office.experiment("on microwave1") == "turned on microwave1"
    assert office.clock.scheduled_at("timer:microwave1") == 30.0
    office.experiment("wait 29.5")
    assert "activated(microwave1)" in office.facts()
    office.experiment("wait 0.5")
    assert "activated(microwave1)" not in office.facts()
    assert office.clock.scheduled_at("timer:microwave1") is None


def test_turning_it_off_by_hand_cancels_the_timer(office: Simulation) -> None:
    office.experiment("on microwave1")
    office.experiment("wait 10")
    office.experiment("off microwave1")
    assert office.clock.scheduled_at("timer:microwave1") is None
    office.experiment("wait 15")
    office.experiment("on microwave1")  # a new 30 s from now, not the old timer
    office.experiment("wait 25")
    assert "activated(microwave1)" in office.facts()
    office.experiment("wait 5")
    assert "activated(microwave1)" not in office.facts()


def test_turning_off_with_the_robot_cancels_the_timer(office: Simulation) -> None:
    office.experiment("on microwave1")
    assert office.robot.execute(MOVE, "microwave1").ok
    assert office.robot.execute(OFF, "microwave1").ok
    assert office.clock.scheduled_at("timer:microwave1") is None
    assert office.robot.execute(ON, "microwave1").ok
    office.robot.execute(WAIT, seconds=20)
    assert "activated(microwave1)" in office.facts()


def test_things_without_a_timer_stay_on(kitchen: Simulation) -> None:
    kitchen.experiment("on lightswitch1")
    kitchen.experiment("wait 3600")
    assert "activated(lightswitch1)" in kitchen.facts()


def test_a_world_that_starts_with_the_microwave_on(
    small_room: str, world_file: Callable[..., Path]
) -> None:
    text = small_room + """
[[objects]]
id = "microwave1"
category = "microwave"
at = [3.0, 3.0, 0.0]
size = [0.4, 0.6, 0.4]
state = "activated"
"""
    with Simulation.load(str(world_file(text))) as sim:
        assert "activated(microwave1)" in sim.facts()
        sim.experiment("wait 30")
        assert "activated(microwave1)" not in sim.facts()


def test_timers_go_off_at_their_exact_time() -> None:
    clock = SimClock()
    fired: list[tuple[str, float]] = []
    clock.schedule("b", 30.0, lambda: fired.append(("b", clock.now_s)))
    clock.schedule("a", 12.5, lambda: fired.append(("a", clock.now_s)))
    clock.schedule("c", 30.0, lambda: fired.append(("c", clock.now_s)))
    clock.schedule("gone", 5.0, lambda: fired.append(("gone", clock.now_s)))
    clock.cancel("gone")
    clock.advance(100.0)
    assert fired == [("a", 12.5), ("b", 30.0), ("c", 30.0)]
    assert clock.now_s == 100.0
    clock.schedule("chain", 110.0, lambda: clock.schedule(
        "next", 115.0, lambda: fired.append(("next", clock.now_s))))
    clock.advance(20.0)
    assert fired[-1] == ("next", 115.0) and clock.now_s == 120.0


def test_the_catalogue_checks_timers() -> None:
    assert default_catalogue().info("microwave").timer == 30.0
    assert default_catalogue().info("oven").timer is None
    with pytest.raises(WorldFileError, match="timer"):
        Catalogue({"categories": {"cup": {"kind": "object", "timer": 5}}})
    with pytest.raises(WorldFileError, match="timer"):
        Catalogue({"categories": {"oven": {"kind": "receptacle", "activatable": True,
                                           "timer": 0}}})


def test_no_room_in_her_hands_when_the_row_would_run_into_something(office: Simulation) -> None:
    # Mary just north of the sink, facing it: what she would hold is over the sink's rim
    office.scene.move("mary1", Box(1.95, 1.3, 0.9, -math.pi / 2, 0.5, 0.5, 1.8))
    fetch(office, "soda1")
    assert office.robot.execute(MOVE, "mary1").ok
    result = office.robot.execute(GIVE, "soda1", destination="mary1")
    assert failed(result, Failure.NO_ROOM), result
    assert result.detail == "no room in front of mary1 for soda1: sink1 is in the way"
    assert office.robot.state().grabbed == "soda1" and not office.scene.person_holding
