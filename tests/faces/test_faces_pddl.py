"""``:pddl [DIR]`` in the REPL: the last planning problem written as PDDL files."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import pytest

from rosie_cli.errors import ExportError
from rosie_cli.faces.repl import meta
from rosie_cli.faces.repl.state import ReplState
from rosie_cli.session import Session

if TYPE_CHECKING:
    from conftest import Recorder


def test_pddl_before_any_search_is_an_error(session: Session, recorder: Recorder) -> None:
    with pytest.raises(ExportError, match="no planning problem yet"):
        meta.dispatch(ReplState(session, recorder.console), ":pddl")


def test_pddl_writes_the_last_problem(session: Session, recorder: Recorder,
                                      tmp_path: Path) -> None:
    session.say("Move the fork onto the table.")
    session.say("The only goal is that the fork is on the table.")
    state = ReplState(session, recorder.console)
    assert meta.dispatch(state, f":pddl {tmp_path}") is meta.Outcome.CONTINUE
    assert "Wrote the last planning problem" in recorder.text
    domain = (tmp_path / "domain.pddl").read_text(encoding="utf-8")
    problem = (tmp_path / "problem.pddl").read_text(encoding="utf-8")
    assert "(:action " in domain and "(:goal (and (on " in problem
    assert ":pddl [DIR]" in dict(meta.help_rows())
