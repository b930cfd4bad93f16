"""The guard demonstration of ch. 10 (Table 10.1, Fig. 10.10) as an experiment: the prior tasks
(fetch, ensure) taught first, then the guard training in one session with that knowledge, then
the test in a changed barracks with the trained knowledge, each phase measured.

The lines are package data (``faces/data/guard/``, the same as the golden transcripts
``transcripts/barracks/guard-*.script``): instructor sentences and the experimenter's ``!``
lines, among them the changes cued on what the agent does (``!when LABEL: ...``,
:mod:`rosie_cli.cues`), which make Fig. 10.9's changes happen during the patrol.

Each phase's trace is a golden trace (``transcripts/guard/``); the bench prints each problem
it meets (a line refused, a question left open) and exits 1 then, or when the test asks.
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from importlib import resources

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, Event, Learned, TaskStarted
from rosie_cli.faces.script import LineKind, ScriptLine, parse_script
from rosie_cli.memory.persistence import Knowledge
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.innate import BY_HANDLE
from rosie_cli.tasks.tcn import TaskConceptNetwork

WORLD = "barracks"
PHASES = ("prior", "training", "test")
#: the tasks whose hierarchy Fig. 10.10 shows
ROOTS = ("guard1", "raise1")


def phase_lines(name: str) -> list[ScriptLine]:
    """The script of a phase (``prior``, ``training``, ``test``)."""
    text = resources.files("rosie_cli.faces").joinpath("data", "guard", f"{name}.script")
    return parse_script(text.read_text(encoding="utf-8"))


@dataclass
class PhaseRecord:
    name: str
    wall_s: float = 0.0
    sim_s: float = 0.0
    tasks: int = 0
    rules: dict[str, int] = field(default_factory=dict)
    questions: int = 0
    problems: list[str] = field(default_factory=list)

    def figures(self) -> dict[str, object]:
        return {"wall_s": round(self.wall_s, 2), "sim_s": round(self.sim_s, 1),
                "tasks": self.tasks, "rules": sum(self.rules.values()),
                "rules_by_kind": dict(sorted(self.rules.items())),
                "questions": self.questions, "problems": self.problems}


@dataclass
class GuardRecord:
    phases: dict[str, PhaseRecord]
    hierarchy: list[str]


def run_phase(session: Session, name: str, lines: Iterable[ScriptLine]) -> PhaseRecord:
    """Say or do each line; count what the agent did, learned and asked."""
    record = PhaseRecord(name)
    started, sim_start = time.perf_counter(), session.sim.clock.now_s
    for line in lines:
        events = _line(session, line, record)
        record.tasks += sum(1 for e in events if isinstance(e, TaskStarted))
        record.questions += sum(1 for e in events if isinstance(e, AgentSaid) and e.question)
        for e in events:
            if isinstance(e, Learned):
                record.rules[e.kind] = record.rules.get(e.kind, 0) + 1
    if session.waiting:
        record.problems.append("the phase ended while the agent was waiting for an answer")
    record.wall_s = time.perf_counter() - started
    record.sim_s = session.sim.clock.now_s - sim_start
    return record


def _line(session: Session, line: ScriptLine, record: PhaseRecord) -> list[Event]:
    try:
        if line.kind is LineKind.EXPERIMENTER:
            return session.experiment(line.text)
        return session.say(line.text)
    except InputError as error:
        record.problems.append(f"line {line.number} {line.text!r}: {error.message}")
        return session.pending()


def run_guard(seed: int = 0) -> GuardRecord:
    """The three phases, each in a fresh barracks with the knowledge of the one before."""
    knowledge: Knowledge | None = None
    phases: dict[str, PhaseRecord] = {}
    hierarchy: list[str] = []
    for name in PHASES:
        session = Session(SessionConfig(world=WORLD, seed=seed))
        try:
            if knowledge is not None:
                knowledge.install(session.agent)
            phases[name] = run_phase(session, name, phase_lines(name))
            knowledge = session.knowledge()
            hierarchy = hierarchy_lines(session.agent.tcns)
        finally:
            session.close()
    return GuardRecord(phases, hierarchy)


def hierarchy_lines(tcns: dict[str, TaskConceptNetwork],
                    roots: Iterable[str] = ROOTS) -> list[str]:
    """Fig. 10.10 as a text tree: each task's subtasks, learned tasks marked ``*``, several
    versions of one subtask numbered; a learned task's subtasks are drawn where it first
    appears (again: ``as above``)."""
    lines: list[str] = []
    shown: set[str] = set()
    for root in roots:
        if root in tcns:
            _tree(tcns, root, "", lines, shown)
    return lines


def _tree(tcns: dict[str, TaskConceptNetwork], task: str, indent: str, lines: list[str],
          shown: set[str], version: str = "") -> None:
    tcn = tcns.get(task)
    learned = tcn is not None and not tcn.innate and task not in BY_HANDLE
    word = tcn.word if tcn is not None else task.rstrip("0123456789")
    again = learned and task in shown
    lines.append(f"{indent}{word}{' *' if learned else ''}{version}{' as above' if again else ''}")
    if not learned or tcn is None or again:
        return
    shown.add(task)
    children = [op.task for _, op in tcn.subtasks()]
    counts = {c: children.count(c) for c in children}
    seen: dict[str, int] = {}
    for child in children:
        seen[child] = seen.get(child, 0) + 1
        number = f" ({seen[child]})" if counts[child] > 1 else ""
        _tree(tcns, child, indent + "  ", lines, shown, number)
