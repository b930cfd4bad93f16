"""The agent's planning problems written as PDDL (``tasks/planner/pddl.py``) and solved by
pyperplan (a test dependency): its breadth-first plans are as long as the agent's.

The problems are the ones the agent actually searches while running golden transcripts,
caught at the search registry (``faces/scale_planner.capture``). A representative subset
(``SCRIPTS``: the kitchen's move and store, store by recall, branches, fill, the loop over
plates, deliver in the office, the barracks' fetch and guard) keeps this under a minute. Run
over every transcript (``bench/planner_vs_pyperplan.py --all``), every problem exported agrees
as well; not exported are the negative goals of clear-table (refused), and the searches over
budget and the largest of serve and office/words (past 3,000 states within their depth).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from rosie_cli.errors import ExportError
from rosie_cli.faces.cli import main
from rosie_cli.faces.scale_planner import ROOT, SCRIPTS, compare, searched_in, solve
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, match
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.planner import Grounding, Outcome, Problem, Step
from rosie_cli.tasks.planner.pddl import export, searched_depth
from rosie_cli.tasks.tcn import GoalMode

CHECKED = (*SCRIPTS, "barracks/fetch.script")
NAME = re.compile(r"[a-z][a-z0-9-]*")


@pytest.mark.parametrize("script", CHECKED)
def test_pyperplan_finds_plans_as_long_as_the_agents(script: str) -> None:
    found = [s for s in searched_in(ROOT / script) if s.result.outcome is Outcome.FOUND]
    assert found
    for number, searched in enumerate(found, start=1):
        problem, result = searched.problem, searched.result
        pddl = export(problem, f"p{number}", searched_depth(result, problem))
        assert pddl.ground.differing == 0  # the agent's own transitions, state by state
        solved = solve(pddl)
        assert solved.plan is not None, pddl.problem
        steps = [pddl.ops[name] for name in solved.plan if name in pddl.ops]
        assert len(solved.plan) - pddl.goal_steps == len(result.plan), (steps, result.plan)
        assert all(name in pddl.ops for name in solved.plan[:len(result.plan)])


def test_a_problem_without_a_plan_within_its_bound_has_none_in_pyperplan_either() -> None:
    """Grounded within one step, the first move problem (two steps for the agent) has no plan:
    the export holds no more than the agent's models allow in that bound. (The transcripts'
    searches that run out of states are in serve, too slow to run here.)"""
    searched = searched_in(ROOT / "move.script")[0]
    assert len(searched.result.plan) == 2
    assert solve(export(searched.problem, "bound", depth=1)).plan is None


def test_export_is_deterministic_and_names_are_pddl() -> None:
    searched = searched_in(ROOT / "store.script")[0]
    depth = searched_depth(searched.result, searched.problem)
    first = export(searched.problem, "store", depth)
    second = export(searched.problem, "store", depth)
    assert (first.domain, first.problem) == (second.domain, second.problem)
    actions = re.findall(r"\(:action (\S+)", first.domain)
    assert actions and len(set(actions)) == len(actions)
    assert all(NAME.fullmatch(a) for a in actions)
    assert "^" not in first.domain + first.problem and "?" not in first.problem


def test_negative_goals_are_refused_with_a_reason() -> None:
    avoid = [s for s in searched_in(ROOT / "clear-table.script")
             if s.problem.grounding is not None
             and s.problem.grounding.mode is GoalMode.AVOID]
    assert avoid
    with pytest.raises(ExportError, match="negative goal"):
        export(avoid[0].problem, "clear")


def test_no_planning_problem_before_a_search() -> None:
    session = Session(SessionConfig())
    try:
        with pytest.raises(ExportError, match="no planning problem yet"):
            session.pddl()
    finally:
        session.close()


def test_rosie_export_pddl_writes_files_pyperplan_solves(tmp_path: Path,
                                                         capsys: pytest.CaptureFixture[str]
                                                         ) -> None:
    assert main(["export", "pddl", str(ROOT / "store.script"), "--dir", str(tmp_path)]) == 0
    assert "Wrote the last planning problem" in capsys.readouterr().out
    domain, problem = (tmp_path / "domain.pddl").read_text(), (tmp_path / "problem.pddl")
    assert domain.count("(:action ") >= 1 and "(:goal" in problem.read_text()
    assert main(["export", "pddl", str(ROOT / "store.script"), "--domain",
                 str(tmp_path / "d.pddl"), "--problem", str(tmp_path / "d.pddl")]) == 2


def test_rosie_export_pddl_without_a_search_says_so(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "look.script"
    script.write_text("Scan.\n", encoding="utf-8")
    assert main(["export", "pddl", str(script), "--dir", str(tmp_path)]) == 2
    assert "there is no planning problem yet" in capsys.readouterr().err
    assert not (tmp_path / "domain.pddl").exists()


def test_compare_gives_the_figures_rosie_bench_scale_reports() -> None:
    rows = compare(("store.script",))
    keys = {"problem", "states", "per_state_us", "pyperplan_states", "pyperplan_per_state_us",
            "plan_length", "pyperplan_plan_length", "prepared_us", "pyperplan_grounding_us"}
    assert rows and all(keys <= set(r) for r in rows)
    assert all(float(str(r["prepared_us"])) > 0 and float(str(r["pyperplan_grounding_us"])) > 0
               for r in rows)
    assert all(r["plan_length"] == r["pyperplan_plan_length"] for r in rows)
    again = compare(("store.script",), repeat=2)
    fixed = ("problem", "states", "pyperplan_states", "plan_length", "pyperplan_plan_length")
    assert [[r[k] for k in fixed] for r in again] == [[r[k] for k in fixed] for r in rows]


def test_repeated_runs_keep_the_least_time_of_each_side() -> None:
    from rosie_cli.faces.scale_planner import _least

    row: dict[str, object] = {"per_state_us": 80.0, "pyperplan_per_state_us": 8.0,
                              "prepared_us": 500.0, "pyperplan_grounding_us": None,
                              "states": 2}
    _least(row, {"per_state_us": 70.0, "pyperplan_per_state_us": 9.0, "prepared_us": None,
                 "pyperplan_grounding_us": 60.0, "states": 3})
    assert row == {"per_state_us": 70.0, "pyperplan_per_state_us": 8.0, "prepared_us": 500.0,
                   "pyperplan_grounding_us": None, "states": 2}


def _fact(text: str) -> Fact:
    name, _, rest = text.partition("(")
    return Fact(name, tuple(a.strip() for a in rest.rstrip(")").split(",") if a.strip()))


def test_a_goal_with_an_imagined_argument_holds_for_any_thing_that_fits() -> None:
    """Give Alice any drink (the one she will want): holding one of two drinks is the goal,
    one step away for the soda, two for the juice (fetch it, then give it). pyperplan's plan
    is the agent's one step plus the step that says the goal holds."""
    start = State([_fact("drink(soda)"), _fact("drink(juice)"), _fact("here(soda)")])

    def steps(state: State) -> list[Step]:
        out = []
        for thing in ("soda", "juice"):
            here, holds = _fact(f"here({thing})"), _fact(f"holds({thing})")
            op = Op("give1" if here in state else "fetch1", (Arg("arg1", thing),))
            if here in state:  # give it: it was here, now she holds it
                child = state.changed(add=(holds,), delete=(here,))
                out.append(Step(op, child, (here,), (), (holds,), (here,)))
            elif holds not in state:  # fetch it: neither here nor held yet
                child = state.changed(add=(here,))
                out.append(Step(op, child, (), ((here,), (holds,)), (here,), ()))
        return out

    pattern = Condition((_fact("holds(?g1)"), _fact("drink(?g1)")))
    problem = Problem(start, (_fact("holds(?g1)"),),
                      lambda s: [(x.op, x.child) for x in steps(s)],
                      test=lambda s: any(True for _ in match(pattern, s)),
                      grounding=Grounding(steps, GoalMode.ACHIEVE, pattern, 3))
    pddl = export(problem, "give")
    assert pddl.goal_steps == 1 and len(pddl.ground.goals) == 2
    solved = solve(pddl)
    assert solved.plan is not None
    assert [pddl.ops.get(n, n) for n in solved.plan] == ["give1(soda)", "reach-goal-2"]
