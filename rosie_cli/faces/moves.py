"""The experiment of ch. 7.5: teach move once, then give random move commands in a changing
kitchen, and measure how much the agent still has to search (Table 7.4, Fig. 7.6).

The experimenter relocates a random object after each task and closes one of the two closable
receptacles with probability 1/3; when the agent asks for help finding something, the
experimenter says where it is, as in the dissertation. The same seed gives both agents the same
sequence of commands and changes.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from rosie_cli.errors import ExperimenterError, InputError
from rosie_cli.events import AgentSaid, Event, QuestionKind, Searched, TaskStarted
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.innate.base import AgentVariant

WORLD = "moves-kitchen"
OBJECTS = ("fork1", "spoon1", "mug1", "cup1", "apple1", "soda1")
DESTINATIONS = {"table1": "on", "counter1": "on", "sink1": "in", "garbage1": "in",
                "fridge1": "in", "pantry1": "in"}
CLOSABLE = ("fridge1", "pantry1")
MAX_ANSWERS = 6


@dataclass
class TaskRecord:
    command: str
    success: bool
    searches: int
    search_states: int
    search_s: float
    decomposition: tuple[tuple[int, str], ...]
    questions: int


@dataclass
class AgentResult:
    agent: str
    tasks: list[TaskRecord] = field(default_factory=list)
    rules_learned: int = 0
    wall_s: float = 0.0
    sim_s: float = 0.0

    def figures(self) -> dict[str, object]:
        return {
            "success": sum(t.success for t in self.tasks),
            "tasks": len(self.tasks),
            "unique_decompositions": len({t.decomposition for t in self.tasks}),
            "searches": sum(t.searches for t in self.tasks),
            "max_search_s": round(max((t.search_s for t in self.tasks), default=0.0), 4),
            "rules_learned": self.rules_learned,
            "wall_s": round(self.wall_s, 2),
            "sim_s": round(self.sim_s, 1),
            "questions": sum(t.questions for t in self.tasks),
            "search_states_per_task": [t.search_states for t in self.tasks],
        }


def word(world_id: str) -> str:
    return world_id.rstrip("0123456789")


def command(obj: str, destination: str) -> str:
    preposition = "onto" if DESTINATIONS[destination] == "on" else "into"
    return f"Move the {word(obj)} {preposition} the {word(destination)}."


class MovesExperiment:
    def __init__(self, agent: AgentVariant, n: int, seed: int) -> None:
        self.agent, self.n, self.seed = agent, n, seed
        self.rng = random.Random(seed)
        self.session = Session(SessionConfig(world=WORLD, seed=seed,
                                             agent=AgentConfig(variant=agent)))

    def run(self, progress: Callable[[], None] | None = None) -> AgentResult:
        result = AgentResult(self.agent.value)
        started = time.perf_counter()
        try:
            self._teach()
            for number in range(self.n):
                result.tasks.append(self._one_task())
                if number < self.n - 1:
                    self._change_world()
                if progress is not None:
                    progress()
            result.wall_s = time.perf_counter() - started
            result.sim_s = self.session.sim.clock.now_s
            result.rules_learned = len(self.session.agent.rules.learned())
        finally:
            self.session.close()
        return result

    def _teach(self) -> None:
        obj, destination = self._pick()
        relation = DESTINATIONS[destination]
        self.session.say(command(obj, destination))
        self.session.say(f"The only goal is that the {word(obj)} is {relation} the "
                         f"{word(destination)}.")

    def _pick(self) -> tuple[str, str]:
        """A random object and destination where the object is not already (a command that
        is already done would measure nothing)."""
        facts = self.session.sim.facts()
        while True:
            obj = self.rng.choice(OBJECTS)
            destination = self.rng.choice(sorted(DESTINATIONS))
            if f"{DESTINATIONS[destination]}({obj},{destination})" not in facts:
                return obj, destination

    def _one_task(self) -> TaskRecord:
        obj, destination = self._pick()
        text = command(obj, destination)
        events = self._say(text)
        answers = 0
        while self.session.waiting and answers < MAX_ANSWERS:
            answers += 1
            events += self._say(self._answer(events))
        goal = f"{DESTINATIONS[destination]}({obj},{destination})"
        success = goal in self.session.sim.facts() and not self.session.waiting
        if self.session.waiting:  # stuck: the experimenter stops it before the next command
            self.session.agent.stop()
            events += self.session.pending()
        searches = [e for e in events if isinstance(e, Searched)]
        return TaskRecord(text, success, len(searches), sum(e.expanded for e in searches),
                          sum(e.elapsed_s for e in searches), _decomposition(events),
                          sum(1 for e in events if isinstance(e, AgentSaid) and e.question))

    def _say(self, text: str) -> list[Event]:
        try:
            return self.session.say(text)
        except InputError:
            return self.session.pending()

    def _answer(self, events: list[Event]) -> str:
        """Where the object the agent cannot find is; anything else ends the task."""
        asked = [e for e in events if isinstance(e, AgentSaid) and e.question]
        if not asked or asked[-1].question is not QuestionKind.FIND_HELP:
            return "You are done."
        thing = asked[-1].text.removeprefix("I can't find the ").split(",")[0]
        target = next((o for o in OBJECTS if thing.endswith(word(o))), None)
        for fact in self.session.sim.facts():
            name, _, rest = fact.partition("(")
            args = rest.rstrip(")").split(",")
            if target and name in ("on", "in") and args[0] == target:
                return f"The {word(target)} is {name} the {word(args[1])}."
        return "Unknown."

    def _change_world(self) -> None:
        obj = self.rng.choice(OBJECTS)
        destinations = sorted(DESTINATIONS)
        self.rng.shuffle(destinations)
        for destination in destinations:
            try:
                self.session.experiment(f"place {obj} {DESTINATIONS[destination]} {destination}")
                break
            except ExperimenterError:
                continue
        if self.rng.random() < 1 / 3:
            try:
                self.session.experiment(f"close {self.rng.choice(CLOSABLE)}")
            except ExperimenterError:
                pass  # it was closed already
        self.session.pending()


def _decomposition(events: list[Event]) -> tuple[tuple[int, str], ...]:
    """The shape of a task's decomposition: which tasks ran at which depth (below the moves of
    the drive itself, which only differ by coordinates)."""
    return tuple((e.depth, e.label.split("(")[0]) for e in events
                 if isinstance(e, TaskStarted) and not e.label.startswith("go-to-xy"))
