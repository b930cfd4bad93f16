"""Wall-clock time of the transcripts, each run in its own fresh session (best of N runs, to
see past a busy machine), with the searches each made and the longest one.

    python bench/transcripts.py [--runs N] [NAME ...]

NAME is a transcript path below transcripts/ without ``.script`` (``office/serve``); without
names, every transcript. Session start-up is not included.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from rosie_cli.faces.script import ScriptRunner, read_script
from rosie_cli.session import Session, SessionConfig

TRANSCRIPTS = Path(__file__).resolve().parents[1] / "transcripts"
TEST_WORLDS = TRANSCRIPTS.parent / "tests" / "worlds"


def world_of(path: Path) -> str | None:
    """As the golden tests run them: the folder's built-in world, or our test world of its
    name."""
    if path.parent == TRANSCRIPTS:
        return None
    own = TEST_WORLDS / f"{path.parent.name}.world"
    return str(own) if own.exists() else path.parent.name


def run_once(path: Path) -> tuple[float, int, float]:
    session = Session(SessionConfig(world=world_of(path)))
    try:
        lines = read_script(path)
        started = time.perf_counter()
        ScriptRunner(session).run(lines)
        elapsed = time.perf_counter() - started
        stats = session.agent.runtime.search_stats
        return elapsed, stats.searches, stats.longest_s
    finally:
        session.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("names", nargs="*")
    ns = parser.parse_args()
    paths = [TRANSCRIPTS / f"{n}.script" for n in ns.names] or \
        sorted(TRANSCRIPTS.rglob("*.script"))
    total = 0.0
    for path in paths:
        runs = [run_once(path) for _ in range(ns.runs)]
        best = min(r[0] for r in runs)
        total += best
        _, searches, longest = runs[0]
        name = path.relative_to(TRANSCRIPTS).with_suffix("")
        print(f"{str(name):24} {best:6.2f} s   {searches:3} searches, longest {longest:.3f} s")
    print(f"{'all':24} {total:6.2f} s   (best of {ns.runs} each)")


if __name__ == "__main__":
    main()
