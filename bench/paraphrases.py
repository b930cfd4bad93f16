"""How many paraphrases of the transcripts' instructor lines the agent takes as meant.

The set is tests/grammar/paraphrases.toml: for each canonical line, paraphrases that should
read as its very message (``same``), start the same task (``grounded``) or make the agent ask
which is meant (``asks``). Prints the total and the count per kind of line; ``--failing``
lists those that do not hold.

    python bench/paraphrases.py [--failing]
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.grammar.paraphrase_set import Expect, holds, load  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--failing", action="store_true", help="list what does not hold")
    ns = parser.parse_args()
    total: Counter[str] = Counter()
    good: Counter[str] = Counter()
    failing = []
    for p in load():
        ok = holds(p)
        for key in (p.kind, f"({p.expect.value})", "all"):
            total[key] += 1
            good[key] += ok
        if not ok:
            failing.append(p)
    kinds = sorted(k for k in total if not k.startswith("(") and k != "all")
    print(f"paraphrases taken as meant: {good['all']}/{total['all']}")
    for expect in Expect:
        key = f"({expect.value})"
        print(f"  {expect.value:<14} {good[key]:>3}/{total[key]:<3}")
    print("per kind of line:")
    for kind in kinds:
        print(f"  {kind:<14} {good[kind]:>3}/{total[kind]:<3}")
    if ns.failing:
        print("not taken as meant:")
        for p in failing:
            print(f"  [{p.kind}] {p.id}   (canonical: {p.canonical})")


if __name__ == "__main__":
    main()
