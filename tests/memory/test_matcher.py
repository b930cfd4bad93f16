"""The join matcher: bindings, selectivity, negation, distinctness, variable predicate names."""

from __future__ import annotations

from rosie_cli.memory.facts import State, fact, parse_fact
from rosie_cli.memory.matcher import Condition, holds, match, match_all, unify

STATE = State([
    fact("fork", "e1"), fact("gray", "e1"), fact("grabbable", "e1"), fact("on", "e1", "e2"),
    fact("table", "e2"), fact("surface", "e2"),
    fact("mug", "e3"), fact("grabbable", "e3"), fact("in", "e3", "e4"),
    fact("fridge", "e4"), fact("closed", "e4"), fact("receptacle", "e4"),
])


def test_conjunction_binds_consistently() -> None:
    found = list(match_all([fact("grabbable", "?o"), fact("on", "?o", "?s"),
                            fact("surface", "?s")], STATE))
    assert found == [{"?o": "e1", "?s": "e2"}]


def test_all_solutions_and_initial_bindings() -> None:
    assert sorted(b["?o"] for b in match_all([fact("grabbable", "?o")], STATE)) == ["e1", "e3"]
    assert list(match_all([fact("grabbable", "?o")], STATE, {"?o": "e3"})) == [{"?o": "e3"}]
    assert list(match_all([fact("grabbable", "?o")], STATE, {"?o": "e2"})) == []


def test_negated_conjunction() -> None:
    in_closed = (fact("in", "?o", "?c"), fact("closed", "?c"))
    free = Condition((fact("grabbable", "?o"),), (in_closed,))
    assert [b["?o"] for b in match(free, STATE)] == ["e1"]


def test_distinct_variables() -> None:
    two = Condition((fact("grabbable", "?a"), fact("grabbable", "?b")), distinct=(("?a", "?b"),))
    pairs = {(b["?a"], b["?b"]) for b in match(two, STATE)}
    assert pairs == {("e1", "e3"), ("e3", "e1")}


def test_variable_predicate_name() -> None:
    found = {(b["?r"], b["?x"]) for b in match_all([fact("?r", "?x", "e2")], STATE)}
    assert found == {("on", "e1")}
    assert holds(Condition((fact("?r", "e3", "?d"), fact("receptacle", "?d"))), STATE)


def test_ground_pattern_and_missing_fact() -> None:
    assert holds(Condition((fact("on", "e1", "e2"),)), STATE)
    assert not holds(Condition((fact("on", "e3", "e2"),)), STATE)
    assert not holds(Condition((fact("nothing", "?x"),)), STATE)


def test_unify_and_fact_round_trip() -> None:
    assert unify(fact("on", "?o", "?o"), fact("on", "e1", "e2"), {}) is None
    assert unify(fact("?r", "?o", "e2"), fact("on", "e1", "e2"), {}) == {"?r": "on", "?o": "e1"}
    assert parse_fact(str(fact("on", "e1", "e2"))) == fact("on", "e1", "e2")
    assert parse_fact("closed(e4)") == fact("closed", "e4")


def test_state_changes_are_new_states() -> None:
    changed = STATE.changed(add=[fact("open", "e4")], delete=[fact("closed", "e4")])
    assert fact("closed", "e4") in STATE and fact("closed", "e4") not in changed
    assert changed.named("open") == (fact("open", "e4"),)
    assert STATE.named_first("on", "e1") == (fact("on", "e1", "e2"),)
