"""Presence in a condition (ch. 10): "if a sentry is present" is that one is believed in the
room the robot is in, not only in view now; "if an extinguisher is not present", that none of
the kind is there. Before a decision on presence the agent looks around the room once."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.tcn import START
from tests.events import said, started


@pytest.fixture
def post() -> Iterator[Session]:
    """At the eastern sentry-post, where a sentry, a radio and an extinguisher are."""
    made = Session(SessionConfig(world="barracks"))
    made.say("Go to the eastern sentry-post.")
    yield made
    made.close()


def teach(session: Session, *lines: str) -> list[str]:
    out: list[str] = []
    for line in lines:
        events = session.say(line)
        if said(events) and said(events)[-1].endswith("Is it a new task?"):
            events = session.say("Yes.")
        out += started(events)
    return out


def test_someone_behind_the_robot_is_present(post: Session) -> None:
    """The robot arrives facing away from the sentry: it looks around before deciding."""
    teach(post, "Check the post.", "If a sentry is present, then pick up the radio.",
          "You are done.")
    post.say("Put down the radio.")
    post.say("Go to the messhall.")
    post.say("Go to the eastern sentry-post.")
    done = started(post.say("Check the post."))
    assert done[1] == "scan1()" and any(label.startswith("pick-up1(") for label in done)


def test_none_of_a_kind_is_present(post: Session) -> None:
    post.say("Scan.")  # the extinguisher is seen
    done = teach(post, "Check the post.",
                 "If an extinguisher is not present, then pick up the radio.", "You are done.")
    assert not any(label.startswith("pick-up1") for label in done)  # one is there
    check = post.tcn("check")
    condition = next(c for _, c in check.successors(START) if c)
    assert condition == ["not in(?any,?here) and current(?here) and extinguisher(?any)"]
    post.experiment("remove extinguisher1")
    post.say("Go to the messhall.")
    post.say("Go to the eastern sentry-post.")
    done = started(post.say("Check the post."))
    assert "scan1()" in done and any(label.startswith("pick-up1") for label in done)
