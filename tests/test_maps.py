"""The original agent's maps (../shared/rosie-maps), as their users would bring them: from its
start, the robot reaches every room of each building. A test per map; skipped where the maps
are not on the machine.

Named rooms are reached the way a user asks for them (``Go to the messhall.``); every region
the map joins to the start, named or not, is reached by the robot's own navigation (the free
spot at its waypoint). Regions the map joins to nothing cannot be reached, and are listed.
"""

from __future__ import annotations

from pathlib import Path

import networkx as nx
import pytest

from rosie_cli.events import AgentSaid
from rosie_cli.session import Session, SessionConfig
from rosie_cli.world.navigation import Route
from rosie_cli.world.simulation import Simulation

from .conftest import shared_maps

MAPS = ["kitchen", "kitchen_plus", "modifiers-kitchen", "conditionals-kitchen", "fill-kitchen",
        "test_env", "guide-building", "barracks", "interior-guard", "office4", "blocksworld"]
#: Regions the map itself joins to no other (their edges are commented out in the file).
UNJOINED = {"barracks": {"wp06"}, "interior-guard": {"wp06", "wp09"}}


def joined(sim: Simulation) -> set[str]:
    known = sim.known_map()
    graph = nx.Graph()
    graph.add_nodes_from(r.waypoint for r in known.regions)
    graph.add_edges_from((p.a, p.b) for p in known.passages)
    start = sim.robot.state().waypoint
    assert start is not None
    return set(nx.node_connected_component(graph, start))


@pytest.mark.parametrize("name", MAPS)
def test_every_region_the_map_joins_is_reached(name: str) -> None:
    path = shared_maps() / f"{name}.info"
    with Simulation.load(path) as sim:
        regions = {r.waypoint for r in sim.known_map().regions}
        reachable = joined(sim)
        assert regions - reachable == UNJOINED.get(name, set())
        start = (sim.scene.robot.x, sim.scene.robot.y)
        for waypoint in sorted(reachable):
            region = sim.known_map().region(waypoint)
            assert region is not None
            sim.scene.robot.x, sim.scene.robot.y = start
            spot = sim.robot.navigator.free_spot(region.x, region.y)
            assert spot is not None, waypoint
            route = sim.robot.navigator.route(*spot)
            assert isinstance(route, Route), (waypoint, route)


def named_rooms(path: Path) -> list[tuple[str, str]]:
    with Simulation.load(path) as sim:
        reachable = joined(sim)
        return [(r.waypoint, r.name) for r in sim.known_map().regions
                if r.name and r.waypoint in reachable]


@pytest.mark.parametrize("name", MAPS)
def test_every_named_room_is_reached_when_asked(name: str) -> None:
    path = shared_maps() / f"{name}.info"
    rooms = named_rooms(path)
    session = Session(SessionConfig(world=str(path)))
    try:
        for waypoint, room in rooms:
            events = session.say(f"Go to the {room}.")
            said = [e.text for e in events if isinstance(e, AgentSaid)]
            assert said == ["I'm ready for a new task."], (room, said)
            assert session.sim.robot.state().waypoint == waypoint, room
    finally:
        session.close()
