"""The agent in a building it knows only through perception (ch. 5.3.1, 7.3.2-7.3.3): the map
in semantic memory, confirmed versus visible, room snapshots on leaving and arriving, and
entities from descriptions that anchor when they are seen. Real session, real office world."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from rosie_cli.events import AgentSaid, TaskStarted
from rosie_cli.session import Session, SessionConfig


@pytest.fixture
def office() -> Iterator[Session]:
    s = Session(SessionConfig(world="office", seed=0))
    yield s
    s.close()


def belief(session: Session, anchor: str) -> tuple[str, set[str]]:
    """The handle and the unary properties of the belief anchored to a world object."""
    memory = session.agent.memory
    entity = next(e for e in memory.entities() if e.anchor == anchor)
    unary = {f.name for f in memory.state() if f.args == (entity.handle,)}
    return entity.handle, unary


def anchors(session: Session) -> set[str]:
    return {e.anchor for e in session.agent.memory.entities() if e.anchor}


def test_the_map_plans_through_the_hallways(office: Session) -> None:
    building = office.agent.building
    assert building is not None
    assert building.path("wp01", "wp05") == ["wp01", "wp08", "wp09", "wp05"]
    assert building.path("wp05", "wp05") == ["wp05"]


def test_confirmed_outlasts_visible_in_the_same_room(office: Session) -> None:
    def kitchen_objects() -> dict[str, set[str]]:
        return {a: belief(office, a)[1] for a in ("soda1", "apple1", "fork1", "mug1", "fridge1")}

    # the first look around confirmed all of them; only some are in view now
    first = kitchen_objects()
    assert all("confirmed" in facts for facts in first.values())
    office.say("Turn around.")
    turned = kitchen_objects()
    assert all("confirmed" in facts for facts in turned.values())
    in_view = {a for a, facts in first.items() if "visible" in facts}
    now = {a for a, facts in turned.items() if "visible" in facts}
    assert in_view != now  # what is visible changed; what is confirmed did not


def test_leaving_a_room_keeps_only_what_the_task_uses(office: Session) -> None:
    assert {"fork1", "fridge1", "soda1"} <= anchors(office)
    office.say("Go to the copy room.")
    kept = anchors(office)
    assert not {"fork1", "fridge1", "soda1"} & kept  # the kitchen is in a snapshot now
    snapshots = office.agent.episodic.snapshots
    assert any(s.waypoint == "wp01" and any(e.anchor == "fork1" for e in s.entities)
               for s in snapshots)


def test_arriving_restores_a_room_from_its_snapshot_unconfirmed(office: Session) -> None:
    handle, _ = belief(office, "fork1")
    office.say("Go to the copy room.")
    office.experiment("place fork1 on table1")  # moved while the robot was away
    events = office.say("Go to the kitchen.")
    assert any(isinstance(e, TaskStarted) for e in events)
    again, facts = belief(office, "fork1")
    assert again == handle  # the same handle as before it left
    assert "confirmed" in facts  # seen again on arrival, where it is now
    relations = {f for f in office.agent.memory.state() if f.args[:1] == (handle,)}
    assert any(f.name == "on" for f in relations)


def test_a_described_entity_anchors_when_it_is_seen(office: Session) -> None:
    office.say("Find the water.")
    assert office.waiting  # it asked for help
    new = [e for e in office.agent.memory.entities() if e.anchor is None and e.physical]
    assert len(new) == 1 and "water1" not in anchors(office)
    handle = new[0].handle
    events = office.say("The water is in the main office.")
    assert not office.waiting
    assert office.agent.memory.entity(handle).anchor == "water1"
    said = [e.text for e in events if isinstance(e, AgentSaid)]
    assert said[-1] == "I'm ready for a new task."


def test_a_reference_to_nothing_in_the_building_is_refused(office: Session) -> None:
    from rosie_cli.errors import InputError

    with pytest.raises(InputError):
        office.say("Go to the attic.")
    events = office.say("Go to the copy room.")  # and the session goes on
    assert any(isinstance(e, TaskStarted) for e in events)


def test_going_somewhere_in_the_original_test_env_map() -> None:
    from tests.conftest import shared_maps

    session = Session(SessionConfig(world=str(shared_maps() / "test_env.info"), seed=0))
    try:
        session.say("Go to the copy room.")
        facts = session.outcome()["facts"]
        assert isinstance(facts, list)
        copy_room = next(f for f in facts if f.startswith("at(robot,"))
        building = session.agent.building
        assert building is not None
        assert building.places[copy_room[9:-1]].name == "copy room"
    finally:
        session.close()
