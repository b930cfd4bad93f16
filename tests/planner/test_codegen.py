"""Compiled joins and an op's ground models run as Python code made from their shape
(``tasks/planner/codegen.py``): joins that differ only in their constants share one code,
constants are values (never code), and the code does what the matcher does (the property
tests of ``test_grounded.py`` run it through conditional effects, absence tests and the
models of the ops golden transcripts search)."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, State
from rosie_cli.memory.matcher import Condition, holds
from rosie_cli.memory.schema import Effect
from rosie_cli.tasks.planner.codegen import Mode, generated
from rosie_cli.tasks.planner.compiled import join
from rosie_cli.tasks.planner.grounded import conditional, exists


def _effect() -> Effect:
    """Whatever the op's object holds is no longer where it was, unless it is fixed."""
    return Effect(delete=(Fact("on", ("?x", "?y")),),
                  when=Condition((Fact("holds", ("?o", "?x")), Fact("on", ("?x", "?y"))),
                                 ((Fact("fixed", ("?x",)),),), (("?y", "?o"),)))


def test_joins_of_one_shape_share_their_code_and_keep_their_own_constants() -> None:
    state = State([Fact("holds", ("hand", "cup")), Fact("on", ("cup", "table")),
                   Fact("holds", ("arm", "pen")), Fact("on", ("pen", "desk")),
                   Fact("fixed", ("pen",))])
    hand, arm = conditional(_effect(), {"?o": "hand"}), conditional(_effect(), {"?o": "arm"})
    assert hand._applied.__code__ is arm._applied.__code__
    for c, want in ((hand, {Fact("on", ("cup", "table"))}), (arm, set())):
        adds: set[Fact] = set()
        deletes: set[Fact] = set()
        c.apply(state, adds, deletes)
        assert (adds, deletes) == (set(), want)


def test_a_constant_is_a_value_never_code() -> None:
    """Handles and names with quotes, braces and new lines are matched as they are."""
    odd = "x'), (__import__('os'),\n{k0}"
    conj = (Fact("in", ("?x", odd)), Fact(odd, ("?x",)))
    found = exists(conj)
    assert found.joined is not None
    state = State([Fact("in", ("m", odd)), Fact(odd, ("m",))])
    assert found.holds(state) is True
    assert found.holds(State([Fact("in", ("m", odd)), Fact(odd, ("n",))])) is False
    assert holds(Condition(conj), state) is True


def test_a_test_is_made_as_soon_as_its_slots_are_bound() -> None:
    """"Not in the current room" is tested right after the step that binds the room: a
    room the robot is in is given up before the objects seen there are gone through."""
    compiled = join((Fact("in", ("e5", "?l")), Fact("location", ("?l",)),
                     Fact("confirmed", ("?y",))), ((Fact("current", ("?l",)),),))
    assert compiled is not None
    assert [bool(t) for t in compiled.levels] == [False, True, False, False]
    code = generated(compiled, Mode.HOLDS)
    facts = [Fact("in", ("e5", "r1")), Fact("location", ("r1",)), Fact("current", ("r1",))]
    assert code(State(facts + [Fact("confirmed", ("a",))])) is False
    assert code(State([*facts[:2], Fact("confirmed", ("a",))])) is True


def test_an_absence_test_of_several_facts_fails_a_match_only_when_all_hold() -> None:
    """Seen, unless it is in something closed: in a box that is open, or closed but not
    holding it, it is seen."""
    effect = Effect(add=(Fact("seen", ("?x",)),),
                    when=Condition((Fact("near", ("?o", "?x")), Fact("box", ("?c",))),
                                   ((Fact("in", ("?x", "?c")), Fact("closed", ("?c",))),)))
    c = conditional(effect, {"?o": "me"})
    assert c.joined is not None
    near = [Fact("near", ("me", "m")), Fact("box", ("b",))]
    for extra, seen in (([], True), ([Fact("in", ("m", "b"))], True),
                        ([Fact("closed", ("b",))], True),
                        ([Fact("in", ("m", "b")), Fact("closed", ("b",))], False)):
        adds: set[Fact] = set()
        c.apply(State(near + extra), adds, set())
        assert (Fact("seen", ("m",)) in adds) is seen, extra


def _facts(*names: str) -> frozenset[Fact]:
    return frozenset(Fact(n, ("o",)) for n in names)


def test_an_ops_models_change_what_the_first_that_applies_changes() -> None:
    """A model barred by a ground absence test (locked) or one with variables of its own
    (something blocks it) gives way to the next; none applying, None."""
    from rosie_cli.tasks.planner.grounded import GroundCondition, GroundModel, GroundModels

    barred = GroundModel(GroundCondition(_facts("closed"), (_facts("locked"),),
                                         (exists((Fact("blocks", ("?x", "o")),)),)),
                         (_facts("open"), _facts("closed")), ())
    forced = GroundModel(GroundCondition(_facts("closed", "locked")),
                         (_facts("broken", "open"), _facts("closed")), ())
    models = GroundModels((barred, forced))
    assert models.change(State(_facts("closed"))) == barred.fixed
    assert models.change(State(_facts("closed", "locked"))) == forced.fixed
    blocked = State([*_facts("closed", "locked"), Fact("blocks", ("door", "o"))])
    assert models.change(blocked) == forced.fixed
    assert models.change(State([*_facts("closed"), Fact("blocks", ("door", "o"))])) is None


def test_a_fact_a_model_deletes_stays_when_a_conditional_effect_adds_it() -> None:
    """Every fact an instance deletes is deleted, unless some instance adds it."""
    from rosie_cli.tasks.planner.grounded import GroundCondition, GroundModel, GroundModels

    keeps = Effect(add=(Fact("busy", ("?o",)),), when=Condition((Fact("helper", ("?x",)),)))
    frees = Effect(delete=(Fact("held", ("?x",)),), when=Condition((Fact("held", ("?x",)),)))
    model = GroundModel(GroundCondition(), (frozenset(), _facts("busy")),
                        (conditional(keeps, {"?o": "o"}), conditional(frees, {"?o": "o"})))
    change = GroundModels((model,)).change
    assert change(State(_facts("busy"))) == (frozenset(), _facts("busy"))
    helped = State([*_facts("busy", "held"), Fact("helper", ("h",))])
    assert change(helped) == (_facts("busy"), _facts("held"))
