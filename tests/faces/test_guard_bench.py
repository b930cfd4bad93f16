"""``rosie bench guard`` (ch. 10): its phases are the golden transcripts, and the learned
hierarchy is drawn as Fig. 10.10 draws it."""

from __future__ import annotations

from rosie_cli.faces.guard import hierarchy_lines, phase_lines, run_phase
from rosie_cli.session import Session, SessionConfig


def test_the_prior_phase_runs_whole() -> None:
    """Fetch and ensure are taught in the barracks with no problem (the training and the test:
    tests/test_guard.py)."""
    session = Session(SessionConfig(world="barracks"))
    try:
        record = run_phase(session, "prior", phase_lines("prior"))
        assert not record.problems and not session.waiting
        assert {"fetch1", "ensure1"} <= set(session.agent.tcns)
    finally:
        session.close()


def test_the_hierarchy_marks_learned_tasks_and_numbers_versions() -> None:
    session = Session(SessionConfig())
    try:
        for line in ("Wiggle the kitchen.", "Yes.", "Pick up the fork.", "Put down the fork.",
                     "Pick up the spoon.", "You are done."):
            session.say(line)
        assert hierarchy_lines(session.agent.tcns, ("wiggle1",)) == [
            "wiggle *", "  pick-up (1)", "  put-down", "  pick-up (2)"]
    finally:
        session.close()


def test_a_phase_counts_what_the_agent_did_learned_and_asked() -> None:
    session = Session(SessionConfig())
    try:
        from rosie_cli.faces.script import parse_script
        record = run_phase(session, "x", parse_script(
            "Wiggle the kitchen.\nYes.\nPick up the fork.\nYou are done.\nWiggle the kitchen.\n"))
        assert record.questions == 3  # is it a new task, the next goal twice
        assert record.tasks >= 4 and record.rules.get("select-next-goal", 0) >= 2
        assert not record.problems
    finally:
        session.close()
