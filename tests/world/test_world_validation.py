"""Worlds checked whole: sane numbers, the robot's start, regions and doors, safe reading, and
perception that scales to thousands of objects (real loaders, real pybullet)."""

from __future__ import annotations

import math
import os
import random
import threading
from collections.abc import Callable
from pathlib import Path

import pytest

from rosie_cli.errors import WorldFileError
from rosie_cli.world.geometry import sample_points
from rosie_cli.world.loaders import load_world_spec
from rosie_cli.world.loaders.files import MAX_WORLD_BYTES
from rosie_cli.world.perception import may_be_in_view
from rosie_cli.world.placement import ring_poses
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Box, ViewVolume

ROOM = """format = 1
[robot]
at = [1.0, 1.0]

[[rooms]]
id = "wp01"
center = [3.0, 3.0]
size = [6.0, 6.0]

[[walls]]
chain = [[0, 0], [0, 6], [6, 6], [6, 0], [0, 0]]
"""
"""A 6 x 6 m walled room; the robot at (1, 1). The [robot] header is line 2, the wall's 10;
the first object added by :func:`_object` is at line 13."""


def _object(category: str, at: str, size: str, extra: str = "") -> str:
    return f'\n[[objects]]\ncategory = "{category}"\nat = {at}\nsize = {size}\n{extra}'


def _refused(path: Path) -> WorldFileError:
    with pytest.raises(WorldFileError) as caught:
        load_world_spec(str(path))
    return caught.value


def _info(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "map.info"
    path.write_text(text, encoding="utf-8")
    return path


# ---------------------------------------------------------------- sizes and numbers


def test_a_fridge_of_1e300_m_is_refused_with_its_line(world_file: Callable[..., Path]) -> None:
    # before: accepted, and approaching it made ring_poses loop for ever
    error = _refused(world_file(ROOM + _object("fridge", "[4.0, 4.0, 0.0]", "[1e300, 1.0, 2.0]")))
    assert error.line == 13  # the [[objects]] header
    assert "fridge1" in error.message and "size 1e+300 x 1 x 2 m" in error.message
    assert "from 1 mm to 100 m" in error.message
    assert error.located().startswith(f"{error.path}:13: ")


def test_a_drawer_of_1e308_m_is_refused(world_file: Callable[..., Path]) -> None:
    # before: the drawer's slide-out overflowed
    error = _refused(world_file(
        ROOM + _object("drawer", "[4.0, 4.0, 0.5]", "[1e308, 1e308, 0.2]", 'state = "open"')))
    assert "drawer1" in error.message and "out of range" in error.message


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("scale 1e300\nregion 1 0 0 0 4 4\nrobot 0 0 0\nBlock 1 1 0 0 1e10 0.1 0.1 0\n",
         "region wp01"),   # scale times the numbers overflows to inf
        ("region 1 2 2 0 4 4\nrobot 1 1 0\nBlock 3 3 0 0 1e300 1e300 0.1 0\n", "block1"),
        ("region 1 2 2 0 4 4\nrobot 1 1 0\nBlock 3 3 0 1e300 0.1 0.1 0.1 0\n", "heading"),
        ("region 1 2 2 0 4 4\nrobot 1 1 0\nBlock 3000 3 0 0 0.1 0.1 0.1 0\n", "within 1 km"),
        ("region 1 2 2 0 4 4\nrobot 1 1 0\nBlock 3 3 0 0 0.0001 0.1 0.1 0\n", "1 mm"),
    ],
)
def test_numbers_out_of_range_in_an_info_map(tmp_path: Path, text: str, fragment: str) -> None:
    error = _refused(_info(tmp_path, text))
    assert fragment in error.message and error.line is not None


@pytest.mark.parametrize("value", ["inf", "-inf", "nan", "1e400"])
def test_non_finite_numbers_are_refused(world_file: Callable[..., Path], tmp_path: Path,
                                        value: str) -> None:
    assert "expected a number" in _refused(world_file(
        ROOM + _object("block", f"[{value}, 2.0, 0.0]", "[0.1, 0.1, 0.1]"))).message
    error = _refused(_info(tmp_path, f"region 1 2 2 0 4 4\nrobot 1 {value} 0\n"))
    assert error.line == 2


def test_the_largest_object_loads_and_the_robot_finds_places_beside_it(
        world_file: Callable[..., Path]) -> None:
    big = ROOM.replace("size = [6.0, 6.0]", "size = [300.0, 300.0]")
    path = world_file(big + _object("table", "[60.0, 3.0, 0.0]", "[100.0, 1.0, 0.8]"))
    spec = load_world_spec(str(path))
    table = spec.object("table1")
    assert table is not None
    assert len(ring_poses(table.box, 0.3)) < 1000  # a bounded ring, however big the table


# ---------------------------------------------------------------- the robot's start


