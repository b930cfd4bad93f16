"""What a checkpoint costs with many taught tasks (the knowledge taken before each sentence).

Knowledge of many taught tasks is generated as ``rosie bench scale`` does
(``rosie_cli/faces/rules_scale.py``: lessons taught once, copied under new verbs); then, in a
session that knows it, ``agent.checkpoint()`` and ``agent.restore()`` are timed (the median of
``--calls`` calls), and a lesson is taught under a new verb, each of its sentences timed (the
least of ``--repeats`` fresh sessions): the teaching sentences change one task, the others are
untouched.

    python bench/checkpoint.py [--rules 2500] [--calls 51] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

from rosie_cli.faces.rules_scale import LESSONS, STAND_IN, Generated, generate
from rosie_cli.session import Session, SessionConfig

#: The lesson taught while timed: a new task under the stand-in verb (no generated one has it).
LESSON = tuple(line.replace("{v}", STAND_IN.capitalize() if i == 0 else STAND_IN)
               for i, line in enumerate(LESSONS[0]))


def _median_ms(call: Callable[[], object], calls: int) -> float:
    times = []
    for _ in range(calls):
        began = time.perf_counter()
        call()
        times.append(time.perf_counter() - began)
    return statistics.median(times) * 1000


def _session(generated: Generated) -> Session:
    session = Session(SessionConfig())
    generated.install(session)
    return session


def _lesson_ms(generated: Generated) -> list[float]:
    """Each sentence of the lesson, timed, in a fresh session that knows ``generated``."""
    session = _session(generated)
    try:
        out = []
        for line in LESSON:
            began = time.perf_counter()
            session.say(line)
            out.append((time.perf_counter() - began) * 1000)
        return out
    finally:
        session.sim.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rules", type=int, default=2500)
    parser.add_argument("--calls", type=int, default=51, help="checkpoints timed (median)")
    parser.add_argument("--repeats", type=int, default=3, help="lessons timed (least)")
    ns = parser.parse_args()
    generated = generate(ns.rules)
    session = _session(generated)
    try:
        agent = session.agent
        print(f"{len(agent.rules.learned())} learned rules, {len(agent.tcns)} tasks")
        print(f"checkpoint: {_median_ms(agent.checkpoint, ns.calls):8.3f} ms (median of "
              f"{ns.calls})")
        checkpoint = agent.checkpoint()
        print(f"restore:    {_median_ms(lambda: agent.restore(checkpoint), ns.calls):8.3f} ms "
              f"(median of {ns.calls})")
    finally:
        session.sim.close()
    runs = [_lesson_ms(generated) for _ in range(max(1, ns.repeats))]
    for index, line in enumerate(LESSON):
        best = min(run[index] for run in runs)
        print(f"{best:8.1f} ms  {line!r} (least of {len(runs)})")


if __name__ == "__main__":
    main()
