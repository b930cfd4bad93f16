"""Condition forms of conditional steps (ch. 9.4, Table 9.4): what kind of thing something is
("if Mary is a person", "if the drink is water"), where the robot is ("if you are in the
kitchen"), and several conditions joined by "and". A conditional step is learned with its
conditions, and done now only when they hold."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import CURRENT, Conditional
from rosie_cli.grammar.parser import SentenceParser
from rosie_cli.session import Session, SessionConfig
from tests.events import started


@pytest.fixture
def serving() -> Iterator[Session]:
    made = Session(SessionConfig(world="office"))
    made.say("Serve Mary.")
    made.say("The goal is that Mary is holding the desired drink.")
    assert made.waiting  # "What do I do next for serve?"
    yield made
    made.close()


@pytest.mark.parametrize(("sentence", "names"), [
    ("If the cup is a utensil then pick up the cup.", ["utensil"]),
    ("If the drink is water then scan.", ["water"]),
    ("If you are in the kitchen then scan.", [CURRENT]),
    ("If the fridge is closed and the cup is on the table, then open the fridge.",
     ["closed", "on"]),
    ("If you're in the kitchen and there is a preferred drink then scan.",
     [CURRENT, "exists"]),
])
def test_condition_forms_parse(sentence: str, names: list[str]) -> None:
    message = SentenceParser(Lexicon.load()).parse(sentence)
    assert isinstance(message, Conditional)
    assert [c.name for c in message.conditions] == names


def test_conditions_that_hold_make_the_step_now_and_are_learned(serving: Session) -> None:
    events = serving.say("If you are in the kitchen and Mary is a person, then scan.")
    assert "scan1()" in started(events)
    serve = serving.tcn("serve")
    (node, _), = [(n, op) for n, op in serve.subtasks() if op.task == "scan1"]
    names = {f.name for f in serve.subtask_condition(node)}
    assert names == {CURRENT, "person"}


def test_a_condition_that_does_not_hold_is_learned_for_later(serving: Session) -> None:
    events = serving.say("If you are in the main office then scan.")
    assert "scan1()" not in started(events)
    assert [e.text for e in events if isinstance(e, AgentSaid)][0] == "Okay."


def test_what_a_thing_is_is_not_a_statement(serving: Session) -> None:
    with pytest.raises(InputError):
        serving.say("The cup is a utensil.")
    assert serving.waiting
