"""The known map, the built-in worlds, the native export, and driving through every passage."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import pytest

from rosie_cli.errors import WorldFileError
from rosie_cli.world.export import to_native
from rosie_cli.world.loaders import builtin_worlds, load_world_spec, parse_native
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.spec import WorldSpec
from rosie_cli.world.types import MotorCommand, Passage, RegionKind, Relation

ROOM, HALL = RegionKind.ROOM, RegionKind.HALLWAY
BUILT_IN = ["barracks", "fill-kitchen", "guide", "kitchen", "modifiers-kitchen", "moves-kitchen",
            "office", "tabletop-d1", "tabletop-d2", "tabletop-d3", "tabletop-d4"]
SHARED_MAPS = sorted(p.name for p in Path(__file__).resolve().parents[3].joinpath(
    "shared", "rosie-maps").glob("*.info"))

#: Passages of the shared maps that their own furniture or walls block (see test_passages):
#: guide-building: the conference room's table covers the room's centre (its waypoint);
#: interior-guard: the quarters' waypoint is 6 m east of and 1.5 m in from its doorway, and the
#: straight way between them clips the end of the wall beside the doorway and the light switch.
BLOCKED: dict[str, set[tuple[str, str]]] = {}


def test_builtin_worlds_are_listed() -> None:
    assert builtin_worlds() == BUILT_IN
    with pytest.raises(WorldFileError) as caught:
        load_world_spec("mansion")
    assert all(name in caught.value.message for name in BUILT_IN)


def test_known_map_of_the_office() -> None:
    with Simulation.load("office") as sim:
        known = sim.known_map()
    names = {r.waypoint: (r.name, r.kind) for r in known.regions}
    assert names == {
        "wp01": ("kitchen", ROOM), "wp02": ("main office", ROOM),
        "wp03": ("conference room", ROOM), "wp04": ("copy room", ROOM),
        "wp05": ("alice's office", ROOM), "wp06": ("bob's office", ROOM),
        "wp07": ("charlie's office", ROOM), "wp08": ("south hallway", HALL),
        "wp09": ("central hallway", HALL), "wp10": ("north hallway", HALL),
    }
    assert [r.waypoint for r in known.regions] == sorted(names)
    assert known.passages == (
        Passage("wp01", "wp08", (6.0, 3.0)), Passage("wp02", "wp08", None),
        Passage("wp03", "wp09", (6.0, 12.0)), Passage("wp04", "wp09", (9.0, 9.0)),
        Passage("wp05", "wp09", (9.0, 15.0)), Passage("wp06", "wp10", (6.0, 21.0)),
        Passage("wp07", "wp10", (9.0, 21.0)), Passage("wp08", "wp09", None),
        Passage("wp09", "wp10", None),
    )
    wp04 = known.region("wp04")
    assert wp04 is not None and (wp04.x, wp04.y, wp04.width, wp04.height) == (12, 9, 6, 6)
    assert [w for w, _ in known.neighbours("wp09")] == ["wp03", "wp04", "wp05", "wp08", "wp10"]


def test_office_people_and_objects() -> None:
    with Simulation.load("office") as sim:
        rooms = {o["id"]: (o["category"], o["room"]) for o in sim.objects()}
        facts = sim.facts()
    assert rooms["mary1"] == ("chef", "wp01")
    assert rooms["alice1"][1] == "wp05" and rooms["bob1"][1] == "wp06"
    assert rooms["charlie1"][1] == "wp07"
    assert "at(robot,wp01)" in facts and "at(stapler1,wp04)" in facts
    assert "on(stapler1,table2)" in facts


def test_known_map_of_guide_and_barracks() -> None:
    with Simulation.load("guide") as sim:
        guide = sim.known_map()
    assert [(r.name, r.kind) for r in guide.regions] == [
        ("kitchen", ROOM), ("main office", ROOM), ("conference room", ROOM), ("lab", ROOM),
        ("south hallway", HALL), ("north hallway", HALL)]
    assert Passage("wp05", "wp06", None) in guide.passages
    assert Passage("wp02", "wp05", (9.0, 3.0)) in guide.passages
    with Simulation.load("barracks") as sim:
        barracks = sim.known_map()
    kinds = {r.waypoint: r.kind for r in barracks.regions}
    assert len(kinds) == 17 and "wp05" not in kinds
    assert kinds["wp04"] is ROOM  # "messhall" is one word
    assert [w for w, k in kinds.items() if k is HALL] == [f"wp{n}" for n in range(10, 19)]
    co_office = barracks.region("wp02")
    assert co_office is not None and co_office.name == "co's office"
    assert Passage("wp01", "wp11", (9.0, 15.0)) in barracks.passages
    # the map's 16, and the two it comments out (the western sentry-post, the armory)
    assert len(barracks.passages) == 18
    assert Passage("wp09", "wp15", (21.0, 5.0)) in barracks.passages


def test_known_map_of_one_room_worlds(world_file: Callable[..., Path]) -> None:
    for name in ("kitchen", "moves-kitchen"):
        with Simulation.load(name) as sim:
            known = sim.known_map()
        assert known.passages == () and known.neighbours("wp01") == []
        assert [(r.waypoint, r.name, r.kind) for r in known.regions] == [
            ("wp01", "kitchen", ROOM)]
    bare = 'format = 1\n[robot]\nat = [1.0, 1.0]\n[[walls]]\nchain = [[0, 0], [0, 3], [5, 3]]\n'
    with Simulation.load(str(world_file(bare))) as sim:
        (region,) = sim.known_map().regions
        assert (region.waypoint, region.name, region.kind) == ("wp01", None, ROOM)
        assert (region.x, region.y, region.width, region.height) == (2.5, 1.5, 5.0, 3.0)
        assert sim.robot.state().waypoint == "wp01" and "at(robot,wp01)" in sim.facts()


def comparable(spec: WorldSpec) -> WorldSpec:
    """The spec without what a file cannot keep: where it was read from, line numbers."""
    objects = tuple(dataclasses.replace(o, line=None) for o in spec.objects)
    return dataclasses.replace(spec, source="", objects=objects)


@pytest.mark.parametrize("name", SHARED_MAPS)
def test_export_round_trip_of_every_shared_map(maps_dir: Path, name: str) -> None:
    spec = load_world_spec(maps_dir / name)
    text = to_native(spec, header="a test\nof the header")
    assert text.startswith("# a test\n# of the header\n")
    back = parse_native(text, path="<exported>", name="ignored")
    assert comparable(back) == comparable(spec)


@pytest.mark.parametrize("name", BUILT_IN)
def test_export_round_trip_of_every_builtin_world(name: str) -> None:
    spec = load_world_spec(name)
    back = parse_native(to_native(spec), path="<exported>", name=name)
    assert comparable(back) == comparable(spec)


def passage_failures(sim: Simulation) -> set[tuple[str, str]]:
    """Passages (a, b) the robot cannot drive, either way, from waypoint to waypoint by
    GO_TO_XY through the doorway point (straight for an open edge); it starts at the free spot
    nearest the waypoint."""
    known = sim.known_map()
    failing: set[tuple[str, str]] = set()
    for passage in known.passages:
        for start, goal in ((passage.a, passage.b), (passage.b, passage.a)):
            here, there = known.region(start), known.region(goal)
            assert here is not None and there is not None
            robot = sim.scene.robot
            spot = sim.robot.navigator.free_spot(here.x, here.y)  # the waypoint may be taken
            assert spot is not None
            robot.x, robot.y = spot
            legs = ([passage.door] if passage.door else []) + [(there.x, there.y)]
            ok = not sim.scene.robot_collides(*spot) and all(
                sim.robot.execute(MotorCommand.GO_TO_XY, x=x, y=y).ok for x, y in legs)
            if not ok or sim.robot.state().waypoint != goal:
                failing.add((passage.a, passage.b))
    return failing


@pytest.mark.parametrize("name", ["office", "guide", "barracks"])
def test_passages_of_the_builtin_buildings(name: str) -> None:
    with Simulation.load(name) as sim:
        assert sim.known_map().passages
        assert passage_failures(sim) == set()


@pytest.mark.parametrize("name", ["test_env.info", "guide-building.info", "interior-guard.info"])
def test_passages_of_the_shared_maps(maps_dir: Path, name: str) -> None:
    with Simulation.load(maps_dir / name) as sim:
        assert passage_failures(sim) == BLOCKED.get(name, set())


MOVES_OBJECTS = ["apple1", "cup1", "fork1", "mug1", "soda1", "spoon1"]
MOVES_PLACES = {"table1": Relation.ON, "counter1": Relation.ON, "sink1": Relation.IN,
                "garbage1": Relation.IN, "fridge1": Relation.IN, "pantry1": Relation.IN}


def test_moves_kitchen_contents() -> None:
    with Simulation.load("moves-kitchen") as sim:
        ids = {o["id"] for o in sim.objects()}
        facts = sim.facts()
    assert ids == set(MOVES_OBJECTS) | set(MOVES_PLACES)
    assert "closed(fridge1)" in facts and "closed(pantry1)" in facts
    assert {"on(mug1,counter1)", "on(spoon1,counter1)", "on(cup1,table1)"} <= set(facts)


@pytest.mark.parametrize("target", sorted(MOVES_OBJECTS + list(MOVES_PLACES)))
def test_moves_kitchen_move_to_everything(target: str) -> None:
    with Simulation.load("moves-kitchen") as sim:
        result = sim.robot.execute(MotorCommand.MOVE_TO, target)
        assert result.ok, result.detail


@pytest.mark.parametrize("place", sorted(MOVES_PLACES))
def test_moves_kitchen_put_on_or_in_every_destination(place: str) -> None:
    with Simulation.load("moves-kitchen") as sim:
        run = sim.robot.execute
        assert run(MotorCommand.MOVE_TO, "fork1").ok and run(MotorCommand.PICK_UP, "fork1").ok
        sim.experiment("teleport robot 3 3 0")  # back to the room's centre
        assert run(MotorCommand.MOVE_TO, place).ok
        if sim.scene.entities[place].is_open is False:
            assert run(MotorCommand.OPEN, place).ok
        relation = MOVES_PLACES[place]
        result = run(MotorCommand.PUT_DOWN, "fork1", relation=relation, destination=place)
        assert result.ok, result.detail
        assert f"{relation.value}(fork1,{place})" in sim.facts()
