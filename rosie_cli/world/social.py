"""Commands about people and time: ``GIVE``, ``SAY`` and ``WAIT`` (ch. 7.3.4, 7.6).

``GIVE`` hands the held object to a person who is visible and within reach; the person then
holds it in front of them (``holding(PERSON,OBJ)``), beside whatever else they hold (a person
holds any number of things) unless that row would run into something (``NO_ROOM``), and it
moves with them. ``SAY`` speaks a sentence: to the instructor when there is no target, else to
a person, who hears it (``heard(PERSON,"...")``) only if they are in the robot's region; said
to someone who is not there, it fails with ``NOT_HEARD`` but takes its time, since the robot
did say it. ``WAIT`` lets time pass (the clock's timers go off on the way).
"""

from __future__ import annotations

import math

from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.driving import failed, succeeded
from rosie_cli.world.entities import Entity, hand_layout
from rosie_cli.world.geometry import grown, is_reachable, overlaps
from rosie_cli.world.perception import Perception, robot_state
from rosie_cli.world.placement import SPOT_CLEARANCE
from rosie_cli.world.relocation import floor_spot
from rosie_cli.world.scene import Scene
from rosie_cli.world.types import CommandResult, Failure, MotorCommand

GIVE_S = 3.0
#: Speaking takes this long per word, and at least ``MIN_SAY_S``.
SAY_S_PER_WORD = 0.4
MIN_SAY_S = 1.0


def say_duration(text: str) -> float:
    """How long saying the sentence takes."""
    return max(MIN_SAY_S, SAY_S_PER_WORD * len(text.split()))


def quoted(text: str) -> str:
    """A sentence as a fact argument: in double quotes, ``"`` and ``\\`` escaped."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


#: What makes someone follow the robot ("Follow me to the lab.")
FOLLOW_ME = "follow me"


class Social:
    """Giving things to people, speaking to them, waiting."""

    def __init__(self, scene: Scene, perception: Perception) -> None:
        #: people told "Follow me ...": they come along when the robot changes rooms
        self.following: set[str] = set()
        self._scene = scene
        self._perception = perception

    def give(self, entity: Entity, destination: str | None) -> CommandResult:
        """Hand the held ``entity`` to the person ``destination``."""
        command = MotorCommand.GIVE
        if destination is None:
            raise ValueError("GIVE needs a destination (the person's id)")
        if self._scene.robot.held != entity.id:
            return failed(command, Failure.NOT_HOLDING, f"the robot is not holding {entity.id}")
        person = self._person(command, destination)
        if isinstance(person, CommandResult):
            return person
        if not self._perception.is_visible(person.id):
            return failed(command, Failure.NOT_VISIBLE, f"{person.id} is not visible")
        if not is_reachable(robot_state(self._scene), person.box):
            return failed(command, Failure.NOT_REACHABLE, f"{person.id} is out of reach")
        blocker = self._in_the_way(person, entity)
        if blocker is not None:
            return failed(command, Failure.NO_ROOM, f"no room in front of {person.id} for "
                                                    f"{entity.id}: {blocker} is in the way")
        self._scene.give(person.id)
        return succeeded(command, GIVE_S, f"gave {entity.id} to {person.id}")

    def _in_the_way(self, person: Entity, entity: Entity) -> str | None:
        """What would overlap the things the person holds, with ``entity`` among them."""
        held = [*self._scene.held_by(person.id), entity.id]
        boxes = hand_layout(person.box, [self._scene.entities[i].box for i in held])
        skip = {person.id, *held}
        for box in boxes:
            padded = grown(box, -SPOT_CLEARANCE / 2)
            for other_id, other in self._scene.entities.items():
                if other_id not in skip and overlaps(padded, other.box):
                    return other_id
            if any(overlaps(padded, wall) for wall in self._scene.wall_boxes):
                return "a wall"
        return None

    def say(self, target: str | None, text: str | None) -> CommandResult:
        """Say ``text`` to the person ``target`` (None: to the instructor)."""
        command = MotorCommand.SAY
        if text is None or not text.strip():
            raise ValueError("SAY needs a text")
        if target is None:
            return succeeded(command, say_duration(text), f"said {quoted(text)}")
        person = self._person(command, target)
        if isinstance(person, CommandResult):
            return person
        here = self._scene.robot_room()
        if here is None or self._scene.room_of(person.id) != here:
            return CommandResult(command, False, say_duration(text), Failure.NOT_HEARD,
                                 f"{person.id} is not here to hear it")
        self._scene.heard.setdefault(person.id, []).append(text)
        if text.strip().lower().startswith(FOLLOW_ME):  # they come along until told else
            self.following.add(person.id)
        else:
            self.following.discard(person.id)
        return succeeded(command, say_duration(text), f"said {quoted(text)} to {person.id}")

    def come_along(self) -> None:
        """Who was told "Follow me" follows the robot into the room it drove into: they stand
        where someone put in that room would (the people of the simulation walk no other
        way)."""
        here = self._scene.robot_room()
        room = next((r for r in self._scene.spec.rooms if r.id == here), None)
        for person_id in sorted(self.following):
            if room is None or self._scene.room_of(person_id) == here:
                continue
            spot = floor_spot(self._scene, person_id, room)
            if spot is not None:
                self._scene.let_go(person_id)
                self._scene.move(person_id, spot)

    def wait(self, seconds: float | None) -> CommandResult:
        """Do nothing for ``seconds`` (the clock advances by that)."""
        if seconds is None or not math.isfinite(seconds) or seconds < 0:
            raise ValueError(f"WAIT needs a number of seconds >= 0, got {seconds!r}")
        return succeeded(MotorCommand.WAIT, float(seconds), f"waited {seconds:g} seconds")

    def _person(self, command: MotorCommand, entity_id: str) -> Entity | CommandResult:
        """The person with that id, or the failure to report."""
        entity = self._scene.entities.get(entity_id)
        if entity is None:
            return failed(command, Failure.UNKNOWN_TARGET, f"there is no {entity_id!r} here")
        if entity.kind is not PhysicalKind.PERSON:
            return failed(command, Failure.NOT_A_PERSON,
                          f"{entity.id} is a {entity.category}, not a person")
        return entity
