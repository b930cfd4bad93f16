"""Forget and Undo (issue 15): knowledge put back exactly, and what cannot be forgotten."""

from __future__ import annotations

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid
from rosie_cli.session import Session, SessionConfig

MOVE = ("Move the fork onto the table.", "The goal is that the fork is on the table.",
        "You are done.")
STORE = ("Store the soda.",
         "The only goal is that the soda is in the fridge and the fridge is closed.")


@pytest.fixture()
def session() -> Session:
    s = Session(SessionConfig())
    yield s
    s.close()


def dump(session: Session) -> str:
    return session.knowledge().to_json()


def test_undo_puts_back_exactly_what_was_known(session: Session) -> None:
    for line in MOVE:
        session.say(line)
    before = dump(session)
    for line in STORE:
        session.say(line)
    assert dump(session) != before
    session.say("Undo.")  # the goal of store ("Store the soda." alone taught nothing)
    assert dump(session) == before
    assert "move" in dump(session)


def test_forget_asks_then_forgets_the_task_and_its_rules(session: Session) -> None:
    for line in MOVE:
        session.say(line)
    rules = len(session.agent.rules_about("move1"))
    learned = len(session.agent.rules.learned())
    assert rules > 0
    said = session.say("Forget move.")
    assert any(isinstance(e, AgentSaid) and f"the {rules} rules" in e.text for e in said)
    session.say("No.")
    assert len(session.agent.rules.learned()) == learned
    session.say("Forget move.")
    session.say("Yes.")
    assert session.agent.rules_about("move1") == [] and "move1" not in session.agent.tcns
    assert len(session.agent.rules.learned()) == learned - rules
    session.say("Undo.")
    assert len(session.agent.rules.learned()) == learned and "move1" in session.agent.tcns


@pytest.mark.parametrize("line", ["Forget pick up.", "Forget polish.", "Undo."])
def test_what_cannot_be_forgotten_or_undone_is_a_clear_message(session: Session,
                                                               line: str) -> None:
    with pytest.raises(InputError):
        session.say(line)
    assert session.agent.tcns  # nothing lost
