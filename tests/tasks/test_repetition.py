"""Fixed repetition (ch. 9.5): "... three times", "for three times", "twice": the whole task
is done again, its arguments the same, with no further instruction."""

from __future__ import annotations

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid
from rosie_cli.session import Session
from tests.events import started


@pytest.mark.parametrize(("line", "count"), [("Turn left four times.", 4),
                                             ("Turn right for 3 times.", 3),
                                             ("Scan twice.", 2), ("Scan 1 times.", 1)])
def test_the_task_is_done_so_many_times(kitchen: Session, line: str, count: int) -> None:
    labels = started(kitchen.say(line))
    assert len(labels) == count and len(set(labels)) == 1


def test_a_task_taught_on_its_first_time_is_done_again_with_no_question(
        kitchen: Session) -> None:
    events = kitchen.say("Tidy the kitchen twice.")
    assert kitchen.waiting  # taught on the first time
    events = kitchen.say("The only goal is that the fork is on the table.")
    assert started(events).count("tidy1(kitchen, times1(2))") == 1  # the second time
    assert [e.text for e in events if isinstance(e, AgentSaid)][-1] == \
        "I'm ready for a new task."
    assert not kitchen.waiting


@pytest.mark.parametrize("line", ["Turn left 0 times.", "Turn left 101 times.",
                                  "Turn left 1.5 times."])
def test_counts_that_are_not_a_number_of_times(kitchen: Session, line: str) -> None:
    with pytest.raises(InputError, match="from 1 to 100 times"):
        kitchen.say(line)
