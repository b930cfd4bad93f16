"""Completion: meta-commands after ``:``, task names after ``:tcn`` and ``:graph``, file names
after ``:save``, the experimenter's verbs (native, or after ``!CMD`` the original harness's)
and object ids after ``!``, and otherwise the agent's known words."""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator

from prompt_toolkit.completion import CompleteEvent, Completer, Completion, PathCompleter
from prompt_toolkit.document import Document

from rosie_cli.faces.repl import meta
from rosie_cli.session import Session
from rosie_cli.world.experimenter import ROBOT_WORD, Verb
from rosie_cli.world.harness import CMD_WORD, CmdVerb

EXPERIMENT_PREFIX = "!"
#: The meta-commands whose argument is a task.
TASK_COMMANDS = ("tcn", "graph")
_WORD = re.compile(r"[A-Za-z][A-Za-z-]*$")


def _matching(prefix: str, candidates: Iterable[str]) -> Iterator[Completion]:
    """Completions of the word ``prefix`` (case-insensitive; a capital stays a capital)."""
    low = prefix.lower()
    for word in sorted(set(candidates)):
        if word.lower().startswith(low) and word.lower() != low:
            shown = word[:1].upper() + word[1:] if prefix[:1].isupper() else word
            yield Completion(shown, start_position=-len(prefix))


class RosieCompleter(Completer):
    def __init__(self, session: Session) -> None:
        self.session = session
        self._paths = PathCompleter(expanduser=True)

    def get_completions(self, document: Document,
                        complete_event: CompleteEvent) -> Iterator[Completion]:
        text = document.text_before_cursor.lstrip()
        if meta.is_meta(text):
            yield from self._meta(text, complete_event)
        elif text.startswith(EXPERIMENT_PREFIX):
            yield from self._experiment(text[len(EXPERIMENT_PREFIX):])
        else:
            found = _WORD.search(text)
            if found:
                yield from _matching(found.group(), self.session.agent.lexicon.words())

    def _meta(self, text: str, complete_event: CompleteEvent) -> Iterator[Completion]:
        name, space, rest = text[len(meta.PREFIX):].partition(" ")
        if not space:
            for command in meta.COMMANDS:
                if command.startswith(name.lower()):
                    yield Completion(meta.PREFIX + command, start_position=-len(text),
                                     display_meta=meta.COMMANDS[command].summary)
        elif name in TASK_COMMANDS and " " not in rest:
            tasks = self.session.agent.tcns.values()
            yield from _matching(rest, [t.word for t in tasks] + [t.handle for t in tasks])
        elif name == "save":
            yield from self._paths.get_completions(Document(rest.lstrip()), complete_event)

    def _experiment(self, text: str) -> Iterator[Completion]:
        words = text.split(" ")
        if len(words) == 1:
            yield from _matching(words[0], [v.value for v in Verb] + [CMD_WORD])
            return
        if words[0].upper() == CMD_WORD:  # the original harness's form: !CMD VERB ARGS .
            words = words[1:]
            if len(words) == 1:
                yield from _matching(words[0], [v.value for v in CmdVerb])
                return
        ids = [str(o["id"]) for o in self.session.sim.objects()] + [ROBOT_WORD, "on", "in"]
        if words[-1]:
            yield from _matching(words[-1], ids)


def make_completer(session: Session) -> Completer:
    return RosieCompleter(session)
