"""The experimenter's verbs (``!place fork1 on table1``) and how each is used: the words the
REPL completes and the usage shown when a command is malformed
(:mod:`rosie_cli.world.experimenter` carries them out)."""

from __future__ import annotations

from enum import StrEnum

ROBOT_WORD = "robot"


class Verb(StrEnum):
    """The experimenter's verbs."""

    PLACE = "place"
    OPEN = "open"
    CLOSE = "close"
    ON = "on"
    OFF = "off"
    TELEPORT = "teleport"
    MOVE = "move"
    GIVE = "give"
    SET_TIME = "set-time"
    WAIT = "wait"
    FILL = "fill"
    EMPTY = "empty"
    REMOVE = "remove"


USAGE = {
    Verb.PLACE: "place OBJ on|in DEST",
    Verb.OPEN: "open OBJ",
    Verb.CLOSE: "close OBJ",
    Verb.ON: "on OBJ",
    Verb.OFF: "off OBJ",
    Verb.TELEPORT: "teleport OBJ X Y Z [ROOM]",
    Verb.MOVE: "move OBJ ROOM",
    Verb.GIVE: "give OBJ PERSON",
    Verb.SET_TIME: "set-time H M",
    Verb.WAIT: "wait SECONDS",
    Verb.FILL: "fill OBJ SUBSTANCE",
    Verb.EMPTY: "empty OBJ",
    Verb.REMOVE: "remove OBJ",
}

__all__ = ["ROBOT_WORD", "USAGE", "Verb"]
