"""The agent's search against pyperplan's breadth-first search on the same problems (issue 14).

Runs golden transcripts (a representative subset by default, every one with ``--all``),
catches every problem the agent searches, exports it as PDDL and solves it with pyperplan.
Prints, per problem, the agent's expanded states and µs per state, pyperplan's, and both plan
lengths; then the medians. ``--report FILE.json`` writes the rows (the ``planner`` part of the
``rosie bench scale`` report).

    python bench/planner_vs_pyperplan.py [SCRIPT...] [--all] [--repeat N] [--report FILE.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from rosie_cli.faces.scale_planner import ROOT, SCRIPTS, compare
from rosie_cli.faces.scale_report import planner_summary


def _cell(value: object) -> str:
    return "-" if value is None else str(value)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scripts", nargs="*", help="transcripts under transcripts/")
    parser.add_argument("--all", action="store_true", help="every golden transcript")
    parser.add_argument("--report", type=Path)
    parser.add_argument("--repeat", type=int, default=1, help="runs; each time is the least "
                        "of them, on both sides")
    ns = parser.parse_args()
    scripts = tuple(ns.scripts) or SCRIPTS
    if ns.all:
        scripts = tuple(str(p.relative_to(ROOT)) for p in sorted(ROOT.rglob("*.script")))
    rows = compare(scripts, max(ns.repeat, 1))
    print(f"{'problem':44} {'agent':>6} {'us/st':>8} {'plan':>4} | {'pyper':>6} {'us/st':>7}"
          f" {'plan':>4}")
    for r in rows:
        note = f"  ({r['outcome']})" if r["outcome"] != "found" else ""
        note += f"  [{r['error']}]" if "error" in r else ""
        print(f"{r['problem']:44} {r['states']:>6} {r['per_state_us']:>8} "
              f"{_cell(r['plan_length']):>4} | {_cell(r['pyperplan_states']):>6} "
              f"{_cell(r['pyperplan_per_state_us']):>7} {_cell(r['pyperplan_plan_length']):>4}"
              f"{note}")
    both = [r for r in rows if r["pyperplan_per_state_us"] is not None]
    if both:
        agent = statistics.median(float(str(r["per_state_us"])) for r in both)
        pyper = statistics.median(float(str(r["pyperplan_per_state_us"])) for r in both)
        same = sum(1 for r in both if r["plan_length"] == r["pyperplan_plan_length"])
        print(f"\n{len(rows)} problems, {len(both)} exported; median µs per state: agent "
              f"{agent:.0f}, pyperplan {pyper:.1f} ({agent / pyper:.0f}x); plan lengths equal "
              f"in {same} of {len(both)}")
        print(planner_summary(both))
    if ns.report is not None:
        ns.report.write_text(json.dumps(rows, indent=1, sort_keys=True) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
