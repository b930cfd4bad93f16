"""The Session: the one API every face (REPL, script runner, dump, bench) drives.

A session is one simulated world, one agent and its knowledge. The same world, seed and sequence
of calls give the same events, byte for byte: every random choice comes from the session's
seeded generator, and simulated time never depends on the wall clock.
"""

from __future__ import annotations

import functools
import gc
import random
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, ParamSpec, TypeVar

from rosie_cli import views
from rosie_cli.agent import Agent, Checkpoint
from rosie_cli.cues import Cues, parse_cue
from rosie_cli.errors import ExportError, InternalError, RosieError, UsageError
from rosie_cli.events import (
    AgentSaid,
    Event,
    EventLog,
    ExperimenterDid,
    InstructorSaid,
    QuestionKind,
)
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.memory.ontology import default_ontology
from rosie_cli.memory.persistence import Knowledge, check_writable, load_knowledge, save_knowledge
from rosie_cli.memory.schema import Op
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.tcn import TaskConceptNetwork
from rosie_cli.world.simulation import Simulation
from rosie_cli.world.spec import PerceptionModel

if TYPE_CHECKING:
    from rosie_cli.tasks.planner.pddl import Pddl

P = ParamSpec("P")
T = TypeVar("T")

REPORT_HINT = ("This is a bug in rosie_cli: please report it with the script (or the lines "
               "typed), the world and the seed. The session goes on.")


def internal_error(error: Exception, doing: str, recovered: str = "") -> InternalError:
    """The one report of a bug met at the Session boundary: what it was and where."""
    frames = traceback.extract_tb(error.__traceback__)
    where = f" at {Path(frames[-1].filename).name}:{frames[-1].lineno}" if frames else ""
    text = str(error).splitlines()[0][:200] if str(error) else ""
    detail = f"{type(error).__name__}: {text}" if text else type(error).__name__
    return InternalError(f"Internal error while {doing} ({detail}{where}).{recovered}",
                         hint=REPORT_HINT, kind=type(error).__name__)


def guarded(doing: str) -> Callable[[Callable[P, T]], Callable[P, T]]:
    """A Session method whose unexpected exceptions become one InternalError."""
    def wrap(method: Callable[P, T]) -> Callable[P, T]:
        @functools.wraps(method)
        def run(*args: P.args, **kwargs: P.kwargs) -> T:
            try:
                return method(*args, **kwargs)
            except (RosieError, KeyboardInterrupt):
                raise
            except Exception as error:  # the boundary: a bug, reported once
                raise internal_error(error, doing) from error
        return run
    return wrap


@dataclass(frozen=True)
class SessionConfig:
    world: str | None = None
    knowledge: Path | None = None
    seed: int = 0
    agent: AgentConfig = field(default_factory=AgentConfig)
    #: the perception model (None: the world's own)
    perception: PerceptionModel | None = None


