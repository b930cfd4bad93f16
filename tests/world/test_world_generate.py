"""Generated kitchens (rosie_cli.world.generate): exactly n objects, valid, deterministic,
with the kitchen's own things and furniture unique, and what is generated on and in things
standing there."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from rosie_cli.world.generate import SIZES, kitchen_world
from rosie_cli.world.loaders.checks import world_problems
from rosie_cli.world.loaders.native import default_catalogue, parse_native
from rosie_cli.world.simulation import Simulation

KITCHEN = ("fridge", "sink", "counter", "table", "garbage", "pantry", "mug", "fork", "apple",
           "soda")


@pytest.mark.parametrize("n", SIZES)
def test_a_generated_kitchen_has_exactly_n_objects_and_is_valid(n: int) -> None:
    spec = parse_native(kitchen_world(n), path="gen.world", name="gen")
    assert len(spec.objects) == n
    assert world_problems(spec, default_catalogue()) == []
    counts = Counter(o.category for o in spec.objects)
    assert all(counts[c] == 1 for c in KITCHEN)


def test_the_same_seed_gives_the_same_world_and_another_seed_another() -> None:
    assert kitchen_world(200, 3) == kitchen_world(200, 3)
    assert kitchen_world(200, 3) != kitchen_world(200, 4)


def test_every_small_thing_stands_on_or_in_something(tmp_path: Path) -> None:
    path = tmp_path / "gen.world"
    path.write_text(kitchen_world(100), encoding="utf-8")
    with Simulation.load(str(path)) as sim:
        facts = sim.facts()
        things = [str(o["id"]) for o in sim.objects()
                  if o["category"] not in (*KITCHEN[:6], "desk", "shelves", "cupboard")]
    placed = {f.split("(")[1].split(",")[0] for f in facts if f.startswith(("on(", "in("))}
    assert len(things) > 60 and set(things) <= placed
    assert any(f.startswith("on(block") and ",box" in f for f in facts)  # stacks
    assert any(f.startswith("on(ball") and ",plate" in f for f in facts)  # pads
    assert any(f.startswith("in(") and ",cupboard" in f for f in facts)


def test_too_few_objects_for_the_kitchen_is_an_error() -> None:
    with pytest.raises(ValueError):
        kitchen_world(9)
