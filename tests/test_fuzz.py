"""Random sessions never break the agent: instructions, answers and experimenter actions in
any order either work or get a clear message (a RosieError), and the session goes on.

A few fixed seeds run here; the same kind of generator over hundreds of seeds is how a crash
was found (help for find naming a task not learned yet; its own test is in
tests/tasks/test_execution.py). The seeded fuzz test at the end runs grammar-derived sentences,
mutated, random strings and random experimenter lines (tests/fuzz_inputs.py) in every world;
bench/fuzz.py is its long run."""

from __future__ import annotations

import random
import traceback

import pytest

from rosie_cli.errors import InternalError, RosieError
from rosie_cli.session import Session, SessionConfig

from .conftest import ROOT
from .fuzz_inputs import FuzzInput, apply, generator_for

OFFICE = [
    "Serve Mary.", "Serve Alice.", "Serve Charlie.", "Yes.", "No.", "A water.", "A soda.",
    '"I will be late."', "The goal is that Mary is holding the desired drink.",
    "Recall the preferred drink of Mary.", "Ask Mary the preferred drink.",
    'Ask Alice "What drink would you like?".',
    "If the answer is yes, then remember the preferred drink as the desired drink.",
    'If nothing was recalled then ask Alice "What drink would you like?".',
    "Remember the answered drink as the desired drink.", "You are done.",
    "Permanently remember the soda as the preferred drink of Bob.", "Go to the kitchen.",
    "Scan.", "Pick up the soda.", "Give the soda to Alice.", "Give the soda to the table.",
    "Describe the held object.", 'Say "Hello." to Bob.', "Wait for ten seconds.",
    "Wait until the relieving officer is visible.", "Find the ketchup.", "Find the water.",
    "Put down the soda.", "Tell Bob a message.", "Deliver the stapler to Bob.", "Blorp.",
    "!place soda1 on table1", "!teleport bob1 0 0 0 kitchen", "!close fridge1",
]


@pytest.mark.parametrize("seed", [30, 7, 1038])  # 30 ends idle; most end waiting on a question
def test_random_office_sessions_never_break(seed: int) -> None:
    rng = random.Random(seed)
    session = Session(SessionConfig(world="office", seed=seed))
    try:
        for _ in range(25):
            line = rng.choice(OFFICE)
            try:
                if line.startswith("!"):
                    session.experiment(line[1:])
                else:
                    session.say(line)
            except RosieError:
                pass  # a clear message for the instructor; the session goes on
        if not session.waiting:  # and it still does what it is told
            assert any("scan1" in str(e) for e in session.say("Scan."))
    finally:
        session.close()


#: every built-in world, and our own test worlds
FUZZ_WORLDS = [None, "office", "barracks", "guide", "moves-kitchen",
               str(ROOT / "tests" / "worlds" / "annex.world"),
               str(ROOT / "tests" / "words" / "house.world")]
FUZZ_SEED = 9
FUZZ_INPUTS = 420  # per world, in sessions of 70
SESSION_INPUTS = 70


def _crash(item: FuzzInput, seed: str, done: list[FuzzInput], error: Exception) -> str:
    earlier = " / ".join(repr(str(i)) for i in done[-5:])
    summary = "".join(traceback.format_exception(error, limit=-4))
    return f"seed {seed!r}, input {str(item)!r} (after {len(done)} in this session, the " \
           f"last: {earlier}):\n{summary}"


@pytest.mark.parametrize("world", FUZZ_WORLDS,
                         ids=[w if w is None or "/" not in w else w.rsplit("/", 1)[1]
                              for w in FUZZ_WORLDS])
def test_fuzzed_inputs_never_crash_the_agent(world: str | None) -> None:
    """Only RosieErrors that are answers (never an InternalError, never anything else)."""
    for chunk in range(FUZZ_INPUTS // SESSION_INPUTS):
        # the world's file name, not its path: the same inputs in every checkout
        seed = f"{FUZZ_SEED}:{world and world.rsplit('/', 1)[-1]}:{chunk}"
        session = Session(SessionConfig(world=world, seed=FUZZ_SEED))
        done: list[FuzzInput] = []
        try:
            for item in generator_for(session).inputs(random.Random(seed), SESSION_INPUTS):
                try:
                    apply(session, item)
                except InternalError as error:
                    pytest.fail(_crash(item, seed, done, error))
                except RosieError:
                    pass  # a clear answer; the session goes on
                except Exception as error:  # anything else is a crash: say which input
                    pytest.fail(_crash(item, seed, done, error))
                done.append(item)
        finally:
            session.close()
