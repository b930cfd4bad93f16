"""The agent's body: the only way it acts on and learns about the world.

It turns a primitive op into a motor command for the robot controller (entity handles become
the percepts' anchors), and after every command folds a fresh perceptual update into the belief
world. It never looks at the simulator's ground truth.
"""

from __future__ import annotations

from typing import Protocol

from rosie_cli.memory.anchoring import Anchoring, AnchorReport
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.memory.working import WorkingMemory
from rosie_cli.tasks.innate import BY_PRIMITIVE
from rosie_cli.tasks.innate.hooks import MotorCall
from rosie_cli.world.types import (
    Box,
    CommandResult,
    Failure,
    MotorCommand,
    PerceptFrame,
    Relation,
    RobotState,
)

LOOK_AROUND_STEPS = 4


class Robot(Protocol):
    def state(self) -> RobotState: ...

    def execute(self, command: MotorCommand, target: str | None = None, *,
                relation: Relation | None = None, destination: str | None = None,
                degrees: float | None = None, x: float | None = None, y: float | None = None,
                distance: float | None = None) -> CommandResult: ...


class Sensors(Protocol):
    def frame(self) -> PerceptFrame: ...

    def line_of_sight(self, box: Box) -> float: ...

    def in_view(self, box: Box) -> bool: ...


class Body:
    def __init__(self, robot: Robot, sensors: Sensors, memory: WorkingMemory,
                 anchoring: Anchoring) -> None:
        self.robot = robot
        self.sensors = sensors
        self.memory = memory
        self.anchoring = anchoring

    def perceive(self) -> AnchorReport:
        frame = self.sensors.frame()
        return self.anchoring.update(frame, self.sensors.line_of_sight, self.sensors.in_view)

    def look_around(self) -> None:
        """Turn once around, perceiving at each quarter, so what is in the open is confirmed."""
        self.perceive()
        for _ in range(LOOK_AROUND_STEPS):
            self.robot.execute(MotorCommand.TURN, degrees=360 / LOOK_AROUND_STEPS)
            self.perceive()

    def execute(self, op: Op) -> CommandResult:
        """Perform a primitive op; perception is updated whatever the outcome."""
        task = BY_PRIMITIVE[op.task]
        if task.motor_mapping is not None:
            result = self._mapped(task.motor_mapping(op, self._anchor, self.robot.state()))
        else:
            assert task.motor is not None
            result = self._send(task.motor, op)
        if result.ok and result.command is MotorCommand.PUT_DOWN:
            self._placed(op)
        self.perceive()
        return result

    def _placed(self, op: Op) -> None:
        """Action knowledge (ch. 5.4, agent A2): what it just put somewhere is there, even if
        it cannot see it from here (it is confirmed; its exact pose comes with the next look)."""
        destination = op.arg("arg2")
        if destination is None or destination.value not in self.memory:
            return
        handle = op.args[0].value
        room = self.memory.entity(destination.value).room
        self.memory.tell(handle, Fact(destination.relation, (handle, destination.value)), room)

    def _mapped(self, call: MotorCall | str) -> CommandResult:
        if isinstance(call, str):
            return CommandResult(MotorCommand.STOP, False, 0.0, Failure.BAD_DESTINATION, call)
        return self.robot.execute(call.command, call.target, relation=call.relation,
                                  destination=call.destination, degrees=call.degrees,
                                  x=call.x, y=call.y, distance=call.distance)

    def _send(self, command: MotorCommand, op: Op) -> CommandResult:
        target = destination = None
        relation: Relation | None = None
        for arg in op.args:
            anchor = self._anchor(arg.value)
            if anchor is None:
                return CommandResult(command, False, 0.0, Failure.UNKNOWN_TARGET,
                                     f"{arg.value} has not been seen")
            if arg.role == "arg1":
                target = anchor
            else:
                destination = anchor
                relation = Relation(arg.relation) if arg.relation else None
        return self.robot.execute(command, target, relation=relation, destination=destination)

    def _anchor(self, handle: str) -> str | None:
        if handle not in self.memory:
            return None
        return self.memory.entity(handle).anchor
