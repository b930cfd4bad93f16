"""Goal graphs for the face tests, built through the TCN's public API, so every node kind, mode
and flag of ch. 8 is covered whether or not teaching makes it yet; and a few taught ones."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.session import Session
from rosie_cli.tasks.tcn import START, TERMINAL, GoalMode, SlotType, TaskConceptNetwork

#: serve taught once (ch. 7.6, the first teaching of transcripts/office/serve.script)
SERVE_TEACHING = (
    "Go to the main office.", "Scan.", "Go to the kitchen.",
    "Permanently remember the soda as the preferred drink of Mary.",
    "Serve Mary.", "The goal is that Mary is holding the desired drink.",
    "Recall the preferred drink of Mary.", "Ask Mary the preferred drink.", "Yes.",
    "If the answer is yes, then remember the preferred drink as the desired drink.",
    "Permanently remember the desired drink as the preferred drink of Mary.",
    "You are done.",
)
#: move taught as a procedure (ch. 8.4.1, Fig. 8.1; transcripts/move-procedure.script)
MOVE_PROCEDURE = ("Move the mug into the pantry.", "Pick up the mug.",
                  "Put the mug into the pantry.", "You are done.")
STORE = ("Store the soda.",
         "The only goal is that the soda is in the fridge and the fridge is closed.")


def teach(session: Session, lines: tuple[str, ...]) -> None:
    for line in lines:
        session.say(line)


def _op(task: str, *slots: str) -> Op:
    return Op(task, tuple(Arg(f"arg{i + 1}", s) for i, s in enumerate(slots)))


def every_kind() -> TaskConceptNetwork:
    """start -> goal1 (achieve, two predicates); goal1 forks on answered($3) to goal2 (maintain)
    and goal3 (execute a subtask), which meet at goal4 (a to-do list); then goal5 (avoid, with
    a quantified term), which loops back to goal1 or ends; goal6 (two steps in order) is not
    reached from start."""
    tcn = TaskConceptNetwork("guide1", "guide")
    tcn.add_slot(SlotType.OBJECT, "arg1")
    tcn.add_slot(SlotType.OBJECT, None, ("drawer",))
    tcn.add_slot(SlotType.OBJECT, None, ("answer",))
    g1 = tcn.add_goal(START, (Fact("in", ("$1", "$2")), Fact("closed", ("$2",))))
    g2 = tcn.add_goal(g1, (Fact("closed", ("$1",)),), mode=GoalMode.MAINTAIN,
                      condition=["answered($3)"])
    g3 = tcn.add_goal(g1, condition=["not answered($3)"])
    tcn.add_steps(g3, (tcn.add_subtask(g3, _op("pick-up1", "$1")),))
    g4 = tcn.add_goal(g2, composite=True)
    tcn.add_steps(g4, (tcn.add_subtask(g4, _op("open1", "$1")),
                       tcn.add_subtask(g4, _op("press1", "$2"))))
    tcn.add_next(g3, g4)
    g5 = tcn.add_goal(g4, (Fact("on", ("every object", "$2")),), mode=GoalMode.AVOID)
    tcn.add_next(g5, g1, ["not done($1)"])
    tcn.add_next(g5, TERMINAL, ["done($1)"])
    g6 = tcn.add_goal(g5)
    tcn.add_steps(g6, (tcn.add_subtask(g6, _op("say1", "$3")),
                       tcn.add_subtask(g6, _op("go-to1", "$2"), (Fact("not imagined", ("$2",)),))))
    tcn.graph.remove_edge(g5, g6)
    return tcn


def loop_without_exit() -> TaskConceptNetwork:
    """start -> goal1 -> goal2 -> goal1, and goal2 -> goal2 (a self-loop): no way out."""
    tcn = TaskConceptNetwork("patrol1", "patrol")
    g1 = tcn.add_goal(START, (Fact("visited", ("wp1",)),))
    g2 = tcn.add_goal(g1, (Fact("visited", ("wp2",)),))
    tcn.add_next(g2, g1)
    tcn.add_next(g2, g2, ["busy(wp2)"])
    return tcn


def many_branches(count: int) -> TaskConceptNetwork:
    """start forks ``count`` ways by colour, every branch to terminal."""
    tcn = TaskConceptNetwork("sort1", "sort")
    tcn.add_slot(SlotType.OBJECT, "arg1")
    for i in range(1, count + 1):
        goal = tcn.add_goal(START, (Fact("in", ("$1", f"bin{i}")),),
                            condition=[f"colour($1, colour{i})"])
        tcn.add_next(goal, TERMINAL)
    return tcn


def ladder(rungs: int) -> TaskConceptNetwork:
    """goal1 ... goalN, each forking on to the next or to terminal: forks nested ``rungs`` deep,
    and the last goes back to start."""
    tcn = TaskConceptNetwork("climb1", "climb")
    previous = START
    for i in range(rungs):
        goal = tcn.add_goal(previous, (Fact("on", ("rung", str(i + 1))),),
                            condition=[f"higher({i + 1})"] if i else None)
        tcn.add_next(goal, TERMINAL, [f"not higher({i + 2})"])
        previous = goal
    tcn.add_next(previous, START)
    return tcn
