"""Responsiveness over a teaching session on the default world.

For each instruction: the time to the agent's first response (the first event after the
instructor's line: a task starting, a question, an error) and to the end of its turn, in
wall-clock milliseconds. Simulated durations are excluded by construction: the simulator never
waits. Prints the median and 95th percentile.

    python bench/respond.py [--rounds N]
"""

from __future__ import annotations

import argparse
import statistics
import time

from rosie_cli.errors import InputError
from rosie_cli.events import InstructorSaid
from rosie_cli.session import Session, SessionConfig

SESSION = [
    "Move the fork onto the table.",
    "The only goal is that the fork is on the table.",
    "Move the fork into the drawer.",
    "Move the mug into the fridge.",
    "Store the soda.",
    "The only goal is that the soda is in the fridge and the fridge is closed.",
    "Store the ketchup.",
    "Discard the blue cup.",
    "The goal is that the cup is in the garbage.",
    "You are done.",
    "Discard the apple.",
    "Move the spoon onto the table.",
    "Move the fork ontoo the table.",
    "Pick up the mustard.",
    "Put the mustard into the sink.",
    "Close the drawer.",
    "Open the cupboard.",
    "Turn on the light switch.",
]


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    index = min(len(ordered) - 1, max(0, round(q * (len(ordered) - 1))))
    return ordered[index]


def one_round() -> tuple[list[float], list[float]]:
    session = Session(SessionConfig())
    first, whole = [], []
    for line in SESSION:
        start = len(session.events.events)
        began = time.perf_counter()
        try:
            session.say(line)
        except InputError:
            pass
        ended = time.perf_counter()
        stamps = session.events.stamps[start:]
        events = session.events.events[start:]
        later = [t for e, t in zip(events, stamps, strict=True)
                 if not isinstance(e, InstructorSaid)]
        first.append(((later[0] if later else ended) - began) * 1000)
        whole.append((ended - began) * 1000)
    session.close()
    return first, whole


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    ns = parser.parse_args()
    first: list[float] = []
    whole: list[float] = []
    for _ in range(ns.rounds):
        f, w = one_round()
        first += f
        whole += w
    print(f"instructions: {len(first)} ({ns.rounds} rounds of {len(SESSION)})")
    print(f"first response: median {statistics.median(first):.1f} ms, "
          f"p95 {percentile(first, 0.95):.1f} ms, max {max(first):.1f} ms")
    print(f"whole turn:     median {statistics.median(whole):.1f} ms, "
          f"p95 {percentile(whole, 0.95):.1f} ms, max {max(whole):.1f} ms")


if __name__ == "__main__":
    main()
