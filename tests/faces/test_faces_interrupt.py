"""Ctrl-C while the agent works: the REPL's SIGINT handler asks the session to stop, the
search checks it at every state, and the agent says "I stopped." within a second. What was
learned before the stop is kept."""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Iterator

import pytest

from rosie_cli.faces.repl.app import handle_line
from rosie_cli.faces.repl.state import ReplState
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.runtime import AgentConfig
from rosie_cli.tasks.planner import Limits
from rosie_cli.tasks.tcn import NodeKind
from tests.faces.conftest import Recorder

#: a goal whose search, with no budget to end it, takes far longer than the test waits (tens
#: of seconds; three things into the fridge and the fridge closed is now found in a tenth of
#: a second, 99 states)
LONG_GOAL = ("The goal is that the soda is in the fridge and the ketchup is in the fridge and "
             "the apple is in the fridge and the mug is in the cupboard and the fork is in the "
             "drawer.")


def ctrl_c_during(state: ReplState, line: str, after_s: float) -> float:
    """Say ``line`` in the REPL and press Ctrl-C (SIGINT to this process) ``after_s`` seconds
    into it; how long after the press the line returned."""
    sent = {}

    def press_ctrl_c() -> None:
        sent["at"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(after_s, press_ctrl_c)
    timer.start()
    handle_line(state, line)
    returned = time.perf_counter()
    timer.join()
    return returned - sent["at"]


@pytest.fixture
def unbounded() -> Iterator[Session]:
    limits = Limits(max_depth=30, max_nodes=10**7)
    made = Session(SessionConfig(seed=0, agent=AgentConfig(limits=limits)))
    yield made
    made.close()


def test_ctrl_c_during_a_long_search_stops_within_a_second(unbounded: Session,
                                                          recorder: Recorder) -> None:
    state = ReplState(unbounded, recorder.console)
    handle_line(state, "Tidy the kitchen.")
    assert ctrl_c_during(state, LONG_GOAL, after_s=0.4) < 1.0
    assert "I stopped." in recorder.text
    assert unbounded.stack() == [] and not unbounded.waiting
    tidy = unbounded.tcn("tidy")  # the goal taught before the stop is kept
    assert any(tidy.predicates(g) for g in tidy.nodes_of(NodeKind.GOAL))


def test_ctrl_c_ends_a_loop_that_never_exits(recorder: Recorder) -> None:
    """A loop whose condition never comes to hold, with no round limit that would end it
    soon: Ctrl-C stops it within a second, and the loop taught is kept."""
    session = Session(SessionConfig(agent=AgentConfig(max_loop_rounds=10**6,
                                                      max_decisions=10**7)))
    try:
        state = ReplState(session, recorder.console)
        for line in ("Twirl.", "Yes.", "Repeat the following tasks until the fridge is open.",
                     "Turn left."):
            handle_line(state, line)
        assert ctrl_c_during(state, "Repeat.", after_s=0.5) < 1.0
        assert "I stopped." in recorder.text
        assert not session.waiting
        twirl = session.tcn("twirl")
        assert any(twirl.graph.nodes[n].get("loop") for n in twirl.graph)
    finally:
        session.close()
