"""The vectorised view-volume test and the ray memo decide what the scalar test and fresh ray
casts decide: point for point, and thing for thing on random layouts (issue 14)."""

from __future__ import annotations

import math
import random
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from rosie_cli.world.generate import kitchen_world
from rosie_cli.world.geometry import sample_points
from rosie_cli.world.inview import contained
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.types import Box, MotorCommand, ViewVolume
from tests.world.oracle import brute_force

coordinate = st.floats(-12, 12, allow_nan=False)
angle = st.floats(-math.pi, math.pi, allow_nan=False)
views = st.builds(ViewVolume, coordinate, coordinate, st.floats(-1, 3), angle,
                  st.floats(0.1, 2 * math.pi), st.floats(0.1, math.pi),
                  st.floats(0.5, 10), st.floats(-1, 1))


def _on_boundaries(view: ViewVolume, rng: random.Random) -> list[tuple[float, float, float]]:
    """Points exactly on (as floats allow) the range, the fields' edges and the axis."""
    out = []
    for _ in range(40):
        bearing = view.yaw + rng.choice((-1, 1)) * view.hfov / 2
        distance = rng.choice((view.max_range, 1e-6, rng.uniform(0.1, view.max_range)))
        elevation = view.pitch + rng.choice((-1, 1)) * view.vfov / 2
        out.append((view.x + distance * math.cos(bearing), view.y + distance * math.sin(bearing),
                    view.z + distance * math.tan(max(min(elevation, 1.5), -1.5))))
    return out


@settings(max_examples=200, deadline=None)
@given(views, st.lists(st.tuples(coordinate, coordinate, st.floats(-2, 4)), max_size=60),
       st.integers(0, 2**32))
def test_the_vectorised_view_test_is_the_scalar_one(view: ViewVolume,
                                                    points: list[tuple[float, float, float]],
                                                    seed: int) -> None:
    points = points + _on_boundaries(view, random.Random(seed))
    assert contained(view, points) == [view.contains(*p) for p in points]


@settings(max_examples=6, deadline=None)
@given(st.integers(10, 80), st.integers(0, 10_000))
def test_perception_sees_what_it_saw_on_random_layouts(tmp_path_factory: object, n: int,
                                                       seed: int) -> None:
    rng = random.Random(seed)
    path = Path(str(tmp_path_factory.mktemp("k"))) / "k.world"  # type: ignore[attr-defined]
    path.write_text(kitchen_world(n, seed), encoding="utf-8")
    with Simulation.load(str(path), seed=seed) as sim:
        scene, perception = sim.scene, sim.perception
        movable = sorted(i for i, e in scene.entities.items() if e.info.grabbable)
        tables = sorted(i for i, e in scene.entities.items() if e.category == "table")
        seen: set[str] = set()
        for step in range(10):
            if step % 3 == 2 and movable and tables:  # the world changes: the memo forgets
                thing = rng.choice(movable)
                try:
                    sim.experiment(f"place {thing} on {rng.choice(tables)}")
                except Exception:  # no free place there: nothing moved
                    pass
            sim.robot.execute(MotorCommand.TURN, degrees=rng.choice((30.0, 45.0, 90.0)))
            expected = set(brute_force(perception, scene))
            assert perception.visible_ids() == expected
            assert {p.id for p in perception.frame().percepts} == expected
            seen |= expected
            box = scene.entities[rng.choice(sorted(scene.entities))].box
            camera = perception.view()
            points = sample_points(box)
            fresh = scene._cast([(camera.x, camera.y, camera.z)] * len(points), points)
            assert scene.cast([(camera.x, camera.y, camera.z)] * len(points), points) == fresh
        assert len(seen) > 5  # it looked at something


def test_the_memo_forgets_when_a_body_moves() -> None:
    with Simulation.load() as sim:
        scene = sim.scene
        view = sim.perception.view()
        fork = scene.entities["fork1"].box
        ray = ([(view.x, view.y, view.z)], [(fork.x, fork.y, fork.z)])
        assert scene.cast(*ray)[0].entity == "fork1"
        assert len(scene.rays) == 1
        scene.move("fork1", Box(fork.x + 3, fork.y, fork.z, 0.0, fork.length, fork.width,
                                fork.height))
        assert len(scene.rays) == 0
        assert scene.cast(*ray) == scene._cast(*ray)
        assert scene.cast(*ray)[0].entity != "fork1"


@given(st.lists(st.floats(0, 50, allow_nan=False), min_size=1, max_size=40))
def test_the_broad_phase_median_is_numpys(values: list[float]) -> None:
    import numpy as np

    from rosie_cli.world.broadphase import _median

    assert _median(np.array(values)) == float(np.median(np.array(values)))
