"""The simulated world as the agent and the faces see it: one facade over scene, robot,
perception, clock and experimenter.
"""

from __future__ import annotations

import random
from dataclasses import replace
from pathlib import Path
from types import TracebackType

from rosie_cli.world.arm import TrackedRobot
from rosie_cli.world.building import known_map, with_default_region
from rosie_cli.world.catalogue import PhysicalKind, default_catalogue
from rosie_cli.world.clock import SimClock
from rosie_cli.world.experimenter import Experimenter
from rosie_cli.world.geometry import is_in, is_on
from rosie_cli.world.liquids import contents
from rosie_cli.world.loaders import load_world_spec
from rosie_cli.world.perception import Perception
from rosie_cli.world.robot import RobotController
from rosie_cli.world.scene import Scene
from rosie_cli.world.social import quoted
from rosie_cli.world.spec import PerceptionModel, WorldSpec
from rosie_cli.world.timers import start_timers
from rosie_cli.world.tracking import Tracker
from rosie_cli.world.types import KnownMap

_RESTING_KINDS = frozenset({PhysicalKind.OBJECT, PhysicalKind.OBSTACLE, PhysicalKind.ACTIVATABLE})


class Simulation:
    """A loaded world with its robot, perception, clock and experimenter."""

    def __init__(self, spec: WorldSpec, *, seed: int = 0,
                 perception: PerceptionModel | None = None) -> None:
        spec = with_default_region(spec)
        if perception is not None:
            spec = replace(spec, perception=replace(spec.perception, model=perception))
        self.spec = spec
        self._known_map = known_map(spec)
        self.seed = seed
        self.rng = random.Random(seed)
        self.clock = SimClock()
        self.scene = Scene(spec, default_catalogue())
        noisy = spec.perception.model is PerceptionModel.NOISY
        #: the noisy perception layer's tracker (its own generator, drawn from the seed)
        self.tracker = Tracker(random.Random(f"perception:{seed}")) if noisy else None
        self.perception = Perception(self.scene, self.clock, spec.perception, self.tracker)
        self.controller = RobotController(self.scene, self.perception, self.clock)
        self.robot: RobotController | TrackedRobot = self.controller
        if noisy or spec.perception.attend is not None:
            self.robot = TrackedRobot(self.controller, self.perception)
        self._experimenter = Experimenter(self.scene, self.clock)
        start_timers(self.clock, self.scene.entities.values())

    @classmethod
    def load(cls, source: str | Path | None = None, *, seed: int = 0,
             perception: PerceptionModel | None = None) -> Simulation:
        """None -> the built-in world 'kitchen'; a bare name -> built-in
        ``rosie_cli/world/data/<name>.world``; otherwise a path: ``.info`` -> the original
        Rosie format (with an optional ``.names`` sidecar), anything else -> native format.
        Raises WorldFileError."""
        return cls(load_world_spec(source), seed=seed, perception=perception)

    def known_map(self) -> KnownMap:
        """The building's map the robot is given (regions and passages; no objects)."""
        return self._known_map

    def experiment(self, line: str) -> str:
        """Apply one experimenter command (``place fork1 on table1``); describe what happened.
        Raises ExperimenterError."""
        return self._experimenter.apply(line)

    def objects(self) -> list[dict[str, str | None]]:
        """Every entity, sorted by id: id, category, color, name and room (waypoint id)."""
        return [
            {
                "id": entity.id,
                "category": entity.category,
                "color": entity.color,
                "name": entity.name,
                "room": self.scene.room_of(entity.id),
            }
            for entity in sorted(self.scene.entities.values(), key=lambda e: e.id)
        ]

    def heard(self, person_id: str) -> list[str]:
        """What the person has heard the robot say, in order (empty if nothing)."""
        return list(self.scene.heard.get(person_id, []))

    def facts(self) -> list[str]:
        """Ground truth now, as sorted strings (``on(fork1,table1)``, ``open(fridge1)``,
        ``holding(mary1,soda1)``, ``contains(mug1,water)``,
        ``heard(alice1,"The meeting is at 1:00.")``...)."""
        scene = self.scene
        held = scene.robot.held
        facts: set[str] = set()
        if held is not None:
            facts.add(f"grabbed({held})")
        facts.update(f"holding({p},{o})" for p, held in scene.person_holding.items()
                     for o in held)
        facts.update(f"heard({p},{quoted(text)})"
                     for p, texts in scene.heard.items() for text in texts)
        room = scene.robot_room()
        if room is not None:
            facts.add(f"at(robot,{room})")
        for entity in scene.entities.values():
            if entity.is_open is not None:
                facts.add(f"{'open' if entity.is_open else 'closed'}({entity.id})")
            if entity.is_on:
                facts.add(f"activated({entity.id})")
            if (substance := contents(entity)) is not None:
                facts.add(f"contains({entity.id},{substance})")
            where = scene.room_of(entity.id)
            if where is not None:
                facts.add(f"at({entity.id},{where})")
            if (entity.kind in _RESTING_KINDS and entity.id != held
                    and scene.holder_of(entity.id) is None):
                facts.update(self._relations(entity.id))
        return sorted(facts)

    def _relations(self, entity_id: str) -> set[str]:
        """``in`` and ``on`` facts of one object."""
        entities = self.scene.entities
        box = entities[entity_id].box
        facts: set[str] = set()
        containers = {o.id for o in entities.values()
                      if o.id != entity_id and o.info.receptacle and is_in(box, o.box)}
        facts.update(f"in({entity_id},{c})" for c in containers)
        for other in entities.values():
            if other.id in containers or other.id in (entity_id, self.scene.robot.held):
                continue
            if other.kind is not PhysicalKind.PERSON and is_on(box, other.box):
                facts.add(f"on({entity_id},{other.id})")
        return facts

    def close(self) -> None:
        """Release the physics client (safe to call twice)."""
        self.scene.close()

    def __enter__(self) -> Simulation:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