def test_a_robot_outside_every_room_is_refused(world_file: Callable[..., Path]) -> None:
    error = _refused(world_file(ROOM.replace("at = [1.0, 1.0]", "at = [9.0, 1.0]")))
    assert error.line == 2
    assert "the robot" in error.message and "in no region" in error.message
    assert "wp01 covers x 0 to 6, y 0 to 6" in error.message


def test_a_robot_inside_a_wall_is_refused(world_file: Callable[..., Path]) -> None:
    error = _refused(world_file(ROOM.replace("at = [1.0, 1.0]", "at = [0.1, 3.0]")))
    assert "in the wall from (0, 0) to (0, 6) (line 10)" in error.message


def test_a_robot_inside_a_table_or_a_person_is_refused(world_file: Callable[..., Path]) -> None:
    inside = _refused(world_file(ROOM + _object("table", "[1.0, 1.2, 0.0]", "[1.0, 1.0, 0.8]")))
    assert "inside table1 (a table) (line 13)" in inside.message
    near = _refused(world_file(ROOM + '\n[[objects]]\ncategory = "person"\nname = "bob"\n'
                                      "at = [1.5, 1.0]\n"))
    assert "overlapping person1 (a person)" in near.message
    # beside the table, under a lamp hanging above its height: free
    free = ROOM + _object("table", "[2.0, 1.0, 0.0]", "[0.6, 1.0, 0.8]") + \
        _object("lamp", "[1.0, 1.0, 1.5]", "[0.3, 0.3, 0.3]")
    assert load_world_spec(str(world_file(free))).object("table1") is not None


def test_a_robot_in_an_info_map_is_checked_the_same(tmp_path: Path) -> None:
    error = _refused(_info(tmp_path, "region 1 2 2 0 4 4\nrobot 1 1 0\n"
                                     "Table 1 1 0 0 1 1 0.8 0\n"))
    assert error.line == 2 and "inside table1 (a table) (line 3)" in error.message
    outside = _refused(_info(tmp_path, "region 1 2 2 0 4 4\nrobot 9 9 0\n"))
    assert outside.line == 2 and "in no region" in outside.message


# ---------------------------------------------------------------- regions, edges, empty maps


@pytest.mark.parametrize("text", ["", "\n\n# nothing but a comment\n", "scale 2\nrobot 1 1 0\n"])
def test_an_empty_info_map_is_refused(tmp_path: Path, text: str) -> None:
    assert "empty map" in _refused(_info(tmp_path, text)).message


@pytest.mark.parametrize(("size", "shown"), [("-4 4", "width -4 m"), ("4 0", "height 0 m")])
def test_a_region_of_negative_or_zero_size_is_refused(tmp_path: Path, size: str,
                                                      shown: str) -> None:
    error = _refused(_info(tmp_path, f"robot 1 1 0\nregion 1 2 2 0 4 4\nregion 2 8 2 0 {size}\n"))
    assert error.line == 3 and "region wp02" in error.message and shown in error.message
    assert "must be positive" in error.message


@pytest.mark.parametrize("line", ["edge 1 3 open", "door 1 3 door 4 2 0", "edge 1 1 open"])
def test_an_edge_or_door_to_a_missing_region_is_refused(tmp_path: Path, line: str) -> None:
    error = _refused(_info(tmp_path, "robot 1 1 0\nregion 1 2 2 0 4 4\nregion 2 6 2 0 4 4\n"
                                     f"{line}\n"))
    assert error.line == 4
    assert "there is no region wp03" in error.message or "to itself" in error.message


def test_a_region_given_twice_and_every_problem_listed(tmp_path: Path) -> None:
    error = _refused(_info(tmp_path, "robot 1 1 0\nregion 1 2 2 0 4 4\nregion 1 2 2 0 4 4\n"
                                     "region 2 6 2 0 -1 4\nedge 1 5 open\n"))
    assert error.line == 4  # the first problem's line: the negative region
    assert "line 3, region wp01: given twice (first given at line 2)" in error.message
    assert "line 5, the edge between wp01 and wp05: there is no region wp05" in error.message
    assert "(and 2 more problems:)" in error.message


# ---------------------------------------------------------------- reading the file


def test_toml_nested_5000_deep_is_a_world_file_error(world_file: Callable[..., Path]) -> None:
    # before: RecursionError from tomllib
    error = _refused(world_file("x = " + "[" * 5000 + "]" * 5000 + "\n"))
    assert "nested too deeply" in error.message


def test_deep_values_are_quoted_short(world_file: Callable[..., Path]) -> None:
    error = _refused(world_file(ROOM.replace("at = [1.0, 1.0]", "at = " + "[" * 100 + "]" * 100)))
    assert "robot.at" in error.message and len(error.message) < 200


