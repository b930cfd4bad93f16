"""Example sentences after an error, fitted to the world and to the question being answered:
made of the things the agent believes in and the rooms it knows (``Session.known_words``),
for what it waits to be told (``Session.question``). Each is checked with the agent's own
parser, so an example always reads. The REPL shows them once a session (``ReplState``)."""

from __future__ import annotations

from collections.abc import Callable

from rosie_cli.errors import RosieError
from rosie_cli.events import QuestionKind
from rosie_cli.session import Session
from rosie_cli.views import KnownWords

Template = Callable[[KnownWords], str | None]


def _first(things: tuple[str, ...], other_than: str | None = None) -> str | None:
    return next((t for t in things if t != other_than), None)


def _move(k: KnownWords) -> str | None:
    thing, place = _first(k.grabbable), _first(k.surfaces)
    return f"Move the {thing} onto the {place}." if thing and place else None


def _pick_up(k: KnownWords) -> str | None:
    thing = _first(k.grabbable)
    return f"Pick up the {thing}." if thing else None


def _open(k: KnownWords) -> str | None:
    thing = _first(k.openable)
    return f"Open the {thing}." if thing else None


def _goal(k: KnownWords) -> str | None:
    thing, place = _first(k.grabbable), _first(k.receptacles) or _first(k.surfaces)
    relation = "in" if place in k.receptacles else "on"
    return f"The only goal is that the {thing} is {relation} the {place}." \
        if thing and place else None


def _go(k: KnownWords) -> str | None:
    room = _first(k.rooms)
    return f"Go to the {room}." if room and len(k.rooms) > 1 else None


def _where(k: KnownWords) -> str | None:
    thing, place = _first(k.grabbable), _first(k.receptacles)
    return f"The {thing} is in the {place}." if thing and place else None


def _done(k: KnownWords) -> str:
    return "You are done."


TEMPLATES: dict[QuestionKind | None, tuple[Template, ...]] = {
    None: (_move, _pick_up, _open, _go),
    QuestionKind.NEXT_GOAL_OR_SUBTASK: (_goal, _pick_up, _done),
    QuestionKind.NEXT_SUBTASK: (_pick_up, _go, _done),
    QuestionKind.LIST_ITEM: (_pick_up, _open, _done),
    QuestionKind.FIND_HELP: (_where,),
    QuestionKind.CLARIFICATION: (lambda k: "Yes.", lambda k: "No."),
}


def fitted_examples(session: Session, limit: int = 3) -> tuple[str, ...]:
    """A few sentences that could be said now, in this world; () if none can be made."""
    known = session.known_words()
    out: list[str] = []
    for template in TEMPLATES.get(session.question, TEMPLATES[None]):
        sentence = template(known)
        if sentence is None or not _reads(session, sentence):
            continue
        out.append(sentence)
    return tuple(out[:limit])


def _reads(session: Session, sentence: str) -> bool:
    try:
        session.agent.parser.parse(sentence)
    except RosieError:
        return False
    return True
