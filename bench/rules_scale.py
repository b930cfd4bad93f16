"""Decision time against the number of learned rules (issue 14).

Knowledge of many taught tasks is generated (``rosie_cli/faces/rules_scale.py``: lessons
taught once, copied under new verbs), then one move is done in the kitchen (or a kitchen with
more things in it); prints the learned rules, the decisions and a decision's mean wall time.

    python bench/rules_scale.py [--counts 250 1000 2500 5000] [--objects 200] [--repeats 3]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from rosie_cli.faces.rules_scale import COUNTS, generate, kitchen_with, run_activity


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--counts", type=int, nargs="+", default=list(COUNTS))
    parser.add_argument("--objects", type=int, default=0,
                        help="things added to the kitchen (on the floor, in rows)")
    parser.add_argument("--repeats", type=int, default=1, help="runs; the least is shown")
    ns = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        world = None
        if ns.objects:
            path = Path(folder) / f"kitchen-{ns.objects}.world"
            path.write_text(kitchen_with(ns.objects), encoding="utf-8")
            world = str(path)
        for count in ns.counts:
            generated = generate(count)
            runs = [run_activity(generated, world) for _ in range(max(1, ns.repeats))]
            best = min(runs, key=lambda r: r.decision_ms)
            same = len({r.said for r in runs}) == 1
            print(f"{best.rules:6d} learned rules ({generated.tasks} tasks): "
                  f"{best.decisions} decisions, {best.decision_ms:9.3f} ms a decision, "
                  f"activity {best.activity_s:6.2f} s{'' if same else ' (runs differ!)'}",
                  flush=True)


if __name__ == "__main__":
    main()
