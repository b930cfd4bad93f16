"""The robot's controller as the agent addresses it when perception has ids of its own.

The agent names things by the percept ids it anchored them to; the arm's controller grasps
what that percept is of (the perception layer knows which segment it reached for). A percept
of nothing (a false blob) is no target at all. What the controller reports back (what is in
the way, what the gripper holds) comes under the percept ids too. Each grasp or put-down
turns the camera to the bin it used, as facing one does, when only one bin is in view at a
time (D3).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from rosie_cli.world.perception import Perception
from rosie_cli.world.robot import RobotController
from rosie_cli.world.types import Box, CommandResult, Failure, MotorCommand, Relation, RobotState


class TrackedRobot:
    def __init__(self, controller: RobotController, perception: Perception) -> None:
        self._controller = controller
        self._perception = perception
        #: arm moves done (things put down) and tried (grasps and put-downs), for the benches
        self.moves = 0
        self.attempts = 0
        #: called after each grasp or put-down (a bench stops a run that takes too many)
        self.on_hand: Callable[[], None] | None = None

    def state(self) -> RobotState:
        state = self._controller.state()
        return replace(state, grabbed=self._perception.percept_id(state.grabbed))

    def execute(self, command: MotorCommand, target: str | None = None, *,
                relation: Relation | None = None, destination: str | None = None,
                degrees: float | None = None, x: float | None = None, y: float | None = None,
                distance: float | None = None, box: Box | None = None,
                elsewhere: bool = False, text: str | None = None,
                seconds: float | None = None) -> CommandResult:
        world, to = self._perception.world_id(target), self._perception.world_id(destination)
        if (target is not None and world is None) or (destination is not None and to is None):
            missing = target if world is None else destination
            return CommandResult(MotorCommand(command), False, 0.0, Failure.NOTHING_THERE,
                                 f"nothing is there to reach for ({missing})", absent=missing)
        if command in (MotorCommand.PICK_UP, MotorCommand.FACE) and world is not None:
            self._perception.attend_to(world)  # it looks where it reaches
        elif command is MotorCommand.PUT_DOWN and to is not None:
            self._perception.attend_to(to)
        result = self._controller.execute(
            command, world, relation=relation, destination=to, degrees=degrees, x=x, y=y,
            distance=distance, box=box, elsewhere=elsewhere, text=text, seconds=seconds)
        if result.command is MotorCommand.PUT_DOWN and result.ok:
            self.moves += 1
        elif result.command is MotorCommand.PICK_UP and result.ok and target is not None:
            self._perception.grasped(target)
        if result.command in (MotorCommand.PICK_UP, MotorCommand.PUT_DOWN):
            self.attempts += 1
            if self.on_hand is not None:
                self.on_hand()
        if result.blocker is not None:
            result = replace(result, blocker=self._perception.percept_id(result.blocker))
        return result
