"""The guard demonstration's prior knowledge (ch. 10.1, Fig. 10.3) and the barracks' words: a
command whose argument is a clause ("Ensure a sentry is present."), its conditional end edge
and procedural steps, the innate lock task with the world, things removed and moved at run
time, and a new verb that is close only to a word of another class."""

from __future__ import annotations

import pytest

from rosie_cli.errors import UnknownWordError
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.messages import NewVerb
from rosie_cli.grammar.parser import SentenceParser
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import START, TERMINAL
from tests.events import said, started

ENSURE_STEPS = (
    "Remember the current location as the starting location.",
    "Find the CO.",
    "Describe the dispatcher.",
    'Say "is not present".',
    "Describe the starting location.",
    "Go to the starting location.",
    "You are done.",
)


@pytest.fixture
def barracks() -> Session:
    return Session(SessionConfig(world="barracks"))


def _believed(session: Session, word: str) -> list[tuple[str, ...]]:
    return [b.properties for b in session.beliefs() if word in b.properties]


def test_a_close_word_of_another_class_does_not_block_a_new_verb() -> None:
    parser = SentenceParser(Lexicon.load())
    assert isinstance(parser.readings("Bsure the fork.")[0], NewVerb)  # close to "sure"
    with pytest.raises(UnknownWordError) as error:
        parser.readings("Moev the fork.")  # close to the verb "move": a typo
    assert "move" in error.value.hint


def test_ensure_is_a_conditional_end_then_steps(barracks: Session) -> None:
    barracks.say("Go to the eastern sentry-post.")
    barracks.say("Scan until a sentry is visible.")
    assert "ensure1(present1(sentry))" in started(barracks.say("Ensure a sentry is present."))
    barracks.say("If a sentry is present, then finish the task.")
    assert not barracks.waiting
    ensure = barracks.tcn("ensure")
    # present: believed in the room the robot is in (not only in view now)
    assert ensure.successors(START) == [(TERMINAL, ["in($2,?here)", "current(?here)"])]
    barracks.experiment("!remove dispatcher1")
    barracks.say("Go to the motorpool.")
    barracks.say("Ensure a dispatcher is present.")
    assert barracks.waiting  # the edge does not hold: the steps are asked for
    for line in ENSURE_STEPS:
        barracks.say(line)
    assert not barracks.waiting
    edges = barracks.tcn("ensure").successors(START)
    assert (TERMINAL, ["in($2,?here)", "current(?here)"]) in edges and len(edges) == 2
    barracks.say("Go to the messhall.")
    events = barracks.say("Ensure a sentry is present.")  # none here: the steps, no question
    assert not barracks.waiting
    assert started(events)[1] == "scan1()"  # it looks around the messhall before deciding
    assert "is not present" in said(events)
    assert "find1(co)" in started(events)


def test_lock_the_vehicle_is_perceived_locked(barracks: Session) -> None:
    barracks.say("Go to the motorpool.")
    assert "lock1(green truck)" in started(barracks.say("Lock the vehicle."))
    assert any("locked" in p for p in _believed(barracks, "truck"))
    barracks.say("Unlock the truck.")
    assert any("not-locked" in p for p in _believed(barracks, "truck"))
    barracks.experiment("!CMD set-pred truck1 is-locked1 locked2")  # behind its back
    events = barracks.say("Unlock the vehicle.")
    assert "unlock1(green truck)" in started(events)


def test_lock_the_table_is_not_lockable(barracks: Session) -> None:
    events = barracks.say("Lock the table.")
    assert any("can't be locked" in s for s in said(events))
    assert not barracks.waiting


def test_ensure_a_unicorn_is_refused(barracks: Session) -> None:
    with pytest.raises(UnknownWordError, match="unicorn"):
        barracks.say("Ensure a unicorn is present.")
    assert not barracks.waiting
    assert "ensure1(present1(sentry))" in started(barracks.say("Ensure a sentry is present."))


def test_fire_moved_in_and_removed(barracks: Session) -> None:
    barracks.experiment("!move fire1 motorpool")
    barracks.say("Go to the motorpool.")
    barracks.say("Scan until a fire is visible.")
    assert any("visible" in p for p in _believed(barracks, "fire"))
    barracks.experiment("!remove fire1")
    barracks.say("Scan.")
    assert not any("visible" in p for p in _believed(barracks, "fire"))
    assert "removed" in barracks.experiment("!remove sentry2")[0].result  # type: ignore[attr-defined]
