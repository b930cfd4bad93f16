"""The experimenter's commands: changes to the world made behind the robot's back.

A command is the text after ``!`` in a session (``place fork1 on table1``). Each returns a
short past-tense description, or raises :class:`ExperimenterError` with a readable message.
``place OBJ on|in DEST`` puts it at the free spot nearest the front of the destination (the
side its heading points to: a surface's edge, a cupboard's opening), nearest the middle of a
drawer, or just behind the middle of an open-top basin (so it is not hidden under the near
rim), and never further back than the robot can reach from the front.
``teleport OBJ X Y Z [ROOM]``: without ROOM, X Y Z are world coordinates; with ROOM (a
waypoint id or a room name), X and Y are relative to that room's centre. Z is always the
height of the object's base above the floor. ``move OBJ ROOM`` puts an object or a person on
the floor of the room (a waypoint id or a room name), clear of the robot's way, or, if the floor
has no room for an object, on a surface there (:mod:`rosie_cli.world.relocation`); ``move robot
ROOM`` puts the robot at the room's waypoint. ``give OBJ PERSON`` puts the object in the
person's hands, beside what they hold. Placing, teleporting or moving an object the robot or a
person holds takes it out of their hands; a teleported or moved person carries what they hold.
``remove OBJ`` takes an object or a person out of every room (off stage, where
perception never looks; ``move OBJ ROOM`` brings it back).
``fill OBJ SUBSTANCE`` and ``empty OBJ`` set what a container holds (``world.liquids``).
The original harness's ``CMD ...`` lines are read by :mod:`rosie_cli.world.harness`.
"""

from __future__ import annotations

import difflib
import math

from rosie_cli.errors import ExperimenterError
from rosie_cli.world import liquids
from rosie_cli.world.catalogue import PhysicalKind
from rosie_cli.world.clock import SimClock
from rosie_cli.world.entities import Entity, hand_layout
from rosie_cli.world.experimenter_verbs import ROBOT_WORD, USAGE, Verb
from rosie_cli.world.geometry import circle_hits_box, grown, overlaps
from rosie_cli.world.handling import (
    deep_in_reach,
    find_spot,
    front_of,
    set_open,
    slide_blocker,
)
from rosie_cli.world.harness import CMD_WORD, Harness
from rosie_cli.world.placement import SPOT_CLEARANCE
from rosie_cli.world.quantities import (
    HOURS,
    MINUTES,
    POSITION_LIMIT_M,
    WAIT_LIMIT_S,
    clock_part,
    decimal,
    position,
)
from rosie_cli.world.relocation import floor_spot, offstage_spot, robot_spot
from rosie_cli.world.scene import Scene
from rosie_cli.world.spec import RoomSpec
from rosie_cli.world.timers import switch
from rosie_cli.world.types import Box, Relation

_LIQUID = frozenset({Verb.FILL, Verb.EMPTY})
_PLACEABLE = frozenset({PhysicalKind.OBJECT, PhysicalKind.OBSTACLE, PhysicalKind.ACTIVATABLE})
_TELEPORTABLE = _PLACEABLE | {PhysicalKind.PERSON}


#: How far behind its front edge something may be placed: so the robot, standing in front,
#: can still reach it.
FRONT_DEPTH = 0.45


def _near_front(spot: Box, dest: Box) -> bool:
    """Whether a spot is within reach of someone standing at the destination's front."""
    along = (spot.x - dest.x) * math.cos(dest.yaw) + (spot.y - dest.y) * math.sin(dest.yaw)
    half = max(spot.half_extents_xy())
    return dest.length / 2 - along - half <= FRONT_DEPTH


