"""The fill experiment of ch. 8.4.2 (Fig. 8.3-8.7): teach fill once, then four variations, for
each agent, and count the instructions each needs.

Training (Fig. 8.3): ``Fill the mug with water.``, its goal, then the steps when asked. Each
test (Fig. 8.5) starts in a fresh kitchen with the knowledge learned so far: 1, the same; 2,
the green mug already in the robot's hand (the robot is told to pick it up first, which is not
counted); 3, ``Fill the blue mug with water.``, the blue mug hidden in the closed cupboard; 4,
``Fill the cup with milk.``: the carton must be poured. When the agent asks for its next step,
the teacher gives the next step of a correct decomposition for that test that is not done yet
(as Fig. 8.7 shows; a cup holding water is poured into the sink first, as the dissertation's
instructor had agent 2 do); asked where something is, it says where. Each subtask the fill
task did is marked by what chose it: the instructor, a learned policy, a procedural subgoal
(a step of a procedural goal node of fill's goal graph) or a plan.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, Event, QuestionKind, Searched, TaskStarted
from rosie_cli.memory.persistence import Knowledge
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.innate.base import AgentVariant
from rosie_cli.tasks.tcn import NodeKind, TaskConceptNetwork

WORLD = "fill-kitchen"
FILL = "fill1"
MAX_ANSWERS = 12
DONE = "You are done."

Facts = frozenset[str]


class Chooser(StrEnum):
    """What chose a subtask of fill."""

    INSTRUCTED = "instructed"
    POLICY = "policy"
    PROCEDURAL = "procedural subgoal"
    PLAN = "plan"


@dataclass(frozen=True)
class Step:
    """One step of a correct decomposition, and when it is done already (ground truth)."""

    text: str
    done: Callable[[Facts], bool]


def _holds(*facts: str) -> Callable[[Facts], bool]:
    return lambda now: any(f in now for f in facts)


def _lacks(fact: str) -> Callable[[Facts], bool]:
    return lambda now: fact not in now


def _mug_steps(word: str, mug: str) -> tuple[Step, ...]:
    filled = f"contains({mug},water)"
    return (
        Step(f"Pick up the {word}.", _holds(f"grabbed({mug})", f"in({mug},watercooler1)",
                                            filled)),
        Step(f"Put the {word} into the watercooler.", _holds(f"in({mug},watercooler1)", filled)),
        Step("Press the blue button on the watercooler.", _holds(filled)),
    )


@dataclass(frozen=True)
class FillTest:
    name: str
    command: str
    goal: str
    steps: tuple[Step, ...]
    #: said before the test, not counted (the mug starts in the robot's hand)
    setup: tuple[str, ...] = ()
    #: the answer to "where is it?"
    where: str = ""
    #: the answer to the first "What is the next goal or subtask?" (the task is new)
    goal_sentence: str = ""


TRAINING = FillTest("training", "Fill the mug with water.", "contains(mug1,water)",
                    _mug_steps("mug", "mug1"),
                    goal_sentence="The only goal is that the mug contains water.")
TESTS = (
    FillTest("test 1", "Fill the mug with water.", "contains(mug1,water)",
             _mug_steps("mug", "mug1")),
    FillTest("test 2", "Fill the mug with water.", "contains(mug1,water)",
             _mug_steps("mug", "mug1"), setup=("Pick up the green mug.",)),
    FillTest("test 3", "Fill the blue mug with water.", "contains(mug2,water)",
             (Step("Open the cupboard.", _holds("open(cupboard1)", "grabbed(mug2)",
                                                "in(mug2,watercooler1)")),
              *_mug_steps("blue mug", "mug2")),
             where="The blue mug is in the cupboard."),
    FillTest("test 4", "Fill the cup with milk.", "contains(cup1,milk)",
             (Step("Pour the cup into the sink.", _lacks("contains(cup1,water)")),
              Step("Pick up the milk.", _holds("grabbed(carton1)", "contains(cup1,milk)")),
              Step("Pour the milk into the cup.", _holds("contains(cup1,milk)")))),
)


@dataclass
class TestRecord:
    name: str
    instructions: int
    success: bool
    decomposition: list[tuple[str, Chooser]]


@dataclass
class AgentRecord:
    agent: str
    variant: str
    tests: list[TestRecord] = field(default_factory=list)
    note: str = ""

    def figures(self) -> dict[str, object]:
        if self.note:
            return {"variant": self.variant, "available": False, "note": self.note}
        return {
            "variant": self.variant,
            "instructions": [t.instructions for t in self.tests],
            "success": [t.success for t in self.tests],
            "decompositions": [[{"subtask": label, "by": how.value}
                                for label, how in t.decomposition] for t in self.tests],
        }


class FillExperiment:
    """One agent: training, then the four tests, each in a fresh world."""

    def __init__(self, agent: AgentVariant, seed: int) -> None:
        self.agent, self.seed = agent, seed
        self.knowledge: Knowledge | None = None

    def run(self, tests: tuple[FillTest, ...] = TESTS) -> list[TestRecord]:
        return [self._one(test) for test in (TRAINING, *tests)]

    def _one(self, test: FillTest) -> TestRecord:
        session = Session(SessionConfig(world=WORLD, seed=self.seed,
                                        agent=AgentConfig(variant=self.agent)))
        try:
            if self.knowledge is not None:
                self.knowledge.install(session.agent)
            for line in test.setup:
                _say(session, line)
            return self._teach(session, test)
        finally:
            self.knowledge = session.knowledge()
            session.close()

    def _teach(self, session: Session, test: FillTest) -> TestRecord:
        steps: list[tuple[bool, list[Event]]] = [(False, _say(session, test.command))]
        answers = 0
        while session.waiting and answers < MAX_ANSWERS:
            answers += 1
            text, is_step = self._answer(session, test, steps[-1][1], first=answers == 1)
            steps.append((is_step, _say(session, text)))
        if session.waiting:  # stuck: stopped before the next test
            session.agent.stop()
            session.pending()
        fill = session.agent.tcns.get(FILL)
        decomposition = _decomposition(steps, _procedural(fill) if fill else frozenset())
        success = test.goal in session.sim.facts()
        instructions = sum(1 for is_step, _ in steps if is_step)  # subtasks told (Fig. 8.6)
        return TestRecord(test.name, instructions, success, decomposition)

    @staticmethod
    def _answer(session: Session, test: FillTest, events: list[Event],
                first: bool) -> tuple[str, bool]:
        """The teacher's answer to the agent's last question, and whether it is a step."""
        asked = [e for e in events if isinstance(e, AgentSaid) and e.question]
        question = asked[-1].question if asked else None
        if question is QuestionKind.NEXT_GOAL_OR_SUBTASK and first and test.goal_sentence:
            return test.goal_sentence, False
        if question is QuestionKind.FIND_HELP and test.where:
            return test.where, False
        if question not in (QuestionKind.NEXT_SUBTASK, QuestionKind.NEXT_GOAL_OR_SUBTASK):
            return DONE, False
        now = frozenset(session.sim.facts())
        for step in test.steps:
            if not step.done(now):
                return step.text, True
        return DONE, False


def _say(session: Session, text: str) -> list[Event]:
    try:
        return session.say(text)
    except InputError:
        return session.pending()


def _procedural(tcn: TaskConceptNetwork) -> frozenset[str]:
    """The tasks that are steps of a procedural goal node of the task's goal graph."""
    return frozenset(tcn.subtask(step).task for goal in tcn.nodes_of(NodeKind.GOAL)
                     for step in tcn.steps(goal))


