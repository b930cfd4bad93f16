"""Issue 15's REPL: completion of what fits at the cursor, the input line coloured by word
class, errors on whole words with examples fitted to the world (once), :snapshot, :save into
a missing folder, and rosie run naming the world a script was written for."""

from __future__ import annotations

import struct
import time
import zlib
from pathlib import Path
from typing import TYPE_CHECKING

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from rosie_cli.errors import ParseError, UnknownWordError
from rosie_cli.faces.repl import run_repl
from rosie_cli.faces.repl.completer import make_completer
from rosie_cli.faces.repl.lexer import SentenceLexer
from rosie_cli.faces.script import ScriptRunner, parse_script
from rosie_cli.grammar.lexicon import Lexicon
from rosie_cli.grammar.parser import SentenceParser
from rosie_cli.grammar.words import WordKind, vocabulary
from rosie_cli.session import Session, SessionConfig

if TYPE_CHECKING:
    from conftest import Recorder

ENTER, CTRL_D = "\r", "\x04"


def completions(session: Session, text: str) -> list[str]:
    found = make_completer(session).get_completions(Document(text), CompleteEvent(True))
    return [c.text for c in found]


def drive(session: Session, recorder: Recorder, tmp_path: Path, *lines: str) -> int:
    keys = "".join(line + ENTER for line in lines) + CTRL_D + CTRL_D
    with create_pipe_input() as pipe:
        pipe.send_text(keys)
        return run_repl(session, recorder.console, knowledge=None,
                        history_path=tmp_path / "history", input=pipe, output=DummyOutput())


# ---- completion ---------------------------------------------------------------------------
def test_the_grammar_s_own_words_complete(session: Session) -> None:
    assert completions(session, "The only g") == ["goal"]
    assert "only" in completions(session, "The o")
    assert "that" in completions(session, "The goal is t")
    assert "steps" in completions(session, "What are the s") or \
        "steps" in vocabulary(session.agent.parser.grammar, session.agent.lexicon).kinds


def test_nouns_after_a_determiner_believed_things_first(session: Session) -> None:
    after = completions(session, "Move the ")
    believed = {"fork", "mug", "spoon", "table", "counter", "gray", "green"}
    assert believed <= set(after)
    assert "move" not in after and "the" not in after and "onto" not in after
    first = after[:len(believed) + 20]
    assert "fork" in first and "furniture" not in first  # believed before the lexicon's
    assert completions(session, "Move the f")[:2] == ["fork", "fridge"]


def test_verbs_at_the_start_and_relations_after_the_object(session: Session) -> None:
    start = completions(session, "")
    assert start[0] in session.agent.lexicon.classes[
        next(c for c in session.agent.lexicon.classes if c.value == "verbs")]
    assert "Move" in completions(session, "Mo")
    assert "onto" in completions(session, "Move the fork o")


def test_names_are_the_believed_people_and_known_rooms(tmp_path: Path) -> None:
    office = Session(SessionConfig(world="office"))
    try:
        rooms = completions(office, "Go to the c")
        assert "conference" in rooms and "central" in rooms
        assert "Mary" in completions(office, "Ask M")
        known = office.known_words()
        named = {w for n in (*known.people, *known.rooms) for w in n.split()}
        truth = {str(o["name"]).split()[0] for o in office.sim.objects() if o.get("name")}
        offered = set(completions(office, "Ask "))
        assert not (truth - named) & offered  # a name the agent does not know is not offered
    finally:
        office.close()


def test_completion_is_fast_enough_per_keystroke(session: Session) -> None:
    completions(session, "Move the ")
    began = time.perf_counter()
    for text in ("The only g", "Move the fork onto the t", "", "If the "):
        completions(session, text)
    assert (time.perf_counter() - began) / 4 < 0.05


# ---- highlighting -------------------------------------------------------------------------
def test_the_input_line_is_coloured_by_word_class(session: Session) -> None:
    line = 'Please move the gray frob onto the table. Say "hi there" 3'
    pieces = SentenceLexer(session).lex_document(Document(line))(0)
    by_word = {text: style for style, text in pieces if text.strip()}
    assert by_word["move"] == "class:word.verb"
    assert by_word["the"] == by_word["Please"] == "class:word.closed"
    assert by_word["gray"] == "class:word.adjective"
    assert by_word["table"] == "class:word.noun"
    assert by_word["onto"] == "class:word.relation"
    assert by_word["frob"] == "class:word.unknown"
    assert by_word['"hi there"'] == "class:word.quote"
    assert "".join(text for _, text in pieces) == line


def test_closed_class_words_come_from_the_grammar() -> None:
    parser = SentenceParser(Lexicon.load())
    words = vocabulary(parser.grammar, parser.lexicon)
    for word in ("only", "goal", "that", "if", "otherwise", "undo"):
        assert WordKind.CLOSED in words.kinds[word], word
    assert words.kind("zzyzx") is WordKind.UNKNOWN


