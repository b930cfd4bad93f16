"""The move-variations evaluation of ch. 9.6 (Fig. 9.9-9.11): move is taught once in its
canonical form, then nine tasks combine it with one modifier each, and each is taught once and
tested once, in one session in the modifiers kitchen.

Each variation: lines that set the kitchen up (the experimenter's ``!`` lines), the training
interaction, lines that put things back, and the test. After the experimenter's lines the agent
is told "Scan.", so that it sees what changed (it knows the world only by perception). A
variation passes when its test asks no question and the world is as it should be (ground truth,
which a face may read). Instructions count the instructor's sentences in training; move
instructions, those given while move itself asked.
The same lines, in order, are the golden transcript
``transcripts/modifiers-kitchen/move-variations.script`` (:func:`script_text`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, Event
from rosie_cli.faces.dump import goal_words, next_text, subtask_text
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import NodeKind, TaskConceptNetwork

WORLD = "modifiers-kitchen"
MOVE = "move1"
EXPERIMENTER = "!"
#: said after the experimenter set things up or put them back, before each training and
#: each test (not counted)
LOOK = "Scan."
MOVE_TRAINING = ("Move the fork onto the table.",
                 "The only goal is that the fork is on the table.")

World = frozenset[str]


def holds(*facts: str) -> Callable[[World], bool]:
    return lambda world: all(f in world for f in facts)


def clear(surface: str) -> Callable[[World], bool]:
    return lambda world: not any(f.startswith("on(") and f.endswith(f",{surface})")
                                 for f in world)


@dataclass(frozen=True)
class Variation:
    name: str
    modifier: str
    setup: tuple[str, ...]
    training: tuple[str, ...]
    reset: tuple[str, ...]
    test: tuple[str, ...]
    outcome: Callable[[World], bool]
    #: the goal graph the dissertation shows (Fig. 9.10, 9.11), in words
    dissertation: str

    @property
    def task(self) -> str:
        return self.training[0].split()[0].rstrip(".").lower()


VARIATIONS = (
    Variation("test1", "start time", ("!place spoon1 on counter1", "!set-time 8 10"),
              ("Test1.", "Yes.", "At 8:15, move the spoon onto the table.", "You are done."),
              ("!place spoon1 on counter1", "!set-time 8 0"), ("Test1.",),
              holds("on(spoon1,table1)"),
              "start -> execute move (start-clause time 8:15) -> terminal"),
    Variation("test2", "start delay", ("!place mug1 on counter1",),
              ("Test2.", "Yes.", "After thirty seconds, move the mug onto the table.",
               "You are done."),
              ("!place mug1 on counter1",), ("Test2.",), holds("on(mug1,table1)"),
              "start -> execute move (start-clause duration 30 s) -> terminal"),
    Variation("test3", "start condition", ("!place fork1 on counter1",),
              ("Test3.", "Yes.", "Move the fork onto the table.",
               "When dinner is finished, move the fork into the sink.", "Dinner is finished.",
               "You are done."),
              ("!place fork1 on counter1",), ("Test3.", "Dinner is finished."),
              holds("in(fork1,sink1)"),
              "start -> execute move -> execute move (start-clause dinner finished) -> "
              "terminal"),
    Variation("test4", "condition, until clause",
              ("!place cup1 on table1",),
              ("Test4.", "Yes.", "The only goal is that the cup contains water.",
               "If the cup is not in the watercooler, then move the cup into the "
               "watercooler until the cup contains water."),
              ("!empty cup1", "!place cup1 on table1"), ("Test4.",),
              holds("contains(cup1,water)"),
              "start -> achieve contains(cup, water) -> terminal; move learned with the "
              "condition and its until clause as a model"),
    Variation("test5", "category branches",
              ("!place spoon1 on counter1", "!place ketchup1 on table1"),
              ("Test5 the spoon.", "Yes.",
               "If the spoon is a utensil, then first move the spoon into the drawer.",
               "You are done.", "Test5 the ketchup.",
               "If the ketchup is a condiment, then first move the ketchup into the fridge.",
               "You are done."),
              ("!place fork1 on counter1",), ("Test5 the fork.", "Test5 the mustard."),
              holds("in(fork1,drawer1)", "in(mustard1,fridge1)"),
              "start -(utensil)-> execute move into drawer -> terminal; start -(condiment)-> "
              "execute move into fridge -> terminal (a permanent split)"),
    Variation("test6", "fixed repetition", ("!place mug1 on counter1",),
              ("Test6.", "Yes.", "Move the mug into the pantry three times.",
               "You are done."),
              ("!place mug1 on counter1",), ("Test6.",), holds("in(mug1,pantry1)"),
              "start -> execute move (for three times: the same mug) -> terminal"),
    Variation("test7", "repeat block, count",
              ("!place ketchup1 on table1", "!place mustard1 on table1"),
              ("Test7.", "Yes.", "Repeat the following tasks two times.",
               "Move a condiment onto the counter.", "Repeat.", "You are done."),
              ("!place ketchup1 on table1", "!place mustard1 on table1"), ("Test7.",),
              holds("on(ketchup1,counter1)", "on(mustard1,counter1)"),
              "start -> repeat -(count 2)-> exit -> terminal; repeat -> execute move a "
              "condiment -> repeat"),
    Variation("test8", "while loop", ("!place plate1 on table1", "!place plate2 on table1"),
              ("Test8.", "Yes.", "Repeat the following tasks while a plate is on the table.",
               "Move a plate from the table into the sink.", "Repeat.", "You are done."),
              ("!place plate1 on table1", "!place plate2 on table1"), ("Test8.",),
              holds("in(plate1,sink1)", "in(plate2,sink1)"),
              "start -> repeat -(a plate on the table)-> execute move a plate from the table "
              "-> repeat; repeat -> exit -> terminal"),
    Variation("test9", "until loop", ("!place cup1 on table1", "!place spoon1 on table1"),
              ("Test9.", "Yes.", "Repeat the following tasks until the table is clear.",
               "Move an object from the table into the pantry.", "Repeat.", "You are done."),
              ("!place cup1 on table1", "!place spoon1 on table1"), ("Test9.",),
              clear("table1"),
              "start -> repeat -(the table clear)-> exit -> terminal; repeat -> execute move "
              "an object from the table -> repeat"),
)


@dataclass
class VariationRecord:
    name: str
    modifier: str
    instructions: int = 0
    move_instructions: int = 0
    test_questions: int = 0
    passed: bool = False
    graph: list[str] = field(default_factory=list)
    dissertation: str = ""
    problem: str = ""

    def figures(self) -> dict[str, object]:
        return {"name": self.name, "modifier": self.modifier, "passed": self.passed,
                "instructions": self.instructions, "move_instructions": self.move_instructions,
                "test_questions": self.test_questions, "graph": self.graph,
                "problem": self.problem}


class Evaluation:
    """One session: move taught once, then each variation's training and test."""

    def __init__(self, seed: int = 0) -> None:
        self.session = Session(SessionConfig(world=WORLD, seed=seed))
        self.move_questions = 0
        self.problems: list[str] = []

    def close(self) -> None:
        self.session.close()

    def run(self, variations: Iterable[Variation] = VARIATIONS) -> list[VariationRecord]:
        self._lines(MOVE_TRAINING)
        return [self.variation(v) for v in variations]

    def variation(self, v: Variation) -> VariationRecord:
        record = VariationRecord(v.name, v.modifier, dissertation=v.dissertation)
        self._lines((*v.setup, LOOK))
        before, self.problems = self.move_questions, []
        record.instructions, _ = self._lines(v.training)
        self._unstick()
        self._lines((*v.reset, LOOK))
        _, record.test_questions = self._lines(v.test)
        self._unstick()
        record.move_instructions = self.move_questions - before
        world = frozenset(self.session.sim.facts())
        record.passed = record.test_questions == 0 and v.outcome(world) and not self.problems
        record.problem = "; ".join(self.problems)
        tcn = self.session.agent.tcns.get(f"{v.task}1")
        record.graph = graph_lines(tcn) if tcn is not None else []
        return record

    def _lines(self, lines: Iterable[str]) -> tuple[int, int]:
        """Say or do each line: how many sentences the instructor said, and how many
        questions the agent asked."""
        said = asked = 0
        for line in lines:
            if line.startswith(EXPERIMENTER):
                self.session.experiment(line[1:])
                continue
            said += 1
            asked += sum(1 for e in self._say(line) if isinstance(e, AgentSaid) and e.question)
        return said, asked

    def _say(self, line: str) -> list[Event]:
        try:
            events = self.session.say(line)
        except InputError as error:
            self.problems.append(f"{line!r}: {error.message}")
            return self.session.pending()
        stack = self.session.stack()
        asked = any(isinstance(e, AgentSaid) and e.question for e in events)
        if asked and stack and stack[-1].label.startswith(MOVE + "("):
            self.move_questions += 1
        return events

    def _unstick(self) -> None:
        """A task still waiting for the instructor is stopped before the next lines."""
        if self.session.waiting:
            self.problems.append("the task was still waiting for the instructor")
            self.session.agent.stop()
            self.session.pending()