def _decomposition(calls: list[tuple[bool, list[Event]]],
                   procedural: frozenset[str]) -> list[tuple[str, Chooser]]:
    """The subtasks fill did (depth 1), each with what chose it."""
    out: list[tuple[str, Chooser]] = []
    for is_step, events in calls:
        instructed, planned = is_step, False
        for event in events:
            if isinstance(event, Searched) and event.task == FILL:
                planned = True
            if not isinstance(event, TaskStarted) or event.depth != 1:
                continue
            task = event.label.split("(")[0]
            how = Chooser.INSTRUCTED if instructed else Chooser.PLAN if planned else \
                Chooser.PROCEDURAL if task in procedural else Chooser.POLICY
            out.append((event.label, how))
            instructed = planned = False
    return out


#: The agents of Fig. 8.6 and the variant each is; agent 3 runs once the variant exists.
AGENT_VARIANTS = (("1", "button-model"), ("2", "normal"), ("3", "no-subgoals"))
NOT_YET = "not available yet: this build has no agent without procedural subgoals"


def run_agent(agent: str, seed: int) -> AgentRecord:
    """Training and the four tests for one agent of Fig. 8.6 (``1``, ``2`` or ``3``)."""
    name = dict(AGENT_VARIANTS)[agent]
    try:
        variant = AgentVariant(name)
    except ValueError:
        return AgentRecord(agent, name, note=NOT_YET)
    return AgentRecord(agent, name, FillExperiment(variant, seed).run())
