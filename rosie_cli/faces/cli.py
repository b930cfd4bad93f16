"""The ``rosie`` command: the REPL, ``run``, ``dump``, ``diff`` and ``bench``.

    rosie [--world W] [--knowledge FILE] [--seed N] [--agent normal|strict|button-model]
    rosie run SCRIPT... [--world W] [--knowledge FILE] [--report FILE.json] [--check GOLDEN]
    rosie dump [FILE | --knowledge FILE] [--format text|json | --graph TASK]
    rosie diff A B
    rosie export pddl SCRIPT... [--world W] [--dir DIR] [--domain FILE] [--problem FILE]
    rosie bench moves [--n 100] [--seed S] [--agent normal|strict|both] [--report FILE.json]
    rosie bench fill [--seed S] [--agent 1|2|3|all] [--report FILE.json]
    rosie bench modifiers [--seed S] [--report FILE.json]
    rosie bench guard [--seed S] [--report FILE.json]
    rosie bench anchoring [--seed S] [--report FILE.json]
    rosie bench scale [--quick] [--seed S] [--report FILE.json]

Only this module (and the REPL) catch rosie_cli's errors; they print the message and exit 2.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from rosie_cli import __version__
from rosie_cli.errors import FileProblem, RosieError
from rosie_cli.faces.bench_cli import bench

if TYPE_CHECKING:
    from rosie_cli.memory.persistence import Knowledge
    from rosie_cli.session import Session

SUBCOMMANDS = ("run", "dump", "diff", "export", "bench")


#: The agent variants (``AgentVariant`` of tasks/innate/base.py; tests/faces check they
#: agree), named here so that ``--help`` needs no import of the agent.
AGENTS = ("normal", "strict", "button-model", "no-subgoals", "A1", "A2", "A3", "A4")
AGENT_HELP = ("normal: innate preconditions need things confirmed (ch. 7.5; agent 2 of "
              "ch. 8.4.2); strict: also visible and reachable (ch. 7.5); button-model: also "
              "knows what the water cooler's button does (ch. 8.4.2, agent 1); no-subgoals: a "
              "subtask it cannot explain is not learned as a procedural subgoal (agent 3); "
              "A1-A4: the anchoring agents of ch. 5.4 (perception only; + action knowledge; "
              "+ object "
              "permanence; + segmentation reasoning = every other agent)")


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    try:
        if args and args[0] in SUBCOMMANDS:
            command, rest = args[0], args[1:]
            return _COMMANDS[command](rest)
        return _repl(args)
    except RosieError as error:
        message = error.located() if isinstance(error, FileProblem) else error.message
        sys.stderr.write(f"rosie: {message}\n")
        if error.hint:
            sys.stderr.write(f"  {error.hint}\n")
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        # the reader went away (``rosie run ... | head``): a normal end, without the error
        # Python would report when it flushes stdout at exit
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0


def _session_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--world", help="a built-in world name or a world file "
                        "(.world native, .info Rosie map); default: the kitchen")
    parser.add_argument("--knowledge", type=Path, help="knowledge file: loaded if it exists, "
                        "saved at the end")
    parser.add_argument("--seed", type=int, default=0, help="seed of every random choice")
    parser.add_argument("--agent", choices=AGENTS, default="normal", help=AGENT_HELP)
    parser.add_argument("--perception", choices=("exact", "noisy"), default=None,
                        help="exact: every thing seen as itself; noisy: a tracker with "
                        "segmentation and tracking errors (ch. 5.2); default: the world's")
    parser.add_argument("--search", choices=SEARCH_NAMES, default="iddfs",
                        help="how the agent plans when it is stuck: iddfs, iterative "
                        "deepening (the dissertation's, ch. 6.3.3); astar, A* with a relaxed "
                        "look-ahead (fewer states on large problems); the same plan lengths")


#: the searches of the planner's registry (tasks/planner, SEARCHES), named here so that
#: parsing the command line imports no planner
SEARCH_NAMES = ("iddfs", "astar")


def _session(ns: argparse.Namespace) -> Session:
    from rosie_cli.session import Session, SessionConfig
    from rosie_cli.tasks.execution.runtime import AgentConfig
    from rosie_cli.tasks.innate.base import AgentVariant
    from rosie_cli.world.spec import PerceptionModel

    config = SessionConfig(ns.world, ns.knowledge, ns.seed,
                           AgentConfig(variant=AgentVariant(ns.agent), search=ns.search),
                           PerceptionModel(ns.perception) if ns.perception else None)
    return Session(config)


def _repl(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(
        prog="rosie", description="Teach a simulated robot new tasks in restricted English.",
        epilog="Subcommands: rosie run SCRIPT..., rosie dump, rosie diff A B, "
               "rosie export pddl SCRIPT..., rosie bench moves (rosie SUBCOMMAND --help).")
    _session_options(parser)
    parser.add_argument("--version", action="version", version=f"rosie_cli {__version__}")
    ns = parser.parse_args(argv)
    from rosie_cli.faces.render import make_console
    from rosie_cli.faces.repl.app import run_repl

    session = _session(ns)
    try:
        return run_repl(session, make_console(), knowledge=ns.knowledge, history_path=None)
    finally:
        session.close()


def _run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="rosie run", description="Run scripts, print the "
                                     "trace; optionally check it against a golden trace.")
    parser.add_argument("scripts", nargs="+", type=Path)
    _session_options(parser)
    parser.add_argument("--report", type=Path, help="write outcomes as JSON to this file")
    parser.add_argument("--check", type=Path, metavar="GOLDEN",
                        help="compare the trace with a golden trace; exit 1 if they differ")
    parser.add_argument("--verbose", action="store_true", help="also print ### lines "
                        "(rules learned, searches)")
    ns = parser.parse_args(argv)
    from rosie_cli.faces.interrupt import interruptible
    from rosie_cli.faces.script import ScriptRunner, read_script

    scripts = [(path, read_script(path)) for path in ns.scripts]
    session = _session(ns)
    try:
        runner = ScriptRunner(session, ns.verbose, sink=_print_line, errors=_print_error)
        with interruptible(session) as pressed:
            for path, lines in scripts:
                if len(scripts) > 1:
                    runner.trace.append(f"# script {path}")
                    sys.stdout.write(f"# script {path}\n")
                runner.run(lines, source=str(path), halted=pressed.is_set)
        if ns.knowledge is not None:
            session.save(ns.knowledge)
        if ns.report is not None:
            _write_report(ns.report, {"trace": runner.trace, **session.outcome()})
        if pressed.is_set():
            sys.stderr.write("rosie: interrupted (Ctrl-C); what was learned until then is "
                             "kept\n")
            return 130
        if ns.check is not None:
            return _checked(runner.trace, ns.check)
        return 0
    finally:
        session.close()


def _checked(trace_lines: list[str], golden: Path) -> int:
    """``--check``: the differences (coloured on a terminal) and exit 1, or one line."""
    from rosie_cli.faces.script import check, significant_count

    differences = check(trace_lines, golden)
    if not differences:
        sys.stderr.write(f"rosie: trace matches golden ({significant_count(golden)} lines)\n")
        return 0
    if sys.stdout.isatty():
        from rosie_cli.faces.render import make_console, styled_diff

        make_console().print(styled_diff(differences))
    else:
        sys.stdout.write("\n".join(differences) + "\n")
    sys.stderr.write(f"rosie: the trace differs from {golden}\n")
    return 1


def _print_line(text: str) -> None:
    sys.stdout.write(text + "\n")


def _print_error(text: str) -> None:
    sys.stderr.write(f"rosie: {text}\n")


def _write_report(path: Path, report: dict[str, object]) -> None:
    from rosie_cli.errors import UsageError

    try:
        path.write_text(json.dumps(report, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    except OSError as error:
        raise UsageError(f"cannot write the report {path}: {error.strerror}") from None


def _dump(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="rosie dump", description="Print learned knowledge "
                                     "(without a knowledge file: the innate knowledge).")
    parser.add_argument("file", type=Path, nargs="?", metavar="KNOWLEDGE",
                        help="the knowledge file (the same as --knowledge)")
    parser.add_argument("--knowledge", type=Path)
    parser.add_argument("--format", choices=("text", "json"), default="text")
    parser.add_argument("--graph", metavar="TASK", help="draw TASK's goal graph (boxes and "
                        "arrows, as :graph in the REPL) instead")
    parser.add_argument("--agent", choices=AGENTS, default="normal",
                        help="whose innate knowledge to show without --knowledge")
    ns = parser.parse_args(argv)
    from rosie_cli.errors import UsageError
    from rosie_cli.faces.dump import dump_text
    from rosie_cli.memory.persistence import load_knowledge

    if ns.file is not None and ns.knowledge is not None and ns.file != ns.knowledge:
        raise UsageError("give the knowledge file once: rosie dump FILE")
    path = ns.file or ns.knowledge
    knowledge = load_knowledge(path) if path else _innate(ns.agent)
    if ns.graph is not None:
        return _draw_graph(knowledge, ns.graph)
    sys.stdout.write(knowledge.to_json() if ns.format == "json" else dump_text(knowledge))
    return 0


def _draw_graph(knowledge: Knowledge, name: str) -> int:
    """``rosie dump --graph TASK``: the goal graph of a task (by handle or word) drawn."""
    from rosie_cli.errors import UsageError
    from rosie_cli.faces.graph import goal_graph
    from rosie_cli.faces.render import make_console

    tcns = [knowledge.tcn(handle) for handle in sorted(knowledge.tasks)]
    key = name.strip().lower()
    found = next((t for t in tcns if t.handle == key), None) or \
        next((t for t in tcns if t.word == key), None)
    if found is None:
        known = ", ".join(sorted(t.word for t in tcns))
        raise UsageError(f"I know no task called {name!r}.", hint=f"Tasks: {known}")
    make_console().print(goal_graph(found))
    return 0


def _innate(variant: str) -> Knowledge:
    from rosie_cli.memory.persistence import Knowledge
    from rosie_cli.tasks.innate import INNATE_TASKS
    from rosie_cli.tasks.innate.base import AgentVariant, build_rules, build_tcn

    rules = [r for t in INNATE_TASKS for r in build_rules(t, AgentVariant(variant))]
    tasks = {t.handle: build_tcn(t).to_data() for t in INNATE_TASKS}
    return Knowledge(tasks, rules, variant)


def _diff(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="rosie diff", description="What differs between "
                                     "two knowledge files, as knowledge changes. Exit 1 if "
                                     "they differ.")
    parser.add_argument("a", type=Path)
    parser.add_argument("b", type=Path)
    ns = parser.parse_args(argv)
    from rosie_cli.faces.dump import diff
    from rosie_cli.memory.persistence import load_knowledge

    changes = diff(load_knowledge(ns.a), load_knowledge(ns.b))
    if not changes:
        sys.stdout.write("no differences in learned knowledge\n")
        return 0
    sys.stdout.write("\n".join(changes) + "\n")
    return 1


def _export(argv: list[str]) -> int:
    """``rosie export pddl SCRIPT...``: run the scripts, write the last planning problem."""
    from rosie_cli.faces.export import export_parser, summary, write_pddl

    common = argparse.ArgumentParser(add_help=False)
    _session_options(common)
    ns = export_parser(common).parse_args(argv)
    from rosie_cli.faces.script import ScriptRunner, read_script

    scripts = [(path, read_script(path)) for path in ns.scripts]
    session = _session(ns)
    try:
        runner = ScriptRunner(session, errors=_print_error)
        for path, lines in scripts:
            runner.run(lines, source=str(path))
        if ns.knowledge is not None:
            session.save(ns.knowledge)
        pddl = session.pddl()
        written = write_pddl(pddl, ns.dir, ns.domain, ns.problem)
        sys.stdout.write(summary(pddl, written) + "\n")
        return 0
    finally:
        session.close()


_COMMANDS = {"run": _run, "dump": _dump, "diff": _diff, "export": _export,
             "bench": bench}
