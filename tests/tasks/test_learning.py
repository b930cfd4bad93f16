"""Learning by explanation on the real world: rules learned once are used next time, and they
test only what the explanation used, so they transfer to other objects and relations."""

from __future__ import annotations

import re

from rosie_cli.events import AgentSaid, Event, Searched, TaskStarted
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.innate.base import AgentVariant

TEACH = ["Move the fork onto the table.", "The only goal is that the fork is on the table."]


def run(session: Session, lines: list[str]) -> list[Event]:
    events: list[Event] = []
    for line in lines:
        events += session.say(line)
    return events


def questions(events: list[Event]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid) and e.question is not None]


def searches(events: list[Event]) -> list[Searched]:
    return [e for e in events if isinstance(e, Searched)]


def test_teaching_asks_once_then_plans(session: Session) -> None:
    events = run(session, TEACH)
    assert questions(events) == ["What is the next goal or subtask of move?"]
    assert searches(events), "the first time, the agent plans with action models"
    assert "on(fork1,table1)" in session.sim.facts()


def test_taught_once_runs_with_other_objects_without_search_or_questions(
        session: Session) -> None:
    run(session, TEACH)
    events = run(session, ["Move the apple onto the counter."])
    assert questions(events) == []
    assert searches(events) == []
    assert "on(apple1,counter1)" in session.sim.facts()


def test_other_relations_need_one_search_then_none(session: Session) -> None:
    run(session, TEACH)
    first = run(session, ["Move the fork into the drawer."])
    assert questions(first) == [] and "in(fork1,drawer1)" in session.sim.facts()
    second = run(session, ["Move the mug into the fridge."])
    assert questions(second) == [] and searches(second) == []
    assert "in(mug1,fridge1)" in session.sim.facts()
    started = [e.label for e in second if isinstance(e, TaskStarted)]
    assert started[:2] == ["move1(green mug, in1(fridge))", "open1(fridge)"]


def test_learned_policies_are_variablized_and_test_no_irrelevant_facts(
        session: Session) -> None:
    run(session, TEACH)
    policies = [r for r in session.agent.rules.learned() if r.kind is RuleKind.POLICY]
    assert policies
    colors = {"gray", "green", "blue", "red", "white", "yellow"}
    for rule in policies:
        terms = {t for p in rule.condition.positive for t in p.args}
        assert not any(re.fullmatch(r"e\d+", t) for t in terms), rule
        assert not colors & {p.name for p in rule.condition.positive}, rule
        assert rule.op is not None and all(a.value.startswith("?") for a in rule.op.args)
    by_op = {r.op.task: r for r in policies if r.task == "move1" and r.op}
    put = by_op["put-down1"]
    assert put.op is not None and put.op.args[1].relation == "?r"  # any relation
    assert [str(p) for p in put.condition.positive] == ["^goal(?r,?o,?d)"]
    pick = by_op["pick-up1"]
    assert {str(p) for p in pick.condition.positive} == {
        "^goal(on,?o,?d)", "confirmed(?d)", "surface(?d)"}


def test_learned_task_gets_preconditions_and_a_model(session: Session) -> None:
    run(session, TEACH)
    kinds = {r.kind for r in session.agent.rules.learned() if (r.op and r.op.task == "move1")}
    assert {RuleKind.TASK_PROPOSAL, RuleKind.ACTION_MODEL} <= kinds


def test_strict_agent_searches_more_and_deeper() -> None:
    normal = Session(SessionConfig())
    strict = Session(SessionConfig(agent=AgentConfig(variant=AgentVariant.STRICT)))
    script = [*TEACH, "Move the fork into the drawer.", "Move the mug into the fridge."]
    n_events, s_events = run(normal, script), run(strict, script)
    assert questions(s_events) == questions(n_events)
    assert "in(mug1,fridge1)" in strict.sim.facts()
    n_move = [e for e in searches(n_events) if e.task == "move1"]
    s_move = [e for e in searches(s_events) if e.task == "move1"]
    assert max(len(e.plan) for e in s_move) > max(len(e.plan) for e in n_move)
    assert any("approach1" in step for e in s_move for step in e.plan)
    normal.close()
    strict.close()
