"""The installed ``rosie`` command in a pseudo-terminal, as a person uses it."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

pexpect = pytest.importorskip("pexpect")

ROSIE = Path(sys.executable).parent / "rosie"
PROMPT = "you> "
STARTUP_S = 5
CPR_REQUEST = "\x1b\\[6n"  # prompt_toolkit asks the terminal where the cursor is
CPR_ANSWER = "\x1b[1;1R"
SGR = "(?:\x1b\\[[0-9;]*m)*"  # colour changes between the words of the toolbar


class Terminal:
    """A child in a pty, answering cursor-position requests as a real terminal does (else
    prompt_toolkit waits a second for each answer and hides the bottom toolbar)."""

    def __init__(self, child: Any) -> None:
        self.child = child

    def expect(self, pattern: Any, timeout: float = 10) -> None:
        while self.child.expect([CPR_REQUEST, pattern], timeout=timeout) == 0:
            self.child.send(CPR_ANSWER)

    def type(self, line: str) -> None:
        self.child.sendline(line)


@pytest.fixture
def rosie(tmp_path: Path) -> Iterator[Terminal]:
    if not ROSIE.exists():
        pytest.skip(f"no rosie command next to {sys.executable} (install the project)")
    env = {k: v for k, v in os.environ.items() if not k.startswith("XDG_")}
    env.update(HOME=str(tmp_path), TERM="xterm")
    child = pexpect.spawn(str(ROSIE), [], env=env, encoding="utf-8", dimensions=(40, 120))
    yield Terminal(child)
    if child.isalive():
        child.terminate(force=True)


def test_a_person_teaches_a_task_then_quits(rosie: Terminal, tmp_path: Path) -> None:
    rosie.expect(PROMPT, timeout=STARTUP_S)
    rosie.expect(f"world {SGR}kitchen")  # the bottom toolbar
    rosie.type("Move the fork onto the table.")
    rosie.expect("What is the next goal or subtask of move\\?")
    rosie.expect("waiting for your answer")
    rosie.type("The only goal is that the fork is on the table.")
    rosie.expect("I'm ready for a new task.")
    rosie.expect(PROMPT)
    rosie.type("Blorp the zig.")
    rosie.expect('I don\'t know the words "Blorp" and "zig".')
    rosie.expect(PROMPT)
    rosie.child.sendcontrol("c")  # at an empty prompt: the session goes on
    rosie.type(":tasks")
    rosie.expect("move1")
    rosie.expect(PROMPT)
    rosie.child.sendcontrol("d")
    rosie.expect("not saved")  # what was taught would be lost: it asks where to save it
    rosie.expect("Save to file")
    saved = tmp_path / "taught.json"
    rosie.type(str(saved))
    rosie.expect("Saved what the agent learned")
    rosie.expect(pexpect.EOF)
    rosie.child.close()
    assert rosie.child.exitstatus == 0
    assert '"word": "move"' in saved.read_text(encoding="utf-8")
    history = tmp_path / ".local" / "share" / "rosie_cli" / "history"
    assert "+Move the fork onto the table." in history.read_text(encoding="utf-8")


def test_tab_completes_goal_after_the_only(rosie: Terminal) -> None:
    rosie.expect(PROMPT, timeout=STARTUP_S)
    rosie.child.send("The only g")
    rosie.child.send("\t")
    rosie.expect("goal")
    rosie.child.send(" is that the fork is on the table.\r")
    rosie.expect("I'm not learning a task right now")  # the completed sentence was read
    rosie.expect(PROMPT)
    rosie.child.sendcontrol("d")
    rosie.expect(pexpect.EOF)


def test_snapshot_writes_a_png(rosie: Terminal, tmp_path: Path) -> None:
    rosie.expect(PROMPT, timeout=STARTUP_S)
    target = tmp_path / "scene.png"
    rosie.type(f":snapshot {target}")
    rosie.expect("Saved a picture of the scene")
    rosie.expect(PROMPT)
    rosie.child.sendcontrol("d")
    rosie.expect(pexpect.EOF)
    data = target.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data[16:24] == (800).to_bytes(4, "big") + (300).to_bytes(4, "big")
    assert len(set(data[100:4000])) > 20  # compressed pixels of a picture, not one colour


def test_the_first_sentence_typed_at_once_is_understood(rosie: Terminal) -> None:
    # typed before the prompt shows, while the grammar may still be building: the first
    # parse waits for it (issue 14)
    rosie.type("Move the fork onto the table.")
    rosie.expect(PROMPT, timeout=STARTUP_S)
    rosie.expect("What is the next goal or subtask of move\\?")
    rosie.type("The only goal is that the fork is on the table.")
    rosie.expect("I'm ready for a new task.")
    rosie.expect(PROMPT)
    rosie.child.sendcontrol("d")
    rosie.expect("Save to file")
    rosie.type("")
    rosie.expect(pexpect.EOF)
