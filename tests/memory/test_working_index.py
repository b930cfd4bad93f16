"""Working memory's own index (facts by name, by name and first argument) and its entity order
follow every change: facts added and removed, relations replaced, entities gone and back."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from rosie_cli.memory.facts import Fact
from rosie_cli.memory.ontology import default_ontology
from rosie_cli.memory.working import EntityKind, Origin, WorkingMemory

NAMES = ("on", "in", "holding", "contains", "red", "visible")
facts = st.builds(lambda n, a, b: Fact(n, (a,) if n in ("red", "visible") else (a, b)),
                  st.sampled_from(NAMES), st.sampled_from(["e1", "e2", "e3", "robot"]),
                  st.sampled_from(["e1", "e2", "water"]))
steps = st.lists(st.one_of(
    st.tuples(st.just("add"), facts), st.tuples(st.just("remove"), facts),
    st.tuples(st.just("relations"), st.lists(facts, max_size=4)),
    st.tuples(st.just("forget"), st.sampled_from(["e1", "e2", "e3"])),
    st.tuples(st.just("new"), st.just(None))), max_size=30)


@settings(max_examples=200, deadline=None)
@given(steps)
def test_the_index_is_what_the_facts_say(changes: list[tuple[str, object]]) -> None:
    memory = WorkingMemory(default_ontology())
    for _ in range(3):
        memory.new_entity(EntityKind.OBJECT, Origin.PERCEIVED)
    for kind, what in changes:
        if kind == "add" and isinstance(what, Fact):
            memory.add_fact(what)
        elif kind == "remove" and isinstance(what, Fact):
            memory.remove_fact(what)
        elif kind == "relations" and isinstance(what, list):
            memory.set_relations([f for f in what if f.name in ("on", "in")])
        elif kind == "forget" and isinstance(what, str) and what in memory:
            memory.remove_entity(what)
        elif kind == "new":
            memory.new_entity(EntityKind.PERSON, Origin.PERCEIVED)
        everything = memory.facts()
        for name in NAMES:
            assert memory.named(name) == [f for f in everything if f.name == name]
            for first in ("e1", "e2", "e3", "robot"):
                assert memory.named_first(name, first) == \
                    [f for f in everything if f.name == name and f.args[0] == first]
        handles = [e.handle for e in memory.entities()]
        assert handles == ["robot", *sorted((h for h in handles if h != "robot"),
                                            key=lambda h: int(h[1:]))]
        assert [e.handle for e in memory.physical()] == \
            [e.handle for e in memory.entities() if e.physical]
    memory.restore_entity("e2", EntityKind.OBJECT, Origin.PERCEIVED, None, None, None)
    handles = [e.handle for e in memory.entities()]  # back in its place among the others
    assert "e2" in handles and handles == ["robot", *sorted(handles[1:], key=lambda h: int(h[1:]))]
