"""``rosie export pddl`` and ``:pddl``: the agent's last planning problem written as PDDL files.

    rosie export pddl SCRIPT... [--world W] [--knowledge FILE] [--seed N] [--agent A]
                      [--dir DIR] [--domain FILE] [--problem FILE]

The scripts are run (quietly) and the last problem the agent searched is written: the domain
to ``DIR/domain.pddl`` and the problem to ``DIR/problem.pddl`` (``DIR`` is the current
directory unless given; ``--domain``/``--problem`` name either file). The translation is
``tasks/planner/pddl.py``; this module only does the files.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rosie_cli.errors import UsageError
from rosie_cli.tasks.planner.pddl import Pddl

DOMAIN = "domain.pddl"
PROBLEM = "problem.pddl"


def write_pddl(pddl: Pddl, directory: Path | None = None, domain: Path | None = None,
               problem: Path | None = None) -> tuple[Path, Path]:
    """Write the domain and problem files; the paths written."""
    where = directory if directory is not None else Path(".")
    targets = (domain or where / DOMAIN, problem or where / PROBLEM)
    if targets[0].resolve() == targets[1].resolve():
        raise UsageError(f"the domain and the problem would both be written to {targets[0]}")
    for target, text in zip(targets, (pddl.domain, pddl.problem), strict=True):
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(text, encoding="utf-8")
        except OSError as error:
            raise UsageError(f"cannot write {target}: {error.strerror}") from None
    return targets


def summary(pddl: Pddl, written: tuple[Path, Path]) -> str:
    """What was written, in a line."""
    ground = pddl.ground
    more = "" if ground.complete else " (not expanded past that)"
    return (f"Wrote the last planning problem to {written[0]} and {written[1]}: "
            f"{len(ground.actions)} actions, {ground.states} states reachable within "
            f"{ground.depth} steps{more}.")


def export_parser(session_options: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="rosie export",
        description="Run scripts, then write the last planning problem the agent searched "
                    "(its action models, belief state and goal) for other programs.")
    formats = parser.add_subparsers(dest="format", required=True, metavar="FORMAT")
    pddl = formats.add_parser("pddl", parents=[session_options], help="PDDL (STRIPS): a "
                              "domain and a problem file any PDDL planner can solve")
    pddl.add_argument("scripts", nargs="+", type=Path, help="scripts to run first")
    pddl.add_argument("--dir", type=Path, default=None, metavar="DIR",
                      help=f"write {DOMAIN} and {PROBLEM} there (default: here)")
    pddl.add_argument("--domain", type=Path, metavar="FILE", help="the domain file instead")
    pddl.add_argument("--problem", type=Path, metavar="FILE", help="the problem file instead")
    return parser
