"""Motion planning: time to plan a path across a building (the largest shared map by default).

Loads the map, then plans N routes between the free spots nearest two waypoints far apart
that the map joins (each pair drawn with a seeded generator from the farthest third), with the
robot teleported to the start of each. Prints the first plan (which builds the roadmap of
every region), then the median and worst of the rest, and the mean route length.

    python bench/paths.py [MAP] [--n 20] [--seed 0]
"""

from __future__ import annotations

import argparse
import math
import random
import statistics
import time
from pathlib import Path

import networkx as nx

from rosie_cli.world.navigation import Route
from rosie_cli.world.simulation import Simulation

MAPS = Path(__file__).resolve().parents[2] / "shared" / "rosie-maps"
DEFAULT = MAPS / "interior-guard.info"


def _pairs(sim: Simulation) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """Pairs of free spots at waypoints joined by the map (some maps leave rooms unjoined)."""
    known = sim.known_map()
    graph = nx.Graph()
    graph.add_nodes_from(r.waypoint for r in known.regions)
    graph.add_edges_from((p.a, p.b) for p in known.passages)
    home = max(nx.connected_components(graph), key=len)
    spots = [sim.robot.navigator.free_spot(r.x, r.y) for r in known.regions
             if r.waypoint in home]
    found = [s for s in spots if s is not None]
    pairs = [(a, b) for a in found for b in found if a != b]
    pairs.sort(key=lambda p: -math.dist(*p))
    return pairs[: max(1, len(pairs) // 3)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("map", nargs="?", default=str(DEFAULT))
    parser.add_argument("--n", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    with Simulation.load(args.map) as sim:
        pairs = _pairs(sim)
        times: list[float] = []
        lengths: list[float] = []
        for _ in range(args.n + 1):
            start, goal = rng.choice(pairs)
            sim.scene.robot.x, sim.scene.robot.y = start
            began = time.perf_counter()
            route = sim.robot.navigator.route(*goal)
            times.append(time.perf_counter() - began)
            if isinstance(route, Route):
                lengths.append(route.length)
        first, rest = times[0], times[1:]
        print(f"map: {Path(args.map).name}, {len(sim.known_map().regions)} regions, "
              f"{len(sim.scene.entities)} entities")
        print(f"first plan (builds every region's roadmap): {first * 1000:.1f} ms")
        print(f"then {len(rest)} plans: median {statistics.median(rest) * 1000:.2f} ms, "
              f"worst {max(rest) * 1000:.2f} ms")
        print(f"routes found: {len(lengths)}/{len(times)}, mean length "
              f"{statistics.mean(lengths) if lengths else 0:.1f} m")


if __name__ == "__main__":
    main()
