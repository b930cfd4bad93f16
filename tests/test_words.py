"""Words in a session: names made of lexicon words, "to" as a destination, bare nouns, number
words, "until you see", "if there is", yes and no said otherwise, past participles, and a word
no entry knows offered as a new task's verb (saved with the knowledge).

tests/words/house.world is a house of our own: a "storage room", a "living room", a
"preferred lounge", a person called Pepper; in the kitchen a stove and an oven (on or in?) and
a box (neither).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import DialogueError, UnknownWordError
from rosie_cli.events import AgentSaid, Event, QuestionKind, TaskStarted
from rosie_cli.faces.dump import diff, dump_text
from rosie_cli.faces.script import ScriptRunner, check, read_script
from rosie_cli.memory.persistence import Knowledge, load_knowledge, parse_knowledge
from rosie_cli.session import Session, SessionConfig
from tests.events import said

from .conftest import TRANSCRIPTS
from .test_transcripts import run_script

HOUSE = str(Path(__file__).with_name("words") / "house.world")


def started(events: list[Event]) -> list[str]:
    return [e.label for e in events if isinstance(e, TaskStarted) and e.depth == 0]


@pytest.fixture
def house() -> Iterator[Session]:
    s = Session(SessionConfig(world=HOUSE))
    yield s
    s.close()


@pytest.fixture
def office() -> Iterator[Session]:
    s = Session(SessionConfig(world="office"))
    yield s
    s.close()


# ---- names made of lexicon words --------------------------------------------------------
@pytest.mark.parametrize(("room", "waypoint"), [("storage room", "wp02"),
                                                ("living room", "wp03"),
                                                ("preferred lounge", "wp04")])
def test_a_room_named_with_lexicon_words_is_that_room(house: Session, room: str,
                                                      waypoint: str) -> None:
    events = house.say(f"Go to the {room}.")
    assert started(events) == [f"go-to-location1(to1({room}))"]
    assert f"at(robot,{waypoint})" in house.sim.facts()  # the waypoint, not a new entity
    assert not house.waiting


# ---- "to" as a destination --------------------------------------------------------------
def test_to_a_surface_is_on_and_to_a_receptacle_is_in(session: Session) -> None:
    assert started(session.say("Move the fork to the table.")) == \
        ["move1(gray fork, on1(table))"]
    session.say("The only goal is that the fork is on the table.")
    assert started(session.say("Move the spoon to the drawer.")) == \
        ["move1(gray spoon, in1(drawer))"]
    assert {"on(fork1,table1)", "in(spoon1,drawer1)"} <= set(session.sim.facts())


def test_to_a_person_or_a_place_stays_to(office: Session) -> None:
    assert started(office.say("Go to the copy room.")) == ["go-to-location1(to1(copy room))"]
    assert started(office.say("Deliver the stapler to Alice.")) == \
        ["deliver1(stapler, to1(alice))"]
    office.say("Stop.")
    assert started(office.say("Deliver the book to the main office.")) == \
        ["deliver1(book, to1(main office))"]


def test_to_what_affords_both_is_asked_and_the_answer_taken(house: Session) -> None:
    events = house.say("Move the fork to the stove.")
    assert said(events) == ["Should I put it on or in the stove?"]
    assert [e.question for e in events if isinstance(e, AgentSaid)] == \
        [QuestionKind.CLARIFICATION]
    assert not started(events) and house.waiting
    with pytest.raises(DialogueError, match="on or in the stove"):
        house.say("Yes.")
    assert house.waiting  # still asking
    assert started(house.say("On.")) == ["move1(gray fork, on1(stove))"]
    house.say("The only goal is that the fork is on the stove.")
    assert "on(fork1,stove1)" in house.sim.facts()
    assert said(house.say("Move the mug to the oven.")) == ["Should I put it on or in the oven?"]
    assert started(house.say("Into the oven.")) == ["move1(green mug, in1(oven))"]
    assert "in(mug1,oven1)" in house.sim.facts()


def test_an_answer_naming_another_place_and_stop(house: Session) -> None:
    house.say("Move the fork to the stove.")
    assert started(house.say("Onto the counter.")) == ["move1(gray fork, on1(counter))"]
    house.say("Stop.")
    house.say("Move the mug to the oven.")
    assert said(house.say("Stop.")) == ["Okay."]
    assert not house.waiting and not house.agent.executor.stack


def test_to_what_affords_neither_is_refused(house: Session) -> None:
    with pytest.raises(DialogueError, match="neither a surface nor a receptacle"):
        house.say("Move the mug to the stapler.")
    assert not house.waiting and "move1" not in house.agent.tcns


# ---- bare nouns, numbers, until you see --------------------------------------------------
def test_bare_mass_and_plural_nouns(house: Session) -> None:
    house.say("Permanently remember juice as the preferred drink of Dana.")
    assert [(e.head, e.label) for e in house.edges() if e.learned] == \
        [("dana", "preferred drink")]
    assert started(house.say("Store forks.")) == ["store1(gray fork)"]


@pytest.mark.parametrize(("text", "label"), [
    ("Turn left by twenty-five degrees.", "turn1(left 25 degrees)"),
    ("Turn right by ninety degrees.", "turn1(right 90 degrees)"),
    ("Wait for forty-five seconds.", "wait1(45 seconds)"),
    ("Drive forward thirty three meters.", "drive1(33 meters)"),
])
def test_number_words(office: Session, text: str, label: str) -> None:
    assert started(office.say(text)) == [label]


def test_wait_for_a_number_word_waits_that_long(office: Session) -> None:
    before = office.sim.clock.now_s
    office.say("Wait for forty-five seconds.")
    assert office.sim.clock.now_s - before == pytest.approx(45.0, abs=0.5)


def test_until_you_see_is_until_visible(office: Session) -> None:
    events = office.say("Explore until you see the stapler.")
    assert started(events) == ["explore1(until1(visible(stapler)))"]
    assert "visible" in office.agent.memory.properties(
        next(f.args[0] for f in office.agent.memory.state().named("stapler")))


# ---- if there is a NP -------------------------------------------------------------------
SERVE = ["Permanently remember the soda as the preferred drink of Mary.", "Serve Mary.",
         "The goal is that Mary is holding the desired drink.",
         "Recall the preferred drink of Mary."]


def test_if_there_is_learned_as_a_condition_that_generalizes(office: Session) -> None:
    for line in SERVE:
        office.say(line)
    events = office.say("If there is a preferred drink then remember the preferred drink as "
                        "the desired drink.")
    assert "  > remember1(blue soda, desired drink)" in \
        [f"{'  ' * e.depth}> {e.label}" for e in events if isinstance(e, TaskStarted)]
    office.say("You are done.")
    office.experiment("place soda1 on table1")
    office.say("Scan.")
    alice = office.say("Serve Alice.")  # nothing recalled for her: nothing remembered
    assert not any("remember1" in e.label for e in alice if isinstance(e, TaskStarted))
    office.say("Stop.")
    mary = office.say("Serve Mary.")
    assert any("remember1(blue soda, desired drink)" in e.label for e in mary
               if isinstance(e, TaskStarted))
    assert "holding(mary1,soda1)" in office.sim.facts()


def test_resolving_there_is_creates_nothing(office: Session) -> None:
    office.say("Serve Bob.")
    office.say("The goal is that Bob is holding the desired drink.")
    entities = {e.handle for e in office.agent.memory.entities()}
    events = office.say("If there is a preferred drink then scan.")
    assert said(events)[0] == "Okay."  # learned, not done: nothing fits in mind
    assert {e.handle for e in office.agent.memory.entities()} == entities
    tcn = office.agent.tcns["serve1"]
    condition = next(tcn.subtask_condition(n) for n, _ in tcn.subtasks())
    assert {f.name for f in condition} == {"preferred", "drink", "not imagined"}


# ---- yes and no, participles ------------------------------------------------------------
def test_yep_and_nope_answer_questions(office: Session) -> None:
    office.say("Permanently remember the soda as the preferred drink of Mary.")
    office.say("Recall the preferred drink of Mary.")
    assert said(office.say("Ask Mary the preferred drink.")) == ["Blue soda?"]
    office.say("Yep.")
    assert not office.waiting
    assert 'heard(mary1,"Blue soda?")' in office.sim.facts()


def test_a_participle_goal(session: Session) -> None:
    session.say("Clear the fridge.")
    events = session.say("The only goal is that the fridge is opened.")
    assert any(e.label.startswith("open1(fridge)") for e in events if isinstance(e, TaskStarted))
    assert "open(fridge1)" in session.sim.facts()


# ---- a word no entry knows as a verb ----------------------------------------------------
def test_a_new_verb_is_asked_about_and_taught(session: Session, tmp_path: Path) -> None:
    events = session.say("Polish the table.")
    assert said(events) == ['I don\'t know the word "polish". Is it a new task?']
    assert not started(events) and session.waiting
    events = session.say("Yes.")
    assert started(events) == ["polish1(table)"]
    assert said(events) == ["What is the next goal or subtask of polish?"]
    session.say("You are done.")
    path = tmp_path / "k.json"
    session.save(path)
    data = json.loads(path.read_text())
    assert data["version"] >= 3 and data["verbs"] == {"polish": "polish"}
    assert "verb polish (task polish)" in dump_text(load_knowledge(path))
    again = Session(SessionConfig(knowledge=path))
    try:
        assert started(again.say("Polish the counter.")) == ["polish1(counter)"]
    finally:
        again.close()


def test_a_new_verb_declined_changes_nothing(session: Session) -> None:
    tasks = set(session.agent.tcns)
    session.say("Polish the table.")
    assert said(session.say("No.")) == ["Okay."]
    assert set(session.agent.tcns) == tasks and not session.agent.verbs
    assert said(session.say("Polish the table.")) == \
        ['I don\'t know the word "polish". Is it a new task?']


def test_a_typo_of_a_verb_and_an_unknown_word_while_waiting(session: Session) -> None:
    with pytest.raises(UnknownWordError, match='"Moev"') as typo:
        session.say("Moev the fork.")
    assert typo.value.hint == 'Did you mean "move"?'
    session.say("Move the fork onto the table.")
    with pytest.raises(UnknownWordError, match='"Polish"'):  # it waits for the goal
        session.say("Polish the table.")
    assert session.agent.discourse.waiting is not None
    assert not session.agent.discourse.clarifying


def test_knowledge_of_version_2_still_loads_and_diff_shows_verbs(session: Session) -> None:
    old = {"format": "rosie-cli-knowledge", "version": 2, "agent": "normal", "tasks": [],
           "rules": [], "edges": []}
    knowledge = parse_knowledge(json.dumps(old))
    assert knowledge.verbs == {}
    session.say("Polish the table.")
    session.say("Yes.")
    assert diff(knowledge, Knowledge.of(session.agent))[-1] == \
        "+ verb polish (task polish) added"


# ---- the transcripts of words -----------------------------------------------------------
def test_the_house_script_matches_its_golden_trace() -> None:
    script = Path(HOUSE).with_name("house.script")
    session = Session(SessionConfig(world=HOUSE))
    try:
        trace = ScriptRunner(session).run(read_script(script))
        outcome = session.outcome()
    finally:
        session.close()
    assert check(trace, script.with_suffix(".trace")) == []
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"on(fork1,stove1)", "in(mug1,oven1)", "on(juice1,counter1)"} <= set(facts)
    assert outcome["questions"] == 4  # the goal of move, and on-or-in three times


def test_words_transcripts_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "words.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {"on(fork1,table1)", "in(spoon1,drawer1)", "in(mug1,cupboard1)", "in(soda1,fridge1)",
            "in(ketchup1,fridge1)", "open(fridge1)"} <= set(facts)
    assert "> chill1(red ketchup)" in trace
    start = trace.index('I: "Chill the ketchup."')
    assert not any(t.startswith("R: \"What") for t in trace[start:start + 20])
    bad, bad_outcome = run_script(TRANSCRIPTS / "bad-words.script")
    assert sum(1 for t in bad if t.startswith("? ")) == 7
    bad_facts = bad_outcome["facts"]
    assert isinstance(bad_facts, list) and {"on(fork1,table1)", "on(spoon1,table1)"} <= \
        set(bad_facts)
    assert "polish1" not in " ".join(bad)


def test_office_words_transcript_outcomes() -> None:
    trace, outcome = run_script(TRANSCRIPTS / "office" / "words.script")
    facts = outcome["facts"]
    assert isinstance(facts, list)
    assert {'heard(alice1,"The meeting is at 1:00.")', "holding(mary1,soda1)"} <= set(facts)
    alice = trace.index('I: "Serve Alice."')
    stop = trace.index('I: "Stop."', alice)
    assert not any("remember1" in t for t in trace[alice:stop])