class Experimenter:
    """Applies experimenter commands to a scene and a clock."""

    def __init__(self, scene: Scene, clock: SimClock) -> None:
        self._scene = scene
        self._clock = clock
        self._line = ""
        self._harness = Harness(scene, self._run)

    def apply(self, line: str) -> str:
        """Apply one command (native, or the original harness's ``CMD ...``); return what
        happened, in the past tense."""
        self._line = line.strip().removeprefix("!").strip()
        words = self._line.split()
        if not words:
            raise self._error("empty experimenter command", hint=self._verbs())
        if words[0].upper() == CMD_WORD:
            return self._harness.apply(words[1:], self._line)
        return self._run(words)

    def _run(self, words: list[str]) -> str:
        verb = self._verb(words[0])
        args = words[1:]
        if verb in (Verb.OPEN, Verb.CLOSE):
            return self._open_close(verb, args)
        if verb in (Verb.ON, Verb.OFF):
            return self._switch(verb, args)
        if verb in (Verb.FILL, Verb.EMPTY):
            return self._liquid(verb, args)
        plain = {Verb.PLACE: self._place, Verb.TELEPORT: self._teleport, Verb.MOVE: self._move,
                 Verb.GIVE: self._give, Verb.SET_TIME: self._set_time, Verb.WAIT: self._wait,
                 Verb.REMOVE: self._remove}
        return plain[verb](args)

    # ------------------------------------------------------------------ parsing

    def _error(self, message: str, hint: str = "") -> ExperimenterError:
        return ExperimenterError(message, hint=hint, command=self._line)

    @staticmethod
    def _verbs() -> str:
        # fill/empty (liquids) are left out of the list so that golden traces stand
        return "verbs: " + ", ".join(USAGE[v] for v in Verb if v not in _LIQUID) + \
            "; or the original harness's CMD lines (CMD move OBJ ROOM .)"

    def _verb(self, word: str) -> Verb:
        try:
            return Verb(word.lower())
        except ValueError:
            close = difflib.get_close_matches(word.lower(), [v.value for v in Verb], n=1)
            guess = f" (did you mean {close[0]!r}?)" if close else ""
            raise self._error(f"unknown experimenter verb {word!r}{guess}; {self._verbs()}",
                              hint=self._verbs()) from None

    def _arity(self, verb: Verb, args: list[str], counts: tuple[int, ...]) -> None:
        if len(args) not in counts:
            raise self._error(f"wrong arguments for {verb.value}: expected '{USAGE[verb]}'",
                              hint=USAGE[verb])

    def _entity(self, word: str) -> Entity:
        entity = self._scene.entities.get(word)
        if entity is not None:
            return entity
        ids = list(self._scene.entities)
        close = difflib.get_close_matches(word.lower(), ids, n=3, cutoff=0.5)
        guess = f"; did you mean {', '.join(close)}?" if close else ""
        raise self._error(f"no object {word!r} in this world{guess}",
                          hint="objects are named by their world ids (fork1, table1...)")

    # ------------------------------------------------------------------ verbs

    def _place(self, args: list[str]) -> str:
        self._arity(Verb.PLACE, args, (3,))
        obj, word, dest = self._entity(args[0]), args[1].lower(), self._entity(args[2])
        if word not in ("on", "in"):
            raise self._error(f"expected 'on' or 'in', got {args[1]!r}", hint=USAGE[Verb.PLACE])
        relation = Relation(word)
        if obj.kind not in _PLACEABLE:
            raise self._error(f"{obj.id} is a {obj.category}: only objects can be placed")
        if obj.id == dest.id:
            raise self._error(f"cannot place {obj.id} {word} itself")
        if relation is Relation.ON and not dest.info.surface:
            raise self._error(f"{dest.id} is not a surface: nothing can be placed on it")
        if relation is Relation.IN and not dest.info.receptacle:
            raise self._error(f"{dest.id} is not a receptacle: nothing can be placed in it")
        holder = self._scene.holder_of(dest.id)
        if holder is not None:
            raise self._error(f"{holder} is holding {dest.id}: nothing can be placed {word} it")
        spot = self._spot(obj, dest, relation)
        if spot is None:
            raise self._error(f"impossible placement: no free spot for {obj.id} {word} {dest.id}")
        self._put(obj, spot)
        liquids.put_in(self._scene, obj, dest)
        return f"placed {obj.id} {word} {dest.id}"

    def _spot(self, obj: Entity, dest: Entity, relation: Relation) -> Box | None:
        """Where ``place`` puts the object on or in the destination (see the docstring)."""
        toward: tuple[float, float] | None = front_of(dest)
        if relation is Relation.IN and dest.kind is PhysicalKind.DRAWER:
            toward = None
        elif relation is Relation.IN and dest.kind is PhysicalKind.BASIN:
            toward = deep_in_reach(dest)
        return find_spot(self._scene, obj, dest, relation, toward=toward,
                         accept=lambda box: _near_front(box, dest.box))

    def _put(self, obj: Entity, box: Box) -> None:
        if self._scene.robot.held == obj.id:
            self._scene.release(box)
        else:
            self._scene.let_go(obj.id)
            self._scene.move(obj.id, box)

    def _open_close(self, verb: Verb, args: list[str]) -> str:
        self._arity(verb, args, (1,))
        entity = self._entity(args[0])
        if not entity.openable:
            raise self._error(f"{entity.id} cannot be opened or closed")
        want = verb is Verb.OPEN
        if entity.is_open == want:
            return f"{entity.id} was already {'open' if want else 'closed'}"
        if want and entity.kind is PhysicalKind.DRAWER:
            blocker = slide_blocker(self._scene, entity)
            if blocker is not None:
                raise self._error(f"{entity.id} cannot slide out: {blocker} is in the way")
        if not want and entity.kind is PhysicalKind.DOOR:
            blocker = self._in_doorway(entity)
            if blocker is not None:
                raise self._error(f"{entity.id} cannot close: {blocker} stands in the doorway")
        set_open(self._scene, entity, want)
        return f"{'opened' if want else 'closed'} {entity.id}"

    def _in_doorway(self, door: Entity) -> str | None:
        """What would be shut in the door's leaf: ``'the robot'``, an entity id, or None."""
        robot = self._scene.robot
        if circle_hits_box(robot.x, robot.y, robot.radius, door.box):
            return "the robot"
        leaf = grown(door.box, -SPOT_CLEARANCE / 2)
        return next((e.id for e in self._scene.entities.values()
                     if e.id != door.id and overlaps(leaf, e.box)), None)

    def _switch(self, verb: Verb, args: list[str]) -> str:
        self._arity(verb, args, (1,))
        entity = self._entity(args[0])
        if not entity.activatable:
            raise self._error(f"{entity.id} cannot be turned on or off")
        want = verb is Verb.ON
        if entity.is_on == want:
            return f"{entity.id} was already {verb.value}"
        switch(self._clock, entity, want)
        return f"turned {verb.value} {entity.id}"

    def _teleport(self, args: list[str]) -> str:
        if len(args) < 4:
            raise self._error(f"wrong arguments for teleport: expected '{USAGE[Verb.TELEPORT]}'",
                              hint=USAGE[Verb.TELEPORT])
        values = [position(a) for a in args[1:4]]
        if any(v is None for v in values):
            raise self._error(f"expected numbers X Y Z within {POSITION_LIMIT_M:g} m of the "
                              f"origin, got {' '.join(args[1:4])!r}", hint=USAGE[Verb.TELEPORT])
        x, y, z = (float(v) for v in values if v is not None)
        room_word = " ".join(args[4:])
        if room_word:
            room = self._room(room_word)
            x, y = room.x + x, room.y + y
        if max(abs(x), abs(y)) > POSITION_LIMIT_M:
            raise self._error(f"impossible placement: ({x:g}, {y:g}) is more than "
                              f"{POSITION_LIMIT_M:g} m from the origin")
        if args[0].lower() == ROBOT_WORD:
            return self._teleport_robot(x, y)
        return self._teleport_entity(self._entity(args[0]), x, y, z)

    def _room(self, word: str) -> RoomSpec:
        room = self._scene.spec.room_named(word)
        if room is None:
            rooms = ", ".join(r.id + (f" ({r.name})" if r.name else "")
                              for r in self._scene.spec.rooms) or "none"
            raise self._error(f"no room {word!r}; rooms: {rooms}",
                              hint="a room is named by its waypoint id (wp03) or its name")
        return room

    def _teleport_robot(self, x: float, y: float) -> str:
        robot = self._scene.robot
        if self._scene.spec.room_at(x, y) is None:
            raise self._error(f"impossible placement: ({x:g}, {y:g}) is outside every room")
        if self._scene.robot_collides(x, y):
            raise self._error(f"impossible placement: the robot would collide at ({x:g}, {y:g})")
        robot.x, robot.y = x, y
        self._scene.update_held()
        return f"teleported the robot to ({x:g}, {y:g}) in {self._scene.robot_room()}"

    def _teleport_entity(self, entity: Entity, x: float, y: float, z: float) -> str:
        if entity.kind not in _TELEPORTABLE:
            raise self._error(
                f"{entity.id} is furniture: only objects, people and the robot can be teleported"
            )
        box = entity.box.moved_to(x, y, z + entity.box.height / 2)
        carried = self._scene.held_by(entity.id)  # goes with the person
        ignore = {entity.id, self._scene.robot.held, *carried}
        self._check_free(entity.id, box, ignore)
        boxes = hand_layout(box, [self._scene.entities[c].box for c in carried])
        for carried_id, carried_box in zip(carried, boxes, strict=True):
            self._check_free(carried_id, carried_box, ignore)
        self._put(entity, box)
        room = self._scene.room_of(entity.id)
        return f"teleported {entity.id} to ({x:g}, {y:g}, {z:g}) in {room}"

    def _move(self, args: list[str]) -> str:
        if len(args) < 2:
            raise self._error(f"wrong arguments for move: expected '{USAGE[Verb.MOVE]}'",
                              hint=USAGE[Verb.MOVE])
        room = self._room(" ".join(args[1:]))
        where = room.id + (f" ({room.name})" if room.name else "")
        if args[0].lower() == ROBOT_WORD:
            point = robot_spot(self._scene, room)
            if point is None:
                raise self._error(f"impossible placement: no free place for the robot in {where}")
            self._scene.robot.x, self._scene.robot.y = point
            self._scene.update_held()
            return f"moved the robot to ({point[0]:g}, {point[1]:g}) in {where}"
        entity = self._entity(args[0])
        if entity.kind not in _TELEPORTABLE:
            raise self._error(
                f"{entity.id} is furniture: only objects, people and the robot can be moved")
        spot = floor_spot(self._scene, entity.id, room)
        if spot is not None:
            self._put(entity, spot)
            floor = "" if entity.kind is PhysicalKind.PERSON else " on the floor"
            return f"moved {entity.id} to ({spot.x:g}, {spot.y:g}){floor} in {where}"
        for surface in self._surfaces(room) if entity.kind is not PhysicalKind.PERSON else ():
            placed = self._spot(entity, surface, Relation.ON)
            if placed is not None:
                self._put(entity, placed)
                return f"moved {entity.id} onto {surface.id} in {where}"
        raise self._error(f"impossible placement: no free spot for {entity.id} in {where}")

    def _remove(self, args: list[str]) -> str:
        """``remove OBJ``: off stage, in no room (``move OBJ ROOM`` brings it back)."""
        self._arity(Verb.REMOVE, args, (1,))
        entity = self._entity(args[0])
        if entity.kind not in _TELEPORTABLE:
            raise self._error(f"{entity.id} is furniture: only objects and people can be removed")
        self._put(entity, offstage_spot(self._scene, entity.id))
        return f"removed {entity.id} (in no room now)"

    def _surfaces(self, room: RoomSpec) -> list[Entity]:
        """The furniture of a room things can be put on, nearest its centre first."""
        found = [e for e in self._scene.entities.values()
                 if e.info.surface and e.info.furniture and self._scene.room_of(e.id) == room.id]
        return sorted(found, key=lambda e: (round(math.hypot(e.box.x - room.x,
                                                             e.box.y - room.y), 6), e.id))

    def _give(self, args: list[str]) -> str:
        self._arity(Verb.GIVE, args, (2,))
        obj, person = self._entity(args[0]), self._entity(args[1])
        if person.kind is not PhysicalKind.PERSON:
            raise self._error(f"{person.id} is a {person.category}, not a person",
                              hint=USAGE[Verb.GIVE])
        if not obj.grabbable:
            raise self._error(f"{obj.id} cannot be held: only what the robot can pick up can "
                              "be given to someone")
        if self._scene.holder_of(obj.id) == person.id:
            return f"{person.id} was already holding {obj.id}"
        carried = [*self._scene.held_by(person.id), obj.id]
        ignore = {person.id, self._scene.robot.held, *carried}
        boxes = hand_layout(person.box, [self._scene.entities[c].box for c in carried])
        for carried_id, box in zip(carried, boxes, strict=True):
            self._check_free(carried_id, box, ignore)
        self._scene.hand_to(person.id, obj.id)
        return f"gave {obj.id} to {person.id}"

    def _check_free(self, entity_id: str, box: Box, ignore: set[str | None]) -> None:
        """Refuse a box that would overlap anything but ``ignore``, a wall or the robot."""
        padded = grown(box, -SPOT_CLEARANCE / 2)
        for other_id, other in self._scene.entities.items():
            if other.kind is PhysicalKind.DOOR and other.is_open:
                continue  # an open door leaves its doorway free
            if other_id not in ignore and overlaps(padded, other.box):
                raise self._error(f"impossible placement: {entity_id} would overlap {other_id}")
        if any(overlaps(padded, wall) for wall in self._scene.wall_boxes):
            raise self._error(f"impossible placement: {entity_id} would be inside a wall")
        robot = self._scene.robot
        if circle_hits_box(robot.x, robot.y, robot.radius, box) and box.bottom < robot.height:
            raise self._error(f"impossible placement: {entity_id} would overlap the robot")

    def _liquid(self, verb: Verb, args: list[str]) -> str:
        self._arity(verb, args, (2,) if verb is Verb.FILL else (1,))
        substance = args[1].lower() if verb is Verb.FILL else None
        return liquids.set_contents(self._entity(args[0]), substance, self._line)

    def _set_time(self, args: list[str]) -> str:
        if len(args) == 1 and ":" in args[0]:
            args = args[0].split(":", 1)
        self._arity(Verb.SET_TIME, args, (2,))
        hour, minute = clock_part(args[0], HOURS), clock_part(args[1], MINUTES)
        if hour is None or minute is None:
            raise self._error(f"expected a time of day H M (0-23, 0-59), got {' '.join(args)!r}",
                              hint=USAGE[Verb.SET_TIME])
        self._clock.set_time(hour, minute)
        return f"set the time to {hour:02d}:{minute:02d}"

    def _wait(self, args: list[str]) -> str:
        self._arity(Verb.WAIT, args, (1,))
        seconds = decimal(args[0], 0.0, WAIT_LIMIT_S)
        if seconds is None:
            raise self._error(f"expected a number of seconds >= 0 and <= {WAIT_LIMIT_S:g} (a "
                              f"day), got {args[0]!r}", hint=USAGE[Verb.WAIT])
        self._clock.advance(seconds)
        return f"waited {seconds:g} seconds"