# ---- errors on whole words ----------------------------------------------------------------
def test_a_missing_determiner_marks_the_whole_noun() -> None:
    parser = SentenceParser(Lexicon.load())
    with pytest.raises(ParseError) as caught:
        parser.parse("Move fork onto the table.")
    error = caught.value
    assert error.message == 'A determiner is missing before "fork".'
    assert error.hint == 'Did you mean "the fork"?'
    assert error.corrections == ("Move the fork onto the table.",)
    assert error.marked().splitlines()[1] == "     ^^^^"
    with pytest.raises(ParseError) as both:
        parser.parse("Move fork onto table.")
    assert both.value.message == 'A determiner is missing before "fork" and "table".'
    assert both.value.corrections == ("Move the fork onto the table.",)
    assert both.value.marked().splitlines()[1] == "     ^^^^      ^^^^^"


def test_every_unknown_word_is_named() -> None:
    parser = SentenceParser(Lexicon.load())
    with pytest.raises(UnknownWordError) as caught:
        parser.parse("Moev the frok onto the table.")
    error = caught.value
    assert error.message == 'I don\'t know the words "Moev" and "frok".'
    assert '"move" for "Moev"' in error.hint and '"fork" for "frok"' in error.hint
    assert error.marked().splitlines()[1] == "^^^^     ^^^^"


def test_examples_fit_the_world_and_question_and_come_once(
        session: Session, recorder: Recorder, tmp_path: Path) -> None:
    drive(session, recorder, tmp_path, "Move fork onto table.", "Blorp the zig.",
          "Move the fork onto the table.", "Frobnicate the table.")
    text = recorder.text
    assert "You could say:\n  Move the fork onto the table." in text  # the correction
    assert text.count("You could say, for example:") == 1
    assert "Move the gray fork onto the counter." in text  # the world's things
    session2 = Session()
    try:
        session2.say("Move the fork onto the table.")
        recorder2 = type(recorder)()
        drive(session2, recorder2, tmp_path, "Blorp the zig.")
        assert "The only goal is that the gray fork is in the cupboard." in recorder2.text
    finally:
        session2.close()


# ---- :snapshot, :save, :world -------------------------------------------------------------
def _png_size_and_pixels(path: Path) -> tuple[int, int, bytes]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    at, chunks = 8, b""
    while at < len(data):
        (length,), kind = struct.unpack(">I", data[at:at + 4]), data[at + 4:at + 8]
        if kind == b"IDAT":
            chunks += data[at + 8:at + 8 + length]
        at += 12 + length
    return width, height, zlib.decompress(chunks)


def test_snapshot_writes_a_png_of_both_views(session: Session, recorder: Recorder,
                                             tmp_path: Path) -> None:
    target = tmp_path / "scene.png"
    drive(session, recorder, tmp_path, f":snapshot {target}")
    width, height, raw = _png_size_and_pixels(target)
    assert (width, height) == (800, 300)
    assert len(raw) == height * (1 + 3 * width)
    rows = [raw[r * (1 + 3 * width) + 1:(r + 1) * (1 + 3 * width)] for r in range(height)]
    left = {row[i:i + 3] for row in rows[::10] for i in range(0, 3 * 400, 30)}
    right = {row[i:i + 3] for row in rows[::10] for i in range(3 * 400, 3 * width, 30)}
    assert len(left) > 5 and len(right) > 5  # not uniform, either half
    assert f"Saved a picture of the scene to {target}" in recorder.text


def test_snapshot_and_save_into_a_missing_folder_are_errors(
        session: Session, recorder: Recorder, tmp_path: Path) -> None:
    session.say("Move the fork onto the table.")
    session.say("The only goal is that the fork is on the table.")
    missing = tmp_path / "no" / "such"
    drive(session, recorder, tmp_path, f":save {missing / 'k.json'}",
          f":snapshot {missing / 's.png'}", ":snapshot picture.txt")
    assert " ".join(recorder.text.split()).count("does not exist") == 2
    assert "a snapshot is a PNG file" in recorder.text
    assert not (tmp_path / "no").exists()


# ---- rosie run ----------------------------------------------------------------------------
def test_a_script_for_another_world_names_it(session: Session) -> None:
    said: list[str] = []
    runner = ScriptRunner(session, errors=said.append)
    runner.run(parse_script("Go to the conference room.\nGo to the attic.\n"), "s.script")
    assert len(said) == 1
    assert said[0].startswith('s.script:1: "conference" is a name in the built-in world ')
    assert "try --world office" in said[0] or "try --world guide" in said[0]


def test_the_empty_prompt_is_coloured_without_waiting_for_the_grammar() -> None:
    """The first prompt is drawn while the grammar may still be building (issue 14)."""
    s = Session(SessionConfig(world="office", seed=3))
    try:
        s.agent.learn_verbs(["empty-prompt-verb"])  # a lexicon no parser was built for yet
        lines = SentenceLexer(s).lex_document(Document(""))
        assert lines(0) == [("", "")]
        assert not s.agent.parser.ready
        plain = SentenceLexer(s).lex_document(Document("Open the door."))(0)
        assert plain == [("", "Open the door.")] and not s.agent.parser.ready  # no wait
        assert s.agent.parser.grammar is not None  # built (the first parse would wait)
        styled = SentenceLexer(s).lex_document(Document("Open the door."))(0)
        assert any(style for style, _ in styled)
    finally:
        s.close()
