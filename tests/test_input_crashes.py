"""Inputs that once crashed the agent (issue 9): each is now understood or refused with a
RosieError whose message says what to do, and the session goes on. Real sessions in the
default kitchen unless named."""

from __future__ import annotations

from pathlib import Path

import pytest

from rosie_cli.errors import DialogueError, ExperimenterError, ParseError
from rosie_cli.events import TaskStarted
from rosie_cli.faces.cli import main
from rosie_cli.grammar.lexicon import Lexicon, WordClass
from rosie_cli.memory.facts import State
from rosie_cli.memory.ontology import default_ontology
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import SAYS
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.innate.checks import failed_check
from rosie_cli.world.catalogue import default_catalogue
from rosie_cli.world.types import Failure
from tests.events import said


def still_works(session: Session) -> None:
    assert any(isinstance(e, TaskStarted) and "scan1" in e.label for e in session.say("Scan."))


# ---- a thing, or a number out of range, where a direction or an amount belongs ----------
@pytest.mark.parametrize(("sentence", "says"), [
    ("Turn the fork.", "I can't turn that: I turn left, right or around, or by up to 360 "
                       "degrees."),
    ("Orient the fork.", "I can't orient that: I orient north, south, east or west."),
    ("Drive the fork.", "I can't drive that: I drive forward or backward by up to 100 meters"),
    ("Orient left.", "I orient north, south, east or west."),
    ("Turn north.", "I turn left, right or around"),
    ("Drive north.", "I drive forward or backward"),
    ("Turn 5 meters.", "by up to 360 degrees"),
    ("Wait for 5 meters.", "I can't wait for that: I wait for up to 60 minutes (3600 seconds)"),
    ("Drive forward " + "9" * 150 + " meters.", "up to 100 meters"),
    ("Drive backward 101 meters.", "up to 100 meters"),
    ("Wait for " + "9" * 150 + " seconds.", "up to 60 minutes"),
    ("Wait for 61 minutes.", "up to 60 minutes"),
    ("Turn left " + "9" * 150 + " degrees.", "up to 360 degrees"),
])
def test_an_unfit_direction_or_amount_is_refused_when_interpreted(
        session: Session, sentence: str, says: str) -> None:
    with pytest.raises(DialogueError) as raised:
        session.say(sentence)
    assert says in raised.value.message
    assert raised.value.examples
    still_works(session)


@pytest.mark.parametrize("sentence", ["Drive forward 100 meters.", "Wait for 60 minutes.",
                                      "Turn right 360 degrees.", "Drive backward 0 meters.",
                                      "Wait for 1 minute.", "Turn around.", "Orient south."])
def test_amounts_in_range_are_done(session: Session, sentence: str) -> None:
    events = session.say(sentence)
    assert any(isinstance(e, TaskStarted) for e in events)


@pytest.mark.parametrize(("op", "fits"), [
    (Op("turn1", (Arg("arg1", "e5"),)), False),
    (Op("orient1", (Arg("arg1", "e5"),)), False),
    (Op("drive1", (Arg("arg1", "inf meters"),)), False),
    (Op("wait1", (Arg("arg1", "-3 seconds"),)), False),
    (Op("wait1", (Arg("arg1", "nan seconds"),)), False),
    (Op("turn1", (Arg("arg1", "right 45 degrees"),)), True),
    (Op("drive1", (Arg("arg1", "-2 meters"),)), True),
])
def test_a_task_with_an_unfit_amount_does_not_start(op: Op, fits: bool) -> None:
    """The same check before an innate task starts (a step of a learned task)."""
    assert failed_check(op, State()) is (None if fits else Failure.UNFIT_AMOUNT)


# ---- the noun "sentence" and the sentence a message holds ------------------------------
def test_the_noun_sentence_is_a_category_like_any_other(session: Session) -> None:
    events = session.say("Pick up the sentence.")
    assert said(events) == ["What do I do next for pick-up?"]
    assert session.say("Scan.")  # the describer and the stack still read the state
    session.close()


def test_a_taught_message_task_with_the_noun_sentence_is_learned(session: Session) -> None:
    """Retrospection reads every message's sentence: a category "sentence" is not one."""
    session.say("Pick up the sentence.")
    session.say("You are done.")
    session.say('Say "The sentence is here." to the sentence.')
    assert session.knowledge().to_json()
    still_works(session)


def test_no_word_of_a_category_is_the_name_of_a_message_value() -> None:
    lexicon = Lexicon.load()
    words = {*lexicon.classes[WordClass.NOUN].values(), *lexicon.classes[WordClass.KIND].values(),
             *lexicon.classes[WordClass.COLOR].values(),
             *lexicon.classes[WordClass.MODIFIER].values(), *default_ontology().words(),
             *default_catalogue().categories()}
    assert SAYS not in words


