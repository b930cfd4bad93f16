"""Innate procedural knowledge that is code rather than rules (ch. 7.2.2).

Most of what an innate task knows is rules built from its declaration. Two kinds of knowledge
are procedures instead, as in Rosie: *procedures* that choose the next step by computation (A*
over the waypoint graph, counting the turns of a scan, picking the nearest unexplored room), and
*motor mappings* that turn a primitive op into the controller's command (a coordinate, a signed
distance, a heading). A procedure's step is done through the same execution cycle as any other
subtask.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.schema import Op
from rosie_cli.memory.semantic import Building
from rosie_cli.world.types import Box, MotorCommand, Relation, RobotState

FINISHED = "^finished"


class Step(StrEnum):
    """A procedure's answer when it has no subtask to do."""

    FINISHED = "finished"
    FAILED = "failed"
    TIMED_OUT = "timed-out"  # failed: what it waited for did not happen


@dataclass(frozen=True)
class ProcedureView:
    """What a procedure may look at: its task, what it did under the current goal, the belief
    state (with the task context), the building map and the robot's proprioception."""

    op: Op
    executed: tuple[Op, ...]
    state: State
    building: Building | None
    robot: RobotState | None
    start: State | None
    #: steps that failed too often to be tried again
    failed: frozenset[Op] = frozenset()
    #: where the agent believes an entity is (None: unknown)
    where: Callable[[str], Box | None] | None = None

    def current_waypoint(self) -> str | None:
        return self.robot.waypoint if self.robot is not None else None

    def box(self, handle: str) -> Box | None:
        return self.where(handle) if self.where is not None else None

    def start_waypoint(self) -> str | None:
        """Where the robot was when the task began (a route is planned from there)."""
        if self.start is None:
            return None
        for current in self.start.named("current"):
            for f in self.start.named_first("waypoint", current.args[0]):
                return f.args[1]
        return None


Procedure = Callable[[ProcedureView], "Op | Step | None"]

@dataclass(frozen=True)
class MotorContext:
    """What a motor mapping may use: the anchor (percept id) of an entity handle (None if it
    has not been seen), where the agent believes an entity is, and proprioception."""

    anchor: Callable[[str], str | None]
    box: Callable[[str], Box | None]
    robot: RobotState
    #: the belief state (what a message says is in it)
    state: State | None = None
    #: an English description of an entity (describe), and the agent's short one ("soda")
    describe: Callable[[str], str] | None = None
    describe_short: Callable[[str], str] | None = None


@dataclass(frozen=True)
class MotorCall:
    """One command for the robot controller."""

    command: MotorCommand
    target: str | None = None
    relation: Relation | None = None
    destination: str | None = None
    degrees: float | None = None
    x: float | None = None
    y: float | None = None
    distance: float | None = None
    elsewhere: bool = False
    box: Box | None = None
    text: str | None = None
    seconds: float | None = None


#: Turns a primitive op into a motor call (or a reason it cannot).
MotorMapping = Callable[[Op, MotorContext], "MotorCall | str"]


def finished_fact(task: str) -> Fact:
    """The context fact a procedure's task gets when the procedure says it is finished."""
    return Fact(FINISHED, (task,))


def measure_value(text: str) -> float:
    """``"2 meters"`` -> 2.0 (the number of a measure constant)."""
    return float(text.split()[0])


def coordinate(text: str) -> tuple[float, float]:
    """``"6.00,3.00"`` -> (6.0, 3.0)."""
    x, y = text.split(",")
    return float(x), float(y)


def point(x: float, y: float) -> str:
    """A coordinate constant (how go-to-xy's argument is written)."""
    return f"{x:.2f},{y:.2f}"
