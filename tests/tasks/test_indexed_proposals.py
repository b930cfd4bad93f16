"""Proposals matched by task (issue 14): the same proposals, in the same order, as the plain
full match, with many learned tasks; and the same decisions, searches and learning."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rosie_cli.events import Event, Searched
from rosie_cli.faces.rules_scale import ACTIVITY, Generated, generate, kitchen_with, verbs
from rosie_cli.faces.script import ScriptRunner, check, read_script
from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.persistence import Knowledge
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.planner.operators import OperatorSpace

from ..conftest import TRANSCRIPTS


@pytest.fixture(scope="module")
def generated() -> Generated:
    return generate(120)  # the lessons, each at least twice


@pytest.fixture(scope="module")
def world(generated: Generated) -> tuple[Session, list[State]]:
    """A session knowing the generated tasks, and belief states before and after a move."""
    session = Session(SessionConfig())
    generated.install(session)
    states = [session.agent.memory.state()]
    session.say(ACTIVITY[0])
    states.append(session.agent.memory.state())
    return session, states


def _proposed(space: OperatorSpace, state: State, tasks: frozenset[str] | None) -> list[
        tuple[str, str]]:
    return [(str(p.op), p.rule.name) for p in space.proposals(state, tasks)]


def test_generated_knowledge_has_many_tasks_and_rules(generated: Generated) -> None:
    assert generated.tasks > 12 and generated.rules >= 120
    again = generate(120)
    assert again.merged().to_json() == generated.merged().to_json()  # deterministic


def test_new_verbs_are_new_and_distinct() -> None:
    words = verbs(500)
    assert len(set(words)) == 500 and all(w.isalpha() and len(w) == 5 for w in words)


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_proposals_of_some_tasks_are_those_of_the_full_match(
        world: tuple[Session, list[State]], data: st.DataObject) -> None:
    session, states = world
    rules = session.agent.rules
    proposing = sorted({r.op.task for r in rules.of_kind(RuleKind.TASK_PROPOSAL) if r.op} |
                       {r.op.task for r in rules.of_kind(RuleKind.SUBTASK_PROPOSAL) if r.op})
    contexts = sorted({r.task for r in rules.of_kind(RuleKind.SUBTASK_PROPOSAL) if r.task})
    task = data.draw(st.sampled_from(contexts))
    tasks = frozenset(data.draw(st.lists(st.sampled_from(proposing), max_size=6)))
    state = data.draw(st.sampled_from(states))
    things = sorted({f.args[0] for f in state.named("confirmed")})
    context = [Fact("^arg1", (data.draw(st.sampled_from(things)),))]
    state = State(state.facts | set(context))
    space = OperatorSpace(rules, task, None)
    every = _proposed(space, state, None)
    assert _proposed(space, state, tasks) == [p for p in every
                                              if p[0].split("(")[0] in tasks]


#: Transcripts of every kind of learning: goals, negative goals, implicit arguments, branches,
#: loops, procedural subgoals
FULL_MATCH_SCRIPTS = ("move", "discard", "clear-table", "store-branches", "squaredance",
                      "fill-kitchen/fill", "modifiers-kitchen/for-each")


@pytest.mark.parametrize("name", FULL_MATCH_SCRIPTS)
def test_the_full_match_gives_the_golden_trace_too(name: str) -> None:
    """The golden traces are those of the indexed match (tests/test_transcripts.py); the
    plain full match gives them as well."""
    script = TRANSCRIPTS / f"{name}.script"
    world = None if script.parent == TRANSCRIPTS else script.parent.name
    config = SessionConfig(world=world, agent=AgentConfig(match_every_proposal=True))
    session = Session(config)
    try:
        trace = ScriptRunner(session).run(read_script(script))
    finally:
        session.close()
    assert check(trace, script.with_suffix(".trace")) == []


def _events(events: list[Event]) -> list[Event]:
    """Events as the trace compares them: a search's wall time aside."""
    return [dataclasses.replace(e, elapsed_s=0.0) if isinstance(e, Searched) else e
            for e in events]


def test_same_decisions_searches_and_learning_as_the_full_match(generated: Generated) -> None:
    """Doing the activity, then teaching a new task whose search can use the learned ones,
    gives the same events (searches, states expanded, rules learned) either way."""
    lines = [*ACTIVITY, "Wug the fork onto the table.", "Yes.",
             "The only goal is that the fork is on the table.", "Wug the spoon onto the table."]
    runs = []
    for every in (False, True):
        session = Session(SessionConfig(agent=AgentConfig(match_every_proposal=every)))
        generated.install(session)
        events: list[Event] = []
        for line in lines:
            events += session.say(line)
        runs.append((_events(events), Knowledge.of(session.agent).to_json()))
        session.sim.close()
    assert any(isinstance(e, Searched) for e in runs[0][0])
    assert runs[0] == runs[1]


def test_a_longer_kitchen_holds_the_blocks_added(tmp_path: Path) -> None:
    path = tmp_path / "kitchen-30.world"
    path.write_text(kitchen_with(30), encoding="utf-8")
    session = Session(SessionConfig(world=str(path)))
    seen = {f.args[0] for f in session.agent.memory.state().named("block")}
    session.sim.close()
    assert 10 < len(seen) <= 30
