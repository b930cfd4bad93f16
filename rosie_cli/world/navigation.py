"""Motion planning for the robot's base: a path over the free space, within and between regions.

The robot is a disc; it may stand wherever its centre keeps ``clearance`` (its radius, less the
collision slop) from every obstacle (:mod:`rosie_cli.world.clearance`) and lies in a region of
the map. It moves from region to region only through the passages of the map: the doorway, or
anywhere along the border two openly joined regions share.

The planner is a visibility roadmap searched with networkx's A*:

- *portal* nodes are points on the border of two regions joined by a passage (every
  ``PORTAL_STEP`` along the shared border, and the doorway point), fixed for the map;
- each region has its own nodes: the corners of the obstacles reaching into it, grown by the
  robot's radius and a margin, which are the only places a shortest path bends;
- each region's edges join its nodes and portals pairwise where the robot's disc swept along the
  segment stays clear (a region is a rectangle, so such a segment never leaves it).

Region roadmaps are built on first use and rebuilt only when the obstacles reaching into the
region change (something put down, a door opened, a person who moved). A route query adds the
robot's position and the goal to the graph, runs A* and takes them out again. When the goal
itself is taken (a table on a room's centre), the nearest free spot of its region within
``FREE_SPOT_RADIUS`` is the goal instead. When there is no route, the planner says what is in
the way: the first obstacle on the route that would exist with only the walls.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass, field

import networkx as nx
import numpy as np

from rosie_cli.world.clearance import WALL, Footprint, Obstacles, footprints
from rosie_cli.world.scene import COLLISION_SLOP, Scene
from rosie_cli.world.spec import RoomSpec, WorldSpec

Point = tuple[float, float]

#: Margin (m) beyond the robot's radius at which roadmap corners stand off obstacles.
NODE_MARGIN = 0.03
#: Spacing (m) of portal points along a border two regions share.
PORTAL_STEP = 0.5
#: How far (m) from a taken goal the planner looks for a free spot instead.
FREE_SPOT_RADIUS = 1.5
_RING_STEP = 0.05
_RING_ANGLES = 24
_START, _GOAL = -1, -2


@dataclass(frozen=True)
class Route:
    """A way from ``start`` (where the robot is) to ``goal`` (the given goal, or the free
    spot nearest it): the points to drive through in order, the goal last."""

    start: Point
    points: tuple[Point, ...]
    goal: Point

    @property
    def length(self) -> float:
        return sum(math.dist(a, b) for a, b in itertools.pairwise((self.start, *self.points)))


@dataclass(frozen=True)
class NoRoute:
    """Why there is no way: ``blockers`` (obstacle names, first on the way first) block every
    route that the walls alone would leave; none means the walls (or the map) leave no way."""

    reason: str
    blockers: tuple[str, ...] = ()


@dataclass
class _RegionMap:
    signature: tuple[Footprint, ...]
    nodes: list[int] = field(default_factory=list)
    edges: list[tuple[int, int]] = field(default_factory=list)


class Roadmap:
    """The roadmap of one obstacle filter over a map (all obstacles, or the walls only)."""

    def __init__(self, spec: WorldSpec, clearance: float, grow: float) -> None:
        self.spec = spec
        self.clearance = clearance
        self.grow = grow
        self.graph: nx.MultiGraph = nx.MultiGraph()
        self.xy: dict[int, Point] = {}
        self._ids = itertools.count()
        self._rooms = {room.id: room for room in spec.rooms}
        self._portals: dict[str, list[int]] = {room.id: [] for room in spec.rooms}
        self._regions: dict[str, _RegionMap] = {}
        self._add_portals()

    # ------------------------------------------------------------------ building

    def _node(self, point: Point) -> int:
        ident = next(self._ids)
        self.xy[ident] = point
        self.graph.add_node(ident)
        return ident

    def _add_portals(self) -> None:
        done: dict[tuple[str, str], list[Point]] = {}
        for edge in self.spec.edges:
            a, b = sorted((edge.a, edge.b))
            if a not in self._rooms or b not in self._rooms or a == b:
                continue
            points = done.setdefault((a, b), [])
            door = (edge.x, edge.y) if edge.x is not None and edge.y is not None else None
            points += [p for p in _portal_points(self._rooms[a], self._rooms[b], door)
                       if p not in points]
        for (a, b), points in sorted(done.items()):
            for point in points:
                ident = self._node(point)
                self._portals[a].append(ident)
                self._portals[b].append(ident)

    def refresh(self, obstacles: Obstacles) -> None:
        """Rebuild the roadmap of every region whose obstacles changed."""
        grown = self.clearance + 1e-6
        for room in self.spec.rooms:
            mask = obstacles.near(room.x - room.width / 2 - grown, room.y - room.height / 2
                                  - grown, room.x + room.width / 2 + grown,
                                  room.y + room.height / 2 + grown)
            signature = tuple(f for f, keep in zip(obstacles.items, mask, strict=True) if keep)
            built = self._regions.get(room.id)
            if built is None or built.signature != signature:
                self._rebuild(room, signature, obstacles.subset(mask))

    def _rebuild(self, room: RoomSpec, signature: tuple[Footprint, ...], near: Obstacles) -> None:
        old = self._regions.pop(room.id, None)
        if old is not None:
            self.graph.remove_edges_from((u, v, room.id) for u, v in old.edges)
            self.graph.remove_nodes_from(old.nodes)
            for ident in old.nodes:
                del self.xy[ident]
        built = _RegionMap(signature)
        corners = [p for f in signature for p in f.corners(self.grow)
                   if self.spec.room_at(*p) == room.id]
        if corners:
            xs, ys = np.array([p[0] for p in corners]), np.array([p[1] for p in corners])
            free = near.free(xs, ys, self.clearance + 1e-6)
            built.nodes = [self._node(p) for p, ok in zip(corners, free, strict=True) if ok]
        nodes = built.nodes + self._portals[room.id]
        for u, v in self._visible_pairs(nodes, near):
            self.graph.add_edge(u, v, key=room.id, weight=math.dist(self.xy[u], self.xy[v]))
            built.edges.append((u, v))
        self._regions[room.id] = built

    def _visible_pairs(self, nodes: list[int], near: Obstacles) -> Iterator[tuple[int, int]]:
        if len(nodes) < 2:
            return
        first, second = np.triu_indices(len(nodes), k=1)
        points = np.array([self.xy[n] for n in nodes])
        clear = near.clear(points[first, 0], points[first, 1], points[second, 0],
                           points[second, 1], self.clearance)
        for i, j in zip(first[clear], second[clear], strict=True):
            yield nodes[i], nodes[j]

    # ------------------------------------------------------------------ searching

    def search(self, start: Point, goal: Point, obstacles: Obstacles) -> list[Point] | None:
        """The shortest way from start to goal over the roadmap (both included), or None."""
        here, there = self.spec.room_at(*start), self.spec.room_at(*goal)
        if here is None or there is None:
            return None
        self.refresh(obstacles)
        self.xy[_START], self.xy[_GOAL] = start, goal
        try:
            self._attach(_START, here, obstacles, from_start=True)
            self._attach(_GOAL, there, obstacles, from_start=False)
            if not self.graph.has_node(_START) or not self.graph.has_node(_GOAL):
                return None
            path = nx.astar_path(self.graph, _START, _GOAL, heuristic=self._straight,
                                 weight="weight")
            return [self.xy[n] for n in path]
        except nx.NetworkXNoPath:
            return None
        finally:
            for ident in (_START, _GOAL):
                if self.graph.has_node(ident):
                    self.graph.remove_node(ident)
                self.xy.pop(ident, None)

    def _straight(self, u: int, v: int) -> float:
        return math.dist(self.xy[u], self.xy[v])

    def _attach(self, ident: int, room: str, obstacles: Obstacles, from_start: bool) -> None:
        built = self._regions[room]
        nodes = built.nodes + self._portals[room]
        if not nodes:
            return
        x, y = self.xy[ident]
        points = np.array([self.xy[n] for n in nodes])
        xs, ys = np.full(len(nodes), x), np.full(len(nodes), y)
        if from_start:
            clear = obstacles.clear(xs, ys, points[:, 0], points[:, 1], self.clearance, True)
        else:  # into the goal: the same test as the segment from the node
            clear = obstacles.clear(points[:, 0], points[:, 1], xs, ys, self.clearance)
        for node, ok in zip(nodes, clear, strict=True):
            if ok:
                self.graph.add_edge(ident, node, key="query",
                                    weight=math.dist((x, y), self.xy[node]))


class Navigator:
    """Plans routes for the robot of a scene."""

    def __init__(self, scene: Scene) -> None:
        self._scene = scene
        robot = scene.robot
        self.clearance = robot.radius - COLLISION_SLOP
        grow = robot.radius + NODE_MARGIN
        self._all = Roadmap(scene.spec, self.clearance, grow)
        #: a roadmap of its own for finding out what is in the way (so that trying obstacle
        #: sets there leaves the other's regions as they are)
        self._probe = Roadmap(scene.spec, self.clearance, grow)

    def obstacles(self) -> Obstacles:
        return Obstacles(footprints(self._scene))

    def free_at(self, x: float, y: float, obstacles: Obstacles | None = None) -> bool:
        """Whether the robot could stand at (x, y): in a region, clear of everything."""
        if self._scene.spec.room_at(x, y) is None:
            return False
        obstacles = obstacles or self.obstacles()
        return bool(obstacles.free(np.array([x]), np.array([y]), self.clearance)[0])

    def free_spot(self, x: float, y: float) -> Point | None:
        """(x, y) if the robot could stand there, else the free spot of its region nearest
        it (within ``FREE_SPOT_RADIUS``), else None."""
        if self._scene.spec.room_at(x, y) is None:
            return None
        spots = self._goals((x, y), self.obstacles(), count=1)
        return spots[0] if spots else None

    def route(self, x: float, y: float) -> Route | NoRoute:
        """A way from where the robot is to (x, y), or the free spot nearest it."""
        robot = self._scene.robot
        start = (robot.x, robot.y)
        spec = self._scene.spec
        if spec.room_at(x, y) is None:
            return NoRoute("outside")
        obstacles = self.obstacles()
        if spec.room_at(*start) is None:
            return NoRoute("lost")
        goals = self._goals((x, y), obstacles)
        if not goals:
            return NoRoute("taken", tuple(obstacles.blockers(x, y, x, y, self.clearance)))
        for goal in goals:
            path = self._path(start, goal, obstacles)
            if path is not None:
                points = [p for p, q in itertools.pairwise(path) if p != q] + [goal]
                return Route(start, tuple(points[1:]), goal)
        return self._why(start, goals[0], obstacles)

    def _path(self, start: Point, goal: Point, obstacles: Obstacles) -> list[Point] | None:
        if self._direct(start, goal, obstacles):
            return [start, goal]
        return self._all.search(start, goal, obstacles)

    def _direct(self, start: Point, goal: Point, obstacles: Obstacles) -> bool:
        spec = self._scene.spec
        here = spec.room_at(*start)
        room = spec.room(here) if here is not None else None
        if room is None or not (room.contains(*goal) and spec.room_at(*goal) == here):
            return False
        near = obstacles.subset(obstacles.near(min(start[0], goal[0]) - 1, min(start[1], goal[1])
                                               - 1, max(start[0], goal[0]) + 1,
                                               max(start[1], goal[1]) + 1))
        return bool(near.clear(np.array([start[0]]), np.array([start[1]]), np.array([goal[0]]),
                               np.array([goal[1]]), self.clearance, from_start=True)[0])

    def _goals(self, goal: Point, obstacles: Obstacles, count: int = 3) -> list[Point]:
        """The goal if it is free, else up to ``count`` free spots of its region nearest it."""
        spec = self._scene.spec
        region = spec.room_at(*goal)
        if self.free_at(*goal, obstacles):
            return [goal]
        room = spec.room(region) if region is not None else None
        if room is None:
            return []
        radii = np.repeat(np.arange(1, int(FREE_SPOT_RADIUS / _RING_STEP) + 1) * _RING_STEP,
                          _RING_ANGLES)
        angles = np.tile(np.arange(_RING_ANGLES) * (2 * math.pi / _RING_ANGLES),
                         len(radii) // _RING_ANGLES)
        xs, ys = goal[0] + radii * np.cos(angles), goal[1] + radii * np.sin(angles)
        inside = (np.abs(xs - room.x) <= room.width / 2) & (np.abs(ys - room.y) <= room.height / 2)
        xs, ys = xs[inside], ys[inside]
        free = obstacles.free(xs, ys, self.clearance + 1e-6)
        found: list[Point] = []
        for x, y in zip(xs[free], ys[free], strict=True):
            point = (float(x), float(y))
            if spec.room_at(*point) == region and \
                    all(math.dist(point, f) > 2 * _RING_STEP for f in found):
                found.append(point)
                if len(found) >= count:
                    break
        return found

    def _why(self, start: Point, goal: Point, obstacles: Obstacles) -> NoRoute:
        """What is in the way: of the things on the way the walls alone leave, the fewest
        (first on the way first) without which there would be a way."""
        walls = Obstacles([f for f in obstacles.items if f.name == WALL])
        relaxed = self._probe.search(start, goal, walls)
        if relaxed is None:
            return NoRoute("walled")
        on_way: list[str] = []
        for a, b in itertools.pairwise(relaxed):
            for name in obstacles.blockers(a[0], a[1], b[0], b[1], self.clearance,
                                           from_start=a == start):
                if name != WALL and name not in on_way:
                    on_way.append(name)
        removed: list[str] = []
        for name in on_way:  # take things away, first on the way first, until there is a way
            removed.append(name)
            if self._probe_route(start, goal, obstacles, removed):
                break
        else:
            return NoRoute("blocked", tuple(on_way))
        needed = [n for n in removed  # keep only those whose taking away was needed
                  if not self._probe_route(start, goal, obstacles, [m for m in removed if m != n])]
        return NoRoute("blocked", tuple(needed or removed))

    def _probe_route(self, start: Point, goal: Point, obstacles: Obstacles,
                     without: list[str]) -> bool:
        kept = Obstacles([f for f in obstacles.items if f.name not in without])
        return self._probe.search(start, goal, kept) is not None


def _portal_points(a: RoomSpec, b: RoomSpec, door: Point | None) -> list[Point]:
    """Points where the robot can cross from region a into b: along the part of their
    borders they share (or the area where they overlap), and the doorway point."""
    x0 = max(a.x - a.width / 2, b.x - b.width / 2)
    x1 = min(a.x + a.width / 2, b.x + b.width / 2)
    y0 = max(a.y - a.height / 2, b.y - b.height / 2)
    y1 = min(a.y + a.height / 2, b.y + b.height / 2)
    if x0 > x1 + 1e-6 or y0 > y1 + 1e-6:
        return []
    points = [(x, y) for x in _steps(x0, x1) for y in _steps(y0, y1)]
    if door is not None:
        projected = (min(max(door[0], x0), x1), min(max(door[1], y0), y1))
        points.insert(0, projected)
    return points


def _steps(lo: float, hi: float) -> list[float]:
    """Evenly spaced values from lo to hi, at most ``PORTAL_STEP`` apart, centred."""
    if hi - lo < 1e-6:
        return [(lo + hi) / 2]
    count = max(1, math.ceil((hi - lo) / PORTAL_STEP))
    step = (hi - lo) / count
    return [lo + step * (i + 0.5) for i in range(count)]
