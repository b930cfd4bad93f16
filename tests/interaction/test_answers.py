"""Questions (issue 15): answers read off the goal graph, the decisions, the stack and beliefs,
in a building no transcript was written for; a question changes nothing."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid
from rosie_cli.grammar.asking import Asked, Question
from rosie_cli.grammar.lexicon import Lexicon, gerund
from rosie_cli.grammar.parser import SentenceParser
from rosie_cli.interaction.goal_words import GraphWords, sentences
from rosie_cli.memory.facts import Fact
from rosie_cli.memory.schema import Arg, Op
from rosie_cli.session import Session, SessionConfig
from rosie_cli.tasks import loops
from rosie_cli.tasks.branches import join
from rosie_cli.tasks.tcn import TERMINAL, SlotType, TaskConceptNetwork

ANNEX = Path(__file__).resolve().parents[1] / "worlds" / "annex.world"
#: "stash": the apple in the drawer under the kitchen's counter, the drawer closed
STASH = ("Go to the kitchen.", "Stash the apple.",
         "The only goal is that the apple is in the drawer and the drawer is closed.")


@pytest.fixture(scope="module")
def annex() -> Iterator[Session]:
    s = Session(SessionConfig(world=str(ANNEX), seed=0))
    for line in STASH:
        s.say(line)
    yield s
    s.close()


def said(session: Session, line: str) -> str:
    return " ".join(e.text for e in session.say(line) if isinstance(e, AgentSaid))


@pytest.mark.parametrize(("verb", "ing"), [("go", "going"), ("stash", "stashing"),
                                           ("serve", "serving"), ("put", "putting"),
                                           ("open", "opening"), ("tie", "tying"),
                                           ("see", "seeing"), ("wait", "waiting")])
def test_gerunds(verb: str, ing: str) -> None:
    assert gerund(verb) == ing


@pytest.mark.parametrize(("text", "asked"), [
    ("What is the goal of stash?", Asked.GOAL), ("what's the goal for stash", Asked.GOAL),
    ("What are the goals of stash?", Asked.GOAL), ("What are the steps to stash?", Asked.STEPS),
    ("How would you stash the apple?", Asked.HOW), ("Why did you open the drawer?", Asked.WHY),
    ("Why are you opening the drawer?", Asked.WHY_NOW), ("What are you doing now?", Asked.DOING),
    ("What do you know about the apple?", Asked.ABOUT), ("Where's the apple?", Asked.WHERE),
])
def test_questions_parse_in_their_paraphrases(text: str, asked: Asked) -> None:
    parser = SentenceParser(Lexicon.load().with_verbs({"stash": "stash"}))
    message = parser.parse(text)
    assert isinstance(message, Question) and message.asked is asked


def test_goal_graph_in_words_with_branch_and_loop() -> None:
    """A graph of our own: an implicit argument, a branch that rejoins and a count loop."""
    tcn = TaskConceptNetwork("tidy1", "tidy")
    thing = tcn.add_slot(SlotType.OBJECT, "arg1").id
    bin_ = tcn.add_slot(SlotType.OBJECT, None, ("bin",)).id
    goal1 = tcn.add_goal("start", (Fact("in", (thing, bin_)),))
    goal2 = tcn.add_goal(goal1, condition=[f"open({bin_})"])
    tcn.add_steps(goal2, (tcn.add_subtask(goal2, Op("close1", (Arg("arg1", bin_),))),))
    after = join(tcn, goal1, goal2)
    repeat, exit_ = loops.add_loop(tcn, after, loops.LoopKind.COUNT, count=2)
    body, _ = loops.add_step(tcn, repeat, Op("turn1", (Arg("arg1", "left"),)))
    loops.close(tcn, body, repeat)
    tcn.add_next(exit_, TERMINAL)
    words = GraphWords(tcn, {thing: "the cup"}, lambda t: t.rstrip("0123456789"))
    text = sentences(words.clauses(), words.opening())
    assert text == ("To tidy the cup, I make sure that the cup is in the bin. Then if the bin "
                    "is open, I close the bin. Then I do this 2 times: I turn left.")


def test_goal_and_how_name_the_things_asked_about(annex: Session) -> None:
    assert said(annex, "What is the goal of stash?") == (
        "To stash the object, I make sure that the object is in the drawer and the drawer is "
        "closed.")
    assert "the green mug is in the drawer" in said(annex, "How do you stash a green mug?")
    with pytest.raises(InputError, match="juggle"):
        annex.say("What is the goal of juggle?")
    assert said(annex, "What is the goal of serve?").startswith("I don't know how to serve")


def test_why_names_the_goal_and_how_it_was_chosen(annex: Session) -> None:
    answer = said(annex, "Why did you open the drawer?")
    assert answer.startswith("I chose to open the drawer to stash the red apple: the goal "
                             "was that the red apple is in the drawer")
    assert "plan" in answer
    said(annex, "Put the apple on the counter.")  # the drawer opened to take it out
    said(annex, "Close the drawer.")
    said(annex, "Stash the apple.")  # now by the rules learned by explaining the plan
    again = said(annex, "Why did you open the drawer?")
    assert "A rule I learned chose it" in again and STASH[2].rstrip(".") in again
    assert said(annex, "Why did you open the door?") == "I did not open the door."


def test_questions_change_nothing_and_leave_the_question_open(annex: Session) -> None:
    before = annex.knowledge().to_json()
    annex.say("Welcome Dana.")
    annex.say("Yes.")  # a new task: what is its goal?
    assert annex.waiting
    assert said(annex, "What are you doing?") == (
        "I am welcoming Dana, and I am waiting for you to answer my question.")
    assert said(annex, "Why are you welcoming Dana?") == "I am welcoming Dana: you asked me to."
    assert "Eve" in said(annex, "Where is Eve?") or "I don't know where" in said(
        annex, "Where is Eve?")
    assert annex.waiting
    assert said(annex, "What do you know about the stapler?").startswith("I know nothing")
    annex.say("Stop.")
    assert annex.knowledge().to_json() == before


def test_where_says_the_support_and_when_it_was_seen(annex: Session) -> None:
    answer = said(annex, "Where is the apple?")
    assert answer.startswith("The red apple is in the drawer in the kitchen") or \
        answer.startswith("The red apple is on the counter")
    assert "I can see it now" in answer or "I last saw it" in answer


def test_an_if_with_no_else_asks_what_to_do_otherwise() -> None:
    """None of the branches taught holds: the agent names them and asks for the else."""
    s = Session(SessionConfig(world=str(ANNEX), seed=0))
    try:
        for line in ("Go to the kitchen.", "Tidy the fork.",
                     "If the fork is a utensil, then the only goal is that the fork is in the "
                     "drawer."):
            s.say(line)
        assert said(s, "Tidy the apple.").endswith(
            "I know what to do for tidy if the red apple is a utensil. What should I do "
            "otherwise?")
        s.say("The only goal is that the apple is on the counter.")  # the else branch
        assert not s.waiting
        assert "otherwise I make sure that the object is on the counter" in said(
            s, "What is the goal of tidy?")
    finally:
        s.close()


def test_why_now_names_the_tasks_a_waiting_step_serves() -> None:
    """A step that waits for help (find) inside a task being taught (fetch)."""
    s = Session(SessionConfig(world=str(ANNEX), seed=0))
    try:
        s.say("Fetch the stapler.")
        s.say("Find the stapler.")  # nothing of the kind here: it asks for help
        assert s.waiting
        assert said(s, "Why are you finding the stapler?") == (
            "I am looking for the stapler to fetch the stapler. You told me to.")
        assert said(s, "Why are you fetching the stapler?") == (
            "I am fetching the stapler: you asked me to.")
        assert said(s, "Why are you opening the drawer?").startswith(
            "I am not opening the drawer now. I am looking for the stapler")
        assert s.waiting
    finally:
        s.close()
