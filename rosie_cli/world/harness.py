"""The original Rosie test harness's experimenter lines: ``CMD VERB ARGS... [.]``.

A script line ``!CMD move soda1_12 wp03 .`` is read here and done with the native verbs of
:mod:`rosie_cli.world.experimenter`. The trailing `` .`` is optional (a ``.`` stuck to the last
word ends the line too); a ``.`` anywhere else is an error. The verbs:

- ``move OBJ ROOM``: an object or a person (or ``robot``) into a room, given by waypoint id
  (``wp03``), room name (``copy room``, ``kitchen1``) -- the native ``move``;
- ``set-pred OBJ PREDICATE VALUE``: ``is-open1 open2|closed2`` opens or closes it,
  ``activation1`` / ``is-on1`` ``on2|off2`` turns it on or off, ``is-locked1
  locked2|not-locked1`` sets the property of that name when the world gives the thing one;
- ``place OBJ on1|in1 DEST``, ``set-time H M`` -- the native ``place`` and ``set-time``;
- and, with handles read the same way, every other native verb: ``open``, ``close``, ``on``,
  ``off``, ``teleport``, ``give``, ``wait``.

Handles are the original's map names, ``soda1_12``: a Rosie concept handle (``soda1``: the
category soda) and the original's running object id (``12``), which this world cannot know.
:func:`resolve` maps one to an id of this world, deterministically, never guessing between
several candidates (see docs/world-format.md, "The original harness's lines").
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.errors import ExperimenterError
from rosie_cli.world.catalogue import default_catalogue
from rosie_cli.world.scene import Scene
from rosie_cli.world.spec import RoomSpec, concept_word

CMD_WORD = "CMD"
END = "."
ROBOT = "robot"
#: a map name's running id: a few ASCII digits (``int`` reads other scripts' digits too, and
#: refuses more than 4300 of them)
_SUFFIX = re.compile(r"(.+?)_([0-9]{1,9})")


class CmdVerb(StrEnum):
    """The verbs of the original harness's lines (the native ones are accepted too)."""

    MOVE = "move"
    SET_PRED = "set-pred"
    PLACE = "place"
    SET_TIME = "set-time"
    OPEN = "open"
    CLOSE = "close"
    ON = "on"
    OFF = "off"
    TELEPORT = "teleport"
    GIVE = "give"
    WAIT = "wait"


class Predicate(StrEnum):
    """What ``set-pred`` can set (concept handles without their digits)."""

    IS_OPEN = "is-open"
    ACTIVATION = "activation"
    IS_ON = "is-on"
    IS_LOCKED = "is-locked"


USAGE = {
    CmdVerb.MOVE: "CMD move OBJ ROOM .",
    CmdVerb.SET_PRED: "CMD set-pred OBJ PREDICATE VALUE .",
    CmdVerb.PLACE: "CMD place OBJ on1|in1 DEST .",
    CmdVerb.SET_TIME: "CMD set-time H M .",
}
#: set-pred: predicate -> value word -> the native verb that makes it so
_SWITCHES = {
    Predicate.IS_OPEN: {"open": "open", "opened": "open", "closed": "close"},
    Predicate.ACTIVATION: {"on": "on", "activated": "on", "off": "off", "not-activated": "off"},
    Predicate.IS_ON: {"on": "on", "activated": "on", "off": "off", "not-activated": "off"},
}
_TAKES = {Predicate.IS_OPEN: "open2 or closed2", Predicate.ACTIVATION: "on2 or off2",
          Predicate.IS_ON: "on2 or off2"}
_LOCK_VALUES = {"locked": "locked", "not-locked": "not-locked", "unlocked": "not-locked"}
_PREDICATES = ("is-open1 open2|closed2, activation1 or is-on1 on2|off2, "
               "is-locked1 locked2|not-locked1")
#: Native verbs whose first argument is a handle; give's second argument is one too.
_ONE_HANDLE = frozenset({CmdVerb.OPEN, CmdVerb.CLOSE, CmdVerb.ON, CmdVerb.OFF, CmdVerb.TELEPORT})


