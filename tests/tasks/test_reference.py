"""Reference resolution by the Givenness Hierarchy (Table 5.3)."""

from __future__ import annotations

import pytest

from rosie_cli.errors import ReferenceError_
from rosie_cli.events import Note, TaskStarted
from rosie_cli.memory.working import Origin
from rosie_cli.session import Session, SessionConfig


def started(events: list[object]) -> list[str]:
    return [e.label for e in events if isinstance(e, TaskStarted)]


def test_the_np_resolves_to_the_believed_object(session: Session) -> None:
    events = session.say("Pick up the green mug.")
    assert started(events)[0] == "pick-up1(green mug)"
    assert "grabbed(mug1)" in session.sim.facts()


def test_it_refers_to_the_dialogue(session: Session) -> None:
    with pytest.raises(ReferenceError_):
        session.say("Pick up it.")
    session.say("Move the spoon onto the table.")
    session.say("The only goal is that it is on the table.")
    assert "on(spoon1,table1)" in session.sim.facts()


def test_ambiguous_the_np_is_chosen_by_the_seed_and_said() -> None:
    picks = set()
    for seed in range(6):
        s = Session(SessionConfig(seed=seed))
        events = s.say("Pick up the utensil.")
        notes = [e.text for e in events if isinstance(e, Note) and "could be" in e.text]
        assert len(notes) == 1 and "gray fork" in notes[0] and "gray spoon" in notes[0]
        again = Session(SessionConfig(seed=seed)).say("Pick up the utensil.")
        assert started(again) == started(events)  # the same seed, the same choice
        picks.add(started(events)[0])
        s.close()
    assert picks == {"pick-up1(gray fork)", "pick-up1(gray spoon)"}


def test_an_unknown_object_is_a_new_entity_that_anchors_when_seen(session: Session) -> None:
    session.say("Move the plate onto the counter.")
    plate = next(e for e in session.agent.memory.entities()
                 if "plate" in session.agent.memory.properties(e.handle))
    assert plate.origin is Origin.DESCRIBED and plate.anchor is None
    session.say("The only goal is that the plate is on the counter.")
    assert session.waiting  # it cannot see a plate: "What do I do next for move?"
    session.say("Open the pantry.")
    assert plate.anchor in {"plate1", "plate2"}
    assert f"on({plate.anchor},counter1)" in session.sim.facts()


def test_a_step_from_a_place_seen_on_an_earlier_visit_is_learned() -> None:
    """"From the table" said in another room: the table is remembered from the kitchen's
    episode, restored, and is where the step takes its object from (it once met an assert)."""
    house = Session(SessionConfig(world="tests/words/house.world"))
    house.say("Go to the storage room.")
    assert "table1" not in house.agent.memory  # out of sight: only remembered
    house.say("Tidy.")
    house.say("Move an object from the table onto the shelves.")
    tcn = house.tcn("tidy")
    (where,) = [d["where"] for _, d in tcn.graph.nodes(data=True) if d.get("where")]
    assert len(where) == 1 and where[0].startswith("on(")
    house.say("You are done.")
    house.close()
