"""What the agent learns from and about its thinking and talking subtasks (ch. 7.4): action
models from experience, goals whose arguments are only imagined, and things remembered from
other rooms coming back to mind."""

from __future__ import annotations

from rosie_cli.memory.facts import Fact, State, fact
from rosie_cli.memory.ontology import default_ontology
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.memory.vocabulary import SAYS
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks.goaltest import goal_as_it_fits
from rosie_cli.tasks.innate.communication import question_of
from rosie_cli.tasks.learning.experience import experienced_model

MODIFIERS = frozenset({"preferred", "desired", "recalled"})
ASK = Op("ask1", (Arg("arg1", "q"), Arg("arg2", "p")))


def test_an_ask_model_keeps_the_answer_not_what_came_into_view_on_the_way() -> None:
    before = State([fact("question", "q"), fact(SAYS, "q", "What drink?"),
                    fact("person", "p")])
    after = State([*before, fact("answer", "a"), fact("answered", "a"), fact("water", "a"),
                   fact("not-confirmed", "a"), fact("heard", "q", "p"),
                   # what finding the person on the way brought into view
                   fact("cylinder", "p"), fact("recalled", "p"), fact("in", "p", "room5"),
                   fact("desk", "d"), fact("in", "d", "room5")])
    model = experienced_model(ASK, before, after, default_ontology(), MODIFIERS)
    assert model is not None and model.op == Op("ask1", (Arg("arg1", "?a1"), Arg("arg2", "?a2")))
    added = set(model.effects[0].add)
    assert added == {fact("answer", "a"), fact("answered", "a"), fact("water", "a"),
                     fact("not-confirmed", "a"), fact("heard", "?a1", "?a2")}
    assert model.condition.positive == (fact(SAYS, "?a1", "What drink?"),)


def test_a_model_is_specific_to_the_tasks_words_not_to_what_fitted_them() -> None:
    """Asking to confirm "the preferred drink" gave a yes when it was a soda: the model is
    about the preferred drink (so it serves for Bob's water too), not about sodas."""
    before = State([fact("preferred", "s"), fact("recalled", "s"), fact("soda", "s"),
                    fact("drink", "s"), fact("food", "s"), fact("person", "p")])
    after = State([*before, fact("answer", "y"), fact("yes", "y"), fact("heard", "s", "p")])
    op = Op("ask1", (Arg("arg1", "s"), Arg("arg2", "p")))
    model = experienced_model(op, before, after, default_ontology(), MODIFIERS,
                              (("preferred", "drink"),))
    assert model is not None
    assert set(model.condition.positive) == {fact("preferred", "?a1"), fact("recalled", "?a1"),
                                             fact("drink", "?a1")}
    fallback = experienced_model(op, before, after, default_ontology(), MODIFIERS)
    assert fallback is not None and fact("soda", "?a1") in fallback.condition.positive


def test_a_remember_model_keeps_the_modifier_it_gave() -> None:
    before = State([fact("water", "w"), fact("desired", "d"), fact("imagined", "d")])
    after = State([*before, fact("desired", "w")])
    op = Op("remember1", (Arg("arg1", "w"), Arg("arg2", "d")))
    model = experienced_model(op, before, after, default_ontology(), MODIFIERS)
    assert model is not None and model.effects[0].add == (fact("desired", "?a1"),)


def test_the_goal_follows_what_comes_to_fit_its_imagined_argument() -> None:
    goal = Fact("^goal", ("holding", "mary", "g"))
    state = State([goal, fact("imagined", "g"), fact("desired", "g"), fact("drink", "g"),
                   fact("drink", "soda"), fact("water", "w")])
    assert goal_as_it_fits(state) == state  # nothing is desired yet
    remembered = State([*state, fact("desired", "soda")])
    seen = goal_as_it_fits(remembered)
    assert Fact("^goal", ("holding", "mary", "soda")) in seen and goal not in seen


def test_a_confirming_question_says_what_the_thing_is_not_what_the_agent_thinks() -> None:
    assert question_of(State(), "w", "preferred water") == "Water?"
    assert question_of(State(), "s", "blue soda") == "Blue soda?"
    asked = State([fact(SAYS, "q", "What drink would you like?")])
    assert question_of(asked, "q", "question") == "What drink would you like?"


def test_drinks_seen_elsewhere_come_back_to_mind_without_old_thoughts() -> None:
    session = Session(SessionConfig(world="office"))
    try:
        for line in ("Go to the main office.", "Scan.", "Remember the water as the desired drink."):
            session.say(line)
        memory, rooms = session.agent.memory, session.agent.rooms
        water = next(e.handle for e in memory.entities() if memory.has("water", e.handle))
        assert memory.has("desired", water)
        session.say("Go to the kitchen.")
        snapshot = session.agent.episodic.latest("wp02")
        assert snapshot is not None and Fact("desired", (water,)) in next(
            r.facts for r in snapshot.entities if r.handle == water)
        session.say("Go to the copy room.")
        assert water not in memory, "the main office's water is not in mind in the copy room"
        back = rooms.recollect(frozenset({"drink"}))
        assert water in back and "soda" in {memory.category(h) for h in back}
        assert memory.has("water", water) and not memory.has("desired", water)
        assert Fact("in", (water, rooms.location("wp02"))) in memory.state()
        rooms.forget(back)
        assert water not in memory
    finally:
        session.close()


def test_innate_tasks_check_their_arguments_before_starting() -> None:
    from rosie_cli.tasks.innate.checks import failed_check
    from rosie_cli.world.types import Failure

    state = State([fact("person", "bob"), fact("table", "t"), fact("imagined", "pref"),
                   fact("soda", "s")])
    give = Op("give1", (Arg("arg1", "s"), Arg("arg2", "t", "to")))
    assert failed_check(give, state) is Failure.NOT_A_PERSON
    assert failed_check(Op("give1", (Arg("arg1", "s"), Arg("arg2", "bob", "to"))), state) \
        is None
    ask = Op("ask1", (Arg("arg1", "pref"), Arg("arg2", "bob")))
    assert failed_check(ask, state) is Failure.ONLY_DESCRIBED
    assert failed_check(Op("wait1", (Arg("until", "pref", "visible"),)), state) \
        is Failure.ONLY_DESCRIBED
    assert failed_check(Op("wait1", (Arg("arg1", "10 seconds"),)), state) is None