def graph_lines(tcn: TaskConceptNetwork) -> list[str]:
    """The goal graph learned: each goal node in words, then each edge."""
    nodes = [n for n in tcn.graph if tcn.kind(n) is NodeKind.GOAL]
    lines = [f"{n}: {goal_words(tcn, n)}" for n in sorted(nodes, key=lambda n: int(n[4:]))]
    for node in ("start", *sorted(nodes, key=lambda n: int(n[4:]))):
        lines += [next_text(node, target, condition) for target, condition
                  in tcn.successors(node)]
    steps = {s for n in nodes for s in tcn.steps(n)}
    lines += [f"proposed {subtask_text(tcn, n)}" for n, _ in tcn.subtasks() if n not in steps]
    return lines


def script_text(variations: Iterable[Variation] = VARIATIONS) -> str:
    """The whole evaluation as one script (the golden transcript's)."""
    lines = ["# The move-variations evaluation (ch. 9.6, Fig. 9.9-9.11), as `rosie bench "
             "modifiers` runs it:", "# move taught once, then nine tasks, each taught once "
             "and tested once.", *MOVE_TRAINING]
    for v in variations:
        lines += [f"# {v.name}: {v.modifier}", *v.setup, LOOK, *v.training, f"# {v.name}: the test",
                  *v.reset, LOOK, *v.test]
    return "\n".join(lines) + "\n"