@dataclass(frozen=True)
class Resolved:
    """A handle read as an id of this world."""

    handle: str
    id: str

    def note(self) -> str:
        return "" if self.handle.lower() == self.id else f"{self.handle} is {self.id}"


def _error(message: str, line: str, hint: str = "") -> ExperimenterError:
    return ExperimenterError(message, hint=hint, command=line)


def resolve(scene: Scene, handle: str, line: str = "") -> Resolved:
    """The id a handle names: the id itself (``fork1``); else by its name part, ``soda1`` of
    ``soda1_12``: the one thing of the category ``soda`` (or with that id, or a person of that
    name); of several, the one whose id is the category and the handle's number (``mug1_2`` ->
    ``mug2``). Anything else is an error that names the candidates or suggests close ids."""
    word = handle.lower()
    if word in scene.entities:
        return Resolved(handle, word)
    match = _SUFFIX.fullmatch(word)
    name, number = (match.group(1), match.group(2)) if match else (word, None)
    category = default_catalogue().canonical(concept_word(name))
    found = sorted({e.id for e in scene.entities.values()
                    if e.id == name or e.category == category or e.name == category})
    if len(found) == 1:
        return Resolved(handle, found[0])
    if found:
        if number is not None and f"{category}{int(number)}" in found:
            return Resolved(handle, f"{category}{int(number)}")
        hint = f"name it by its id ({found[0]}), or as {category}1_N for {category}N"
        raise _error(f"{handle} could be any of {', '.join(found)}: which one the original's "
                     f"number means is not known here; {hint}", line, hint=hint)
    close = difflib.get_close_matches(word, list(scene.entities), n=3, cutoff=0.5)
    close += [i for i in difflib.get_close_matches(name, list(scene.entities), n=3, cutoff=0.6)
              if i not in close]
    guess = f"; did you mean {', '.join(close[:3])}?" if close else ""
    ids = word if name == word else f"{word} or {name}"
    raise _error(f"no object {handle!r} in this world (no id {ids}, nothing of category "
                 f"{category}){guess}", line,
                 hint="a handle is a world id (fork1) or an original map name (soda1_12)")


def room_word(scene: Scene, words: list[str], line: str) -> str:
    """The waypoint id of the room some words name: a waypoint id, a room name, or a name
    written as a concept handle (``kitchen1``, ``copy-room1``)."""
    text = " ".join(words)
    spec = scene.spec
    for candidate in (text, " ".join(concept_word(w) for w in re.split(r"[\s_-]+", text))):
        room = spec.room_named(candidate)
        if room is not None:
            return room.id
    raise _error(f"no room {text!r}; rooms: {_rooms(spec.rooms)}", line,
                 hint="a room is a waypoint id (wp03) or a room name")


def _rooms(rooms: tuple[RoomSpec, ...]) -> str:
    return ", ".join(r.id + (f" ({r.name})" if r.name else "") for r in rooms) or "none"