def test_only_regular_files_of_a_few_megabytes_are_read(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.world"
    os.mkfifo(fifo)
    outcome: list[BaseException] = []
    reader = threading.Thread(target=lambda: outcome.append(_refused(fifo)), daemon=True)
    reader.start()
    reader.join(timeout=10)
    assert not reader.is_alive(), "reading a FIFO blocked"
    assert "not a regular file" in str(outcome[0])
    zero = tmp_path / "zero.world"
    zero.symlink_to("/dev/zero")
    assert "not a regular file" in _refused(zero).message
    huge = tmp_path / "huge.info"
    huge.write_bytes(b"# padding\n" * (MAX_WORLD_BYTES // 10 + 1))
    assert "too large" in _refused(huge).message
    folder = tmp_path / "folder.world"
    folder.mkdir()
    assert "folder" in _refused(folder).message
    binary = tmp_path / "binary.world"
    binary.write_bytes(b"\xff\xfe\x00")
    assert "UTF-8" in _refused(binary).message


# ---------------------------------------------------------------- perception at scale


def _crowd(count: int) -> str:
    """A room with ``count`` small blocks on a grid in front of the robot, every one in view."""
    text = ('format = 1\n[robot]\nat = [1.0, 5.0]\n[[rooms]]\nid = "wp01"\n'
            'center = [5.0, 5.0]\nsize = [10.0, 10.0]\n')
    for index in range(count):
        column, row = divmod(index, 50)
        text += _object("block", f"[{3.0 + 0.08 * column:.2f}, {3.0 + 0.08 * row:.2f}, 0.0]",
                        "[0.04, 0.04, 0.04]")
    return text


def test_two_thousand_objects_in_view_load_and_are_seen(world_file: Callable[..., Path]) -> None:
    # before: "Number of rays exceed the maximum batch size" (9 rays each, 18,000 in one batch)
    with Simulation.load(str(world_file(_crowd(2000)))) as sim:
        frame = sim.perception.frame()
        assert len(frame.percepts) == 2000
        assert sim.perception.is_visible("block1999")


def _brute_force(box: Box, view: ViewVolume) -> bool:
    """Perception's own test: the centre, or any sample point, in the view volume."""
    return any(view.contains(*p) for p in [(box.x, box.y, box.z), *sample_points(box)])


def test_the_broad_phase_keeps_everything_that_may_be_seen() -> None:
    rng = random.Random(9)
    view = ViewVolume(0.0, 0.0, 1.25, 0.7, math.radians(100), math.radians(80), 8.0,
                      math.radians(-25))
    boxes = [Box(rng.uniform(-12, 12), rng.uniform(-12, 12), rng.uniform(-1, 4),
                 rng.uniform(-math.pi, math.pi), rng.uniform(0.01, 3), rng.uniform(0.01, 3),
                 rng.uniform(0.01, 3)) for _ in range(3000)]
    kept = may_be_in_view(boxes, view)
    seen = [_brute_force(b, view) for b in boxes]
    assert all(k for k, s in zip(kept, seen, strict=True) if s)  # nothing in view left out
    assert sum(kept) < len(boxes) / 2  # and most of what is out of view is
    above = Box(0.0, 0.0, 1.3, 0.0, 0.2, 0.2, 0.2)  # right over the camera: kept, as contains
    assert may_be_in_view([above], view)[0]


def test_the_kitchen_sees_what_it_saw(kitchen: Simulation) -> None:
    # the broad phase changes nothing perception reports in the default world: at every
    # heading, what it sees is what every entity of the room, each tested, would give
    scene, perception = kitchen.scene, kitchen.perception
    room = [e for e in scene.entities.values() if scene.robot_room() in scene.rooms_of(e.id)]
    seen: set[str] = set()
    for angle in range(0, 360, 30):
        scene.robot.yaw = math.radians(angle)
        view = perception.view()
        assert perception.visible_ids() == set(perception._visible(room, view))
        kept = may_be_in_view([e.visual_box() for e in room], view)
        for entity, keep in zip(room, kept, strict=True):
            assert keep or not _brute_force(entity.visual_box(), view), (angle, entity.id)
        seen |= perception.visible_ids()
    assert {"fridge1", "table1", "fork1", "mary1"} <= seen


def test_native_key_errors_carry_the_line_of_their_table(world_file: Callable[..., Path]) -> None:
    error = _refused(world_file(ROOM + _object("fridge", "[4.0, 4.0, 0.0]", "[1.0, 1.0]")))
    assert error.line == 13 and error.message.startswith("objects[0].size: expected 3 numbers")
    robot = _refused(world_file(ROOM.replace("at = [1.0, 1.0]", 'at = "here"')))
    assert robot.line == 2 and robot.message.startswith("robot.at")
    inline = _refused(world_file('objects = [{category = "fridge", at = [4, 4], size = [1]}]\n'
                                 + ROOM))
    assert inline.line is None and "objects[0]" in inline.message  # no header to point at
