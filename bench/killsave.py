"""kill -9 during saves: the knowledge file is never corrupt, and no temporary file outlives
the next save.

Each trial starts a process that saves a sizable knowledge (the innate knowledge, copied
``--scale`` times: about 1.9 MB at the default 12) over and over, alternating two versions of
it (the normal and the strict agent's), and kills it with SIGKILL at a random moment (seeded,
within four writes) after its first save. Then the file
must load and be exactly one of the two versions, keep its mode, and a save by this process
must leave no temporary file behind (it removes the one the killed save left).

    python bench/killsave.py [--trials 60] [--seed 0] [--scale 12]

Prints the trials, how many kills left a temporary file (the kill came while it was written),
corruptions and stale temporary files after the next save; exits 1 if there was a corruption
or a stale file. The moments are seeded; where in a save they land depends on the machine.
"""

from __future__ import annotations

import argparse
import os
import random
import signal
import stat
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.memory.knowledge_files import TEMP_MARK, write_atomically
from rosie_cli.memory.persistence import Knowledge, load_knowledge, save_knowledge
from rosie_cli.tasks.innate import INNATE_TASKS
from rosie_cli.tasks.innate.base import AgentVariant, build_rules, build_tcn

MODE = 0o640
#: The saving process: save both versions in turn forever, saying when the first is saved.
#: It writes them already serialized (save_knowledge is write_atomically of to_json()), so
#: the kills land in the writing, fsync and rename, not in json.dumps.
SAVER = """
import sys
from pathlib import Path
from rosie_cli.memory.knowledge_files import write_atomically
texts = [Path(p).read_text(encoding="utf-8") for p in sys.argv[2:4]]
target = Path(sys.argv[1])
write_atomically(target, texts[0])
print("ready", flush=True)
turn = 1
while True:
    write_atomically(target, texts[turn % 2])
    turn += 1
"""


@dataclass
class Tally:
    trials: int = 0
    mid_write: int = 0
    corruptions: int = 0
    stale: int = 0
    modes_lost: int = 0


def sizable(variant: AgentVariant, scale: int) -> Knowledge:
    """The innate knowledge ``scale`` times over, under distinct handles and names."""
    tasks: dict[str, dict[str, object]] = {}
    rules = []
    for copy in range(scale):
        for task in INNATE_TASKS:
            data = build_tcn(task).to_data()
            handle = f"{task.handle}c{copy}"
            for node in data["graph"]["nodes"]:
                if node["kind"] == "task":
                    node["handle"] = handle
            tasks[handle] = {**data, "handle": handle}
            rules += [replace(r, name=f"{r.name}c{copy}") for r in build_rules(task, variant)]
    return Knowledge(tasks, rules, variant.value)


def temps(folder: Path) -> list[Path]:
    return [p for p in folder.iterdir() if TEMP_MARK in p.name]


def trial(target: Path, versions: list[Path], expected: set[str], delay_s: float,
          tally: Tally) -> None:
    saver = subprocess.Popen([sys.executable, "-c", SAVER, str(target), *map(str, versions)],
                             stdout=subprocess.PIPE, text=True)
    assert saver.stdout is not None
    if saver.stdout.readline().strip() != "ready":
        raise SystemExit("the saving process did not start")
    time.sleep(delay_s)
    os.kill(saver.pid, signal.SIGKILL)
    saver.wait()
    saver.stdout.close()
    tally.trials += 1
    tally.mid_write += bool(temps(target.parent))
    try:
        text = load_knowledge(target).to_json()
    except KnowledgeFileError:
        text = ""
    tally.corruptions += text not in expected
    tally.modes_lost += stat.S_IMODE(target.stat().st_mode) != MODE
    save_knowledge(load_knowledge(versions[0]), target)  # the next save
    tally.stale += len(temps(target.parent))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trials", type=int, default=60)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--scale", type=int, default=12, help="copies of the innate knowledge")
    ns = parser.parse_args()
    rng = random.Random(ns.seed)
    with tempfile.TemporaryDirectory() as work:
        folder = Path(work) / "saves"
        folder.mkdir()
        versions = [Path(work) / f"{v.value}.json" for v in AgentVariant]
        for path, variant in zip(versions, AgentVariant, strict=True):
            save_knowledge(sizable(variant, ns.scale), path)
        expected = {path.read_text(encoding="utf-8") for path in versions}
        target = folder / "knowledge.json"
        save_knowledge(load_knowledge(versions[0]), target)
        target.chmod(MODE)
        one_write = _time_one_write(versions[0], target)
        tally = Tally()
        for _ in range(ns.trials):
            trial(target, versions, expected, rng.uniform(0, 4 * one_write), tally)
        size = target.stat().st_size
    print(f"knowledge file: {size} bytes; writing it takes {one_write * 1000:.1f} ms here")
    print(f"trials: {tally.trials}, killed while writing (a temporary file was left): "
          f"{tally.mid_write}")
    print(f"corruptions: {tally.corruptions}, modes lost: {tally.modes_lost}, "
          f"stale temporary files after the next save: {tally.stale}")
    return 1 if tally.corruptions or tally.stale or tally.modes_lost else 0


def _time_one_write(source: Path, target: Path) -> float:
    text = source.read_text(encoding="utf-8")
    began = time.perf_counter()
    write_atomically(target, text)
    return time.perf_counter() - began


if __name__ == "__main__":
    sys.exit(main())
