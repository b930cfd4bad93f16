"""Innate perceptual tasks (ch. 7.3.3, Table B.3): view, face, scan, explore (find is in
``finding.py``).

view has a proposal and a model (+visible). Its primitive is facing the entity, which only makes
it visible when it is not inside a closed receptacle; otherwise the agent plans inside view, and
opening the receptacle (whose model makes its contents visible) is what it finds: not a special
case, the result of planning with open's action model. face is a command with no model. scan
turns once around in eight steps; explore visits and scans every waypoint, the closest
unscanned one first. Both usually carry an end clause ("until the mug is visible"), which ends
them as soon as it holds.
"""

from __future__ import annotations

from rosie_cli.memory.facts import fact
from rosie_cli.memory.schema import Arg, Op, becomes
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.tasks.innate.hooks import MotorCall, MotorContext, ProcedureView, Step
from rosie_cli.tasks.innate.movement import IN_CLOSED
from rosie_cli.world.types import MotorCommand

OBJ = "?o"
_SEEN = fact(S.CONFIRMED.value, OBJ)
SCAN_STEPS = 8
UNTIL = Arg("until", "?u", "?p")

VIEW = InnateTask(
    "view", Family.PERCEPTION,
    (Variant(Op("view1", (Arg("arg1", OBJ),)), (_SEEN, fact(S.NOT_VISIBLE.value, OBJ)), (),
             (_SEEN,), (IN_CLOSED,)),),
    (GoalSpec((fact(S.VISIBLE.value, OBJ),)),),
    (becomes(S.VISIBLE.value, OBJ),),
    MotorCommand.FACE,
)

FACE = InnateTask(
    "face", Family.PERCEPTION,
    (Variant(Op("face1", (Arg("arg1", OBJ),)), (_SEEN,), (), (_SEEN,)),),
    (GoalSpec(executes_motor=True),),
    (),
    MotorCommand.FACE,
    modelled=False,
)


def _scan_step(view: ProcedureView) -> Op | Step | None:
    turns = sum(1 for op in view.executed if op.task == "!scan")
    return Op("!scan") if turns < SCAN_STEPS else Step.FINISHED


def _scan_motor(op: Op, ctx: MotorContext) -> MotorCall | str:
    return MotorCall(MotorCommand.TURN, degrees=360.0 / SCAN_STEPS)


def _variants(word: str) -> tuple[Variant, ...]:
    return (Variant(Op(f"{word}1"), ()), Variant(Op(f"{word}1", (UNTIL,)), ()))


SCAN = InnateTask(
    "scan", Family.PERCEPTION, _variants("scan"), (GoalSpec(procedural=True),),
    motor=MotorCommand.TURN, modelled=False, procedure=_scan_step, motor_mapping=_scan_motor,
)


def _explore_step(view: ProcedureView) -> Op | Step | None:
    building, here = view.building, view.current_waypoint()
    if building is None or here is None:
        return Step.FAILED
    position = view.start_waypoint() or here
    scanned: set[str] = set()
    for op in view.executed:
        if op.task == "go-to-waypoint1":
            position = op.args[0].value
        elif op.task == "scan1":
            scanned.add(position)
    if here not in scanned:
        return Op("scan1", tuple(a for a in view.op.args if a.role == "until"))
    rest = set(building.places) - scanned
    nearest = building.nearest(here, rest)
    if nearest is None:
        return Step.FINISHED
    return Op("go-to-waypoint1", (Arg("arg1", nearest),))


EXPLORE = InnateTask(
    "explore", Family.PERCEPTION, _variants("explore"), (GoalSpec(procedural=True),),
    modelled=False, procedure=_explore_step,
)

TASKS = (VIEW, FACE, SCAN, EXPLORE)