class Harness:
    """Reads ``CMD`` lines; ``run`` does a native command (its words) and describes it."""

    def __init__(self, scene: Scene, run: Callable[[list[str]], str]) -> None:
        self._scene = scene
        self._run = run
        self._line = ""

    def apply(self, words: list[str], line: str) -> str:
        """Do the line whose words follow ``CMD``; return what happened."""
        self._line = line
        words = self._ended(words)
        if not words:
            raise self._fail(f"a CMD line needs a verb; {self._verbs()}", self._verbs())
        verb = self._verb(words[0])
        args = words[1:]
        if verb is CmdVerb.SET_PRED:
            return self._set_pred(args)
        notes: list[Resolved] = []
        native = self._native(verb, args, notes)
        done = self._run(native)
        said = "; ".join(n.note() for n in notes if n.note())
        return f"{done} ({said})" if said else done

    def _fail(self, message: str, hint: str = "") -> ExperimenterError:
        return _error(message, self._line, hint)

    @staticmethod
    def _verbs() -> str:
        return "CMD verbs: " + ", ".join(v.value for v in CmdVerb)

    def _ended(self, words: list[str]) -> list[str]:
        """The words without the line's end mark; a ``.`` anywhere else is an error."""
        if words and words[-1] == END:
            words = words[:-1]
        elif words and words[-1].endswith(END) and len(words[-1]) > 1:
            words = [*words[:-1], words[-1][:-1]]
        stray = [w for w in words if w == END or w.startswith(END)]
        if stray:
            raise self._fail(f"a '.' ends a CMD line: found {stray[0]!r} before its end",
                             "write the '.' last, after a space (CMD set-time 8 15 .)")
        return words

    def _verb(self, word: str) -> CmdVerb:
        try:
            return CmdVerb(word.lower())
        except ValueError:
            close = difflib.get_close_matches(word.lower(), [v.value for v in CmdVerb], n=1)
            guess = f" (did you mean {close[0]!r}?)" if close else ""
            raise self._fail(f"unknown CMD verb {word!r}{guess}; {self._verbs()}",
                             self._verbs()) from None

    def _arity(self, verb: CmdVerb, args: list[str], least: int) -> None:
        if len(args) < least:
            usage = USAGE.get(verb, f"CMD {verb.value} ...")
            raise self._fail(f"wrong arguments for CMD {verb.value}: expected '{usage}'", usage)

    def _handle(self, word: str, notes: list[Resolved]) -> str:
        if word.lower() == ROBOT:
            return ROBOT
        resolved = resolve(self._scene, word, self._line)
        notes.append(resolved)
        return resolved.id

    def _native(self, verb: CmdVerb, args: list[str], notes: list[Resolved]) -> list[str]:
        """The native command's words for a CMD line (handles read as ids)."""
        if verb is CmdVerb.MOVE:
            self._arity(verb, args, 2)
            return ["move", self._handle(args[0], notes), room_word(self._scene, args[1:],
                                                                      self._line)]
        if verb is CmdVerb.PLACE:
            self._arity(verb, args, 3)
            relation = concept_word(args[1].lower())
            if relation not in ("on", "in") or len(args) != 3:
                raise self._fail(f"expected 'on1' or 'in1' between two objects, got "
                                 f"{' '.join(args[1:])!r}", USAGE[verb])
            return ["place", self._handle(args[0], notes), relation,
                    self._handle(args[2], notes)]
        if verb in _ONE_HANDLE and args:
            return [verb.value, self._handle(args[0], notes), *args[1:]]
        if verb is CmdVerb.GIVE and len(args) == 2:
            return ["give", self._handle(args[0], notes), self._handle(args[1], notes)]
        return [verb.value, *args]  # set-time, wait, or the native verb's own arity error

    def _set_pred(self, args: list[str]) -> str:
        self._arity(CmdVerb.SET_PRED, args, 3)
        if len(args) != 3:
            raise self._fail(f"wrong arguments for CMD set-pred: expected "
                             f"'{USAGE[CmdVerb.SET_PRED]}'", USAGE[CmdVerb.SET_PRED])
        notes: list[Resolved] = []
        target = self._handle(args[0], notes)
        try:
            predicate = Predicate(concept_word(args[1].lower()))
        except ValueError:
            raise self._fail(f"unknown predicate {args[1]!r}; set-pred understands "
                             f"{_PREDICATES}", _PREDICATES) from None
        value = concept_word(args[2].lower())
        if predicate is Predicate.IS_LOCKED:
            done = self._lock(target, value, args[2])
        else:
            verb = _SWITCHES[predicate].get(value)
            if verb is None:
                raise self._fail(f"{args[1]} takes {_TAKES[predicate]}, got {args[2]!r}",
                                 _PREDICATES)
            done = self._run([verb, target])
        said = "; ".join(n.note() for n in notes if n.note())
        return f"{done} ({said})" if said else done

    def _lock(self, target: str, value: str, word: str) -> str:
        locked = _LOCK_VALUES.get(value)
        if locked is None:
            raise self._fail(f"is-locked1 takes locked2 or not-locked1, got {word!r}",
                             _PREDICATES)
        entity = self._scene.entities[target]
        key = Predicate.IS_LOCKED.value
        if key not in entity.properties:
            raise self._fail(f"{target} has no is-locked property in this world (a map line "
                             f"gives one: is-locked1=not-locked1)")
        if entity.properties[key] == locked:
            return f"{target} was already {locked}"
        entity.properties[key] = locked
        return f"set {target} {locked}"
