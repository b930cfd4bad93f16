"""People hold several things, and the robot takes what a person holds only when told to: the
instructed pick-up, or a task about that very thing (its argument, or named by its goal);
planning for anything else never takes it from them."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.events import AgentSaid, TaskStarted
from rosie_cli.memory.facts import SELF, Fact, State, fact
from rosie_cli.memory.procedural import RuleKind
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.innate.base import AgentVariant, build_rules
from rosie_cli.tasks.innate.manipulation import PICK_UP


@pytest.fixture
def office() -> Iterator[Session]:
    s = Session(SessionConfig(world="office", seed=0))
    yield s
    s.close()


def run(session: Session, *lines: str) -> list[object]:
    events: list[object] = []
    for line in lines:
        events += session.say(line)
    return events


def said(events: list[object]) -> list[str]:
    return [e.text for e in events if isinstance(e, AgentSaid)]


def started(events: list[object]) -> list[str]:
    return [e.label.split("(")[0] for e in events if isinstance(e, TaskStarted)]


def holding(session: Session) -> set[str]:
    return {f for f in session.sim.facts() if f.startswith("holding(")}


GIVE_MARY_TWO = ("Pick up the apple.", "Give the apple to Mary.",
                 "Pick up the soda.", "Give the soda to Mary.")


def test_a_person_is_given_two_things(office: Session) -> None:
    events = run(office, *GIVE_MARY_TWO)
    assert said(events).count("I'm ready for a new task.") == 4
    assert holding(office) == {"holding(mary1,apple1)", "holding(mary1,soda1)"}
    memory = office.agent.memory
    mary = memory.by_anchor("mary1")
    assert mary is not None
    believed = {f.args[1] for f in memory.state().named("holding") if f.args[0] == mary.handle}
    assert len(believed) == 2


def test_told_to_pick_it_up_the_robot_goes_to_her_and_takes_it(office: Session) -> None:
    run(office, *GIVE_MARY_TWO, "Go to the copy room.")
    events = run(office, "Pick up the apple.")
    assert said(events) == ["I'm ready for a new task."]
    assert "approach1" in started(events)
    facts = set(office.sim.facts())
    assert "grabbed(apple1)" in facts
    assert holding(office) == {"holding(mary1,soda1)"}  # she keeps the soda
    memory = office.agent.memory
    apple = memory.by_anchor("apple1")
    assert apple is not None
    assert not any(f.args[1] == apple.handle for f in memory.state().named("holding"))


def test_giving_it_to_someone_else_takes_it_from_her(office: Session) -> None:
    run(office, "Pick up the apple.", "Give the apple to Mary.", "Go to Bob's office.")
    events = run(office, "Give the apple to Bob.")
    assert said(events) == ["I'm ready for a new task."]
    assert "pick-up1" in started(events)
    assert holding(office) == {"holding(bob1,apple1)"}


# ------------------------------------------------------------ the proposal rules themselves

BASE = State([fact("grabbable", "s"), fact("not-grabbed", "s"), fact("confirmed", "s"),
              fact("not-holding-object", SELF), fact("person", "m"), fact("person", "b")])
HELD = fact("holding", "m", "s")


def proposed(*extra: Fact, variant: AgentVariant = AgentVariant.NORMAL) -> bool:
    """Whether some pick-up task proposal proposes picking up ``s`` in BASE plus ``extra``."""
    state = State([*BASE, *extra])
    rules = [r for r in build_rules(PICK_UP, variant) if r.kind is RuleKind.TASK_PROPOSAL]
    return any(b.get("?o") == "s" for r in rules for b in r.matches(state))


def test_planning_picks_up_what_nobody_holds() -> None:
    assert proposed()
    assert proposed(Fact("^goal", ("holding", "b", "d")))


@pytest.mark.parametrize("context", [
    Fact("^goal", ("holding", "b", "d")),  # serving Bob something imagined that fits
    Fact("^goal", ("on", "x", "t")),  # a goal about something else
    Fact("^arg1", ("x",)),
    Fact("^goal", ("holding", "m", "x")),
])
def test_planning_for_another_goal_never_takes_it_from_her(context: Fact) -> None:
    assert not proposed(HELD)
    assert not proposed(HELD, context)


@pytest.mark.parametrize("context", [
    Fact("^arg1", ("s",)),  # give1(s, to b), move1(s, ...)
    Fact("^goal", ("grabbed", "s")),
    Fact("^goal", ("on", "s", "t")),
    Fact("^goal", ("holding", "b", "s")),
])
@pytest.mark.parametrize("variant", list(AgentVariant))
def test_a_task_about_that_very_thing_may_take_it(context: Fact, variant: AgentVariant) -> None:
    extra = (fact("visible", "s"), fact("reachable", "s"))
    assert proposed(HELD, context, *extra, variant=variant)
