"""Every transcript in transcripts/ runs and its trace matches its golden trace.

A transcript is NAME.script (the original Rosie test-script format) with NAME.trace, the golden
trace; lines starting with # are informational and not compared. Outcomes that do not depend on
wording are checked from the report as well.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from rosie_cli.faces.script import ScriptRunner, check, read_script
from rosie_cli.session import Session, SessionConfig

from .conftest import TRANSCRIPTS

SCRIPTS = sorted(TRANSCRIPTS.glob("*.script"))


def run_script(path: Path) -> tuple[list[str], dict[str, object]]:
    session = Session(SessionConfig())
    try:
        trace = ScriptRunner(session).run(read_script(path))
        return trace, session.outcome()
    finally:
        session.close()


def test_every_script_has_a_golden_trace() -> None:
    assert SCRIPTS
    missing = [p.name for p in SCRIPTS if not p.with_suffix(".trace").exists()]
    assert missing == []


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_transcript_matches_its_golden_trace(script: Path) -> None:
    trace, _ = run_script(script)
    differences = check(trace, script.with_suffix(".trace"))
    assert differences == [], "\n".join(differences)


def test_move_outcomes() -> None:
    _, outcome = run_script(TRANSCRIPTS / "move.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"in(fork1,drawer1)", "in(mug1,fridge1)"} <= set(facts)
    assert outcome["questions"] == 1


def test_store_outcomes() -> None:
    _, outcome = run_script(TRANSCRIPTS / "store.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"in(soda1,fridge1)", "in(ketchup1,fridge1)", "closed(fridge1)"} <= set(facts)
    assert outcome["questions"] == 1


def test_discard_outcomes() -> None:
    _, outcome = run_script(TRANSCRIPTS / "discard.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"in(cup1,garbage1)", "in(apple1,garbage1)"} <= set(facts)
    assert outcome["questions"] == 2  # the goal, then whether there is more


def test_bad_input_loses_nothing() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "bad-input.script")
    rejected = [t for t in trace if t.startswith("? ")]
    assert len(rejected) >= 8
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"on(fork1,table1)", "on(spoon1,counter1)"} <= set(facts)
