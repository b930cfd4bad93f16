"""The REPL's parts on their own: completer, toolbar, key bindings, style, meta table."""

from __future__ import annotations

from typing import TYPE_CHECKING

from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.keys import Keys
from prompt_toolkit.styles import Style

from rosie_cli.faces.repl import meta
from rosie_cli.faces.repl.completer import make_completer
from rosie_cli.faces.repl.keys import make_key_bindings
from rosie_cli.faces.repl.state import ReplState
from rosie_cli.faces.repl.style import make_style
from rosie_cli.faces.repl.toolbar import sim_time, toolbar_items, toolbar_parts
from rosie_cli.session import Session, SessionConfig

if TYPE_CHECKING:
    from conftest import Recorder


def completions(session: Session, text: str) -> list[str]:
    found = make_completer(session).get_completions(Document(text), CompleteEvent(True))
    return [c.text for c in found]


def test_completes_meta_commands(session: Session) -> None:
    assert completions(session, ":t") == [":tasks", ":tcn"]
    assert completions(session, ":") == [":" + name for name in meta.COMMANDS]


def test_completes_task_names_after_tcn_and_graph(session: Session) -> None:
    session.say("Move the fork onto the table.")
    session.say("The only goal is that the fork is on the table.")
    assert completions(session, ":tcn mo") == ["move", "move1"]
    assert "put-down" in completions(session, ":tcn p")
    assert completions(session, ":graph mo") == ["move", "move1"]
    assert completions(session, ":gr") == [":graph"]
    assert completions(session, ":graph move ") == []


def test_completes_known_words_keeping_a_capital(session: Session) -> None:
    assert "fridge" in completions(session, "Open the fr")
    assert "Move" in completions(session, "Mo")
    after_the = completions(session, "Open the ")  # what fits after a determiner
    assert "fridge" in after_the and "move" not in after_the and "the" not in after_the
    assert all(w in session.agent.lexicon.words() for w in completions(session, "the c"))


def test_completes_experimenter_verbs_and_ids(session: Session) -> None:
    assert completions(session, "!pl") == ["place"]
    assert "fork1" in completions(session, "!place fo")
    assert completions(session, "!place fork1 o") == ["on"]


WIDE = 160


def test_toolbar_drops_whole_items_to_fit_the_width(session: Session,
                                                    recorder: Recorder) -> None:
    state = ReplState(session, recorder.console)
    session.say("Move the fork onto the table.")
    items = ["".join(p[1] for p in item).strip() for _, item in toolbar_items(state)]
    assert toolbar_parts(state, 10) == []  # too narrow for any item: none, not a piece
    for width in range(30, 130, 7):
        text = "".join(part[1] for part in toolbar_parts(state, width))
        assert len(text) <= width
        shown = [item for item in items if item in text]
        # what is shown is whole items only, and always the agent's state
        assert "".join(text.split()) == "".join("".join(shown).split())
        assert "waiting for your answer" in text
    assert all(item in "".join(p[1] for p in toolbar_parts(state, WIDE)) for item in items)


def test_toolbar_tells_the_state(session: Session, recorder: Recorder) -> None:
    state = ReplState(session, recorder.console)
    text = "".join(part[1] for part in toolbar_parts(state, WIDE))
    assert "kitchen" in text and "normal" in text and "ready" in text
    assert "0 tasks, 0 rules" in text
    session.say("Move the fork onto the table.")
    assert "waiting for your answer" in "".join(p[1] for p in toolbar_parts(state, WIDE))
    session.say("The only goal is that the fork is on the table.")
    state.verbose = True
    text = "".join(part[1] for part in toolbar_parts(state, WIDE))
    assert "1 task," in text and "ready" in text and "verbose" in text


def test_toolbar_says_whose_answer_the_agent_waits_for(recorder: Recorder) -> None:
    session = Session(SessionConfig(world="office"))
    try:
        state = ReplState(session, recorder.console)
        session.say('Ask Alice "What drink would you like?".')
        assert "waiting for Alice's answer" in "".join(p[1] for p in toolbar_parts(state))
        session.say("A water.")
        session.say('Ask "Who is my relieving officer?"')
        assert "waiting for your answer" in "".join(p[1] for p in toolbar_parts(state))
    finally:
        session.close()


def test_sim_time() -> None:
    assert sim_time(8 * 3600 + 3 * 60 + 59, 239.4) == "08:03 (t=239s)"


def test_keys_and_style(session: Session, recorder: Recorder) -> None:
    bindings = make_key_bindings(ReplState(session, recorder.console))
    keys = {b.keys for b in bindings.bindings}
    assert (Keys.ControlC,) in keys and (Keys.F2,) in keys
    assert isinstance(make_style(), Style)


def test_help_rows_cover_the_table() -> None:
    usages = [usage for usage, _ in meta.help_rows()]
    assert usages[:len(meta.COMMANDS)] == [c.usage for c in meta.COMMANDS.values()]
    assert "Ctrl-D" in usages and "!CMD" in usages and "Stop." in usages
