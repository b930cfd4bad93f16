"""``rosie bench EXPERIMENT``: the command line of the dissertation's experiments (moves,
fill, modifiers, guard, anchoring) and of ``scale``; each experiment's module is imported only
when it runs."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    Experiments = argparse._SubParsersAction[argparse.ArgumentParser]


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="rosie bench", description="Run an experiment of "
                                     "the dissertation and print its figures.")
    experiments = parser.add_subparsers(dest="experiment", required=True, metavar="EXPERIMENT")
    _moves_and_fill(experiments)
    _later_chapters(experiments)
    return parser


def _moves_and_fill(experiments: Experiments) -> None:
    moves = experiments.add_parser("moves", help="ch. 7.5: move taught once, then N random "
                                   "moves in a changing kitchen (Table 7.4, Fig. 7.6)",
                                   description="Teach move once, then give N random move "
                                   "commands in a changing kitchen; print Table 7.4 and the "
                                   "search effort per task (Fig. 7.6).")
    moves.add_argument("--n", type=_at_least_one, default=100, help="tasks per agent "
                       "(default 100)")
    moves.add_argument("--seed", type=int, default=0, help="seed of the commands and changes "
                       "(the same for every agent)")
    moves.add_argument("--agent", choices=("normal", "strict", "both"), default="both",
                       help="which agent to run (default both: normal, then strict)")
    moves.add_argument("--report", type=Path, help="write the figures as JSON to this file")
    fill = experiments.add_parser("fill", help="ch. 8.4.2: fill taught once, then four "
                                  "variations for agents 1-3 (Fig. 8.6, Fig. 8.7)",
                                  description="Teach fill once in the fill kitchen, then run "
                                  "the four test variations of Fig. 8.5 for each agent; print "
                                  "the instructions each needed (Fig. 8.6) and the subtasks "
                                  "each did, with what chose them (Fig. 8.7).")
    fill.add_argument("--seed", type=int, default=0, help="seed of every random choice")
    fill.add_argument("--agent", choices=("1", "2", "3", "all"), default="all",
                      help="1: button-model, 2: normal, 3: no-subgoals (default all)")
    fill.add_argument("--report", type=Path, help="write the figures as JSON to this file")


def _later_chapters(experiments: Experiments) -> None:
    modifiers = experiments.add_parser("modifiers", help="ch. 9.6: move taught once, then "
                                       "nine tasks combining it with modifiers (Fig. 9.10, "
                                       "9.11)", description="Teach move once in the modifiers "
                                       "kitchen, then teach and test nine tasks that combine it "
                                       "with a start time, delay or condition, an until clause, "
                                       "category branches, a repetition and three loops; print "
                                       "the instructions each needed and the goal graphs.")
    _seed_and_report(modifiers)
    guard = experiments.add_parser(
        "guard", help="ch. 10: the interior guard of the barracks, trained once and tested in "
        "a changed barracks (Table 10.1, Fig. 10.10; in progress)",
        description="Teach fetch and ensure, then train the guard task in one session and "
        "test it in a changed barracks; print Table 10.1 beside the dissertation's and the "
        "learned hierarchy. In progress: the training does not complete yet, and each problem "
        "met is printed.")
    _seed_and_report(guard)
    anchoring = experiments.add_parser(
        "anchoring", help="ch. 5.4: agents A1-A4 in the tabletop domains D1-D4 under noisy "
        "perception (Fig. 5.5)",
        description="Two superlative requests with five random moves between, four runs "
        "per agent and domain; print the moves the second request took (over 30: a failure) "
        "and the perception time per update.")
    _seed_and_report(anchoring)
    scale = experiments.add_parser(
        "scale", help="decision time against learned rules, perception and a script against "
        "objects, the agent's search against pyperplan's",
        description="Generate many learned rules and large kitchens; print a decision's "
        "time against the rules, a perceptual update, a decision and a short script against "
        "the objects, and the agent's search against pyperplan's on the exported problems of "
        "the golden transcripts (from a source checkout).")
    _seed_and_report(scale)
    scale.add_argument("--quick", action="store_true", help="fewer sizes (rules 250 and "
                       "1,000; objects 10, 50, 100)")
    scale.add_argument("--repeat", type=_at_least_one, default=1, help="runs of the planner "
                       "comparison; each time is the least of them, on both sides")


def _seed_and_report(experiment: argparse.ArgumentParser) -> None:
    experiment.add_argument("--seed", type=int, default=0, help="seed of every random choice")
    experiment.add_argument("--report", type=Path,
                            help="write the figures as JSON to this file")


def bench(argv: list[str]) -> int:
    ns = _parser().parse_args(argv)
    from rosie_cli.faces.bench import bench_fill, bench_moves
    from rosie_cli.faces.render import make_console
    from rosie_cli.tasks.innate.base import AgentVariant

    if ns.experiment == "scale":
        from rosie_cli.faces.scale_report import bench_scale
        bench_scale(ns.seed, ns.report, out=make_console(sys.stdout), quick=ns.quick,
                    repeat=ns.repeat)
        return 0
    if ns.experiment == "anchoring":
        from rosie_cli.faces.anchoring_report import bench_anchoring
        bench_anchoring(ns.seed, ns.report, out=make_console(sys.stdout))
        return 0
    if ns.experiment == "guard":
        from rosie_cli.faces.guard_report import bench_guard
        return 0 if bench_guard(ns.seed, ns.report, out=make_console(sys.stdout)) else 1
    if ns.experiment == "modifiers":
        from rosie_cli.faces.modifiers_report import bench_modifiers
        return 0 if bench_modifiers(ns.seed, ns.report, out=make_console(sys.stdout)) else 1
    if ns.experiment == "fill":
        agents = ("1", "2", "3") if ns.agent == "all" else (ns.agent,)
        bench_fill(agents, ns.seed, ns.report, out=make_console(sys.stdout))
        return 0
    names = ("normal", "strict") if ns.agent == "both" else (ns.agent,)
    bench_moves([AgentVariant(name) for name in names], ns.n, ns.seed, ns.report,
                out=make_console(sys.stdout), err=make_console(sys.stderr))
    return 0


def _at_least_one(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value
