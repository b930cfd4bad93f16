"""Completion: meta-commands after ``:``, task names after ``:tcn`` and ``:graph``, file names
after ``:save`` and ``:snapshot``, the experimenter's verbs (native, or after ``!CMD`` the
original harness's) and object ids after ``!``, and otherwise the words that fit at the cursor:
the grammar says which terminals it takes after what was typed (``grammar/words.py``), so "The
only g" offers "goal", a determiner is followed by nouns and adjectives, and a sentence starts
with a verb or one of the grammar's own words. Names are those of the people the agent
believes in and the rooms it knows (``Session.known_words``, never the simulator's truth);
the words of what it believes come first."""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator

from prompt_toolkit.completion import CompleteEvent, Completer, Completion, PathCompleter
from prompt_toolkit.document import Document

from rosie_cli.faces.repl import meta
from rosie_cli.grammar.lexicon import WordClass
from rosie_cli.grammar.words import next_words
from rosie_cli.session import Session
from rosie_cli.views import KnownWords
from rosie_cli.world.experimenter_verbs import ROBOT_WORD, Verb
from rosie_cli.world.harness import CMD_WORD, CmdVerb

EXPERIMENT_PREFIX = "!"
#: The meta-commands whose argument is a task, and those whose argument is a file.
TASK_COMMANDS = ("tcn", "graph")
FILE_COMMANDS = ("save", "snapshot", "pddl")
#: the terminals of names: only the names the agent knows are offered
NAME_TERMINALS = ("NAME", "OWNER")
_WORD = re.compile(r"[A-Za-z][A-Za-z'-]*$")
_QUOTED = re.compile(r'"[^"]*"')


def _matching(prefix: str, candidates: Iterable[str], first: Iterable[str] = ()
              ) -> Iterator[Completion]:
    """Completions of the word ``prefix`` (case-insensitive; a capital stays a capital), the
    words of ``first`` before the others."""
    low = prefix.lower()
    pool = set(candidates)
    preferred = sorted(pool & set(first))
    for word in preferred + sorted(pool - set(preferred)):
        if word.lower().startswith(low) and word.lower() != low:
            shown = word[:1].upper() + word[1:] if prefix[:1].isupper() else word
            yield Completion(shown, start_position=-len(prefix))


def _masked(text: str) -> str:
    """The text as the parser reads it: lower case, each quotation one value."""
    return _QUOTED.sub(lambda m: '"' + "_" * (len(m.group()) - 2) + '"', text.lower())


class RosieCompleter(Completer):
    def __init__(self, session: Session) -> None:
        self.session = session
        self._paths = PathCompleter(expanduser=True)
        self._known: tuple[int, KnownWords] | None = None

    def get_completions(self, document: Document,
                        complete_event: CompleteEvent) -> Iterator[Completion]:
        text = document.text_before_cursor.lstrip()
        if meta.is_meta(text):
            yield from self._meta(text, complete_event)
        elif text.startswith(EXPERIMENT_PREFIX):
            yield from self._experiment(text[len(EXPERIMENT_PREFIX):])
        elif text.count('"') % 2 == 0:  # not inside a quotation
            yield from self._sentence(text)

    def known(self) -> KnownWords:
        """What the agent knows by name, read again only when something happened."""
        happened = len(self.session.events.events)
        if self._known is None or self._known[0] != happened:
            self._known = (happened, self.session.known_words())
        return self._known[1]

    def _sentence(self, text: str) -> Iterator[Completion]:
        found = _WORD.search(text)
        partial = found.group() if found else ""
        before = text[:len(text) - len(partial)]
        if before and not before[-1].isspace() and before[-1] not in ',"':
            return  # the cursor is inside something that is not a word
        known = self.known()
        believed = {w for thing in (*known.things(), *known.people, *known.rooms)
                    for w in thing.split()}
        fitting = self._fitting(before, known)
        if not before.strip():  # a sentence starts with a verb, most often
            believed = set(self.session.agent.lexicon.classes[WordClass.VERB])
        if fitting is None:  # what was typed reads as no sentence: any known word
            if partial:
                yield from _matching(partial, self.session.agent.lexicon.words(), believed)
            return
        yield from _matching(partial, fitting, believed)

    def _fitting(self, before: str, known: KnownWords) -> set[str] | None:
        """The words that can come after ``before``; None if it begins no sentence."""
        agent = self.session.agent
        result = next_words(agent.parser.grammar, agent.lexicon, _masked(before))
        if result is None:
            return None
        words: set[str] = set()
        for terminal, found in result[1].items():
            if terminal == "NAME":
                words.update(name.split()[0] for name in (*known.people, *known.rooms))
            elif terminal == "OWNER":
                words.update(f"{name}'s" for name in known.people if not name.endswith("s"))
            else:
                words.update(found)
        return words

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
        elif name in FILE_COMMANDS:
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
