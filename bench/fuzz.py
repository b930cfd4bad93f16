"""The long fuzz run: grammar-derived sentences (mutated), random strings and random experimenter
lines through real sessions in every world, looking for crashes and hangs.

A crash is any exception that is not a RosieError, or an InternalError (a bug the Session caught).
Crashes are grouped by where they happened (the innermost rosie_cli frame); each group shows its
first input, a minimal reproduction (the input alone in a fresh session, or the fewest earlier
inputs of its session that still make it crash) and a traceback summary. A hang is an input
that took longer than --hang seconds (a hard stop at --stop seconds abandons the session).

    python bench/fuzz.py [--n 10000] [--seed 0] [--per-session 100] [--quiet]
"""

from __future__ import annotations

import argparse
import random
import signal
import sys
import time
import traceback
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rosie_cli.errors import InternalError, RosieError  # noqa: E402
from rosie_cli.session import Session, SessionConfig  # noqa: E402
from tests.fuzz_inputs import FuzzInput, apply, generator_for  # noqa: E402

WORLDS: tuple[str | None, ...] = (
    None, "office", "barracks", "guide", "moves-kitchen",
    str(ROOT / "tests" / "worlds" / "annex.world"), str(ROOT / "tests" / "words" / "house.world"))
#: replays a minimization may spend on one crash site
MINIMIZE_BUDGET = 25


class Hang(Exception):
    """The hard stop: an input ran past --stop seconds."""


@dataclass
class Crash:
    site: str
    summary: str
    first: FuzzInput
    world: str | None
    history: list[FuzzInput]
    count: int = 0
    minimal: list[FuzzInput] = field(default_factory=list)


def crash_of(error: BaseException) -> tuple[str, str] | None:
    """(site, traceback summary) of a crash, or None for a RosieError that is an answer."""
    if isinstance(error, RosieError) and not isinstance(error, InternalError):
        return None
    cause = error.__cause__ or error.__context__ if isinstance(error, InternalError) else None
    inner = cause or error
    frames = traceback.extract_tb(inner.__traceback__)
    ours = [f for f in frames if "rosie_cli" in f.filename] or frames
    where = f"{Path(ours[-1].filename).name}:{ours[-1].lineno}" if ours else "?"
    site = f"{type(inner).__name__} at {where}"
    lines = [f"{Path(f.filename).name}:{f.lineno} {f.name}" for f in ours[-4:]]
    return site, f"{type(inner).__name__}: {str(inner)[:200]} [{' <- '.join(reversed(lines))}]"


def _alarm(signum: int, frame: FrameType | None) -> None:
    raise Hang()


def attempt(session: Session, item: FuzzInput, stop: float) -> tuple[float, BaseException | None]:
    """Seconds the input took, and the exception it raised (None, or a RosieError answer)."""
    signal.setitimer(signal.ITIMER_REAL, stop)
    start = time.perf_counter()
    try:
        apply(session, item)
        error: BaseException | None = None
    except (Exception, Hang) as raised:  # the point of a fuzzer: see every exception
        error = raised
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
    return time.perf_counter() - start, error


def replay(world: str | None, seed: int, items: list[FuzzInput], site: str, stop: float) -> bool:
    """Whether these inputs, in a fresh session, crash at ``site`` on the last one."""
    session = Session(SessionConfig(world=world, seed=seed))
    try:
        for index, item in enumerate(items):
            _, error = attempt(session, item, stop)
            found = crash_of(error) if error is not None and not isinstance(error, Hang) else None
            if found is not None:
                return index == len(items) - 1 and found[0] == site
        return False
    finally:
        session.close()


