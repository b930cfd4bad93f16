"""The paraphrase set (paraphrases.toml) and how a paraphrase is judged: shared by
tests/grammar/test_paraphrases.py and bench/paraphrases.py."""

from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass
from enum import StrEnum
from functools import cache
from pathlib import Path
from typing import Any

from rosie_cli.errors import InputError
from rosie_cli.events import AgentSaid, QuestionKind, TaskStarted
from rosie_cli.grammar.messages import Message
from rosie_cli.session import Session, SessionConfig

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).with_name("paraphrases.toml")


class Expect(StrEnum):
    """What a paraphrase should do: read as the canonical message, start the same task, or
    make the agent ask which is meant."""

    SAME = "same"
    GROUNDED = "grounded"
    ASKS = "asks"


@dataclass(frozen=True)
class Paraphrase:
    kind: str
    world: str | None
    canonical: str
    text: str
    expect: Expect

    @property
    def id(self) -> str:
        return f"{self.expect.value}: {self.text}"


def load() -> list[Paraphrase]:
    data = tomllib.loads(DATA.read_text(encoding="utf-8"))
    out = []
    for line in data["line"]:
        for expect in Expect:
            for text in line.get(expect.value, []):
                out.append(Paraphrase(line["kind"], line.get("world"), line["canonical"], text,
                                      expect))
    return out


def world_source(world: str | None) -> str | None:
    """A built-in world's name as is; a world file relative to the repository."""
    if world is None or "/" not in world:
        return world
    return str(ROOT / world)


@cache
def _session(world: str | None) -> Session:
    """One session per world, for its parser only (names come from the world)."""
    return Session(SessionConfig(world=world_source(world)))


def without_text(value: Any) -> Any:
    """A message with every ``text`` field emptied (how it was typed is not what it means)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        changes = {f.name: without_text(getattr(value, f.name))
                   for f in dataclasses.fields(value)}
        if "text" in changes:
            changes["text"] = ""
        return dataclasses.replace(value, **changes)
    if isinstance(value, tuple):
        return tuple(without_text(v) for v in value)
    return value


def reading(world: str | None, text: str) -> Message | None:
    """The preferred reading of a sentence in that world, or None if it is not understood."""
    try:
        return without_text(_session(world).agent.parser.parse(text))
    except InputError:
        return None


def first_response(world: str | None, text: str) -> tuple[str, bool]:
    """In a fresh session: the first task the sentence starts (or the agent's first words),
    and whether the agent asked a clarification question."""
    session = Session(SessionConfig(world=world_source(world)))
    try:
        events = session.say(text)
    except InputError as error:
        return f"? {error.message}", False
    finally:
        session.close()
    started = next((e.label for e in events if isinstance(e, TaskStarted)), None)
    said = [e for e in events if isinstance(e, AgentSaid)]
    asked = any(e.question is QuestionKind.CLARIFICATION for e in said)
    return started or (said[0].text if said else ""), asked


def holds(p: Paraphrase) -> bool:
    """Whether the paraphrase does what the set says it does."""
    if p.expect is Expect.SAME:
        got = reading(p.world, p.text)
        return got is not None and got == reading(p.world, p.canonical)
    if p.expect is Expect.GROUNDED:
        got, asked = first_response(p.world, p.text)
        return not asked and got == first_response(p.world, p.canonical)[0]
    return first_response(p.world, p.text)[1]
