"""Innate mental tasks (ch. 7.3.5, Appendix B.5): remember, recall, wait.

remember and recall act on the agent's own memories, not on the world: their primitives are
done by the agent's mind (:mod:`rosie_cli.tasks.execution.mind`). Short-term remember connects two
descriptions so that one entity carries both; permanently, it stores an edge in semantic memory.
Semantic recall copies an edge's tail into working memory with ``recalled`` (or adds
``{nothing, recalled}``); episodic recall is cued retrieval of the most recent matching moment.
Neither has a proposal rule (the agent cannot guess what to think of), and recall has no innate
model (what it retrieves is not in working memory): both are learned from instruction and
experience (ch. 7.4). wait lets simulated time pass, for a duration or until a clause holds.
"""

from __future__ import annotations

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import StateWord as S
from rosie_cli.tasks.innate.base import Family, GoalSpec, InnateTask, Variant
from rosie_cli.tasks.innate.hooks import (
    MotorCall,
    MotorContext,
    ProcedureView,
    Step,
    measure_value,
)
from rosie_cli.world.types import MotorCommand

PERMANENTLY = "permanently"
RECALLED = "recalled"
NOTHING = "nothing"
#: How long wait waits between looks when it waits until something holds (s), and at most.
WAIT_STEP = "5 seconds"
WAIT_LIMIT_S = 600.0

REMEMBER = InnateTask(
    "remember", Family.MENTAL,
    (
        Variant(Op("remember1", (Arg("arg1", "?a"), Arg("arg2", "?b"))), ()),
        Variant(Op("remember1", (Arg("arg1", "?a"), Arg("arg2", "?b"), Arg("arg3", "?c"),
                                 Arg("mode", PERMANENTLY))), ()),
    ),
    (GoalSpec(executes_motor=True),),
    modelled=False,
    mental=True,
)

RECALL = InnateTask(
    "recall", Family.MENTAL,
    (
        Variant(Op("recall1", (Arg("arg1", "?q"), Arg("arg2", "?o"))), ()),
        # where something is: a person's office, an object's storage location, or where it
        # was last seen (find's long-term strategy, Table B.3)
        Variant(Op("recall1", (Arg("arg1", "?q"),)), ()),
        Variant(Op("recall1", (Arg("arg1", "?q"), Arg("when", "?c", "?w"))), ()),
    ),
    (GoalSpec(executes_motor=True),),
    modelled=False,
    mental=True,
)


def seconds(text: str) -> float:
    """``"10 seconds"`` -> 10.0, ``"3 minutes"`` -> 180.0."""
    value = measure_value(text)
    return value * 60.0 if text.split()[-1].startswith("minute") else value


def _wait_step(view: ProcedureView) -> Op | Step | None:
    waits = [op for op in view.executed if op.task == "!wait"]
    until = view.op.arg("until")
    if until is None:
        return Op("!wait", view.op.args) if not waits else Step.FINISHED
    if sum(seconds(w.args[0].value) for w in waits) >= WAIT_LIMIT_S:
        return Step.TIMED_OUT  # it did not happen: a wait that never ends is no help
    looked = any(op.task == "view1" for op in view.executed)
    visible = Fact(S.VISIBLE.value, (until.value,))
    if not looked and until.relation != S.VISIBLE.value and visible not in view.state:
        # watch it, to see when it happens; but waiting until someone is visible is waiting
        # here for them to come, not going to look for them
        return Op("view1", (Arg("arg1", until.value),))
    return Op("!wait", (Arg("arg1", WAIT_STEP),))


def _wait_motor(op: Op, ctx: MotorContext) -> MotorCall | str:
    return MotorCall(MotorCommand.WAIT, seconds=seconds(op.args[0].value))


WAIT = InnateTask(
    "wait", Family.MENTAL,
    (Variant(Op("wait1", (Arg("arg1", "?t"),)), ()),
     Variant(Op("wait1", (Arg("until", "?u", "?p"),)), ())),
    (GoalSpec(procedural=True),),
    motor=MotorCommand.WAIT, modelled=False, procedure=_wait_step, motor_mapping=_wait_motor,
)

TASKS = (REMEMBER, RECALL, WAIT)
