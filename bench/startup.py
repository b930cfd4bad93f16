"""Start-up time: from launching ``rosie`` to its first prompt, in a pseudo-terminal.

Runs the installed ``rosie`` (next to this Python) N times with a fresh HOME and prints the
median and worst time until the prompt appears, and the same for ``rosie run`` of an empty
script (process start to exit, no terminal).

    python bench/startup.py [--runs N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pexpect

ROSIE = Path(sys.executable).parent / "rosie"
PROMPT = "you>"


def to_prompt() -> float:
    home = tempfile.mkdtemp()
    env = dict(os.environ, HOME=home, TERM="xterm")
    began = time.perf_counter()
    child = pexpect.spawn(str(ROSIE), env=env, encoding="utf-8", timeout=20,
                          dimensions=(40, 100))
    child.expect(PROMPT)
    elapsed = time.perf_counter() - began
    child.sendeof()
    child.expect(pexpect.EOF)
    return elapsed


def run_empty() -> float:
    with tempfile.NamedTemporaryFile("w", suffix=".script", delete=False) as script:
        script.write("# nothing\n")
    began = time.perf_counter()
    subprocess.run([str(ROSIE), "run", script.name], check=True, capture_output=True)
    return time.perf_counter() - began


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    ns = parser.parse_args()
    if not ROSIE.exists():
        sys.exit(f"no rosie next to {sys.executable}: pip install the project first")
    prompt = [to_prompt() for _ in range(ns.runs)]
    batch = [run_empty() for _ in range(ns.runs)]
    print(f"to first prompt ({ns.runs} runs): median {statistics.median(prompt) * 1000:.0f} ms, "
          f"max {max(prompt) * 1000:.0f} ms")
    print(f"rosie run, empty script: median {statistics.median(batch) * 1000:.0f} ms, "
          f"max {max(batch) * 1000:.0f} ms")


if __name__ == "__main__":
    main()
