"""Every transcript in transcripts/ runs and its trace matches its golden trace.

A transcript is NAME.script (the original Rosie test-script format) with NAME.trace, the golden
trace; lines starting with # are informational and not compared. Transcripts at the top run in
the default kitchen; those in a subdirectory run in the built-in world of that name
(transcripts/office/ in the office building). Outcomes that do not depend on wording are checked
from the report as well.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from rosie_cli.faces.script import ScriptRunner, check, parse_script, read_script
from rosie_cli.session import Session, SessionConfig

from .conftest import TEST_WORLDS, TRANSCRIPTS

SCRIPTS = sorted(TRANSCRIPTS.rglob("*.script"))


def world_of(script: Path) -> str | None:
    """None (the default kitchen) at the top; in a subfolder, the built-in world of its name,
    or our own test world of its name (tests/worlds/NAME.world)."""
    if script.parent == TRANSCRIPTS:
        return None
    own = TEST_WORLDS / f"{script.parent.name}.world"
    return str(own) if own.exists() else script.parent.name


def run_script(path: Path) -> tuple[list[str], dict[str, object]]:
    session = Session(SessionConfig(world=world_of(path)))
    try:
        trace = ScriptRunner(session).run(read_script(path))
        return trace, session.outcome()
    finally:
        session.close()


def test_every_script_has_a_golden_trace() -> None:
    assert SCRIPTS
    missing = [p.name for p in SCRIPTS if not p.with_suffix(".trace").exists()]
    assert missing == []


@pytest.mark.parametrize("script", SCRIPTS,
                         ids=[str(p.relative_to(TRANSCRIPTS).with_suffix("")) for p in SCRIPTS])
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


def test_navigation_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "navigation.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert "at(robot,wp02)" in facts  # the main office, the last place it was sent
    assert outcome["questions"] == 0
    assert 'R: "I couldn\'t drive 2 meters: Alice is in the way."' in trace
    assert '? I don\'t know the word "attic".' in trace
    assert "    > go-to-next-waypoint1(wp09)" in trace  # through the central hallway


def test_find_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "find.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"open(fridge1)", "at(robot,wp01)"} <= set(facts)  # where the juice is
    assert outcome["questions"] == 3  # the water, the blue mug, the juice; not the stapler
    assert sum(1 for t in trace if t.startswith("  > explore1(")) == 1


def test_move_in_other_rooms_outcomes() -> None:
    _, outcome = run_script(TRANSCRIPTS / "office" / "move-rooms.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    # the stapler from the copy room to the kitchen's table; the juice from the kitchen's
    # fridge to the copy room's table
    assert {"on(fork1,table1)", "on(stapler1,table1)", "on(juice1,table2)"} <= set(facts)
    assert outcome["questions"] == 3  # the goal of move, then where the stapler and the juice are


def test_perception_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "perception.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert "open(fridge1)" in facts  # viewing the juice opened the fridge again
    assert outcome["questions"] == 1  # where the juice is, once
    scans = [t for t in trace if t.lstrip().startswith("> scan1(")]
    assert len(scans) >= 6  # every room explored was scanned


def _questions_after(trace: list[str], line: str) -> int:
    """Instructor questions (next goal, next subtask, find help) after an instruction."""
    start = trace.index(f'I: "{line}"')
    asks = ("R: \"What is the next goal", "R: \"What do I do next", "R: \"I can't find")
    return sum(1 for t in trace[start:] if t.startswith(asks))


def test_store_via_recall_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "store-recall.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"in(ketchup1,fridge1)", "in(mug1,cupboard1)"} <= set(facts)
    assert outcome["questions"] == 3  # the goal, the recall, and whether there is more
    assert _questions_after(trace, "Store the green mug.") == 0
    assert "  > recall1(storage location, green mug)" in trace


def test_fetch_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "barracks" / "fetch.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    # both brought back to the CO's office (wp02), where the robot started
    assert {"at(radio1,wp02)", "at(ketchup1,wp02)", "at(robot,wp02)"} <= set(facts)
    assert _questions_after(trace, "Fetch a ketchup from the messhall.") == 0
    assert "  > remember1(co's office, starting location)" in trace


def test_tell_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "tell.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {'heard(alice1,"The meeting is at 1:00.")', 'heard(bob1,"Lunch is ready.")'} \
        <= set(facts)
    assert _questions_after(trace, "Tell Bob a message.") == 0  # the ask task's is not one


def test_serve_outcomes() -> None:
    path = TRANSCRIPTS / "office" / "serve.script"
    lines = read_script(path)
    tests_start = next(i for i, line in enumerate(lines) if line.text == "place soda1 on table1"
                       and any(x.text == "Serve Bob." for x in lines[:i]))
    session = Session(SessionConfig(world=world_of(path)))
    try:
        runner = ScriptRunner(session)
        runner.run(lines[:tests_start])
        taught = session.outcome()
        trace = runner.run(lines[tests_start:])
        tested = session.outcome()
    finally:
        session.close()
    facts = tested["facts"]
    assert isinstance(facts, list)
    # teaching 1 and 2: Mary got the soda; Alice's answer was stored as her preference
    assert "  < give1(blue soda, to1(mary))" in trace
    assert "  > remember1(white water, preferred drink, alice, permanently)" in trace
    assert _questions_after(trace, "Remember the answered drink as the desired drink.") == 1
    # teaching 3: Bob declined his known preference; one instruction, then no more questions
    assert 'R: "Water?"' in trace
    assert _questions_after(trace, "An orange juice.") == 0
    assert "  > remember1(orange juice, preferred drink, bob, permanently)" in trace
    # the three tests: no instructor question, no search, nothing learned
    assert _questions_after(trace, "Serve Charlie.") == 0
    searches = [o["search"] for o in (taught, tested)]
    assert isinstance(searches[0], dict) and isinstance(searches[1], dict)
    assert searches[0]["searches"] > 0 and searches[1]["searches"] == searches[0]["searches"]
    assert tested["learned"] == taught["learned"]
    assert {"holding(mary1,soda1)", "holding(alice1,juice1)", 'heard(mary1,"Blue soda?")'} \
        <= set(facts)
    assert "  > remember1(blue soda, preferred drink, charlie, permanently)" in trace
    assert "  > remember1(orange juice, preferred drink, alice, permanently)" in trace


def test_communicative_and_mental_commands() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "communicate.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert 'heard(alice1,"The meeting is at 1:00.")' in facts
    assert "activated(microwave1)" not in facts  # it waited until the timer switched it off
    assert outcome["questions"] == 0  # the ask task's question is not the instructor's
    assert 'R: "is not present"' in trace and 'R: "This is Alice\'s office."' in trace


def test_deliver_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "deliver.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"holding(alice1,stapler1)", "holding(bob1,papers1)", "at(book1,wp02)",
            "at(apple1,wp03)"} <= set(facts)
    assert outcome["questions"] == 2  # a goal for a person, then one for a place
    assert _questions_after(trace, "Deliver the papers to Bob.") == 0


def test_relieving_officer_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "barracks" / "relieve.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    # the answer became an entity that the remembered description now refers to
    assert "> remember1(mercer, relieving officer)" in trace
    assert 'heard(mercer1,"I am relieved.")' in facts
    assert outcome["questions"] == 0  # the agent's own question is not an instructor question
    # waiting for someone to come is staying put: the robot never left the messhall (wp04)
    assert "at(robot,wp04)" in facts
    assert 'R: "I couldn\'t wait: it did not happen in ten minutes."' in trace


def test_bad_talk_and_thought_get_clear_answers() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "bad-input.script")
    assert trace.count('R: "I couldn\'t wait: I don\'t know which one that is yet."') == 1
    assert 'R: "I couldn\'t ask Bob the preferred drink: I don\'t know which one that is yet."' \
        in trace
    assert 'R: "I couldn\'t give the blue soda to the table: that is not a person."' in trace
    assert 'R: "I only know it as the relieving officer."' in trace
    assert "? I didn't ask anything." in trace  # the failed ask asked nobody
    assert outcome["questions"] == 0
    facts = outcome["facts"]
    assert isinstance(facts, list) and 'heard(alice1,"The meeting is at 1:00.")' in facts


def test_serve_someone_who_already_holds_the_drink_they_confirm() -> None:
    """After teaching, Bob (who holds the orange juice he now prefers) confirms it: the goal
    holds once the answer is remembered, so nothing is fetched and nothing asked (the planner
    keeps the answer in view, not only the drinks)."""
    lines = read_script(TRANSCRIPTS / "office" / "serve.script")
    cut = next(i for i, line in enumerate(lines) if line.text == "place soda1 on table1"
               and any(x.text == "Serve Bob." for x in lines[:i]))
    session = Session(SessionConfig(world="office"))
    try:
        trace = ScriptRunner(session).run(
            [*lines[:cut], *parse_script("Go to the kitchen.\nServe Bob.\nYes.\n")])
    finally:
        session.close()
    last = len(trace) - 1 - trace[::-1].index('I: "Serve Bob."')
    asks = ("R: \"What is the next goal", "R: \"What do I do next", "R: \"I can't find")
    assert not any(t.startswith(asks) for t in trace[last:])
    assert 'R: "Orange juice?"' in trace[last:] and "pick-up1" not in "".join(trace[last:])
    assert trace[-1] == 'R: "I\'m ready for a new task."'


def test_people_outcomes() -> None:
    """Alice is given two things and holds both; one is taken back from her and given to Bob;
    then the other, since Bob's task is about that very soda."""
    trace, outcome = run_script(TRANSCRIPTS / "office" / "people.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"holding(bob1,apple1)", "holding(bob1,soda1)"} <= set(facts)
    assert not any(f.startswith("holding(alice1,") for f in facts)
    assert outcome["questions"] == 0
    gave_soda = trace.index('I: "Give the soda to Alice."')
    took_apple = trace.index('I: "Pick up the apple."', gave_soda)
    assert "> pick-up1(red apple)" in trace[took_apple + 1]


def test_harness_outcomes() -> None:
    """The original harness's lines change the world as the native verbs would; the bad ones
    change nothing and the session goes on."""
    trace, outcome = run_script(TRANSCRIPTS / "office" / "harness.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"in(soda1,fridge1)", "closed(fridge1)", "activated(lightswitch1)",
            "holding(mary1,apple1)", "at(mary1,wp02)", "in(fork1,drawer1)"} <= set(facts)
    assert sum(1 for line in trace if line.startswith("! CMD") and ": error: " in line) == 7
    assert "# moved soda1 to (1.9, 12) on the floor in wp03 (conference room) " \
           "(soda1_12 is soda1)" in trace
    assert trace[-1] == 'R: "I\'m ready for a new task."'
