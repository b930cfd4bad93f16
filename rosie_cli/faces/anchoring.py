"""The anchoring experiment of ch. 5.4 (Fig. 5.5) as a bench: agents A1-A4 of Table 5.4 in the
tabletop domains D1-D4 of Table 5.5, under noisy perception.

One run: a superlative request (the heaviest, lightest, coldest or warmest block, by run), five
random moves (a block the agent believes clear of others, put on a random bin or on the top of
its pile: the instructor points at both, drawn from the run's seeded generator), then the same
request again. The score is the arm moves the second request takes; a request that takes more
than ``LIMIT`` moves is stopped and counts as a failure. The perception time is the wall time
of the perceptual updates (the frame and its anchoring) during the second request.
"""

from __future__ import annotations

import random
import statistics
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

from rosie_cli.errors import RosieError
from rosie_cli.memory.schema import Op
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.innate.base import AgentVariant
from rosie_cli.tasks.innate.superlatives import BIN, relocate_op, superlative_op
from rosie_cli.world.arm import TrackedRobot

AGENTS = ("A1", "A2", "A3", "A4")
DOMAINS = {"D1": "tabletop-d1", "D2": "tabletop-d2", "D3": "tabletop-d3", "D4": "tabletop-d4"}
#: the requests, one per run in turn: (property, extreme)
REQUESTS = (("weight", "max"), ("temperature", "min"), ("weight", "min"), ("temperature", "max"))
RUNS = 4
RANDOM_MOVES = 5
LIMIT = 30
#: the first request, which measures every block from scratch, may take longer (unscored)
FIRST_LIMIT = 90


@dataclass
class RunRecord:
    first: int
    second: int
    #: over the whole run (both requests and the random moves)
    updates: int
    perception_s: float
    moves: int
    repairs: dict[str, int] = field(default_factory=dict)
    errors: dict[str, int] = field(default_factory=dict)

    @property
    def failed(self) -> bool:
        return self.second > LIMIT


@dataclass
class CellRecord:
    agent: str
    domain: str
    runs: list[RunRecord] = field(default_factory=list)

    @property
    def moves(self) -> float:
        return statistics.fmean(r.second for r in self.runs)


def _request(session: Session, arm: TrackedRobot, op: Op, limit: int = LIMIT) -> int:
    """Arm moves the request took (``LIMIT + 1``: stopped after ``limit``, a failure)."""
    start, tried = arm.moves, arm.attempts

    def watch() -> None:
        if arm.moves - start > limit or arm.attempts - tried > 4 * limit:
            session.interrupt()

    arm.on_hand = watch
    try:
        session.perform(op)
    except RosieError:
        pass  # the agent could not go on: its moves so far count
    arm.on_hand = None
    done = _satisfied(session, op)
    moves = arm.moves - start
    return moves if done and moves <= limit else limit + 1


def _satisfied(session: Session, op: Op) -> bool:
    """Whether the requested block is on the goal now (the world's truth: the bench checks
    the agent's work)."""
    prop = op.arg("property")
    extreme = op.arg("extreme")
    if prop is None or extreme is None:
        return False
    blocks = [e for e in session.sim.scene.entities.values() if prop.value in e.properties]
    if not blocks:
        return False
    pick = max if extreme.value == "max" else min
    best = pick(blocks, key=lambda e: float(e.properties[prop.value]))
    return f"on({best.id},goal1)" in session.sim.facts()


def _random_move(session: Session, rng: random.Random) -> None:
    """The instructor points at a block believed clear of others and at a bin (or the top of
    the pile on it)."""
    memory = session.agent.memory
    state = memory.state()
    blocks = sorted(e.handle for e in memory.physical()
                    if memory.has("block", e.handle) and e.box is not None)
    under = {f.args[1] for f in state.named("on") if f.args[0] in blocks}
    clear = [b for b in blocks if b not in under]
    bins = sorted(e.handle for e in memory.physical() if memory.has(BIN, e.handle))
    if not clear or not bins:
        return
    thing, place = rng.choice(clear), rng.choice(bins)
    on = {f.args[1]: f.args[0] for f in sorted(state.named("on")) if f.args[0] in blocks}
    seen = {place}
    while place in on and on[place] != thing and on[place] not in seen:
        place = on[place]
        seen.add(place)
    if place == thing:
        return
    try:
        session.perform(relocate_op(thing, place))
    except RosieError:
        pass


def run_once(agent: str, domain: str, run: int, seed: int) -> RunRecord:
    config = SessionConfig(world=DOMAINS[domain], seed=seed + run,
                           agent=AgentConfig(variant=AgentVariant(agent)))
    session = Session(config)
    try:
        arm = session.sim.robot
        assert isinstance(arm, TrackedRobot)
        prop, extreme = REQUESTS[run % len(REQUESTS)]
        op = superlative_op("block", prop, extreme, None)
        first = _request(session, arm, op, FIRST_LIMIT)
        rng = random.Random(f"anchoring:{seed}:{agent}:{domain}:{run}")
        for _ in range(RANDOM_MOVES):
            _random_move(session, rng)
        second = _request(session, arm, op)
        body, tracker = session.agent.body, session.sim.tracker
        return RunRecord(first, second, body.updates, body.perception_s, arm.moves,
                         dict(body.anchoring.repairs),
                         dict(tracker.errors) if tracker is not None else {})
    finally:
        session.close()


def run_all(agents: tuple[str, ...], domains: tuple[str, ...], seed: int,
            progress: Callable[[str], None] | None = None) -> list[CellRecord]:
    cells = []
    for agent in agents:
        for domain in domains:
            cell = CellRecord(agent, domain)
            for run in range(RUNS):
                cell.runs.append(run_once(agent, domain, run, seed))
            if progress is not None:
                progress(f"{agent} {domain}")
            cells.append(cell)
    return cells


def report(cells: list[CellRecord]) -> dict[str, object]:
    """``{"cells": {"A1": {"D1": {"moves": mean, "runs": [...]}}}, "update_ms": {...}}``."""
    out: dict[str, dict[str, object]] = {}
    for cell in cells:
        out.setdefault(cell.agent, {})[cell.domain] = {
            "moves": round(cell.moves, 2),
            "runs": [r.second for r in cell.runs],
            "first": [r.first for r in cell.runs],
            "failures": sum(r.failed for r in cell.runs)}
    return {"cells": out, "update_ms": {a: round(update_ms(cells, a), 3) for a in out},
            "per_move_ms": {a: round(per_move_ms(cells, a), 3) for a in out},
            "repairs": {a: dict(sum((Counter(r.repairs) for c in cells if c.agent == a
                                     for r in c.runs), Counter())) for a in out},
            "errors": {a: dict(sum((Counter(r.errors) for c in cells if c.agent == a
                                    for r in c.runs), Counter())) for a in out}}


def update_ms(cells: list[CellRecord], agent: str) -> float:
    """Mean wall time of one perceptual update (frame and anchoring), in ms."""
    runs = [r for c in cells if c.agent == agent for r in c.runs]
    updates = sum(r.updates for r in runs)
    return 1000 * sum(r.perception_s for r in runs) / updates if updates else 0.0


def per_move_ms(cells: list[CellRecord], agent: str) -> float:
    """Perception time per arm move (every move of the runs), in ms."""
    runs = [r for c in cells if c.agent == agent for r in c.runs]
    moves = sum(r.moves for r in runs)
    return 1000 * sum(r.perception_s for r in runs) / moves if moves else 0.0
