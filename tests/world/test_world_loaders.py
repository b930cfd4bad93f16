"""World files: the shared Rosie maps, the native format, the built-in worlds and bad files."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import pytest

from rosie_cli.errors import WorldFileError
from rosie_cli.world.catalogue import Catalogue, default_catalogue
from rosie_cli.world.loaders import builtin_worlds, load_world_spec
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.spec import EdgeKind, ObjectState
from rosie_cli.world.types import Box

SHARED_MAPS = [
    "kitchen", "kitchen_plus", "modifiers-kitchen", "conditionals-kitchen", "test_env",
    "guide-building", "barracks", "interior-guard", "office4", "blocksworld",
]
KITCHEN_IDS = {
    "table1", "counter1", "sink1", "garbage1", "fridge1", "pantry1", "cupboard1", "drawer1",
    "watercooler1", "lightswitch1", "fork1", "spoon1", "ketchup1", "mustard1", "mug1", "cup1",
    "plate1", "plate2", "soda1", "apple1", "mary1",
}


@pytest.mark.parametrize("name", SHARED_MAPS)
def test_every_shared_map_loads(maps_dir: Path, name: str) -> None:
    spec = load_world_spec(str(maps_dir / f"{name}.info"))
    assert spec.name == name
    assert spec.objects and spec.rooms
    ids = [o.id for o in spec.objects]
    assert len(ids) == len(set(ids))


def test_ids_of_modifiers_kitchen(maps_dir: Path) -> None:
    spec = load_world_spec(str(maps_dir / "modifiers-kitchen.info"))
    plates = {o.id: o for o in spec.objects if o.category == "plate"}
    assert set(plates) == {"plate1", "plate2"}
    assert plates["plate1"].color == "white" and plates["plate2"].color == "blue"
    assert plates["plate1"].shape == "cylinder" and plates["plate1"].grabbable is True
    cooler = spec.object("watercooler1")
    assert cooler is not None and ("temp_id", "cooler1") in cooler.properties
    assert spec.object("mug1") is not None and spec.object("cup1") is not None
    assert spec.room("wp01") is not None and spec.room("wp01").name == "kitchen"  # type: ignore[union-attr]


def test_people_tables_and_units_of_kitchen(maps_dir: Path) -> None:
    spec = load_world_spec(str(maps_dir / "kitchen.info"))
    mary = spec.object("mary1")
    assert mary is not None and mary.person and mary.category == "chef" and mary.name == "mary"
    assert mary.box.bottom == pytest.approx(0.0) and mary.box.height == pytest.approx(1.8)
    table = spec.object("table1")
    assert table is not None
    assert table.box == Box(1.0, 5.48, 0.5, math.radians(270), 0.8, 1.8, 1.0)  # Z is the base
    assert spec.robot.yaw == pytest.approx(-1.571)  # robot yaw in radians
    switch = spec.object("lightswitch1")
    assert switch is not None and switch.state is ObjectState.NOT_ACTIVATED
    assert ("controls", "wp01") in switch.properties
    assert len(spec.walls) == 4


def test_room_names_from_names_sidecar(maps_dir: Path) -> None:
    spec = load_world_spec(str(maps_dir / "test_env.info"))
    names = {r.id: r.name for r in spec.rooms}
    assert names["wp05"] == "Alice's office" and names["wp10"] == "north hallway"
    assert {o.id for o in spec.objects if o.person} == {"mary1", "alice1", "bob1", "charlie1"}
    doors = [e for e in spec.edges if e.kind is EdgeKind.DOOR]
    assert any(e.width == pytest.approx(1.9) for e in doors)
    assert spec.room_at(12.0, 16.0) == "wp05"


def test_scale_barracks(maps_dir: Path) -> None:
    spec = load_world_spec(str(maps_dir / "barracks.info"))
    assert (spec.robot.x, spec.robot.y) == (4.5, 13.0)
    radio = spec.object("radio1")
    assert radio is not None and radio.box.bottom == pytest.approx(0.91)
    co = spec.object("co1")
    assert co is not None and co.modifiers == ("commanding",) and co.category == "officer"
    sentries = [o.id for o in spec.objects if o.category == "sentry"]
    assert sentries == ["sentry1", "sentry2", "sentry3"]
    box = spec.object("box1")
    assert box is not None  # the anonymous BoxObject
    names = {r.id: r.name for r in spec.rooms}
    assert names["wp02"] == "CO's office"


def test_blocksworld_box_objects(maps_dir: Path) -> None:
    spec = load_world_spec(str(maps_dir / "blocksworld.info"))
    categories = {o.id: o.category for o in spec.objects}
    assert categories == {
        "block1": "block", "block2": "block", "block3": "block", "pantry1": "pantry",
        "garbage1": "garbage", "table1": "table", "counter1": "counter",
    }
    pantry = spec.object("pantry1")
    assert pantry is not None and pantry.state is ObjectState.CLOSED
    block = spec.object("block1")
    assert block is not None and block.color == "red" and block.shape == "cube"


#: The state each openable or activatable category starts in when a map line says nothing.
INFO_INITIAL = {
    "pantry": ObjectState.OPEN, "fridge": ObjectState.CLOSED, "drawer": ObjectState.CLOSED,
    "cupboard": ObjectState.CLOSED, "cabinet": ObjectState.CLOSED,
    "microwave": ObjectState.CLOSED, "stove": ObjectState.CLOSED,
    "alarm": ObjectState.NOT_ACTIVATED, "button": ObjectState.NOT_ACTIVATED,
}


@pytest.mark.parametrize("name", SHARED_MAPS)
def test_every_shared_map_starts_as_the_original_reads_it(maps_dir: Path, name: str) -> None:
    spec = load_world_spec(str(maps_dir / f"{name}.info"))
    with Simulation.load(maps_dir / f"{name}.info") as sim:
        for obj in spec.objects:
            entity = sim.scene.entities[obj.id]
            if name == "blocksworld" and obj.id == "pantry1":  # its line says door2 closed2
                assert obj.state is ObjectState.CLOSED and entity.is_open is False
            elif obj.category in INFO_INITIAL:
                assert obj.state is INFO_INITIAL[obj.category], obj.id
            if obj.category == "pantry" and obj.state is ObjectState.OPEN:
                assert entity.is_open is True
            if obj.category in ("fridge", "drawer", "cupboard"):
                assert entity.is_open is False
            if obj.category == "lightswitch":  # its line says on or off
                assert entity.is_on is (obj.state is ObjectState.ACTIVATED)


def test_the_initial_states_of_kitchen_info(maps_dir: Path) -> None:
    """Fig. 8.1: the mug goes into the pantry with no opening; the drawer must be opened;
    Table 7.3: the fridge too."""
    with Simulation.load(maps_dir / "kitchen.info") as sim:
        facts = set(sim.facts())
    assert {"open(pantry1)", "closed(fridge1)", "closed(drawer1)", "closed(cupboard1)",
            "closed(microwave1)"} <= facts
    assert not any(f.startswith("activated(") for f in facts)


def test_native_files_keep_their_own_default(world_file: Callable[..., Path]) -> None:
    path = world_file('[robot]\nat = [1, 1]\n[[objects]]\ncategory = "pantry"\n'
                      'at = [3, 3, 0]\nsize = [0.8, 1.8, 2.0]\n')
    with Simulation.load(str(path)) as sim:
        assert sim.scene.entities["pantry1"].is_open is False
    with Simulation.load("office") as sim:
        assert "closed(pantry1)" in sim.facts()


def test_a_state_in_the_line_wins_over_the_category(tmp_path: Path) -> None:
    path = tmp_path / "shut.info"
    path.write_text("robot 1 1 0\nregion 1 2 2 0 4 4\nPantry 3 2 0 180 0.8 1.8 2.0 1 closed\n"
                    "Fridge 1 3 0 0 0.8 1.0 2.0 1 open\n")
    spec = load_world_spec(str(path))
    assert spec.object("pantry1").state is ObjectState.CLOSED  # type: ignore[union-attr]
    assert spec.object("fridge1").state is ObjectState.OPEN  # type: ignore[union-attr]


def test_info_inline_names_and_repeated_names(tmp_path: Path) -> None:
    path = tmp_path / "tiny.info"
    path.write_text(
        "robot 3 1 0\nregion 1 2 2 0 4 4\nname wp01 living room\n"
        "SimObject plate1 1 1 1 0 .2 .2 .1 0 0 0 1 grabbable\n"
        "SimObject plate1 1.5 1 1 0 .2 .2 .1 0 0 0 0\n"
        "Table 2 2 0 0 1 1 1 0\nTable 3 3 0 0 1 1 1 1 color=brown1\n"
        "Person person 1 3 0.9 0 1 2 3 0\n"
    )
    spec = load_world_spec(str(path))
    assert [o.id for o in spec.objects] == ["plate1", "plate2", "table1", "table2", "person1"]
    assert spec.rooms[0].name == "living room"
    assert spec.object("plate2").grabbable is None  # type: ignore[union-attr]


def test_door_lines_make_doors_and_edge_doors_doorways(tmp_path: Path) -> None:
    path = tmp_path / "doors.info"
    path.write_text(
        "robot 1 1 0\nregion 1 2 2 0 4 4\nregion 2 6 2 0 4 4\nregion 3 2 6 0 4 4\n"
        "region 4 6 6 0 4 4\n"
        "wall 4 0 4 1.5\nwall 4 2.5 4 6\nwall 4 6.6 4 8\nwall 0 4 3.3 4\nwall 4.7 4 8 4\n"
        "door 1 2 door 4 2 0\n"          # a closed door that fills its 1 m gap
        "door 3 4 door 4 7 0 0.8 open\n"  # an open one, 0.8 m wide (the gap is 1.4 m)
        "edge 1 3 door 4 4 1.571\n"      # a doorway: no door
        "Table 2 2 0 0 1 1 1 0\n"
    )
    spec = load_world_spec(str(path))
    doors = [o for o in spec.objects if o.category == "door"]
    assert [o.id for o in spec.objects] == ["table1", "door1", "door2"]  # after the objects
    closed, opened = doors
    assert closed.state is ObjectState.CLOSED and opened.state is ObjectState.OPEN
    assert (closed.box.x, closed.box.y, closed.box.yaw) == pytest.approx((4.0, 2.0, 0.0))
    assert closed.box.width == pytest.approx(1.0 - 0.1, abs=0.02)  # between the walls' faces
    assert opened.box.width == pytest.approx(0.8) and opened.box.height == pytest.approx(2.1)
    assert [e.kind for e in spec.edges] == [EdgeKind.DOOR] * 3


def test_doors_of_test_env_are_open_doors_in_both_rooms(maps_dir: Path) -> None:
    from rosie_cli.world.simulation import Simulation

    with Simulation.load(maps_dir / "test_env.info") as sim:
        doors = {e.id: e for e in sim.scene.entities.values() if e.category == "door"}
        assert sorted(doors) == ["door1", "door2"] and all(d.is_open for d in doors.values())
        assert sim.scene.rooms_of("door1") == ("wp01", "wp08")
        assert "open(door1)" in sim.facts()


@pytest.mark.parametrize(
    ("text", "line", "fragment"),
    [
        ("robot 1 1 0\nregion 1 3 3 0 6 six\n", 2, "expected a number for H"),
        ("robot 1 1 0\n\n# comment\nTable 1 2 0 90 0.8 abc 1.0 0\n", 4, "got 'abc'"),
        ("robot 1 1\n", 1, "robot X Y YAW"),
        ("robot 1 1 0\nTable 1 2 0 90 0.8 1.8 1.0\n", 2, "NPREDS"),
        ("robot 1 1 0\nSimObject fork1 1 1 1 0 .1 .2 .1 5 5 5 2 grabbable\n", 2, "2 predicates"),
        ("robot 1 1 0\nwallchain 2\n0 0\n0 6\n", 2, "3 lines"),
        ("robot 1 1 0\nwallchain 1\n0 0\n0 x\n", 4, "got 'x'"),
        ("robot 1 1 0\nLightSwitch dim wp01 1 1 1 0 .2 .2 .2 0\n", 2, "'on' or 'off'"),
        ("robot 1 1 0\nedge 1 2 sideways\n", 2, "edge A B open"),
        ("robot 1 1 0\n3.5 2 0\n", 2, "keyword or a category"),
    ],
)
def test_bad_info_lines_name_the_line(tmp_path: Path, text: str, line: int, fragment: str) -> None:
    path = tmp_path / "bad.info"
    path.write_text(text)
    with pytest.raises(WorldFileError) as caught:
        load_world_spec(str(path))
    assert caught.value.line == line
    assert fragment in caught.value.message
    assert caught.value.located().startswith(f"{path}:{line}: ")


def test_bad_names_sidecar(tmp_path: Path) -> None:
    (tmp_path / "w.info").write_text("robot 1 1 0\nregion 1 2 2 0 4 4\n")
    (tmp_path / "w.names").write_text("name wp01 kitchen\nname kitchen\n")
    with pytest.raises(WorldFileError) as caught:
        load_world_spec(str(tmp_path / "w.info"))
    assert caught.value.line == 2 and caught.value.path.endswith("w.names")


def test_missing_files_and_unknown_builtin(tmp_path: Path) -> None:
    with pytest.raises(WorldFileError, match="not found"):
        load_world_spec(str(tmp_path / "nothing.info"))
    with pytest.raises(WorldFileError, match="not found"):
        load_world_spec(str(tmp_path / "nothing.world"))
    with pytest.raises(WorldFileError) as caught:
        load_world_spec("kitchn")
    assert "kitchen" in caught.value.message  # lists the built-in worlds


def test_builtin_default_world() -> None:
    assert "kitchen" in builtin_worlds()
    spec = load_world_spec(None)
    assert spec == load_world_spec("kitchen")
    assert {o.id for o in spec.objects} == KITCHEN_IDS
    assert [(r.id, r.name) for r in spec.rooms] == [("wp01", "kitchen")]
    assert (spec.robot.x, spec.robot.y) == (3.0, 3.0)
    assert spec.robot.yaw == pytest.approx(-math.pi / 2)
    mary = spec.object("mary1")
    assert mary is not None and (mary.box.x, mary.box.y) == (1.0, 3.0) and mary.name == "mary"


NATIVE = """
format = 1
name = "two rooms"
[robot]
at = [1.0, 1.0]
rot = 90
[[rooms]]
id = "wp01"
name = "kitchen"
center = [2.0, 2.0]
size = [4.0, 4.0]
[[rooms]]
id = "wp02"
center = [6.0, 2.0]
size = [4.0, 4.0]
[[edges]]
rooms = ["wp01", "wp02"]
at = [4.0, 2.0]
rot = 90
width = 1.0
[[walls]]
from = [4.0, 0.0]
to = [4.0, 1.5]
[[objects]]
category = "table"
at = [2.0, 3.0, 0.0]
size = [1.0, 0.6, 0.8]
[[objects]]
category = "Table"
at = [6.0, 3.0]
rot = 45
size = [1.0, 0.6, 0.8]
[[objects]]
id = "table1"
category = "desk"
at = [3.0, 3.0, 0.0]
size = [1.0, 0.6, 0.8]
[[objects]]
category = "fridge"
at = [0.5, 3.5, 0.0]
size = [0.8, 0.8, 1.8]
state = "open"
[[objects]]
category = "chef"
name = "mary"
at = [1.0, 2.0]
modifiers = ["busy"]
"""


def test_native_format(world_file: Callable[..., Path]) -> None:
    spec = load_world_spec(world_file(NATIVE))
    assert spec.name == "two rooms"
    assert spec.robot.yaw == pytest.approx(math.pi / 2)
    ids = {o.id: o.category for o in spec.objects}
    assert ids == {"table2": "table", "table3": "table", "table1": "desk", "fridge1": "fridge",
                   "chef1": "chef"}
    table3 = spec.object("table3")
    assert table3 is not None and table3.box.yaw == pytest.approx(math.pi / 4)
    assert table3.box.z == pytest.approx(0.4)
    chef = spec.object("chef1")
    assert chef is not None and chef.person and chef.box.height == pytest.approx(1.8)
    assert chef.modifiers == ("busy",)
    assert spec.object("fridge1").state is ObjectState.OPEN  # type: ignore[union-attr]
    assert spec.edges[0].kind is EdgeKind.DOOR and spec.edges[0].width == 1.0
    assert spec.room_at(6.0, 3.0) == "wp02"


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        (('size = [1.0, 0.6, 0.8]\n[[objects]]\nid = "table1"',
          'size = [1.0, 0.6]\n[[objects]]\nid = "table1"'), "objects[1].size: expected 3 numbers"),
        (('rot = 45', 'rot = "left"'), "objects[1].rot: expected a number"),
        (('modifiers = ["busy"]', 'colour = "red"'), "objects[4].colour: unknown key"),
        (('rooms = ["wp01", "wp02"]', 'rooms = ["wp01", "wp03"]'), "edges[0].rooms[1]: no room"),
        (('state = "open"', 'state = "ajar"'), "objects[3].state: expected one of"),
        (('category = "desk"', 'category = "desk"\nstate = "open"'), "cannot be open"),
        (('id = "table1"', 'id = "Table 1"'), "objects[2].id"),
        (('at = [1.0, 1.0]\nrot = 90', 'rot = 90'), "robot.at: missing"),
    ],
)
def test_native_errors_name_the_key(
    world_file: Callable[..., Path], change: tuple[str, str], fragment: str
) -> None:
    old, new = change
    assert old in NATIVE
    with pytest.raises(WorldFileError) as caught:
        load_world_spec(world_file(NATIVE.replace(old, new, 1)))
    assert fragment in caught.value.message


def test_native_syntax_error_has_a_line(world_file: Callable[..., Path]) -> None:
    with pytest.raises(WorldFileError) as caught:
        load_world_spec(world_file("format = 1\n[robot]\nat = = [1.0, 1.0]\nrot = 0\n"))
    assert caught.value.line == 3
    assert "TOML" in caught.value.message
    with pytest.raises(WorldFileError) as caught:
        load_world_spec(world_file("format = 1\n[robot]\nat = [1.0, 1.0\n"))
    assert caught.value.line == 3


def test_the_documented_example(tmp_path: Path) -> None:
    doc = Path(__file__).resolve().parents[2] / "docs" / "world-format.md"
    if not doc.is_file():
        pytest.skip("docs/world-format.md is not here")
    text = doc.read_text(encoding="utf-8")
    example = text.split("### A complete small example", 1)[1].split("```toml\n", 1)[1]
    path = tmp_path / "study.world"
    path.write_text(example.split("```", 1)[0], encoding="utf-8")
    from rosie_cli.world.simulation import Simulation
    from rosie_cli.world.types import MotorCommand

    with Simulation.load(str(path)) as sim:
        facts = sim.facts()
        assert "on(mug1,table1)" in facts and "in(ball1,cupboard1)" in facts
        assert "closed(cupboard1)" in facts and "at(alice1,wp01)" in facts
        assert sim.robot.execute(MotorCommand.MOVE_TO, "cupboard1").ok
        assert sim.robot.execute(MotorCommand.OPEN, "cupboard1").ok
        assert "ball1" in {p.id for p in sim.perception.frame().percepts}


def test_cooler_button_alarm_and_modifiers(maps_dir: Path) -> None:
    spec = load_world_spec(str(maps_dir / "conditionals-kitchen.info"))
    assert spec.object("watercooler1") is not None
    button = spec.object("button1")
    assert button is not None and ("controls", "cooler_a") in button.properties
    carton = spec.object("carton1")
    assert carton is not None and ("contents", "milk") in carton.properties
    barracks = load_world_spec(str(maps_dir / "barracks.info"))
    alarm = barracks.object("alarm1")
    assert alarm is not None and alarm.modifiers == ("firey",) and alarm.color == "red"


@pytest.mark.parametrize(
    ("table", "fragment"),
    [
        ({"kind": "object", "info_state": "open"}, "a cup cannot be open"),
        ({"kind": "receptacle", "door": False, "info_state": "closed"}, "cannot be closed"),
        ({"kind": "receptacle", "info_state": "ajar"}, "expected one of"),
        ({"kind": "receptacle", "info_state": "activated"}, "cannot be activated"),
    ],
)
def test_the_catalogue_checks_initial_states(table: dict[str, object], fragment: str) -> None:
    with pytest.raises(WorldFileError, match=fragment):
        Catalogue({"categories": {"cup": table}})
    assert default_catalogue().info("pantry").info_state == "open"
