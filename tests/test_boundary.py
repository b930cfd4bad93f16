"""The Session boundary: a bug met while doing an instruction is reported once, as an
InternalError; the task stack is cleared and the knowledge is exactly as before the
instruction (`rosie diff` of before and after is empty); the session goes on.

The bug is injected into a real session (a primitive of the real body raises after the task
has begun and something was already learned from the sentence); nothing else is replaced."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.errors import InternalError
from rosie_cli.faces.dump import diff
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.execution.body import Body


class Injected(RuntimeError):
    pass


@pytest.fixture
def session() -> Iterator[Session]:
    made = Session(SessionConfig(seed=0))
    yield made
    made.close()


def _break_body_after(session: Session, calls: int, monkeypatch: pytest.MonkeyPatch) -> None:
    real = Body.execute
    count = {"n": 0}

    def execute(self: Body, *args: object, **kwargs: object) -> object:
        count["n"] += 1
        if count["n"] > calls:
            raise Injected("injected fault")
        return real(self, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(Body, "execute", execute)


def test_a_bug_mid_task_leaves_the_knowledge_as_it_was(session: Session,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    session.say("Store the soda.")
    before = session.knowledge()
    _break_body_after(session, 2, monkeypatch)
    with pytest.raises(InternalError) as raised:
        session.say("The only goal is that the soda is in the fridge and the fridge is closed.")
    assert "Injected" in raised.value.message and "bug" in raised.value.hint
    assert diff(before, session.knowledge()) == []
    assert session.stack() == [] and not session.waiting
    monkeypatch.undo()
    events = session.say("Scan.")  # the session goes on
    assert any("scan" in str(e) for e in events)


def test_after_a_bug_the_same_task_is_taught_and_runs_again_without_help(
        session: Session, monkeypatch: pytest.MonkeyPatch) -> None:
    goal = "The only goal is that the soda is in the fridge and the fridge is closed."
    session.say("Store the soda.")
    _break_body_after(session, 3, monkeypatch)
    with pytest.raises(InternalError):
        session.say(goal)
    monkeypatch.undo()
    session.say("Store the soda.")
    assert session.waiting  # the goal was not learned from the sentence that met the bug
    session.say(goal)
    assert not session.waiting and session.knowledge().rules
    session.say("Store the ketchup.")
    assert not session.waiting and session.stack() == []


def test_a_session_keeps_what_it_has_for_good_out_of_the_collectors_way() -> None:
    """What a new session holds (world, lexicon, innate knowledge) is frozen for the cyclic
    collector, so a full collection does not go through it again and again; closing the
    session gives it back, to be collected like anything else."""
    import gc

    made = Session(SessionConfig(seed=0))
    try:
        assert gc.get_freeze_count() > 0
    finally:
        made.close()
    assert gc.get_freeze_count() == 0