def minimize(crash: Crash, seed: int, stop: float) -> list[FuzzInput]:
    """The crashing input alone if that crashes; else its history, greedily shortened."""
    last = crash.history[-1]
    if replay(crash.world, seed, [last], crash.site, stop):
        return [last]
    items, budget = list(crash.history), MINIMIZE_BUDGET
    chunk = max(1, (len(items) - 1) // 2)
    while chunk >= 1 and budget > 0:
        i = 0
        while i < len(items) - 1 and budget > 0:
            trial = items[:i] + items[i + chunk:]
            budget -= 1
            if trial and trial[-1] == last and replay(crash.world, seed, trial, crash.site, stop):
                items = trial
            else:
                i += chunk
        chunk //= 2
    return items


def world_name(world: str | None) -> str:
    return "kitchen" if world is None else Path(world).stem


@dataclass
class Tally:
    crashes: dict[str, Crash] = field(default_factory=dict)
    hangs: list[tuple[float, str, FuzzInput]] = field(default_factory=list)
    kinds: Counter[str] = field(default_factory=Counter)
    answered: int = 0
    done: int = 0


def run_session(ns: argparse.Namespace, chunk: int, tally: Tally) -> None:
    """One fresh session's inputs, until it crashes or is stopped."""
    world = WORLDS[chunk % len(WORLDS)]
    rng = random.Random(f"{ns.seed}:{chunk}")
    session = Session(SessionConfig(world=world, seed=ns.seed))
    history: list[FuzzInput] = []
    try:
        for item in generator_for(session).inputs(rng, min(ns.per_session, ns.n - tally.done)):
            history.append(item)
            tally.done += 1
            tally.kinds[item.kind.value] += 1
            took, error = attempt(session, item, ns.stop)
            if not ns.quiet:
                print(f"{tally.done:6d} {world_name(world):13s} {took:6.3f}s {str(item)[:110]!r}")
            if took > ns.hang or isinstance(error, Hang):
                tally.hangs.append((took, world_name(world), item))
                print(f"HANG {took:.1f} s in {world_name(world)}: {str(item)!r}")
            if isinstance(error, Hang):
                return  # stopped mid-way: a fresh session goes on
            found = crash_of(error) if error is not None else None
            if found is None:
                tally.answered += error is not None
                continue
            crash = tally.crashes.setdefault(found[0], Crash(*found, item, world, history[:]))
            crash.count += 1
            print(f"CRASH {found[0]} in {world_name(world)} (chunk {chunk}): {str(item)!r}")
            return  # the session may be poisoned
    finally:
        session.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10000, help="inputs in all (default 10000)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--per-session", type=int, default=100,
                        help="inputs per session before a fresh one (default 100)")
    parser.add_argument("--hang", type=float, default=5.0, help="seconds an input may take")
    parser.add_argument("--stop", type=float, default=60.0, help="seconds before a hard stop")
    parser.add_argument("--quiet", action="store_true", help="do not print every input")
    ns = parser.parse_args()
    signal.signal(signal.SIGALRM, _alarm)
    tally = Tally()
    started = time.perf_counter()
    chunk = 0
    while tally.done < ns.n:
        run_session(ns, chunk, tally)
        chunk += 1
    elapsed = time.perf_counter() - started
    for crash in tally.crashes.values():
        crash.minimal = minimize(crash, ns.seed, ns.stop)
    report(ns, tally, elapsed)


def report(ns: argparse.Namespace, tally: Tally, elapsed: float) -> None:
    done, answered, kinds = tally.done, tally.answered, tally.kinds
    crashes, hangs = tally.crashes, tally.hangs
    by_kind = ", ".join(f"{k} {v}" for k, v in sorted(kinds.items()))
    print(f"\n{done} inputs (seed {ns.seed}; {by_kind}); {answered} answered with a RosieError")
    print(f"{len(crashes)} crash sites, {sum(c.count for c in crashes.values())} crashes")
    for crash in sorted(crashes.values(), key=lambda c: -c.count):
        print(f"  {crash.site} x{crash.count} in {world_name(crash.world)}")
        print(f"    {crash.summary}")
        print(f"    first input: {str(crash.first)!r}")
        steps = " / ".join(repr(str(i)) for i in crash.minimal)
        print(f"    minimal ({len(crash.minimal)} input{'s' if len(crash.minimal) > 1 else ''}): "
              f"{steps}")
    print(f"{len(hangs)} hangs (over {ns.hang:g} s)")
    for took, world, item in sorted(hangs, key=lambda h: -h[0])[:20]:
        print(f"  {took:7.1f} s in {world}: {str(item)!r}")
    print(f"{elapsed:.1f} s, {done / elapsed:.1f} inputs/s")


if __name__ == "__main__":
    main()
