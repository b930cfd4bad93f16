"""The agent's body: the only way it acts on and learns about the world.

It turns a primitive op into a motor command for the robot controller (entity handles become
the percepts' anchors), and after every command folds a fresh perceptual update into the belief
world. It never looks at the simulator's ground truth.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Protocol

from rosie_cli.memory.anchoring import Anchoring, AnchorReport
from rosie_cli.memory.discrepancy import AnchorChannel, AnchoringLevel, Repair, RepairEvent
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Op
from rosie_cli.memory.vocabulary import BLOCKS, StateWord
from rosie_cli.memory.working import WorkingMemory
from rosie_cli.tasks.innate import BY_PRIMITIVE
from rosie_cli.tasks.innate.hooks import MotorCall, MotorContext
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
_RELATIONS = frozenset(r.value for r in Relation)


class Robot(Protocol):
    def state(self) -> RobotState: ...

    def execute(self, command: MotorCommand, target: str | None = None, *,
                relation: Relation | None = None, destination: str | None = None,
                degrees: float | None = None, x: float | None = None, y: float | None = None,
                distance: float | None = None, box: Box | None = None,
                elsewhere: bool = False, text: str | None = None,
                seconds: float | None = None) -> CommandResult: ...


class Sensors(Protocol):
    #: whether perception errs (its tracker's ids, segmentation and tracking errors)
    noisy: bool

    def frame(self) -> PerceptFrame: ...

    def move_anchor(self, percept_id: str, box: Box) -> None: ...

    def change_anchor_id(self, new: str, old: str) -> None: ...

    def merge_anchors(self, keep: str, others: tuple[str, ...]) -> None: ...

    def now_s(self) -> float: ...

    def seconds_of_day(self) -> float: ...

    def line_of_sight(self, box: Box) -> float: ...

    def in_view(self, box: Box) -> bool: ...


class Body:
    def __init__(self, robot: Robot, sensors: Sensors, memory: WorkingMemory,
                 anchoring: Anchoring) -> None:
        self.robot = robot
        self.sensors = sensors
        self.memory = memory
        self.anchoring = anchoring
        #: called after every perceptual update (the agent records an episode)
        self.perceived: Callable[[float], None] | None = None
        #: how the agent describes an entity in a sentence, and in a few words
        self.describe: Callable[[str], str] | None = None
        self.describe_short: Callable[[str], str] | None = None
        #: what the robot last said aloud (taken by whoever reports it)
        self.said: str | None = None
        #: the perception layer's anchoring operations (ch. 5.2.2), if it has them
        self.channel: AnchorChannel | None = anchoring.discrepancies.channel
        #: wall time spent on perceptual updates and anchoring, and how many (for benches)
        self.perception_s = 0.0
        self.updates = 0
        #: called with each discrepancy repaired (the agent shows it with :verbose)
        self.on_repair: Callable[[RepairEvent], None] | None = None

    def repaired(self, repair: RepairEvent) -> None:
        if self.on_repair is not None:
            self.on_repair(repair)

    def perceive(self) -> AnchorReport:
        started = time.perf_counter()
        frame = self.sensors.frame()
        report = self.anchoring.update(frame, self.sensors.line_of_sight, self.sensors.in_view)
        self.perception_s += time.perf_counter() - started
        self.updates += 1
        for repair in report.repairs:
            self.repaired(repair)
        if self.perceived is not None:
            self.perceived(frame.time_s)
        return report

    @property
    def visit(self) -> int:
        """Which visit to a region the robot is on (each time it comes into one, the next)."""
        rooms = self.anchoring.rooms
        return rooms.visits if rooms is not None else 0

    @property
    def now_s(self) -> float:
        """Simulated time now (the robot's clock)."""
        return self.sensors.now_s()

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
            context = MotorContext(self._anchor, self._believed_box, self.robot.state(),
                                   self.memory.state(), self.describe, self.describe_short)
            result = self._mapped(task.motor_mapping(op, context))
        else:
            assert task.motor is not None
            result = self._send(task.motor, op)
        if result.command is MotorCommand.MOVE_TO and op.args:
            self._obstructed(op.args[0].value, result)
        elif result.command is MotorCommand.GO_TO_XY and not result.ok:
            self._look_at_blocker(result)
        if result.absent is not None:
            self._reached_nothing(result.absent)
        if result.ok and result.command is MotorCommand.PUT_DOWN:
            self._placed(op)
        elif result.ok and result.command in (MotorCommand.GIVE, MotorCommand.SAY):
            self._addressed(op, result.command)
        self.perceive()
        if result.ok and result.command is MotorCommand.FACE and op.args:
            self._looked_at(op.args[0].value)
        return result

    def _looked_at(self, handle: str) -> None:
        """Failure knowledge (ch. 7.2.2): it turned to look right where it believes the thing
        is, nothing hides that place, and it does not see it there: it is not there."""
        memory = self.memory
        if handle not in memory or memory.has(StateWord.VISIBLE.value, handle):
            return
        inside = [f.args[1] for f in memory.state().named_first("in", handle)]
        if any(memory.has(StateWord.CLOSED.value, c) for c in inside):
            return
        box = memory.entity(handle).box
        seen = self.anchoring.constants.visible_missing  # the environment's c_occlusion
        if box is not None and self.sensors.line_of_sight(box) < seen:
            return  # the place is hidden from here: it may well be there
        memory.lose(handle)
        self.anchoring.recompute_spatial()

    def _reached_nothing(self, percept_id: str) -> None:
        """Action knowledge (A2+): the arm reached where it believed a thing was and nothing
        is there, so the thing is not there (a false percept, or a track that moved on)."""
        handle = self.handle_of(percept_id)
        if handle is None or self.anchoring.level < AnchoringLevel.ACTIONS:
            return
        self.memory.lose(handle)
        self.anchoring.recompute_spatial()

    def handle_of(self, world_id: str | None) -> str | None:
        """The entity a percept id is the anchor of (None if none, or no id)."""
        entity = self.memory.by_anchor(world_id) if world_id is not None else None
        return entity.handle if entity is not None else None

    def _obstructed(self, target: str, result: CommandResult) -> None:
        """Failure knowledge: something open is in the way of every place to stand beside the
        target (until it is closed, or the robot got there after all). The robot looks at
        what the controller says is in the way, so it sees whether it is open."""
        memory = self.memory
        if result.ok:
            for f in memory.state().named(BLOCKS):
                if f.args[1] == target:
                    memory.remove_fact(f)
            return
        if result.blocker is None or target not in memory:
            return
        self._look_at_blocker(result)
        blocker = self.handle_of(result.blocker)
        if blocker is not None and memory.has(StateWord.OPEN.value, blocker):
            memory.add_fact(Fact(BLOCKS, (blocker, target)))

    def _look_at_blocker(self, result: CommandResult) -> None:
        """Look at what the controller says is in the way (unless it is in sight), so that the
        agent knows it: what it is, and whether it is open."""
        seen = self.handle_of(result.blocker)
        if result.blocker is None or (seen is not None and
                                      self.memory.has(StateWord.VISIBLE.value, seen)):
            return
        self.robot.execute(MotorCommand.FACE, result.blocker)
        self.perceive()

    def _addressed(self, op: Op, command: MotorCommand) -> None:
        """Action knowledge: the person it gave something to holds it; the person it spoke
        to heard it (the world does not show either)."""
        person = op.arg("arg2")
        if person is None or person.value not in self.memory or not op.args:
            return
        thing = op.args[0].value
        name = "holding" if command is MotorCommand.GIVE else "heard"
        args = (person.value, thing) if command is MotorCommand.GIVE else (thing, person.value)
        self.memory.add_fact(Fact(name, args))
        if command is MotorCommand.GIVE and thing in self.memory:
            # it is in their hands now, not where the robot's hand was (perhaps out of sight
            # behind them): not missing from there
            given = self.memory.entity(thing)
            given.box, given.told = None, None
            given.room = self.memory.entity(person.value).room

    def _placed(self, op: Op) -> None:
        """Action knowledge (ch. 5.4, agent A2): what it just put somewhere is there, even if
        it cannot see it from here (it is confirmed; its exact pose comes with the next look),
        and perception is told where to expect it (move-anchor)."""
        destination = op.arg("arg2")
        anchoring = self.anchoring
        if destination is None or destination.value not in self.memory or \
                anchoring.level < AnchoringLevel.ACTIONS:
            return
        handle = op.args[0].value
        placed, dest = self.memory.entity(handle), self.memory.entity(destination.value)
        if self.channel is not None and placed.anchor is not None and placed.box is not None \
                and dest.box is not None:
            b, d = placed.box, dest.box
            self.channel.move_anchor(placed.anchor, b.moved_to(d.x, d.y, d.top + b.height / 2))
            self.anchoring.repairs[Repair.PLACED.value] += 1
            self.repaired(RepairEvent(Repair.PLACED, handle, placed.anchor))
        self.memory.tell(handle, Fact(destination.relation, (handle, destination.value)),
                         dest.room)

    def _mapped(self, call: MotorCall | str) -> CommandResult:
        if isinstance(call, str):
            return CommandResult(MotorCommand.STOP, False, 0.0, Failure.BAD_DESTINATION, call)
        if call.command is MotorCommand.SAY:
            self.said = call.text
        return self.robot.execute(call.command, call.target, relation=call.relation,
                                  destination=call.destination, degrees=call.degrees,
                                  x=call.x, y=call.y, distance=call.distance,
                                  box=call.box, elsewhere=call.elsewhere, text=call.text,
                                  seconds=call.seconds)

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
                relation = Relation(arg.relation) if arg.relation in _RELATIONS else None
        believed = None
        if command in (MotorCommand.MOVE_TO, MotorCommand.FACE) and op.args:
            believed = self.memory.entity(op.args[0].value).box
        return self.robot.execute(command, target, relation=relation, destination=destination,
                                  box=believed)

    def _believed_box(self, handle: str) -> Box | None:
        return self.memory.entity(handle).box if handle in self.memory else None

    def _anchor(self, handle: str) -> str | None:
        if handle not in self.memory:
            return None
        return self.memory.entity(handle).anchor