class Session:
    def __init__(self, config: SessionConfig | None = None) -> None:
        self.config = config or SessionConfig()
        if self.config.knowledge is not None:  # saved at the end: found out now, not then
            check_writable(self.config.knowledge)
        self.started = time.perf_counter()
        self.events = EventLog()
        self._stop = threading.Event()
        self.sim = Simulation.load(self.config.world, seed=self.config.seed,
                                   perception=self.config.perception)
        #: the experimenter's changes cued on the agent's tasks, made while it works
        self.cues = Cues(self.sim.experiment, self.events.emit)
        self.events.listeners.append(self.cues.heard)
        known_map = self.sim.known_map()
        names = {str(o["name"]): str(o["name"]) for o in self.sim.objects() if o.get("name")}
        names.update({r.name: r.name for r in known_map.regions if r.name})
        lexicon = Lexicon.load().with_names(names)
        self.agent = Agent(self.sim.robot, self.sim.perception, lexicon, default_ontology(),
                           self.config.agent, random.Random(self.config.seed), self.events,
                           self._stop.is_set, known_map)
        if self.config.knowledge is not None and self.config.knowledge.exists():
            load_knowledge(self.config.knowledge).install(self.agent)
        self.agent.wake()
        self.events.since_last()
        # What the session keeps for good (the world, the lexicon, innate knowledge) is
        # moved out of the cyclic garbage collector's way: every full collection went
        # through all of it again (70 ms each, seven times over the default transcripts).
        # Until the session is closed: then it can be collected as usual.
        gc.freeze()

    def build_grammar_in_background(self) -> None:
        """Start building the agent's parser in a background thread (the REPL, once its
        prompt is about to show: the first sentence waits for what is left of it).
        Otherwise the first sentence builds it."""
        self.agent.parser.build_in_background()

    # ---- talking to the agent -----------------------------------------------------------
    def say(self, text: str) -> list[Event]:
        """The instructor says ``text``. Raises InputError (nothing changed) if the agent can't
        take it in; the events up to then (the instructor's line) are in ``pending()``."""
        self._stop.clear()
        self.events.emit(InstructorSaid(text.strip()))
        before = self._turn(lambda: self.agent.hear(text), f"doing {text.strip()[:80]!r}")
        self.agent.remember_turn(text.strip(), before)
        return self.events.since_last()

    def perform(self, op: Op) -> list[Event]:
        """The agent does the task ``op`` as if commanded (a bench pointing at what it means).
        Raises RosieError if it cannot."""
        self._stop.clear()
        self._turn(lambda: self.agent.perform(op), f"doing {op.task}")
        return self.events.since_last()

    def _turn(self, act: Callable[[], None], doing: str) -> Checkpoint:
        """The agent's turn, at the boundary: a bug met in it is one InternalError, and the
        knowledge is put back as it was before the turn (returned: what was known before)."""
        checkpoint = self.agent.checkpoint()
        try:
            act()
            return checkpoint
        except (RosieError, KeyboardInterrupt):
            raise
        except Exception as error:  # the boundary: a bug met doing the instruction
            self.agent.restore(checkpoint)
            raise internal_error(error, doing, " The agent stopped its tasks and knows exactly "
                                 "what it knew before.") from error

    @guarded("doing the experimenter's action")
    def _change_world(self, line: str) -> None:
        result = self.sim.experiment(line)
        self.events.emit(ExperimenterDid(line.strip(), result))

    def experiment(self, line: str) -> list[Event]:
        """An experimenter's action on the world (``place fork1 on table1``); an agent that
        keeps a goal looks and acts on what changed. ``when LABEL: ACTION`` (``after``) is
        done the moment a task with that label starts (ends): :mod:`rosie_cli.cues`."""
        self._stop.clear()
        cue = parse_cue(line)
        if cue is not None:
            self.cues.add(cue)
            self.events.emit(ExperimenterDid(line.strip(), "cued"))
            return self.events.since_last()
        self._change_world(line)
        self._turn(self.agent.world_changed, "looking at what the experimenter did")
        return self.events.since_last()

    def pending(self) -> list[Event]:
        return self.events.since_last()

    def interrupt(self) -> None:
        """Ask the running task to stop at its next decision (safe from another thread)."""
        self._stop.set()

    @property
    def waiting(self) -> bool:
        """True when the agent has asked the instructor something."""
        return self.agent.discourse.waiting is not None

    # ---- knowledge ----------------------------------------------------------------------
    @guarded('collecting the knowledge')
    def knowledge(self) -> Knowledge:
        return Knowledge.of(self.agent)

    def save(self, path: Path | None = None) -> Path:
        """Save what was learned (to ``path``, or the session's knowledge file)."""
        target = path or self.config.knowledge
        if target is None:
            raise UsageError("no knowledge file: give one (:save FILE, or --knowledge FILE)")
        save_knowledge(self.knowledge(), target)
        return target

    # ---- views for the faces ------------------------------------------------------------
    @guarded('listing the beliefs')
    def beliefs(self) -> list[views.BeliefRow]:
        return views.beliefs(self.agent)

    @guarded('listing the tasks')
    def tasks(self) -> list[views.TaskRow]:
        return views.tasks(self.agent)

    @guarded('showing a task')
    def tcn(self, name: str) -> TaskConceptNetwork:
        found = views.find_tcn(self.agent, name)
        if found is None:
            known = ", ".join(sorted(t.word for t in self.agent.tcns.values()))
            raise UsageError(f"I know no task called {name!r}.", hint=f"Tasks: {known}")
        return found

    @guarded('showing the task stack')
    def stack(self) -> list[views.StackRow]:
        return views.stack(self.agent)

    @guarded('listing what the agent knows by name')
    def known_words(self) -> views.KnownWords:
        """The believed objects by what they afford, the believed people, the known rooms."""
        return views.known_words(self.agent)

    @property
    def question(self) -> QuestionKind | None:
        """What the agent waits to be told (None: no question, or none of the instructor's)."""
        waiting = self.agent.discourse.waiting
        return waiting.question if waiting is not None else None

    @guarded('explaining the last decision')
    def why(self) -> str:
        """Why the agent chose the last subtask it did, in the words of "Why did you ...?"."""
        return self.agent.interpreter.answers.last_decision()

    @guarded('listing what was remembered')
    def edges(self) -> list[views.EdgeRow]:
        return views.edges(self.agent)

    @guarded('writing the planning problem as PDDL')
    def pddl(self) -> Pddl:
        """The last planning problem the agent searched, as PDDL (``tasks/planner/pddl.py``),
        grounded within the depth its search went to."""
        from rosie_cli.tasks.planner.pddl import export, searched_depth  # only when asked
        last = self.agent.runtime.last_search
        if last is None:
            raise ExportError("there is no planning problem yet: the agent has not searched",
                              hint="give it a task it has to plan for (one it was taught), "
                                   "then export")
        task, problem, result = last
        name = f"{task}-search-{self.agent.runtime.search_stats.searches}"
        return export(problem, name, searched_depth(result, problem))

    def outcome(self) -> dict[str, object]:
        """Outcome figures for reports: questions, world, learned knowledge, time."""
        questions = sum(1 for e in self.events.events
                        if isinstance(e, AgentSaid) and e.question is not None)
        return {
            "questions": questions,
            "objects": self.sim.objects(),
            "facts": self.sim.facts(),
            "learned": views.learned_counts(self.agent),
            "time": {"wall_s": round(time.perf_counter() - self.started, 3),
                     "sim_s": round(self.sim.clock.now_s, 3)},
            "search": {"searches": self.agent.runtime.search_stats.searches,
                       "longest_s": round(self.agent.runtime.search_stats.longest_s, 4)},
        }

    def close(self) -> None:
        self.sim.close()
        gc.unfreeze()