# ---- numbers the experimenter reads ----------------------------------------------------
@pytest.mark.parametrize(("line", "says"), [
    ("set-time ² 0", "expected a time of day H M (0-23, 0-59)"),
    ("set-time ٣ 0", "expected a time of day H M (0-23, 0-59)"),
    ("set-time 24 0", "expected a time of day H M (0-23, 0-59)"),
    ("CMD set-time 8 60 .", "expected a time of day H M (0-23, 0-59)"),
    ("teleport fork1 inf 0 0 wp01", "within 1000 m of the origin"),
    ("teleport fork1 nan 0 0", "within 1000 m of the origin"),
    ("teleport robot 1e400 0 0", "within 1000 m of the origin"),
    ("teleport fork1 1_0 0 0", "within 1000 m of the origin"),
    ("teleport fork1 999 0 0 wp01", "more than 1000 m from the origin"),
    ("wait inf", ">= 0 and <= 86400 (a day)"),
    ("wait 1e9", ">= 0 and <= 86400 (a day)"),
    ("CMD wait ² .", ">= 0 and <= 86400 (a day)"),
    ("CMD move soda1_" + "9" * 5000 + " wp01 .", "no object"),
])
def test_experimenter_numbers_are_finite_and_in_range(session: Session, line: str,
                                                      says: str) -> None:
    with pytest.raises(ExperimenterError) as raised:
        session.experiment(line)
    assert says in raised.value.message
    still_works(session)


def test_experimenter_numbers_in_range_are_done(session: Session) -> None:
    assert session.experiment("set-time 23 59")
    assert session.experiment("wait 86400")
    assert session.experiment("wait 0.5")


def test_a_script_goes_on_after_a_bad_experimenter_line_and_says_which_line(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "bad.script"
    script.write_text("Scan.\n!set-time ² 0\n\n# a comment\n!teleport fork1 inf 0 0 wp01\n"
                      "Scan.\n", encoding="utf-8")
    assert main(["run", str(script)]) == 0
    captured = capsys.readouterr()
    assert "! set-time ² 0: error: expected a time of day H M (0-23, 0-59), got '² 0'" \
        in captured.out.splitlines()
    assert captured.out.count('R: "I\'m ready for a new task."') == 2
    assert f"rosie: {script}:2: !set-time ² 0: expected a time of day" in captured.err
    assert f"rosie: {script}:5: !teleport fork1 inf 0 0 wp01: expected numbers" in captured.err


# ---- an end clause that never held -------------------------------------------------------
@pytest.mark.parametrize(("world", "sentence", "says"), [
    (None, "Scan until the stapler is visible.", "I did not see the stapler."),
    (None, "Scan until you see the stapler.", "I did not see the stapler."),
    (None, "Scan until the fridge is open.", "I did not see the fridge open."),
    ("office", "Explore until the radio is visible.", "I did not see the radio."),
])
def test_a_scan_or_explore_whose_clause_never_held_says_what_it_did_not_see(
        world: str | None, sentence: str, says: str) -> None:
    session = Session(SessionConfig(world=world))
    try:
        assert said(session.say(sentence)) == [says, "I'm ready for a new task."]
        assert said(session.say("Scan.")) == ["I'm ready for a new task."]  # said once
    finally:
        session.close()


@pytest.mark.parametrize(("world", "sentence"), [
    (None, "Scan until the fork is visible."),
    ("office", "Explore until the stapler is visible."),
])
def test_a_clause_that_held_is_not_remarked_on(world: str | None, sentence: str) -> None:
    session = Session(SessionConfig(world=world))
    try:
        assert said(session.say(sentence)) == ["I'm ready for a new task."]
    finally:
        session.close()


# ---- found by the fuzz test ----------------------------------------------------------------
@pytest.mark.parametrize("sentence", ['Tell "".', 'Say "  ".', '""'])
def test_an_empty_quotation_is_refused(session: Session, sentence: str) -> None:
    """``Tell "".`` reached the world's SAY with no text (a ValueError)."""
    with pytest.raises(ParseError, match="nothing in the quotation"):
        session.say(sentence)
    still_works(session)


@pytest.mark.parametrize("number", ["9" * 400, "1" + "0" * 320])
def test_a_number_too_long_to_be_a_float_is_refused_by_the_length_limit(
        session: Session, number: str) -> None:
    for sentence in (f"Drive forward {number} meters.", f"Wait for {number} seconds."):
        with pytest.raises(ParseError, match="too long"):
            session.say(sentence)
